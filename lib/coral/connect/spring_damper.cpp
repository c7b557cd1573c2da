#include "coral/connect/spring_damper.hpp"

namespace coral::connect {

SpringDamper6::SpringDamper6(std::string name, const Vec6& stiffness, const Vec6& damping, const Mat3& axes,
                             const Vec6& preload)
    : name_(std::move(name)), k_(stiffness), c_(damping), pre_(preload) {
  frame_.Rs = axes;
  frame_.rotations = true;
}

void SpringDamper6::evaluate(double /*t*/, const NodeState& a, const NodeState& b, ConnectorLoad& load) const {
  const RelativeState s = frame_.state(a, b);
  Vec6 q, qd;
  q << s.u, s.phi;
  qd << s.udot, s.omega_r;
  const Vec6 g = pre_ - k_.cwiseProduct(q) - c_.cwiseProduct(qd);
  const Mat6 K = k_.asDiagonal();
  const Mat6 C = c_.asDiagonal();
  frame_.assemble(s, g, K, C, load);
}

bool SpringDamper6::commit(double /*t*/, const NodeState& a, const NodeState& b) {
  const RelativeState s = frame_.state(a, b);
  last_q_ << s.u, s.phi;
  Vec6 qd;
  qd << s.udot, s.omega_r;
  last_g_ = pre_ - k_.cwiseProduct(last_q_) - c_.cwiseProduct(qd);
  return false;
}

std::vector<ConnectorChannel> SpringDamper6::channels() const {
  std::vector<ConnectorChannel> ch;
  const char* ax[3] = {"x", "y", "z"};
  for (const char* a : ax) ch.push_back({name_ + ".u" + a, "m"});
  for (const char* a : ax) ch.push_back({name_ + ".phi" + a, "rad"});
  for (const char* a : ax) ch.push_back({name_ + ".f" + a, "N"});
  for (const char* a : ax) ch.push_back({name_ + ".m" + a, "N m"});
  return ch;
}

void SpringDamper6::channel_values(double* out) const {
  for (int i = 0; i < 6; ++i) out[i] = last_q_[i];
  for (int i = 0; i < 6; ++i) out[6 + i] = last_g_[i];
}

}  // namespace coral::connect
