#pragma once
/// Kinematic state of the rigid bodies of a coupled simulation, and the load interface every body
/// load model (radiation, excitation, hydrostatics, Morison, wind, damping, external force, lines,
/// connectors) implements. This is the contract between the integrator and the load models.
///
/// Generalised coordinates per body (6): the reference-point position x [m] and the orientation
/// R (body → inertial, held as a unit quaternion/rotation matrix, never as Euler angles inside).
/// Generalised velocities per body (6): ẋ [m/s] and the angular velocity ω [rad/s], both in
/// inertial axes. Perturbations used by tangents: δq = (δx, δθ) with R ← exp(skew(δθ)) R (small
/// rotation vector in inertial axes, left perturbation).
/// Generalised forces per body (6): force [N] and moment about the reference point [N m], inertial axes.
///
/// NOTE to the load models (added by the simulator core, compatible): Load gains save_state() /
/// restore_state() for checkpoints (`coral-sim --restart`). A load with internal history (radiation
/// convolution buffers, state-space states, event flags) must append everything commit() changed to
/// `out` as doubles and read it back in the same order; stateless loads keep the empty defaults.
/// The integrator calls add() with state.time = t_{n+1} and the trial BodyState of every body
/// (position, rotation, velocity, angular velocity, accelerations and `displacement` all filled).
#include <span>
#include <vector>
#include <string>

#include "coral/core/types.hpp"

namespace coral::sim {

/// State of one rigid body at its reference point.
struct BodyState {
  Vec3 position = Vec3::Zero();              ///< [m] reference point, inertial frame
  Mat3 rotation = Mat3::Identity();          ///< body → inertial
  Vec3 velocity = Vec3::Zero();              ///< [m/s] of the reference point
  Vec3 angular_velocity = Vec3::Zero();      ///< [rad/s] inertial axes
  Vec3 acceleration = Vec3::Zero();          ///< [m/s²]
  Vec3 angular_acceleration = Vec3::Zero();  ///< [rad/s²] inertial axes
  /// Small-motion displacement vector for the linear (WAMIT) load models: (x − x₀, θ) with θ the
  /// rotation vector of R R₀ᵀ [m, rad]; filled by the integrator.
  Vec6 displacement = Vec6::Zero();
  /// Generalised velocity (ẋ, ω) and acceleration (ẍ, ω̇), inertial axes.
  Vec6 generalised_velocity() const {
    Vec6 v;
    v << velocity, angular_velocity;
    return v;
  }
  Vec6 generalised_acceleration() const {
    Vec6 a;
    a << acceleration, angular_acceleration;
    return a;
  }
  /// Position of a point fixed in the body at body-frame offset r [m] from the reference point.
  Vec3 point(const Vec3& r) const { return position + rotation * r; }
  /// Velocity of that point [m/s].
  Vec3 point_velocity(const Vec3& r) const { return velocity + angular_velocity.cross(rotation * r); }
};

/// All bodies at one trial time.
struct SystemState {
  double time = 0.0;                 ///< [s]
  std::span<const BodyState> bodies;
  int dofs() const { return 6 * static_cast<int>(bodies.size()); }
};

/// Linearisation of a load, accumulated by load models (+=) when requested by the integrator.
/// All 6N×6N in the perturbation variables above:
///   stiffness = −∂F/∂δq, damping = −∂F/∂q̇, mass = −∂F/∂q̈.
struct LoadJacobian {
  MatX stiffness, damping, mass;
  void resize(int n) {
    stiffness.setZero(n, n);
    damping.setZero(n, n);
    mass.setZero(n, n);
  }
};

/// A load acting on one or several bodies.
class Load {
 public:
  virtual ~Load() = default;
  /// Name used in messages and output channels (e.g. "radiation", "wind.spar").
  virtual const std::string& name() const = 0;
  /// Adds the generalised force at the trial state to `force` (size 6N) and, when `jacobian` is not
  /// null, its linearisation. Must not change the model's state (may be called many times per step)
  /// and must not allocate.
  virtual void add(const SystemState& state, Eigen::Ref<VecX> force, LoadJacobian* jacobian) const = 0;
  /// Accepts the converged state at the end of a step (history buffers, events). Must not allocate.
  virtual void commit(const SystemState& /*state*/) {}
  /// Checkpoint of the committed internal state (doubles, appended to `out`).
  virtual void save_state(std::vector<double>& /*out*/) const {}
  /// Reads back what save_state wrote, advancing `in` past it.
  virtual void restore_state(std::span<const double>& /*in*/) {}
};

}  // namespace coral::sim
