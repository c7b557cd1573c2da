// HydroDatabase: dimensionalisation, interpolation rules (omega exact/linear/clamp,
// heading wrap and partial coverage), database-level WAMIT round trip, body extraction.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "coral/core/error.hpp"
#include "coral/hydro/hydro_database.hpp"
#include "coral/hydro/wamit_scaling.hpp"

namespace fs = std::filesystem;
using namespace coral;
using namespace coral::hydro;

namespace {

std::string tmp_prefix(const std::string& name) {
  fs::path d = fs::path(CORAL_BINARY_DIR) / "test_tmp" / "hydro_db";
  fs::create_directories(d);
  return (d / name).string();
}

/// Two-body synthetic database in SI with values that depend on (i, j, omega).
HydroDatabase make_db(const std::vector<double>& headings) {
  HydroDatabase db;
  const std::vector<double> w = {0.2, 0.5, 1.0, 2.0};
  std::vector<MatX> a, b;
  for (double x : w) {
    MatX ma(12, 12), mb(12, 12);
    for (int i = 0; i < 12; ++i)
      for (int j = 0; j < 12; ++j) {
        ma(i, j) = 1e5 * (1 + i) + 1e3 * (1 + j) + 100 * x;
        mb(i, j) = 2e4 * (1 + i) - 5e2 * (1 + j) + 300 * x * x;
      }
    a.push_back(ma);
    b.push_back(mb);
  }
  db.set_radiation(w, a, b);
  db.set_a_zero(MatX::Constant(12, 12, 7e5));
  db.set_a_infinite(MatX::Constant(12, 12, 3e5));
  db.set_hydrostatics(MatX::Identity(12, 12) * 4e6);
  HeadingTable x;
  x.omega = {0.25, 0.5, 1.5};
  x.headings_deg = headings;
  x.present = io::MaskVecX::Constant(12, true);
  for (double h : headings) {
    std::vector<CVecX> per_w;
    for (double ww : x.omega) {
      CVecX v(12);
      for (int i = 0; i < 12; ++i) v(i) = Complex(1e4 * (i + 1) * ww + 10 * h, -2e3 * ww + h);
      per_w.push_back(v);
    }
    x.values.push_back(per_w);
  }
  db.set_excitation(x);
  return db;
}

}  // namespace

TEST(WamitScaling, FactorsFollowTheManual) {
  const WamitScaling s{1025.0, 9.80665, 2.0};
  EXPECT_DOUBLE_EQ(added_mass_factor(s, 0, 2), 1025.0 * 8.0) << "both translational: L^3";
  EXPECT_DOUBLE_EQ(added_mass_factor(s, 2, 4), 1025.0 * 16.0) << "one rotational: L^4";
  EXPECT_DOUBLE_EQ(added_mass_factor(s, 9, 10), 1025.0 * 32.0) << "both rotational (body 2): L^5";
  EXPECT_DOUBLE_EQ(damping_factor(s, 3, 3, 0.7), 1025.0 * 0.7 * 32.0) << "B: rho omega L^5";
  EXPECT_DOUBLE_EQ(hydrostatic_factor(s, 2, 2), 1025.0 * 9.80665 * 4.0) << "C33: L^2";
  EXPECT_DOUBLE_EQ(hydrostatic_factor(s, 2, 3), 1025.0 * 9.80665 * 8.0) << "C34: L^3";
  EXPECT_DOUBLE_EQ(hydrostatic_factor(s, 4, 4), 1025.0 * 9.80665 * 16.0) << "C55: L^4";
  EXPECT_DOUBLE_EQ(excitation_factor(s, 1), 1025.0 * 9.80665 * 4.0) << "X force: L^2";
  EXPECT_DOUBLE_EQ(excitation_factor(s, 5), 1025.0 * 9.80665 * 8.0) << "X moment: L^3";
  EXPECT_DOUBLE_EQ(second_order_factor(s, 0), 1025.0 * 9.80665 * 2.0) << "drift force: L";
  EXPECT_DOUBLE_EQ(second_order_factor(s, 4), 1025.0 * 9.80665 * 4.0) << "drift moment: L^2";
  EXPECT_DOUBLE_EQ(rao_factor(s, 2), 1.0) << "RAO translation";
  EXPECT_DOUBLE_EQ(rao_factor(s, 3), 0.5) << "RAO rotation: 1/L";
}

TEST(HydroDatabase, OmegaInterpolationExactLinearClamped) {
  const HydroDatabase db = make_db({0, 90, 180, 270});
  EXPECT_EQ(db.nbody(), 2u);
  EXPECT_EQ(db.ndof(), 12u);
  // exact grid value, also within 1e-9 relative
  EXPECT_EQ(db.added_mass(1.0)(2, 8), db.added_mass_table()[2](2, 8));
  EXPECT_EQ(db.added_mass(1.0 * (1 + 5e-10))(2, 8), db.added_mass_table()[2](2, 8)) << "1e-9 snapping";
  // linear between 1.0 and 2.0
  const double expect = 0.75 * db.damping_table()[2](3, 9) + 0.25 * db.damping_table()[3](3, 9);
  EXPECT_NEAR(db.damping(1.25)(3, 9), expect, 1e-9 * std::abs(expect)) << "expected " << expect;
  // outside: clamped to the end value (a warning is logged once)
  EXPECT_EQ(db.added_mass(5.0)(0, 0), db.added_mass_table().back()(0, 0));
  EXPECT_EQ(db.added_mass(0.01)(0, 0), db.added_mass_table().front()(0, 0));
}

