// Batch wave kinematics of lines (AiryWaveField::kinematics_batch with its cell cache): the same
// values as the per-point sum kinematics() to round-off — finite and infinite depth, collinear and
// spread seas, points moving through many cells, dry points — and a pure function of (p, t): a
// cache that followed a trajectory gives the same bits as a fresh one (bit-exact restarts).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "coral/env/airy.hpp"
#include "coral/env/wave_realisation.hpp"
#include "coral/lines/line_waves.hpp"

using namespace coral;
using namespace coral::lines;

namespace {

/// 200 components 0.2 … 2.0 rad/s (Hs ≈ 12 m), random phases; spread: headings within ±60°.
env::WaveComponents sea(double depth, bool spread) {
  env::WaveComponents c;
  env::UniformStream u(7);
  const int n = 200;
  for (int i = 0; i < n; ++i) {
    const double w = 0.2 + 1.8 * (i + 0.5) / n;
    c.omega.push_back(w);
    c.d_omega.push_back(1.8 / n);
    c.amplitude.push_back(0.6 * std::exp(-4.0 * (w - 0.45) * (w - 0.45)) + 0.01);
    c.phase.push_back(2.0 * kPi * u.next());
    c.heading.push_back(spread ? 0.3 + (u.next() - 0.5) * 2.0 * kPi / 3.0 : 0.3);
    c.wave_number.push_back(env::wave_number(w, depth, kStandardGravity));
  }
  return c;
}

/// Scales of the sums: Σ a ω [m/s] and Σ a ω² [m/s²].
void scales(const env::WaveComponents& c, double& su, double& sa) {
  su = sa = 0.0;
  for (size_t i = 0; i < c.size(); ++i) {
    su += c.amplitude[i] * c.omega[i];
    sa += c.amplitude[i] * c.omega[i] * c.omega[i];
  }
}

/// Points of a line from near the surface to the seabed, moved in time (surge and heave of metres).
std::vector<Vec3> points_at(double t, double depth) {
  std::vector<Vec3> p;
  for (int i = 0; i < 60; ++i) {
    const double s = i / 59.0;
    p.emplace_back(14.0 + 1200.0 * s * s + 8.0 * std::sin(0.11 * t + s), -3.0 + 40.0 * s + 2.0 * std::cos(0.07 * t),
                   -std::min(depth, 900.0) * s + 0.4 + 1.5 * std::sin(0.5 * t + 3.0 * s));
  }
  p.emplace_back(0.0, 0.0, 0.5);             // dry (above the mean level)
  p.emplace_back(0.0, 0.0, -depth - 1.0);    // below the seabed (finite depth: dry)
  return p;
}

void check_against_direct(double depth, bool spread) {
  const env::WaveComponents c = sea(depth, spread);
  const AiryWaveField w(c, depth);
  double su = 0.0, sa = 0.0;
  scales(c, su, sa);
  const auto cache = w.make_cache(62);
  ASSERT_NE(cache, nullptr);
  double worst_u = 0.0, worst_a = 0.0;
  for (int step = 0; step < 200; ++step) {
    const double t = 3000.0 + 0.1 * step;
    const std::vector<Vec3> p = points_at(t, depth);
    std::vector<Vec3> u(p.size()), a(p.size());
    w.kinematics_batch(p, t, u, a, cache.get());
    for (size_t i = 0; i < p.size(); ++i) {
      Vec3 ud, ad;
      w.kinematics(p[i], t, ud, ad);
      worst_u = std::max(worst_u, (u[i] - ud).lpNorm<Eigen::Infinity>() / su);
      worst_a = std::max(worst_a, (a[i] - ad).lpNorm<Eigen::Infinity>() / sa);
    }
  }
  std::printf("depth %g, %s: max |batch - direct| / sum a w = %.3e (velocity), / sum a w^2 = %.3e (acceleration)\n",
              depth, spread ? "spread" : "collinear", worst_u, worst_a);
  EXPECT_LT(worst_u, 1e-12) << "velocity: expected round-off (< 1e-12 of sum a w), got " << worst_u;
  EXPECT_LT(worst_a, 1e-12) << "acceleration: expected round-off (< 1e-12 of sum a w^2), got " << worst_a;
}

}  // namespace

TEST(LineWavesBatch, FiniteDepthCollinearEqualsDirectSum) { check_against_direct(914.4, false); }
TEST(LineWavesBatch, FiniteDepthSpreadEqualsDirectSum) { check_against_direct(914.4, true); }
TEST(LineWavesBatch, ShallowWaterEqualsDirectSum) { check_against_direct(60.0, true); }
TEST(LineWavesBatch, InfiniteDepthEqualsDirectSum) { check_against_direct(0.0, false); }

TEST(LineWavesBatch, ResultDoesNotDependOnTheCacheHistory) {
  const double depth = 914.4;
  const env::WaveComponents c = sea(depth, true);
  const AiryWaveField w(c, depth);
  const auto walked = w.make_cache(62);
  std::vector<Vec3> u(62), a(62), uf(62), af(62);
  for (int step = 0; step < 100; ++step) {
    const double t = 100.0 + 0.1 * step;
    w.kinematics_batch(points_at(t, depth), t, u, a, walked.get());
  }
  const double t = 100.0 + 0.1 * 100;
  const std::vector<Vec3> p = points_at(t, depth);
  w.kinematics_batch(p, t, u, a, walked.get());
  const auto fresh = w.make_cache(62);
  w.kinematics_batch(p, t, uf, af, fresh.get());
  int differ = 0;
  for (size_t i = 0; i < p.size(); ++i)
    for (int k = 0; k < 3; ++k) differ += (u[i][k] != uf[i][k]) + (a[i][k] != af[i][k]);
  EXPECT_EQ(differ, 0) << "expected bit-identical kinematics from a walked and a fresh cache, " << differ
                       << " of " << 6 * p.size() << " values differ";
}

TEST(LineWavesBatch, WithoutCacheFallsBackToTheDirectSum) {
  const env::WaveComponents c = sea(914.4, false);
  const AiryWaveField w(c, 914.4);
  const std::vector<Vec3> p = points_at(50.0, 914.4);
  std::vector<Vec3> u(p.size()), a(p.size());
  w.kinematics_batch(p, 50.0, u, a, nullptr);
  for (size_t i = 0; i < p.size(); ++i) {
    Vec3 ud, ad;
    w.kinematics(p[i], 50.0, ud, ad);
    EXPECT_EQ((u[i] - ud).norm(), 0.0) << "point " << i;
    EXPECT_EQ((a[i] - ad).norm(), 0.0) << "point " << i;
  }
}
