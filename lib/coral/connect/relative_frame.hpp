#pragma once
/// Relative kinematics of node B with respect to a frame S carried by node A, and the assembly of
/// a local load law into the 12-DOF ConnectorLoad with its consistent tangent. Every point-type
/// connector (spring-damper, fender, friction element, tensioner, keel guide, lifting line) writes
/// its law in the local frame and lets this helper do the rotations (doc/drafts/connectors.md §Theory).
///
/// Definitions (all inertial vectors unless marked "local"):
///   S = R_A R_s                       connector frame (R_s fixed orientation relative to node A)
///   d = p_B − p_A                     [m]
///   u = Sᵀ d − u₀                     local relative displacement [m]
///   φ = log(R_sᵀ R_Aᵀ R_B C₀ᵀ R_s)    local relative rotation vector [rad], C₀ = R_A0ᵀ R_B0 at rest
///   u̇ = Sᵀ (v_B − v_A − ω_A × d)      local relative velocity of B w.r.t. the point of A at B [m/s]
///   ω_r = Sᵀ (ω_B − ω_A)              local relative angular velocity [rad/s]
/// The local law gives g = (f, m): force on B and moment on B in S axes, with Kl = −∂g/∂(u, φ) and
/// Cl = −∂g/∂(u̇, ω_r). Loads: F_B = S f, M_B = S m, F_A = −F_B, M_A = −M_B − d × F_B (the pair is
/// balanced: the force on A acts on the line of action through B).
#include <cmath>

#include "coral/connect/connector.hpp"
#include "coral/core/rotation.hpp"

namespace coral::connect {

/// Rotation vector of a rotation matrix (angle in [0, π]) [rad].
Vec3 rotation_log(const Mat3& r);
/// Rotation matrix of a rotation vector (Rodrigues).
Mat3 rotation_exp(const Vec3& phi);
/// Inverse left Jacobian of SO(3): log(exp(ε) exp(φ)) = φ + J⁻¹(φ) ε + O(ε²).
Mat3 inverse_left_jacobian(const Vec3& phi);

struct RelativeState {
  Mat3 S = Mat3::Identity();  ///< connector frame → inertial
  Vec3 d = Vec3::Zero();      ///< p_B − p_A [m]
  Vec3 w = Vec3::Zero();      ///< v_B − v_A − ω_A × d [m/s] (inertial)
  Vec3 u = Vec3::Zero();      ///< local relative displacement [m]
  Vec3 phi = Vec3::Zero();    ///< local relative rotation vector [rad] (only with rotations)
  Vec3 udot = Vec3::Zero();   ///< local relative velocity [m/s]
  Vec3 omega_r = Vec3::Zero();///< local relative angular velocity [rad/s]
  Mat3 Jinv = Mat3::Identity();///< inverse left Jacobian at phi
  Vec3 omega_a = Vec3::Zero(), omega_b = Vec3::Zero();  ///< node angular velocities [rad/s]
  bool rotations = false;
};

/// Fixed geometry of a relative frame: orientation R_s of S in node A's frame, rest offset u₀ (local)
/// and rest relative orientation C₀ = R_A0ᵀ R_B0.
struct RelativeFrame {
  Mat3 Rs = Mat3::Identity();
  Vec3 u0 = Vec3::Zero();
  Mat3 C0 = Mat3::Identity();
  bool rotations = false;  ///< compute φ and ω_r (6-DOF springs); point connectors leave it false

  /// Sets u₀ and C₀ from a rest configuration (the connector is unstrained there).
  void set_rest(const NodeState& a, const NodeState& b);
  RelativeState state(const NodeState& a, const NodeState& b) const;
  /// Fills load.force/stiffness/damping from the local load g = (f, m) and its local Jacobians.
  void assemble(const RelativeState& s, const Vec6& g, const Mat6& Kl, const Mat6& Cl, ConnectorLoad& load) const;
  /// The whole evaluation of a connector defined by a local law: relative state, then
  /// local_law(s, g, K, C) (fills the local load and its Jacobians), then assemble().
  template <class LocalLaw>
  void evaluate(const NodeState& a, const NodeState& b, ConnectorLoad& load, LocalLaw&& local_law) const {
    const RelativeState s = state(a, b);
    Vec6 g;
    Mat6 K, C;
    local_law(s, g, K, C);
    assemble(s, g, K, C, load);
  }
};

/// Regularised sign: s(v) = v / sqrt(v² + ε²) and its derivative ds/dv (ε > 0) [-], [1/unit of v].
inline double smooth_sign(double v, double eps, double* dsdv) {
  const double q = std::sqrt(v * v + eps * eps);
  if (dsdv) *dsdv = eps * eps / (q * q * q);
  return v / q;
}

}  // namespace coral::connect
