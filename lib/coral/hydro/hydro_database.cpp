#include "coral/hydro/hydro_database.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "coral/core/error.hpp"
#include "coral/core/interpolation.hpp"
#include "coral/core/log.hpp"
#include "coral/core/text.hpp"

namespace coral::hydro {

std::string to_string(DriftMethod m) {
  switch (m) {
    case DriftMethod::kControlSurface: return "control_surface";
    case DriftMethod::kMomentum: return "momentum";
    case DriftMethod::kPressure: return "pressure";
  }
  return "?";
}

DriftMethod parse_drift_method(std::string_view t) {
  if (t == "control_surface" || t == "7") return DriftMethod::kControlSurface;
  if (t == "momentum" || t == "8") return DriftMethod::kMomentum;
  if (t == "pressure" || t == "9") return DriftMethod::kPressure;
  throw std::invalid_argument("'" + std::string(t) + "' is not a drift method (control_surface | momentum | pressure)");
}

std::string wamit_extension(DriftMethod m) {
  return m == DriftMethod::kControlSurface ? "7" : m == DriftMethod::kMomentum ? "8" : "9";
}

// ---------------------------------------------------------------- headings

HeadingBracket bracket_heading(const std::vector<double>& g, double heading) {
  if (g.empty()) throw ConfigError("no headings in the database");
  constexpr double tol = 1e-9 * 360.0;
  const double lo = g.front(), hi = g.back();
  // reduce onto [lo, lo + 360)
  double h = lo + std::fmod(heading - lo, 360.0);
  if (h < lo) h += 360.0;
  if (h >= lo + 360.0 - tol) h -= 360.0;  // numerically equal to lo
  auto exact = [&](size_t i) { return HeadingBracket{i, i, 0.0}; };
  if (std::abs(h - lo) <= tol) return exact(0);
  if (h <= hi + tol) {
    auto it = std::upper_bound(g.begin(), g.end(), h);
    size_t i1 = std::min<size_t>(static_cast<size_t>(it - g.begin()), g.size() - 1);
    size_t i0 = i1 == 0 ? 0 : i1 - 1;
    if (std::abs(h - g[i0]) <= tol) return exact(i0);
    if (std::abs(h - g[i1]) <= tol) return exact(i1);
    return {i0, i1, (h - g[i0]) / (g[i1] - g[i0])};
  }
  // in the gap between hi and lo + 360
  double max_step = 0.0;
  for (size_t i = 1; i < g.size(); ++i) max_step = std::max(max_step, g[i] - g[i - 1]);
  const double gap = lo + 360.0 - hi;
  if (std::abs(h - (lo + 360.0)) <= tol) return exact(0);
  if (g.size() > 1 && gap <= max_step * (1.0 + 1e-9) + tol)
    return {g.size() - 1, 0, (h - hi) / gap};
  throw ConfigError("heading " + format_number(heading) + " deg is outside the database headings " + format_number(lo) +
                    ".." + format_number(hi) + " deg, which do not cover the full circle (no symmetry is assumed)");
}

namespace {

/// Bracket in omega with clamping and a once-per-quantity warning.
Bracket omega_bracket(const std::vector<double>& grid, double omega, std::atomic<bool>& done, const char* what,
                      const std::string& source) {
  if (grid.empty()) throw ConfigError(std::string(what) + ": no frequencies in the database");
  Bracket b = bracket(grid, omega);
  if (b.outside && !done.exchange(true))
    log::warning((source.empty() ? std::string("hydro database") : source) + ": " + what + " requested at omega = " + format_number(omega) + " rad/s outside the data " +
                 format_number(grid.front()) + ".." + format_number(grid.back()) +
                 " rad/s; using the end value (warned once)");
  return b;
}

template <class V>
V lerp(const V& a, const V& b, double w) {
  if (w == 0.0) return a;
  if (w == 1.0) return b;
  return (1.0 - w) * a + w * b;
}

CVecX interp_table(const std::vector<double>& omega, const std::vector<double>& heads,
                   const std::vector<std::vector<CVecX>>& v, double w, double heading, std::atomic<bool>& done,
                   const char* what, const std::string& source = "hydro database") {
  const Bracket bw = omega_bracket(omega, w, done, what, source);
  const HeadingBracket bh = bracket_heading(heads, heading);
  auto at_h = [&](size_t ih) {
    return lerp<CVecX>(v[ih][bw.i0], v[ih][bw.i1], bw.w);
  };
  if (bh.i0 == bh.i1) return at_h(bh.i0);
  return lerp<CVecX>(at_h(bh.i0), at_h(bh.i1), bh.w);
}

std::atomic<bool> g_warn_table{false}, g_warn_drift{false};

}  // namespace

CVecX HeadingTable::at(double w, double heading) const {
  return interp_table(omega, headings_deg, values, w, heading, g_warn_table, "excitation/RAO");
}

CVecX MeanDrift::at(double w, double heading) const {
  std::vector<double> heads;
  std::vector<std::vector<CVecX>> v;
  for (size_t k = 0; k < headings_deg.size(); ++k)
    if (headings_deg[k][0] == headings_deg[k][1]) {
      heads.push_back(headings_deg[k][0]);
      v.push_back(force[k]);
    }
  if (heads.empty()) throw ConfigError("mean drift (" + to_string(method) + "): no unidirectional heading pairs");
  return interp_table(omega, heads, v, w, heading, g_warn_drift, "mean drift");
}

size_t Qtf::heading_index(double b1, double b2) const {
  for (size_t k = 0; k < headings_deg.size(); ++k)
    if (std::abs(headings_deg[k][0] - b1) <= 1e-9 && std::abs(headings_deg[k][1] - b2) <= 1e-9) return k;
  throw ConfigError("QTF (" + io::to_string(kind) + "): no heading pair " + format_number(b1) + "/" +
                    format_number(b2) + " deg");
}

// ---------------------------------------------------------------- database

MatX HydroDatabase::interp_matrix(const std::vector<MatX>& t, double w, const Once& once, const char* what) const {
  const Bracket b = omega_bracket(omega_, w, once.done, what, source_);
  return lerp<MatX>(t[b.i0], t[b.i1], b.w);
}

MatX HydroDatabase::added_mass(double w) const { return interp_matrix(a_, w, warn_a_, "added mass"); }
MatX HydroDatabase::damping(double w) const { return interp_matrix(b_, w, warn_b_, "damping"); }

namespace {
template <class T>
const T& need(const std::optional<T>& v, const char* what, const std::string& src) {
  if (!v) throw ConfigError(src + ": the hydrodynamic database has no " + what);
  return *v;
}
}  // namespace

const MatX& HydroDatabase::a_infinite() const { return need(a_inf_, "infinite-frequency added mass", source_); }
const MatX& HydroDatabase::a_zero() const { return need(a_zero_, "zero-frequency added mass", source_); }
const MatX& HydroDatabase::hydrostatics() const { return need(c_, "hydrostatic matrix", source_); }
const MatX& HydroDatabase::mass() const { return need(mass_, "mass matrix (.mmx)", source_); }
const HeadingTable& HydroDatabase::excitation_table() const { return need(excitation_, "excitation", source_); }
const HeadingTable& HydroDatabase::haskind_table() const { return need(haskind_, "Haskind excitation (.2)", source_); }
const HeadingTable& HydroDatabase::rao_table() const { return need(rao_, "RAO (.4)", source_); }
const MeanDrift& HydroDatabase::mean_drift(DriftMethod m) const {
  return need(drift_[static_cast<size_t>(m)], "mean drift by this method", source_);
}
const Qtf& HydroDatabase::qtf(QtfKind k) const { return need(qtf_[static_cast<size_t>(k)], "QTF of this kind", source_); }

const std::vector<double>& HydroDatabase::headings_deg() const {
  static const std::vector<double> none;
  return excitation_ ? excitation_->headings_deg : none;
}
const std::vector<double>& HydroDatabase::excitation_omega() const {
  static const std::vector<double> none;
  return excitation_ ? excitation_->omega : none;
}
CVecX HydroDatabase::excitation(double w, double heading) const {
  const HeadingTable& t = excitation_table();
  return interp_table(t.omega, t.headings_deg, t.values, w, heading, warn_x_.done, "excitation", source_);
}
CVecX HydroDatabase::rao(double w, double heading) const {
  const HeadingTable& t = rao_table();
  return interp_table(t.omega, t.headings_deg, t.values, w, heading, warn_r_.done, "RAO", source_);
}

void HydroDatabase::set_ndof(size_t n, const char* what) {
  if (n == 0 || n % 6 != 0)
    throw std::invalid_argument(std::string(what) + ": size " + std::to_string(n) + " is not 6N");
  if (ndof_ != 0 && n != ndof_)
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(n) + " DOFs, the database has " +
                                std::to_string(ndof_));
  ndof_ = n;
}

