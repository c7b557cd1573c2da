// Frequency-domain solver on the Hulme hemisphere (WEC-Sim Sphere, /work/shared/data/wamit/hemisphere:
// R = 5 m, depth 50 m, rho = 1000, g = 9.81, ULEN = 1; single heading 0 deg).
//
// Model: WAMIT body origin (the moment reference, XBODY = (0, 0, -2) in sphere.pot) 2 m below the
// waterline; mass rho 2/3 pi R^3 with the CoG on the waterline (0, 0, +2) relative to the reference
// point; inertia about the CoG 2/5 m R^2 on every axis (an assumption: only the translational DOFs and
// the rotation/translation identities are checked, which hold for any inertia that is invariant
// under yaw). The WAMIT .hst holds the weight term of its own CoG at the body origin (zero), so the
// weight of the true CoG is added once with freq::weight_stiffness.
//
// Checks (tolerances in each EXPECT):
//  - heave RAO -> 1 at long periods (every database frequency with T >= 20 s, within 1 %);
//  - yawing body and WAMIT axes by 30 deg and sending the waves at 30 deg reproduces the
//    heading-0 response rotated into the inertial axes, X' = T(30 deg) X (1e-9 relative);
//  - moving the body and the WAMIT origin to (40, -25) m keeps the amplitudes and shifts the
//    phases by -k (x0 cos beta + y0 sin beta) with the finite-depth k (1e-9 relative);
//  - an output point's displacement / acceleration equals J_p X / -omega^2 J_p X (1e-12);
//  - heave natural period with A33(omega) iterated = bisection root of C33 = omega^2 (m + A33).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "coral/core/rotation.hpp"
#include "coral/env/airy.hpp"
#include "coral/freq/frequency_system.hpp"
#include "coral/freq/natural_periods.hpp"
#include "coral/freq/response_channels.hpp"
#include "coral/freq/response_solver.hpp"
#include "coral/hydro/hydro_database.hpp"

using namespace coral;

namespace {

constexpr double kRho = 1000.0, kG = 9.81, kR = 5.0, kDepth = 50.0;
const double kMass = kRho * 2.0 / 3.0 * kPi * kR * kR * kR;
const Vec3 kCog(0.0, 0.0, 2.0);  // relative to the reference point (waterline)

std::shared_ptr<const hydro::HydroDatabase> database() {
  static const auto db = std::make_shared<const hydro::HydroDatabase>(hydro::HydroDatabase::read_wamit(
      std::string(CORAL_SHARED_DATA) + "/wamit/hemisphere/sphere", hydro::WamitOptions{kRho, kG, 1.0}));
  return db;
}

Mat6 block(const Mat3& r) {
  Mat6 t = Mat6::Zero();
  t.topLeftCorner<3, 3>() = r;
  t.bottomRightCorner<3, 3>() = r;
  return t;
}

/// Mass matrix about the reference point (body axes) for mass, CoG offset c and inertia about the CoG.
Mat6 mass_matrix() {
  Mat6 m = Mat6::Zero();
  const Mat3 ig = 0.4 * kMass * kR * kR * Mat3::Identity();
  m.topLeftCorner<3, 3>() = kMass * Mat3::Identity();
  m.topRightCorner<3, 3>() = -kMass * skew(kCog);
  m.bottomLeftCorner<3, 3>() = kMass * skew(kCog);
  m.bottomRightCorner<3, 3>() = ig + kMass * (kCog.squaredNorm() * Mat3::Identity() - kCog * kCog.transpose());
  return m;
}

/// The hemisphere yawed by `yaw` [rad] with its waterline centre at (x0, y0).
freq::FrequencySystem hemisphere(double yaw, double x0, double y0) {
  const Mat3 r = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  freq::BodyModel b;
  b.name = "hemisphere";
  b.position = Vec3(x0, y0, -2.0);
  b.rotation = r;
  b.mass = block(r) * mass_matrix() * block(r).transpose();
  b.cog = r * kCog;
  b.stiffness = freq::weight_stiffness(kMass, b.cog, kG);
  freq::WamitGroup g;
  g.db = database();
  g.bodies = {0};
  g.db_bodies = {0};
  g.origin = Vec3(x0, y0, 0.0);
  g.yaw = yaw;
  return freq::FrequencySystem({b}, {g}, hydro::Water{kRho, kG, kDepth});
}

const std::vector<double> kOmega = {0.1, 0.25, 0.4, 0.55, 0.8, 1.0, 1.3, 1.7, 2.2, 3.0};

std::vector<CMatX> solve(const freq::FrequencySystem& sys, double beta, const std::vector<double>& omega = kOmega) {
  freq::ResponseSolver s(sys, omega, {beta});
  std::vector<CMatX> x;
  s.solve(nullptr, x);
  return x;
}

/// max over DOF groups (translations, rotations) of |a - b| / max |b| in that group.
double rel_diff(const CVec6& a, const CVec6& b) {
  const double et = (a.head<3>() - b.head<3>()).norm() / b.head<3>().norm();
  const double er = (a.tail<3>() - b.tail<3>()).norm() / b.tail<3>().norm();
  return std::max(et, er);
}

}  // namespace

