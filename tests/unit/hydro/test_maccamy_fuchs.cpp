// MacCamy-Fuchs diffraction of a vertical column (coral/hydro/maccamy_fuchs.hpp):
//  - C_M and phase lag against an independent evaluation: the pressure on the column from the
//    partial-wave series of the total potential (J_m, Y_m and their derivatives term by term,
//    no Wronskian), integrated numerically around the circumference;
//  - long-wave limit against a Morison strip model with C_M = 2 (coral::hydro::MorisonBody);
//  - depth integrals against numerical quadrature; far-field drift: lossless partial waves and
//    the large-ka limit 2/3 rho g a (Havelock 1940).
// No published table of C_M(ka) could be retrieved into this project, so the tabulated
// comparison asked for in issue 7 is replaced by the independent series evaluation (see
// doc/drafts/coral-hydro.md, Validation).
#include <gtest/gtest.h>

#include <boost/math/special_functions/bessel.hpp>
#include <boost/math/special_functions/bessel_prime.hpp>
#include <cmath>
#include <cstdio>

#include "coral/env/airy.hpp"
#include "coral/hydro/maccamy_fuchs.hpp"
#include "coral/hydro/morison_member.hpp"

using namespace coral;
using namespace coral::hydro;

namespace {

/// f_x / (rho g a Z) from the series pressure p / (rho g Z) = sum eps_m (-i)^m [J_m - J_m'/H_m' H_m] cos m theta
/// at r = a, integrated numerically: f_x = -int p cos(theta) a d theta.
Complex series_force(double ka) {
  const int terms = static_cast<int>(ka) + 25;
  const int n_theta = 180;  // trapezoid exact for the cos(m theta) terms (m < 90)
  Complex total = 0;
  for (int q = 0; q < n_theta; ++q) {
    const double th = 2 * kPi * q / n_theta;
    Complex p = 0;
    for (int m = 0; m < terms; ++m) {
      const double j = boost::math::cyl_bessel_j(m, ka), y = boost::math::cyl_neumann(m, ka);
      const double jp = boost::math::cyl_bessel_j_prime(m, ka), yp = boost::math::cyl_neumann_prime(m, ka);
      const Complex h(j, -y), hp(jp, -yp);
      const Complex im = std::pow(Complex(0, -1), m);
      p += (m == 0 ? 1.0 : 2.0) * im * (j - jp / hp * h) * std::cos(m * th);
    }
    total += -p * std::cos(th) * (2 * kPi / n_theta);
  }
  return total;  // per rho g a Z
}

}  // namespace

TEST(MacCamyFuchs, CoefficientAgreesWithSeriesPressureIntegration) {
  for (double ka : {0.05, 0.2, 0.5, 1.0, 1.5, 2.0, 3.0, 5.0}) {
    const Complex ref = series_force(ka);
    const Complex got = maccamy_fuchs_coefficient(ka);
    const double cm_ref = std::abs(ref) / (kPi * ka);  // |f| / (rho g a Z) = C_M pi ka
    const double lag_ref = kPi / 2 - std::arg(ref);
    std::printf("ka %.2f  C_M %.5f (series %.5f)  lag %.3f deg (series %.3f)\n", ka,
                maccamy_fuchs_inertia_coefficient(ka), cm_ref, maccamy_fuchs_phase_lag(ka) * 180 / kPi,
                lag_ref * 180 / kPi);
    EXPECT_NEAR(std::abs(got - ref) / std::abs(ref), 0.0, 1e-9) << "ka " << ka << " got " << got << " series " << ref;
    EXPECT_NEAR(maccamy_fuchs_inertia_coefficient(ka), cm_ref, 1e-8 * cm_ref) << "ka " << ka;
    EXPECT_NEAR(std::remainder(maccamy_fuchs_phase_lag(ka) - lag_ref, 2 * kPi), 0.0, 1e-8) << "ka " << ka;
  }
}

TEST(MacCamyFuchs, LongWaveLimitIsInertiaTwo) {
  EXPECT_NEAR(maccamy_fuchs_inertia_coefficient(1e-3), 2.0, 1e-5);
  EXPECT_NEAR(maccamy_fuchs_phase_lag(1e-3), 0.0, 1e-5);
  // C_M rises slightly above 2 (about 2.05 near ka = 0.2) and then falls monotonically
  double prev = maccamy_fuchs_inertia_coefficient(0.4);
  EXPECT_GT(maccamy_fuchs_inertia_coefficient(0.2), 2.0);
  for (double ka = 0.5; ka < 3.0; ka += 0.1) {
    const double cm = maccamy_fuchs_inertia_coefficient(ka);
    EXPECT_LT(cm, prev) << "ka " << ka;
    prev = cm;
  }
}

