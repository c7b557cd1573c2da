// Verification of the brute-force random-sea 1-DOF simulator (tests/support/random_sea_1dof.hpp)
// against the frequency-domain variance int |H_x|^2 S d omega.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <complex>

#include "coral/core/types.hpp"
#include "coral/env/wave_spectrum.hpp"
#include "random_sea_1dof.hpp"

using namespace coral;
using coral::test::Oscillator1Dof;
using coral::test::RandomSeaSettings;

namespace {
// Oscillator: m = 1 kg, omega_n = 0.5 rad/s (Tn = 12.6 s), 5 % critical damping, excitation
// k exp(-omega^2 d / g) with d = 10 m (a heave-like force per unit wave amplitude), JONSWAP
// Hs = 6 m, Tp = 12 s, gamma = 3.3: the resonance sits just below the spectral peak.
const Oscillator1Dof kOsc{1.0, 2.0 * 0.05 * 0.5, 0.0, 0.25};
const auto kForce = [](double w) { return std::complex<double>(0.25 * std::exp(-w * w * 10.0 / kStandardGravity), 0.0); };

RandomSeaSettings settings(std::uint64_t seed) {
  RandomSeaSettings s;
  s.duration = 10800.0;
  s.transient = 600.0;
  s.dt = 0.2;
  s.omega_min = 0.2;
  s.omega_max = 1.6;
  s.seed = seed;
  return s;
}

/// Frequency-domain reference int_{omega_min}^{omega_max} omega^(2p) |H_x|^2 S d omega (Simpson, 1e5 intervals).
double fd_variance(const Oscillator1Dof& osc, const env::WaveSpectrum& sp, const RandomSeaSettings& s, int p) {
  const int m = 100000;
  const double h = (s.omega_max - s.omega_min) / m;
  double sum = 0.0;
  for (int i = 0; i <= m; ++i) {
    const double w = s.omega_min + i * h;
    const double f = std::pow(w, 2 * p) * std::norm(coral::test::displacement_rao(osc, kForce, w)) * sp.density(w);
    sum += f * ((i == 0 || i == m) ? 1.0 : (i % 2 ? 4.0 : 2.0));
  }
  return sum * h / 3.0;
}
}  // namespace

TEST(RandomSea1Dof, LinearSigmaMatchesFrequencyDomainOverFiveSeeds) {
  env::JonswapSpectrum js(6.0, 12.0, 3.3);
  const RandomSeaSettings s0 = settings(1);
  const double sx_ref = std::sqrt(fd_variance(kOsc, js, s0, 0));
  const double sv_ref = std::sqrt(fd_variance(kOsc, js, s0, 1));
  // Standard error of a 3-hour estimate of sigma_x for a Gaussian record (random amplitudes):
  // 0.5 sqrt(sum c_n^2) / sum c_n. Deterministic amplitudes + one full record period remove
  // this amplitude sampling error (Parseval), so each seed must agree far more tightly.
  const double se = 0.5 * coral::test::discrete_variance_rel_std(kOsc, kForce, js, s0);
  std::printf("sigma_x (frequency domain) = %.6f m, sigma_v = %.6f m/s; Gaussian 3-h SE of sigma_x = %.2f %%\n", sx_ref,
              sv_ref, 100.0 * se);
  double mean = 0.0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const auto r = coral::test::simulate_random_sea_1dof(kOsc, kForce, js, settings(seed));
    std::printf("seed %d: sigma_x = %.6f (%+.3f %%), sigma_v = %.6f (%+.3f %%), %zu components\n", int(seed),
                r.sigma_x, 100.0 * (r.sigma_x / sx_ref - 1.0), r.sigma_v, 100.0 * (r.sigma_v / sv_ref - 1.0),
                r.components);
    EXPECT_NEAR(r.sigma_x, sx_ref, 0.2 * se * sx_ref) << "seed " << seed << " (deterministic amplitudes)";
    EXPECT_NEAR(r.sigma_x, sx_ref, 5e-3 * sx_ref) << "seed " << seed;
    EXPECT_NEAR(r.sigma_v, sv_ref, 5e-3 * sv_ref) << "seed " << seed;
    EXPECT_NEAR(r.mean_x, 0.0, 1e-2 * sx_ref) << "seed " << seed;
    mean += r.sigma_x / 5.0;
  }
  EXPECT_NEAR(mean, sx_ref, se / std::sqrt(5.0) * sx_ref) << "5-seed mean within one standard error";
}