TEST(FreqHemisphere, HeaveRaoTendsToOneAtLongPeriods) {
  const auto sys = hemisphere(0.0, 0.0, 0.0);
  std::vector<double> omega;
  for (double w : database()->omega())
    if (kTwoPi / w >= 20.0 - 1e-9) omega.push_back(w);
  ASSERT_GE(omega.size(), 10u);
  const auto x = solve(sys, 0.0, omega);
  double worst = 0.0, worst_t = 0.0;
  for (size_t k = 0; k < omega.size(); ++k) {
    const double h = std::abs(x[0](2, static_cast<Eigen::Index>(k)));
    if (std::abs(h - 1.0) > worst) worst = std::abs(h - 1.0), worst_t = kTwoPi / omega[k];
    EXPECT_NEAR(h, 1.0, 0.01) << "heave RAO at T = " << kTwoPi / omega[k] << " s";
  }
  std::printf("hemisphere heave RAO, %zu database periods T >= 20 s: max | |X3| - 1 | = %.4e (at T = %.2f s), "
              "tolerance 0.01; |X3| at T = 20.0 s: %.6f\n",
              omega.size(), worst, worst_t, std::abs(x[0](2, static_cast<Eigen::Index>(omega.size() - 1))));
}

TEST(FreqHemisphere, YawedBodyAndObliqueHeadingEqualRotatedResponse) {
  const double yaw = 30.0 * kDegToRad;
  const auto sys0 = hemisphere(0.0, 0.0, 0.0);
  const auto sys30 = hemisphere(yaw, 0.0, 0.0);
  const auto x0 = solve(sys0, 0.0), x30 = solve(sys30, yaw);
  const Mat6 t = block(Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix());
  double worst = 0.0, worst_pure = 0.0;
  for (size_t k = 0; k < kOmega.size(); ++k) {
    const Eigen::Index c = static_cast<Eigen::Index>(k);
    const CVec6 a = x30[0].col(c), b0 = x0[0].col(c);
    const CVec6 expected = t.cast<Complex>() * b0;
    const double e = rel_diff(a, expected);
    worst = std::max(worst, e);
    EXPECT_LE(e, 1e-9) << "omega " << kOmega[k] << ": yawed response differs from T X(heading 0)";
    EXPECT_LE(std::abs(a(2) - b0(2)), 1e-9 * std::abs(b0(2))) << "heave changed at omega " << kOmega[k];
    // the pure axisymmetric form (surge0 cos30, surge0 sin30) holds up to the database's
    // own sway/roll at heading 0 (mesh asymmetry, ~1e-4 of surge)
    const double pure = std::max(std::abs(a(0) - std::cos(yaw) * b0(0)), std::abs(a(1) - std::sin(yaw) * b0(0))) /
                        std::abs(b0(0));
    worst_pure = std::max(worst_pure, pure);
    std::printf("  omega %.2f: surge %.9e / (cos30 surge0) = %.9f, sway / (sin30 surge0) = %.9f, heave %.9e vs %.9e, "
                "pitch %.6e / (cos30 pitch0) = %.9f\n",
                kOmega[k], std::abs(a(0)), std::abs(a(0) / (std::cos(yaw) * b0(0))),
                std::abs(a(1) / (std::sin(yaw) * b0(0))), std::abs(a(2)), std::abs(b0(2)), std::abs(a(4)),
                std::abs(a(4) / (std::cos(yaw) * b0(4))));
  }
  std::printf("hemisphere yaw 30 deg + heading 30 deg vs T X(0): max rel diff %.3e (tolerance 1e-9); "
              "vs the pure cos/sin form: %.3e (database sway/roll at heading 0)\n",
              worst, worst_pure);
  EXPECT_LE(worst_pure, 1e-3);
}