TEST(MacCamyFuchs, DraftIntegratedMatchesMorisonCm2InLongWaves) {
  // column R = 1 m, draft 20 m, centre (7, -3), depth 60 m; T = 40 s (ka ~ 0.005)
  const double depth = 60, rho = 1025, g = 9.80665, omega = 2 * kPi / 40.0, beta = 0.6;
  VerticalColumn c{7.0, -3.0, 1.0, -20.0, 5.0};
  const Vec3 ref(1.0, 2.0, -4.0);
  const CVec6 mf = maccamy_fuchs_excitation(c, ref, omega, beta, depth, rho, g);
  MorisonMember m;
  m.end_a = Vec3(7, -3, 5) - ref;  // body frame: relative to the reference point
  m.end_b = Vec3(7, -3, -20) - ref;
  m.diameter = 2.0;
  m.ca = 1.0;
  m.cm = 2.0;
  m.elements = 2000;
  MorisonBody body({m}, Water{rho, g, depth}, ref, Mat3::Identity());
  const CVec6 mo = body.inertia_excitation(omega, beta);
  for (int i : {0, 1, 3, 4}) {
    const double scale = mo.segment(i < 3 ? 0 : 3, 3).norm();
    EXPECT_LT(std::abs(mf(i) - mo(i)), 2e-3 * scale) << "dof " << i + 1 << " MF " << mf(i) << " Morison " << mo(i);
  }
  EXPECT_LT(std::abs(mf(5) - mo(5)), 2e-3 * std::abs(mo(5)) + 1e-9) << "yaw MF " << mf(5) << " Morison " << mo(5);
}

TEST(MacCamyFuchs, DepthIntegralsMatchQuadrature) {
  for (double depth : {30.0, 200.0, 0.0}) {
    const double k = 0.07, z1 = -25, z2 = -3;
    double s0 = 0, s1 = 0, s2 = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
      const double z = z1 + (i + 0.5) * (z2 - z1) / n, dz = (z2 - z1) / n;
      const double zr = depth > 0 ? std::cosh(k * (z + depth)) / std::cosh(k * depth) : std::exp(k * z);
      s0 += zr * dz, s1 += z * zr * dz, s2 += zr * zr * dz;
    }
    const DepthIntegrals d = depth_integrals(k, depth, z1, z2);
    EXPECT_NEAR(d.z, s0, 1e-6 * std::abs(s0)) << "depth " << depth;
    EXPECT_NEAR(d.zz, s1, 1e-6 * std::abs(s1)) << "depth " << depth;
    EXPECT_NEAR(d.z2, s2, 1e-6 * std::abs(s2)) << "depth " << depth;
  }
}

TEST(MacCamyFuchs, DriftLosslessAndHavelockLimit) {
  // lossless scattering: |1 + 2 c_m| = 1 for every partial wave
  for (double ka : {0.3, 2.0, 8.0})
    for (int m = 0; m < 10; ++m) {
      const double jp = boost::math::cyl_bessel_j_prime(m, ka), yp = boost::math::cyl_neumann_prime(m, ka);
      const Complex cm = -jp / Complex(jp, -yp);
      EXPECT_NEAR(std::abs(1.0 + 2.0 * cm), 1.0, 1e-12) << "ka " << ka << " m " << m;
    }
  // deep water, bottom far below: F / (rho g a) -> 2/3 for large ka
  const double rho = 1025, g = 9.80665, a = 10.0;
  const double ka = 60.0, k = ka / a, omega = std::sqrt(g * k);
  const VerticalColumn c{0, 0, a, -200.0, 10.0};
  const Vec6 f = maccamy_fuchs_mean_drift(c, Vec3::Zero(), omega, 0.0, 0.0, rho, g);
  std::printf("drift ka = %.0f: F/(rho g a) = %.4f (Havelock limit 0.6667)\n", ka, f(0) / (rho * g * a));
  EXPECT_NEAR(f(0) / (rho * g * a), 2.0 / 3.0, 0.02);
  EXPECT_NEAR(f(1), 0.0, 1e-9 * f(0));
  // small ka: drift grows like (ka)^4 (Rayleigh scattering)
  const double r1 = maccamy_fuchs_drift_cross_section(0.02), r2 = maccamy_fuchs_drift_cross_section(0.04);
  EXPECT_NEAR(std::log2(r2 / r1), 4.0, 0.05) << "k sigma_tr ~ (ka)^4 at fixed k";
}
