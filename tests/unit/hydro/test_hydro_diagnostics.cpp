// Diagnostics on synthetic data: asymmetry ratio, negative damping flags, spike detector.
#include <gtest/gtest.h>

#include <cmath>

#include "coral/hydro/hydro_diagnostics.hpp"

using namespace coral;
using namespace coral::hydro;

namespace {
HydroDatabase smooth_db(size_t n) {
  std::vector<double> w;
  std::vector<MatX> a, b;
  for (size_t k = 0; k < n; ++k) {
    const double x = 0.1 + 0.05 * static_cast<double>(k);
    w.push_back(x);
    MatX ma = MatX::Identity(6, 6) * (1e6 + 2e5 * std::cos(x));
    MatX mb = MatX::Identity(6, 6) * (1e5 * x * std::exp(-x));
    ma(0, 4) = ma(4, 0) = -3e6;
    a.push_back(ma);
    b.push_back(mb);
  }
  HydroDatabase db;
  db.set_radiation(w, a, b);
  return db;
}
}  // namespace

TEST(HydroDiagnostics, AsymmetryRatioAndOrder) {
  HydroDatabase db = smooth_db(30);
  auto a = db.added_mass_table();
  auto b = db.damping_table();
  a[7](0, 4) = -3.3e6;  // 10 % asymmetry at one frequency
  db.set_radiation(db.omega(), a, b);
  const auto r = radiation_asymmetry(db);
  ASSERT_FALSE(r.empty());
  EXPECT_EQ(r.front().quantity, RadiationQuantity::kAddedMass);
  EXPECT_EQ(r.front().i, 0u);
  EXPECT_EQ(r.front().j, 4u);
  EXPECT_NEAR(r.front().max_relative, 0.3 / 3.3, 1e-12) << "expected |Aij-Aji|/max = 0.0909";
  EXPECT_DOUBLE_EQ(r.front().omega, db.omega()[7]);
  // pairs that are zero both ways report 0, not 100 %
  for (const auto& e : r)
    if (!(e.i == 0 && e.j == 4)) {
      EXPECT_EQ(e.max_relative, 0.0) << e.i << "," << e.j;
    }
}

TEST(HydroDiagnostics, NegativeDampingFlagged) {
  HydroDatabase db = smooth_db(30);
  auto a = db.added_mass_table();
  auto b = db.damping_table();
  b[3](2, 2) = -50.0;
  b[4](2, 2) = -10.0;
  db.set_radiation(db.omega(), a, b);
  const auto n = negative_damping(db);
  ASSERT_EQ(n.size(), 1u);
  EXPECT_EQ(n[0].dof, 2u);
  ASSERT_EQ(n[0].omega.size(), 2u);
  EXPECT_DOUBLE_EQ(n[0].most_negative, -50.0);
  EXPECT_DOUBLE_EQ(n[0].omega_most_negative, db.omega()[3]);
}

TEST(HydroDiagnostics, SpikeDetector) {
  HydroDatabase db = smooth_db(40);
  EXPECT_TRUE(irregular_frequency_spikes(db).empty()) << "smooth curves must not be flagged";
  auto a = db.added_mass_table();
  auto b = db.damping_table();
  a[20](3, 3) *= 1.05;  // 5 % single-point spike (irregular frequency)
  db.set_radiation(db.omega(), a, b);
  const auto s = irregular_frequency_spikes(db);
  ASSERT_EQ(s.size(), 1u) << "one spike expected";
  EXPECT_EQ(s[0].quantity, RadiationQuantity::kAddedMass);
  EXPECT_EQ(s[0].dof, 3u);
  EXPECT_EQ(s[0].index, 20u);
  EXPECT_GT(s[0].ratio, 20.0);
}