TEST(FreqHemisphere, TranslatedBodyShiftsPhasesByIncidentWave) {
  const double yaw = 30.0 * kDegToRad, beta = 30.0 * kDegToRad, x0 = 40.0, y0 = -25.0;
  const auto ref = hemisphere(yaw, 0.0, 0.0);
  const auto moved = hemisphere(yaw, x0, y0);
  const auto xr = solve(ref, beta), xm = solve(moved, beta);
  double worst = 0.0;
  for (size_t k = 0; k < kOmega.size(); ++k) {
    const Eigen::Index c = static_cast<Eigen::Index>(k);
    const double kw = env::wave_number(kOmega[k], kDepth, kG);
    const double shift = -kw * (x0 * std::cos(beta) + y0 * std::sin(beta));
    const CVec6 expected = std::exp(Complex(0.0, shift)) * CVec6(xr[0].col(c));
    const CVec6 actual = xm[0].col(c);
    const double e = rel_diff(actual, expected);
    worst = std::max(worst, e);
    EXPECT_LE(e, 1e-9) << "omega " << kOmega[k];
    for (int j = 0; j < 6; ++j)
      if (std::abs(xr[0](j, c)) > 1e-6 * xr[0].col(c).cwiseAbs().maxCoeff()) {
        EXPECT_LE(std::abs(std::abs(actual(j)) - std::abs(xr[0](j, c))), 1e-9 * std::abs(xr[0](j, c)))
            << "amplitude of " << dof_name(j) << " changed at omega " << kOmega[k];
      }
    const double dphi = std::remainder(std::arg(actual(2)) - std::arg(xr[0](2, c)) - shift, kTwoPi);
    if (k % 3 == 0)
      std::printf("  omega %.2f: k = %.6f rad/m, heave phase shift expected %+.9f deg, actual %+.9f deg\n", kOmega[k],
                  kw, std::remainder(shift, kTwoPi) * kRadToDeg, std::remainder(shift + dphi, kTwoPi) * kRadToDeg);
  }
  std::printf("hemisphere moved to (40, -25) m: max rel diff vs phase-shifted response %.3e (tolerance 1e-9)\n", worst);
}

TEST(FreqHemisphere, OutputPointMotionIsPointJacobianTimesResponse) {
  const double yaw = 30.0 * kDegToRad;
  const auto sys = hemisphere(yaw, 40.0, -25.0);
  const auto xs = solve(sys, yaw);  // the yawed data cover heading 30 deg only
  const Vec3 p_body(3.0, -1.5, 4.0);
  const auto channels = freq::make_channels(sys, {{"deck", 0, p_body}});
  ASSERT_EQ(channels.size(), 12u);
  const Vec3 r = sys.bodies()[0].rotation * p_body;
  double worst = 0.0;
  for (size_t k = 0; k < kOmega.size(); ++k) {
    const CVecX col = xs[0].col(static_cast<Eigen::Index>(k));
    const Eigen::Vector3cd th = col.segment<3>(3);
    // x_p = X_t + theta x r = X_t - skew(r) theta (Eigen's complex cross() conjugates, so not used)
    const Eigen::Vector3cd disp = col.head<3>() - skew(r).cast<Complex>() * th;
    for (int a = 0; a < 3; ++a) {
      const Complex d = channels[6 + static_cast<size_t>(a)].value(col, kOmega[k]);
      const Complex acc = channels[9 + static_cast<size_t>(a)].value(col, kOmega[k]);
      const double scale = disp.norm();
      const double e = std::max(std::abs(d - disp(a)), std::abs(acc + kOmega[k] * kOmega[k] * disp(a)) /
                                                          (kOmega[k] * kOmega[k])) / scale;
      worst = std::max(worst, e);
      EXPECT_LE(e, 1e-12) << "point axis " << a << " at omega " << kOmega[k] << ": J_p X = " << disp(a)
                          << ", channel " << d << ", acceleration " << acc;
    }
  }
  std::printf("output point (3, -1.5, 4) m on the yawed, moved hemisphere: max rel diff channel vs J_p X %.3e "
              "(tolerance 1e-12)\n", worst);
}

TEST(FreqHemisphere, HeaveNaturalPeriodMatchesBisectionOnDatabase) {
  const auto sys = hemisphere(0.0, 0.0, 0.0);
  const auto modes = freq::natural_modes(sys);
  const freq::NaturalMode* heave = nullptr;
  for (const auto& m : modes)
    if (m.body == 0 && m.dof == 2) heave = &m;
  ASSERT_NE(heave, nullptr);
  // independent root of C33 - omega^2 (m + A33(omega)) = 0 on the database
  const auto db = database();
  const double c33 = db->hydrostatics()(2, 2);
  auto f = [&](double w) { return c33 - w * w * (kMass + db->added_mass(w)(2, 2)); };
  double lo = db->omega().front(), hi = db->omega().back();
  ASSERT_GT(f(lo), 0.0);
  ASSERT_LT(f(hi), 0.0);
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > 0 ? lo : hi) = mid;
  }
  const double w_ref = 0.5 * (lo + hi);
  std::printf("hemisphere heave natural frequency: natural_modes %.10f rad/s (T = %.8f s, %d iterations, share %.6f), "
              "bisection %.10f rad/s (T = %.8f s); rel diff %.3e (tolerance 1e-6)\n",
              heave->omega, heave->period, heave->iterations, heave->energy_share, w_ref, kTwoPi / w_ref,
              std::abs(heave->omega - w_ref) / w_ref);
  EXPECT_TRUE(heave->converged);
  EXPECT_NEAR(heave->omega, w_ref, 1e-6 * w_ref) << "heave natural frequency";
}
