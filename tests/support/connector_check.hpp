#pragma once
/// Jacobian check of a connect::Connector: its stiffness (−∂force/∂δ, δ = node translations and
/// small rotation vectors, R ← exp(skew(δθ)) R) and damping (−∂force/∂velocities) against central
/// finite differences of evaluate(), through the shared checker of jacobian_check.hpp.
#include <Eigen/Geometry>

#include "coral/connect/connector.hpp"
#include "jacobian_check.hpp"

namespace coral::test {

struct ConnectorCheck {
  JacobianCheck stiffness, damping;
  double force_norm = 0.0;
};

/// Perturbs node states by x = (δp_A, δθ_A, δp_B, δθ_B) (positions) or (δv_A, δω_A, δv_B, δω_B).
inline void perturb_nodes(const Eigen::VectorXd& x, bool velocities, connect::NodeState& a, connect::NodeState& b) {
  connect::NodeState* n[2] = {&a, &b};
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector3d dp = x.segment<3>(6 * k), dth = x.segment<3>(6 * k + 3);
    if (velocities) {
      n[k]->velocity += dp;
      n[k]->angular_velocity += dth;
    } else {
      n[k]->position += dp;
      const double ang = dth.norm();
      if (ang > 0.0) n[k]->rotation = Eigen::AngleAxisd(ang, dth / ang).toRotationMatrix() * n[k]->rotation;
    }
  }
}

/// length_scale [m] and velocity_scale [m/s] set the finite-difference steps (rel_step times them;
/// rotations use 1 rad and 1 rad/s times rel_step unless angle_scale is given).
inline ConnectorCheck check_connector(const connect::Connector& c, double t, const connect::NodeState& a,
                                      const connect::NodeState& b, double length_scale = 1.0,
                                      double velocity_scale = 1.0, double rel_step = 1e-6, double angle_scale = 1.0) {
  ConnectorCheck out;
  connect::ConnectorLoad base;
  c.evaluate(t, a, b, base);
  out.force_norm = base.force.norm();
  for (int mode = 0; mode < 2; ++mode) {
    const bool vel = mode == 1;
    Eigen::VectorXd typ(12);
    for (int k = 0; k < 2; ++k) {
      typ.segment<3>(6 * k).setConstant(vel ? velocity_scale : length_scale);
      typ.segment<3>(6 * k + 3).setConstant(angle_scale * (vel ? velocity_scale / length_scale : 1.0));
    }
    auto residual = [&](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
      connect::NodeState pa = a, pb = b;
      perturb_nodes(x, vel, pa, pb);
      connect::ConnectorLoad l;
      c.evaluate(t, pa, pb, l);
      r = -l.force;
    };
    const Eigen::MatrixXd J = vel ? Eigen::MatrixXd(base.damping) : Eigen::MatrixXd(base.stiffness);
    (vel ? out.damping : out.stiffness) = check_jacobian(residual, Eigen::VectorXd::Zero(12), J, typ, rel_step);
  }
  return out;
}

}  // namespace coral::test
