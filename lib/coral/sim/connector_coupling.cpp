/// ConnectorLineCoupling: a line with tensioners / keel guides on its nodes (connector_coupling.hpp).
#include "coral/sim/connector_coupling.hpp"
#include "coral/sim/line_coupling.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "coral/core/error.hpp"
#include "coral/core/rotation.hpp"
#include "coral/lines/mooring_system.hpp"
#include "coral/lines/state_archive.hpp"

namespace coral::sim {

namespace {
using End = lines::LineDynamics::End;
using Idx = Eigen::Index;
using Mat9 = Eigen::Matrix<double, 9, 9>;
constexpr double kNearConverged = 1e-6;  ///< [m] body-point change below which the nodes are iterated
/// [m] body-point change below which the connectors' regimes are checked: in practice from the second
/// trial of a step on (the first Newton correction is 1e-5–1e-4 m in a storm, and the iterate after it
/// is within ~1e-8 m of the converged state), so that a stick ↔ slip switch is found while the body
/// Newton is still converging instead of after it (one body iteration less per switch); not on a
/// trial after a correction above 1 mm, whose state may still be far from the converged one
constexpr double kRegimeCheck = 1e-3;
constexpr double kStateTag = 4.2e7 + 4;  ///< marks a ConnectorLineCoupling checkpoint block (format 3: node history)
}  // namespace

ConnectorLineCoupling::ConnectorLineCoupling(lines::LineModel model, Attachment end_a, Attachment end_b,
                                             std::vector<LineConnector> connectors,
                                             const lines::DynamicOptions& dynamic, const lines::StaticOptions& statics,
                                             double t0, std::vector<double> tension_at,
                                             const ConnectorCouplingOptions& options)
    : model_(std::move(model)), dopt_(dynamic), sopt_(statics), copt_(options), tension_at_(std::move(tension_at)),
      t0_(t0), t_last_(t0) {
  const int ne = model_.element_count();
  const lines::LineEnd* ends[2] = {&model_.end_a, &model_.end_b};
  const Attachment eatt[2] = {end_a, end_b};
  ifc_.assign(2, Interface{});
  // connector nodes: one unknown per distinct line node
  auto node_for = [&](int line_node) -> int {
    for (size_t u = 0; u < nodes_.size(); ++u)
      if (nodes_[u].line_node == line_node) return static_cast<int>(u);
    Node n;
    n.line_node = line_node;
    const int e = line_node == 0 ? 0 : (line_node == ne ? 1 : -1);
    if (e >= 0 && ends[e]->kind != lines::LineEnd::Kind::kFree) {
      n.ip = e;  // a driven end: its target becomes the node position
    } else {
      n.ip = static_cast<int>(ifc_.size());
      ifc_.push_back(Interface{});
    }
    nodes_.push_back(n);
    ifc_[static_cast<size_t>(n.ip)] = {Role::kNode, static_cast<int>(nodes_.size()) - 1, Vec3::Zero()};
    return static_cast<int>(nodes_.size()) - 1;
  };
  for (LineConnector& lc : connectors) {
    if (!lc.connector) throw ConfigError("line '" + model_.name + "': empty connector");
    const int line_node = lc.line_end == 0 ? 0 : (lc.line_end == 1 ? ne : lc.node);
    if (line_node < 0 || line_node > ne)
      throw ConfigError("connector '" + lc.connector->name() + "': node " + std::to_string(line_node) +
                        " is not a node of line '" + model_.name + "'");
    Conn c;
    c.u = node_for(line_node);
    nodes_[static_cast<size_t>(c.u)].mass += lc.node_mass;
    c.spec = std::move(lc);
    c.spec.axis.normalize();
    conn_.push_back(std::move(c));
  }
  // line ends on bodies / the ground (those not held by a connector)
  for (int e = 0; e < 2; ++e) {
    if (ifc_[static_cast<size_t>(e)].role == Role::kNode || ends[e]->kind == lines::LineEnd::Kind::kFree) continue;
    if (eatt[e].body >= 0) {
      ifc_[static_cast<size_t>(e)] = {Role::kBody, static_cast<int>(att_.size()), Vec3::Zero()};
      att_.push_back(eatt[e]);
      xn_.push_back(ends[e]->position);
    } else {
      ifc_[static_cast<size_t>(e)] = {Role::kGround, 0, ends[e]->position};
    }
  }
  for (Conn& c : conn_) {
    if (c.spec.body < 0) continue;
    c.p1 = static_cast<int>(att_.size());
    att_.push_back({c.spec.body, c.spec.point});
    att_.push_back({c.spec.body, c.spec.point + copt_.lever * c.spec.axis});
    c.p2 = c.p1 + 1;
    xn_.push_back(c.spec.rest_position + c.spec.rest_rotation * c.spec.point);
    xn_.push_back(c.spec.rest_position + c.spec.rest_rotation * (c.spec.point + copt_.lever * c.spec.axis));
  }
  vn_.assign(att_.size(), Vec3::Zero());
  xprev_ = xn_;
  force_.assign(att_.size(), Vec3::Zero());
  const Idx P = 3 * static_cast<Idx>(att_.size()), U = 3 * static_cast<Idx>(nodes_.size());
  tangent_.setZero(P, P);
  rz_.setZero(U), dz_.setZero(U), fx_.setZero(P), tmp_.setZero(U), dx_.setZero(P), corr_.setZero(P);
  azz_.setZero(U, U), azx_.setZero(U, P), kxx_.setZero(P, P), kxz_.setZero(P, U), y_.setZero(U, P);
  inv_.setZero(U, U), unit_.setIdentity(U, U);

  y_static_ = lines::solve_statics(model_, sopt_).y;
  line_ = std::make_unique<lines::LineDynamics>(model_, y_static_, dopt_, t0_);
  setup_line(*line_);
  z_.resize(nodes_.size());
  for (size_t u = 0; u < nodes_.size(); ++u) z_[u] = y_static_.segment<3>(lines::LineModel::r_index(nodes_[u].line_node));
  zh1_ = zh2_ = z_;  // at rest
  // committed connector states at the rest geometry (friction anchors, channels)
  for (Conn& c : conn_) {
    connect::NodeState a, b;
    node_states(c, xn_, true, a, b);
    c.spec.connector->commit(t0_, a, b);
  }
}

void ConnectorLineCoupling::setup_line(lines::LineDynamics& l) const {
  for (const Interface& f : std::span(ifc_).subspan(2)) l.add_attachment_node(nodes_[static_cast<size_t>(f.index)].line_node);
  for (int e = 0; e < 2; ++e)  // ground ends keep their position: out of the condensation
    if (ifc_[static_cast<size_t>(e)].role == Role::kGround) l.set_end_anchored(e == 0 ? End::kA : End::kB);
}

lines::LineDynamics& ConnectorLineCoupling::static_line() {
  if (!sline_) {
    lines::DynamicOptions o = dopt_;
    o.dt = copt_.static_dt;
    o.reuse_tangent = false;
    o.axial_damping_ratio = 0.0;
    sline_ = std::make_unique<lines::LineDynamics>(model_, y_static_, o, t0_);
    setup_line(*sline_);
  }
  return *sline_;
}

void ConnectorLineCoupling::set_wave_field(std::shared_ptr<const lines::WaveField> waves) {
  waves_ = std::move(waves);
  line_->set_wave_field(waves_.get());
}

Vec3 ConnectorLineCoupling::point_velocity(int p, const Vec3& x, bool statics) const {
  if (statics || p < 0) return Vec3::Zero();
  return 2.0 * (x - xn_[static_cast<size_t>(p)]) / dopt_.dt - vn_[static_cast<size_t>(p)];
}

Vec3 ConnectorLineCoupling::node_velocity(int u, bool statics) const {
  if (statics) return Vec3::Zero();
  const int r = lines::LineModel::r_index(nodes_[static_cast<size_t>(u)].line_node);
  return 2.0 * (z_[static_cast<size_t>(u)] - line_->y().segment<3>(r)) / dopt_.dt - line_->velocity().segment<3>(r);
}

void ConnectorLineCoupling::node_states(const Conn& c, std::span<const Vec3> x, bool statics, connect::NodeState& a,
                                        connect::NodeState& b) const {
  const double L = copt_.lever;
  Vec3 x1 = c.spec.point, e = c.spec.axis, v1 = Vec3::Zero(), v2 = Vec3::Zero();
  if (c.p1 >= 0) {
    x1 = x[static_cast<size_t>(c.p1)];
    const Vec3 x2 = x[static_cast<size_t>(c.p2)];
    e = (x2 - x1) / L;
    v1 = point_velocity(c.p1, x1, statics);
    v2 = point_velocity(c.p2, x2, statics);
  }
  const Vec3 e_rest = c.p1 >= 0 ? Vec3(c.spec.rest_rotation * c.spec.axis) : c.spec.axis;
  const Mat3 Q = Eigen::Quaterniond::FromTwoVectors(e_rest, e).toRotationMatrix();
  a.position = x1;
  a.rotation = c.p1 >= 0 ? Mat3(Q * c.spec.rest_rotation) : Mat3::Identity();
  a.velocity = v1;
  a.angular_velocity = e.cross(v2 - v1) / L;
  b.position = z_[static_cast<size_t>(c.u)];
  b.rotation.setIdentity();
  b.velocity = node_velocity(c.u, statics);
  b.angular_velocity.setZero();
}

void ConnectorLineCoupling::evaluate_all(double t, std::span<const Vec3> x, bool statics, bool solve_line) {
  lines::LineDynamics& l = statics ? static_line() : *line_;
  for (size_t ip = 0; solve_line && ip < ifc_.size(); ++ip) {
    const Interface& f = ifc_[ip];
    Vec3 target;
    if (f.role == Role::kBody)
      target = x[static_cast<size_t>(f.index)];
    else if (f.role == Role::kGround)
      target = f.fixed;
    else if (f.role == Role::kNode)
      target = z_[static_cast<size_t>(f.index)];
    else
      continue;
    if (ip < 2)
      l.set_end_target(ip == 0 ? End::kA : End::kB, target);
    else
      l.set_node_target(static_cast<int>(ip) - 2, target);
  }
  if (solve_line) {
    l.trial();
    if (!l.has_tangent()) l.refresh_tangent();  // converged without a factorisation (first trial)
    ++line_trials_;
  }
  rz_.setZero(), fx_.setZero(), azz_.setZero(), azx_.setZero(), kxx_.setZero(), kxz_.setZero();
  // line: forces on the interface points and the condensed tangent
  for (size_t ip = 0; ip < ifc_.size(); ++ip) {
    const Interface& fi = ifc_[ip];
    if (fi.role != Role::kBody && fi.role != Role::kNode) continue;
    const Vec3 F = ip < 2 ? l.trial_end_force(ip == 0 ? End::kA : End::kB) : l.trial_node_force(static_cast<int>(ip) - 2);
    const Idx i3 = 3 * fi.index;
    (fi.role == Role::kBody ? fx_ : rz_).segment<3>(i3) += F;
    for (size_t iq = 0; iq < ifc_.size(); ++iq) {
      const Interface& fj = ifc_[iq];
      if (fj.role != Role::kBody && fj.role != Role::kNode) continue;
      const Mat3 S = l.interface_stiffness(static_cast<int>(ip), static_cast<int>(iq));
      const Idx j3 = 3 * fj.index;
      if (fi.role == Role::kBody)
        (fj.role == Role::kBody ? kxx_ : kxz_).block<3, 3>(i3, j3) += S;
      else
        (fj.role == Role::kBody ? azx_ : azz_).block<3, 3>(i3, j3) += S;
    }
  }
  // node masses (tensioner trees): inertia −m a
  if (!statics) {
    const double dt = dopt_.dt;
    for (size_t u = 0; u < nodes_.size(); ++u) {
      const double m = nodes_[u].mass;
      if (m <= 0.0) continue;
      const int r = lines::LineModel::r_index(nodes_[u].line_node);
      const Vec3 a = 4.0 * (z_[u] - line_->y().segment<3>(r) - dt * line_->velocity().segment<3>(r)) / (dt * dt) -
                     line_->acceleration().segment<3>(r);
      rz_.segment<3>(3 * static_cast<Idx>(u)) -= m * a;
      azz_.block<3, 3>(3 * static_cast<Idx>(u), 3 * static_cast<Idx>(u)) += (4.0 * m / (dt * dt)) * Mat3::Identity();
    }
  }
  // connectors
  const double cv = statics ? 0.0 : 2.0 / dopt_.dt, L = copt_.lever;
  connect::ConnectorLoad load;
  for (Conn& c : conn_) {
    connect::NodeState a, b;
    node_states(c, x, statics, a, b);
    c.spec.connector->evaluate(t, a, b, load);
    const Mat9 G = load.stiffness.topLeftCorner<9, 9>() + cv * load.damping.topLeftCorner<9, 9>();
    const Vec3 e = c.p1 >= 0 ? Vec3((x[static_cast<size_t>(c.p2)] - x[static_cast<size_t>(c.p1)]) / L) : c.spec.axis;
    const Vec3 FA = load.force.segment<3>(0), MA = load.force.segment<3>(3), FB = load.force.segment<3>(6);
    const Idx u3 = 3 * c.u;
    rz_.segment<3>(u3) += FB;
    if (c.p1 < 0) {
      azz_.block<3, 3>(u3, u3) += G.block<3, 3>(6, 6);
      continue;
    }
    Mat9 B = Mat9::Zero();  // (δp_A, δθ_A, δp_B) = B (δx1, δx2, δz)
    const Mat3 se = skew(e) / L;
    B.block<3, 3>(0, 0).setIdentity();
    B.block<3, 3>(3, 0) = -se;
    B.block<3, 3>(3, 3) = se;
    B.block<3, 3>(6, 6).setIdentity();
    const Mat9 GB = G.lazyProduct(B);
    Mat9 K = B.transpose().lazyProduct(GB);
    const Mat3 sm = skew(MA) / (L * L);  // f₂ = (1/L²) M_A × (x₂ − x₁)
    K.block<3, 3>(0, 0) -= sm;
    K.block<3, 3>(0, 3) += sm;
    K.block<3, 3>(3, 0) += sm;
    K.block<3, 3>(3, 3) -= sm;
    const Vec3 f2 = -se * MA;
    const Idx p3[2] = {3 * c.p1, 3 * c.p2};
    fx_.segment<3>(p3[0]) += FA - f2;
    fx_.segment<3>(p3[1]) += f2;
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) kxx_.block<3, 3>(p3[i], p3[j]) += K.block<3, 3>(3 * i, 3 * j);
      kxz_.block<3, 3>(p3[i], u3) += K.block<3, 3>(3 * i, 6);
      azx_.block<3, 3>(u3, p3[i]) += K.block<3, 3>(6, 3 * i);
    }
    azz_.block<3, 3>(u3, u3) += K.block<3, 3>(6, 6);
  }
  // a few unknowns (3 per connector node): A_zz⁻¹ by column solves, then coefficient-based
  // products, not Eigen's blocked matrix-matrix kernels, whose packing dominated at these sizes
  lu_.compute(azz_);
  for (Idx c = 0; c < azz_.cols(); ++c) inv_.col(c) = lu_.solve(unit_.col(c));
  dz_.noalias() = inv_ * rz_;
  y_.noalias() = inv_.lazyProduct(azx_);
  if (!dz_.allFinite())
    throw NumericalError("line '" + model_.name + "': singular connector-node system at t = " + std::to_string(t) +
                         " s (a connector node without stiffness?)");
}

