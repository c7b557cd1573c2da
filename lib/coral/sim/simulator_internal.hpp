#pragma once
/// Private data of sim::Simulator shared by its translation units (simulator*.cpp).
#include <memory>

#include "coral/sim/simulator.hpp"

namespace coral::sim {

/// Integrator data of one body: committed values at t_n and the trial at t_{n+1} (CoG, inertial).
struct Simulator::BodyData {
  // committed (t_n)
  Vec3 xg = Vec3::Zero(), vg = Vec3::Zero(), ag = Vec3::Zero();
  Mat3 R = Mat3::Identity();
  Vec3 w = Vec3::Zero(), alpha = Vec3::Zero();
  Vec6 h = Vec6::Zero();   ///< momenta (p, L) [N s, N m s]
  Vec6 G = Vec6::Zero();   ///< generalised force at the CoG = ḣ [N, N m]
  // trial (t_{n+1}): unknowns and derived values
  Vec3 xg1 = Vec3::Zero(), dth = Vec3::Zero();
  Mat3 R1 = Mat3::Identity(), Jl = Mat3::Identity(), E = Mat3::Identity();  ///< E = exp(skew(Δθ))
  Vec3 vg1 = Vec3::Zero(), ag1 = Vec3::Zero(), w1 = Vec3::Zero(), alpha1 = Vec3::Zero();
  Vec6 h1 = Vec6::Zero(), G1 = Vec6::Zero();
  Vec3 force_o = Vec3::Zero();  ///< total force of loads/lines/connectors at the trial [N]
  double scale_x = 1.0, scale_r = 1.0;  ///< residual → equivalent displacement [m/N, rad/(N m)]
};

/// Reference-point state of a body from its CoG kinematics (position xg [m], velocity vg [m/s],
/// acceleration ag [m/s²]) and rotation (R, ω [rad/s], ω̇ [rad/s²], inertial axes): the rigid-body
/// transfer from the CoG at R·cog to the reference point, and the small-motion displacement from rest.
inline void reference_point_state(const RigidBody& b, const Mat3& R, const Vec3& xg, const Vec3& vg, const Vec3& ag,
                                  const Vec3& w, const Vec3& alpha, BodyState& s) {
  const Vec3 c = R * b.cog;
  s.rotation = R;
  s.position = xg - c;
  s.angular_velocity = w;
  s.velocity = vg - w.cross(c);
  s.angular_acceleration = alpha;
  s.acceleration = ag - alpha.cross(c) - w.cross(w.cross(c));
  s.displacement.head<3>() = s.position - b.rest_position;
  s.displacement.tail<3>() = so3_log(R * b.rest_rotation.transpose());
}

struct Simulator::ConnectorLink {
  std::unique_ptr<connect::Connector> connector;
  Attachment a, b;
  connect::ConnectorLoad load;
};

/// Node state of an attachment for a body state (ground: fixed point).
inline connect::NodeState node_state(const Attachment& at, const std::vector<BodyState>& bodies) {
  connect::NodeState n;
  if (at.body < 0) {
    n.position = at.point;
    return n;
  }
  const BodyState& b = bodies[static_cast<size_t>(at.body)];
  n.position = b.point(at.point);
  n.rotation = b.rotation;
  n.velocity = b.point_velocity(at.point);
  n.angular_velocity = b.angular_velocity;
  return n;
}

}  // namespace coral::sim
