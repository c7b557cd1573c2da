// Haskind relation (coral/hydro/haskind.hpp, eq. H1) applied to real WAMIT data: the damping
// computed from WAMIT's own diffraction excitation (.3) must reproduce WAMIT's radiation damping
// (.1). Data: ../shared/data/wamit (SOURCES.md), rho = 1000, g = 9.81, ULEN = 1.
//   hemisphere R = 5 m, depth 50 m, one heading (axisymmetric completion): B33 within 1 % for T >= 1.3 s;
//   ITI barge 40 x 40 x 4 m, depth 150 m, 37 headings -180..180: B11, B55, B15 within 1 % for 3..12 s.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coral/hydro/haskind.hpp"
#include "coral/hydro/hydro_database.hpp"

using namespace coral;
using namespace coral::hydro;

namespace {
const std::string kData = std::string(CORAL_SHARED_DATA) + "/wamit/";
constexpr double kRho = 1000.0, kG = 9.81;

/// B from WAMIT's .1 interpolated onto the excitation frequency.
MatX wamit_b(const HydroDatabase& db, double w) { return db.damping(w); }
}  // namespace

TEST(HaskindWamit, HemisphereHeave) {
  const auto db = HydroDatabase::read_wamit(kData + "hemisphere/sphere", {kRho, kG, 1.0});
  const auto b = haskind_damping(db, HeadingSymmetry::kAxisymmetric, 50.0, kRho, kG);
  const auto& w = db.excitation_omega();
  double worst = 0, worst_t = 0;
  int n = 0;
  for (size_t k = 0; k < w.size(); ++k) {
    const double t = 2 * kPi / w[k];
    if (t < 1.3) continue;
    const double ref = wamit_b(db, w[k])(2, 2);
    if (ref <= 0) continue;
    const double err = std::abs(b[k](2, 2) - ref) / ref;
    if (err > worst) worst = err, worst_t = t;
    ++n;
  }
  std::printf("hemisphere B33 Haskind vs WAMIT: %d periods >= 1.3 s, worst %.3f %% at T = %.2f s\n", n, 100 * worst,
              worst_t);
  EXPECT_GT(n, 50);
  EXPECT_LT(worst, 0.01) << "worst relative error " << worst << " at T = " << worst_t << " s";
}

TEST(HaskindWamit, BargeSurgePitchCoupling) {
  const auto db = HydroDatabase::read_wamit(kData + "barge/barge", {kRho, kG, 1.0});
  const auto b = haskind_damping(db, HeadingSymmetry::kNone, 150.0, kRho, kG);
  const auto& w = db.excitation_omega();
  double worst[3] = {0, 0, 0}, at[3] = {0, 0, 0};
  const int ii[3] = {0, 4, 0}, jj[3] = {0, 4, 4};
  int n = 0;
  for (size_t k = 0; k < w.size(); ++k) {
    const double t = 2 * kPi / w[k];
    if (t < 3.0 - 1e-9 || t > 12.0 + 1e-9) continue;
    const MatX ref = wamit_b(db, w[k]);
    for (int q = 0; q < 3; ++q) {
      const double r = ref(ii[q], jj[q]);
      const double err = std::abs(b[k](ii[q], jj[q]) - r) / std::abs(r);
      if (err > worst[q]) worst[q] = err, at[q] = t;
    }
    ++n;
  }
  std::printf("barge Haskind vs WAMIT over %d periods 3-12 s: B11 %.3f %% (T %.2f), B55 %.3f %% (T %.2f), "
              "B15 %.3f %% (T %.2f)\n", n, 100 * worst[0], at[0], 100 * worst[1], at[1], 100 * worst[2], at[2]);
  EXPECT_GT(n, 20);
  EXPECT_LT(worst[0], 0.01) << "B11 worst " << worst[0] << " at T = " << at[0];
  EXPECT_LT(worst[1], 0.01) << "B55 worst " << worst[1] << " at T = " << at[1];
  EXPECT_LT(worst[2], 0.01) << "B15 worst " << worst[2] << " at T = " << at[2];
}
