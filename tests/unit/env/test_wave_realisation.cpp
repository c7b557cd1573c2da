// Unit tests of env/wave_realisation: grids, amplitudes, seeds, directions, wave numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "coral/env/airy.hpp"
#include "coral/env/wave_realisation.hpp"

using namespace coral;
using namespace coral::env;

namespace {
const JonswapSpectrum kSea(12.19, 14.0, 2.4);  // seed spar 100-year sea state
WaveGridOptions grid(WaveGridMethod m, size_t n = 0, double duration = 3600.0, std::uint64_t seed = 7) {
  WaveGridOptions o;
  o.method = m;
  o.n = n;
  o.duration = duration;
  o.seed = seed;
  return o;
}
}  // namespace

TEST(WaveGrid, MethodSpellingsRoundTrip) {
  for (auto m : {WaveGridMethod::record_length, WaveGridMethod::equal_energy, WaveGridMethod::jittered})
    EXPECT_EQ(parse_wave_grid_method(to_string(m)), m);
  EXPECT_THROW(parse_wave_grid_method("uniform"), std::invalid_argument);
}

TEST(WaveGrid, RecordLengthFrequenciesAreMultiplesOfTwoPiOverT) {
  const auto c = make_wave_components(kSea, DirectionalSpreading::none(0.0), grid(WaveGridMethod::record_length), 914.4);
  const double dw = kTwoPi / 3600.0;
  ASSERT_TRUE(c.record_length);
  EXPECT_DOUBLE_EQ(c.grid_step, dw);
  // all n with 0.2 <= n dw <= 2.5: n = 115 .. 1432
  ASSERT_EQ(c.size(), 1432u - 115u + 1u);
  EXPECT_EQ(c.index.front(), 115);
  EXPECT_EQ(c.index.back(), 1432);
  for (size_t k = 0; k < c.size(); ++k) {
    EXPECT_DOUBLE_EQ(c.omega[k], static_cast<double>(c.index[k]) * dw);
    EXPECT_NEAR(c.amplitude[k], std::sqrt(2.0 * kSea.density(c.omega[k]) * dw), 1e-15);
  }
  // variance of the discrete sea vs the band energy of the spectrum (midpoint-type sum, dw = 1.7e-3)
  const double band = kSea.cumulative(2.5) - kSea.cumulative(0.2);
  EXPECT_NEAR(c.variance(), band, 1e-4 * band) << "sum a^2/2 " << c.variance() << " vs band energy " << band;
}

TEST(WaveGrid, SameSeedSameSeaOtherSeedOtherPhases) {
  const auto sp = DirectionalSpreading::cos2s(0.3, 10.0);
  auto o = grid(WaveGridMethod::record_length);
  const auto a = make_wave_components(kSea, sp, o, 914.4);
  const auto b = make_wave_components(kSea, sp, o, 914.4);
  EXPECT_EQ(a.phase, b.phase);
  EXPECT_EQ(a.heading, b.heading);
  o.seed = 8;
  const auto c = make_wave_components(kSea, sp, o, 914.4);
  size_t same = 0;
  for (size_t k = 0; k < a.size(); ++k) same += a.phase[k] == c.phase[k];
  EXPECT_EQ(same, 0u);
  // phases uniform on [0, 2 pi): mean of cos and sin ~ 0 within 4 / sqrt(2 N)
  double sc = 0, ss = 0;
  for (double p : a.phase) {
    EXPECT_GE(p, 0.0);
    EXPECT_LT(p, kTwoPi);
    sc += std::cos(p);
    ss += std::sin(p);
  }
  const double n = static_cast<double>(a.size()), tol = 4.0 / std::sqrt(2.0 * n);
  EXPECT_NEAR(sc / n, 0.0, tol);
  EXPECT_NEAR(ss / n, 0.0, tol);
}

TEST(WaveGrid, UniformStreamIsPinned) {
  // u = (x >> 11) 2^-53 of std::mt19937_64 (whose 10000th output for the default seed is fixed by the standard)
  std::mt19937_64 e;
  e.discard(9999);
  const auto x = e();
  EXPECT_EQ(x, 9981545732273789042ULL);
  UniformStream u(5489u);
  for (int i = 0; i < 9999; ++i) u.next();
  EXPECT_DOUBLE_EQ(u.next(), static_cast<double>(x >> 11) * 0x1.0p-53);
}

TEST(WaveGrid, EqualEnergyComponentsShareTheBandEnergy) {
  const size_t n = 200;
  const auto c = make_wave_components(kSea, DirectionalSpreading::none(0.0), grid(WaveGridMethod::equal_energy, n), 914.4);
  ASSERT_EQ(c.size(), n);
  EXPECT_FALSE(c.record_length);
  const double e0 = kSea.cumulative(0.2), band = kSea.cumulative(2.5) - e0;
  for (size_t k = 0; k < n; ++k) {
    EXPECT_NEAR(c.amplitude[k], std::sqrt(2.0 * band / n), 1e-10 * std::sqrt(2.0 * band / n));
    // the component sits at the energy midpoint of its band
    EXPECT_NEAR(kSea.cumulative(c.omega[k]) - e0, band * (k + 0.5) / n, 1e-10 * band) << "component " << k;
    if (k > 0) {
      EXPECT_GT(c.omega[k], c.omega[k - 1]);
    }
  }
  double width = std::accumulate(c.d_omega.begin(), c.d_omega.end(), 0.0);
  EXPECT_NEAR(width, 2.3, 1e-12);
  EXPECT_NEAR(c.variance(), band, 1e-10 * band);
}

