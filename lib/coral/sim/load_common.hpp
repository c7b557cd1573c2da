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
#include <vector>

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

/// Inertial moment of a generalised moment q_θ [N m] conjugate to the rotation vector θ of the
/// small-motion displacement ξ: M = J_l⁻ᵀ(θ) q_θ, so that M·δφ = q_θ·δθ for every small rotation δφ
/// (δθ = J_l⁻¹(θ) δφ). With this map a constant q or q = −C ξ (C symmetric) derives from the potential
/// −q·ξ or ½ ξᵀCξ at any rotation, i.e. does no work over a closed cycle; applying q_θ directly as an
/// inertial couple does not (a couple of fixed direction is not conservative in 3-D rotation: for the
/// linear hydrostatics and the mean pitch moment of a pitched spar it feeds energy into roll-yaw
/// motion at a rate ∝ C₅₅ θ_pitch, doc/theory.md §"Generalised forces of the small-motion models").
inline Vec3 generalised_moment(const Vec3& theta, const Vec3& q) {
  return rotation_vector_tangent(theta).transpose() * q;
}

/// ∂/∂θ of generalised_moment(θ, q) at fixed q [N m/rad]. With s = [θ×], a = |θ|,
/// J_l⁻ᵀ = I + ½ s + c(a) s² and c(a) = 1/a² − cot(a/2)/(2a):
///   ∂(J_l⁻ᵀ q)/∂θ = −½ [q×] + c ((θ·q) I + θ qᵀ − 2 q θᵀ) + (c′(a)/a) (s² q) θᵀ,
///   c′(a) = −2/a³ + cot(a/2)/(2a²) + 1/(4a sin²(a/2));  c → 1/12, c′/a → 1/360 as a → 0.
inline Mat3 generalised_moment_derivative(const Vec3& theta, const Vec3& q) {
  const double a = theta.norm();
  double c = 0.0, dc_a = 0.0;
  if (a < 1e-4) {
    c = 1.0 / 12.0 + a * a / 720.0;
    dc_a = 1.0 / 360.0;
  } else {
    const double h = 0.5 * a, cot = std::cos(h) / std::sin(h), s2 = std::sin(h) * std::sin(h);
    c = 1.0 / (a * a) - cot / (2.0 * a);
    dc_a = (-2.0 / (a * a * a) + cot / (2.0 * a * a) + 1.0 / (4.0 * a * s2)) / a;
  }
  const Mat3 s = skew(theta);
  return -0.5 * skew(q) + c * (theta.dot(q) * Mat3::Identity() + theta * q.transpose() - 2.0 * q * theta.transpose()) +
         dc_a * (s * s * q) * theta.transpose();
}

/// Adds a generalised force q = (F, q_θ) of body `body` conjugate to its displacement ξ (the small-
/// motion models: hydrostatics, linear matrices, wave excitation) to the 6N vector `force` as the
/// inertial force and moment (F, J_l⁻ᵀ(θ) q_θ) (generalised_moment). With `jac`, adds the stiffness of
/// that map at fixed q, −∂M/∂δθ = −(∂M/∂θ) J_l⁻¹(θ); the caller adds its own −∂q/∂ξ mapped with
/// generalised_stiffness.
inline void add_generalised_force(Eigen::Ref<VecX> force, int body, const Vec6& xi, const Vec6& q, LoadJacobian* jac) {
  const Vec3 theta = xi.tail<3>();
  force.segment<3>(6 * body) += q.head<3>();
  force.segment<3>(6 * body + 3) += generalised_moment(theta, q.tail<3>());
  if (jac)
    jac->stiffness.block<3, 3>(6 * body + 3, 6 * body + 3) -=
        generalised_moment_derivative(theta, q.tail<3>()) * rotation_vector_tangent(theta);
}

/// Stiffness −∂F/∂δq of a generalised force q(ξ) with −∂q/∂ξ = K between bodies i (rows, ξ_i) and j
/// (columns, ξ_j), mapped as add_generalised_force: diag(I, J_l⁻ᵀ(θ_i)) K diag(I, J_l⁻¹(θ_j)).
template <class Matrix>
inline Mat6 generalised_stiffness(const Vec6& xi_i, const Matrix& k, const Vec6& xi_j) {
  return displacement_tangent(xi_i).transpose() * k * displacement_tangent(xi_j);
}

/// Adds time-only generalised forces given per system DOF (value[k] on DOF dofs[k], in any order)
/// body by body through add_generalised_force (with `jac`: the stiffness of the map).
inline void add_dof_forces(const SystemState& state, const std::vector<int>& dofs, const VecX& value,
                           Eigen::Ref<VecX> force, LoadJacobian* jac) {
  for (size_t k = 0; k < dofs.size(); ++k) {
    const int b = dofs[k] / 6;
    bool seen = false;
    for (size_t j = 0; j < k && !seen; ++j) seen = dofs[j] / 6 == b;
    if (seen) continue;
    Vec6 q = Vec6::Zero();
    for (size_t j = k; j < dofs.size(); ++j)
      if (dofs[j] / 6 == b) q[dofs[j] % 6] += value[static_cast<Eigen::Index>(j)];
    add_generalised_force(force, b, state.bodies[static_cast<size_t>(b)].displacement, q, jac);
  }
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
