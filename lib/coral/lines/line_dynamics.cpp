#include "coral/lines/line_dynamics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>

#include "coral/core/error.hpp"

namespace coral::lines {

namespace {

/// 5-point Gauss–Legendre rule on [0, 1] (the element's own rule; mass terms are degree 6).
constexpr std::array<double, 5> kGx = {0.04691007703066800, 0.23076534494715845, 0.5, 0.76923465505284155,
                                       0.95308992296933200};
constexpr std::array<double, 5> kGw = {0.11846344252809454, 0.23931433524968324, 0.28444444444444444,
                                       0.23931433524968324, 0.11846344252809454};
constexpr double kBeta = 0.25, kGamma = 0.5;  ///< Newmark average acceleration

EndForce make_end_force(const Vec3& reaction) {
  EndForce f;
  f.force = -reaction;
  f.tension = f.force.norm();
  f.horizontal = std::hypot(f.force.x(), f.force.y());
  f.vertical = f.force.z();
  f.angle_deg = std::atan2(f.vertical, f.horizontal) * kRadToDeg;
  return f;
}

/// C² smoothstep 10x³ − 15x⁴ + 6x⁵ on [0, 1].
double smoothstep(double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  return x * x * x * (10.0 + x * (-15.0 + 6.0 * x));
}

}  // namespace

// ---------------------------------------------------------------- EndMotion

EndMotion EndMotion::harmonic(const Vec3& amplitude, double period, double ramp_s) {
  if (!(period > 0.0)) throw InputError({"--motion", 0, "period"}, "must be > 0 s (got " + std::to_string(period) + ")");
  EndMotion m;
  m.amplitude_ = amplitude;
  m.omega_ = 2.0 * kPi / period;
  m.ramp_ = std::max(ramp_s, 0.0);
  return m;
}

EndMotion EndMotion::series(std::vector<double> t, std::vector<Vec3> d) {
  if (t.size() < 2 || t.size() != d.size())
    throw InputError({"motion series", 0, ""}, "needs at least two (time, displacement) rows");
  for (size_t i = 1; i < t.size(); ++i)
    if (!(t[i] > t[i - 1]))
      throw InputError({"motion series", static_cast<int>(i + 1), "time"}, "times must increase strictly");
  EndMotion m;
  m.times_ = std::move(t);
  m.values_ = std::move(d);
  // Natural cubic spline: h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (Δ_i − Δ_{i-1}), M_0 = M_n = 0.
  const size_t n = m.times_.size();
  m.second_.assign(n, Vec3::Zero());
  std::vector<double> c(n, 0.0);
  std::vector<Vec3> rhs(n, Vec3::Zero());
  for (size_t i = 1; i + 1 < n; ++i) {
    const double h0 = m.times_[i] - m.times_[i - 1], h1 = m.times_[i + 1] - m.times_[i];
    const Vec3 r = 6.0 * ((m.values_[i + 1] - m.values_[i]) / h1 - (m.values_[i] - m.values_[i - 1]) / h0);
    const double diag = 2.0 * (h0 + h1) - h0 * c[i - 1];
    c[i] = h1 / diag;
    rhs[i] = (r - h0 * rhs[i - 1]) / diag;
  }
  for (size_t i = n - 2; i >= 1; --i) {
    m.second_[i] = rhs[i] - c[i] * m.second_[i + 1];
    if (i == 1) break;
  }
  return m;
}

EndMotion EndMotion::read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError({path, 0, ""}, "cannot open the motion file");
  std::vector<double> t;
  std::vector<Vec3> d;
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#' || line[first] == '!') continue;
    std::istringstream is(line);
    double v[4];
    for (double& x : v)
      if (!(is >> x)) throw InputError({path, line_no, ""}, "expected: time x y z (4 numbers or more)");
    if (!t.empty() && !(v[0] > t.back()))
      throw InputError({path, line_no, "time"}, "times must increase strictly");
    t.push_back(v[0]);
    d.emplace_back(v[1], v[2], v[3]);
  }
  if (t.size() < 2) throw InputError({path, line_no, ""}, "needs at least two rows");
  return series(std::move(t), std::move(d));
}