TEST(WaveGrid, JitteredFrequenciesStayInTheirBins) {
  const size_t n = 300;
  const auto c = make_wave_components(kSea, DirectionalSpreading::none(0.0), grid(WaveGridMethod::jittered, n), 914.4);
  const double w = 2.3 / n;
  for (size_t k = 0; k < n; ++k) {
    EXPECT_GE(c.omega[k], 0.2 + k * w - 1e-12);
    EXPECT_LE(c.omega[k], 0.2 + (k + 1) * w + 1e-12);
    EXPECT_NEAR(c.amplitude[k], std::sqrt(2.0 * kSea.density(c.omega[k]) * w), 1e-15);
  }
}

TEST(WaveGrid, RayleighAmplitudesHaveTheTargetMeanSquare) {
  auto o = grid(WaveGridMethod::record_length, 0, 10800.0);
  o.rayleigh_amplitudes = true;
  const auto c = make_wave_components(kSea, DirectionalSpreading::none(0.0), o, 914.4);
  // a^2 / (2 S d omega) is exponential with mean 1 and std 1: sample mean within 4 / sqrt(N)
  double sum = 0.0, sum2 = 0.0;
  size_t n = 0;
  for (size_t k = 0; k < c.size(); ++k) {
    const double m = 2.0 * kSea.density(c.omega[k]) * c.d_omega[k];
    if (m < 1e-12) continue;
    const double r = c.amplitude[k] * c.amplitude[k] / m;
    sum += r;
    sum2 += r * r;
    ++n;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 1.0, 4.0 / std::sqrt(n)) << n << " components";
  EXPECT_NEAR(var, 1.0, 0.25) << "variance of an Exp(1) variable is 1";
}

TEST(WaveGrid, SingleSummationDirectionsFollowTheSpreading) {
  const double s = 10.0, theta0 = 0.5;
  const auto c = make_wave_components(kSea, DirectionalSpreading::cos2s(theta0, s),
                                      grid(WaveGridMethod::record_length, 0, 10800.0), 914.4);
  // cos-2s: E[cos(theta - theta0)] = s / (s + 1), E[sin(theta - theta0)] = 0
  double mc = 0, ms = 0, mc2 = 0;
  for (double th : c.heading) {
    mc += std::cos(th - theta0);
    ms += std::sin(th - theta0);
    mc2 += std::pow(std::cos(th - theta0), 2);
  }
  const double n = static_cast<double>(c.size());
  mc /= n;
  ms /= n;
  const double sd = std::sqrt(mc2 / n - mc * mc);
  EXPECT_NEAR(mc, s / (s + 1.0), 4.0 * sd / std::sqrt(n)) << "mean resultant length";
  EXPECT_NEAR(ms, 0.0, 4.0 / std::sqrt(n));
  // inverse-CDF draw: u = 1/2 gives the mean direction, the draw is monotone in u
  const auto sp = DirectionalSpreading::cos2s(theta0, s);
  EXPECT_NEAR(draw_direction(sp, 1.0, 0.5), theta0, 1e-3);
  EXPECT_LT(draw_direction(sp, 1.0, 0.2), draw_direction(sp, 1.0, 0.3));
  EXPECT_EQ(draw_direction(DirectionalSpreading::none(0.7), 1.0, 0.9), 0.7);
  // no spreading: every component along the heading
  const auto d = make_wave_components(kSea, DirectionalSpreading::none(0.25), grid(WaveGridMethod::record_length), 914.4);
  for (double th : d.heading) EXPECT_EQ(th, 0.25);
}

TEST(WaveGrid, WaveNumbersSolveTheDispersionRelation) {
  const double h = 100.0;
  const auto c = make_wave_components(kSea, DirectionalSpreading::none(0.0), grid(WaveGridMethod::equal_energy, 50), h);
  for (size_t k = 0; k < c.size(); ++k)
    EXPECT_NEAR(kStandardGravity * c.wave_number[k] * std::tanh(c.wave_number[k] * h), c.omega[k] * c.omega[k],
                1e-12 * c.omega[k] * c.omega[k]);
}

TEST(WaveGrid, RegularAndCalmSeas) {
  const RegularWave r(10.0, 12.0);
  const auto c = make_wave_components(r, DirectionalSpreading::none(0.1), grid(WaveGridMethod::record_length, 0, 1200.0), 0.0);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_DOUBLE_EQ(c.amplitude[0], 5.0);
  EXPECT_DOUBLE_EQ(c.heading[0], 0.1);
  EXPECT_TRUE(c.record_length) << "T = 1200 s holds 100 periods of 12 s";
  EXPECT_EQ(c.index[0], 100);
  EXPECT_NEAR(std::abs(c.complex_amplitude(0)), 5.0, 1e-15);
  EXPECT_TRUE(make_wave_components(NoWaves(), DirectionalSpreading::none(0.0), grid(WaveGridMethod::record_length), 0.0).empty());
}

TEST(WaveGrid, BadOptionsAreRejected) {
  const auto none = DirectionalSpreading::none(0.0);
  EXPECT_THROW(make_wave_components(kSea, none, grid(WaveGridMethod::equal_energy, 0), 100.0), std::invalid_argument);
  EXPECT_THROW(make_wave_components(kSea, none, grid(WaveGridMethod::record_length, 0, -1.0), 100.0), std::invalid_argument);
  auto o = grid(WaveGridMethod::record_length, 0, 10.0);  // d omega = 0.63: nothing in [0.2, 0.5]
  o.omega_max = 0.5;
  EXPECT_THROW(make_wave_components(kSea, none, o, 100.0), std::invalid_argument);
}
