#pragma once
/// Dynamics of one FE slender-rod line with prescribed ("driven") end motions, as a
/// stand-alone integrator (step) and as a line condensed into a rigid-body Newton iteration
/// (set_end_target / trial / commit). Theory: doc/drafts/line-dynamics.md.
///
/// Semi-discrete equations (Yang 2009 §2.5.4; element terms in line_dynamic_element.hpp):
///   M(y) ÿ + R_s(y) − F_d(y, ẏ, t) = 0,
/// with M the consistent Hermite mass + added mass, R_s the static residual (elastic, weight,
/// buoyancy, seabed, attachments), F_d the Morison loads on the relative velocity (current and
/// waves), Froude–Krylov + added-mass wave inertia, seabed damping; λ rows: the stretch constraint
/// with optional Kelvin–Voigt axial damping.
///
/// Time integration: Newmark average acceleration (β = 1/4, γ = 1/2 — the trapezoidal rule, i.e.
/// 2nd-order Adams–Moulton, on position and velocity; unconditionally stable for the linearised
/// system, second order, no numerical damping), all forces at t_{n+1} (implicit), Newton on
///   J = K + M/(β dt²) + C γ/(β dt),  K = ∂R/∂y, C = ∂R/∂ẏ.
/// Linear solver: banded LU without pivoting (line_band.hpp; half-bandwidth 14, allocated once).
/// Modified Newton (options.reuse_tangent): the factorisation is kept across iterations and steps
/// while the residual falls fast enough; a fresh tangent is built when it does not.
/// Nothing allocates in set_end_target/trial/commit/step.
///
/// ---- Coupling usage (simulator) -------------------------------------------------------------
/// A "driven" end is a pinned or clamped end (its position is prescribed): end A and/or end B.
/// Per time step t_n → t_{n+1} = t_n + dt, inside the body Newton iteration:
///   for each body iterate:
///     line.set_end_target(End::kB, x_B, v_B, a_B);  // fairlead at t_{n+1} [m, m/s, m/s²]
///     (end A: an anchor keeps its position unless set; a second body sets it too)
///     line.trial();                                 // line solved for these targets (warm start)
///     F = line.trial_end_force(End::kB);            // [N] force ON the body at the fairlead
///     Kc = line.end_stiffness(End::kB, End::kB);    // 3x3: −∂F_B/∂x_B  [N/m]
///     (lines between two bodies: also end_stiffness(kA, kB), (kB, kA), (kA, kA))
///   line.commit();                                  // once the body step is accepted
/// Meaning of the condensed tangent: the Schur complement S = J_dd − J_df J_ff⁻¹ J_fd of the line's
/// dynamic tangent on the driven-end positions d (f: all other unknowns), so S = −dF/dx_end under the
/// condition that the end velocity and acceleration vary with the end position as Newmark says,
///   v = v_n + dt/2 (a_n + a),  a = 4 (x − x_n − dt v_n)/dt² − a_n   (∂v/∂x = 2/dt, ∂a/∂x = 4/dt²),
/// i.e. it already contains the end node's inertia and damping for the body integrator's own
/// Newmark β = 1/4, γ = 1/2 with the same dt. It is evaluated with the last factorised tangent
/// (after a full-Newton trial: the tangent of the last iteration; with reuse_tangent possibly a few
/// steps old — call refresh_tangent() for the tangent at the converged trial).
/// Moments: ends are pinned (zero moment), clamped (rigid) or, at a fixed pinned end, a flex joint
/// (rotational spring, line_flex_joint.hpp); no end moment is exposed to a body (body-end flex
/// joints are not modelled; see doc/drafts/flex-joint.md).
#include <Eigen/Dense>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "coral/lines/line_band.hpp"
#include "coral/lines/line_dynamic_element.hpp"
#include "coral/lines/line_statics.hpp"
#include "coral/lines/line_waves.hpp"

