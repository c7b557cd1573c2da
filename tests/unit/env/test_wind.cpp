// Unit tests of env/wind_spectrum, wind_profile, wind_realisation.
#include <gtest/gtest.h>

#include <cmath>

#include "coral/core/types.hpp"
#include "coral/env/wind_profile.hpp"
#include "coral/env/wind_realisation.hpp"
#include "coral/env/wind_spectrum.hpp"

using namespace coral;
using namespace coral::env;
using coral::kTwoPi;

TEST(WindSpectrum, ApiIntegratesToSigmaSquaredAndHasClosedFormArea) {
  const ApiWindSpectrum s(41.82, 10.0, 0.15 * 41.82 * std::pow(0.5, -0.125), 0.025);
  EXPECT_NEAR(s.peak_frequency_hz(), 0.025 * 41.82 / 10.0, 1e-15);
  // numeric integral of S (in log f) vs the closed-form cumulative
  double num = 0.0;
  const double a = std::log(1e-6), b = std::log(50.0);
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double f = std::exp(a + (i + 0.5) * (b - a) / n);
    num += s.density_hz(f) * f * (b - a) / n;
  }
  EXPECT_NEAR(num, s.cumulative_hz(50.0) - s.cumulative_hz(1e-6), 1e-7 * s.variance());
  EXPECT_NEAR(s.cumulative_hz(1e9), s.variance(), 1e-5 * s.variance());
  // closed-form inverse (eq. 3.20)
  for (double q : {0.1, 0.5, 0.9}) EXPECT_NEAR(s.cumulative_hz(s.inverse_cumulative_hz(q * s.variance(), 0, 0)), q * s.variance(), 1e-12 * s.variance());
  // S(omega) = S(f) / 2 pi
  EXPECT_NEAR(s.density(2.0), s.density_hz(2.0 / kTwoPi) / kTwoPi, 1e-15);
  EXPECT_THROW(ApiWindSpectrum(10.0, 10.0, 1.0, 0.5), std::invalid_argument);
}

TEST(WindSpectrum, ApiTurbulenceIntensity) {
  EXPECT_NEAR(api_turbulence_intensity(20.0), 0.15, 1e-15);
  EXPECT_NEAR(api_turbulence_intensity(10.0), 0.15 * std::pow(0.5, -0.125), 1e-15);
  EXPECT_NEAR(api_turbulence_intensity(80.0), 0.15 * std::pow(4.0, -0.275), 1e-15);
}

TEST(WindSpectrum, NpdFormulaAndVariance) {
  const double u0 = 30.0, z = 10.0;
  const NpdWindSpectrum s(u0, z);
  EXPECT_NEAR(s.density_hz(0.0), 320.0 * 9.0, 1e-9);
  const double f = 0.05, ft = 172.0 * f * std::pow(3.0, -0.75);
  EXPECT_NEAR(s.density_hz(f), 2880.0 / std::pow(1.0 + std::pow(ft, 0.468), 5.0 / (3.0 * 0.468)), 1e-9);
  // variance from the spectrum vs a brute-force log-f integral
  double num = 0.0;
  const double a = std::log(1e-9), b = std::log(1e9);
  const int n = 400000;
  for (int i = 0; i < n; ++i) {
    const double fi = std::exp(a + (i + 0.5) * (b - a) / n);
    num += s.density_hz(fi) * fi * (b - a) / n;
  }
  EXPECT_NEAR(s.variance(), num, 2e-4 * num);
  // the spectrum's own sigma / U vs the NPD turbulence-intensity formula: same order (~ 0.13)
  const double ti = std::sqrt(s.variance()) / s.mean_speed();
  EXPECT_NEAR(ti, npd_turbulence_intensity(u0, z), 0.3 * ti) << "spectrum TI " << ti;
  const double fp = s.peak_frequency_hz();
  EXPECT_GT(fp * s.density_hz(fp), fp * 1.05 * s.density_hz(fp * 1.05));
  EXPECT_GT(fp * s.density_hz(fp), fp / 1.05 * s.density_hz(fp / 1.05));
}

TEST(WindProfile, PowerLawAndNpdLogarithmic) {
  const auto p = WindProfile::power_law(41.82, 10.0);
  EXPECT_NEAR(p.speed(80.0), 41.82 * std::pow(8.0, 0.125), 1e-12);
  const auto n = WindProfile::npd(30.0, 10.0);
  const double c = 0.0573 * std::sqrt(1.0 + 0.15 * 30.0);
  EXPECT_NEAR(n.speed(50.0), 30.0 * (1.0 + c * std::log(5.0)), 1e-12);
  // from a speed at 50 m back to U0
  EXPECT_NEAR(npd_u0_from(n.speed(50.0), 50.0), 30.0, 1e-10);
  EXPECT_NEAR(WindProfile::npd(n.speed(50.0), 50.0).u10(), 30.0, 1e-10);
  EXPECT_THROW(p.speed(0.0), std::invalid_argument);
  EXPECT_EQ(parse_wind_profile_type(to_string(WindProfileType::npd_logarithmic)), WindProfileType::npd_logarithmic);
}

