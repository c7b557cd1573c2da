#pragma once
/// An FE slender-rod line (lines::LineDynamics) coupled to body points through the simulator's
/// PointCoupling interface: the line's driven ends follow the body points, its unknowns are
/// eliminated exactly at every body Newton iteration (condensed 3×3 tangents), see coupling.hpp.
///
/// Statics (initial equilibrium): lines::solve_statics with the ends at the trial points (warm
/// start from the last accepted static shape) and the condensed end stiffness
/// S = K_cc − K_cf K_ff⁻¹ K_fc of lines::condensed_end_stiffness (diagonal blocks; the cross block
/// of a line between two bodies is left out of the static tangent: Newton then converges linearly
/// but to the same equilibrium). commit(statics) restarts the dynamics from that static shape.
#include <memory>
#include <string>
#include <vector>

#include "coral/lines/line_dynamics.hpp"
#include "coral/lines/line_statics.hpp"
#include "coral/lines/line_waves.hpp"
#include "coral/sim/coupling.hpp"

namespace coral::sim {

/// Wave kinematics scaled by the load ramp r(t) = (1 − cos(π t/T))/2 for t < T (T ≤ 0: none).
class RampedWaveField final : public lines::WaveField {
 public:
  RampedWaveField(std::shared_ptr<const lines::WaveField> inner, double ramp) : inner_(std::move(inner)), ramp_(ramp) {}
  void kinematics(const Vec3& p, double t, Vec3& u, Vec3& dudt) const override;
  std::shared_ptr<lines::WaveCache> make_cache(size_t points) const override { return inner_->make_cache(points); }
  void kinematics_batch(std::span<const Vec3> p, double t, std::span<Vec3> u, std::span<Vec3> dudt,
                        lines::WaveCache* cache) const override;

 private:
  std::shared_ptr<const lines::WaveField> inner_;
  double ramp_ = 0.0;
};

/// SolverWork of a line's dynamics, with `calls` trial() calls of the body Newton.
inline SolverWork solver_work_of(const lines::LineDynamics& line, long calls, long regime_switches = 0) {
  const lines::LineDynamics::WorkCounters& w = line.work_counters();
  return {calls, w.trials, w.assemblies, w.tangents, w.restarts, regime_switches};
}

class LineCoupling final : public PointCoupling {
 public:
  /// `model`: the built line with its ends at their start positions (body ends pinned or clamped at
  /// the body points of the start pose); `end_a`/`end_b`: the body attachment of each end, or
  /// body = −1 for an end fixed in the ground. `tension_at`: fractions of the length for channels.
  /// `y_start`: static shape (empty: solved here). t0 [s]: start time.
  LineCoupling(lines::LineModel model, Attachment end_a, Attachment end_b, const lines::DynamicOptions& dynamic,
               const lines::StaticOptions& statics, double t0, std::vector<double> tension_at = {},
               const VecX* y_start = nullptr);

  const std::string& name() const override { return model_.name; }
  int ends() const override { return static_cast<int>(ends_.size()); }
  Attachment attachment(int k) const override { return att_[static_cast<size_t>(ends_[static_cast<size_t>(k)])]; }
  void trial(double t, std::span<const Vec3> x, bool statics) override;
  Vec3 force(int k) const override { return force_[static_cast<size_t>(k)]; }
  Mat3 tangent(int i, int j) const override { return tangent_[static_cast<size_t>(i)][static_cast<size_t>(j)]; }
  void commit(bool statics) override;
  void save_state(std::vector<double>& out) const override;
  void restore_state(std::span<const double>& in) override;
  std::vector<Channel> channels() const override;
  void channel_values(double* out) const override;
  SolverWork solver_work() const override { return solver_work_of(*line_, line_->work_counters().trials); }

  /// Waves seen by the line (kept alive by the caller or shared here).
  void set_wave_field(std::shared_ptr<const lines::WaveField> waves);
  const lines::LineDynamics& dynamics() const { return *line_; }
  /// For events between steps (sim/line_events_runtime.hpp): release / slide an end. The object is
  /// re-created by commit(statics) and restore_state: do not keep the reference.
  lines::LineDynamics& mutable_dynamics() { return *line_; }
  /// Line end (0: A, 1: B) of attachment k.
  int attachment_end(int k) const { return ends_[static_cast<size_t>(k)]; }
  const lines::LineModel& model() const { return model_; }
  const VecX& static_shape() const { return y_static_; }

 private:
  void refresh_committed_forces();
  /// Ends fixed in the ground are never moved: LineDynamics leaves them out of its condensation.
  void anchor_ground_ends();

  lines::LineModel model_;
  Attachment att_[2];
  std::vector<int> ends_;              ///< line end (0: A, 1: B) of each attachment k (body ends only)
  lines::DynamicOptions dopt_;
  lines::StaticOptions sopt_;
  std::vector<double> tension_at_;
  std::unique_ptr<lines::LineDynamics> line_;
  std::shared_ptr<const lines::WaveField> waves_;
  VecX y_static_, y_trial_static_;
  double t0_ = 0.0;
  Vec3 force_[2];
  Mat3 tangent_[2][2];
};

}  // namespace coral::sim