void ConnectorLineCoupling::trial(double t, std::span<const Vec3> x, bool statics) {
  t_last_ = t;
  if (!statics) ++calls_;
  if (statics)
    for (Conn& c : conn_) c.spec.connector->set_static(true);
  double dxmax = std::numeric_limits<double>::infinity();
  if (have_lin_ && !(fresh_ && !statics)) {
    // lagged Newton update of the nodes for the change of the body points since the last trial
    dxmax = 0.0;
    VecX& dx = dx_;
    for (size_t p = 0; p < att_.size(); ++p) {
      dx.segment<3>(3 * static_cast<Idx>(p)) = x[p] - xprev_[p];
      dxmax = std::max(dxmax, (x[p] - xprev_[p]).cwiseAbs().maxCoeff());
    }
    tmp_ = dz_;
    tmp_.noalias() -= y_ * dx;
    for (size_t u = 0; u < nodes_.size(); ++u) z_[u] += tmp_.segment<3>(3 * static_cast<Idx>(u));
  } else if (!statics) {
    // predictor of the connector nodes from their committed POSITIONS only, quadratic extrapolation
    // z = 3 z_n − 3 z_{n−1} + z_{n−2} (exact for motions quadratic in t). Not y + dt v + dt²/2 a of
    // the line node: on a tensioner stopper the riser-top mode has ω dt ≫ 1 and the trapezoidal
    // rule keeps its velocity and acceleration as an undamped ±oscillation from step to step while
    // the positions stay smooth (doc/drafts/tensioner-robust.md); that predictor put the first
    // iterate ~0.9 m off the converged node, across the stop, and the line Newton failed.
    for (size_t u = 0; u < nodes_.size(); ++u) {
      const int r = lines::LineModel::r_index(nodes_[u].line_node);
      z_[u] = 3.0 * (line_->y().segment<3>(r) - zh1_[u]) + zh2_[u];
    }
  }
  fresh_ = false;
  // statics: the nodes are always iterated to their equilibrium, so that the force returned for a pose
  // does not depend on the trials before it (the static Newton's line search compares residuals)
  const bool near = statics || dxmax < kNearConverged;
  for (int it = 0;; ++it) {
    evaluate_all(t, x, statics);
    if (!near || it >= copt_.max_node_iterations || dz_.cwiseAbs().maxCoeff() < copt_.node_tolerance) break;
    for (size_t u = 0; u < nodes_.size(); ++u) z_[u] += dz_.segment<3>(3 * static_cast<Idx>(u));
  }
  if (!statics && dxmax < kRegimeCheck) {
    bool switched = false;
    for (Conn& c : conn_) {
      connect::NodeState a, b;
      node_states(c, x, statics, a, b);
      if (c.spec.connector->trial_regime(t, a, b)) switched = true;
    }
    if (switched) {
      ++regime_switches_;
      evaluate_all(t, x, statics, false);  // the same line state (same targets), the new regime's connector loads
    }
  }
  corr_.noalias() = kxz_ * dz_;
  for (size_t p = 0; p < att_.size(); ++p)
    force_[p] = fx_.segment<3>(3 * static_cast<Idx>(p)) - corr_.segment<3>(3 * static_cast<Idx>(p));
  tangent_ = kxx_;
  tangent_.noalias() -= kxz_.lazyProduct(y_);
  for (size_t p = 0; p < att_.size(); ++p) xprev_[p] = x[p];
  have_lin_ = true;
}