namespace coral::lines {

class StateArchive;  // state_archive.hpp (checkpoints)

/// Prescribed displacement of end B from its static position [m] as a function of time [s].
class EndMotion {
 public:
  /// d(t) = ramp(t) · amplitude · sin(2π t / period); ramp: C² smoothstep over [0, ramp_s] (0: none).
  static EndMotion harmonic(const Vec3& amplitude, double period, double ramp_s);
  /// Natural cubic spline through a time series (times strictly increasing; C², so the end
  /// acceleration is continuous); held constant outside the record.
  static EndMotion series(std::vector<double> t, std::vector<Vec3> d);
  /// Reads a whitespace/tab separated file: time [s], x, y, z displacement [m] (further columns ignored;
  /// lines starting with '#' or '!' are comments). This is MoorDyn's fairlead-motion layout.
  static EndMotion read(const std::string& path);

  Vec3 displacement(double t) const;
  /// Displacement, velocity and acceleration at t (harmonic: exact; series: of the spline).
  bool kinematics(double t, Vec3& d, Vec3& v, Vec3& a) const;
  double start_time() const { return times_.empty() ? 0.0 : times_.front(); }
  double end_time() const { return times_.empty() ? 0.0 : times_.back(); }
  bool is_series() const { return !times_.empty(); }

 private:
  Vec3 amplitude_ = Vec3::Zero();
  double omega_ = 0.0, ramp_ = 0.0;
  std::vector<double> times_;
  std::vector<Vec3> values_, second_;  ///< samples and spline second derivatives
};

struct DynamicOptions {
  double dt = 0.02;              ///< [s] time step, > 0
  double tolerance = 1e-8;       ///< scaled max-norm of the residual per step (StaticSystem scales)
  int max_iterations = 30;       ///< Newton iterations per step
  int min_iterations = 0;        ///< Newton iterations done even when the predictor already converges
  /// Internal axial (Kelvin–Voigt) damping as a ratio ζ of the critical damping of one element's axial
  /// mode: λ = EA c + BA ċ with BA = ζ L_e sqrt(EA m̃) [N s] (MoorDyn's negative BA/-zeta input). 0: none.
  double axial_damping_ratio = 0.0;
  StretchLaw stretch = StretchLaw::kHookean;
  double ei_floor_ratio = 1e-8;  ///< as StaticOptions
  /// Modified Newton: keep the factorised tangent across iterations and steps; refactorise when
  /// an iteration reduces the residual by less than `reuse_rate` or after `reuse_max_steps` steps.
  bool reuse_tangent = false;
  double reuse_rate = 0.25;
  int reuse_max_steps = 50;
  /// Predictor: y_{n+1} ≈ y_n + dt v_n + dt²/2 a_n, then corrected by the linear response of the
  /// free unknowns to the driven ends' mismatch, −J_ff⁻¹ J_fd (x_target − x_predicted).
  bool end_predictor = true;
  /// Predictor of the multipliers λ (no Newmark kinematics of their own): linear extrapolation
  /// 2 λ_n − λ_{n−1} (true) or λ_n (false).
  bool lambda_extrapolation = true;
  /// Full Newton (reuse_tangent false): check every iterate with the residual alone (the cheaper
  /// kernel dynamic_element_residual) and assemble the tangent only when an update follows. The
  /// iterates are those of plain Newton; the converged residual and end forces differ by round-off
  /// (doc/drafts/sim-speed.md). false: residual and tangent together at every iterate.
  bool residual_first = true;
};

class LineDynamics {
 public:
  enum class End { kA = 0, kB = 1 };

  /// From a static solution (zero velocity and acceleration) at time t0 [s].
  LineDynamics(const LineModel& model, const VecX& y_static, const DynamicOptions& options, double t0 = 0.0);
  LineDynamics(const LineDynamics&) = delete;
  LineDynamics& operator=(const LineDynamics&) = delete;

