/// HydroDatabase <-> WAMIT numeric files (dimensionalisation: wamit_scaling.hpp).
#include <cmath>
#include <filesystem>

#include "coral/core/error.hpp"
#include "coral/core/log.hpp"
#include "coral/core/text.hpp"
#include "coral/hydro/hydro_database.hpp"
#include "coral/io/wamit_excitation.hpp"
#include "coral/io/wamit_mmx.hpp"
#include "coral/io/wamit_qtf.hpp"
#include "coral/io/wamit_radiation.hpp"

namespace coral::hydro {
namespace {

bool exists(const std::string& p) { return std::filesystem::is_regular_file(p); }

MatX scaled(const MatX& m, const WamitScaling& s, double (*f)(const WamitScaling&, size_t, size_t), bool inverse) {
  MatX out = m;
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      const double k = f(s, static_cast<size_t>(i), static_cast<size_t>(j));
      out(i, j) = inverse ? m(i, j) / k : m(i, j) * k;
    }
  return out;
}

MatX scaled_damping(const MatX& m, const WamitScaling& s, double omega, bool inverse) {
  MatX out = m;
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      const double k = damping_factor(s, static_cast<size_t>(i), static_cast<size_t>(j), omega);
      out(i, j) = inverse ? m(i, j) / k : m(i, j) * k;
    }
  return out;
}

CVecX scaled_vec(const CVecX& v, const WamitScaling& s, double (*f)(const WamitScaling&, size_t), bool inverse) {
  CVecX out = v;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    const double k = f(s, static_cast<size_t>(i));
    out(i) = inverse ? v(i) / k : v(i) * k;
  }
  return out;
}

void scale_table(std::vector<std::vector<CVecX>>& t, const WamitScaling& s, double (*f)(const WamitScaling&, size_t),
                 bool inverse) {
  for (auto& hv : t)
    for (auto& v : hv) v = scaled_vec(v, s, f, inverse);
}

HeadingTable to_table(io::WamitExcitation&& x, const WamitScaling& s, double (*f)(const WamitScaling&, size_t)) {
  HeadingTable t;
  t.omega = std::move(x.omega);
  t.headings_deg = std::move(x.headings_deg);
  t.values = std::move(x.x);
  t.present = x.present;
  scale_table(t.values, s, f, false);
  return t;
}

io::WamitExcitation from_table(const HeadingTable& t, const WamitOptions& o,
                               double (*f)(const WamitScaling&, size_t)) {
  io::WamitExcitation x;
  x.first_column = o.first_column;
  x.ndof = static_cast<size_t>(t.present.size());
  x.omega = t.omega;
  for (double w : t.omega) x.column.push_back(io::first_column_value(w, o.first_column));
  x.headings_deg = t.headings_deg;
  x.x = t.values;
  scale_table(x.x, o.scaling(), f, true);
  x.present = t.present;
  return x;
}

void check_mmx_consistency(const io::WamitMmx& m, const WamitOptions& o) {
  if (std::abs(m.gravity - o.g) > 1e-4 * o.g)
    log::warning(m.file + ": WAMIT gravity " + format_number(m.gravity) + " m/s^2 differs from g = " +
                 format_number(o.g) + " m/s^2 used to dimensionalise");
  if (std::abs(m.length_scale - o.ulen) > 1e-4 * o.ulen)
    log::warning(m.file + ": WAMIT length scale " + format_number(m.length_scale) + " m differs from ulen = " +
                 format_number(o.ulen) + " m used to dimensionalise");
}

}  // namespace

