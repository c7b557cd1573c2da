#pragma once
/// Coupled nonlinear time-domain simulation of rigid bodies, lines and connectors.
///
/// ## Library API (used by coral-sim and coral-decay)
///   sim::Simulator s(bodies, options);          // RigidBody list (rigid_body.hpp), dt, tolerances
///   s.add_load(std::unique_ptr<Load>);          // body loads (system_state.hpp), e.g. app::build_sim_loads
///   s.add_coupling(std::unique_ptr<PointCoupling>);   // FE lines (line_coupling.hpp)
///   s.add_connector(std::unique_ptr<connect::Connector>, Attachment a, Attachment b);
///   s.add_output_point(name, body, point);      // extra point channels
///   s.set_body_state(i, BodyState);             // optional initial pose/velocity (default: rest)
///   s.solve_static();                           // optional: static equilibrium at t0 (bodies + lines)
///   s.initialise();                             // consistent accelerations at t0, commit
///   s.step();  or  s.run(t_end, observer);      // advance by dt; observer(s) after every step
///   s.time(), s.steps(), s.body(i), s.state(), s.channels(), s.channel_values(out)
///   s.save_checkpoint(path) / s.load_checkpoint(path)   // bit-exact restart
/// Errors: NumericalError naming the body/DOF (or line) and the time when Newton fails or the
/// state becomes NaN / diverges; ConfigError for inconsistent models.
///
/// ## Equations (doc/drafts/coral-sim.md §Theory)
/// Newton–Euler at the CoG G of each body, inertial axes (Yang 2009 eq. 2.1–2.15, written in
/// momentum form): p = m v_G, L = I(R) ω with I(R) = R I_G Rᵀ,
///   ṗ = F_G,   L̇ = M_G,     G_b = (F_G, M_G) = Tᵀ F_O + (0, 0, −m g, 0, 0, 0),
/// F_O the generalised load about the reference point O (loads, lines, connectors), c = R b_g,
/// T = [[1, [c×]], [0, 1]] (δq_O = T δq_G) so that M_G = M_O − c × F. The gyroscopic term ω × Iω
/// is contained in L̇ = d(Iω)/dt exactly.
///
/// ## Integrator: trapezoidal rule (Newmark β = 1/4, γ = 1/2) on the rotation group
/// Unknowns of step n → n+1 per body: y = (x_G,n+1, Δθ) with R_{n+1} = exp(skew(Δθ)) R_n and
///   v_{n+1} = 2 (x_{n+1} − x_n)/dt − v_n,   a_{n+1} = 2 (v_{n+1} − v_n)/dt − a_n,
///   ω_{n+1} = exp(skew(Δθ)) (2 Δθ/dt − ω_n), α_{n+1} = 2 (ω_{n+1} − ω_n)/dt − α_n.
/// The ω update is the trapezoidal rule on the BODY-frame angular velocity W = Rᵀω:
/// R_{n+1} = R_n exp(skew(Θ)), Θ = dt (W_n + W_{n+1})/2 = R_nᵀ Δθ (Simo & Wong 1991). Balance of
/// momentum (trapezoidal rule on ḣ = G):
///   r(y) = (2/dt) (h_{n+1} − h_n) − G_n − G_{n+1} = 0,    h = (m v_G, I(R) ω).
/// For a free body p and L are conserved exactly, and so is the kinetic energy (Θ is parallel to
/// W_n + W_{n+1} and exp(Θ) maps I_G W_{n+1} to I_G W_n); second order. Newton on r with the tangent
///   ∂r/∂y = H + Tᵀ (K P + (2/dt) C T + (4/dt²) M T) + Σ_lines Jᵀ S J + Σ_connectors …,
///   H = diag(4m/dt² 1, (2/dt)[(2/dt) I E − [(Iω)×] J_l(Δθ)]),  E = exp(skew(Δθ)),  P = T diag(1, J_l),
/// K, C, M from the loads' LoadJacobian; the lines enter by their condensed 3×3 tangents
/// S = −∂F/∂x (exact block elimination of the line unknowns, equivalent to the stiff hull–line
/// spring coupling of Yang 2009 eq. 2.171–2.180 with the spring made rigid).
#include <filesystem>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "coral/connect/connector.hpp"
#include "coral/sim/coupling.hpp"
#include "coral/sim/rigid_body.hpp"
#include "coral/sim/system_state.hpp"

