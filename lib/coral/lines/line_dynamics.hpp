#pragma once
/// Dynamics of one FE slender-rod line with a prescribed motion of end B (first cut).
///
/// Semi-discrete equations (Yang 2009 §2.5.4, statics terms as in line_element.hpp):
///   M(y) ÿ + R_s(y) − F_d(y, ẏ) = 0,
///   M  = ∫ Nᵀ [ m̃ I + ρ A_e |r'| (C_a (I − t tᵀ) + C_a,ax t tᵀ) ] N ds  (consistent Hermite mass + added mass,
///        m̃ = m + ρ_i A_i per unstretched length, t = r'/|r'|, wet part only)
///   F_d = ∫ Nᵀ [ ½ρ C_d D |r'| |V_n| V_n + ½ρ C_d,ax π D |r'| |V_t| V_t t − c_b (ṙ·n) n ] ds,
///        V = U(z) − ṙ (Morison drag on the relative velocity, steady current U), seabed damping c_b
///        where the line touches the seabed;
///   R_s: elastic, weight/buoyancy, seabed penalty and friction, attachments (StaticSystem).
/// λ rows are the algebraic stretch constraint (no mass), optionally with internal axial damping
/// c(r') + (BA/EA) ċ − λ/EA = 0.
///
/// Time integration: Newmark average acceleration (β = 1/4, γ = 1/2, the trapezoidal rule on
/// position and velocity; second order, no numerical damping), the full nonlinear system at t_{n+1}
/// solved by Newton per step. The tangent is K_s + M/(β dt²) + C γ/(β dt) with C = −∂F_d/∂ẏ; the
/// dependence of the added mass on the tangent direction is left out of the tangent (it is in the
/// residual, so the converged step is exact; Newton converges slightly slower than quadratically).
/// Prescribed end positions are set at t_{n+1}; their velocity and acceleration follow from the
/// Newmark relations. Linear solver: Eigen SparseLU, analyzePattern once, factorize per iteration.
#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <string>
#include <vector>

#include "coral/lines/line_statics.hpp"

namespace coral::lines {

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
};

/// Time integrator of one line. Construct from a static solution (zero velocity and acceleration);
/// step() advances by dt to the given end-B position. No allocation in step() apart from what
/// Eigen's SparseLU::factorize does internally.
class LineDynamics {
 public:
  LineDynamics(const LineModel& model, const VecX& y_static, const DynamicOptions& options, double t0 = 0.0);
  LineDynamics(const LineDynamics&) = delete;  ///< holds a StaticSystem referring to a member
  LineDynamics& operator=(const LineDynamics&) = delete;

  /// Advances one step to time() + dt with end B at `end_b_position` [m]; its velocity [m/s] and
  /// acceleration [m/s²] when known (else they follow from the Newmark relations, which leaves an
  /// O(dt) oscillation in the end acceleration). Throws NumericalError naming the line and the time
  /// when Newton does not converge.
  void step(const Vec3& end_b_position, const Vec3* end_b_velocity = nullptr, const Vec3* end_b_acceleration = nullptr);

  double time() const { return t_; }
  const VecX& y() const { return y_; }
  const VecX& velocity() const { return v_; }
  const VecX& acceleration() const { return a_; }
  /// Force on the supports at the current time (includes inertia and drag of the end elements).
  EndForce end_a() const;
  EndForce end_b() const;
  int last_iterations() const { return last_iterations_; }
  int total_iterations() const { return total_iterations_; }

 private:
  void assemble(const VecX& y, const VecX& v, const VecX& acc);
  void update_kinematics(const VecX& y);

  LineModel model_;          ///< the line as given (current used by the dynamic drag)
  LineModel static_model_;   ///< same line without current (the static part carries no drag)
  DynamicOptions opt_;
  StaticSystem sys_;
  double t_ = 0.0;
  double cm_ = 0.0, cc_ = 0.0;  ///< 1/(β dt²), γ/(β dt)
  VecX y_, v_, a_, yn_, vn_, an_, vt_, at_, R_, dy_;
  Eigen::SparseMatrix<double> Ks_, J_;
  std::vector<double> kd_;      ///< dynamic tangent values in J's pattern
  std::vector<int> slot_;       ///< element entry -> value index
  std::vector<char> keep_;      ///< value index not in a constrained row/column
  std::vector<char> is_lambda_;
  Vec3 dyn_a_ = Vec3::Zero(), dyn_b_ = Vec3::Zero();  ///< dynamic part of the end-node residual rows
  Vec3 react_a_ = Vec3::Zero(), react_b_ = Vec3::Zero();
  bool have_b_kin_ = false;
  Vec3 b_vel_ = Vec3::Zero(), b_acc_ = Vec3::Zero();
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu_;
  int last_iterations_ = 0, total_iterations_ = 0;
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
