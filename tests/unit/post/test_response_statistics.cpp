// Unit tests of post/response_statistics.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "coral/core/types.hpp"
#include "coral/env/wave_spectrum.hpp"
#include "coral/post/response_statistics.hpp"

using namespace coral;
using namespace coral::post;

TEST(ResponseStatistics, NarrowBandGivesItsPeriod) {
  // Gaussian peak of width 0.002 rad/s about 0.8 rad/s, area 2.5: Tz -> 2 pi / 0.8, epsilon -> 0.
  const double w0 = 0.8, sd = 0.002, area = 2.5;
  std::vector<double> w, s;
  for (double x = w0 - 10 * sd; x <= w0 + 10 * sd; x += sd / 50) {
    w.push_back(x);
    s.push_back(area / (sd * std::sqrt(kTwoPi)) * std::exp(-0.5 * std::pow((x - w0) / sd, 2)));
  }
  const ResponseStatistics r = response_statistics(w, s);
  EXPECT_NEAR(r.m0, area, 1e-9 * area);
  EXPECT_NEAR(r.tz, kTwoPi / w0, 1e-5 * kTwoPi / w0);
  EXPECT_NEAR(r.tm01, kTwoPi / w0, 1e-5 * kTwoPi / w0);
  EXPECT_NEAR(r.tp, kTwoPi / w0, 1e-9);
  EXPECT_LT(r.bandwidth, 0.01);
  EXPECT_NEAR(r.sigma, std::sqrt(area), 1e-9);
  EXPECT_NEAR(r.significant_amplitude, 2.0 * std::sqrt(area), 1e-9);
  EXPECT_NEAR(r.significant_double_amplitude, 4.0 * std::sqrt(area), 1e-9);
}

TEST(ResponseStatistics, RayleighMpmFormula) {
  // sigma = 2, Tz = 10 s, 3 h: N = 1080, sqrt(2 ln 1080) = 3.73757..., MPM = 7.47514...
  EXPECT_NEAR(rayleigh_mpm(2.0, 10.0), 2.0 * std::sqrt(2.0 * std::log(1080.0)), 1e-13);
  EXPECT_NEAR(rayleigh_mpm(2.0, 10.0), 7.4751, 1e-4) << "hand value 2 sqrt(2 * 6.98472)";
  EXPECT_NEAR(rayleigh_mpm(1.0, 12.0, 3600.0), std::sqrt(2.0 * std::log(300.0)), 1e-13);
  EXPECT_TRUE(std::isnan(rayleigh_mpm(1.0, 100.0, 50.0))) << "N < 1";
  EXPECT_TRUE(std::isnan(rayleigh_mpm(1.0, std::numeric_limits<double>::infinity())));
  EXPECT_EQ(rayleigh_mpm(0.0, 10.0), 0.0);
}

TEST(ResponseStatistics, JonswapResponseVersusDirectNumbers) {
  // Response = wave elevation itself (|H| = 1), sampled on its energy range.
  env::JonswapSpectrum js(6.0, 11.0, 3.3);
  const auto w = env::spectral_grid(js, 3000);
  std::vector<double> s(w.size());
  for (size_t i = 0; i < w.size(); ++i) s[i] = js.density(w[i]);
  const ResponseStatistics r = response_statistics(w, s, 10800.0);
  double m0 = 0, m1 = 0, m2 = 0, m4 = 0;  // direct trapezoid sums
  for (size_t i = 1; i < w.size(); ++i) {
    const double dw = w[i] - w[i - 1];
    auto tr = [&](int n) { return 0.5 * dw * (std::pow(w[i], n) * s[i] + std::pow(w[i - 1], n) * s[i - 1]); };
    m0 += tr(0), m1 += tr(1), m2 += tr(2), m4 += tr(4);
  }
  EXPECT_NEAR(r.m0, m0, 1e-13 * m0);
  EXPECT_NEAR(r.m4, m4, 1e-13 * m4);
  EXPECT_NEAR(r.m0, (1.0 - 1e-4) * 36.0 / 16.0, 1e-6 * 36.0 / 16.0) << "grid holds 1 - 1e-4 of Hs^2/16";
  EXPECT_NEAR(r.significant_double_amplitude, 6.0, 1e-3) << "4 sigma = Hs";
  const double tz = kTwoPi * std::sqrt(m0 / m2);
  EXPECT_NEAR(r.tz, tz, 1e-12 * tz);
  EXPECT_NEAR(r.tm01, kTwoPi * m0 / m1, 1e-12);
  EXPECT_NEAR(r.bandwidth, std::sqrt(1.0 - m2 * m2 / (m0 * m4)), 1e-12);
  EXPECT_NEAR(r.cycles, 10800.0 / tz, 1e-9);
  EXPECT_NEAR(r.mpm, std::sqrt(m0) * std::sqrt(2.0 * std::log(10800.0 / tz)), 1e-12);
  // Tz of the truncated sample vs the exact JONSWAP Tz (m2 finite): within 0.5 %.
  const double tz_exact = kTwoPi * std::sqrt(js.moment(0) / js.moment(2));
  EXPECT_NEAR(r.tz, tz_exact, 5e-3 * tz_exact);
  EXPECT_NEAR(r.tp, 11.0, 0.01 * 11.0) << "grid-point peak";
  const auto named = named_values(r);
  ASSERT_EQ(named.size(), 14u);
  EXPECT_EQ(named.back().name, "mpm");
  EXPECT_EQ(named.back().value, r.mpm);
}

TEST(ResponseStatistics, ZeroResponseAndBadInput) {
  std::vector<double> w{0.1, 0.2, 0.3}, s{0.0, 0.0, 0.0};
  const ResponseStatistics r = response_statistics(w, s);
  EXPECT_EQ(r.sigma, 0.0);
  EXPECT_EQ(r.mpm, 0.0);
  EXPECT_TRUE(std::isnan(r.tz));
  std::vector<double> bad{0.0, -1.0, 0.0};
  EXPECT_THROW(response_statistics(w, bad), std::invalid_argument);
  EXPECT_THROW(response_statistics(w, std::vector<double>{1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(response_statistics(w, s, 0.0), std::invalid_argument);
}