namespace coral::sim {

struct SimulatorOptions {
  double dt = 0.05;               ///< [s] > 0
  double t0 = 0.0;                ///< [s] start time
  double gravity = kStandardGravity;  ///< [m/s²]
  /// Newton convergence: the residual converted to an equivalent displacement, |r_x| dt²/(4m) [m]
  /// and |r_θ| dt²/(4 I_min) [rad], below this.
  double tolerance = 1e-9;
  int max_iterations = 25;        ///< Newton iterations per step
  /// Divergence guard: a displacement from rest beyond this [m] or |ω| beyond max_angular_velocity
  /// stops the run (NumericalError naming the body and DOF).
  double max_displacement = 1e5;
  double max_angular_velocity = 50.0;  ///< [rad/s]
};

/// Per-step statistics.
struct StepReport {
  int iterations = 0;
  double residual = 0.0;          ///< final scaled residual [m | rad]
};

class Simulator {
 public:
  Simulator(std::vector<RigidBody> bodies, const SimulatorOptions& options);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  void add_load(std::unique_ptr<Load> load);
  void add_coupling(std::unique_ptr<PointCoupling> coupling);
  void add_connector(std::unique_ptr<connect::Connector> connector, Attachment a, Attachment b);
  /// Output point: position, velocity and acceleration channels `<name>.x` … (point in body frame [m]).
  void add_output_point(const std::string& name, int body, const Vec3& point);

  /// Sets the state of body i at the reference point (before initialise()).
  void set_body_state(size_t i, const BodyState& state);
  /// Static equilibrium at t0 of all bodies and couplings (zero velocity): Newton on the sum of the
  /// loads (at t0 — environmental loads ramped to zero), gravity, lines (static solve) and connectors.
  /// Returns the Newton iterations; NumericalError when it does not converge.
  int solve_static(int max_iterations = 100);
  /// Consistent accelerations at t0 (solves the equations of motion for ẍ, ω̇) and commits t0.
  void initialise();
  /// One step of dt. Throws NumericalError (body, DOF, time) on failure; the state stays at t_n.
  const StepReport& step();
  /// Steps until time() ≥ t_end − dt/2; observer after every step (may be empty).
  void run(double t_end, const std::function<void(const Simulator&)>& observer = {});

  double time() const { return t_; }
  long steps() const { return steps_; }
  double dt() const { return opt_.dt; }
  size_t body_count() const { return bodies_.size(); }
  const RigidBody& body_properties(size_t i) const { return bodies_[i]; }
  const BodyState& body(size_t i) const { return state_[i]; }
  SystemState state() const { return {t_, state_}; }
  const StepReport& last_step() const { return report_; }
  long total_iterations() const { return total_iterations_; }
  size_t coupling_count() const { return couplings_.size(); }
  const PointCoupling& coupling(size_t i) const { return *couplings_[i]; }

  /// Linear momentum [N s] and angular momentum about the inertial origin [N m s] of body i.
  Vec3 linear_momentum(size_t i) const;
  Vec3 angular_momentum(size_t i) const;
  /// Kinetic energy of body i [J].
  double kinetic_energy(size_t i) const;

  /// All output channels: per body `<b>.surge|sway|heave` [m] (reference point, inertial),
  /// `<b>.roll|pitch|yaw` [deg] (z-y'-x'' Euler angles of R R₀ᵀ), `<b>.cog_x|y|z` [m], then each
  /// output point `<p>.x|y|z` [m], `<p>.vx|vy|vz` [m/s], `<p>.ax|ay|az` [m/s²], then the
  /// couplings' and connectors' channels.
  const std::vector<Channel>& channels() const { return channels_; }
  void channel_values(double* out) const;

  /// Binary checkpoint of the committed state (bodies, loads, couplings); load_checkpoint restores
  /// it into a simulator built from the same case (ConfigError when it does not match).
  void save_checkpoint(const std::filesystem::path& path) const;
  void load_checkpoint(const std::filesystem::path& path);

 private:
  struct BodyData;
  struct ConnectorLink;
  void build_channels();
  void evaluate(bool jacobian, bool statics);
  void kinematics_from_unknowns();
  void check_state() const;
  std::string where(size_t body, int dof) const;

  std::vector<RigidBody> bodies_;
  SimulatorOptions opt_;
  std::vector<std::unique_ptr<Load>> loads_;
  std::vector<std::unique_ptr<PointCoupling>> couplings_;
  std::vector<std::unique_ptr<ConnectorLink>> connectors_;
  struct OutputPoint {
    std::string name;
    int body = 0;
    Vec3 point = Vec3::Zero();
  };
  std::vector<OutputPoint> points_;
  std::vector<BodyData> data_;      ///< committed (n) and trial (n+1) integrator data per body
  std::vector<BodyState> state_;    ///< committed state at the reference point (time t_)
  std::vector<BodyState> trial_;    ///< trial state at t_{n+1}
  std::vector<Channel> channels_;
  double t_ = 0.0;
  long steps_ = 0;
  bool initialised_ = false;
  StepReport report_;
  long total_iterations_ = 0;
  // work space (allocated once)
  VecX force_, residual_, dy_;
  MatX tangent_;
  LoadJacobian jac_;
  std::vector<Vec3> xatt_;
};

}  // namespace coral::sim
