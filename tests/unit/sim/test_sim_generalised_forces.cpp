/// Generalised forces of the small-motion load models (load_common.hpp add_generalised_force): the
/// moment map M = J_l⁻ᵀ(θ) q_θ, its tangent, the zero work of a constant generalised moment over a
/// closed rotation cycle, and an undamped pitched hull (linear hydrostatics + a constant pitch
/// moment, the mean drift of a spar in a storm) whose energy stays constant while roll and yaw stay
/// small (doc/theory.md, "Generalised forces of the small-motion models").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coral/sim/load_common.hpp"
#include "coral/sim/load_linear.hpp"
#include "coral/sim/simulator.hpp"

namespace coral::sim {
namespace {

TEST(GeneralisedForces, MomentDerivativeEqualsFiniteDifferences) {
  const Vec3 q(2.0e6, -1.5e6, 0.7e6);
  for (const Vec3& theta : {Vec3(0.15, -0.2, 0.1), Vec3(1e-6, 2e-6, -1e-6), Vec3(0.0, 1.1, -0.4)}) {
    const Mat3 d = generalised_moment_derivative(theta, q);
    Mat3 fd;
    const double h = 1e-6;
    for (int j = 0; j < 3; ++j) {
      Vec3 tp = theta, tm = theta;
      tp[j] += h, tm[j] -= h;
      fd.col(j) = (generalised_moment(tp, q) - generalised_moment(tm, q)) / (2.0 * h);
    }
    const double err = (d - fd).cwiseAbs().maxCoeff() / q.norm();
    EXPECT_LT(err, 1e-7) << "theta " << theta.transpose() << "\nanalytic\n" << d << "\nfinite differences\n" << fd;
  }
}

/// Work of a moment field M(R) along a closed loop of rotations R(s) = exp(θ(s)×) R₀, s ∈ [0, 1]:
/// W = ∮ M · ω ds with ω the inertial rotation rate (left increments), midpoint rule.
template <class Moment>
double loop_work(Moment&& moment, int n) {
  auto theta_of = [](double s) {
    const double a = kTwoPi * s;
    return Vec3(0.05 * std::sin(a), 0.17 + 0.03 * std::sin(2.0 * a), 0.08 * std::cos(a) - 0.08);
  };
  double w = 0.0;
  for (int k = 0; k < n; ++k) {
    const double s0 = static_cast<double>(k) / n, s1 = static_cast<double>(k + 1) / n;
    const Mat3 r0 = rotation_matrix(theta_of(s0)), r1 = rotation_matrix(theta_of(s1));
    const Vec3 dphi = rotation_vector(r1 * r0.transpose());            // inertial increment
    const Vec3 mid = rotation_vector(rotation_matrix(0.5 * dphi) * r0);  // rotation vector at the midpoint
    w += moment(mid).dot(dphi);
  }
  return w;
}

TEST(GeneralisedForces, ConstantGeneralisedMomentDoesNoWorkOverACycle) {
  // a spar's mean pitch moment with its linear restoring (C₆₆ = 0): q_θ = M₀ e_y − C θ
  const double c = 4.0e10, m0 = c * 0.17;
  auto q_of = [&](const Vec3& th) { return Vec3(-c * th.x(), m0 - c * th.y(), 0.0); };
  const double mapped = loop_work([&](const Vec3& th) { return generalised_moment(th, q_of(th)); }, 4000);
  const double direct = loop_work([&](const Vec3& th) { return q_of(th); }, 4000);
  const double scale = m0 * 0.08;  // work of M₀ over the loop's amplitude
  std::printf("work over a closed rotation cycle: generalised map %.3e J, inertial couple %.3e J (scale %.3e J)\n",
              mapped, direct, scale);
  EXPECT_LT(std::abs(mapped), 1e-6 * scale) << "the generalised moment must derive from a potential";
  EXPECT_GT(std::abs(direct), 1e-3 * scale) << "the inertial couple is expected to do work (the loop is not flat)";
}

TEST(GeneralisedForces, PitchedHullKeepsItsEnergyAndItsYaw) {
  // Spar-like body, no gravity: linear hydrostatics C (roll/pitch 34 s, yaw 29 s by a mooring-like
  // yaw spring), a constant pitch moment that holds it at 10° of pitch, undamped. Start at that
  // pitch with a 1e-3 rad roll and yaw perturbation. Energy = kinetic + ½ ξᵀCξ − q₀·ξ.
  RigidBody b;
  b.name = "spar";
  b.mass = 2.5e8;
  b.inertia_cog = Vec3(1.2e12, 1.2e12, 5.0e9).asDiagonal();
  b.gravity = false;
  Mat6 c = Mat6::Zero();
  c.diagonal() << 4.0e5, 4.0e5, 3.0e7, 4.0e10, 4.0e10, 2.3e8;
  const double pitch = 10.0 * kPi / 180.0;
  VecX f0 = VecX::Zero(6);
  f0[4] = c(4, 4) * pitch;
  SimulatorOptions o;
  const double t_short = kTwoPi * std::sqrt(5.0e9 / 2.3e8);
  o.dt = t_short / 40.0;
  o.tolerance = 1e-12;
  Simulator s({b}, o);
  s.add_load(std::make_unique<HydrostaticLoad>("hydrostatics", f0, MatX(c)));
  BodyState st;
  st.rotation = rotation_matrix(Vec3(1e-3, pitch, 1e-3));
  s.set_body_state(0, st);
  auto energy = [&]() {
    const Vec6& xi = s.body(0).displacement;
    return s.kinetic_energy(0) + 0.5 * xi.dot(c * xi) - f0.dot(xi);
  };
  s.initialise();
  Vec6 xi_eq = Vec6::Zero();
  xi_eq[4] = pitch;
  const double e0 = energy(), e_pert = e0 - (0.5 * xi_eq.dot(c * xi_eq) - f0.dot(xi_eq));  // perturbation energy
  const double periods = 1000.0;
  double worst = 0.0, yaw = 0.0;
  s.run(periods * t_short, [&](const Simulator& sim) {
    worst = std::max(worst, std::abs(energy() - e0));
    yaw = std::max(yaw, std::abs(sim.body(0).displacement[5]));
  });
  const double yaw_bound = std::sqrt(2.0 * e_pert / c(5, 5));  // all of the perturbation's energy in yaw
  std::printf("pitched hull, %.0f yaw periods at 40 steps: energy error %.3e of the perturbation energy %.3e J; "
              "max yaw %.3e rad (energy bound %.3e rad)\n",
              periods, worst / e_pert, e_pert, yaw, yaw_bound);
  EXPECT_LT(worst / e_pert, 1e-2) << "energy drift relative to the energy of the perturbation";
  EXPECT_LT(yaw, 1.05 * yaw_bound) << "yaw must stay within what the perturbation's energy allows";
}

}  // namespace
}  // namespace coral::sim