HydroDatabase HydroDatabase::read_wamit(const std::string& prefix, const WamitOptions& o) {
  if (!(o.rho > 0) || !(o.g > 0) || !(o.ulen > 0))
    throw ConfigError("read_wamit: rho, g and ulen must be > 0 (got " + format_number(o.rho) + ", " +
                      format_number(o.g) + ", " + format_number(o.ulen) + ")");
  const WamitScaling s = o.scaling();
  HydroDatabase db;
  db.source_ = prefix;
  io::WamitReadOptions ro;
  ro.first_column = o.first_column;
  ro.nbody = o.nbody;
  auto path = [&](const char* ext) { return prefix + "." + ext; };
  auto note = [&](const std::string& p) {
    db.files_.push_back(p);
    if (ro.nbody == 0) ro.nbody = db.ndof_ / 6;  // later files must fit the first one's 6N
  };
  auto set_n = [&](size_t n, const std::string& file) {
    if (db.ndof_ != 0 && n != db.ndof_)
      throw InputError({file, 0, ""}, std::to_string(n) + " DOFs, but earlier files have " + std::to_string(db.ndof_));
    db.ndof_ = n;
  };

  if (exists(path("mmx"))) {
    io::WamitMmx m = io::read_wamit_mmx(path("mmx"));
    check_mmx_consistency(m, o);
    if (o.nbody != 0 && o.nbody != m.nbody)
      throw InputError({m.file, 0, "NBODY"}, "NBODY = " + std::to_string(m.nbody) + " but " +
                                                 std::to_string(o.nbody) + " bodies were requested");
    set_n(6 * m.nbody, m.file);
    bool all_mass = true;
    MatX mass = MatX::Zero(db.ndof_, db.ndof_);
    for (size_t b = 0; b < m.nbody; ++b) {
      const Mat6* mb = m.mass_over_rho(b);
      if (!mb) {
        all_mass = false;
        continue;
      }
      mass.block(static_cast<Eigen::Index>(6 * b), static_cast<Eigen::Index>(6 * b), 6, 6) = *mb;
    }
    if (all_mass) db.mass_ = scaled(mass, s, added_mass_factor, false);
    db.mmx_ = std::move(m);
    note(path("mmx"));
  }
  if (exists(path("1"))) {
    io::WamitRadiation r = io::read_wamit_1(path("1"), ro);
    set_n(r.ndof, r.file);
    db.omega_ = r.omega;
    for (size_t k = 0; k < r.omega.size(); ++k) {
      db.a_.push_back(scaled(r.a[k], s, added_mass_factor, false));
      db.b_.push_back(scaled_damping(r.b[k], s, r.omega[k], false));
    }
    if (r.a_zero) db.a_zero_ = scaled(*r.a_zero, s, added_mass_factor, false);
    if (r.a_infinite) db.a_inf_ = scaled(*r.a_infinite, s, added_mass_factor, false);
    db.rad_present_ = r.present;
    note(r.file);
  }
  if (exists(path("hst"))) {
    io::WamitHydrostatics h = io::read_wamit_hst(path("hst"), ro);
    set_n(h.ndof, h.file);
    db.c_ = scaled(h.c, s, hydrostatic_factor, false);
    db.c_present_ = h.present;
    note(h.file);
  }
  for (const char* ext : {"3", "2", "4"}) {
    if (!exists(path(ext))) continue;
    io::WamitExcitation x = io::read_wamit_excitation(path(ext), ro);
    set_n(x.ndof, x.file);
    const std::string file = x.file;
    const std::string e = ext;
    if (e == "4") db.rao_ = to_table(std::move(x), s, rao_factor);
    else if (e == "3") db.excitation_ = to_table(std::move(x), s, excitation_factor);
    else if (db.excitation_) db.haskind_ = to_table(std::move(x), s, excitation_factor);
    else db.excitation_ = to_table(std::move(x), s, excitation_factor);
    note(file);
  }
  for (DriftMethod m : {DriftMethod::kControlSurface, DriftMethod::kMomentum, DriftMethod::kPressure}) {
    const std::string p = prefix + "." + wamit_extension(m);
    if (!exists(p)) continue;
    io::WamitMeanDrift r = io::read_wamit_drift(p, ro);
    set_n(r.ndof, r.file);
    MeanDrift d;
    d.method = m;
    d.omega = r.omega;
    d.headings_deg = r.headings_deg;
    d.force = std::move(r.f);
    d.alt = std::move(r.alt);
    scale_table(d.force, s, second_order_factor, false);
    scale_table(d.alt, s, second_order_factor, false);
    d.present = r.present;
    d.present_alt = r.present_alt;
    db.drift_[static_cast<size_t>(m)] = std::move(d);
    note(p);
  }
  for (QtfKind k : {QtfKind::kDifference, QtfKind::kSum}) {
    const std::string p = path(k == QtfKind::kDifference ? "12d" : "12s");
    if (!exists(p)) continue;
    io::WamitQtf r = io::read_wamit_qtf(p, k, ro);
    set_n(r.ndof, r.file);
    Qtf q;
    q.kind = k;
    q.omega = r.omega;
    q.headings_deg = r.headings_deg;
    q.q = std::move(r.q);
    for (auto& hv : q.q)
      for (size_t i = 0; i < hv.size(); ++i) hv[i] *= second_order_factor(s, i);
    q.given = std::move(r.given);
    q.present = r.present;
    db.qtf_[static_cast<size_t>(k)] = std::move(q);
    note(p);
  }
  if (db.files_.empty())
    throw InputError({prefix, 0, ""},
                     "no WAMIT file found (looked for " + prefix + ".1/.2/.3/.4/.hst/.7/.8/.9/.12d/.12s/.mmx)");
  return db;
}

