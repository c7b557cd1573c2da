#pragma once
/// Wind force on the wind areas of one body (THEORY-NOTES §2, dissertation §3.2):
///   F = ½ ρ_air C_s C_h A |V_r| V_r   or   F = C_eff |V_r| V_r   at the area's centre c (body frame),
/// V_r = r(t) V(t) ŵ − (relative ? horizontal velocity of the centre : 0), ŵ the wind heading
/// (direction the wind blows to), V(t) the case's wind speed at the reference height (mean +
/// fluctuation of coral-env's realisation; C_h carries the height effect, as API RP 2A's area
/// method), moment (R c) × F about the reference point. The projected area does not change with
/// the body's yaw (documented simplification). Tangent: damping analytic (relative velocity),
/// stiffness by central differences.
#include <string>
#include <vector>

#include "coral/core/types.hpp"
#include "coral/sim/system_state.hpp"

namespace coral::sim {

struct WindArea {
  Vec3 centre = Vec3::Zero();   ///< body frame, from the reference point [m]
  double coefficient = 0.0;     ///< ½ ρ_air C_s C_h A or C_eff [N/(m/s)²]
};

class WindLoad final : public Load {
 public:
  /// speed: V(t_k), t_k = k dt (a single value = constant wind); heading [rad].
  WindLoad(std::string name, int body, std::vector<WindArea> areas, std::vector<double> speed, double dt,
           double heading, double ramp, bool relative);
  const std::string& name() const override { return name_; }
  void add(const SystemState& state, Eigen::Ref<VecX> force, LoadJacobian* jacobian) const override;
  double speed(double t) const;  ///< V(t) without ramp [m/s]
  Vec6 body_force(const BodyState& s, double t, Mat6* damping) const;

 private:
  std::string name_;
  int body_;
  std::vector<WindArea> areas_;
  std::vector<double> speed_;
  double dt_, ramp_;
  Vec3 dir_;
  bool relative_;
  double size_ = 1.0;
};

}  // namespace coral::sim