  // ---- coupling interface (see the file comment)
  /// True when the end's position is prescribed (pinned or clamped end).
  bool driven(End end) const { return driven_[static_cast<int>(end)]; }
  /// Target of a driven end at t_{n+1}: position [m], velocity [m/s], acceleration [m/s²].
  void set_end_target(End end, const Vec3& position, const Vec3& velocity, const Vec3& acceleration);
  /// Target position only: velocity and acceleration follow from the Newmark relations.
  void set_end_target(End end, const Vec3& position);
  /// Declares a driven end that never moves (an anchor or wellhead on the ground): its columns are
  /// left out of the condensation (one band solve of 3 columns less per condensation), so its rows
  /// and columns of end_stiffness / interface_stiffness are zero. Its targets must stay at its start
  /// position. Ends after release_end / start_slider are not driven any more and not affected.
  void set_end_anchored(End end) { anchored_[static_cast<int>(end)] = true; }
  /// Solves t_n → t_n + dt for the current targets (warm start from the previous trial of this step).
  /// Throws NumericalError naming the line and time when Newton does not converge.
  void trial();
  /// Accepts the last trial as the state at t_{n+1}.
  void commit();
  /// Force of the line ON the support at a driven end after trial() [N].
  Vec3 trial_end_force(End end) const { return -react_[static_cast<int>(end)]; }
  /// Condensed tangent block −∂F_i/∂x_j [N/m] (i, j driven ends) of the last trial.
  Mat3 end_stiffness(End i, End j) const;
  /// Rebuilds and factorises the tangent at the current trial state (exact condensed tangent).
  void refresh_tangent();
  /// Wave kinematics (nullptr: still water). The field must outlive this object; it is evaluated
  /// once per step at the Gauss points of the predicted shape at t_{n+1}.
  void set_wave_field(const WaveField* waves);

  // ---- disconnection events between steps (line_dynamics_events.cpp, doc/drafts/line-events.md)
  /// Unlatch down-stroke: the end slides vertically, horizontal position held; Coulomb friction
  /// −μ |λ_end| tanh(ż/width) and a stopper spring k (z_pin − z) below z_pin = z_latch − travel.
  struct SliderParams {
    double travel = 1.0;              ///< [m] down to the retaining pins, > 0
    double friction = 0.0;            ///< μ (normal force: the end's effective tension |λ|)
    double stopper_stiffness = 1e10;  ///< [N/m] of the pins
    double width = 0.01;              ///< [m/s] velocity of the tanh regularisation
    bool has_latch = false;           ///< latch height given (restart); else the committed end height
    double latch = 0.0;               ///< [m]
  };
  enum class EndState { kFixed, kSliding, kFree };
  /// The end stops being driven: from the next trial on it is a free node (its committed position,
  /// velocity and acceleration continue). Targets set for it afterwards are ignored.
  void release_end(End end);
  /// The end (pinned, not on a body) becomes a vertical slider at its committed position (the latch).
  void start_slider(End end, const SliderParams& params);
  EndState end_state(End end) const;
  /// Down-stroke of a sliding end below its latch position [m] (> 0 down); 0 when not sliding.
  double slider_stroke(End end) const;
  /// Committed latch height of a sliding end [m].
  double slider_latch(End end) const { return slide_z0_[static_cast<int>(end)]; }

  // ---- attachment nodes (line_dynamics_attach.cpp): nodes whose position is prescribed like a
  // driven end's and condensed together with the ends (connectors on line nodes: keel guides,
  // a free riser top held by a tensioner). Interface points: 0 end A, 1 end B, 2 + k node k.
  struct AttachData;
  /// Makes node `node` (0 … element_count(), not a driven end) an attachment node; returns its index k.
  int add_attachment_node(int node);
  int attachment_count() const;
  int attachment_node(int k) const;
  /// Trial position of attachment node k at t_{n+1} [m] (velocity, acceleration: Newmark relations).
  void set_node_target(int k, const Vec3& position);
  /// Force of the line ON the support of attachment node k after trial() [N].
  Vec3 trial_node_force(int k) const;
  /// Condensed tangent block −∂F_i/∂x_j [N/m] between interface points i, j (zero for a free end).
  Mat3 interface_stiffness(int i, int j) const;
  /// True when a factorised tangent exists (else the condensed tangents are zero: refresh_tangent()).
  bool has_tangent() const { return factored_; }

