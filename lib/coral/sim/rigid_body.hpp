#pragma once
/// Rigid-body mass properties and the rotation-group helpers of the simulator.
///
/// A body is described about its reference point O (the point whose motion is reported as
/// surge … yaw) by its mass m [kg], the CoG offset b_g [m] (body frame, from O) and the inertia
/// tensor I_G [kg m²] about the CoG in body axes. The integrator works at the CoG (see
/// simulator.hpp): linear momentum p = m v_G, angular momentum L = R I_G Rᵀ ω (inertial axes).
#include <string>

#include "coral/core/types.hpp"

namespace coral::sim {

struct RigidBody {
  std::string name;
  double mass = 0.0;                    ///< [kg] > 0
  Vec3 cog = Vec3::Zero();              ///< [m] CoG, body frame, relative to the reference point
  Mat3 inertia_cog = Mat3::Zero();      ///< [kg m²] about the CoG, body axes, symmetric positive definite
  Vec3 rest_position = Vec3::Zero();    ///< [m] reference point at rest (reference of BodyState::displacement)
  Mat3 rest_rotation = Mat3::Identity();///< body → inertial at rest
  bool gravity = true;                  ///< the body's weight m g acts at its instantaneous CoG

  /// From mass, CoG and radii of gyration [m] about the CoG (principal body axes).
  static RigidBody from_radii(std::string name, double mass, const Vec3& cog, const Vec3& radii);
  /// From a 6×6 mass matrix about the reference point in body axes: m = M₁₁, b_g from the
  /// coupling block m [b_g×], I_G = M_rr − m (|b_g|² 1 − b_g b_gᵀ). Only the rigid-body part is
  /// used (a translational block that is not m·1 is rejected by check()).
  static RigidBody from_mass_matrix(std::string name, const Mat6& m);
  /// 6×6 mass matrix about the reference point, body axes (the inverse of from_mass_matrix).
  Mat6 mass_matrix() const;
  /// Throws ConfigError naming the body when mass/inertia are not physical.
  void check() const;
};

/// exp(skew(θ)): rotation by the rotation vector θ [rad] (Rodrigues).
Mat3 so3_exp(const Vec3& theta);
/// Rotation vector of a rotation matrix (|θ| ≤ π).
Vec3 so3_log(const Mat3& r);
/// Left Jacobian of SO(3): exp(skew(θ + δ)) = exp(skew(J_l(θ) δ)) exp(skew(θ)) + O(δ²).
Mat3 so3_left_jacobian(const Vec3& theta);

}  // namespace coral::sim
