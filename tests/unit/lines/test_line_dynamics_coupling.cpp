// Coupling interface of LineDynamics (set_end_target / trial / commit): the condensed end tangent
// −∂F/∂x_end against central finite differences of the converged end force, warm-started repeated
// trials, step() = target + trial + commit, and the banded LU against a dense solve.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coral/lines/line_band.hpp"
#include "coral/lines/line_dynamics.hpp"
#include "jacobian_check.hpp"

using namespace coral;
using namespace coral::lines;

namespace {

/// Suspended wire between two pinned ends (no seabed), current and drag: non-symmetric tangent.
LineModel coupling_line(int elements, bool current) {
  LineModel m;
  m.name = "coupling";
  LineType t;
  t.name = "wire";
  t.diameter = 0.1;
  t.mass_per_length = 60.0;
  t.displaced_area = 0.25 * kPi * 0.01;
  t.ea = 5e7;
  t.cd = 1.2;
  t.ca = 1.0;
  t.cd_axial = 0.1;
  t.ca_axial = 0.2;
  m.types = {t};
  m.segments = {{0, 140.0, elements}};
  m.end_a = {LineEnd::Kind::kPinned, Vec3(-80.0, 5.0, -90.0), Vec3::UnitZ(), "end A"};
  m.end_b = {LineEnd::Kind::kPinned, Vec3(0.0, 0.0, -5.0), Vec3::UnitZ(), "end B"};
  if (current) {
    m.current.heading_rad = 0.4;
    m.current.depth = {0.0, 100.0};
    m.current.speed = {0.9, 0.3};
  }
  m.build();
  return m;
}

/// (1 − cos x)²/4: starts at rest (zero velocity and acceleration), so Newmark-consistent end
/// kinematics carry no start-up oscillation.
double smooth(double x) { return 0.25 * (1.0 - std::cos(x)) * (1.0 - std::cos(x)); }

/// Advances a line with both ends moving harmonically for `steps` steps (Newmark-consistent ends).
void drive(LineDynamics& dyn, const Vec3& a0, const Vec3& b0, int steps) {
  for (int k = 1; k <= steps; ++k) {
    const double t = dyn.time() + dyn.dt();
    dyn.set_end_target(LineDynamics::End::kA, a0 + Vec3(0.5, -0.3, 0.2) * smooth(0.7 * t));
    dyn.set_end_target(LineDynamics::End::kB, b0 + Vec3(2.0, 0.6, 1.0) * smooth(0.9 * t));
    dyn.trial();
    dyn.commit();
  }
}

}  // namespace

TEST(LineBand, LuSolveMatchesDense) {
  const int n = 40, kb = 5;
  BandMatrix A(n, kb, kb);
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = std::max(0, i - kb); j <= std::min(n - 1, i + kb); ++j) {
      const double v = (i == j) ? 10.0 + i : std::sin(1.0 + i * 7.0 + j * 3.0);
      A(i, j) = v;
      D(i, j) = v;
    }
  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
  const Eigen::VectorXd x_ref = D.partialPivLu().solve(b);
  ASSERT_EQ(A.factor(), -1);
  A.solve(b.data());
  const double err = (b - x_ref).cwiseAbs().maxCoeff();
  EXPECT_LT(err, 1e-12) << "band LU vs dense: max error " << err;
}

TEST(LineDynamicsCoupling, CondensedEndTangentMatchesFiniteDifferences) {
  for (bool current : {false, true}) {
    const LineModel m = coupling_line(8, current);
    const StaticSolution st = solve_statics(m);
    DynamicOptions opt;
    opt.dt = 0.1;
    opt.tolerance = 1e-11;
    opt.max_iterations = 60;
    opt.axial_damping_ratio = 0.5;
    LineDynamics dyn(m, st.y, opt);
    drive(dyn, m.end_a.position, m.end_b.position, 30);
    // Targets of the next step (Newmark-consistent: position only).
    const double t = dyn.time() + dyn.dt();
    Eigen::VectorXd x(6);
    x.head<3>() = m.end_a.position + Vec3(0.5, -0.3, 0.2) * smooth(0.7 * t);
    x.tail<3>() = m.end_b.position + Vec3(2.0, 0.6, 1.0) * smooth(0.9 * t);
    auto minus_force = [&](const Eigen::VectorXd& xx, Eigen::VectorXd& R) {
      dyn.set_end_target(LineDynamics::End::kA, xx.head<3>());
      dyn.set_end_target(LineDynamics::End::kB, xx.tail<3>());
      dyn.trial();
      R.resize(6);
      R.head<3>() = -dyn.trial_end_force(LineDynamics::End::kA);
      R.tail<3>() = -dyn.trial_end_force(LineDynamics::End::kB);
    };
    Eigen::VectorXd R0;
    minus_force(x, R0);
    dyn.refresh_tangent();
    Eigen::MatrixXd S(6, 6);
    using E = LineDynamics::End;
    S.block<3, 3>(0, 0) = dyn.end_stiffness(E::kA, E::kA);
    S.block<3, 3>(0, 3) = dyn.end_stiffness(E::kA, E::kB);
    S.block<3, 3>(3, 0) = dyn.end_stiffness(E::kB, E::kA);
    S.block<3, 3>(3, 3) = dyn.end_stiffness(E::kB, E::kB);
    const test::JacobianCheck chk =
        test::check_jacobian(minus_force, x, S, Eigen::VectorXd::Constant(6, 10.0), 1e-6, 1e-6);
    std::printf("condensed end tangent (current %s): S_BB diag %.4e %.4e %.4e N/m; %s\n", current ? "on" : "off",
                S(3, 3), S(4, 4), S(5, 5), chk.str().c_str());
    EXPECT_LT(chk.max_error, 1e-6) << chk.str();
    // Newmark meaning: the diagonal includes the end inertia M/(β dt²) > static stiffness; positive definite.
    EXPECT_GT(S(3, 3), 0.0);
  }
}

TEST(LineDynamicsCoupling, RepeatedTrialsWarmStartAndStepEquivalence) {
  const LineModel m = coupling_line(10, true);
  const StaticSolution st = solve_statics(m);
  DynamicOptions opt;
  opt.dt = 0.1;
  LineDynamics a(m, st.y, opt), b(m, st.y, opt);
  const Vec3 b0 = m.end_b.position;
  for (int k = 1; k <= 40; ++k) {
    const double t = 0.1 * k;
    const Vec3 x = b0 + Vec3(2.0, 0.0, 1.0) * std::sin(0.8 * t);
    const Vec3 v = Vec3(2.0, 0.0, 1.0) * 0.8 * std::cos(0.8 * t);
    const Vec3 acc = -Vec3(2.0, 0.0, 1.0) * 0.64 * std::sin(0.8 * t);
    a.step(x, &v, &acc);
    // b: an outer iteration that first tries a wrong target, then the right one twice.
    b.set_end_target(LineDynamics::End::kB, x + Vec3(0.05, 0.0, -0.02), v, acc);
    b.trial();
    b.set_end_target(LineDynamics::End::kB, x, v, acc);
    b.trial();
    b.trial();
    EXPECT_EQ(b.last_iterations(), 0) << "a repeated trial at a converged target must not iterate";
    b.commit();
  }
  const double diff = (a.end_b().force - b.end_b().force).norm();
  std::printf("step vs trial/commit with an intermediate target: end-B force difference %.3e N of %.3e N\n", diff,
              a.end_b().tension);
  EXPECT_LT(diff, 1e-5 * a.end_b().tension);
}
