#pragma once
/// Small helpers shared by the body load models (lib/coral/sim/load_*.hpp): the ramp of the
/// environmental loads and the mapping of point forces onto the generalised forces of a body.
///
/// Conventions (system_state.hpp): generalised force per body = (force, moment about the body
/// reference point), inertial axes; tangents in δq = (δx, δθ), δθ a small rotation vector in
/// inertial axes (R ← exp(skew δθ) R); LoadJacobian stiffness = −∂F/∂δq, damping = −∂F/∂q̇,
/// mass = −∂F/∂q̈.
#include <algorithm>
#include <cmath>

#include "coral/core/rotation.hpp"
#include "coral/core/types.hpp"
#include "coral/sim/system_state.hpp"

namespace coral::sim {

/// Ramp factor r(t) = (1 − cos(π t / T_r)) / 2 for 0 ≤ t < T_r, 0 before, 1 after (T_r ≤ 0: 1).
/// Used by every environmental load (waves, wind, current), so all start together.
inline double load_ramp(double t, double ramp) {
  if (!(ramp > 0.0) || t >= ramp) return 1.0;
  if (t <= 0.0) return 0.0;
  return 0.5 * (1.0 - std::cos(kPi * t / ramp));
}

/// Adds the generalised force of a point force f [N] applied at lever arm r [m] (inertial axes,
/// from the reference point) of body `body` to the 6N vector `force`: (f, r × f).
inline void add_point_force(Eigen::Ref<VecX> force, int body, const Vec3& r, const Vec3& f) {
  force.segment<3>(6 * body) += f;
  force.segment<3>(6 * body + 3) += r.cross(f);
}

}  // namespace coral::sim

namespace coral::sim {

/// d θ / d δθ for the rotation vector θ of R R₀ᵀ under the left perturbation R ← exp(skew δθ) R:
/// the inverse left Jacobian of SO(3),
///   J_l⁻¹(θ) = I − ½ [θ×] + (1/|θ|² − (1 + cos|θ|) / (2 |θ| sin|θ|)) [θ×]²
/// (e.g. Barfoot 2017, "State estimation for robotics", eq. 7.77a); I − ½[θ×] + [θ×]²/12 near 0.
inline Mat3 rotation_vector_tangent(const Vec3& theta) {
  const double a = theta.norm();
  const Mat3 s = skew(theta);
  const double c = a < 1e-4 ? 1.0 / 12.0 + a * a / 720.0 : 1.0 / (a * a) - (1.0 + std::cos(a)) / (2.0 * a * std::sin(a));
  return Mat3::Identity() - 0.5 * s + c * s * s;
}

/// ∂ξ/∂δq of the small-motion displacement ξ = (x − x₀, θ) of one body: diag(I, J_l⁻¹(θ)).
inline Mat6 displacement_tangent(const Vec6& displacement) {
  Mat6 t = Mat6::Identity();
  t.bottomRightCorner<3, 3>() = rotation_vector_tangent(displacement.tail<3>());
  return t;
}

/// Rotation vector of a rotation matrix (log map), |θ| ≤ π.
inline Vec3 rotation_vector(const Mat3& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.angle() * aa.axis();
}

/// exp(skew θ).
inline Mat3 rotation_matrix(const Vec3& theta) {
  const double a = theta.norm();
  if (a < 1e-300) return Mat3::Identity();
  return Eigen::AngleAxisd(a, theta / a).toRotationMatrix();
}

/// Adds the stiffness −∂F/∂δq of body `body`'s own 6 generalised coordinates by central
/// differences of `force6(BodyState) -> Vec6` (position and left rotation perturbed, velocities
/// held); rows `row_body`. Allocation-free when force6 is. Step: h_x = 1e-6 max(1, size) [m],
/// h_θ = 1e-7 [rad].
template <class Force6>
void add_fd_stiffness(const BodyState& s, int body, double size, Force6&& force6, LoadJacobian& jac) {
  const double hx = 1e-6 * std::max(1.0, size), ht = 1e-7;
  BodyState p = s;
  for (int j = 0; j < 6; ++j) {
    const double h = j < 3 ? hx : ht;
    Vec6 fp, fm;
    for (int sign : {1, -1}) {
      p = s;
      if (j < 3) {
        p.position[j] += sign * h;
      } else {
        Vec3 d = Vec3::Zero();
        d[j - 3] = sign * h;
        p.rotation = rotation_matrix(d) * s.rotation;
      }
      (sign > 0 ? fp : fm) = force6(p);
    }
    jac.stiffness.block<6, 1>(6 * body, 6 * body + j) -= (fp - fm) / (2.0 * h);
  }
}

}  // namespace coral::sim
