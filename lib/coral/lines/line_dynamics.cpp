#include "coral/lines/line_dynamics.hpp"

#include <algorithm>
#include <cmath>

#include "coral/core/error.hpp"
#include "coral/lines/line_flex_joint.hpp"

namespace coral::lines {

namespace {

constexpr double kBeta = 0.25, kGamma = 0.5;  ///< Newmark average acceleration
constexpr int kBand = 14;                     ///< half-bandwidth of the line tangent

EndForce make_end_force(const Vec3& reaction) {
  EndForce f;
  f.force = -reaction;
  f.tension = f.force.norm();
  f.horizontal = std::hypot(f.force.x(), f.force.y());
  f.vertical = f.force.z();
  f.angle_deg = std::atan2(f.vertical, f.horizontal) * kRadToDeg;
  return f;
}

LineModel without_current(const LineModel& m) {
  LineModel s = m;
  s.current = Current{};
  return s;
}

StaticOptions static_options(const DynamicOptions& o) {
  StaticOptions s;
  s.stretch = o.stretch;
  s.ei_floor_ratio = o.ei_floor_ratio;
  return s;
}

}  // namespace

LineDynamics::LineDynamics(const LineModel& model, const VecX& y_static, const DynamicOptions& options, double t0)
    : model_(model), static_model_(without_current(model)), opt_(options), sys_(static_model_, static_options(options)),
      t_(t0) {
  if (!(opt_.dt > 0.0)) throw InputError({"--dt", 0, ""}, "time step must be > 0 s");
  n_ = model_.unknown_count();
  if (y_static.size() != n_) throw ConfigError("LineDynamics: start vector size does not match line '" + model_.name + "'");
  ctx_.model = &model_;
  ctx_.static_model = &static_model_;
  ctx_.stretch = opt_.stretch;
  ctx_.cm = 1.0 / (kBeta * opt_.dt * opt_.dt);
  ctx_.cc = kGamma / (kBeta * opt_.dt);
  ctx_.cache_seabed();
  const int ne = model_.element_count();
  el_.reserve(static_cast<size_t>(ne));
  for (int e = 0; e < ne; ++e) {
    const LineElement& le = model_.elements()[static_cast<size_t>(e)];
    const double floor = opt_.ei_floor_ratio * model_.type_of(e).ea * le.length * le.length;
    el_.push_back(make_dynamic_element_data(model_, e, floor, opt_.axial_damping_ratio));
  }
  uw_.assign(static_cast<size_t>(ne) * kGaussPoints, Vec3::Zero());
  duw_ = uw_;
  y_ = y_static;
  yn_ = y_static;
  yp_ = y_static;
  yref_ = y_static;
  vn_.setZero(n_);
  an_.setZero(n_);
  vt_ = vn_;
  at_ = an_;
  R_.setZero(n_);
  dy_.setZero(n_);
  work_.setZero(n_);
  fixed_.assign(static_cast<size_t>(n_), 0);
  for (int i = 0; i < n_; ++i) fixed_[static_cast<size_t>(i)] = sys_.constrained()[static_cast<size_t>(i)] ? 1 : 0;
  is_lambda_.resize(static_cast<size_t>(n_));
  for (int i = 0; i < n_; ++i) is_lambda_[static_cast<size_t>(i)] = (i % 8) >= 6 ? 1 : 0;
  const LineEnd* ends[2] = {&model_.end_a, &model_.end_b};
  node_index_[0] = LineModel::r_index(0);
  node_index_[1] = LineModel::r_index(ne);
  for (int e = 0; e < 2; ++e) {
    driven_[e] = ends[e]->kind != LineEnd::Kind::kFree;
    target_x_[e] = y_.segment<3>(node_index_[e]);
    last_x_[e] = target_x_[e];
    target_v_[e].setZero();
    target_a_[e].setZero();
    target_kin_[e] = true;  // at rest until told otherwise
    if (driven_[e])
      for (int k = 0; k < 3; ++k) dof_[ndof_++] = node_index_[e] + k;
    react_[e].setZero();
  }
  J_ = BandMatrix(n_, kBand, kBand);
  F_ = BandMatrix(n_, kBand, kBand);
  X_.setZero(n_, 6);
  S_.setZero();
  assemble(false);  // reactions of the start state (current drag included)
  for (int e = 0; e < 2; ++e) react_n_[e] = react_[e];
}

void LineDynamics::set_end_target(End end, const Vec3& position, const Vec3& velocity, const Vec3& acceleration) {
  const int e = static_cast<int>(end);
  if (!driven_[e] && (released_[e] || sliding_[e])) return;  // disconnected by an event: no target
  if (!driven_[e])
    throw ConfigError("line '" + model_.name + "': end " + (e == 0 ? "A" : "B") + " is free, it cannot be driven");
  target_x_[e] = position;
  target_v_[e] = velocity;
  target_a_[e] = acceleration;
  target_kin_[e] = true;
}

void LineDynamics::set_end_target(End end, const Vec3& position) {
  const int e = static_cast<int>(end);
  if (!driven_[e] && (released_[e] || sliding_[e])) return;  // disconnected by an event: no target
  if (!driven_[e])
    throw ConfigError("line '" + model_.name + "': end " + (e == 0 ? "A" : "B") + " is free, it cannot be driven");
  target_x_[e] = position;
  target_kin_[e] = false;
}

void LineDynamics::set_wave_field(const WaveField* waves) {
  waves_ = waves;
  wave_cache_ = waves ? waves->make_cache(uw_.size()) : nullptr;
  wave_points_.assign(uw_.size(), Vec3::Zero());
  std::fill(uw_.begin(), uw_.end(), Vec3::Zero());
  std::fill(duw_.begin(), duw_.end(), Vec3::Zero());
}

void LineDynamics::update_waves() {
  if (!waves_) return;
  const double t1 = t_ + opt_.dt;
  for (size_t e = 0; e < el_.size(); ++e) {
    const double* ye = y_.data() + 8 * e;
    for (int g = 0; g < kGaussPoints; ++g) {
      const ElementShape& sh = el_[e].sh[g];
      Vec3 r = Vec3::Zero();
      for (int k = 0; k < 4; ++k) r += sh.c0[k] * Eigen::Map<const Vec3>(ye + kGroupOffset[k]);
      wave_points_[e * kGaussPoints + static_cast<size_t>(g)] = r;
    }
  }
  // One batch per step (the cache keeps the position factors of each Gauss point, line_waves.hpp).
  waves_->kinematics_batch(wave_points_, t1, uw_, duw_, wave_cache_.get());
}

double LineDynamics::predicted(int i, bool kinematic) const {
  const double dt = opt_.dt;
  return kinematic ? yn_[i] + dt * vn_[i] + 0.5 * dt * dt * an_[i] : yn_[i];
}

void LineDynamics::predict(bool kinematic) {
  for (int i = 0; i < n_; ++i) {
    const size_t u = static_cast<size_t>(i);
    if (fixed_[u])
      y_[i] = yn_[i];
    else if (is_lambda_[u])
      y_[i] = kinematic && opt_.lambda_extrapolation ? 2.0 * yn_[i] - yp_[i] : yn_[i];  // linear in time
    else
      y_[i] = predicted(i, kinematic);
  }
  apply_targets(true, kinematic);
}

void LineDynamics::update_kinematics() {
  // Newmark: a = (y − y_n − dt v_n)/(β dt²) − (1/(2β) − 1) a_n,  v = v_n + dt ((1 − γ) a_n + γ a).
  const double dt = opt_.dt, cm = ctx_.cm;
  at_ = cm * (y_ - yn_ - dt * vn_) - (0.5 / kBeta - 1.0) * an_;
  vt_ = vn_ + dt * ((1.0 - kGamma) * an_ + kGamma * at_);
  for (int e = 0; e < 2; ++e)
    if (driven_[e] && target_kin_[e]) {
      vt_.segment<3>(node_index_[e]) = target_v_[e];
      at_.segment<3>(node_index_[e]) = target_a_[e];
    }
}

void LineDynamics::assemble(bool tangent) {
  ++count_.assemblies;
  if (tangent) ++count_.tangents;
  R_.setZero();
  if (tangent) J_.set_zero();
  Vec15 Re;
  Mat15 Ke;
  const bool wave = waves_ != nullptr;
  for (size_t e = 0; e < el_.size(); ++e) {
    const size_t o = 8 * e;
    const size_t g = e * kGaussPoints;
    dynamic_element(ctx_, el_[e], y_.data() + o, vt_.data() + o, at_.data() + o, yref_.data() + o,
                    wave ? uw_.data() + g : nullptr, wave ? duw_.data() + g : nullptr, Re, tangent ? &Ke : nullptr);
    R_.segment<15>(static_cast<Eigen::Index>(o)) += Re;
    if (tangent) {
      const int b = static_cast<int>(o);
      for (int i = 0; i < 15; ++i) {
        double* row = &J_(b + i, b);
        for (int j = 0; j < 15; ++j) row[j] += Ke(i, j);
      }
    }
  }
  if (model_.end_a.flex_joint() || model_.end_b.flex_joint()) {  // rotational springs (line_flex_joint.cpp)
    const bool active[2] = {!released_[0], !released_[1]};
    add_flex_joints(model_, y_, active, R_, tangent ? &J_ : nullptr);
  }
  for (int e = 0; e < 2; ++e) react_[e] = R_.segment<3>(node_index_[e]);
  if (attach_) attach_react();
  if (released_[0] || released_[1] || sliding_[0] || sliding_[1]) add_end_conditions(tangent);
  for (int i = 0; i < n_; ++i)
    if (fixed_[static_cast<size_t>(i)]) R_[i] = 0.0;
}

void LineDynamics::factor_and_condense() {
  // Keep the raw rows / columns of the driven unknowns (the condensation needs them).
  for (int c = 0; c < ndof_; ++c) {
    const int d = dof_[c];
    for (int k = 0; k < 2 * kBand + 1; ++k) {
      const int j = d + k - kBand;
      const bool in = J_.in_band(d, j);
      jrow_[c][k] = in ? J_(d, j) : 0.0;
      jcol_[c][k] = in ? J_(j, d) : 0.0;
    }
  }
  if (attach_) attach_capture();
  F_.assign(J_);
  for (int i = 0; i < n_; ++i)
    if (fixed_[static_cast<size_t>(i)]) F_.make_identity(i);
  const int bad = F_.factor();
  if (bad >= 0)
    throw NumericalError("line '" + model_.name + "': singular dynamic tangent (pivot of unknown " +
                         std::to_string(bad) + ") at t = " + std::to_string(t_ + opt_.dt) + " s");
  factored_ = true;
  condensed_ = false;
  factor_age_ = 0;
  ++factorisations_;
}

void LineDynamics::condense() const {
  // X(:, c) = −J_ff⁻¹ J_f,d(c);  S(c', c) = J_d(c'),d(c) + Σ_f J_d(c'),f X(f, c).
  // Columns [c0, c1): those of the driven ends that may move (an anchored end's are left zero; end
  // A's columns come first in dof_).
  const int c0 = anchored_[0] && driven_[0] ? 3 : 0;
  const int c1 = anchored_[1] && driven_[1] ? ndof_ - 3 : ndof_;
  for (int c = 0; c < ndof_; ++c) {
    X_.col(c).setZero();
    if (c < c0 || c >= c1) continue;
    const int d = dof_[c];
    for (int k = 0; k < 2 * kBand + 1; ++k) {
      const int i = d + k - kBand;
      if (i >= 0 && i < n_ && !fixed_[static_cast<size_t>(i)]) X_(i, c) = jcol_[c][k];
    }
  }
  if (c1 > c0) {  // all columns in one sweep of the factors (same bits as one solve per column)
    F_.solve_many(X_.col(c0).data(), c1 - c0, static_cast<size_t>(X_.rows()));
    count_.solves += c1 - c0;
    X_.middleCols(c0, c1 - c0) = -X_.middleCols(c0, c1 - c0);
  }
  S_.setZero();
  for (int r = c0; r < c1; ++r) {
    const int dr = dof_[r];
    for (int c = c0; c < c1; ++c) {
      double s = 0.0;
      for (int k = 0; k < 2 * kBand + 1; ++k) {
        const int j = dr + k - kBand;
        if (j < 0 || j >= n_) continue;
        if (j == dof_[c])
          s += jrow_[r][k];
        else if (!fixed_[static_cast<size_t>(j)])
          s += jrow_[r][k] * X_(j, c);
      }
      S_(r, c) = s;
    }
  }
  if (attach_) attach_condense();
  condensed_ = true;
}

Mat3 LineDynamics::end_stiffness(End i, End j) const {
  const int a = static_cast<int>(i), b = static_cast<int>(j);
  if (!driven_[a] || !driven_[b]) return Mat3::Zero();
  if (!factored_) return Mat3::Zero();
  if (!condensed_) condense();
  const int oa = (a == 1 && driven_[0]) ? 3 : 0, ob = (b == 1 && driven_[0]) ? 3 : 0;
  return S_.block<3, 3>(oa, ob);
}

void LineDynamics::refresh_tangent() {
  update_kinematics();
  assemble(true);
  factor_and_condense();
}

void LineDynamics::trial() {
  ++count_.trials;
  const bool first = fresh_;
  if (fresh_) {
    predict(true);
    update_waves();
    fresh_ = false;
  } else {
    apply_targets(false, false);  // a new target within the same step: from the current iterate
  }
  last_iterations_ = 0;
  double nrm = 0.0;
  bool converged = newton(nrm);
  if (!converged && first) {
    // Fallback: the kinematic predictor y_n + dt v_n + dt²/2 a_n can start outside Newton's basin
    // when the trapezoidal rule carries an undamped step-to-step oscillation of the nodes (a riser
    // top on a stiff stroke stop). Start the step again from the committed shape, moved by the
    // linear response to the targets with the tangent at that shape (one extra factorisation).
    ++count_.restarts;
    y_ = yn_;
    refresh_tangent();
    predict(false);
    converged = newton(nrm);
  }
  total_iterations_ += last_iterations_;
  if (!converged)
    throw NumericalError("line '" + model_.name + "': dynamic Newton did not converge at t = " +
                         std::to_string(t_ + opt_.dt) + " s (scaled residual " + std::to_string(nrm) + " after " +
                         std::to_string(last_iterations_) + " iterations" + (first ? ", also restarted from the committed shape" : "") +
                         "; try a smaller --dt)");
}

bool LineDynamics::newton(double& nrm) {
  bool refactor = !opt_.reuse_tangent || !factored_ || factor_age_ >= opt_.reuse_max_steps;
  double prev = 0.0;
  for (int it = 0;; ++it) {
    update_kinematics();
    // Residual first (options.residual_first): most iterates of a trial already converge (the
    // tangent of the converged iterate is never factorised), so the tangent is assembled only
    // when an update follows — then with the residual again, exactly as without the option.
    const bool probe = refactor && opt_.residual_first && it >= opt_.min_iterations;
    assemble(refactor && !probe);
    nrm = sys_.scaled_norm(R_);
    if (!std::isfinite(nrm)) return false;
    if (nrm < opt_.tolerance && it >= opt_.min_iterations) return true;
    if (it >= opt_.max_iterations) return false;
    if (probe) assemble(true);
    if (!refactor && it > 0 && nrm > opt_.reuse_rate * prev) {
      // The kept tangent no longer contracts fast enough: a fresh one at this iterate.
      assemble(true);
      refactor = true;
    }
    if (refactor) {
      factor_and_condense();
      refactor = !opt_.reuse_tangent;
    }
    dy_ = R_;
    F_.solve(dy_.data());
    ++count_.solves;
    y_ -= dy_;
    prev = nrm;
    ++last_iterations_;
  }
}

void LineDynamics::commit() {
  yp_ = yn_;
  yn_ = y_;
  vn_ = vt_;
  an_ = at_;
  t_ += opt_.dt;
  for (int e = 0; e < 2; ++e) {
    react_n_[e] = react_[e];
    last_x_[e] = target_x_[e];
  }
  fresh_ = true;
  ++factor_age_;
}

void LineDynamics::step(const Vec3& end_b_position, const Vec3* end_b_velocity, const Vec3* end_b_acceleration) {
  if (driven_[1]) {
    if (end_b_velocity && end_b_acceleration)
      set_end_target(End::kB, end_b_position, *end_b_velocity, *end_b_acceleration);
    else
      set_end_target(End::kB, end_b_position);
  }
  trial();
  commit();
}

EndForce LineDynamics::end_a() const { return make_end_force(react_n_[0]); }
EndForce LineDynamics::end_b() const { return make_end_force(react_n_[1]); }

Vec3 LineDynamics::morison_load_at(double s) const {
  double xi = 0.0;
  const int e = model_.locate(s, &xi);
  const double* ye = yn_.data() + 8 * e;
  const double* ve = vn_.data() + 8 * e;
  Vec3 r, a, rd;
  element_interpolate(model_, e, ye, xi, &r, &a, nullptr);
  element_interpolate(model_, e, ve, xi, &rd, nullptr, nullptr);
  Vec3 u = Vec3::Zero(), du = Vec3::Zero();
  if (waves_) waves_->kinematics(r, t_, u, du);
  return morison_load(model_, model_.type_of(e), r, a, rd, u, du);
}

TensionHistory simulate(const LineModel& model, const EndMotion& motion, double t0, double t1,
                        const DynamicOptions& options, int record_every) {
  TensionHistory h;
  h.statics = solve_statics(model);
  LineDynamics dyn(model, h.statics.y, options, t0);
  const Vec3 p0 = model.end_b.position;
  const long steps = std::max(0L, std::lround((t1 - t0) / options.dt));
  const size_t nrec = static_cast<size_t>(steps / std::max(record_every, 1) + 1);
  h.time.reserve(nrec);
  h.top.reserve(nrec);
  h.bottom.reserve(nrec);
  h.top_position.reserve(nrec);
  auto record = [&]() {
    h.time.push_back(dyn.time());
    h.top.push_back(dyn.end_b().tension);
    h.bottom.push_back(dyn.end_a().tension);
    h.top_position.push_back(dyn.y().segment<3>(LineModel::r_index(model.element_count())));
  };
  record();
  Vec3 d, v, a;
  for (long k = 1; k <= steps; ++k) {
    if (motion.kinematics(t0 + static_cast<double>(k) * options.dt, d, v, a))
      dyn.step(p0 + d, &v, &a);
    else
      dyn.step(p0 + d);
    if (k % std::max(record_every, 1) == 0) record();
  }
  h.iterations = dyn.total_iterations();
  return h;
}

}  // namespace coral::lines
