#pragma once
/// Small helpers shared by the body load models (lib/coral/sim/load_*.hpp): the ramp of the
/// environmental loads and the mapping of point forces onto the generalised forces of a body.
///
/// Conventions (system_state.hpp): generalised force per body = (force, moment about the body
/// reference point), inertial axes; tangents in δq = (δx, δθ), δθ a small rotation vector in
/// inertial axes (R ← exp(skew δθ) R); LoadJacobian stiffness = −∂F/∂δq, damping = −∂F/∂q̇,
/// mass = −∂F/∂q̈.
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
