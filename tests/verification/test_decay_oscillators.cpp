// Verification of post/decay_analysis against damped oscillators with a known decay law:
//   x'' + p1 x' + p2 |x'| x' + wn^2 x = 0, released from rest at a0,
// integrated by classical RK4 at wn dt = 2 pi / 400 (error far below the tolerances below).
//   linear (p2 = 0): zeta_j = p1 / (2 wn) exactly for every cycle;
//   quadratic (p1 = 0): 1/a_{j+2} - 1/a_j = 8 p2 / 3 per cycle (first-order averaging, relative
//     error O(p2 a)), zeta(A) = 4 p2 A / (3 pi);
//   mixed: zeta(A) = p1/(2 wn) + 4 p2 A / (3 pi).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coral/post/decay_analysis.hpp"

using namespace coral::post;

namespace {
constexpr double kPi = 3.14159265358979323846;

std::vector<double> rk4_decay(double wn, double p1, double p2, double a0, double dt, double duration) {
  auto acc = [&](double x, double v) { return -p1 * v - p2 * std::abs(v) * v - wn * wn * x; };
  const auto n = static_cast<size_t>(duration / dt);
  std::vector<double> out(n + 1);
  double x = a0, v = 0.0;
  out[0] = x;
  for (size_t j = 1; j <= n; ++j) {
    const double k1x = v, k1v = acc(x, v);
    const double k2x = v + 0.5 * dt * k1v, k2v = acc(x + 0.5 * dt * k1x, v + 0.5 * dt * k1v);
    const double k3x = v + 0.5 * dt * k2v, k3v = acc(x + 0.5 * dt * k2x, v + 0.5 * dt * k2v);
    const double k4x = v + dt * k3v, k4v = acc(x + dt * k3x, v + dt * k3v);
    x += dt / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += dt / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    out[j] = x;
  }
  return out;
}
}  // namespace

TEST(DecayVerification, LinearDampingExact) {
  const double tn = 25.0, wn = 2 * kPi / tn, zeta = 0.03, dt = tn / 400.0;
  const auto x = rk4_decay(wn, 2 * zeta * wn, 0.0, 1.5, dt, 20 * tn);
  DecayOptions o;
  o.equilibrium = 0.0;
  const auto r = analyse_decay(x, dt, o);
  double worst = 0.0;
  for (const auto& c : r.cycles) worst = std::max(worst, std::abs(c.damping_ratio - zeta));
  std::printf("linear: %zu cycles, max |zeta_j - zeta| = %.2e, T_n error %.2e s\n", r.cycles_used, worst,
              r.undamped_period - tn);
  EXPECT_LT(worst, 1e-7);
  EXPECT_NEAR(r.undamped_period, tn, 1e-5 * tn);
  EXPECT_NEAR(r.p1, 2 * zeta * wn, 1e-4 * 2 * zeta * wn);
  EXPECT_NEAR(r.p2, 0.0, 1e-4);
}

TEST(DecayVerification, QuadraticDampingAmplitudeLaw) {
  const double tn = 30.0, wn = 2 * kPi / tn, p2 = 0.02, a0 = 2.0, dt = tn / 400.0;
  const auto x = rk4_decay(wn, 0.0, p2, a0, dt, 25 * tn);
  DecayOptions o;
  o.equilibrium = 0.0;
  const auto r = analyse_decay(x, dt, o);
  ASSERT_GE(r.cycles_used, 30u);
  double worst = 0.0;
  for (const auto& c : r.cycles) {
    const double step = 1.0 / c.amplitude_end - 1.0 / c.amplitude_start;
    worst = std::max(worst, std::abs(step / (8.0 * p2 / 3.0) - 1.0));
  }
  std::printf("quadratic: %zu cycles, max rel. error of the 1/a step %.2e; p2 %.5f (exact %.5f), zeta1 %.2e\n",
              r.cycles_used, worst, r.p2, p2, r.zeta1);
  EXPECT_LT(worst, 2e-3) << "1/a_{j+2} - 1/a_j = 8 p2 / 3";
  EXPECT_NEAR(r.p2, p2, 0.005 * p2);
  EXPECT_NEAR(r.zeta1, 0.0, 2e-4);
  EXPECT_GT(r.fit_r2, 0.999);
  // Envelope of the fit through the extremes.
  for (const auto& e : r.extrema) EXPECT_NEAR(decay_envelope(r, e.time), std::abs(e.value), 0.01 * std::abs(e.value));
}

TEST(DecayVerification, MixedDampingCoefficients) {
  const double tn = 20.0, wn = 2 * kPi / tn, zeta1 = 0.02, p1 = 2 * zeta1 * wn, p2 = 0.05, a0 = 1.0;
  const double dt = tn / 400.0;
  const auto x = rk4_decay(wn, p1, p2, a0, dt, 30 * tn);
  const auto r = analyse_decay(x, dt);  // equilibrium estimated
  std::printf("mixed: %zu cycles, p1 %.5f (exact %.5f), p2 %.5f (exact %.5f), x_e %.1e\n", r.cycles_used, r.p1, p1,
              r.p2, p2, r.equilibrium);
  EXPECT_NEAR(r.equilibrium, 0.0, 1e-4);
  EXPECT_NEAR(r.p1, p1, 0.02 * p1);
  EXPECT_NEAR(r.p2, p2, 0.015 * p2);
  EXPECT_NEAR(r.undamped_period, tn, 2e-3 * tn);
}
