#include "irf_run.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "common/frequency_model.hpp"
#include "coral/core/error.hpp"
#include "coral/core/log.hpp"
#include "coral/core/text.hpp"
#include "coral/hydro/hydro_diagnostics.hpp"
#include "coral/io/csv.hpp"
#include "coral/io/json.hpp"

namespace coral::app {

namespace {

std::string pair_name(const IrfGroup& g, size_t i, size_t j) { return "K_" + g.dof_labels[i] + "_" + g.dof_labels[j]; }

/// Unit of K_ij, A_ij: translation rows/columns [m], rotations [rad].
std::string unit_of(size_t i, size_t j, bool kernel) {
  const bool ri = is_rotation(static_cast<int>(i)), rj = is_rotation(static_cast<int>(j));
  const std::string force = ri ? "N m" : "N";
  if (kernel) return force + "/(" + (rj ? "rad/s" : "m/s") + ")/s";
  return force + "/(" + (rj ? "rad/s^2" : "m/s^2") + ")";
}

/// The check band: 0.7 times the lowest irregular-frequency spike of a diagonal A or B (0 = all).
double auto_check_band(const hydro::HydroDatabase& db) {
  double lowest = 0;
  for (const auto& s : hydro::irregular_frequency_spikes(db))
    if (lowest == 0 || s.omega < lowest) lowest = s.omega;
  return lowest > 0 ? 0.7 * lowest : 0.0;  // the spike disturbs its neighbourhood well before its peak
}

void fit_state_space(IrfGroup& g, const IrfRunOptions& opt) {
  const auto& db = *g.db;
  const auto& r = g.result;
  g.a_inf_fit = db.has_a_infinite() ? db.a_infinite() : r.a_inf;
  std::vector<double> w;
  for (double x : r.omega)
    if (x <= r.check_omega_max * (1 + 1e-12)) w.push_back(x);
  for (const auto& p : r.pairs) {
    if (p.negligible) continue;
    const Eigen::Index i = static_cast<Eigen::Index>(p.i), j = static_cast<Eigen::Index>(p.j);
    std::vector<Complex> k(w.size());
    for (size_t q = 0; q < w.size(); ++q)  // K(i w) = B + i w (A - A_inf)
      k[q] = Complex(db.damping_table()[q](i, j), w[q] * (db.added_mass_table()[q](i, j) - g.a_inf_fit(i, j)));
    hydro::PairFit pf{p.i, p.j, {}};
    double kscale = 0;
    for (const auto& v : k) kscale = std::max(kscale, std::abs(v));
    if (opt.ss_order > 0) {
      pf.fit = hydro::fit_rational(w, k, static_cast<size_t>(opt.ss_order));
      hydro::check_siso_passivity(pf.fit, 0.1 * w.front(), 10 * w.back(), kscale);
    } else {
      pf.fit = hydro::fit_rational_auto(w, k, static_cast<size_t>(opt.ss_max_order), opt.ss_tolerance, p.i == p.j);
    }
    if (p.i == p.j && !pf.fit.passive)
      log::warning(db.source() + ": state-space fit of " + pair_name(g, p.i, p.j) + " is not passive (min Re K = " +
                   format_number(pf.fit.min_real, 4) + ")");
    g.fits.push_back(std::move(pf));
  }
  g.model = hydro::assemble_state_space(r.ndof, g.fits);
  if (!(g.model.max_real_pole() < 0))
    throw NumericalError(db.source() + ": state-space model has a pole with Re >= 0 after stabilisation");
  g.passivity = hydro::check_passivity(g.model, 0.1 * r.omega.front(), 10 * r.omega.back());
  if (!g.passivity.passive)
    log::warning(db.source() + ": the state-space model is not passive at " + std::to_string(g.passivity.violations.size()) +
                 " check frequencies (min eigenvalue of Re K " + format_number(g.passivity.min_eigenvalue, 4) + " at " +
                 format_number(g.passivity.omega_min_eigenvalue, 4) + " rad/s)");
}

io::Json pair_json(const IrfGroup& g, const hydro::PairKernel& p, const hydro::PairFit* fit) {
  io::Json o = io::Json::object();
  o["name"] = pair_name(g, p.i, p.j);
  o["unit"] = unit_of(p.i, p.j, true);
  o["negligible"] = p.negligible;
  o["k0"] = p.k0;
  o["k_max"] = p.k_max;
  o["kernel_length_s"] = p.length;
  o["kernel_length_amplitude_s"] = p.length_amplitude;
  o["kernel_length_energy_s"] = p.length_energy;
  o["decayed"] = p.decayed;
  io::Json t = io::Json::object();
  t["applied"] = p.tail.active;
  if (p.tail.active) {
    t["exponent_p"] = p.tail.p;
    t["omega0_rad_s"] = p.tail.omega0;
  } else {
    t["reason"] = p.tail.note;
  }
  o["tail"] = t;
  o["a_inf_ogilvie"] = p.a_inf;
  o["a_inf_ogilvie_min"] = p.a_inf_min;
  o["a_inf_ogilvie_max"] = p.a_inf_max;
  o["a_inf_given"] = p.a_inf_given ? io::Json(*p.a_inf_given) : io::Json();
  o["a_inf_mismatch"] = p.a_inf_given ? io::Json(p.a_inf_mismatch) : io::Json();
  o["kk_error"] = p.kk_error;
  o["kk_error_given_a_inf"] = p.kk_error_given ? io::Json(*p.kk_error_given) : io::Json();
  if (fit) {
    io::Json f = io::Json::object();
    f["order"] = fit->fit.order;
    f["relative_error"] = fit->fit.error;
    f["reflected_poles"] = fit->fit.reflected_poles;
    f["passive"] = p.i == p.j ? io::Json(fit->fit.passive) : io::Json();
    f["min_real_part"] = fit->fit.min_real;
    io::Json poles = io::Json::array();
    for (const auto& z : fit->fit.poles) poles.push_back(io::Json::numbers({z.real(), z.imag()}));
    f["poles_rad_s"] = poles;
    o["state_space"] = f;
  }
  return o;
}

}  // namespace

void run_irf(const CommonOptions& common, const IrfRunOptions& opt) {
  const io::Case c = io::read_case(common.case_file, common.overrides);
  auto progress = [&](const std::string& m) {
    if (common.progress) log::info(m);
  };
  progress("coral-irf: building the model of " + c.name);
  FrequencyModel model = build_frequency_model(c);
  const freq::FrequencySystem& sys = *model.system;
  if (sys.groups().empty())
    throw InputError({c.file.string(), 1, "bodies[].hydrodynamics.wamit"}, "coral-irf needs at least one body with WAMIT data");

  // common time grid for all databases
  hydro::RetardationOptions ropt = opt.retardation;
  double dt = 0, horizon = 0;
  for (const auto& grp : sys.groups()) {
    const auto& w = grp.db->omega();
    if (w.size() < 2) throw InputError({grp.db->source(), 0, ""}, "needs at least 2 radiation frequencies");
    double dw = 0;
    for (size_t q = 1; q < w.size(); ++q) dw = std::max(dw, w[q] - w[q - 1]);
    const double d = kPi / (20.0 * w.back());
    dt = dt == 0 ? d : std::min(dt, d);
    horizon = std::max(horizon, kPi / dw);
  }
  if (ropt.dt <= 0) ropt.dt = dt;
  if (ropt.duration <= 0) ropt.duration = horizon;
  const bool cut = opt.retardation.duration <= 0;

  std::vector<IrfGroup> groups;
  for (const auto& grp : sys.groups()) {
    IrfGroup g;
    g.db = grp.db.get();
    const size_t nb = g.db->nbody();
    for (size_t k = 0; k < nb; ++k) {
      std::string name = "wamit_body" + std::to_string(k + 1);
      for (size_t m = 0; m < grp.bodies.size(); ++m)
        if (grp.db_bodies[m] == static_cast<int>(k)) name = sys.bodies()[static_cast<size_t>(grp.bodies[m])].name;
      g.body_names.push_back(name);
      for (int d = 0; d < 6; ++d) g.dof_labels.push_back(name + "." + dof_name(d));
    }
    hydro::RetardationOptions o = ropt;
    if (opt.auto_check_band) o.check_omega_max = auto_check_band(*g.db);
    progress("retardation functions of " + g.db->source() + " ...");
    g.result = hydro::compute_retardation(*g.db, o);
    for (const auto& p : g.result.pairs)
      if (!p.negligible && !p.decayed)
        log::warning(pair_name(g, p.i, p.j) + ": |K| has not decayed below " + format_number(o.decay_fraction, 3) +
                     " of its maximum within " + format_number(g.result.horizon, 4) + " s (raise --duration)");
    if (opt.ss_order != 0) {
      progress("state-space fits ...");
      fit_state_space(g, opt);
    }
    groups.push_back(std::move(g));
  }

  io::OutputSet out(common.output_dir);
  // irf.csv: one time column, one column per non-negligible pair of every database
  size_t nrows = groups.front().result.time.size();
  if (cut) {
    double len = 0;
    for (const auto& g : groups) len = std::max(len, g.result.kernel_length);
    nrows = std::min(nrows, static_cast<size_t>(std::ceil(len / ropt.dt - 1e-9)) + 1);
  }
  std::vector<std::string> header{"time_s"};
  std::set<std::string> seen;
  for (const auto& g : groups)
    for (const auto& p : g.result.pairs)
      if (!p.negligible) {
        const std::string n = pair_name(g, p.i, p.j);
        if (!seen.insert(n).second) throw InputError({c.file.string(), 0, "bodies"}, "duplicate DOF label " + n);
        header.push_back(n);
      }
  {
    io::CsvWriter w(out.open("irf.csv"), header);
    for (size_t n = 0; n < nrows; ++n) {
      std::vector<io::CsvWriter::Cell> row{groups.front().result.time[n]};
      for (const auto& g : groups)
        for (size_t pi = 0; pi < g.result.pairs.size(); ++pi)
          if (!g.result.pairs[pi].negligible) row.emplace_back(g.result.k(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(pi)));
      w.row(row);
    }
  }
  {
    io::CsvWriter w(out.open("a_inf.csv"), {"row", "column", "a_inf_ogilvie", "a_inf_given", "relative_mismatch",
                                            "ogilvie_min", "ogilvie_max", "unit"});
    for (const auto& g : groups)
      for (const auto& p : g.result.pairs) {
        if (p.a_inf == 0 && (!p.a_inf_given || *p.a_inf_given == 0)) continue;
        w.row({g.dof_labels[p.i], g.dof_labels[p.j], p.a_inf, p.a_inf_given ? io::CsvWriter::Cell(*p.a_inf_given) : io::CsvWriter::Cell(""),
               p.a_inf_given ? io::CsvWriter::Cell(p.a_inf_mismatch) : io::CsvWriter::Cell(""), p.a_inf_min, p.a_inf_max,
               unit_of(p.i, p.j, false)});
      }
  }
  io::Json j = io::Json::object();
  j["tool"] = "coral-irf";
  j["case"] = c.name;
  j["case_file"] = c.file.string();
  j["command"] = command_line(common);
  io::Json oj = io::Json::object();
  oj["dt_s"] = ropt.dt;
  oj["horizon_s"] = ropt.duration;
  oj["irf_csv_rows"] = nrows;
  oj["tail"] = hydro::to_string(ropt.tail);
  oj["tail_points"] = ropt.tail_points;
  oj["pairs"] = hydro::to_string(ropt.pairs);
  oj["negligible"] = ropt.negligible;
  oj["decay_fraction"] = ropt.decay_fraction;
  oj["energy_fraction"] = ropt.energy_fraction;
  oj["state_space"] = opt.ss_order == 0 ? io::Json("none") : opt.ss_order < 0 ? io::Json("auto") : io::Json(opt.ss_order);
  j["options"] = oj;
  io::Json dbs = io::Json::array();
  for (const auto& g : groups) {
    io::Json d = io::Json::object();
    d["source"] = g.db->source();
    d["bodies"] = io::Json::array();
    for (const auto& b : g.body_names) d["bodies"].push_back(b);
    d["water_density"] = c.environment.water_density;
    d["omega_range_rad_s"] = io::Json::numbers({g.result.omega.front(), g.result.omega.back()});
    d["check_band_max_rad_s"] = g.result.check_omega_max;
    d["kernel_length_s"] = g.result.kernel_length;
    d["has_per0_row"] = g.db->has_a_infinite();
    io::Json pairs = io::Json::array();
    for (const auto& p : g.result.pairs) {
      const hydro::PairFit* fit = nullptr;
      for (const auto& f : g.fits)
        if (f.i == p.i && f.j == p.j) fit = &f;
      pairs.push_back(pair_json(g, p, fit));
    }
    d["pairs"] = pairs;
    if (opt.ss_order != 0) {
      io::Json s = io::Json::object();
      s["states"] = g.model.states();
      s["max_real_pole"] = g.model.max_real_pole();
      s["passive"] = g.passivity.passive;
      s["min_eigenvalue_re_k"] = g.passivity.min_eigenvalue;
      s["omega_min_eigenvalue_rad_s"] = g.passivity.omega_min_eigenvalue;
      s["violating_frequencies"] = g.passivity.violations.size();
      s["file"] = groups.size() == 1 ? "state_space.ss" : "state_space_" + g.body_names.front() + ".ss";
      s["convention"] = "HydroDyn: y = C x is the radiation force (C = -C_coral), SI with the case water density";
      d["state_space"] = s;
      auto& os = out.open(groups.size() == 1 ? "state_space.ss" : "state_space_" + g.body_names.front() + ".ss");
      io::write_ss(os, hydro::to_hydrodyn(g.model, "CORAL coral-irf: state-space radiation model of " + g.db->source() +
                                                        " (frequency-domain identification, rho = " +
                                                        format_number(c.environment.water_density, 6) + " kg/m^3)"));
    }
    dbs.push_back(d);
  }
  j["databases"] = dbs;
  j["warnings"] = static_cast<long>(log::warning_count());
  out.open("summary.json") << j.dump(2);
  if (opt.plots) {
    progress("writing plots ...");
    for (const auto& g : groups) write_irf_plots(out, g);
  }
  out.commit();
  log::info("coral-irf: results in " + common.output_dir.string() + " (" + std::to_string(out.names().size()) + " files)");
}

}  // namespace coral::app