bool EndMotion::kinematics(double t, Vec3& d, Vec3& v, Vec3& a) const {
  d = displacement(t);
  v.setZero();
  a.setZero();
  if (!times_.empty()) {
    if (t < times_.front() || t > times_.back()) return true;  // held: at rest
    const size_t j = std::clamp(static_cast<size_t>(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin()),
                                size_t{1}, times_.size() - 1);
    const double h = times_[j] - times_[j - 1], A = (times_[j] - t) / h, B = 1.0 - A;
    const Vec3 &M0 = second_[j - 1], &M1 = second_[j];
    v = (values_[j] - values_[j - 1]) / h + h * ((3.0 * B * B - 1.0) * M1 - (3.0 * A * A - 1.0) * M0) / 6.0;
    a = A * M0 + B * M1;
    return true;
  }
  const double sn = std::sin(omega_ * t), cs = std::cos(omega_ * t);
  double s = t >= 0.0 ? 1.0 : 0.0, s1 = 0.0, s2 = 0.0;
  if (ramp_ > 0.0) {
    const double x = t / ramp_;
    s = smoothstep(x);
    if (x > 0.0 && x < 1.0) {
      s1 = 30.0 * x * x * (1.0 - x) * (1.0 - x) / ramp_;
      s2 = 60.0 * x * (1.0 - x) * (1.0 - 2.0 * x) / (ramp_ * ramp_);
    }
  }
  v = (s1 * sn + s * omega_ * cs) * amplitude_;
  a = (s2 * sn + 2.0 * s1 * omega_ * cs - s * omega_ * omega_ * sn) * amplitude_;
  return true;
}

Vec3 EndMotion::displacement(double t) const {
  if (times_.empty()) {
    const double ramp = ramp_ > 0.0 ? smoothstep(t / ramp_) : (t >= 0.0 ? 1.0 : 0.0);
    return ramp * std::sin(omega_ * t) * amplitude_;
  }
  if (t <= times_.front()) return values_.front();
  if (t >= times_.back()) return values_.back();
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  const size_t j = static_cast<size_t>(it - times_.begin());
  const double h = times_[j] - times_[j - 1], A = (times_[j] - t) / h, B = 1.0 - A;
  return A * values_[j - 1] + B * values_[j] +
         h * h / 6.0 * ((A * A * A - A) * second_[j - 1] + (B * B * B - B) * second_[j]);
}

// ---------------------------------------------------------------- LineDynamics

namespace {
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
  const int n = model_.unknown_count();
  if (y_static.size() != n) throw ConfigError("LineDynamics: start vector size does not match line '" + model_.name + "'");
  cm_ = 1.0 / (kBeta * opt_.dt * opt_.dt);
  cc_ = kGamma / (kBeta * opt_.dt);
  sys_.set_reference(y_static);
  y_ = y_static;
  v_.setZero(n);
  a_.setZero(n);
  yn_ = y_;
  vn_ = v_;
  an_ = a_;
  vt_ = v_;
  at_ = a_;
  R_.setZero(n);
  dy_.setZero(n);
  Ks_ = sys_.pattern();
  J_ = Ks_;
  kd_.assign(static_cast<size_t>(J_.nonZeros()), 0.0);
  const int ne = model_.element_count();
  slot_ = element_value_slots(J_, ne);
  const auto& con = sys_.constrained();
  keep_.assign(static_cast<size_t>(J_.nonZeros()), 1);
  for (int col = 0; col < J_.outerSize(); ++col)
    for (int p = J_.outerIndexPtr()[col]; p < J_.outerIndexPtr()[col + 1]; ++p)
      if (con[static_cast<size_t>(J_.innerIndexPtr()[p])] || con[static_cast<size_t>(col)]) keep_[static_cast<size_t>(p)] = 0;
  is_lambda_.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) is_lambda_[static_cast<size_t>(i)] = (i % 8) >= 6 ? 1 : 0;
  lu_.analyzePattern(J_);
  assemble(y_, v_, a_);  // reactions of the start state (current drag included)
}

void LineDynamics::update_kinematics(const VecX& y) {
  // Newmark: a = (y − y_n − dt v_n)/(β dt²) − (1/(2β) − 1) a_n,  v = v_n + dt ((1 − γ) a_n + γ a).
  const double dt = opt_.dt;
  at_ = cm_ * (y - yn_ - dt * vn_) - (0.5 / kBeta - 1.0) * an_;
  vt_ = vn_ + dt * ((1.0 - kGamma) * an_ + kGamma * at_);
  if (have_b_kin_) {
    const int nb = LineModel::r_index(model_.element_count());
    for (int k = 0; k < 3; ++k) {
      if (!sys_.constrained()[static_cast<size_t>(nb + k)]) continue;
      vt_[nb + k] = b_vel_[k];
      at_[nb + k] = b_acc_[k];
    }
  }
}

