#pragma once
/// Coulomb friction element between two nodes along one axis (`type: friction`): the sliding
/// coordinate x = u_z, its rate v = u̇_z (S = R_A R_s, local z along the axis given in node A's
/// frame), a constant normal force N and the friction law of friction_law.hpp (smooth or stick–slip).
/// Only the axial force is produced; the other directions are free.
#include <string>

#include "coral/connect/friction_law.hpp"
#include "coral/connect/relative_frame.hpp"

namespace coral::connect {

class FrictionElement final : public Connector {
 public:
  FrictionElement(std::string name, const Vec3& axis, double normal_force, FrictionLaw law);
  void set_rest(const NodeState& a, const NodeState& b) override { frame_.set_rest(a, b); }
  const std::string& name() const override { return name_; }
  void evaluate(double t, const NodeState& a, const NodeState& b, ConnectorLoad& load) const override;
  bool commit(double t, const NodeState& a, const NodeState& b) override;
  void save_state(std::vector<double>& out) const override;
  void restore_state(std::span<const double>& in) override;
  std::vector<ConnectorChannel> channels() const override;
  void channel_values(double* out) const override;
  const FrictionState& state() const { return state_; }

 private:
  std::string name_;
  double normal_;
  FrictionLaw law_;
  FrictionState state_;
  RelativeFrame frame_;
  double last_[3] = {0, 0, 1};  // slide, force, stuck
};

}  // namespace coral::connect
