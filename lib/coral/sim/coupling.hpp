#pragma once
/// Elements that join body points to each other or to the ground and carry their own unknowns:
/// FE lines (line_coupling.hpp) and any other element whose internal unknowns are eliminated
/// (condensed) before the body Newton step.
///
/// Per simulator Newton iteration the element receives the trial positions x_k [m] (inertial) of
/// its attachment points at t_{n+1}, solves its own unknowns for them (for a line: its Newmark step,
/// same β = 1/4, γ = 1/2 and dt as the bodies) and returns the forces F_k [N] it exerts on the
/// points and the condensed tangent blocks S_ij = −∂F_i/∂x_j [N/m] (the Schur complement of its
/// tangent on the attachment unknowns). commit() accepts the last trial as the state at t_{n+1}.
#include <span>
#include <string>
#include <vector>

#include "coral/core/types.hpp"

namespace coral::sim {

/// One output value (name as in timeseries.csv, SI unit).
struct Channel {
  std::string name;
  std::string unit;
};

/// A point fixed in a body (body ≥ 0: `point` in body frame relative to the reference point [m])
/// or in the ground (body = −1: `point` inertial [m]).
struct Attachment {
  int body = -1;
  Vec3 point = Vec3::Zero();
};

/// Work of an element's own solver since its dynamics started or was restored (performance
/// counters, not part of the checkpoint). calls: trial() calls of the body Newton; trials: solves of
/// the element's own unknowns (more than calls when the element iterates internally, e.g. connector
/// nodes); assemblies: residual assemblies (≈ its Newton iterations); tangents: tangent assemblies
/// and factorisations; restarts: steps started again after a failed Newton; regime_switches:
/// re-solves after a connector changed regime within a step (stick ↔ slip).
struct SolverWork {
  long calls = 0, trials = 0, assemblies = 0, tangents = 0, restarts = 0, regime_switches = 0;
};

class PointCoupling {
 public:
  virtual ~PointCoupling() = default;
  virtual const std::string& name() const = 0;
  /// Number of attachment points (each on a body or on the ground).
  virtual int ends() const = 0;
  virtual Attachment attachment(int k) const = 0;
  /// Solves the element with its points at x (size ends()) at time t [s]. statics: static
  /// equilibrium (no inertia), used by the initial equilibrium. May throw NumericalError naming
  /// the element and the time. Must not change the committed state.
  virtual void trial(double t, std::span<const Vec3> x, bool statics) = 0;
  /// Force on point k at the last trial [N] (inertial axes).
  virtual Vec3 force(int k) const = 0;
  /// −∂F_i/∂x_j at the last trial [N/m].
  virtual Mat3 tangent(int i, int j) const = 0;
  /// Accepts the last trial (statics: the element starts its dynamics from the static shape).
  virtual void commit(bool statics) = 0;
  /// Checkpoint of the committed state: doubles appended / consumed in the same order.
  virtual void save_state(std::vector<double>& /*out*/) const {}
  virtual void restore_state(std::span<const double>& /*in*/) {}
  /// Output channels and their values at the last commit.
  virtual std::vector<Channel> channels() const { return {}; }
  virtual void channel_values(double* /*out*/) const {}
  /// Solver work of the dynamic trials (zero for elements without a solver of their own).
  virtual SolverWork solver_work() const { return {}; }
};

}  // namespace coral::sim