void ConnectorLineCoupling::commit(bool statics) {
  if (statics) {
    if (sline_) y_static_ = sline_->trial_y();
    sline_.reset();
    model_.end_a.position = y_static_.segment<3>(lines::LineModel::r_index(0));
    model_.end_b.position = y_static_.segment<3>(lines::LineModel::r_index(model_.element_count()));
    line_ = std::make_unique<lines::LineDynamics>(model_, y_static_, dopt_, t0_);
    setup_line(*line_);
    if (waves_) line_->set_wave_field(waves_.get());
    xn_ = xprev_;
    for (Vec3& v : vn_) v.setZero();
    for (size_t u = 0; u < nodes_.size(); ++u)
      z_[u] = y_static_.segment<3>(lines::LineModel::r_index(nodes_[u].line_node));
    zh1_ = zh2_ = z_;  // at rest
    for (Conn& c : conn_) {
      c.spec.connector->set_static(false);
      connect::NodeState a, b;
      node_states(c, xn_, true, a, b);
      c.spec.connector->commit(t0_, a, b);  // anchors stuck guides at the equilibrium
    }
  } else {
    for (size_t u = 0; u < nodes_.size(); ++u) {  // position history of the predictor
      zh2_[u] = zh1_[u];
      zh1_[u] = line_->y().segment<3>(lines::LineModel::r_index(nodes_[u].line_node));
    }
    line_->commit();
    for (size_t p = 0; p < att_.size(); ++p) {
      const Vec3 v = 2.0 * (xprev_[p] - xn_[p]) / dopt_.dt - vn_[p];
      xn_[p] = xprev_[p];
      vn_[p] = v;
    }
    for (Conn& c : conn_) {
      connect::NodeState a, b;
      node_states(c, xn_, true, a, b);  // positions; velocities of the committed state below
      if (c.p1 >= 0) {
        a.velocity = vn_[static_cast<size_t>(c.p1)];
        a.angular_velocity = ((xn_[static_cast<size_t>(c.p2)] - xn_[static_cast<size_t>(c.p1)]) / copt_.lever)
                                 .cross(vn_[static_cast<size_t>(c.p2)] - vn_[static_cast<size_t>(c.p1)]) / copt_.lever;
      }
      b.velocity = line_->velocity().segment<3>(lines::LineModel::r_index(nodes_[static_cast<size_t>(c.u)].line_node));
      c.spec.connector->commit(t_last_, a, b);
    }
  }
  fresh_ = true;
  have_lin_ = false;
}

