// Round trip of every WAMIT format: synthetic non-dimensional data with 2 bodies
// (12 DOFs), 3 headings, PER = -1 / 0 rows; written with 17 significant digits
// and read back bit-identically, and with 9 digits within the printed precision.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "coral/io/wamit_excitation.hpp"
#include "coral/io/wamit_mmx.hpp"
#include "coral/io/wamit_qtf.hpp"
#include "coral/io/wamit_radiation.hpp"

namespace fs = std::filesystem;
using namespace coral;
using namespace coral::io;

namespace {

std::string tmp(const std::string& name) {
  fs::path d = fs::path(CORAL_BINARY_DIR) / "test_tmp" / "wamit_io";
  fs::create_directories(d);
  return (d / name).string();
}

std::mt19937 rng(42);
double rnd() { return std::uniform_real_distribution<double>(-2.0, 2.0)(rng); }

const std::vector<double> kPer = {20.0, 12.5, 7.0, 3.3333333333333335};

// relative closeness for the reduced-precision round trip
void expect_close(double a, double b, double rel, const std::string& what) {
  EXPECT_LE(std::abs(a - b), rel * std::max(std::abs(a), std::abs(b)) + 1e-300)
      << what << ": expected " << a << ", actual " << b;
}

WamitRadiation make_radiation() {
  WamitRadiation r;
  r.ndof = 12;
  r.present = MaskX::Constant(12, 12, true);
  r.present(0, 7) = r.present(7, 0) = false;  // a pair WAMIT omitted
  for (size_t k = 0; k < kPer.size(); ++k) {  // periods descending = omega ascending
    r.column.push_back(kPer[k]);
    r.omega.push_back(2 * kPi / kPer[k]);
    MatX a = MatX::NullaryExpr(12, 12, [] { return rnd(); });
    MatX b = MatX::NullaryExpr(12, 12, [] { return rnd(); });
    a(0, 7) = a(7, 0) = b(0, 7) = b(7, 0) = 0.0;
    r.a.push_back(a);
    r.b.push_back(b);
  }
  MatX a0 = MatX::NullaryExpr(12, 12, [] { return rnd(); }), ai = MatX::NullaryExpr(12, 12, [] { return rnd(); });
  a0(0, 7) = a0(7, 0) = ai(0, 7) = ai(7, 0) = 0.0;
  r.a_zero = a0;
  r.a_infinite = ai;
  return r;
}

}  // namespace

TEST(WamitRoundTrip, RadiationExact) {
  const WamitRadiation r = make_radiation();
  const std::string p = tmp("rt.1");
  write_wamit_1(p, r);
  const WamitRadiation q = read_wamit_1(p);
  ASSERT_EQ(q.ndof, 12u);
  ASSERT_EQ(q.omega.size(), r.omega.size());
  ASSERT_TRUE(q.a_zero && q.a_infinite);
  EXPECT_TRUE((q.present == r.present).all()) << "present mask differs";
  for (size_t k = 0; k < r.omega.size(); ++k) {
    EXPECT_EQ(q.column[k], r.column[k]) << "period " << k;
    EXPECT_EQ(q.omega[k], r.omega[k]) << "omega " << k;
    EXPECT_EQ((q.a[k] - r.a[k]).cwiseAbs().maxCoeff(), 0.0) << "A at period " << r.column[k];
    EXPECT_EQ((q.b[k] - r.b[k]).cwiseAbs().maxCoeff(), 0.0) << "B at period " << r.column[k];
  }
  EXPECT_EQ((*q.a_zero - *r.a_zero).cwiseAbs().maxCoeff(), 0.0) << "A(0)";
  EXPECT_EQ((*q.a_infinite - *r.a_infinite).cwiseAbs().maxCoeff(), 0.0) << "A(inf)";
}