namespace {
void check_grid(const std::vector<double>& w, const char* what) {
  for (size_t k = 0; k < w.size(); ++k)
    if (!std::isfinite(w[k]) || w[k] <= 0 || (k > 0 && !(w[k] > w[k - 1])))
      throw std::invalid_argument(std::string(what) + ": omega must be positive, finite and strictly ascending");
}
void check_square(const MatX& m, size_t n, const char* what) {
  if (static_cast<size_t>(m.rows()) != n || static_cast<size_t>(m.cols()) != n)
    throw std::invalid_argument(std::string(what) + ": matrix is not " + std::to_string(n) + "x" + std::to_string(n));
}
}  // namespace

void HydroDatabase::set_radiation(std::vector<double> w, std::vector<MatX> a, std::vector<MatX> b) {
  if (w.empty() || a.size() != w.size() || b.size() != w.size())
    throw std::invalid_argument("set_radiation: omega, A and B sizes differ (or empty)");
  check_grid(w, "set_radiation");
  set_ndof(static_cast<size_t>(a[0].rows()), "set_radiation");
  for (size_t k = 0; k < w.size(); ++k) {
    check_square(a[k], ndof_, "set_radiation A");
    check_square(b[k], ndof_, "set_radiation B");
  }
  omega_ = std::move(w);
  a_ = std::move(a);
  b_ = std::move(b);
  if (rad_present_.rows() != static_cast<Eigen::Index>(ndof_)) rad_present_ = io::MaskX::Constant(ndof_, ndof_, true);
}