void ConnectorLineCoupling::save_state(std::vector<double>& out) const {
  // Block: tag, the coupling's own state (static shape and end positions, committed hull points and
  // their velocities, counters, last forces and tangent), the line's complete dynamic state
  // (lines::LineDynamics::save_state) and every connector's committed state (friction regime and
  // anchor, lagged sign, channel values). The line's tangent is refreshed at the committed state
  // first, and again after a restore: its attachment-node rows and condensation (not part of the
  // line's own block) are then rebuilt from the same state in both runs, so that the restarted run
  // continues bit for bit.
  auto& self = const_cast<ConnectorLineCoupling&>(*this);  // the writer only reads; the refresh is repeated on restore
  self.line_->refresh_tangent();
  out.push_back(kStateTag);
  lines::StateArchive ar = lines::StateArchive::writer(out);
  self.state_fields(ar);
  line_->save_state(out);
  for (const Conn& c : conn_) c.spec.connector->save_state(out);
}

void ConnectorLineCoupling::state_fields(lines::StateArchive& ar) {
  ar(y_static_), ar(model_.end_a.position), ar(model_.end_b.position), ar(t_last_), ar(line_trials_),
      ar(regime_switches_);
  for (size_t p = 0; p < att_.size(); ++p) ar(xn_[p]), ar(vn_[p]), ar(force_[p]);
  for (size_t u = 0; u < nodes_.size(); ++u) ar(zh1_[u]), ar(zh2_[u]);
  ar(tangent_);
}

