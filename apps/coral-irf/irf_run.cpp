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

/// The state-space fit of coral-sim's radiation option (hydro::fit_radiation_state_space) with the
/// Ogilvie A(inf) of the kernels; band from --ss-omega-max, else the case key, else automatic.
void fit_state_space(IrfGroup& g, const IrfRunOptions& opt, double case_omega_max) {
  const auto& db = *g.db;
  g.a_inf_fit = g.result.a_inf;
  if (db.has_a_infinite())  // pairs without a kernel keep the PER = 0 value (not used by the fits)
    for (Eigen::Index i = 0; i < g.a_inf_fit.rows(); ++i)
      for (Eigen::Index j = 0; j < g.a_inf_fit.cols(); ++j)
        if (g.result.pair_index(static_cast<size_t>(i), static_cast<size_t>(j)) < 0) g.a_inf_fit(i, j) = db.a_infinite()(i, j);
  hydro::RadiationFitOptions fo;
  fo.order = opt.ss_order > 0 ? opt.ss_order : 0;
  fo.max_order = static_cast<size_t>(opt.ss_max_order);
  fo.tolerance = opt.ss_tolerance;
  fo.band.omega_max = opt.ss_omega_max >= 0 ? opt.ss_omega_max : case_omega_max;
  g.ss = hydro::fit_radiation_state_space(db.omega(), db.added_mass_table(), db.damping_table(), g.a_inf_fit, g.result, fo,
                                          g.dof_labels);
  g.fits = g.ss.pair_fits();
  for (const auto& w : g.ss.warnings) log::warning(db.source() + ": " + w);
}

/// fit_quality.csv rows of one group (with --state-space).
void write_fit_quality(io::CsvWriter& w, const IrfGroup& g) {
  for (const auto& p : g.ss.pairs) {
    const bool diag = p.i == p.j;
    w.row({g.dof_labels[p.i], g.dof_labels[p.j], static_cast<long>(p.fit.order), g.ss.band.omega_max, static_cast<long>(p.points),
           p.fit.error, p.error_b, p.error_a, p.error_irf, p.error_irf_max, p.irf_length, p.max_real_pole,
           diag ? io::CsvWriter::Cell(p.fit.passive ? "yes" : "no") : io::CsvWriter::Cell(""),
           diag ? io::CsvWriter::Cell(p.fit.min_real) : io::CsvWriter::Cell(""),
           diag ? io::CsvWriter::Cell(p.omega_min_real) : io::CsvWriter::Cell(""), p.poor ? "poor" : "ok"});
  }
}

io::Json pair_json(const IrfGroup& g, const hydro::PairKernel& p, const hydro::PairFitReport* fit) {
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
    f["error_b"] = fit->error_b;
    f["error_a"] = fit->error_a;
    f["error_irf_l2"] = fit->error_irf;
    f["error_irf_max"] = fit->error_irf_max;
    f["band_points"] = fit->points;
    f["quality"] = fit->poor ? "poor" : "ok";
    f["reflected_poles"] = fit->fit.reflected_poles;
    f["max_real_pole_rad_s"] = fit->max_real_pole;
    f["stable"] = fit->max_real_pole < 0;
    f["passive"] = p.i == p.j ? io::Json(fit->fit.passive) : io::Json();
    f["min_real_part"] = p.i == p.j ? io::Json(fit->fit.min_real) : io::Json();
    f["omega_min_real_part_rad_s"] = p.i == p.j ? io::Json(fit->omega_min_real) : io::Json();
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
      // the bodies of a group share one coupled fit: the lowest band any of them sets (as coral-sim)
      double case_omega_max = 0.0;
      for (const auto& gb : grp.bodies) {
        const auto& w = c.bodies[static_cast<size_t>(gb)].wamit;
        if (w && w->state_space_omega_max > 0 && (case_omega_max <= 0 || w->state_space_omega_max < case_omega_max))
          case_omega_max = w->state_space_omega_max;
      }
      fit_state_space(g, opt, case_omega_max);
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
  if (opt.ss_order != 0) {
    io::CsvWriter w(out.open("fit_quality.csv"),
                    {"row", "column", "order", "band_max_rad_s", "band_points", "error_k", "error_b", "error_a", "error_irf_l2",
                     "error_irf_max", "irf_length_s", "max_real_pole_rad_s", "passive", "min_re_k", "omega_min_re_k_rad_s",
                     "quality"});
    for (const auto& g : groups) write_fit_quality(w, g);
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
  oj["ss_tolerance"] = opt.ss_tolerance;
  oj["ss_max_order"] = opt.ss_max_order;
  oj["ss_omega_max"] = opt.ss_omega_max > 0 ? io::Json(opt.ss_omega_max) : io::Json(opt.ss_omega_max == 0 ? "auto" : "case");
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
      const hydro::PairFitReport* fit = nullptr;
      for (const auto& f : g.ss.pairs)
        if (f.i == p.i && f.j == p.j) fit = &f;
      pairs.push_back(pair_json(g, p, fit));
    }
    d["pairs"] = pairs;
    if (opt.ss_order != 0) {
      io::Json s = io::Json::object();
      s["states"] = g.ss.model.states();
      s["max_real_pole"] = g.ss.max_real_pole;
      s["stable"] = g.ss.stable;
      s["fit_band_max_rad_s"] = g.ss.band.omega_max;
      s["fit_band_reason"] = g.ss.band.reason;
      s["fit_band_detail"] = g.ss.band.detail;
      s["first_spike_rad_s"] = g.ss.band.spike > 0 ? io::Json(g.ss.band.spike) : io::Json();
      s["first_negative_damping_rad_s"] = g.ss.band.negative > 0 ? io::Json(g.ss.band.negative) : io::Json();
      s["tolerance"] = opt.ss_tolerance;
      s["largest_error"] = g.ss.worst_error();
      long poor = 0;
      for (const auto& p : g.ss.pairs) poor += p.poor ? 1 : 0;
      s["poor_pairs"] = poor;
      s["passive"] = g.ss.passivity.passive;
      s["passivity_check_rad_s"] = io::Json::numbers({g.ss.check_lo, g.ss.check_hi});
      s["min_eigenvalue_re_k"] = g.ss.passivity.min_eigenvalue;
      s["omega_min_eigenvalue_rad_s"] = g.ss.passivity.omega_min_eigenvalue;
      s["violating_frequencies"] = g.ss.passivity.violations.size();
      s["not_fitted_noise"] = io::Json::array();  // a DOF's damping below 1e-3 of the largest of its kind
      for (const auto& [i, k] : g.ss.silent) s["not_fitted_noise"].push_back(pair_name(g, i, k));
      s["warnings"] = io::Json::array();
      for (const auto& w : g.ss.warnings) s["warnings"].push_back(w);
      s["file"] = groups.size() == 1 ? "state_space.ss" : "state_space_" + g.body_names.front() + ".ss";
      s["convention"] = "HydroDyn: y = C x is the radiation force (C = -C_coral), SI with the case water density";
      d["state_space"] = s;
      auto& os = out.open(groups.size() == 1 ? "state_space.ss" : "state_space_" + g.body_names.front() + ".ss");
      io::write_ss(os, hydro::to_hydrodyn(g.ss.model, "CORAL coral-irf: state-space radiation model of " + g.db->source() +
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