void HydroDatabase::set_a_zero(MatX a) {
  set_ndof(static_cast<size_t>(a.rows()), "set_a_zero");
  check_square(a, ndof_, "set_a_zero");
  a_zero_ = std::move(a);
}
void HydroDatabase::set_a_infinite(MatX a) {
  set_ndof(static_cast<size_t>(a.rows()), "set_a_infinite");
  check_square(a, ndof_, "set_a_infinite");
  a_inf_ = std::move(a);
}
void HydroDatabase::set_hydrostatics(MatX c) {
  set_ndof(static_cast<size_t>(c.rows()), "set_hydrostatics");
  check_square(c, ndof_, "set_hydrostatics");
  c_ = std::move(c);
  if (c_present_.rows() != static_cast<Eigen::Index>(ndof_)) c_present_ = io::MaskX::Constant(ndof_, ndof_, true);
}
void HydroDatabase::set_mass(MatX m) {
  set_ndof(static_cast<size_t>(m.rows()), "set_mass");
  check_square(m, ndof_, "set_mass");
  mass_ = std::move(m);
}

void HydroDatabase::check_table(const HeadingTable& t, const char* what) {
  check_grid(t.omega, what);
  if (t.omega.empty() || t.headings_deg.empty() || t.values.size() != t.headings_deg.size())
    throw std::invalid_argument(std::string(what) + ": empty grid or heading count mismatch");
  for (size_t k = 1; k < t.headings_deg.size(); ++k)
    if (!(t.headings_deg[k] > t.headings_deg[k - 1]))
      throw std::invalid_argument(std::string(what) + ": headings must be strictly ascending");
  set_ndof(static_cast<size_t>(t.present.size()), what);
  for (const auto& hv : t.values) {
    if (hv.size() != t.omega.size()) throw std::invalid_argument(std::string(what) + ": omega count mismatch");
    for (const auto& v : hv)
      if (static_cast<size_t>(v.size()) != ndof_) throw std::invalid_argument(std::string(what) + ": vector size");
  }
}
void HydroDatabase::set_excitation(HeadingTable x) {
  check_table(x, "set_excitation");
  excitation_ = std::move(x);
}
void HydroDatabase::set_haskind(HeadingTable x) {
  check_table(x, "set_haskind");
  haskind_ = std::move(x);
}
void HydroDatabase::set_rao(HeadingTable x) {
  check_table(x, "set_rao");
  rao_ = std::move(x);
}
void HydroDatabase::set_mean_drift(MeanDrift d) {
  check_grid(d.omega, "set_mean_drift");
  set_ndof(static_cast<size_t>(d.present.size()), "set_mean_drift");
  if (d.force.size() != d.headings_deg.size()) throw std::invalid_argument("set_mean_drift: heading count mismatch");
  drift_[static_cast<size_t>(d.method)] = std::move(d);
}
void HydroDatabase::set_qtf(Qtf q) {
  check_grid(q.omega, "set_qtf");
  set_ndof(static_cast<size_t>(q.present.size()), "set_qtf");
  if (q.q.size() != q.headings_deg.size() || q.given.size() != q.headings_deg.size())
    throw std::invalid_argument("set_qtf: heading count mismatch");
  qtf_[static_cast<size_t>(q.kind)] = std::move(q);
}

