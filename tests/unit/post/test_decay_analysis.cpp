// Unit tests of post/decay_analysis on exactly sampled damped oscillations.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coral/post/decay_analysis.hpp"

using namespace coral::post;

namespace {
constexpr double kPi = 3.14159265358979323846;

/// Linear oscillator released from rest at x0 about xe: exact solution sampled at dt.
std::vector<double> linear_decay(double tn, double zeta, double x0, double xe, double dt, double duration) {
  const double wn = 2.0 * kPi / tn, wd = wn * std::sqrt(1.0 - zeta * zeta);
  std::vector<double> x(static_cast<size_t>(duration / dt) + 1);
  for (size_t j = 0; j < x.size(); ++j) {
    const double t = j * dt;
    x[j] = xe + x0 * std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta * wn / wd * std::sin(wd * t));
  }
  return x;
}
}  // namespace

TEST(DecayAnalysis, LinearOscillatorExactDamping) {
  // Tn = 28 s, zeta = 0.05, dt = Tn/56: every cycle gives zeta and Td = Tn / sqrt(1 - zeta^2).
  const double tn = 28.0, zeta = 0.05, dt = 0.5;
  const auto x = linear_decay(tn, zeta, 2.0, 0.0, dt, 400.0);
  DecayOptions o;
  o.equilibrium = 0.0;
  const auto r = analyse_decay(x, dt, o);
  const double td = tn / std::sqrt(1.0 - zeta * zeta);
  ASSERT_GE(r.cycles_used, 20u);
  for (const auto& c : r.cycles) {
    EXPECT_NEAR(c.damping_ratio, zeta, 2e-5) << "cycle at t = " << c.t_start;
    EXPECT_NEAR(c.period, td, 2e-4 * td) << "cycle at t = " << c.t_start;
  }
  EXPECT_NEAR(r.damping_ratio, zeta, 1e-5);
  EXPECT_NEAR(r.period, td, 5e-5 * td);
  EXPECT_NEAR(r.undamped_period, tn, 5e-5 * tn);
  EXPECT_NEAR(r.extrema[0].time, 0.0, 1e-9);
  EXPECT_NEAR(r.extrema[0].value, 2.0, 1e-12);
  EXPECT_NEAR(r.extrema[1].time, td / 2.0, 1e-3);
  // Linear damping: the zeta(A) line is flat, p1 = 2 zeta wn, p2 = 0.
  EXPECT_TRUE(r.fit_ok);
  EXPECT_NEAR(r.zeta1, zeta, 1e-4);
  EXPECT_NEAR(r.zeta2, 0.0, 1e-4);
  EXPECT_NEAR(r.p1, 2.0 * zeta * 2.0 * kPi / tn, 1e-4 * r.p1);
  // Envelope through the extremes.
  for (size_t j = 0; j < 10; ++j)
    EXPECT_NEAR(decay_envelope(r, r.extrema[j].time), std::abs(r.extrema[j].value), 2e-3 * std::abs(r.extrema[j].value))
        << "extreme " << j;
}

TEST(DecayAnalysis, EquilibriumEstimatedAndCyclesSelected) {
  // Decay about xe = -3.7 (not given) with half of the samples of the previous test's period.
  const double tn = 12.0, zeta = 0.02, dt = 0.25, xe = -3.7;
  const auto x = linear_decay(tn, zeta, 0.8, xe, dt, 200.0);
  DecayOptions o;
  o.skip_cycles = 2;
  o.max_cycles = 10;
  const auto r = analyse_decay(x, dt, o);
  EXPECT_NEAR(r.equilibrium, xe, 1e-5);
  EXPECT_EQ(r.cycles_used, 10u);
  EXPECT_FALSE(r.cycles[0].used);
  EXPECT_TRUE(r.cycles[2].used);
  EXPECT_NEAR(r.damping_ratio, zeta, 2e-5);
  EXPECT_NEAR(r.undamped_period, tn, 2e-4 * tn);
  EXPECT_EQ(r.cycles[0].polarity, 1);
  EXPECT_EQ(r.cycles[1].polarity, -1);
}

TEST(DecayAnalysis, NoiseFloorAndBadInput) {
  // A strongly damped record drops below 1 % after a few cycles: the analysis stops there.
  const auto x = linear_decay(10.0, 0.15, 1.0, 0.0, 0.1, 200.0);
  DecayOptions o;
  o.equilibrium = 0.0;
  const auto r = analyse_decay(x, 0.1, o);
  for (const auto& e : r.extrema) EXPECT_GE(std::abs(e.value), 0.01) << "at t = " << e.time;
  EXPECT_NEAR(r.damping_ratio, 0.15, 1e-4);
  std::vector<double> flat(50, 1.0);
  const auto f = analyse_decay(flat, 0.1, o);
  EXPECT_TRUE(std::isnan(f.period));
  EXPECT_FALSE(f.note.empty());
  EXPECT_THROW(analyse_decay(flat, 0.0), std::invalid_argument);
  o.min_amplitude_ratio = 1.0;
  EXPECT_THROW(analyse_decay(x, 0.1, o), std::invalid_argument);
}

TEST(DecayAnalysis, DriftCorrectionRemovesASlowMode) {
  // Pitch-like decay (Tn = 56 s, zeta = 0.015) on top of a slow surge-like mode (267 s, 40 % of the
  // amplitude, zeta = 0.02): without the correction the per-cycle damping scatters; with it the
  // mean damping is within 5 % and the period within 0.5 %.
  const double dt = 0.25;
  auto fast = linear_decay(56.0, 0.015, 2.0, 0.0, dt, 500.0);
  const auto slow = linear_decay(267.0, 0.02, 0.8, 0.0, dt, 500.0);
  for (size_t j = 0; j < fast.size(); ++j) fast[j] += slow[j];
  DecayOptions o;
  o.equilibrium = 0.0;
  const auto raw = analyse_decay(fast, dt, o);
  o.drift_correction = true;
  const auto r = analyse_decay(fast, dt, o);
  const double td = 56.0 / std::sqrt(1.0 - 0.015 * 0.015);
  EXPECT_NEAR(r.damping_ratio, 0.015, 0.05 * 0.015) << "uncorrected " << raw.damping_ratio;
  EXPECT_NEAR(r.period, td, 0.005 * td) << "uncorrected " << raw.period;
  EXPECT_LT(r.damping_std, 0.3 * raw.damping_std);
  std::printf("drift: zeta %.5f (raw %.5f, exact 0.015), Td %.3f s (raw %.3f, exact %.3f), std %.4f (raw %.4f)\n",
              r.damping_ratio, raw.damping_ratio, r.period, raw.period, td, r.damping_std, raw.damping_std);
  // A pure decay changes little: O((2 pi zeta)^2) (measured -1.5 % in zeta, -0.03 % in Tn at zeta = 0.05).
  const auto x = linear_decay(28.0, 0.05, 2.0, 0.0, 0.5, 400.0);
  const auto c = analyse_decay(x, 0.5, o);
  EXPECT_NEAR(c.damping_ratio, 0.05, 0.02 * 0.05);
  EXPECT_NEAR(c.undamped_period, 28.0, 5e-4 * 28.0);
}