void LineDynamics::assemble(const VecX& y, const VecX& v, const VecX& acc) {
  // Static part (elastic, weight, seabed, attachments; constrained rows already identity).
  sys_.evaluate(y, 1.0, R_, &Ks_);
  std::fill(kd_.begin(), kd_.end(), 0.0);
  dyn_a_.setZero();
  dyn_b_.setZero();
  const double rho = model_.environment.water_density;
  const int ne = model_.element_count();
  const auto& con = sys_.constrained();
  const Mat3 I = Mat3::Identity();
  const bool seabed = model_.seabed.enabled;
  const Vec3 nb = seabed ? model_.seabed.normal() : Vec3::UnitZ();
  Eigen::Matrix<double, 15, 1> Re;
  Eigen::Matrix<double, 15, 15> Ke;
  for (int e = 0; e < ne; ++e) {
    const LineElement& el = model_.elements()[static_cast<size_t>(e)];
    const LineType& t = model_.types[static_cast<size_t>(el.type)];
    const double L = el.length;
    const double* ye = y.data() + 8 * e;
    const double* ve = v.data() + 8 * e;
    const double* ae = acc.data() + 8 * e;
    const double ml = t.mass_per_length + t.internal_fluid_density * t.internal_area();
    const double ba_ea = opt_.axial_damping_ratio * L * std::sqrt(t.ea * ml) / t.ea;  // BA/EA [s]
    const double cn0 = 0.5 * rho * t.cd * t.diameter, ct0 = 0.5 * rho * t.cd_axial * kPi * t.diameter;
    Re.setZero();
    Ke.setZero();
    for (size_t gp = 0; gp < kGx.size(); ++gp) {
      const ElementShape sh = ElementShape::at(kGx[gp], L);
      const double W = kGw[gp] * L;
      Vec3 r = Vec3::Zero(), a = Vec3::Zero(), rd = Vec3::Zero(), rdd = Vec3::Zero(), ad = Vec3::Zero();
      for (int k = 0; k < 4; ++k) {
        const int o = kGroupOffset[k];
        r += sh.c0[k] * Eigen::Map<const Vec3>(ye + o);
        a += sh.c1[k] * Eigen::Map<const Vec3>(ye + o);
        rd += sh.c0[k] * Eigen::Map<const Vec3>(ve + o);
        ad += sh.c1[k] * Eigen::Map<const Vec3>(ve + o);
        rdd += sh.c0[k] * Eigen::Map<const Vec3>(ae + o);
      }
      // Submerged fraction: smooth over one diameter around z = 0 (the static part switches buoyancy
      // at z = 0; the difference is added here so that the total buoyancy is continuous).
      const double xs = std::clamp((r.z() + 0.5 * t.diameter) / t.diameter, 0.0, 1.0);
      const double sub = 1.0 - xs * xs * (3.0 - 2.0 * xs), dsub = -6.0 * xs * (1.0 - xs) / t.diameter;
      const bool wet = sub > 0.0;
      const double l = a.norm();
      const Vec3 tt = a / l;
      const Mat3 ttT = tt * tt.transpose();
      // Mass per unstretched length: structure + contents + added mass of the wet part.
      Mat3 Mg = ml * I;
      if (wet) Mg += sub * rho * t.displaced_area * l * (t.ca * (I - ttT) + t.ca_axial * ttT);
      Vec3 f = Mg * rdd;   // inertia minus external dynamic loads
      Mat3 dq_dv = Mat3::Zero(), dq_da = Mat3::Zero(), dq_dr = Mat3::Zero();
      const double bw = rho * model_.environment.gravity * t.displaced_area;  // buoyancy per length [N/m]
      f.z() -= bw * (sub - (r.z() < 0.0 ? 1.0 : 0.0));
      dq_dr(2, 2) += bw * dsub;
      if (wet && (cn0 > 0.0 || ct0 > 0.0)) {
        Vec3 dUdz = Vec3::Zero();
        const Vec3 U = model_.current.defined() ? model_.current.velocity(r.z(), &dUdz) : Vec3::Zero();
        const Vec3 V = U - rd;
        const Mat3 dt_da = (I - ttT) / l;
        const double vt = V.dot(tt);
        const Vec3 vn = V - vt * tt;
        const double vnn = vn.norm();
        f -= sub * (cn0 * l * vnn * vn + ct0 * l * std::abs(vt) * vt * tt);
        // d(|v|v)/dv = |v| I + v vᵀ/|v|
        const Mat3 dnn = vnn > 0.0 ? Mat3(vnn * I + vn * vn.transpose() / vnn) : Mat3::Zero();
        const Mat3 dq_dV = cn0 * l * dnn * (I - ttT) + ct0 * l * 2.0 * std::abs(vt) * ttT;
        const Mat3 dvn_da = -(vt * I + tt * V.transpose()) * dt_da;
        const Eigen::RowVector3d dvt_da = V.transpose() * dt_da;
        dq_da += sub * cn0 * (vnn * vn * tt.transpose() + l * dnn * dvn_da);
        dq_da += sub * ct0 * (std::abs(vt) * vt * ttT + l * 2.0 * std::abs(vt) * tt * dvt_da + l * std::abs(vt) * vt * dt_da);
        dq_dv -= sub * dq_dV;
        dq_dr += sub * dq_dV * dUdz * Eigen::RowVector3d(0.0, 0.0, 1.0);
        const Vec3 qd = cn0 * l * vnn * vn + ct0 * l * std::abs(vt) * vt * tt;
        dq_dr += dsub * qd * Eigen::RowVector3d(0.0, 0.0, 1.0);
      }
      if (seabed && model_.seabed.damping > 0.0 && model_.seabed.penetration(r) > 0.0) {
        // Normal damping, faded in over the first quarter diameter of penetration (continuous residual).
        const double delta = 0.25 * t.diameter, pen = model_.seabed.penetration(r);
        const double fade = std::min(pen / delta, 1.0), dfade = pen < delta ? 1.0 / delta : 0.0;
        const double cb = model_.seabed.damping;
        f += fade * cb * nb.dot(rd) * nb;
        dq_dv -= fade * cb * nb * nb.transpose();
        dq_dr += dfade * cb * nb.dot(rd) * nb * nb.transpose();  // ∂q/∂r = −cb (v·n) n dfade ∂pen/∂r, ∂pen/∂r = −nᵀ
      }
      if (ba_ea > 0.0) {
        // Strain rate ċ = ∇c · ṙ' (Hookean ∇c = t, Garrett ∇c = r').
        const bool garrett = opt_.stretch == StretchLaw::kGarrett;
        const Vec3 grad = garrett ? a : tt;
        const Mat3 dgrad = garrett ? I : Mat3((I - ttT) / l);
        const double cdot = grad.dot(ad);
        const Eigen::RowVector3d dcdot = cc_ * grad.transpose() + ad.transpose() * dgrad;  // per unit c1[j]
        for (int mm = 0; mm < 3; ++mm) {
          Re[kLambdaOffset[mm]] += W * sh.p[mm] * ba_ea * cdot;
          for (int j = 0; j < 4; ++j)
            Ke.block<1, 3>(kLambdaOffset[mm], kGroupOffset[j]) += W * sh.p[mm] * ba_ea * sh.c1[j] * dcdot;
        }
      }
      for (int i = 0; i < 4; ++i) {
        const int oi = kGroupOffset[i];
        Re.segment<3>(oi) += W * sh.c0[i] * f;
        for (int j = 0; j < 4; ++j) {
          const int oj = kGroupOffset[j];
          Ke.block<3, 3>(oi, oj) +=
              W * sh.c0[i] * (sh.c0[j] * (cm_ * Mg - cc_ * dq_dv - dq_dr) - sh.c1[j] * dq_da);
        }
      }
    }
    // Point masses of attachments in this element (structural mass only).
    for (const Attachment& at : model_.attachments) {
      if (at.mass <= 0.0 || at.s < el.s0 || at.s > el.s0 + L) continue;
      double xi = 0.0;
      if (model_.locate(at.s, &xi) != e) continue;
      const ElementShape sh = ElementShape::at(xi, L);
      Vec3 rdd = Vec3::Zero();
      for (int k = 0; k < 4; ++k) rdd += sh.c0[k] * Eigen::Map<const Vec3>(ae + kGroupOffset[k]);
      for (int i = 0; i < 4; ++i) {
        Re.segment<3>(kGroupOffset[i]) += sh.c0[i] * at.mass * rdd;
        for (int j = 0; j < 4; ++j) Ke.block<3, 3>(kGroupOffset[i], kGroupOffset[j]) += cm_ * at.mass * sh.c0[i] * sh.c0[j] * I;
      }
    }
    if (e == 0) dyn_a_ = Re.segment<3>(0);
    if (e == ne - 1) dyn_b_ = Re.segment<3>(8);
    for (int i = 0; i < 15; ++i)
      if (!con[static_cast<size_t>(8 * e + i)]) R_[8 * e + i] += Re[i];
    const int* s = slot_.data() + static_cast<size_t>(e) * 225;
    for (int i = 0; i < 15; ++i)
      for (int j = 0; j < 15; ++j) kd_[static_cast<size_t>(s[i * 15 + j])] += Ke(i, j);
  }
  react_a_ = sys_.reaction_a() + dyn_a_;
  react_b_ = sys_.reaction_b() + dyn_b_;
  const double* ks = Ks_.valuePtr();
  double* jv = J_.valuePtr();
  for (size_t p = 0; p < kd_.size(); ++p) jv[p] = ks[p] + (keep_[p] ? kd_[p] : 0.0);
}