TEST(WamitRoundTrip, RadiationNineDigitsAndFrequencyColumn) {
  WamitRadiation r = make_radiation();
  r.first_column = WamitFirstColumn::kFrequency;
  r.column = r.omega;
  const std::string p = tmp("rt_freq.1");
  WamitWriteOptions w;
  w.digits = 9;
  write_wamit_1(p, r, w);
  WamitReadOptions o;
  o.first_column = WamitFirstColumn::kFrequency;
  const WamitRadiation q = read_wamit_1(p, o);
  ASSERT_EQ(q.omega.size(), r.omega.size());
  ASSERT_TRUE(q.a_zero && q.a_infinite) << "limits must survive in frequency mode (0 = zero, -1 = infinite)";
  for (size_t k = 0; k < r.omega.size(); ++k) {
    expect_close(r.omega[k], q.omega[k], 5e-9, "omega");
    for (int i = 0; i < 12; ++i)
      for (int j = 0; j < 12; ++j) expect_close(r.b[k](i, j), q.b[k](i, j), 5e-9, "Bbar");
  }
  EXPECT_LE((*q.a_zero - *r.a_zero).cwiseAbs().maxCoeff(), 1e-8) << "A(0) written as omega = 0";
  EXPECT_LE((*q.a_infinite - *r.a_infinite).cwiseAbs().maxCoeff(), 1e-8) << "A(inf) written as omega = -1";
}

TEST(WamitRoundTrip, Hydrostatics) {
  WamitHydrostatics h;
  h.ndof = 12;
  h.c = MatX::NullaryExpr(12, 12, [] { return rnd(); });
  h.present = MaskX::Constant(12, 12, true);
  const std::string p = tmp("rt.hst");
  write_wamit_hst(p, h);
  const WamitHydrostatics q = read_wamit_hst(p);
  ASSERT_EQ(q.ndof, 12u);
  EXPECT_EQ((q.c - h.c).cwiseAbs().maxCoeff(), 0.0);
}

TEST(WamitRoundTrip, ExcitationAndRao) {
  WamitExcitation x;
  x.ndof = 12;
  x.headings_deg = {-30.0, 0.0, 45.0};
  for (size_t k = 0; k < kPer.size(); ++k) {  // periods descending = omega ascending
    x.column.push_back(kPer[k]);
    x.omega.push_back(2 * kPi / kPer[k]);
  }
  x.present = MaskVecX::Constant(12, true);
  x.present(10) = false;
  x.x.assign(3, std::vector<CVecX>(kPer.size()));
  for (auto& hv : x.x)
    for (auto& v : hv) {
      v = CVecX::NullaryExpr(12, [] { return Complex(rnd(), rnd()); });
      v(10) = 0.0;
    }
  for (const char* ext : {"rt.2", "rt.3", "rt.4"}) {
    const std::string p = tmp(ext);
    write_wamit_excitation(p, x);
    const WamitExcitation q = read_wamit_excitation(p);
    ASSERT_EQ(q.headings_deg, x.headings_deg) << ext;
    ASSERT_EQ(q.omega, x.omega) << ext;
    EXPECT_TRUE((q.present == x.present).all()) << ext;
    for (size_t h = 0; h < 3; ++h)
      for (size_t k = 0; k < kPer.size(); ++k)
        EXPECT_EQ((q.x[h][k] - x.x[h][k]).cwiseAbs().maxCoeff(), 0.0) << ext << " heading " << h << " period " << k;
  }
}

TEST(WamitRoundTrip, MeanDriftWithNegativeModes) {
  WamitMeanDrift d;
  d.ndof = 12;
  d.headings_deg = {{0.0, 0.0}, {0.0, 90.0}, {90.0, 90.0}};
  for (size_t k = 0; k < kPer.size(); ++k) {  // periods descending = omega ascending
    d.column.push_back(kPer[k]);
    d.omega.push_back(2 * kPi / kPer[k]);
  }
  d.present = MaskVecX::Constant(12, true);
  d.present_alt = MaskVecX::Constant(12, false);
  d.present_alt.segment(3, 3).setConstant(true);
  d.f.assign(3, std::vector<CVecX>(kPer.size()));
  d.alt = d.f;
  for (size_t h = 0; h < 3; ++h)
    for (size_t k = 0; k < kPer.size(); ++k) {
      d.f[h][k] = CVecX::NullaryExpr(12, [] { return Complex(rnd(), rnd()); });
      d.alt[h][k] = CVecX::Zero(12);
      d.alt[h][k].segment(3, 3) = CVecX::NullaryExpr(3, [] { return Complex(rnd(), 0.0); });
    }
  for (const char* ext : {"rt.7", "rt.8", "rt.9"}) {
    const std::string p = tmp(ext);
    write_wamit_drift(p, d);
    const WamitMeanDrift q = read_wamit_drift(p);
    ASSERT_EQ(q.headings_deg, d.headings_deg) << ext;
    EXPECT_TRUE((q.present_alt == d.present_alt).all()) << ext << ": negative-mode rows kept";
    for (size_t h = 0; h < 3; ++h)
      for (size_t k = 0; k < kPer.size(); ++k) {
        EXPECT_EQ((q.f[h][k] - d.f[h][k]).cwiseAbs().maxCoeff(), 0.0) << ext;
        EXPECT_EQ((q.alt[h][k] - d.alt[h][k]).cwiseAbs().maxCoeff(), 0.0) << ext;
      }
  }
}