void ConnectorLineCoupling::restore_state(std::span<const double>& in) {
  if (in.empty() || in[0] != kStateTag)
    throw ConfigError("checkpoint: line '" + model_.name + "' with connectors: no state of this version");
  in = in.subspan(1);
  lines::StateArchive ar = lines::StateArchive::reader(in, "line '" + model_.name + "'");
  state_fields(ar);
  if (y_static_.size() != model_.unknown_count())
    throw ConfigError("checkpoint: line '" + model_.name + "' does not match the case (unknowns differ)");
  in = in.subspan(ar.consumed());
  sline_.reset();
  line_->restore_state(in);  // in place: attachment nodes and wave field of this case are kept
  line_->refresh_tangent();  // as in save_state
  for (Conn& c : conn_) c.spec.connector->restore_state(in);
  for (size_t u = 0; u < nodes_.size(); ++u) z_[u] = line_->y().segment<3>(lines::LineModel::r_index(nodes_[u].line_node));
  xprev_ = xn_;
  fresh_ = true;
  have_lin_ = false;
}

SolverWork ConnectorLineCoupling::solver_work() const { return solver_work_of(*line_, calls_, regime_switches_); }

std::vector<Channel> ConnectorLineCoupling::channels() const {
  std::vector<Channel> c{{model_.name + ".tension_a", "N"}, {model_.name + ".tension_b", "N"}};
  for (double f : tension_at_) {
    char buf[48];
    std::snprintf(buf, sizeof buf, ".tension_at_%g", f);
    c.push_back({model_.name + buf, "N"});
  }
  for (const Conn& k : conn_)
    for (const connect::ConnectorChannel& ch : k.spec.connector->channels()) c.push_back({ch.name, ch.unit});
  return c;
}

void ConnectorLineCoupling::channel_values(double* out) const {
  size_t k = 0;
  out[k++] = line_->end_a().tension;
  out[k++] = line_->end_b().tension;
  const double len = model_.total_length();
  for (double f : tension_at_) out[k++] = lines::tension_at(model_, line_->y(), f * len, dopt_.stretch);
  for (const Conn& c : conn_) {
    c.spec.connector->channel_values(out + k);
    k += c.spec.connector->channels().size();
  }
}

}  // namespace coral::sim