TEST(RandomSea1Dof, RandomAmplitudesScatterLikeTheStatedStandardError) {
  env::JonswapSpectrum js(6.0, 12.0, 3.3);
  RandomSeaSettings s = settings(11);
  s.random_amplitudes = true;
  const double sx_ref = std::sqrt(fd_variance(kOsc, js, s, 0));
  const double se = 0.5 * coral::test::discrete_variance_rel_std(kOsc, kForce, js, s);
  double mean = 0.0, sq = 0.0;
  for (std::uint64_t seed = 11; seed <= 15; ++seed) {
    s.seed = seed;
    const double e = coral::test::simulate_random_sea_1dof(kOsc, kForce, js, s).sigma_x / sx_ref - 1.0;
    std::printf("random amplitudes, seed %d: sigma_x error %+.2f %% (SE %.2f %%)\n", int(seed), 100 * e, 100 * se);
    EXPECT_LT(std::abs(e), 4.0 * se) << "seed " << seed << ": more than 4 standard errors";
    mean += e / 5.0;
    sq += e * e / 5.0;
  }
  EXPECT_LT(std::abs(mean), 3.0 * se / std::sqrt(5.0)) << "5-seed mean error vs 3 SE/sqrt(5)";
}

TEST(RandomSea1Dof, ThreeHourRunIsFast) {
  env::JonswapSpectrum js(6.0, 12.0, 3.3);
  RandomSeaSettings s = settings(3);
  s.dt = 0.1;
  s.omega_min = 0.3;
  s.omega_max = 0.9;  // ~1030 components, 3 h + 600 s at dt = 0.1 s
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = coral::test::simulate_random_sea_1dof(kOsc, kForce, js, s);
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("3-hour run: %zu components, %zu RK4 steps, %.3f s wall\n", r.components, r.steps, sec);
  EXPECT_LT(sec, 2.0) << "target < 1 s on an idle core";
  EXPECT_NEAR(r.sigma_x, std::sqrt(fd_variance(kOsc, js, s, 0)), 5e-3 * r.sigma_x);
}

TEST(RandomSea1Dof, QuadraticDampingMatchesStochasticLinearisation) {
  // b_eq = b1 + sqrt(8/pi) b2 sigma_v (Gaussian velocity; e.g. Borgman 1967) iterated to a fixed point.
  env::JonswapSpectrum js(6.0, 12.0, 3.3);
  Oscillator1Dof osc = kOsc;
  osc.b2 = 0.1;
  const RandomSeaSettings s = settings(5);
  Oscillator1Dof lin = kOsc;
  for (int it = 0; it < 50; ++it) lin.b1 = kOsc.b1 + std::sqrt(8.0 / kPi) * osc.b2 * std::sqrt(fd_variance(lin, js, s, 1));
  const double sx_lin = std::sqrt(fd_variance(lin, js, s, 0));
  const auto r = coral::test::simulate_random_sea_1dof(osc, kForce, js, s);
  std::printf("b2 = %.2f: b_eq = %.4f, sigma_x sim %.5f vs linearised %.5f (%+.2f %%)\n", osc.b2, lin.b1, r.sigma_x, sx_lin,
              100.0 * (r.sigma_x / sx_lin - 1.0));
  EXPECT_LT(r.sigma_x, std::sqrt(fd_variance(kOsc, js, s, 0))) << "quadratic damping reduces the response";
  EXPECT_NEAR(r.sigma_x, sx_lin, 0.05 * sx_lin) << "stochastic linearisation within 5 %";
}
