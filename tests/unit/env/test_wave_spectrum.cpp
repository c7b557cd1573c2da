// Unit tests of env/wave_spectrum and env/spectral_moments: API behaviour, tables, regular waves,
// validation. (The accuracy study of JONSWAP/PM is in tests/verification/test_spectra.cpp.)
#include <gtest/gtest.h>

#include <cmath>

#include "coral/core/types.hpp"
#include "coral/env/spectral_moments.hpp"
#include "coral/env/wave_spectrum.hpp"

using namespace coral;
using namespace coral::env;

namespace {
WaveSpectrumSpec spec_of(WaveSpectrumType type, double a = 0.0, double b = 0.0, double gamma = 3.3) {
  WaveSpectrumSpec s;
  s.type = type;
  if (type == WaveSpectrumType::regular) {
    s.height = a;
    s.period = b;
  } else {
    s.hs = a;
    s.tp = b;
  }
  s.gamma = gamma;
  return s;
}
}  // namespace

TEST(WaveSpectrumType, SpellingsRoundTrip) {
  for (auto t : {WaveSpectrumType::jonswap, WaveSpectrumType::pierson_moskowitz, WaveSpectrumType::table,
                 WaveSpectrumType::regular, WaveSpectrumType::none}) {
    auto back = parse_wave_spectrum_type(to_string(t));
    ASSERT_TRUE(back.has_value()) << to_string(t);
    EXPECT_EQ(*back, t) << to_string(t);
  }
  EXPECT_EQ(to_string(WaveSpectrumType::pierson_moskowitz), "pierson-moskowitz");
  EXPECT_FALSE(parse_wave_spectrum_type("JONSWAP").has_value());
}

TEST(WaveSpectrum, FactoryBuildsEachType) {
  WaveSpectrumSpec j = spec_of(WaveSpectrumType::jonswap, 12.19, 14.0, 2.4);
  auto sj = make_wave_spectrum(j);
  EXPECT_EQ(sj->type(), WaveSpectrumType::jonswap);
  EXPECT_EQ(sj->describe(), "jonswap Hs=12.19 m Tp=14 s gamma=2.4");
  EXPECT_NEAR(sj->hs(), 12.19, 1e-15);
  EXPECT_NEAR(sj->omega_peak(), kTwoPi / 14.0, 1e-15);

  WaveSpectrumSpec p = spec_of(WaveSpectrumType::pierson_moskowitz, 5.0, 10.0, 3.3);
  auto sp = make_wave_spectrum(p);  // gamma ignored for PM
  EXPECT_EQ(sp->type(), WaveSpectrumType::pierson_moskowitz);
  EXPECT_NEAR(dynamic_cast<JonswapSpectrum&>(*sp).gamma(), 1.0, 0.0);

  WaveSpectrumSpec r = spec_of(WaveSpectrumType::regular, 3.0, 8.0);
  auto sr = make_wave_spectrum(r);
  ASSERT_TRUE(sr->is_regular());
  auto lines = sr->lines();
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NEAR(lines[0].omega, kTwoPi / 8.0, 1e-15);
  EXPECT_NEAR(lines[0].amplitude, 1.5, 1e-15);
  EXPECT_NEAR(sr->moment(0), 3.0 * 3.0 / 8.0, 1e-15) << "regular wave variance H^2/8";
  EXPECT_NEAR(sr->moment(2), std::pow(kTwoPi / 8.0, 2) * 9.0 / 8.0, 1e-14);
  EXPECT_EQ(sr->density(kTwoPi / 8.0), 0.0);

  auto sn = make_wave_spectrum({});
  EXPECT_TRUE(sn->is_none());
  EXPECT_EQ(sn->moment(0), 0.0);
  EXPECT_TRUE(spectral_grid(*sn, 10).empty());
}

TEST(WaveSpectrum, FactoryRejectsBadInputWithKey) {
  WaveSpectrumSpec j = spec_of(WaveSpectrumType::jonswap, -1.0, 10.0);
  j.where = SourceLocation{"case.yaml", 12, "environment.sea_states[0].waves"};
  try {
    make_wave_spectrum(j);
    FAIL() << "negative hs accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "case.yaml:12: environment.sea_states[0].waves.hs: must be > 0 (got -1 m)");
  }
  j.hs = 2.0;
  j.gamma = 0.5;
  EXPECT_THROW(make_wave_spectrum(j), InputError);
  WaveSpectrumSpec t = spec_of(WaveSpectrumType::table);
  t.table_omega = {0.1, 0.3, 0.2};
  t.table_s = {0.0, 1.0, 0.0};
  EXPECT_THROW(make_wave_spectrum(t), InputError) << "descending omega";
  t.table_omega = {0.1, 0.2, 0.3};
  t.table_s = {0.0, -1.0, 0.0};
  EXPECT_THROW(make_wave_spectrum(t), InputError) << "negative S";
  t.table_s = {0.0, 1.0};
  EXPECT_THROW(make_wave_spectrum(t), InputError) << "length mismatch";
  WaveSpectrumSpec r = spec_of(WaveSpectrumType::regular, 2.0, 0.0);
  EXPECT_THROW(make_wave_spectrum(r), InputError);
}

