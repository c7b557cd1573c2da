#include "coral/connect/friction_element.hpp"

#include <algorithm>

#include "coral/connect/contact_spring.hpp"

namespace coral::connect {

FrictionElement::FrictionElement(std::string name, const Vec3& axis, double normal_force, FrictionLaw law)
    : name_(std::move(name)), normal_(normal_force), law_(law) {
  frame_.Rs = frame_from_axis(axis);
}

void FrictionElement::evaluate(double /*t*/, const NodeState& a, const NodeState& b, ConnectorLoad& load) const {
  const RelativeState s = frame_.state(a, b);
  const FrictionForce f = friction_force(law_, state_, s.u.z(), s.udot.z(), normal_);
  Vec6 g = Vec6::Zero();
  Mat6 K = Mat6::Zero(), C = Mat6::Zero();
  g[2] = f.f;
  K(2, 2) = -f.dfdx;
  C(2, 2) = -f.dfdv;
  frame_.assemble(s, g, K, C, load);
}

bool FrictionElement::commit(double /*t*/, const NodeState& a, const NodeState& b) {
  const RelativeState s = frame_.state(a, b);
  const bool changed = friction_commit(law_, state_, s.u.z(), s.udot.z(), normal_);
  last_[0] = s.u.z();
  last_[1] = friction_force(law_, state_, s.u.z(), s.udot.z(), normal_).f;
  last_[2] = (law_.mode == FrictionLaw::Mode::kStickSlip && state_.stuck) ? 1.0 : 0.0;
  return changed;
}

void FrictionElement::save_state(std::vector<double>& out) const {
  put_friction_state(out, state_);
  out.insert(out.end(), last_, last_ + 3);
}

void FrictionElement::restore_state(std::span<const double>& in) {
  const double* p = take_state(in, 7, name_);
  state_ = get_friction_state(p);
  std::copy(p + 4, p + 7, last_);
}

std::vector<ConnectorChannel> FrictionElement::channels() const {
  return {{name_ + ".slide", "m"}, {name_ + ".force", "N"}, {name_ + ".stuck", "-"}};
}

void FrictionElement::channel_values(double* out) const { std::copy(last_, last_ + 3, out); }

}  // namespace coral::connect
