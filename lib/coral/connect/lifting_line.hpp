#pragma once
/// Lifting line (`type: lifting_line`), THEORY-NOTES §5: a tension-only axial spring between two
/// nodes with stiffness EA/L(t) and a paid-out (unstretched) length L(t) that may change with time.
///   ℓ = |p_B − p_A|,  T = EA (ℓ − L(t)) / L(t) + c ℓ̇  when positive, else 0 (slack)
/// Force on B: −T e, on A: +T e (e = (p_B − p_A)/ℓ). L(t) is piecewise linear in a table of
/// (time [s], length [m]) and constant beyond its ends.
#include <string>
#include <vector>

#include "coral/connect/relative_frame.hpp"

namespace coral::connect {

class LiftingLine final : public Connector {
 public:
  /// times/lengths: paid-out length table (one entry: constant length).
  LiftingLine(std::string name, double ea, std::vector<double> times, std::vector<double> lengths,
              double damping = 0.0);
  const std::string& name() const override { return name_; }
  void evaluate(double t, const NodeState& a, const NodeState& b, ConnectorLoad& load) const override;
  bool commit(double t, const NodeState& a, const NodeState& b) override;
  std::vector<ConnectorChannel> channels() const override;
  void channel_values(double* out) const override;
  /// Paid-out length at time t [m].
  double paid_out(double t) const;

 private:
  double local(double t, const RelativeState& s, Vec6& g, Mat6& K, Mat6& C) const;
  std::string name_;
  double ea_, c_;
  std::vector<double> times_, lengths_;
  RelativeFrame frame_;  // identity: local axes are node A's axes, u₀ = 0
  double last_[4] = {};
};

}  // namespace coral::connect
