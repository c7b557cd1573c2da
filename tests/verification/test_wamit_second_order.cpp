// Barge reader, mean drift by three methods (hemisphere_drift) and full QTFs
// (UMaine VolturnUS-S .12d/.12s): symmetric fill and the real diagonal of .12d.
#include <gtest/gtest.h>

#include <cmath>

#include "coral/hydro/hydro_database.hpp"

using namespace coral;
using namespace coral::hydro;

namespace {
const std::string kData = std::string(CORAL_SHARED_DATA) + "/wamit/";
}

TEST(WamitBarge, SparseFileAndWrappedHeadings) {
  const HydroDatabase db = HydroDatabase::read_wamit(kData + "barge/barge", {1025.0, 9.80665, 1.0});
  ASSERT_EQ(db.ndof(), 6u);
  EXPECT_EQ(db.omega().size(), 100u);
  EXPECT_FALSE(db.radiation_present()(0, 1)) << "barge.1 omits the (1,2) pair";
  EXPECT_EQ(db.added_mass(1.0)(0, 1), 0.0);
  EXPECT_TRUE(db.radiation_present()(0, 4));
  ASSERT_EQ(db.headings_deg().size(), 37u);
  EXPECT_EQ(db.headings_deg().front(), -180.0);
  EXPECT_EQ(db.headings_deg().back(), 180.0);
  // -180 and 180 are the same direction; 270 deg = -90 deg
  const CVecX a = db.excitation(1.0, 270.0), b = db.excitation(1.0, -90.0);
  EXPECT_LE((a - b).cwiseAbs().maxCoeff(), 1e-9 * b.cwiseAbs().maxCoeff());
}

TEST(WamitDrift, ThreeMethodsAgree) {
  const HydroDatabase db = HydroDatabase::read_wamit(kData + "hemisphere_drift/sphere", {1000.0, 9.80665, 1.0});
  for (DriftMethod m : {DriftMethod::kControlSurface, DriftMethod::kMomentum, DriftMethod::kPressure})
    ASSERT_TRUE(db.has_mean_drift(m)) << to_string(m);
  const MeanDrift& d8 = db.mean_drift(DriftMethod::kMomentum);
  EXPECT_TRUE(d8.present(0) && d8.present(1) && d8.present(5));
  EXPECT_FALSE(d8.present(2)) << ".8 has surge, sway, yaw only";
  EXPECT_TRUE(db.mean_drift(DriftMethod::kControlSurface).present_alt(3)) << ".7 negative mode rows kept";
  // surge drift per unit amplitude^2 / (rho g L). Where the drift is significant (PER 1.96-2.3 s,
  // ka 0.76-1.05) control surface (.7) and momentum (.8) agree within 2 %; pressure (.9) within 12 %
  // for PER >= 2.06 s (16 % low at 1.96-2.0 s and ~50 % at 1.5 s: printed, not asserted).
  const double s = 1000.0 * 9.80665;
  double worst7 = 0, worst9 = 0;
  for (double per : {1.0, 1.5, 1.9635, 2.0, 2.0668, 2.13, 2.2, 2.2848, 2.6, 3.0}) {
    const double w = 2 * kPi / per;
    const double f7 = db.mean_drift(DriftMethod::kControlSurface).at(w, 0.0)(0).real() / s;
    const double f8 = d8.at(w, 0.0)(0).real() / s;
    const double f9 = db.mean_drift(DriftMethod::kPressure).at(w, 0.0)(0).real() / s;
    std::printf("hemisphere drift PER %.4f s surge /(rho g): .7 %.4f  .8 %.4f  .9 %.4f\n", per, f7, f8, f9);
    if (per < 1.96 || per > 2.3) continue;
    worst7 = std::max(worst7, std::abs(f7 - f8) / std::abs(f8));
    if (per >= 2.06) worst9 = std::max(worst9, std::abs(f9 - f8) / std::abs(f8));
  }
  EXPECT_LE(worst7, 0.02) << "control surface vs momentum";
  EXPECT_LE(worst9, 0.12) << "pressure vs momentum";
  // raw value check: sphere.8 line "0.212989E+01 0 0 1 1.625215E-01 ..." at PER 2.12989 s
  EXPECT_NEAR(d8.at(2 * kPi / 2.12989, 0.0)(0).real(), 0.1625215 * s, 1e-6 * s);
}

TEST(WamitQtf, UMaineFillAndDiagonal) {
  const HydroDatabase db = HydroDatabase::read_wamit(kData + "umaine_semi_qtf/IEA-15-240-RWT-UMaineSemi",
                                                     {1025.0, 9.80665, 1.0});
  ASSERT_TRUE(db.has_qtf(QtfKind::kDifference) && db.has_qtf(QtfKind::kSum));
  const Qtf& d = db.qtf(QtfKind::kDifference);
  const Qtf& s = db.qtf(QtfKind::kSum);
  ASSERT_EQ(d.omega.size(), 46u);
  ASSERT_EQ(d.headings_deg.size(), 1u);
  const size_t n = d.omega.size();
  size_t given = 0;
  for (size_t a = 0; a < n; ++a)
    for (size_t b = 0; b < n; ++b) given += d.given[0](a, b);
  EXPECT_EQ(given, n * (n + 1) / 2) << "one triangle stored";
  double worst_fill = 0;
  for (size_t i = 0; i < 6; ++i) {
    const CMatX& q = d.q[0][i];
    const CMatX& p = s.q[0][i];
    const double scale = q.cwiseAbs().maxCoeff();
    double imag = 0;
    for (size_t a = 0; a < n; ++a) {
      // diagonal = mean drift: conj symmetry Q-(w,w) = conj Q-(w,w) means it is real
      imag = std::max(imag, std::abs(q(a, a).imag()) / scale);
      for (size_t b = 0; b < n; ++b) {
        if (a == b) continue;
        worst_fill = std::max(worst_fill, std::abs(q(a, b) - std::conj(q(b, a))));
        worst_fill = std::max(worst_fill, std::abs(p(a, b) - p(b, a)));
      }
    }
    std::printf("UMaine .12d DOF %zu: max |Q-| %.4g N/m^2 (or N m/m^2), max |Im Q-(w,w)| / max |Q-| = %.3g\n", i + 1,
                scale, imag);
    if (i == 0 || i == 2 || i == 4) {
      EXPECT_LE(imag, 1e-4) << "DOF " << i + 1 << ": diagonal of the difference QTF is real to printed precision";
    }
  }
  EXPECT_EQ(worst_fill, 0.0) << "filled triangle: Q-(wj,wi) = conj Q-(wi,wj), Q+ symmetric";
  // raw check: first row "0.25133E+02 0.25133E+02 0 0 1 4.01132E-01 ..." -> surge 0.401132 rho g L
  const double w0 = 2 * kPi / 25.133;
  size_t k0 = 0;
  while (k0 < n && std::abs(d.omega[k0] - w0) > 1e-9) ++k0;
  ASSERT_LT(k0, n);
  EXPECT_NEAR(d.q[0][0](k0, k0).real(), 0.401132 * 1025.0 * 9.80665, 1e-6);
}