  // ---- checkpoint (line_dynamics_state.cpp): the complete committed state, so that a restarted run
  // continues bit-exactly (same factorised tangent and factorisation age, λ history, targets, t).
  /// Appends the state to `out` (one self-checking block).
  void save_state(std::vector<double>& out) const;
  /// Restores a block of save_state into a line built from the same model and options; consumes it
  /// from the front of `in`. ConfigError when it does not match.
  void restore_state(std::span<const double>& in);

  // ---- stand-alone stepping
  /// step = set_end_target(B, …) + trial() + commit(). Without velocity and acceleration they follow
  /// from the Newmark relations (an O(dt) oscillation in the end acceleration).
  void step(const Vec3& end_b_position, const Vec3* end_b_velocity = nullptr, const Vec3* end_b_acceleration = nullptr);

  double time() const { return t_; }                 ///< committed time [s]
  double dt() const { return opt_.dt; }
  const VecX& y() const { return yn_; }              ///< committed unknowns
  const VecX& velocity() const { return vn_; }
  const VecX& acceleration() const { return an_; }
  const VecX& trial_y() const { return y_; }
  /// Force on the supports at the committed time (includes inertia and drag of the end elements).
  EndForce end_a() const;
  EndForce end_b() const;
  int last_iterations() const { return last_iterations_; }
  int total_iterations() const { return total_iterations_; }
  int factorisations() const { return factorisations_; }
  /// Work counters since construction (not part of the checkpoint): trial() calls, residual
  /// assemblies (with and without tangent), tangent assemblies, band solves (profiling, benches),
  /// steps restarted from the committed shape after the predictor's Newton failed (trial()).
  struct WorkCounters {
    long trials = 0, assemblies = 0, tangents = 0, solves = 0, restarts = 0;
  };
  const WorkCounters& work_counters() const { return count_; }
  const LineModel& model() const { return model_; }
  /// Morison load per unstretched length [N/m] at arc length s of the committed state at t (waves and
  /// current; line_dynamic_element.hpp morison_load).
  Vec3 morison_load_at(double s) const;

 private:
  /// First iterate of a step: kinematic y_n + dt v_n + dt²/2 a_n (λ extrapolated), or the committed
  /// shape y_n (kinematic false: the fallback of trial()), corrected linearly for the targets.
  void predict(bool kinematic);
  /// Predicted value of unknown i (position or tangent component): kinematic y_n + dt v_n + dt²/2 a_n,
  /// or y_n; shared by the driven ends and the attachment nodes.
  double predicted(int i, bool kinematic) const;
  /// Newton iterations from the current y_ (counted in last_iterations_); true when converged.
  /// nrm: the last scaled residual.
  bool newton(double& nrm);
  void update_kinematics();
  void assemble(bool tangent);
  void factor_and_condense();
  void update_waves();
  void add_end_conditions(bool tangent);  ///< slider / released-end terms (line_dynamics_events.cpp)
  void rebuild_driven();                  ///< fixed_, dof_ after an end changed its state
  /// Every member of the state, `ar(member_)` each: a NEW MEMBER OF THE STATE IS ONE LINE THERE
  /// (line_dynamics_state.cpp; members held elsewhere, e.g. attach_, add a call of their own).
  void state_fields(StateArchive& ar);

