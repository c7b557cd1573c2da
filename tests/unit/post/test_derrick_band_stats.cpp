/// post::band_statistics (derrick_loads.hpp): band RMS about the mean and band peak periods of a
/// record made of a mean and three sines with whole periods in the record (analytic: RMS a/√2).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "coral/post/derrick_loads.hpp"

using namespace coral;
using namespace coral::post;

TEST(DerrickBandStatistics, RmsAboutTheMeanAndPeakPeriodPerBand) {
  const size_t n = 8000;
  const double dt = 0.05;  // 400 s: 2 periods of 200 s, 40 of 10 s, 125 of 3.2 s
  std::vector<double> x(n), y(n);
  for (size_t j = 0; j < n; ++j) {
    const double t = static_cast<double>(j) * dt;
    x[j] = -3.0 + 0.4 * std::sin(2 * kPi * t / 200.0) + 1.2 * std::sin(2 * kPi * t / 10.0 + 0.3) +
           0.05 * std::sin(2 * kPi * t / 3.2 + 1.0);
    y[j] = 0.9 * std::cos(2 * kPi * t / 10.0);  // second component of a vector record (wave band only)
  }
  BandSplitter s(n, dt, 25.0, 5.0);
  const BandStatistics a = band_statistics(s, x);
  std::printf("rms %.6f %.6f %.6f (expected %.6f %.6f %.6f), peaks %.3f %.3f %.3f s\n", a.rms[0], a.rms[1], a.rms[2],
              0.4 / std::sqrt(2.0), 1.2 / std::sqrt(2.0), 0.05 / std::sqrt(2.0), a.peak_period[0], a.peak_period[1],
              a.peak_period[2]);
  EXPECT_NEAR(a.rms[0], 0.4 / std::sqrt(2.0), 1e-10) << "the mean -3 must not enter the low-band RMS";
  EXPECT_NEAR(a.rms[1], 1.2 / std::sqrt(2.0), 1e-10);
  EXPECT_NEAR(a.rms[2], 0.05 / std::sqrt(2.0), 1e-10);
  EXPECT_NEAR(a.peak_period[0], 200.0, 1e-9);
  EXPECT_NEAR(a.peak_period[1], 10.0, 1e-9);
  EXPECT_NEAR(a.peak_period[2], 3.2, 1e-9);
  // vector record: RMS of |(x, y)| per band = √(a_x² + a_y²)/√2 in the wave band
  const BandStatistics v = band_statistics(s, x, y);
  EXPECT_NEAR(v.rms[1], std::hypot(1.2, 0.9) / std::sqrt(2.0), 1e-10);
  EXPECT_NEAR(v.rms[0], a.rms[0], 1e-10);
  EXPECT_NEAR(v.peak_period[1], 10.0, 1e-9);
}