TEST(WamitRoundTrip, QtfBothKindsWithFill) {
  for (QtfKind kind : {QtfKind::kDifference, QtfKind::kSum}) {
    WamitQtf d;
    d.kind = kind;
    d.ndof = 12;
    d.headings_deg = {{0.0, 0.0}, {30.0, 30.0}};
    for (size_t k = 0; k < kPer.size(); ++k) {  // periods descending = omega ascending
      d.column.push_back(kPer[k]);
      d.omega.push_back(2 * kPi / kPer[k]);
    }
    const size_t n = kPer.size();
    d.present = MaskVecX::Constant(12, true);
    d.q.assign(2, std::vector<CMatX>(12, CMatX::Zero(n, n)));
    d.given.assign(2, MaskX::Constant(n, n, false));
    for (size_t h = 0; h < 2; ++h) {
      for (size_t a = 0; a < n; ++a)
        for (size_t b = 0; b <= a; ++b) d.given[h](a, b) = true;  // lower triangle stored
      for (size_t i = 0; i < 12; ++i)
        for (size_t a = 0; a < n; ++a)
          for (size_t b = 0; b <= a; ++b) {
            Complex v(rnd(), a == b && kind == QtfKind::kDifference ? 0.0 : rnd());
            d.q[h][i](a, b) = v;
            d.q[h][i](b, a) = kind == QtfKind::kDifference ? std::conj(v) : v;
          }
    }
    const std::string p = tmp(kind == QtfKind::kDifference ? "rt.12d" : "rt.12s");
    write_wamit_qtf(p, d);
    const WamitQtf q = read_wamit_qtf(p, kind);
    ASSERT_EQ(q.omega, d.omega);
    ASSERT_EQ(q.headings_deg, d.headings_deg);
    for (size_t h = 0; h < 2; ++h) {
      EXPECT_TRUE((q.given[h] == d.given[h]).all()) << "given triangle";
      for (size_t i = 0; i < 12; ++i)
        EXPECT_EQ((q.q[h][i] - d.q[h][i]).cwiseAbs().maxCoeff(), 0.0)
            << to_string(kind) << " heading " << h << " dof " << i + 1 << " (includes the filled triangle)";
    }
  }
}

TEST(WamitRoundTrip, Mmx) {
  WamitMmx m;
  m.gravity = 9.81;
  m.length_scale = 2.5;
  m.nbody = 2;
  m.bodies.resize(2);
  for (auto& b : m.bodies) {
    b.volumes = Vec3(1, 2, 3);
    b.cob = Vec3(0.1, -0.2, -3.0);
    b.cog = Vec3(0, 0, 1.5);
    b.matrices["MASS(I,J)/RHO"] = Mat6::NullaryExpr([] { return rnd(); });
    b.matrices["STIFFNESS(I,J)"] = Mat6::NullaryExpr([] { return rnd(); });
  }
  const std::string p = tmp("rt.mmx");
  write_wamit_mmx(p, m);
  const WamitMmx q = read_wamit_mmx(p);
  EXPECT_EQ(q.gravity, m.gravity);
  EXPECT_EQ(q.length_scale, m.length_scale);
  ASSERT_EQ(q.nbody, 2u);
  for (size_t b = 0; b < 2; ++b) {
    ASSERT_TRUE(q.bodies[b].cob.has_value());
    EXPECT_EQ((*q.bodies[b].cob - *m.bodies[b].cob).norm(), 0.0);
    ASSERT_EQ(q.bodies[b].matrices.size(), 2u);
    for (const auto& [name, mat] : m.bodies[b].matrices)
      EXPECT_EQ((q.bodies[b].matrices.at(name) - mat).cwiseAbs().maxCoeff(), 0.0) << name;
  }
}
