#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>

#include "coral/core/log.hpp"
#include "coral/core/text.hpp"
#include "coral/io/output_set.hpp"
#include "common/sea_state_build.hpp"
#include "qtf_model.hpp"
#include "qtf_outputs.hpp"
#include "qtf_plots.hpp"

namespace coral::app {

std::vector<size_t> QtfGroup::dofs() const {
  std::vector<size_t> d;
  for (size_t b : db_body)
    for (size_t k = 0; k < 6; ++k) d.push_back(6 * b + k);
  return d;
}

std::string dof_column(const std::string& body, size_t dof) { return body + "." + dof_name(static_cast<int>(dof % 6)); }
const char* force_unit(size_t dof) { return dof % 6 < 3 ? "N" : "N m"; }

namespace {

void choose_tables(QtfGroup& g, const io::WamitSpec& w, const QtfRunOptions& opt) {
  const hydro::HydroDatabase& db = *g.db;
  const bool has_d = db.has_qtf(hydro::QtfKind::kDifference);
  hydro::DriftMethod m{};
  bool has_drift = false;
  if (opt.drift_method == "auto") has_drift = hydro::preferred_drift_method(db, m);
  else {
    m = hydro::parse_drift_method(opt.drift_method);
    has_drift = db.has_mean_drift(m);
    if (!has_drift && (opt.source == "newman" || !has_d))
      throw InputError(w.where, "--drift-method " + opt.drift_method + ": no ." + hydro::wamit_extension(m) +
                                    " file for prefix " + w.prefix.string());
  }
  if (opt.source == "qtf" && !has_d) throw InputError(w.where, "--source qtf: no .12d file for prefix " + w.prefix.string());
  if (opt.source == "newman" && !has_drift && !has_d)
    throw InputError(w.where, "--source newman: no mean-drift (.7/.8/.9) or .12d file for prefix " + w.prefix.string());
  if (!has_d && !has_drift && !db.has_qtf(hydro::QtfKind::kSum))
    throw InputError(w.where, "no second-order data for prefix " + w.prefix.string() +
                                  " (coral-qtf needs .12d/.12s or mean drift .7/.8/.9)");
  if (has_d && opt.source != "newman") {
    g.difference = hydro::qtf_table(db.qtf(hydro::QtfKind::kDifference));
  } else if (has_drift) {
    g.difference = hydro::newman_table(db.mean_drift(m), opt.newman_form);
    if (m == hydro::DriftMethod::kMomentum)
      g.notes.push_back("momentum drift (.8) gives surge, sway and yaw only; heave, roll, pitch are 0");
  } else if (has_d) {
    g.difference = hydro::newman_table_from_diagonal(db.qtf(hydro::QtfKind::kDifference), opt.newman_form);
  }
  if (db.has_qtf(hydro::QtfKind::kSum) && opt.source != "newman") g.sum = hydro::qtf_table(db.qtf(hydro::QtfKind::kSum));
  if (g.difference) {
    g.method = g.difference->source;
    if (g.difference->newman)
      g.notes.push_back("Newman approximation (" + hydro::to_string(opt.newman_form) +
                        "): Q-(wi, wj) from the mean-drift coefficients; no sum-frequency force");
    if (g.difference->bidirectional_ignored) g.notes.push_back("bidirectional heading pairs of the data are not used");
  } else {
    g.method = "none (sum frequency only)";
  }
}

std::vector<QtfGroup> build_groups(const io::Case& c, const QtfRunOptions& opt) {
  std::vector<QtfGroup> groups;
  std::map<std::string, size_t> by_prefix;
  for (const auto& b : c.bodies) {
    if (!b.wamit) {
      log::info("coral-qtf: body '" + b.name + "' has no WAMIT data and no second-order force");
      continue;
    }
    const io::WamitSpec& w = *b.wamit;
    const std::string key = std::filesystem::weakly_canonical(w.prefix).string() + "|" + format_number(w.ulen);
    auto it = by_prefix.find(key);
    if (it == by_prefix.end()) {
      QtfGroup g;
      try {
        g.db = std::make_shared<hydro::HydroDatabase>(hydro::HydroDatabase::read_wamit(
            w.prefix.string(), hydro::WamitOptions{c.environment.water_density, c.environment.gravity, w.ulen}));
      } catch (const InputError& e) {
        if (e.where().file.empty()) throw InputError(w.where, e.message());
        throw;
      }
      g.yaw_deg = b.orientation_deg.z();
      try {
        choose_tables(g, w, opt);
      } catch (const ConfigError& e) {
        throw InputError(w.where, e.what());
      }
      it = by_prefix.emplace(key, groups.size()).first;
      groups.push_back(std::move(g));
    }
    QtfGroup& g = groups[it->second];
    if (static_cast<size_t>(w.body_index) > g.db->nbody())
      throw InputError(w.where, "body_index " + std::to_string(w.body_index) + " but " + w.prefix.string() + " holds " +
                                    std::to_string(g.db->nbody()) + " bodies");
    if (std::abs(b.orientation_deg.z() - g.yaw_deg) > 1e-9)
      throw InputError(b.where, "bodies of one multi-body WAMIT run must share the yaw of the WAMIT frame");
    g.body_names.push_back(b.name);
    g.db_body.push_back(static_cast<size_t>(w.body_index - 1));
  }
  if (groups.empty()) throw InputError({c.file.string(), 1, "bodies"}, "no body has WAMIT second-order data");
  for (auto& g : groups)
    if (std::abs(g.yaw_deg) > 1e-12)
      g.notes.push_back("forces are in the axes of the WAMIT frame (yaw " + format_number(g.yaw_deg) + " deg)");
  return groups;
}

double fraction_outside(const env::WaveSpectrum& s, const std::vector<double>& grid) {
  const double m0 = s.moment(0);
  if (!(m0 > 0)) return 0.0;
  return 1.0 - (s.cumulative(grid.back()) - s.cumulative(grid.front())) / m0;
}

QtfSeaResult sea_result(const io::SeaStateSpec& ss, const io::Case& c, const std::vector<QtfGroup>& groups,
                        const QtfRunOptions& opt) {
  QtfSeaResult r;
  r.name = ss.name;
  const auto spectrum = wave_spectrum_of(ss.waves);
  r.spectrum = spectrum->describe();
  if (spectrum->is_regular()) {
    if (!ss.waves.spreading.type.empty()) throw InputError(ss.waves.spreading.where, "a regular wave cannot be spread");
    const auto* rw = static_cast<const env::RegularWave*>(spectrum.get());
    r.regular = true;
    r.spreading = "none";
    for (const auto& g : groups) {
      const double beta = ss.waves.heading_deg - g.yaw_deg;
      std::vector<double> mean, sum_std;
      for (size_t d : g.dofs()) {
        mean.push_back(g.difference ? hydro::regular_mean_drift(*g.difference, d, rw->amplitude(), rw->omega(), beta) : 0.0);
        const double a2 = rw->amplitude() * rw->amplitude();
        sum_std.push_back(g.sum ? a2 * std::abs(hydro::qtf_value(*g.sum, d, rw->omega(), rw->omega(), beta, beta)) / std::sqrt(2.0)
                                : 0.0);
      }
      r.regular_mean.push_back(mean);
      r.regular_sum_std.push_back(sum_std);
    }
    return r;
  }
  const env::DirectionalSpreading spreading = spreading_of(ss.waves, *spectrum, c.environment.gravity);
  r.spreading = spreading.describe();
  const env::FrequencyRange range = env::energy_range(*spectrum, 1e-4);
  hydro::DirectionalSea sea = hydro::make_directional_sea(*spectrum, spreading,
                                                          static_cast<size_t>(ss.waves.spreading.directions),
                                                          range.omega_min, range.omega_max, opt.spectral_points);
  for (const auto& g : groups) {
    hydro::DirectionalSea rel = sea;
    for (double& h : rel.heading_deg) h -= g.yaw_deg;
    for (const hydro::QtfTable* t : {g.difference ? &*g.difference : nullptr, g.sum ? &*g.sum : nullptr}) {
      if (!t) continue;
      const double f = fraction_outside(*spectrum, t->omega);
      if (f > 0.01)
        r.notes.push_back(format_number(100 * f, 3) + " % of the wave energy lies outside the frequency range of " +
                          t->source + " (" + format_number(t->omega.front(), 4) + "-" + format_number(t->omega.back(), 4) +
                          " rad/s): the QTF is held at its end values there");
    }
    r.spectra.push_back(hydro::second_order_spectra(rel, g.difference ? &*g.difference : nullptr,
                                                    g.sum ? &*g.sum : nullptr, g.dofs()));
    if (r.spectra.back().diagonal_heading)
      r.notes.push_back("directional spreading with unidirectional QTFs: diagonal-heading approximation, Q(b1, b2) = "
                        "Q at the mean heading (b1 + b2)/2");
  }
  return r;
}

QtfRealisation realise(const io::Case& c, const std::vector<QtfGroup>& groups) {
  const io::TimeAnalysisSpec& t = c.time;
  const io::SeaStateSpec& ss = c.sea_states[static_cast<size_t>(c.sea_state_index(t.sea_state))];
  QtfRealisation r;
  r.sea_state = ss.name;
  r.dt = t.dt;
  r.duration = t.duration;
  r.seed = t.seed;
  r.grid = t.wave_grid.method;
  const double ratio = t.duration / t.dt;
  if (t.wave_grid.method == "record-length" && std::abs(ratio - std::round(ratio)) > 1e-9 * ratio)
    throw InputError({t.where.file, t.where.line, "analysis.time.dt"},
                     "the time step " + format_number(t.dt) + " s must divide the duration " + format_number(t.duration) +
                         " s on a record-length wave grid");
  if (ss.waves.spectrum == "none") throw InputError(ss.where, "sea state '" + ss.name + "' of analysis.time has no waves");
  // the same realisation as coral-env and coral-sim build from these keys
  const TimeDomainSea sea = make_time_domain_sea(c, ss, t);
  const env::WaveComponents& waves = sea.components;
  r.components = waves.omega.size();
  const auto nt = static_cast<size_t>(std::llround(ratio));
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& g : groups) {
    env::WaveComponents rel = waves;
    for (double& h : rel.heading) h -= g.yaw_deg * kDegToRad;
    try {
      const hydro::QtfSynthesis syn(rel, g.difference ? &*g.difference : nullptr, g.sum ? &*g.sum : nullptr, g.dofs());
      r.diagonal_heading = r.diagonal_heading || syn.diagonal_heading();
      if (syn.out_of_range_fraction() > 0.01)
        r.notes.push_back(format_number(100 * syn.out_of_range_fraction(), 3) +
                          " % of the realised wave variance lies outside the QTF frequency range (end values held)");
      std::string why;
      if (!syn.fft_possible(t.dt, nt, &why)) r.notes.push_back("direct double sum: " + why);
      r.records.push_back(syn.synthesise(t.dt, nt));
    } catch (const ConfigError& e) {
      throw InputError(ss.where, std::string("sea state '") + ss.name + "': " + e.what());
    }
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (r.diagonal_heading)
    r.notes.push_back("spread sea with unidirectional QTFs: each pair of components uses the QTF at their mean heading "
                      "(diagonal-heading approximation)");
  return r;
}

}  // namespace

void run_qtf(const CommonOptions& common, const QtfRunOptions& opt) {
  const io::Case c = io::read_case(common.case_file, common.overrides);
  auto progress = [&](const std::string& m) {
    if (common.progress) log::info(m);
  };
  progress("coral-qtf: reading the second-order data of " + c.name);
  std::vector<QtfGroup> groups = build_groups(c, opt);
  std::vector<QtfSeaResult> seas;
  for (const auto& ss : c.sea_states) {
    if (ss.waves.spectrum == "none") continue;
    progress("sea state " + ss.name + ": mean drift and force spectra ...");
    try {
      seas.push_back(sea_result(ss, c, groups, opt));
    } catch (const ConfigError& e) {
      throw InputError(ss.where, "sea state '" + ss.name + "': " + e.what());
    }
  }
  std::optional<QtfRealisation> rec;
  if (opt.time_series && c.time.defined) {
    progress("realisation of " + c.time.sea_state + " (seed " + std::to_string(c.time.seed) + ") ...");
    rec = realise(c, groups);
    progress("  " + std::to_string(rec->components) + " components, " + format_number(rec->seconds, 3) + " s");
  } else if (opt.time_series) {
    log::info("coral-qtf: no analysis.time in the case: no force time series (qtf_force.csv)");
  }
  io::OutputSet out(common.output_dir);
  write_drift_csv(out, groups);
  write_force_spectra_csv(out, groups, seas);
  if (rec) write_force_csv(out, groups, *rec);
  out.open("summary.json") << qtf_summary(c, common, opt, groups, seas, rec ? &*rec : nullptr).dump(2);
  if (opt.plots) {
    progress("writing plots ...");
    write_qtf_plots(out, groups, seas);
  }
  out.commit();
  log::info("coral-qtf: results in " + common.output_dir.string() + " (" + std::to_string(out.names().size()) + " files)");
}

}  // namespace coral::app
