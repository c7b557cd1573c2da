#include "coral/sim/load_linear.hpp"

#include <cmath>
#include <stdexcept>

#include "coral/sim/load_common.hpp"

namespace coral::sim {

LinearMatrixLoad::LinearMatrixLoad(std::string name, int body, const Mat6& stiffness, const Mat6& damping,
                                   const Mat6& quadratic)
    : name_(std::move(name)), body_(body), k_(stiffness), b_(damping), b2_(quadratic) {}

void LinearMatrixLoad::add(const SystemState& state, Eigen::Ref<VecX> force, LoadJacobian* jac) const {
  const BodyState& s = state.bodies[static_cast<size_t>(body_)];
  const Vec6 v = s.generalised_velocity();
  const Vec6 av = v.cwiseAbs();
  const Vec6 q = av.cwiseProduct(v);
  // the stiffness force −K ξ is a generalised force conjugate to ξ (conservative for symmetric K);
  // the damping acts on the velocities (ẋ, ω) directly
  force.segment<6>(6 * body_) -= b_ * v + b2_ * q;
  add_generalised_force(force, body_, s.displacement, -k_ * s.displacement, jac);
  if (jac) {
    const int o = 6 * body_;
    jac->stiffness.block<6, 6>(o, o) += generalised_stiffness(s.displacement, k_, s.displacement);
    jac->damping.block<6, 6>(o, o) += b_ + b2_ * (2.0 * av).asDiagonal();
  }
}

double ExternalForce::factor(double t) const {
  if (t < start) return 0.0;
  if (release >= 0.0 && t >= release) return 0.0;
  return load_ramp(t - start, ramp);
}

ExternalForceLoad::ExternalForceLoad(std::string name, int body, const ExternalForce& f)
    : name_(std::move(name)), body_(body), f_(f) {}

void ExternalForceLoad::add(const SystemState& state, Eigen::Ref<VecX> force, LoadJacobian* jac) const {
  const double s = f_.factor(state.time);
  if (s == 0.0) return;
  const BodyState& b = state.bodies[static_cast<size_t>(body_)];
  const Vec3 r = b.rotation * f_.point;
  const Vec3 f = s * f_.force;
  force.segment<3>(6 * body_) += f;
  force.segment<3>(6 * body_ + 3) += s * f_.moment + r.cross(f);
  if (jac) {
    // d(r × f)/dδθ = [f×][r×]  (r = R p rotates with the body)
    jac->stiffness.block<3, 3>(6 * body_ + 3, 6 * body_ + 3) -= skew(f) * skew(r);
  }
}

HydrostaticLoad::HydrostaticLoad(std::string name, VecX rest_force, MatX stiffness)
    : name_(std::move(name)), f0_(std::move(rest_force)), c_(std::move(stiffness)) {
  if (c_.rows() != f0_.size() || c_.cols() != f0_.size() || f0_.size() % 6 != 0)
    throw std::invalid_argument("HydrostaticLoad: sizes of the rest force and the stiffness differ");
  for (int b = 0; b < static_cast<int>(f0_.size() / 6); ++b)
    if (c_.middleRows(6 * b, 6).cwiseAbs().maxCoeff() > 0 || c_.middleCols(6 * b, 6).cwiseAbs().maxCoeff() > 0 ||
        f0_.segment<6>(6 * b).cwiseAbs().maxCoeff() > 0)
      active_.push_back(b);
}

void HydrostaticLoad::add(const SystemState& state, Eigen::Ref<VecX> force, LoadJacobian* jac) const {
  // q_i = F₀_i − Σ_j C_ij ξ_j, a generalised force conjugate to ξ_i (load_common.hpp
  // add_generalised_force): the restoring moment then derives from ½ ξᵀCξ at any rotation
  for (int i : active_) {
    const Vec6& xi_i = state.bodies[static_cast<size_t>(i)].displacement;
    Vec6 q = f0_.segment<6>(6 * i);
    for (int j : active_) {
      const Vec6& xi_j = state.bodies[static_cast<size_t>(j)].displacement;
      q.noalias() -= c_.block<6, 6>(6 * i, 6 * j) * xi_j;
      if (jac) jac->stiffness.block<6, 6>(6 * i, 6 * j) += generalised_stiffness(xi_i, c_.block<6, 6>(6 * i, 6 * j), xi_j);
    }
    add_generalised_force(force, i, xi_i, q, jac);
  }
}

}  // namespace coral::sim