TEST(HydroDatabase, HeadingWrapAndPartialCoverage) {
  const HydroDatabase full = make_db({0, 90, 180, 270});
  // 315 lies in the wrap gap 270..360: midway between 270 and 0
  const CVecX x315 = full.excitation(0.5, 315.0);
  const CVecX expect = 0.5 * (full.excitation(0.5, 270.0) + full.excitation(0.5, 0.0));
  EXPECT_LE((x315 - expect).cwiseAbs().maxCoeff(), 1e-9 * expect.cwiseAbs().maxCoeff())
      << "expected " << expect(0) << ", actual " << x315(0);
  EXPECT_LE((full.excitation(0.5, -45.0) - x315).cwiseAbs().maxCoeff(), 1e-9 * expect.cwiseAbs().maxCoeff())
      << "-45 deg == 315 deg";
  EXPECT_LE((full.excitation(0.5, 720.0 + 90.0) - full.excitation(0.5, 90.0)).cwiseAbs().maxCoeff(), 1e-6)
      << "810 deg == 90 deg";
  // bilinear inside
  const CVecX b = full.excitation(0.375, 45.0);
  const CVecX e2 = 0.25 * (full.excitation(0.25, 0) + full.excitation(0.5, 0) + full.excitation(0.25, 90) +
                           full.excitation(0.5, 90));
  EXPECT_LE((b - e2).cwiseAbs().maxCoeff(), 1e-9 * e2.cwiseAbs().maxCoeff()) << "bilinear";

  const HydroDatabase half = make_db({0, 90, 180});
  EXPECT_NO_THROW(half.excitation(0.5, 135.0));
  EXPECT_NO_THROW(half.excitation(0.5, 360.0)) << "360 == 0";
  EXPECT_THROW(half.excitation(0.5, 270.0), ConfigError) << "0..180 only: no silent symmetry";
  const HydroDatabase wrap = make_db({-180, -90, 0, 90, 180});
  EXPECT_NO_THROW(wrap.excitation(0.5, 200.0)) << "-180..180 covers the circle";
  EXPECT_LE((wrap.excitation(0.5, 200.0) - wrap.excitation(0.5, -160.0)).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(HydroDatabase, WamitRoundTripSI) {
  const HydroDatabase db = make_db({0, 45, 90});
  const WamitOptions o{1025.0, 9.80665, 3.0};
  const std::string p = tmp_prefix("synthetic");
  db.write_wamit(p, o);
  const HydroDatabase r = HydroDatabase::read_wamit(p, o);
  ASSERT_EQ(r.ndof(), 12u);
  ASSERT_EQ(r.omega().size(), db.omega().size());
  auto rel = [](const MatX& a, const MatX& b) { return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff(); };
  for (size_t k = 0; k < db.omega().size(); ++k) {
    EXPECT_NEAR(r.omega()[k], db.omega()[k], 1e-14 * db.omega()[k]);
    EXPECT_LE(rel(r.added_mass_table()[k], db.added_mass_table()[k]), 1e-14) << "A at " << db.omega()[k];
    EXPECT_LE(rel(r.damping_table()[k], db.damping_table()[k]), 1e-14) << "B at " << db.omega()[k];
  }
  EXPECT_LE(rel(r.a_zero(), db.a_zero()), 1e-14);
  EXPECT_LE(rel(r.a_infinite(), db.a_infinite()), 1e-14);
  EXPECT_LE(rel(r.hydrostatics(), db.hydrostatics()), 1e-14);
  ASSERT_EQ(r.headings_deg(), db.headings_deg());
  const CVecX x0 = db.excitation(0.5, 45.0), x1 = r.excitation(0.5, 45.0);
  EXPECT_LE((x1 - x0).cwiseAbs().maxCoeff(), 1e-14 * x0.cwiseAbs().maxCoeff());
}

TEST(HydroDatabase, ExtractBodyAndBlocks) {
  const HydroDatabase db = make_db({0, 90});
  const HydroDatabase b2 = extract_body(db, 1);
  ASSERT_EQ(b2.ndof(), 6u);
  EXPECT_EQ(b2.added_mass(1.0)(2, 4), db.added_mass(1.0)(8, 10)) << "A(3,5) of body 2 = A(9,11) of the system";
  EXPECT_EQ(b2.excitation(0.5, 0.0)(2), db.excitation(0.5, 0.0)(8));
  EXPECT_EQ(body_block(db.hydrostatics(), 1, 0).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_THROW(extract_body(db, 2), ConfigError);
}

TEST(HydroDatabase, NoFilesIsAnInputError) {
  EXPECT_THROW(HydroDatabase::read_wamit(tmp_prefix("nothing_here")), InputError);
}
