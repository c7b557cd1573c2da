/// Rigid-body kinematics and the integrator of sim::Simulator on closed-form cases.
#include <gtest/gtest.h>

#include <cmath>

#include "coral/core/rotation.hpp"
#include "coral/sim/rigid_body.hpp"
#include "coral/sim/simulator.hpp"

namespace coral::sim {
namespace {

TEST(SimRotation, ExpLogAndLeftJacobian) {
  const Vec3 t(0.3, -0.7, 1.1);
  const Mat3 r = so3_exp(t);
  EXPECT_NEAR((r * r.transpose() - Mat3::Identity()).norm(), 0.0, 1e-14);
  EXPECT_NEAR((so3_log(r) - t).norm(), 0.0, 1e-12) << "log(exp(t)) != t";
  const Mat3 aa = Eigen::AngleAxisd(t.norm(), t.normalized()).toRotationMatrix();
  EXPECT_NEAR((r - aa).norm(), 0.0, 1e-14);
  // left Jacobian by central differences: exp(t + h e_k) exp(t)^T ≈ exp(h J e_k)
  const Mat3 j = so3_left_jacobian(t);
  const double h = 1e-6;
  for (int k = 0; k < 3; ++k) {
    const Vec3 e = Vec3::Unit(k) * h;
    const Vec3 fd = (so3_log(so3_exp(t + e) * r.transpose()) - so3_log(so3_exp(t - e) * r.transpose())) / (2 * h);
    EXPECT_NEAR((fd - j.col(k)).norm(), 0.0, 1e-8) << "column " << k;
  }
}

TEST(SimRigidBody, MassMatrixRoundTrip) {
  RigidBody b = RigidBody::from_radii("b", 2.0e3, Vec3(0.5, -0.2, -3.0), Vec3(4.0, 5.0, 2.0));
  b.inertia_cog(0, 1) = b.inertia_cog(1, 0) = 100.0;
  const RigidBody c = RigidBody::from_mass_matrix("c", b.mass_matrix());
  EXPECT_NEAR(c.mass, b.mass, 1e-9);
  EXPECT_NEAR((c.cog - b.cog).norm(), 0.0, 1e-12);
  EXPECT_NEAR((c.inertia_cog - b.inertia_cog).norm(), 0.0, 1e-8);
}

struct SpinResult {
  double max_l_error = 0.0, max_e_error = 0.0;
  Vec3 body_omega = Vec3::Zero();  ///< body-frame angular velocity at the end
};

/// Free body (no gravity), principal inertia diag(1, 2, 3) about the CoG, offset reference point,
/// spin about `axis` at 1 rev/s with a small perturbation.
SpinResult spin(int axis, double steps_per_period, double duration) {
  RigidBody b = RigidBody::from_radii("top", 1.0, Vec3(0.3, -0.2, 0.5), Vec3(1.0, std::sqrt(2.0), std::sqrt(3.0)));
  b.gravity = false;
  SimulatorOptions o;
  const double omega = kTwoPi;
  o.dt = (kTwoPi / omega) / steps_per_period;
  o.tolerance = 1e-13;
  o.gravity = 0.0;
  Simulator s({b}, o);
  BodyState st;
  st.rotation = rotation_from_euler(Vec3(0.2, -0.1, 0.4));
  Vec3 wb = Vec3::Constant(0.02 * omega);
  wb[axis] = omega;
  st.angular_velocity = st.rotation * wb;
  st.position = Vec3(1.0, 2.0, 3.0);
  st.velocity = Vec3(0.1, 0.0, -0.2) - st.angular_velocity.cross(st.rotation * b.cog);  // CoG velocity (0.1, 0, -0.2)
  s.set_body_state(0, st);
  s.initialise();
  const Vec3 l0 = s.angular_momentum(0);
  const double e0 = s.kinetic_energy(0);
  SpinResult r;
  s.run(duration, [&](const Simulator& sim) {
    r.max_l_error = std::max(r.max_l_error, (sim.angular_momentum(0) - l0).norm() / l0.norm());
    r.max_e_error = std::max(r.max_e_error, std::abs(sim.kinetic_energy(0) - e0) / e0);
  });
  r.body_omega = s.body(0).rotation.transpose() * s.body(0).angular_velocity;
  return r;
}

TEST(SimRigidBody, MajorAxisSpinConservesMomentumAndEnergy) {
  const SpinResult r = spin(2, 100, 100.0);
  EXPECT_LT(r.max_l_error, 1e-4) << "angular momentum, relative, 100 s at 100 steps per spin period";
  EXPECT_LT(r.max_e_error, 1e-4) << "kinetic energy, relative";
  std::printf("major axis: |dL|/L = %.3e, |dE|/E = %.3e\n", r.max_l_error, r.max_e_error);
}

TEST(SimRigidBody, IntermediateAxisSpinConservesMomentumAndEnergy) {
  const SpinResult r = spin(1, 100, 30.0);  // tumbles: the intermediate axis is unstable
  EXPECT_LT(r.max_l_error, 1e-4);
  EXPECT_LT(r.max_e_error, 1e-4);
  std::printf("intermediate axis: |dL|/L = %.3e, |dE|/E = %.3e\n", r.max_l_error, r.max_e_error);
}

TEST(SimRigidBody, SpinErrorConvergesAtOrderTwo) {
  // body-frame angular velocity at t = 5 s against a fine reference
  const SpinResult ref = spin(1, 1600, 5.0);
  const SpinResult a = spin(1, 100, 5.0), b = spin(1, 200, 5.0);
  const double ea = (a.body_omega - ref.body_omega).norm(), eb = (b.body_omega - ref.body_omega).norm();
  const double order = std::log2(ea / eb);
  EXPECT_NEAR(order, 2.0, 0.25) << "trajectory errors " << ea << ", " << eb;
  // the scheme conserves energy and momentum exactly: only round-off and Newton tolerance remain
  EXPECT_LT(a.max_e_error, 1e-9);
  std::printf("observed order: trajectory %.3f (errors %.3e, %.3e); energy error %.3e, %.3e\n", order, ea, eb,
              a.max_e_error, b.max_e_error);
}

}  // namespace
}  // namespace coral::sim