TEST(TableSpectrum, InterpolatesAndIsZeroOutside) {
  TableSpectrum t({0.2, 0.4, 0.8}, {1.0, 3.0, 2.0});
  EXPECT_NEAR(t.density(0.3), 2.0, 1e-15);
  EXPECT_NEAR(t.density(0.6), 2.5, 1e-15);
  EXPECT_NEAR(t.density(0.8), 2.0, 1e-15);
  EXPECT_EQ(t.density(0.1), 0.0);
  EXPECT_EQ(t.density(0.81), 0.0);
  EXPECT_NEAR(t.tp(), kTwoPi / 0.4, 1e-14);
}

TEST(TableSpectrum, MomentsAreTrapezoidOnTableGrid) {
  const std::vector<double> w{0.3, 0.5, 0.6, 0.9, 1.4};
  const std::vector<double> s{0.0, 2.0, 4.0, 1.0, 0.2};
  TableSpectrum t(w, s);
  for (int n : {0, 1, 2, 4, -1}) {
    double hand = 0.0;  // trapezoid by hand
    for (size_t i = 1; i < w.size(); ++i)
      hand += 0.5 * (std::pow(w[i], n) * s[i] + std::pow(w[i - 1], n) * s[i - 1]) * (w[i] - w[i - 1]);
    EXPECT_NEAR(t.moment(n), hand, 1e-14 * hand) << "m" << n;
  }
  // m0 by hand: 0.2*1 + 0.1*3 + 0.3*2.5 + 0.5*0.6 = 1.55
  EXPECT_NEAR(t.moment(0), 1.55, 1e-14);
  EXPECT_NEAR(t.hs(), 4.0 * std::sqrt(1.55), 1e-13);
  EXPECT_NEAR(t.cumulative(10.0), 1.55, 1e-14);
  EXPECT_NEAR(t.cumulative(0.55), 0.2 + 0.5 * (2.0 + 3.0) * 0.05, 1e-14);
  const SpectralMoments m = spectral_moments(t);
  EXPECT_NEAR(m.tz, kTwoPi * std::sqrt(t.moment(0) / t.moment(2)), 1e-12);
  EXPECT_NEAR(m.tm01, kTwoPi * t.moment(0) / t.moment(1), 1e-12);
  // Same numbers from the arrays.
  const SpectralMoments a = spectral_moments(w, s);
  EXPECT_NEAR(a.m2, t.moment(2), 1e-15);
  EXPECT_NEAR(a.tp, kTwoPi / 0.6, 1e-14);
  EXPECT_NEAR(a.hs, t.hs(), 1e-14);
}

TEST(SpectralMoments, SampledRejectsBadGrids) {
  std::vector<double> w{0.1, 0.2}, s{1.0};
  EXPECT_THROW(spectral_moments(w, s), std::invalid_argument);
  std::vector<double> w2{0.2, 0.1}, s2{1.0, 1.0};
  EXPECT_THROW(spectral_moments(w2, s2), std::invalid_argument);
}

TEST(EnergyRange, PiersonMoskowitzMatchesClosedFormQuantiles) {
  // PM cumulative: E(omega)/m0 = exp(-1.25 (omega_p/omega)^4)  =>  omega_q = omega_p (1.25 / -ln q)^(1/4).
  JonswapSpectrum pm(4.0, 9.0, 1.0);
  const double f = 1e-4, wp = kTwoPi / 9.0;
  const FrequencyRange r = energy_range(pm, f);
  const double lo = wp * std::pow(1.25 / -std::log(0.5 * f), 0.25);
  const double hi = wp * std::pow(1.25 / -std::log1p(-0.5 * f), 0.25);
  EXPECT_NEAR(r.omega_min, lo, 1e-9 * lo);
  EXPECT_NEAR(r.omega_max, hi, 1e-9 * hi);
}

TEST(EnergyRange, JonswapAndTableHoldAllButTheFraction) {
  JonswapSpectrum js(8.0, 12.0, 3.3);
  const FrequencyRange r = energy_range(js, 1e-4);
  const double m0 = js.moment(0);
  EXPECT_NEAR(js.cumulative(r.omega_min) / m0, 0.5e-4, 1e-10);
  EXPECT_NEAR(js.cumulative(r.omega_max) / m0, 1.0 - 0.5e-4, 1e-10);
  EXPECT_NEAR(js.cumulative(1e3), m0, 1e-12 * m0) << "cumulative(inf) = m0";
  const auto g = spectral_grid(js, 400);
  ASSERT_EQ(g.size(), 400u);
  EXPECT_NEAR(g.front(), r.omega_min, 1e-15);
  EXPECT_NEAR(g.back(), r.omega_max, 1e-12);
  TableSpectrum t({0.2, 0.4, 0.8}, {0.0, 3.0, 0.0});
  const FrequencyRange rt = energy_range(t, 0.02);
  EXPECT_NEAR(t.cumulative(rt.omega_min) / t.moment(0), 0.01, 1e-10);
  EXPECT_NEAR(t.cumulative(rt.omega_max) / t.moment(0), 0.99, 1e-10);
}
