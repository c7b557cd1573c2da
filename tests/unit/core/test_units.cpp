// Unit-bearing values of case files (core/units.hpp): conversions to SI,
// dimensions, plain numbers and malformed text.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "coral/core/types.hpp"
#include "coral/core/units.hpp"

using namespace coral;

namespace {

constexpr double kLbf = 0.45359237 * 9.80665;  // [N] pound-force (exact definition)

/// Relative tolerance check with expected and actual in the message.
void expect_si(const std::string& text, const Dimension& d, double expected, double rel = 1e-12) {
  double actual = 0.0;
  try {
    actual = parse_quantity_as(text, d);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "'" << text << "': unexpected error: " << e.what();
    return;
  }
  EXPECT_NEAR(actual, expected, rel * std::abs(expected)) << "'" << text << "': expected " << expected << ", actual "
                                                          << actual;
}

/// Message of the std::invalid_argument thrown by parse_quantity_as (empty when nothing is thrown).
std::string error_of(const std::string& text, const Dimension& d = dim::length) {
  try {
    double v = parse_quantity_as(text, d);
    ADD_FAILURE() << "'" << text << "': expected an error, got " << v;
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return {};
}

}  // namespace

TEST(Units, LengthsForcesSpeeds) {
  expect_si("12.5 ft", dim::length, 3.81);
  expect_si("3.81", dim::length, 3.81);  // plain number: SI
  expect_si("25 in", dim::length, 0.635);
  expect_si("1180 kips", dim::force, 1180.0 * 1000.0 * kLbf);
  expect_si("1180 kips", dim::force, 5.248901e6, 1e-6);  // 1 kip = 4448.2216 N
  expect_si("2 kn", dim::velocity, 2.0 * 1852.0 / 3600.0);
  expect_si("2 kn", dim::velocity, 1.028889, 1e-6);
  expect_si("5.52e6 kN", dim::force, 5.52e9);
  expect_si("4.2e7 kg", dim::mass, 4.2e7);
  expect_si("+2 m", dim::length, 2.0);
  expect_si("-68.9 m", dim::length, -68.9);
  expect_si("  7 m  ", dim::length, 7.0);
}

TEST(Units, CompoundUnits) {
  expect_si("385.3 kgf/m", dim::force_per_length, 385.3 * 9.80665);
  expect_si("5.91e4 kN m^2", dim::bending_stiffness, 5.91e7);
  expect_si("5.91e4 kN*m^2", dim::bending_stiffness, 5.91e7);
  expect_si("5.91e4 kN-m2", dim::bending_stiffness, 5.91e7);
  expect_si("3184 N/(m/s)^2", dim::mass_per_length, 3184.0);
  expect_si("2921 m^2", dim::area, 2921.0);
  expect_si("1025 kg/m^3", dim::density, 1025.0);
  expect_si("1 g/cm^3", dim::density, 1000.0);
  expect_si("9.80665 m/s^2", dim::acceleration, 9.80665);
  expect_si("0.5 rad/s", dim::angular_frequency, 0.5);
  expect_si("1 kN/m", dim::force_per_length, 1000.0);
  expect_si("1 m s^-1", dim::velocity, 1.0);
  expect_si("1 MPa", dim::pressure, 1e6);
}

TEST(Units, Degrees) {
  // plain numbers of _deg keys are degrees: plain_scale = deg -> rad
  const double a = parse_quantity_as("45", dim::angle, kDegToRad) * kRadToDeg;
  EXPECT_NEAR(a, 45.0, 1e-12) << "plain 45 in a _deg key";
  const double b = parse_quantity_as("45 deg", dim::angle, kDegToRad) * kRadToDeg;
  EXPECT_NEAR(b, 45.0, 1e-12) << "'45 deg' in a _deg key";
  const double c = parse_quantity_as("0.5 rad", dim::angle, kDegToRad) * kRadToDeg;
  EXPECT_NEAR(c, 28.6479, 1e-4) << "'0.5 rad' in a _deg key";
}

TEST(Units, ParseUnitDimensions) {
  std::string err;
  auto u = parse_unit("N/(m/s)^2", &err);
  ASSERT_TRUE(u) << err;
  EXPECT_EQ(u->dimension, dim::mass_per_length) << "actual " << u->dimension.str();
  EXPECT_NEAR(u->factor, 1.0, 1e-15);
  auto v = parse_unit("kg/m^3", &err);
  ASSERT_TRUE(v) << err;
  EXPECT_EQ(v->dimension, dim::density) << "actual " << v->dimension.str();
  auto w = parse_unit("m^2", &err);
  ASSERT_TRUE(w) << err;
  EXPECT_EQ(w->dimension, dim::area) << "actual " << w->dimension.str();
  EXPECT_EQ(dim::force.str(), "kg m s^-2");
  EXPECT_EQ(dim::none.str(), "1");
}

TEST(Units, PlainNumbersAreSi) {
  Quantity q = parse_quantity("914.4");
  EXPECT_FALSE(q.had_unit);
  EXPECT_NEAR(q.si, 914.4, 1e-12);
  EXPECT_NEAR(parse_quantity_as("1.0e-3", dim::time), 1e-3, 1e-18);
  auto n = parse_number("  -1.5e3 ");
  ASSERT_TRUE(n);
  EXPECT_NEAR(*n, -1500.0, 1e-12);
  EXPECT_FALSE(parse_number("1.5 m")) << "a number with a unit is not a plain number";
  EXPECT_FALSE(parse_number("nan"));
  EXPECT_FALSE(parse_number("inf"));
  EXPECT_FALSE(parse_number("1e400"));
  EXPECT_FALSE(parse_number(""));
  EXPECT_FALSE(parse_number("0x10"));
}

TEST(Units, DimensionMismatchIsReadable) {
  const std::string m = error_of("10 kg", dim::length);
  EXPECT_NE(m.find("10 kg"), std::string::npos) << m;
  EXPECT_NE(m.find("kg"), std::string::npos) << m;
  EXPECT_NE(m.find("expected"), std::string::npos) << m;
  EXPECT_NE(m.find(" m"), std::string::npos) << "should name the expected SI unit m: " << m;
  const std::string f = error_of("1180 kips", dim::mass);
  EXPECT_NE(f.find("kg m s^-2"), std::string::npos) << f;
  const std::string a = error_of("45 deg", dim::length);
  EXPECT_NE(a.find("rad"), std::string::npos) << a;
}

TEST(Units, MalformedText) {
  struct Bad {
    const char* text;
    const char* fragment;  // part of the expected message
  };
  const Bad bad[] = {
      {"12..5 m", "12..5 m"}, {"12 fts", "fts"},   {"", "empty"},         {"   ", "empty"},
      {"nan", "nan"},         {"1e400", "range"},  {"inf m", "finite"},   {"m", "not a number"},
      {"12 m^", "exponent"},  {"12 (m", "')'"},    {"12 m/", "unit"},     {"12 m^999", "exponent"},
      {"12 kN)", "')'"},      {"abc", "abc"},
  };
  for (const auto& b : bad) {
    const std::string m = error_of(b.text);
    EXPECT_NE(m.find(b.fragment), std::string::npos)
        << "'" << b.text << "': expected message containing '" << b.fragment << "', actual: " << m;
  }
}

TEST(Units, UnknownUnitSuggestsClosest) {
  const std::string m = error_of("12 fts");
  EXPECT_NE(m.find("unknown unit 'fts'"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean 'ft'"), std::string::npos) << m;
  const std::string k = error_of("3 kipps", dim::force);
  EXPECT_NE(k.find("did you mean 'kips'"), std::string::npos) << k;
}
