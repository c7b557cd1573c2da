// Unit tests of env/airy: dispersion relation and linear wave kinematics.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "coral/env/airy.hpp"

using namespace coral;
using namespace coral::env;

namespace {
constexpr double g = kStandardGravity;
/// Independent reference: bisection on g k tanh(kh) - omega^2 (monotone in k).
double k_bisection(double omega, double h) {
  double lo = 0.0, hi = omega * omega / g + omega / std::sqrt(g * h) + 1.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (g * mid * std::tanh(mid * h) > omega * omega ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}
}  // namespace

TEST(Dispersion, DeepWaterLimit) {
  for (double w : {0.3, 1.0, 3.0}) {
    const double k0 = w * w / g;
    EXPECT_NEAR(wave_number(w, 0.0), k0, 1e-15 * k0) << "h = 0 means infinite";
    EXPECT_NEAR(wave_number(w, std::numeric_limits<double>::infinity()), k0, 1e-15 * k0);
    EXPECT_NEAR(wave_number(w, -1.0), k0, 1e-15 * k0);
    EXPECT_NEAR(wave_number(w, 5000.0), k0, 1e-14 * k0) << "kh >> 1";
  }
  EXPECT_EQ(wave_number(0.0, 100.0), 0.0);
  EXPECT_THROW(wave_number(-1.0, 100.0), std::invalid_argument);
  EXPECT_THROW(wave_number(1.0, std::nan("")), std::invalid_argument);
}

TEST(Dispersion, ShallowWaterLimit) {
  // kh << 1: omega = k sqrt(g h) (1 - (kh)^2/6 + ...)
  const double h = 5.0, w = 0.01;
  const double k = wave_number(w, h), k_sw = w / std::sqrt(g * h);
  EXPECT_NEAR(k, k_sw, 1e-5 * k_sw) << "non-dispersive limit";
  EXPECT_NEAR(k, k_sw * (1.0 + std::pow(k_sw * h, 2) / 6.0), 1e-9 * k_sw) << "first dispersive correction";
}

TEST(Dispersion, TabulatedValueOmega1Depth10) {
  const double k = wave_number(1.0, 10.0);
  const double ref = k_bisection(1.0, 10.0);
  EXPECT_NEAR(k, ref, 1e-13 * ref);
  EXPECT_NEAR(k, 0.121611, 1e-6) << "hand value: kh = 1.2161, 1.2161 tanh(1.2161) = 10/9.80665, wavelength 51.67 m";
}

TEST(Dispersion, ResidualBelow1e12OverAWideSweep) {
  for (double h : {0.5, 3.0, 10.0, 50.0, 300.0, 3000.0})
    for (double w = 0.005; w < 12.0; w *= 1.37) {
      const double k = wave_number(w, h);
      const double res = (g * k * std::tanh(k * h) - w * w) / (w * w);
      EXPECT_LT(std::abs(res), 1e-12) << "omega = " << w << ", h = " << h;
      const double ref = k_bisection(w, h);
      EXPECT_NEAR(k, ref, 1e-12 * ref) << "omega = " << w << ", h = " << h;
    }
}

TEST(Dispersion, GroupVelocityLimits) {
  EXPECT_NEAR(group_velocity(1.0, 0.0), g / 2.0, 1e-12);
  const double h = 2.0, w = 0.01;
  const double kh = wave_number(w, h) * h;  // c_g = sqrt(g h) (1 - (kh)^2 / 2 + ...)
  EXPECT_NEAR(group_velocity(w, h), std::sqrt(g * h) * (1.0 - 0.5 * kh * kh), 1e-9 * std::sqrt(g * h));
}

TEST(AiryKinematics, SurfaceConditionsAndPressure) {
  const double rho = 1025.0, h = 30.0, w = 0.8, beta = 0.6;
  AiryWave wave(w, beta, h, g, rho);
  const Vec3 p(12.0, -7.0, 0.0);
  const AiryKinematics q = wave.at(p);
  ASSERT_TRUE(q.wet);
  EXPECT_NEAR(std::abs(q.pressure - rho * g * q.eta), 0.0, 1e-9) << "p(z=0) = rho g eta";
  EXPECT_NEAR(std::abs(q.velocity.z() - kI * w * q.eta), 0.0, 1e-13) << "kinematic BC w = d eta/dt";
  // Dynamic BC: eta = -(1/g) dPhi/dt = -(i omega / g) Phi at z = 0.
  EXPECT_NEAR(std::abs(q.eta + kI * w / g * q.potential), 0.0, 1e-13);
  // Phase: eta = exp(-i k (x cos b + y sin b)).
  const double k = wave.wave_number();
  EXPECT_NEAR(std::arg(q.eta), std::remainder(-k * (12.0 * std::cos(beta) - 7.0 * std::sin(beta)), kTwoPi), 1e-12);
  // Horizontal velocity in phase with eta along the heading, magnitude omega / tanh kh.
  EXPECT_NEAR(std::abs(q.velocity.x() - w / std::tanh(k * h) * std::cos(beta) * q.eta), 0.0, 1e-13);
  EXPECT_NEAR(std::abs(q.acceleration.y() - kI * w * q.velocity.y()), 0.0, 1e-14);
  // Seabed: no normal flow.
  EXPECT_NEAR(std::abs(wave.at(Vec3(12.0, -7.0, -h)).velocity.z()), 0.0, 1e-15);
}

TEST(AiryKinematics, ZeroAboveTheSurfaceAndBelowTheSeabed) {
  AiryWave wave(1.0, 0.0, 20.0);
  const AiryKinematics up = wave.at(Vec3(0.0, 0.0, 0.5));
  EXPECT_FALSE(up.wet);
  EXPECT_EQ(up.velocity.norm(), 0.0);
  EXPECT_EQ(std::abs(up.pressure), 0.0);
  EXPECT_NEAR(std::abs(up.eta), 1.0, 1e-15);
  EXPECT_FALSE(wave.at(Vec3(0.0, 0.0, -20.5)).wet);
}

TEST(AiryKinematics, DeepWaterDecayExpKz) {
  const double w = 0.9;
  AiryWave deep(w, 0.0, 0.0), finite(w, 0.0, 3000.0);
  const double k = w * w / g;
  for (double z : {0.0, -5.0, -20.0, -60.0, -200.0}) {
    const auto qd = deep.at(Vec3(0, 0, z));
    const auto qf = finite.at(Vec3(0, 0, z));
    EXPECT_NEAR(std::abs(qd.velocity.x()), w * std::exp(k * z), 1e-14) << "z = " << z;
    EXPECT_NEAR(std::abs(qd.velocity.z()), w * std::exp(k * z), 1e-14) << "z = " << z;
    EXPECT_NEAR(std::abs(qd.pressure), 1025.0 * g * std::exp(k * z), 1e-9) << "z = " << z;
    EXPECT_NEAR(std::abs(qf.velocity.x()), w * std::exp(k * z), 1e-12) << "z = " << z << " (h = 3000 m)";
  }
}

TEST(AiryKinematics, VelocityIsGradientOfPotentialDivergenceAndCurlFree) {
  // Central differences of the complex potential and velocity fields (step d, error O(k^2 d^2)).
  for (double h : {0.0, 15.0, 200.0}) {
    const double w = 0.7, beta = 2.1;
    AiryWave wave(w, beta, h);
    const double k = wave.wave_number(), d = 1e-3 / k;
    const Vec3 p(3.0, 4.0, -6.0);
    auto phi = [&](Vec3 q) { return wave.at(q).potential; };
    auto vel = [&](Vec3 q) { return wave.at(q).velocity; };
    const Vec3 e[3] = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
    const Eigen::Vector3cd u = vel(p);
    Eigen::Matrix3cd J;  // J(i, j) = du_i / dx_j
    for (int j = 0; j < 3; ++j) {
      const Complex grad = (phi(p + d * e[j]) - phi(p - d * e[j])) / (2.0 * d);
      EXPECT_NEAR(std::abs(grad - u(j)), 0.0, 1e-6 * u.norm()) << "h = " << h << ", component " << j;
      J.col(j) = (vel(p + d * e[j]) - vel(p - d * e[j])) / (2.0 * d);
    }
    const double scale = k * u.norm();
    EXPECT_NEAR(std::abs(J.trace()), 0.0, 1e-6 * scale) << "continuity, h = " << h;
    EXPECT_NEAR(std::abs(J(2, 1) - J(1, 2)), 0.0, 1e-6 * scale) << "curl x, h = " << h;
    EXPECT_NEAR(std::abs(J(0, 2) - J(2, 0)), 0.0, 1e-6 * scale) << "curl y, h = " << h;
    EXPECT_NEAR(std::abs(J(1, 0) - J(0, 1)), 0.0, 1e-6 * scale) << "curl z, h = " << h;
  }
}

TEST(AiryKinematics, NoOverflowForVeryShortWavesInDeepFiniteWater) {
  AiryWave wave(6.0, 0.0, 2000.0);  // k h ~ 7300: cosh overflows, ratios must not
  const auto q = wave.at(Vec3(0, 0, -1.0));
  const double k = 36.0 / g;
  EXPECT_NEAR(std::abs(q.velocity.x()), 6.0 * std::exp(-k), 1e-14);
  EXPECT_TRUE(std::isfinite(std::abs(q.pressure)));
}
