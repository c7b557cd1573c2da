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
  force.segment<6>(6 * body_) -= k_ * s.displacement + b_ * v + b2_ * q;
  if (jac) {
    const int o = 6 * body_;
    jac->stiffness.block<6, 6>(o, o) += k_ * displacement_tangent(s.displacement);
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
  force += f0_;
  for (int i : active_)
    for (int j : active_) {
      const Vec6& xi = state.bodies[static_cast<size_t>(j)].displacement;
      force.segment<6>(6 * i).noalias() -= c_.block<6, 6>(6 * i, 6 * j) * xi;
      if (jac)
        jac->stiffness.block<6, 6>(6 * i, 6 * j) += c_.block<6, 6>(6 * i, 6 * j) * displacement_tangent(xi);
    }
}

}  // namespace coral::sim