// ---------------------------------------------------------------- bodies

MatX body_block(const MatX& m, size_t bi, size_t bj) {
  if (static_cast<size_t>(m.rows()) < 6 * (bi + 1) || static_cast<size_t>(m.cols()) < 6 * (bj + 1))
    throw std::out_of_range("body_block: body index beyond the matrix");
  return m.block(static_cast<Eigen::Index>(6 * bi), static_cast<Eigen::Index>(6 * bj), 6, 6);
}

HydroDatabase extract_body(const HydroDatabase& db, size_t body) {
  if (body >= db.nbody())
    throw ConfigError(db.source() + ": body " + std::to_string(body + 1) + " requested, the database has " +
                      std::to_string(db.nbody()));
  HydroDatabase out;
  out.source_ = db.source_ + " [body " + std::to_string(body + 1) + "]";
  out.files_ = db.files_;
  out.ndof_ = 6;
  const auto o = static_cast<Eigen::Index>(6 * body);
  auto blk = [&](const MatX& m) { return body_block(m, body, body); };
  out.omega_ = db.omega_;
  for (const auto& a : db.a_) out.a_.push_back(blk(a));
  for (const auto& b : db.b_) out.b_.push_back(blk(b));
  if (db.rad_present_.size()) out.rad_present_ = db.rad_present_.block(o, o, 6, 6);
  if (db.a_zero_) out.a_zero_ = blk(*db.a_zero_);
  if (db.a_inf_) out.a_inf_ = blk(*db.a_inf_);
  if (db.c_) out.c_ = blk(*db.c_);
  if (db.c_present_.size()) out.c_present_ = db.c_present_.block(o, o, 6, 6);
  if (db.mass_) out.mass_ = blk(*db.mass_);
  if (db.mmx_) {
    io::WamitMmx m = *db.mmx_;
    m.nbody = 1;
    m.bodies = {db.mmx_->bodies.at(body)};
    out.mmx_ = m;
  }
  auto rows = [&](const std::optional<HeadingTable>& t, std::optional<HeadingTable>& dst) {
    if (!t) return;
    HeadingTable r = *t;
    for (auto& hv : r.values)
      for (auto& v : hv) v = CVecX(v.segment(o, 6));
    r.present = io::MaskVecX(t->present.segment(o, 6));
    dst = std::move(r);
  };
  rows(db.excitation_, out.excitation_);
  rows(db.haskind_, out.haskind_);
  rows(db.rao_, out.rao_);
  for (size_t m = 0; m < 3; ++m) {
    if (!db.drift_[m]) continue;
    MeanDrift d = *db.drift_[m];
    for (auto* tab : {&d.force, &d.alt})
      for (auto& hv : *tab)
        for (auto& v : hv)
          if (v.size() >= o + 6) v = CVecX(v.segment(o, 6));
    d.present = io::MaskVecX(d.present.segment(o, 6));
    if (d.present_alt.size() == static_cast<Eigen::Index>(db.ndof_))
      d.present_alt = io::MaskVecX(d.present_alt.segment(o, 6));
    out.drift_[m] = std::move(d);
  }
  for (size_t k = 0; k < 2; ++k) {
    if (!db.qtf_[k]) continue;
    Qtf q = *db.qtf_[k];
    for (auto& hv : q.q) hv = std::vector<CMatX>(hv.begin() + o, hv.begin() + o + 6);
    q.present = io::MaskVecX(q.present.segment(o, 6));
    out.qtf_[k] = std::move(q);
  }
  return out;
}

}  // namespace coral::hydro
