#pragma once
/// Frames and rotations. Orientation is held as a rotation matrix R (body -> inertial);
/// Euler angles (roll phi, pitch theta, yaw psi; sequence z-y'-x'') only at I/O:
/// R = Rz(psi) Ry(theta) Rx(phi).
#include "coral/core/types.hpp"

namespace coral {

/// Skew-symmetric cross-product matrix: skew(a) b = a x b.
inline Mat3 skew(const Vec3& a) {
  Mat3 s;
  s << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return s;
}

/// Rotation matrix from roll, pitch, yaw [rad] (z-y'-x'' sequence).
Mat3 rotation_from_euler(const Vec3& roll_pitch_yaw);

/// Roll, pitch, yaw [rad] of a rotation matrix (inverse of rotation_from_euler;
/// pitch in [-pi/2, pi/2]).
Vec3 euler_from_rotation(const Mat3& r);

/// 6x6 rigid-body transfer matrix from motions at the reference point to the
/// motion of a point at offset p (small motions): u_p = u + theta x p.
/// Rows: translation of the point (3) and rotation (3).
Mat6 rigid_transfer(const Vec3& p);

/// Velocity/displacement Jacobian of a point at offset p: u_p = J x, J = [I, -skew(p)] (3x6).
Eigen::Matrix<double, 3, 6> point_jacobian(const Vec3& p);

}  // namespace coral
