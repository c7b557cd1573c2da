// Unit tests of post/welch and post/time_statistics.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "coral/post/time_statistics.hpp"
#include "coral/post/welch.hpp"

using namespace coral::post;

namespace {
constexpr double kPi = 3.14159265358979323846;
std::vector<double> white_noise(size_t n, double sigma, unsigned seed) {
  std::mt19937_64 e(seed);
  std::normal_distribution<double> d(0.0, sigma);
  std::vector<double> x(n);
  for (auto& v : x) v = d(e);
  return x;
}
}  // namespace

TEST(Welch, HannFiftyPercentDegreesOfFreedom) {
  std::vector<double> w(256);
  for (size_t t = 0; t < w.size(); ++t) w[t] = std::pow(std::sin(kPi * t / 256.0), 2);
  for (size_t k : {1u, 2u, 10u, 55u}) {
    const double expected = 36.0 * k * k / (19.0 * k - 1.0);
    EXPECT_NEAR(welch_dof(w, 128, k), expected, 1e-12 * expected) << "K = " << k;
  }
  // chi-square 90 % quantiles for nu = 10: 3.9403, 18.307
  const auto [lo, hi] = chi_square_band(10.0, 0.9);
  EXPECT_NEAR(lo * 10.0, 3.94030, 1e-4);
  EXPECT_NEAR(hi * 10.0, 18.3070, 1e-3);
}

TEST(Welch, WhiteNoiseLevelAndParseval) {
  const double dt = 0.1, sigma = 2.0;
  const auto x = white_noise(1 << 16, sigma, 1);
  WelchOptions o;
  o.segment_length = 256;
  const auto s = welch(x, dt, o);
  EXPECT_EQ(s.segments, 511u);
  // flat one-sided level S = sigma^2 dt / pi over [0, pi/dt]
  const double level = sigma * sigma * dt / kPi;
  double mean = 0.0, integral = 0.0;
  for (size_t k = 1; k + 1 < s.density.size(); ++k) {
    mean += s.density[k];
    integral += s.density[k] * s.d_omega;
  }
  mean /= s.density.size() - 2;
  EXPECT_NEAR(mean, level, 0.01 * level);
  EXPECT_NEAR(integral, sigma * sigma, 0.02 * sigma * sigma) << "Parseval";
  // interior bins inside the 90 % band: expect 90 % +- 3 binomial standard errors
  const auto [lo, hi] = chi_square_band(s.dof, 0.9);
  size_t inside = 0, n = 0;
  for (size_t k = 1; k + 1 < s.density.size(); ++k, ++n) inside += s.density[k] >= lo * level && s.density[k] <= hi * level;
  const double frac = static_cast<double>(inside) / n;
  EXPECT_NEAR(frac, 0.9, 3.0 * std::sqrt(0.09 / n)) << "fraction inside " << frac << " of " << n << " bins";
}

TEST(Welch, SineAmplitudeAndPeakFrequency) {
  const double dt = 0.05, w0 = 2.0 * kPi * 16.0 / (512 * dt);  // on a bin of L = 512
  std::vector<double> x(8192);
  for (size_t j = 0; j < x.size(); ++j) x[j] = 3.0 * std::cos(w0 * j * dt + 0.3);
  WelchOptions o;
  o.segment_length = 512;
  const auto s = welch(x, dt, o);
  size_t peak = 0;
  double total = 0.0;
  for (size_t k = 0; k < s.density.size(); ++k) {
    if (s.density[k] > s.density[peak]) peak = k;
    total += s.density[k] * s.d_omega;
  }
  EXPECT_NEAR(s.omega[peak], w0, 1e-12);
  EXPECT_NEAR(total, 4.5, 1e-9) << "variance a^2/2 of a sine on a bin";
  EXPECT_THROW(welch(std::vector<double>(100, 0.0), dt, o), std::invalid_argument);
}

TEST(TimeStatistics, GaussianWhiteNoiseMomentsAndErrors) {
  const size_t n = 100000;
  const auto x = white_noise(n, 1.5, 2);
  const auto s = time_statistics(x);
  EXPECT_NEAR(s.skewness, 0.0, 4.0 * std::sqrt(6.0 / n));
  EXPECT_NEAR(s.kurtosis, 3.0, 4.0 * std::sqrt(24.0 / n));
  EXPECT_NEAR(s.std, 1.5, 4.0 * 1.5 / std::sqrt(2.0 * n));
  // white noise: the correlated-sample errors reduce to the i.i.d. ones
  EXPECT_NEAR(s.se_skewness, std::sqrt(6.0 / n), 0.05 * std::sqrt(6.0 / n));
  EXPECT_NEAR(s.se_kurtosis, std::sqrt(24.0 / n), 0.05 * std::sqrt(24.0 / n));
  EXPECT_NEAR(s.se_mean, 1.5 / std::sqrt(n), 0.5 * 1.5 / std::sqrt(n)) << "R1 is noisy by construction";
}

TEST(TimeStatistics, CorrelationSumsOfASine) {
  // a sine has rho_k = cos(w k dt): R3 small (odd powers cancel), R4 = 1 + 2 sum cos^4 ~ 3/4 K
  std::vector<double> x(20000);
  for (size_t j = 0; j < x.size(); ++j) x[j] = std::sin(2.0 * kPi * j / 100.0);  // 200 whole periods
  const auto s = time_statistics(x);
  EXPECT_NEAR(s.skewness, 0.0, 1e-9);
  EXPECT_NEAR(s.kurtosis, 1.5, 1e-9) << "kurtosis of a sine";
  EXPECT_GT(s.correlation_sums[3], 100.0);
  EXPECT_NEAR(zero_upcrossing_period(x, 1.0), 100.0, 1e-6);
}