TEST(WindRealisation, EqualAreaBandsHoldEqualVariance) {
  const ApiWindSpectrum s(20.0, 10.0, 3.0, 0.025);
  WindGridOptions o;
  o.n = 400;
  o.f_min = 1e-3;
  o.f_max = 1.0;
  const auto c = make_wind_components(s, 20.0, o);
  ASSERT_EQ(c.size(), 400u);
  const double band = s.cumulative_hz(1.0) - s.cumulative_hz(1e-3);
  double f_lo = 1e-3;
  for (size_t k = 0; k < c.size(); ++k) {
    const double f_hi = f_lo + c.d_frequency[k];
    EXPECT_NEAR(s.cumulative_hz(f_hi) - s.cumulative_hz(f_lo), band / 400.0, 1e-9 * band) << k;
    EXPECT_NEAR(c.frequency[k], 0.5 * (f_lo + f_hi), 1e-15) << "eq. 3.22";
    EXPECT_NEAR(c.amplitude[k], std::sqrt(2.0 * s.density_hz(c.frequency[k]) * c.d_frequency[k]), 1e-14) << "eq. 3.23";
    f_lo = f_hi;
  }
  EXPECT_NEAR(f_lo, 1.0, 1e-12);
  EXPECT_NEAR(c.variance(), band, 0.01 * band) << "midpoint rule of eq. 3.23";
}

TEST(WindRealisation, UniformPeriodEdgesAreEquallySpacedInPeriod) {
  const ApiWindSpectrum s(20.0, 10.0, 3.0, 0.025);
  WindGridOptions o;
  o.method = WindDiscretisation::uniform_period;
  o.n = 100;
  o.f_min = 0.01;
  o.f_max = 0.5;
  const auto c = make_wind_components(s, 20.0, o);
  double f_lo = 0.01;
  const double dT = (100.0 - 2.0) / 100.0;
  for (size_t k = 0; k < c.size(); ++k) {
    const double f_hi = f_lo + c.d_frequency[k];
    EXPECT_NEAR(1.0 / f_lo - 1.0 / f_hi, dT, 1e-9) << k;
    f_lo = f_hi;
  }
}

TEST(WindRealisation, RecordHasTheMeanAndIsReproducible) {
  const ApiWindSpectrum s(20.0, 10.0, 3.0, 0.025);
  WindGridOptions o;
  o.n = 200;
  o.f_min = 1.0 / 600.0;
  o.seed = 4;
  const auto c = make_wind_components(s, 20.0, o);
  const auto v = wind_speed_record(c, 0.2, 6000);
  // oracle: plain cosines
  for (size_t j : {0u, 1u, 999u, 5999u}) {
    double x = 20.0;
    for (size_t k = 0; k < c.size(); ++k) x += c.amplitude[k] * std::cos(kTwoPi * c.frequency[k] * 0.2 * j + c.phase[k]);
    EXPECT_NEAR(v[j], x, 1e-9);
  }
  EXPECT_EQ(make_wind_components(s, 20.0, o).phase, c.phase);
  o.seed = 5;
  EXPECT_NE(make_wind_components(s, 20.0, o).phase, c.phase);
  EXPECT_EQ(parse_wind_discretisation("uniform-period"), WindDiscretisation::uniform_period);
  EXPECT_THROW(parse_wind_spectrum_type("kaimal"), std::invalid_argument);
}

TEST(WindRealisation, NpdEqualAreaBandsByNewton) {
  const NpdWindSpectrum s(41.82, 10.0);
  WindGridOptions o;
  o.n = 300;
  o.f_min = 1.0 / 3600.0;
  o.f_max = 1.0;
  const auto c = make_wind_components(s, s.mean_speed(), o);
  const double band = s.cumulative_hz(1.0) - s.cumulative_hz(o.f_min);
  double f_lo = o.f_min;
  for (size_t k = 0; k < c.size(); ++k) {
    const double f_hi = f_lo + c.d_frequency[k];
    EXPECT_NEAR(s.cumulative_hz(f_hi) - s.cumulative_hz(f_lo), band / 300.0, 1e-8 * band) << k;
    f_lo = f_hi;
  }
  EXPECT_NEAR(f_lo, 1.0, 1e-12);
}
