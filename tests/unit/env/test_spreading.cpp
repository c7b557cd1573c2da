// Unit tests of env/spreading: cos-2s normalisation, discretisation, Mitsuyasu s(f).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "coral/env/spreading.hpp"

using namespace coral;
using namespace coral::env;

namespace {
/// Midpoint rule over one period (spectrally accurate for smooth periodic integrands).
template <class F>
double circle_integral(F&& f, int n = 20000) {
  double s = 0.0;
  const double h = kTwoPi / n;
  for (int i = 0; i < n; ++i) s += f(-kPi + (i + 0.5) * h);
  return s * h;
}
}  // namespace

TEST(Cos2s, NormalisationClosedForms) {
  // s = 0: uniform 1/(2 pi); s = 1: cos^2(u/2) = (1 + cos u)/2 integrates to pi; s = 2: 3 pi / 4.
  EXPECT_NEAR(cos2s_normalisation(0.0), 1.0 / kTwoPi, 1e-15);
  EXPECT_NEAR(cos2s_normalisation(1.0), 1.0 / kPi, 1e-15);
  EXPECT_NEAR(cos2s_normalisation(2.0), 4.0 / (3.0 * kPi), 1e-15);
}

TEST(Cos2s, IntegratesToOneOverTheCircle) {
  for (double s : {0.0, 0.5, 1.0, 2.5, 10.0, 25.0, 75.0, 400.0}) {
    const double theta0 = 0.7;
    const double i = circle_integral([&](double t) { return cos2s_density(t, theta0, s); });
    EXPECT_NEAR(i, 1.0, 2e-9) << "s = " << s << " (non-integer s: kink at theta0 +- pi, O(h^2) midpoint rule)";
  }
}

TEST(Cos2s, MeanDirectionAndSpread) {
  // Circular moment int D(theta) exp(i(theta - theta0)) = s / (s + 1) (real): mean direction theta0.
  for (double s : {1.0, 10.0, 75.0}) {
    const double theta0 = -2.0;
    const std::complex<double> c(circle_integral([&](double t) { return cos2s_density(t, theta0, s) * std::cos(t); }),
                                 circle_integral([&](double t) { return cos2s_density(t, theta0, s) * std::sin(t); }));
    EXPECT_NEAR(std::arg(c), theta0, 1e-10) << "s = " << s;
    EXPECT_NEAR(std::abs(c), s / (s + 1.0), 1e-10) << "s = " << s;
  }
}

TEST(Cos2s, DiscreteWeightsSumToOneAndKeepTheMean) {
  const double theta0 = 30.0 * kDegToRad;
  for (double s : {1.0, 10.0, 75.0}) {
    auto d = DirectionalSpreading::cos2s(theta0, s);
    for (size_t n : {1u, 7u, 36u, 73u}) {
      const auto bins = d.discretise(n);
      ASSERT_EQ(bins.size(), n);
      double sum = 0.0;
      std::complex<double> c = 0.0;
      for (const auto& b : bins) {
        sum += b.weight;
        c += b.weight * std::polar(1.0, b.theta);
      }
      EXPECT_NEAR(sum, 1.0, 1e-14) << "s = " << s << ", n = " << n;
      EXPECT_NEAR(std::arg(c), theta0, 1e-12) << "s = " << s << ", n = " << n;
      if (n == 73) {
        // Bin-centre angles shift the resultant by the sinc factor of the bin width: |c| = s/(s+1) sinc(w/2).
        const double w = kTwoPi / n;
        EXPECT_NEAR(std::abs(c), s / (s + 1.0) * std::sin(0.5 * w) / (0.5 * w), 2e-4) << "s = " << s;
      }
    }
    const auto odd = d.discretise(9);
    EXPECT_NEAR(odd[4].theta, theta0, 1e-15) << "odd n has a bin on the mean direction";
  }
  // A +-90 deg sector: weights still sum to 1.
  const auto sector = DirectionalSpreading::cos2s(0.0, 2.0).discretise(12, 0.0, 0.5 * kPi);
  double sum = 0.0;
  for (const auto& b : sector) sum += b.weight;
  EXPECT_NEAR(sum, 1.0, 1e-14);
  EXPECT_NEAR(sector.front().theta, -0.5 * kPi + 0.5 * kPi / 12.0, 1e-15);
}

TEST(Mitsuyasu, ExponentAtPeakHalfAndDouble) {
  const double s_max = 25.0, wp = 0.5;
  EXPECT_NEAR(mitsuyasu_s(wp, wp, s_max), 25.0, 1e-13);
  EXPECT_NEAR(mitsuyasu_s(0.5 * wp, wp, s_max), 25.0 / 32.0, 1e-13) << "s_max (1/2)^5";
  EXPECT_NEAR(mitsuyasu_s(2.0 * wp, wp, s_max), 25.0 * std::pow(2.0, -2.5), 1e-13) << "s_max 2^-2.5 = 4.419417";
  EXPECT_NEAR(mitsuyasu_s(2.0 * wp, wp, s_max), 4.41941738241592, 1e-12);
}

TEST(Mitsuyasu, SmaxFromWindSpeed) {
  // Tp = 10 s, U = 20 m/s: 2 pi f_p U / g = 2 pi 0.1 20 / 9.80665 = 1.281411...; s_max = 11.5 * that^-2.5.
  const double fp = 0.1, u = 20.0, g = 9.80665;
  const double expected = 11.5 * std::pow(kTwoPi * fp * u / g, -2.5);
  EXPECT_NEAR(mitsuyasu_s_max(kTwoPi * fp, u, g), expected, 1e-13);
  EXPECT_NEAR(expected, 6.1869, 1e-4) << "hand value: 11.5 * 1.281411^-2.5";
  SpreadingSpec spec;
  spec.type = SpreadingType::mitsuyasu;
  spec.wind_speed = 20.0;
  auto d = make_spreading(spec, 0.0, kTwoPi * fp, g);
  EXPECT_NEAR(d.s(kTwoPi * fp), expected, 1e-13);
  spec.wind_speed.reset();
  spec.s_max = 75.0;
  EXPECT_NEAR(make_spreading(spec, 0.0, kTwoPi * fp).s(kTwoPi * fp), 75.0, 0.0);
  // Frequency-dependent discretisation still normalised.
  double sum = 0.0;
  for (const auto& b : d.discretise(31, 2.0 * kTwoPi * fp)) sum += b.weight;
  EXPECT_NEAR(sum, 1.0, 1e-14);
}

TEST(Spreading, SpellingsNoneAndValidation) {
  for (auto t : {SpreadingType::none, SpreadingType::cos2s, SpreadingType::mitsuyasu})
    EXPECT_EQ(parse_spreading_type(to_string(t)).value(), t) << to_string(t);
  EXPECT_FALSE(parse_spreading_type("cos-2s").has_value());
  auto none = DirectionalSpreading::none(1.0).discretise(10);
  ASSERT_EQ(none.size(), 1u);
  EXPECT_EQ(none[0].weight, 1.0);
  EXPECT_EQ(none[0].theta, 1.0);
  SpreadingSpec bad;
  bad.type = SpreadingType::cos2s;
  bad.s = -1.0;
  bad.where = SourceLocation{"c.yaml", 3, "waves.spreading"};
  try {
    make_spreading(bad, 0.0, 0.5);
    FAIL() << "negative s accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "c.yaml:3: waves.spreading.s: must be >= 0 (got -1)");
  }
}
