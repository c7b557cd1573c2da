#include "coral/connect/keel_guide.hpp"

#include <algorithm>
#include <cmath>

#include "coral/connect/contact_spring.hpp"

namespace coral::connect {

KeelGuide::KeelGuide(std::string name, const KeelGuideParams& p, const Vec3& axis) : name_(std::move(name)), p_(p) {
  frame_.Rs = frame_from_axis(axis);
}

double KeelGuide::local(const RelativeState& s, Vec6& g, Mat6& K, Mat6& C) const {
  g.setZero();
  K.setZero();
  C.setZero();
  const Eigen::Vector2d dh = s.u.head<2>();
  const double r = dh.norm();
  Eigen::Vector2d dN = Eigen::Vector2d::Zero();  // ∂N/∂d_h
  double Nh = 0.0;
  const double k = p_.stiffness, gap = p_.gap;
  if (gap <= 0.0) {
    g.head<2>() = -k * dh;
    K.topLeftCorner<2, 2>() = k * Eigen::Matrix2d::Identity();
    Nh = k * r;
    if (r > 0.0) dN = k * dh / r;
  } else if (r > gap) {
    const Eigen::Vector2d e = dh / r;
    g.head<2>() = -k * (r - gap) * e;
    K.topLeftCorner<2, 2>() =
        k * (Eigen::Matrix2d::Identity() - (gap / r) * (Eigen::Matrix2d::Identity() - e * e.transpose()));
    Nh = k * (r - gap);
    dN = k * e;
  }
  const double N = p_.preload + Nh;
  if (static_) return N;  // friction-free equilibrium
  const FrictionForce f = friction_force(p_.friction, trial_, s.u.z(), s.udot.z(), N);
  g[2] = f.f;
  K(2, 2) = -f.dfdx;
  K.block<1, 2>(2, 0) = -f.dfdN * dN.transpose();
  C(2, 2) = -f.dfdv;
  return N;
}

void KeelGuide::evaluate(double /*t*/, const NodeState& a, const NodeState& b, ConnectorLoad& load) const {
  frame_.evaluate(a, b, load, [this](const RelativeState& s, Vec6& g, Mat6& K, Mat6& C) { local(s, g, K, C); });
}

bool KeelGuide::trial_regime(double /*t*/, const NodeState& a, const NodeState& b) {
  if (switched_ || static_ || !trial_.initialised) return false;
  const RelativeState s = frame_.state(a, b);
  Vec6 g;
  Mat6 K, C;
  const double N = local(s, g, K, C);
  FrictionState st = trial_;
  if (!friction_commit(p_.friction, st, s.u.z(), s.udot.z(), N)) return false;
  trial_ = st;
  switched_ = true;
  return true;
}

bool KeelGuide::commit(double /*t*/, const NodeState& a, const NodeState& b) {
  const RelativeState s = frame_.state(a, b);
  Vec6 g;
  Mat6 K, C;
  const double N = local(s, g, K, C);
  // a regime switched by trial_regime is accepted as it is (the step was re-solved with it)
  const bool changed = switched_ || friction_commit(p_.friction, trial_, s.u.z(), s.udot.z(), N);
  state_ = trial_;
  switched_ = false;
  local(s, g, K, C);
  last_[0] = s.u.head<2>().norm();
  last_[1] = g.head<2>().norm();
  last_[2] = N;
  last_[3] = g[2];
  last_[4] = (p_.friction.mode == FrictionLaw::Mode::kStickSlip && state_.stuck) ? 1.0 : 0.0;
  return changed;
}

void KeelGuide::save_state(std::vector<double>& out) const {
  put_friction_state(out, state_);
  out.insert(out.end(), last_, last_ + 5);
}

void KeelGuide::restore_state(std::span<const double>& in) {
  const double* p = take_state(in, 9, name_);
  state_ = trial_ = get_friction_state(p);
  switched_ = false;
  std::copy(p + 4, p + 9, last_);
}

std::vector<ConnectorChannel> KeelGuide::channels() const {
  return {{name_ + ".offset", "m"},
          {name_ + ".contact_force", "N"},
          {name_ + ".normal_force", "N"},
          {name_ + ".friction_force", "N"},
          {name_ + ".stuck", "-"}};
}

void KeelGuide::channel_values(double* out) const { std::copy(last_, last_ + 5, out); }

}  // namespace coral::connect
