#pragma once
/// An FE line (riser) with connectors on its nodes — hydro-pneumatic tensioners on its top end and
/// keel guides at interior nodes (THEORY-NOTES §6, Yang 2009 [2.196–2.201]) — coupled to the
/// bodies through the simulator's PointCoupling interface (doc/drafts/sim-connectors.md §Theory).
///
/// Unknowns: the body points (given by the simulator at every Newton iteration) and the positions
/// z of the "connector nodes" of the line (the riser top when a tensioner holds it, the riser node
/// in each keel guide). The line treats its connector nodes as prescribed interface points
/// (LineDynamics attachment nodes / driven end) and returns their forces and the condensed tangent
/// S (Schur complement) over all interface points. Node residual (dynamics: Newmark β = 1/4,
/// γ = 1/2, the same dt):
///   r_z = F_line(z, x) + Σ F_connector,B(z, x) − m_z a_z(z) = 0,  A_zz = −∂r_z/∂z, A_zx = −∂r_z/∂x,
/// m_z the node masses (tensioner: surface tree W/g; its weight is a load of the tensioner itself).
/// The node unknowns are eliminated by a joint Newton on (x, z): at every trial the lagged update
///   z ← z + A_zz⁻¹ (r_z − A_zx Δx)        (Δx: change of the body points since the last trial)
/// then one line trial; the force and tangent returned to the simulator are
///   F_eff = F_x − K_xz A_zz⁻¹ r_z,   S_eff = K_xx − K_xz A_zz⁻¹ A_zx,
/// i.e. Newton on the full coupled system. Predictor of a step (first trial): the nodes by quadratic
/// extrapolation of their committed positions, z = 3 z_n − 3 z_{n−1} + z_{n−2} (their Newmark velocity
/// and acceleration carry an undamped step-to-step oscillation on a stiff stopper). When the body Newton is nearly converged (|Δx| below
/// 1e-6 m) the nodes are iterated to |A_zz⁻¹ r_z| < node_tolerance. From the second trial of a step on
/// (|Δx| below 1 mm) the connectors' trial regimes are checked (stick ↔ slip: Connector::trial_regime)
/// and, on a switch, the step is iterated further with the new regime (a re-solve of the step).
///
/// Hull side of a connector: two body points, the connector point p and p + L·axis (L = 1 m), so
/// that the tensioner / guide axis direction e = (x₂ − x₁)/L and its rotation with the hull enter
/// the force and the tangent exactly through point positions; the connector's generalised load on
/// its node A (force F_A and moment M_A) becomes the point forces f₁ = F_A + (1/L) [e×] M_A,
/// f₂ = −(1/L) [e×] M_A (the moment about the axis itself is not representable and is dropped:
/// zero for the isotropic laws of tensioners and guides). Rotation of the hull about the axis does
/// not change these laws; the hull's spin rate about the axis is not seen by the relative velocity.
///
/// Statics: the same elimination with the line solved by a quasi-static LineDynamics step (dt = 1e4
/// s: inertia and damping vanish), connectors in their static mode (no friction; the first commit
/// after the equilibrium anchors stuck guides there).
#include <memory>
#include <string>
#include <vector>

#include "coral/connect/connector.hpp"
#include "coral/lines/line_dynamics.hpp"
#include "coral/lines/line_statics.hpp"
#include "coral/lines/line_waves.hpp"
#include "coral/lines/state_archive.hpp"
#include "coral/sim/coupling.hpp"

namespace coral::sim {

/// One connector between a hull point and a node of the line.
struct LineConnector {
  std::unique_ptr<connect::Connector> connector;
  int body = -1;                         ///< hull body (−1: the ground)
  Vec3 point = Vec3::Zero();             ///< connector point, body frame (ground: inertial) [m]
  Vec3 axis = Vec3::UnitZ();             ///< connector axis, body frame (ground: inertial), unit
  Mat3 rest_rotation = Mat3::Identity(); ///< body orientation at rest (connector frame at rest)
  Vec3 rest_position = Vec3::Zero();     ///< body reference point at rest [m]
  int line_end = -1;                     ///< 0 / 1: on end A / end B of the line; −1: at a node
  int node = -1;                         ///< line node (line_end = −1)
  double node_mass = 0.0;                ///< [kg] added to the node (tensioner tree)
};

struct ConnectorCouplingOptions {
  double node_tolerance = 1e-8;   ///< [m] node update |A_zz⁻¹ r_z| accepted at a converged trial
  double lever = 1.0;             ///< [m] L, distance of the second hull point along the axis
  double static_dt = 1e4;         ///< [s] quasi-static line step of the statics
  int max_node_iterations = 20;
};

class ConnectorLineCoupling final : public PointCoupling {
 public:
  /// `model`: the built line (ends at their rest positions; an end carrying a tensioner keeps its
  /// end spec — pinned — for the start shape only); `end_a`/`end_b`: body attachment of each end
  /// (body = −1: ground or held by a connector). Throws ConfigError on an unsupported layout.
  ConnectorLineCoupling(lines::LineModel model, Attachment end_a, Attachment end_b,
                        std::vector<LineConnector> connectors, const lines::DynamicOptions& dynamic,
                        const lines::StaticOptions& statics, double t0, std::vector<double> tension_at = {},
                        const ConnectorCouplingOptions& options = {});

