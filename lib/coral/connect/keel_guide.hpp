#pragma once
/// Keel / riser guide between a hull guide point (node A) and a riser node (node B), THEORY-NOTES §6
/// and Yang (2009) [2.200–2.201] (`type: keel_guide`).
///
/// Frame S = R_A R_s, local z along the guide axis (node A's frame). Horizontal offset d_h = u_xy,
/// r = |d_h|. Horizontal gap contact (circular guide of radial clearance g):
///   f_h = −k (r − g) d_h / r for r > g (f_h = −k d_h when g = 0), else 0;  N_h = |f_h|
/// Normal force for friction N = P + N_h (P preload [N]: a normal force from the guide rollers,
/// self-equilibrated horizontally, so it enters the friction only).
/// Vertical friction on the sliding coordinate x = u_z, v = u̇_z with the law of friction_law.hpp:
/// stick–slip (stuck when v reaches zero, slips again when the stick force exceeds μ_s N) or smooth.
#include <string>

#include "coral/connect/friction_law.hpp"
#include "coral/connect/relative_frame.hpp"

namespace coral::connect {

struct KeelGuideParams {
  double gap = 0.0;          ///< g [m] radial clearance ≥ 0
  double stiffness = 0.0;    ///< k [N/m] horizontal contact stiffness > 0
  double preload = 0.0;      ///< P [N] ≥ 0
  FrictionLaw friction;      ///< vertical friction (μ_d, μ_s, mode, width, stick stiffness)
};

class KeelGuide final : public Connector {
 public:
  KeelGuide(std::string name, const KeelGuideParams& p, const Vec3& axis);
  /// Re-measures the guide frame from node states (explicit use only: the generic set_rest keeps the
  /// offsets measured from the guide point, as the factory requires).
  void measure_rest(const NodeState& a, const NodeState& b) { frame_.set_rest(a, b); }
  const std::string& name() const override { return name_; }
  void evaluate(double t, const NodeState& a, const NodeState& b, ConnectorLoad& load) const override;
  bool commit(double t, const NodeState& a, const NodeState& b) override;
  bool trial_regime(double t, const NodeState& a, const NodeState& b) override;
  void set_static(bool on) override { static_ = on; }
  void save_state(std::vector<double>& out) const override;
  void restore_state(std::span<const double>& in) override;
  std::vector<ConnectorChannel> channels() const override;
  void channel_values(double* out) const override;
  const FrictionState& friction_state() const { return state_; }

 private:
  /// Local load; returns N.
  double local(const RelativeState& s, Vec6& g, Mat6& K, Mat6& C) const;
  std::string name_;
  KeelGuideParams p_;
  FrictionState state_;   ///< committed friction regime
  FrictionState trial_;   ///< regime of the current step's trials (= state_ unless trial_regime switched it)
  bool switched_ = false; ///< trial_regime switched in this step
  bool static_ = false;   ///< static equilibrium: no friction force
  RelativeFrame frame_;
  double last_[5] = {};
};

}  // namespace coral::connect