void HydroDatabase::write_wamit(const std::string& prefix, const WamitOptions& o,
                                const io::WamitWriteOptions& w) const {
  const WamitScaling s = o.scaling();
  auto path = [&](const char* ext) { return prefix + "." + ext; };
  if (has_radiation() || a_zero_ || a_inf_) {
    io::WamitRadiation r;
    r.first_column = o.first_column;
    r.ndof = ndof_;
    r.omega = omega_;
    for (size_t k = 0; k < omega_.size(); ++k) {
      r.column.push_back(io::first_column_value(omega_[k], o.first_column));
      r.a.push_back(scaled(a_[k], s, added_mass_factor, true));
      r.b.push_back(scaled_damping(b_[k], s, omega_[k], true));
    }
    if (a_zero_) r.a_zero = scaled(*a_zero_, s, added_mass_factor, true);
    if (a_inf_) r.a_infinite = scaled(*a_inf_, s, added_mass_factor, true);
    r.present = rad_present_.size() ? rad_present_ : io::MaskX::Constant(ndof_, ndof_, true);
    io::write_wamit_1(path("1"), r, w);
  }
  if (c_) {
    io::WamitHydrostatics h;
    h.ndof = ndof_;
    h.c = scaled(*c_, s, hydrostatic_factor, true);
    h.present = c_present_.size() ? c_present_ : io::MaskX::Constant(ndof_, ndof_, true);
    io::write_wamit_hst(path("hst"), h, w);
  }
  if (excitation_) io::write_wamit_excitation(path("3"), from_table(*excitation_, o, excitation_factor), w);
  if (haskind_) io::write_wamit_excitation(path("2"), from_table(*haskind_, o, excitation_factor), w);
  if (rao_) io::write_wamit_excitation(path("4"), from_table(*rao_, o, rao_factor), w);
  for (const auto& d : drift_) {
    if (!d) continue;
    io::WamitMeanDrift r;
    r.first_column = o.first_column;
    r.ndof = ndof_;
    r.omega = d->omega;
    for (double x : d->omega) r.column.push_back(io::first_column_value(x, o.first_column));
    r.headings_deg = d->headings_deg;
    r.f = d->force;
    r.alt = d->alt;
    scale_table(r.f, s, second_order_factor, true);
    scale_table(r.alt, s, second_order_factor, true);
    r.present = d->present;
    r.present_alt = d->present_alt;
    io::write_wamit_drift(prefix + "." + wamit_extension(d->method), r, w);
  }
  for (const auto& q : qtf_) {
    if (!q) continue;
    io::WamitQtf r;
    r.kind = q->kind;
    r.first_column = o.first_column;
    r.ndof = ndof_;
    r.omega = q->omega;
    for (double x : q->omega) r.column.push_back(io::first_column_value(x, o.first_column));
    r.headings_deg = q->headings_deg;
    r.q = q->q;
    for (auto& hv : r.q)
      for (size_t i = 0; i < hv.size(); ++i) hv[i] /= second_order_factor(s, i);
    r.given = q->given;
    r.present = q->present;
    io::write_wamit_qtf(path(q->kind == QtfKind::kDifference ? "12d" : "12s"), r, w);
  }
  if (mass_ || mmx_) {
    io::WamitMmx m = mmx_ ? *mmx_ : io::WamitMmx{};
    m.gravity = o.g;
    m.length_scale = o.ulen;
    m.nbody = nbody();
    m.bodies.resize(nbody());
    if (mass_) {
      const MatX nd = scaled(*mass_, s, added_mass_factor, true);
      for (size_t b = 0; b < nbody(); ++b) m.bodies[b].matrices["MASS(I,J)/RHO"] = Mat6(body_block(nd, b, b));
    }
    io::write_wamit_mmx(path("mmx"), m, w);
  }
}

}  // namespace coral::hydro
