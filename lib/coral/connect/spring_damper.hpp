#pragma once
/// 6-DOF linear spring and damper with principal axes between two nodes (`type: spring_damper`),
/// the connector of THEORY-NOTES §5 [2.69–2.73]: k = T_s k' T_sᵀ with k' diagonal in the spring axes.
///
/// Definition (exact for any size of relative motion, see relative_frame.hpp): with the spring
/// frame S = R_A R_s (R_s from axes_deg, relative to node A's frame) the local relative displacement
/// u = Sᵀ(p_B − p_A) − u₀ and the relative rotation vector φ = log(R_sᵀ R_Aᵀ R_B C₀ᵀ R_s) (C₀ the rest
/// relative orientation). Force and moment on B in spring axes:
///   f = f_pre − diag(k_t) u − diag(c_t) u̇,   m = m_pre − diag(k_r) φ − diag(c_r) ω_r.
/// The moment law uses the rotation vector itself (not the gradient of an energy), so the element is
/// conservative only for small relative rotations; its tangent is the exact derivative of this law.
#include <string>

#include "coral/connect/relative_frame.hpp"

namespace coral::connect {

class SpringDamper6 final : public Connector {
 public:
  /// stiffness: (k_x, k_y, k_z [N/m], k_rx, k_ry, k_rz [N m/rad]); damping likewise [N s/m, N m s/rad];
  /// axes: orientation of the spring axes in node A's frame.
  SpringDamper6(std::string name, const Vec6& stiffness, const Vec6& damping, const Mat3& axes = Mat3::Identity(),
                const Vec6& preload = Vec6::Zero());
  /// The spring is unstrained (apart from the preload) in this configuration.
  void set_rest(const NodeState& a, const NodeState& b) override { frame_.set_rest(a, b); }

  const std::string& name() const override { return name_; }
  void evaluate(double t, const NodeState& a, const NodeState& b, ConnectorLoad& load) const override;
  bool commit(double t, const NodeState& a, const NodeState& b) override;
  std::vector<ConnectorChannel> channels() const override;
  void channel_values(double* out) const override;

 private:
  std::string name_;
  Vec6 k_, c_, pre_;
  RelativeFrame frame_;
  Vec6 last_q_ = Vec6::Zero(), last_g_ = Vec6::Zero();
};

}  // namespace coral::connect