  const std::string& name() const override { return model_.name; }
  int ends() const override { return static_cast<int>(att_.size()); }
  Attachment attachment(int k) const override { return att_[static_cast<size_t>(k)]; }
  void trial(double t, std::span<const Vec3> x, bool statics) override;
  Vec3 force(int k) const override { return force_[static_cast<size_t>(k)]; }
  Mat3 tangent(int i, int j) const override { return tangent_.block<3, 3>(3 * i, 3 * j); }
  void commit(bool statics) override;
  void save_state(std::vector<double>& out) const override;
  void restore_state(std::span<const double>& in) override;
  std::vector<Channel> channels() const override;
  void channel_values(double* out) const override;
  SolverWork solver_work() const override;

  void set_wave_field(std::shared_ptr<const lines::WaveField> waves);
  const lines::LineDynamics& dynamics() const { return *line_; }
  const lines::LineModel& model() const { return model_; }
  /// Node positions of the last trial [m] (one per connector node).
  const std::vector<Vec3>& node_positions() const { return z_; }
  /// Line node of connector node u.
  int node_of(int u) const { return nodes_[static_cast<size_t>(u)].line_node; }
  int connector_count() const { return static_cast<int>(conn_.size()); }
  const connect::Connector& connector(int c) const { return *conn_[static_cast<size_t>(c)].spec.connector; }
  /// Trials of the line in total and node iterations beyond the first (performance counters).
  long line_trials() const { return line_trials_; }
  long regime_switches() const { return regime_switches_; }

 private:
  struct Node {
    int ip = 0;              ///< interface point of the line: 0 end A, 1 end B, 2 + k attachment k
    int line_node = 0;
    double mass = 0.0;
  };
  struct Conn {
    LineConnector spec;
    int u = 0;               ///< node unknown
    int p1 = -1, p2 = -1;    ///< attachment indices of the hull points (−1: ground)
  };
  enum class Role { kNone, kBody, kGround, kNode };
  struct Interface {
    Role role = Role::kNone;
    int index = 0;           ///< attachment (kBody) or node (kNode)
    Vec3 fixed = Vec3::Zero();
  };

  void setup_line(lines::LineDynamics& l) const;
  void state_fields(lines::StateArchive& ar);
  lines::LineDynamics& static_line();
  /// Line trial at the current targets (solve_line false: keep the line's last trial, e.g. after a
  /// regime switch, which changes only the connector loads), connector loads, node elimination.
  void evaluate_all(double t, std::span<const Vec3> x, bool statics, bool solve_line = true);
  void node_states(const Conn& c, std::span<const Vec3> x, bool statics, connect::NodeState& a,
                   connect::NodeState& b) const;
  Vec3 node_velocity(int u, bool statics) const;
  Vec3 point_velocity(int p, const Vec3& x, bool statics) const;

  lines::LineModel model_;
  lines::DynamicOptions dopt_;
  lines::StaticOptions sopt_;
  ConnectorCouplingOptions copt_;
  std::vector<double> tension_at_;
  std::vector<Attachment> att_;
  std::vector<Interface> ifc_;        ///< interface points 0, 1, 2 + k
  std::vector<Node> nodes_;
  std::vector<Conn> conn_;
  std::unique_ptr<lines::LineDynamics> line_, sline_;
  std::shared_ptr<const lines::WaveField> waves_;
  VecX y_static_;
  double t0_ = 0.0, t_last_ = 0.0;
  // per-step state
  bool fresh_ = true;
  std::vector<Vec3> z_, xprev_, xn_, vn_;   ///< node trial positions; attachment points: last trial, committed
  std::vector<Vec3> zh1_, zh2_;             ///< committed node positions at t_{n−1}, t_{n−2} (node predictor)
  std::vector<Vec3> force_;
  MatX tangent_;
  // work space of the elimination (allocated once)
  VecX rz_, fx_, dz_, tmp_, dx_, corr_;
  MatX azz_, azx_, kxx_, kxz_, y_, inv_, unit_;  ///< inv_ = A_zz⁻¹ (a few unknowns), unit_ = I
  Eigen::PartialPivLU<MatX> lu_;
  bool have_lin_ = false;
  long line_trials_ = 0, regime_switches_ = 0, calls_ = 0;  ///< calls_: dynamic trial() calls
  std::vector<double> values_;        ///< channel values at the last commit
};

}  // namespace coral::sim
