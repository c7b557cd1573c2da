#pragma once
/// Interface of every connector (6-DOF springs, fenders, tensioners, keel guides, lifting lines,
/// frame beams): a force element between two nodes. A node is a point fixed in a body, a line or
/// beam node, or the ground. The simulator (sim), the statics (coral-static) and the free-decay
/// driver all use connectors only through this interface.
///
/// Node perturbation: δ = (δp, δθ) — translation [m] of the node point and small rotation vector
/// [rad] of its frame, both inertial axes, R ← exp(skew(δθ)) R. Loads are force [N] and moment
/// about the node point [N m], inertial axes, acting ON the node.
#include <span>
#include <string>
#include <vector>

#include "coral/core/types.hpp"

namespace coral::connect {

using Vec12 = Eigen::Matrix<double, 12, 1>;
using Mat12 = Eigen::Matrix<double, 12, 12>;

/// Kinematic state of one connection node.
struct NodeState {
  Vec3 position = Vec3::Zero();          ///< [m] inertial frame
  Mat3 rotation = Mat3::Identity();      ///< node frame → inertial (body orientation for body points)
  Vec3 velocity = Vec3::Zero();          ///< [m/s]
  Vec3 angular_velocity = Vec3::Zero();  ///< [rad/s] inertial axes
};

/// Loads on both nodes and their linearisation, ordered (node A: δp, δθ; node B: δp, δθ).
struct ConnectorLoad {
  Vec12 force = Vec12::Zero();      ///< [N, N m] on A (0..5) and on B (6..11)
  Mat12 stiffness = Mat12::Zero();  ///< −∂force/∂δ
  Mat12 damping = Mat12::Zero();    ///< −∂force/∂(velocities)
};

/// One named output value of a connector (e.g. "tensioner1.stroke", unit "m").
struct ConnectorChannel {
  std::string name;
  std::string unit;
};

class Connector {
 public:
  virtual ~Connector() = default;
  virtual const std::string& name() const = 0;
  /// Load at a trial state at time t [s]. Must not change the connector's state (it is called
  /// several times per step by Newton iterations) and must not allocate.
  virtual void evaluate(double t, const NodeState& a, const NodeState& b, ConnectorLoad& load) const = 0;
  /// Accepts the converged state at the end of a step: stick/slip switching, stroke-limit contact,
  /// breakage and other events. Returns true when the connector changed regime (the caller may
  /// then re-solve the step).
  virtual bool commit(double /*t*/, const NodeState& /*a*/, const NodeState& /*b*/) { return false; }
  /// Regime check at a (nearly) converged trial of the current step: a connector with a state
  /// machine (stick–slip) switches its TRIAL regime when the trial state asks for it — at most once
  /// per step — and returns true; the caller then iterates the step further with the new regime (a
  /// re-solve of the step). commit() accepts the trial regime. Default: no regimes.
  virtual bool trial_regime(double /*t*/, const NodeState& /*a*/, const NodeState& /*b*/) { return false; }
  /// Static equilibrium mode: friction carries no force (the equilibrium is friction-free; the first
  /// commit after it anchors stuck elements there). Default: nothing to switch.
  virtual void set_static(bool /*on*/) {}
  /// Re-measures the unstrained geometry (rest offset and relative orientation) from node states,
  /// e.g. at the static equilibrium. Default: nothing — connectors whose rest geometry is fixed at
  /// construction (keel guide: offsets from the guide point; lifting line: absolute distance; beams).
  virtual void set_rest(const NodeState& /*a*/, const NodeState& /*b*/) {}
  /// Checkpoint of the committed internal state (friction regime and anchor, lagged friction sign,
  /// channel values of the last commit): save_state appends it, restore_state reads it back from the
  /// front of `in` and advances `in` (ConfigError when it is missing). Default: no state.
  virtual void save_state(std::vector<double>& /*out*/) const {}
  virtual void restore_state(std::span<const double>& /*in*/) {}
  /// Output channels and their values at the last commit (same order).
  virtual std::vector<ConnectorChannel> channels() const { return {}; }
  virtual void channel_values(double* /*out*/) const {}
};

}  // namespace coral::connect