  LineModel model_;          ///< the line as given (current used by the dynamic drag)
  LineModel static_model_;   ///< same line without current (the static part carries no drag)
  DynamicOptions opt_;
  StaticSystem sys_;         ///< scales and constraint flags
  DynamicEvalContext ctx_;
  std::vector<DynamicElementData> el_;
  const WaveField* waves_ = nullptr;
  std::vector<Vec3> uw_, duw_;   ///< wave velocity / acceleration at the Gauss points
  std::vector<Vec3> wave_points_;            ///< Gauss-point positions of the batch (scratch)
  std::shared_ptr<WaveCache> wave_cache_;    ///< batch cache of waves_ (not part of the state)
  double t_ = 0.0;
  int n_ = 0;
  VecX y_, vt_, at_, yn_, vn_, an_, yp_, yref_, R_, dy_;  ///< yp_: committed unknowns of t_{n−1}
  std::vector<char> fixed_;      ///< prescribed unknown (driven end positions, clamped tangents)
  std::vector<char> is_lambda_;
  BandMatrix J_, F_;             ///< raw tangent, factorised tangent (prescribed rows/cols identity)
  bool factored_ = false;
  int factor_age_ = 0;           ///< steps since the factorisation
  // Driven ends.
  bool driven_[2] = {false, false};
  bool anchored_[2] = {false, false};           ///< set_end_anchored (counts only while driven)
  int node_index_[2] = {0, 0};   ///< r_index of the end node
  Vec3 target_x_[2], target_v_[2], target_a_[2], last_x_[2];
  bool target_kin_[2] = {false, false};
  bool fresh_ = true;            ///< next trial is the first of the step
  void condense() const;
  /// Raw tangent rows / columns of the driven unknowns at the last factorisation: entry k ↔ offset k − 14.
  double jrow_[6][29] = {}, jcol_[6][29] = {};
  int dof_[6] = {0, 0, 0, 0, 0, 0};             ///< driven unknowns (3 per driven end, end A first)
  int ndof_ = 0;
  mutable Eigen::Matrix<double, Eigen::Dynamic, 6> X_;  ///< −J_ff⁻¹ J_fd (free response to driven positions)
  mutable Eigen::Matrix<double, 6, 6> S_;       ///< condensed tangent
  mutable bool condensed_ = false;              ///< X_, S_ belong to the current factorisation
  mutable VecX work_;
  Vec3 react_[2], react_n_[2];                  ///< trial / committed end reactions (R rows) [N]
  /// Puts the driven ends and the attachment nodes on their targets; with a factorised tangent
  /// (options.end_predictor) the free unknowns follow linearly, X (target − reference), the reference
  /// being the predicted value (from_prediction: first iterate of a step) or the current iterate (a
  /// new target within the step). Ends first, then the attachment nodes from the moved iterate
  /// (line_dynamics_attach.cpp, where the attachment data are defined).
  void apply_targets(bool from_prediction, bool kinematic);
  void attach_react();
  void attach_capture();
  void attach_condense() const;
  std::shared_ptr<AttachData> attach_;          ///< attachment nodes (null: none)
  int last_iterations_ = 0, total_iterations_ = 0, factorisations_ = 0;
  mutable WorkCounters count_;
  // Events (line_dynamics_events.cpp): released / sliding ends.
  bool released_[2] = {false, false}, sliding_[2] = {false, false};
  double slide_z0_[2] = {0.0, 0.0};  ///< latch height of a sliding end [m]
  SliderParams slide_[2];
};

/// History of one simulated line.
struct TensionHistory {
  std::vector<double> time;          ///< [s]
  std::vector<double> top, bottom;   ///< [N] end B / end A support force magnitude
  std::vector<Vec3> top_position;    ///< [m] end B
  StaticSolution statics;            ///< the start
  int iterations = 0;                ///< Newton iterations in total
};

/// Static solution, then dt steps from t0 to t1 with end B at its static position + motion(t).
/// Records every `record_every`-th step (and t0).
TensionHistory simulate(const LineModel& model, const EndMotion& motion, double t0, double t1,
                        const DynamicOptions& options, int record_every = 1);

}  // namespace coral::lines
