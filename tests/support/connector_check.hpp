#pragma once
/// Jacobian check of a connect::Connector: its stiffness (−∂force/∂δ, δ = node translations and
/// small rotation vectors, R ← exp(skew(δθ)) R) and damping (−∂force/∂velocities) against central
/// finite differences of evaluate(), through the shared checker of jacobian_check.hpp.
#include <Eigen/Geometry>
#include <algorithm>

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
    // Round-off floor: central differences of loads of size |F| carry absolute noise
    // n ≈ 10 eps |F|∞ / h. A column is compared against at least n / 1e-7, so the noise alone reads as
    // ≤ 1e-7 and an error of the size of the column's own entries still shows (e.g. 65 vs 1e5 → 6e-4).
    const double jmax = std::max(J.cwiseAbs().maxCoeff(), 1e-300);
    const double noise = 10.0 * 2.2e-16 * base.force.cwiseAbs().maxCoeff() / (rel_step * typ.minCoeff());
    const double floor = std::max(1e-8, noise / 1e-7 / jmax);
    (vel ? out.damping : out.stiffness) = check_jacobian(residual, Eigen::VectorXd::Zero(12), J, typ, rel_step, floor);
  }
  return out;
}

}  // namespace coral::test
