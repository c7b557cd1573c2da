#pragma once
// Small loads for the simulator tests (independent of the production load models).
#include <cmath>
#include <string>

#include "coral/sim/system_state.hpp"

namespace coral::sim::test {

/// F = F0 − K ξ − C v on all bodies (6N), ξ = BodyState::displacement, v = (ẋ, ω). The tangent takes
/// ∂ξ/∂δq ≈ 1 (exact for translations; rotations: small angles).
class SpringLoad final : public Load {
 public:
  SpringLoad(MatX k, MatX c, VecX f0) : k_(std::move(k)), c_(std::move(c)), f0_(std::move(f0)) {}
  const std::string& name() const override { return name_; }
  void add(const SystemState& s, Eigen::Ref<VecX> force, LoadJacobian* j) const override {
    const Eigen::Index n = static_cast<Eigen::Index>(s.bodies.size());
    VecX xi(6 * n), v(6 * n);
    for (Eigen::Index i = 0; i < n; ++i) {
      xi.segment<6>(6 * i) = s.bodies[static_cast<size_t>(i)].displacement;
      v.segment<6>(6 * i) = s.bodies[static_cast<size_t>(i)].generalised_velocity();
    }
    force += f0_ - k_ * xi - c_ * v;
    if (j) {
      j->stiffness += k_;
      j->damping += c_;
    }
  }

 private:
  std::string name_ = "spring";
  MatX k_, c_;
  VecX f0_;
};

/// Generalised force f r(t) on body `body`, r = (1 − cos(π t/T))/2 for t < T, 1 after.
class RampedForce final : public Load {
 public:
  RampedForce(int body, const Vec6& f, double ramp) : body_(body), f_(f), ramp_(ramp) {}
  const std::string& name() const override { return name_; }
  void add(const SystemState& s, Eigen::Ref<VecX> force, LoadJacobian*) const override {
    const double r = s.time >= ramp_ ? 1.0 : s.time <= 0.0 ? 0.0 : 0.5 * (1.0 - std::cos(kPi * s.time / ramp_));
    force.segment<6>(6 * body_) += r * f_;
  }

 private:
  std::string name_ = "ramped";
  int body_;
  Vec6 f_;
  double ramp_;
};

/// Generalised force f on body `body` while t < release [s] (static offset, then free decay).
class HeldForce final : public Load {
 public:
  HeldForce(int body, const Vec6& f, double release) : body_(body), f_(f), release_(release) {}
  const std::string& name() const override { return name_; }
  void add(const SystemState& s, Eigen::Ref<VecX> force, LoadJacobian*) const override {
    if (s.time < release_) force.segment<6>(6 * body_) += f_;
  }

 private:
  std::string name_ = "held";
  int body_;
  Vec6 f_;
  double release_;
};

}  // namespace coral::sim::test