void LineDynamics::step(const Vec3& end_b_position, const Vec3* end_b_velocity, const Vec3* end_b_acceleration) {
  const double dt = opt_.dt;
  have_b_kin_ = end_b_velocity && end_b_acceleration;
  if (have_b_kin_) {
    b_vel_ = *end_b_velocity;
    b_acc_ = *end_b_acceleration;
  }
  yn_ = y_;
  vn_ = v_;
  an_ = a_;
  // Predictor: constant acceleration for r, r'; λ held.
  for (Eigen::Index i = 0; i < y_.size(); ++i)
    if (!is_lambda_[static_cast<size_t>(i)]) y_[i] += dt * vn_[i] + 0.5 * dt * dt * an_[i];
  const int nb = LineModel::r_index(model_.element_count());
  const auto& con = sys_.constrained();
  // Fixed end A keeps its position; end B goes to the prescribed position (when constrained).
  for (int k = 0; k < 3; ++k) {
    if (con[static_cast<size_t>(LineModel::r_index(0) + k)]) y_[k] = yn_[k];
    if (con[static_cast<size_t>(LineModel::a_index(0) + k)]) y_[LineModel::a_index(0) + k] = yn_[LineModel::a_index(0) + k];
    if (con[static_cast<size_t>(nb + k)]) y_[nb + k] = end_b_position[k];
    if (con[static_cast<size_t>(LineModel::a_index(model_.element_count()) + k)])
      y_[LineModel::a_index(model_.element_count()) + k] = yn_[LineModel::a_index(model_.element_count()) + k];
  }
  t_ += dt;
  last_iterations_ = 0;
  double nrm = 0.0;
  for (int it = 0;; ++it) {
    update_kinematics(y_);
    assemble(y_, vt_, at_);
    nrm = sys_.scaled_norm(R_);
    if (!std::isfinite(nrm)) break;
    if (nrm < opt_.tolerance && it >= opt_.min_iterations) break;
    if (it >= opt_.max_iterations) break;
    lu_.factorize(J_);
    if (lu_.info() != Eigen::Success)
      throw NumericalError("line '" + model_.name + "': singular dynamic tangent at t = " + std::to_string(t_) + " s");
    dy_ = lu_.solve(R_);
    y_ -= dy_;
    ++last_iterations_;
  }
  total_iterations_ += last_iterations_;
  if (!(nrm < opt_.tolerance))
    throw NumericalError("line '" + model_.name + "': dynamic Newton did not converge at t = " + std::to_string(t_) +
                         " s (scaled residual " + std::to_string(nrm) + " after " + std::to_string(last_iterations_) +
                         " iterations; try a smaller --dt)");
  v_ = vt_;
  a_ = at_;
}

EndForce LineDynamics::end_a() const { return make_end_force(react_a_); }
EndForce LineDynamics::end_b() const { return make_end_force(react_b_); }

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
