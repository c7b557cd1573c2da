#include "env_run.hpp"

#include <algorithm>
#include <cmath>

#include "coral/core/log.hpp"
#include "coral/core/text.hpp"
#include "coral/env/wave_synthesis.hpp"
#include "coral/io/csv.hpp"
#include "coral/io/json.hpp"
#include "coral/io/output_set.hpp"
#include "env_plots.hpp"

namespace coral::app {

namespace {


/// Welch estimate of `x`, target density on its grid and the 90 % band check.
template <class Target>
SpectrumCheck check_spectrum(const std::vector<double>& x, double dt, size_t segment, Target target) {
  SpectrumCheck s;
  post::WelchOptions o;
  o.segment_length = segment;
  s.welch = post::welch(x, dt, o);
  const auto [lo, hi] = post::chi_square_band(s.welch.dof, 0.9);
  double peak = 0.0;
  for (double w : s.welch.omega) {
    s.target.push_back(target(w));
    s.lower.push_back(lo * s.target.back());
    s.upper.push_back(hi * s.target.back());
    peak = std::max(peak, s.target.back());
  }
  size_t inside = 0;
  for (size_t k = 1; k + 1 < s.target.size(); ++k) {
    if (!(s.target[k] >= 0.01 * peak) || peak <= 0) continue;
    ++s.bins_checked;
    inside += s.welch.density[k] >= s.lower[k] && s.welch.density[k] <= s.upper[k];
  }
  s.fraction_inside = s.bins_checked ? static_cast<double>(inside) / static_cast<double>(s.bins_checked) : 0.0;
  return s;
}

double welch_peak_period(const post::WelchSpectrum& w) {
  size_t k = 1;
  for (size_t i = 1; i < w.density.size(); ++i)
    if (w.density[i] > w.density[k]) k = i;
  return kTwoPi / w.omega[k];
}

io::Json statistics_json(const post::TimeStatistics& s) {
  io::Json j = io::Json::object();
  j["mean"] = s.mean;
  j["std"] = s.std;
  j["skewness"] = io::Json(s.skewness);
  j["kurtosis"] = io::Json(s.kurtosis);
  j["min"] = s.min;
  j["max"] = s.max;
  j["se_mean"] = s.se_mean;
  j["se_std"] = s.se_std;
  j["se_skewness"] = s.se_skewness;
  j["se_kurtosis"] = s.se_kurtosis;
  return j;
}

io::Json band_json(const SpectrumCheck& c) {
  io::Json j = io::Json::object();
  j["segments"] = c.welch.segments;
  j["segment_length"] = c.welch.segment_length;
  j["d_omega_rad_s"] = c.welch.d_omega;
  j["degrees_of_freedom"] = c.welch.dof;
  j["bins_checked"] = c.bins_checked;
  j["fraction_inside_90"] = c.fraction_inside;
  return j;
}

void write_spectra(io::OutputSet& out, const std::string& file, const std::vector<std::pair<std::string, const SpectrumCheck*>>& s) {
  io::CsvWriter w(out.open(file), {"sea_state", "omega_rad_s", "target", "realised", "lower90", "upper90"});
  for (const auto& [name, c] : s)
    for (size_t k = 0; k < c->welch.omega.size(); ++k)
      w.row({name, c->welch.omega[k], c->target[k], c->welch.density[k], c->lower[k], c->upper[k]});
}

void write_records(io::OutputSet& out, const std::string& file, const std::string& prefix, size_t n, double dt,
                   const std::vector<std::pair<std::string, const std::vector<double>*>>& cols) {
  std::vector<std::string> header{"time_s"};
  for (const auto& c : cols) header.push_back(prefix + c.first);
  io::CsvWriter w(out.open(file), header);
  std::vector<io::CsvWriter::Cell> row(header.size());
  for (size_t j = 0; j < n; ++j) {
    row[0] = static_cast<double>(j) * dt;
    for (size_t c = 0; c < cols.size(); ++c) row[c + 1] = (*cols[c].second)[j];
    w.row(row);
  }
}

}  // namespace

void run_env(const CommonOptions& common, const EnvRunOptions& opt) {
  const io::Case c = io::read_case(common.case_file, common.overrides);
  if (!c.time.defined)
    throw InputError({c.file.string(), 0, "analysis.time"},
                     "coral-env needs analysis.time (duration, dt, seed, wave_grid) to realise the sea states");
  if (c.sea_states.empty()) throw InputError({c.file.string(), 0, "environment.sea_states"}, "the case has no sea states");
  const io::TimeAnalysisSpec& t = c.time;
  const double ratio = t.duration / t.dt;
  const bool divides = std::abs(ratio - std::round(ratio)) <= 1e-9 * ratio;
  if (!divides && t.wave_grid.method == "record-length")
    throw InputError({t.where.file, t.where.line, "analysis.time.dt"},
                     "dt = " + format_number(t.dt) + " s must divide analysis.time.duration = " + format_number(t.duration) +
                         " s (the record-length grid makes the record periodic over the duration)");
  // other grids are summed directly: the record holds floor(duration / dt) samples
  const size_t n = divides ? static_cast<size_t>(std::llround(ratio)) : static_cast<size_t>(std::floor(ratio));
  auto progress = [&](const std::string& m) {
    if (common.progress) log::info(m);
  };
  std::vector<WaveResult> waves;
  std::vector<WindResult> winds;
  for (const auto& ss : c.sea_states) {
    if (ss.waves.spectrum != "none") {
      progress("sea state " + ss.name + ": waves ...");
      WaveResult r;
      r.sea = make_time_domain_sea(c, ss, t);
      try {
        env::WaveSynthesis syn(r.sea.components, t.dt, n);
        r.eta = syn.elevation(0.0, 0.0);
      } catch (const std::invalid_argument& e) {
        throw InputError({t.where.file, t.where.line, "analysis.time.dt"}, "sea state '" + ss.name + "': " + e.what());
      }
      r.stats = post::time_statistics(r.eta);
      const auto& sp = *r.sea.spectrum;
      const double wlo = r.sea.grid.omega_min, whi = r.sea.grid.omega_max;
      r.spectrum = check_spectrum(r.eta, t.dt, opt.segment_length,
                                  [&](double w) { return (w >= wlo && w <= whi) ? sp.density(w) : 0.0; });
      r.tz_upcrossing = post::zero_upcrossing_period(r.eta, t.dt);
      r.tp_welch = welch_peak_period(r.spectrum.welch);
      if (!sp.is_regular()) {
        const size_t m = 20001;
        for (size_t k = 0; k < m; ++k) {
          const double w = wlo + (whi - wlo) * static_cast<double>(k) / (m - 1);
          const double f = (k == 0 || k == m - 1 ? 0.5 : 1.0) * sp.density(w) * (whi - wlo) / (m - 1);
          r.target_band_m0 += f;
          r.target_band_m2 += f * w * w;
        }
      }
      waves.push_back(std::move(r));
    }
    if (ss.wind.spectrum != "none") {
      progress("sea state " + ss.name + ": wind ...");
      WindResult r;
      r.name = ss.name;
      r.wind = make_time_domain_wind(ss, t, opt.wind);
      r.speed = r.wind.components.size() ? env::wind_speed_record(r.wind.components, t.dt, n)
                                         : std::vector<double>(n, r.wind.mean_speed);
      r.stats = post::time_statistics(r.speed);
      if (r.wind.spectrum) {
        const env::WindSpectrum& ws = *r.wind.spectrum;
        const double flo = r.wind.components.frequency.empty() ? 0.0 : r.wind.components.frequency.front() - 0.5 * r.wind.components.d_frequency.front();
        const double fhi = opt.wind.f_max;
        r.spectrum = check_spectrum(r.speed, t.dt, opt.segment_length, [&](double w) {
          const double f = w / kTwoPi;
          return (f >= flo && f <= fhi) ? ws.density(w) : 0.0;
        });
      }
      winds.push_back(std::move(r));
    }
  }

  io::OutputSet out(common.output_dir);
  {
    std::vector<std::pair<std::string, const std::vector<double>*>> cols;
    for (const auto& w : waves) cols.push_back({w.sea.name, &w.eta});
    write_records(out, "waves.csv", "eta_", n, t.dt, cols);
    cols.clear();
    for (const auto& w : winds) cols.push_back({w.name, &w.speed});
    write_records(out, "wind.csv", "wind_", n, t.dt, cols);
  }
  {
    std::vector<std::pair<std::string, const SpectrumCheck*>> s;
    for (const auto& w : waves) s.push_back({w.sea.name, &w.spectrum});
    write_spectra(out, "wave_spectra.csv", s);
    s.clear();
    for (const auto& w : winds)
      if (w.wind.spectrum) s.push_back({w.name, &w.spectrum});
    write_spectra(out, "wind_spectra.csv", s);
  }
  io::Json j = io::Json::object();
  j["tool"] = "coral-env";
  j["case"] = c.name;
  j["case_file"] = c.file.string();
  j["command"] = command_line(common);
  j["duration_s"] = t.duration;
  j["dt_s"] = t.dt;
  j["samples"] = n;
  j["seed"] = t.seed;
  j["ramp_s"] = t.ramp;
  j["note"] = "records are the unramped realisation (coral-sim applies analysis.time.ramp)";
  io::Json sj = io::Json::array();
  for (const auto& ss : c.sea_states) {
    io::Json o = io::Json::object();
    o["name"] = ss.name;
    for (const auto& w : waves) {
      if (w.sea.name != ss.name) continue;
      const auto& sp = *w.sea.spectrum;
      io::Json wj = io::Json::object();
      wj["spectrum"] = sp.describe();
      wj["spreading"] = w.sea.spreading.describe();
      wj["grid_method"] = env::to_string(w.sea.grid.method);
      wj["amplitudes"] = w.sea.grid.rayleigh_amplitudes ? "rayleigh" : "deterministic";
      wj["omega_min_rad_s"] = w.sea.grid.omega_min;
      wj["omega_max_rad_s"] = w.sea.grid.omega_max;
      wj["components"] = w.sea.components.size();
      wj["d_omega_rad_s"] = w.sea.components.record_length ? io::Json(w.sea.components.grid_step) : io::Json();
      wj["hs_target_m"] = sp.hs();
      wj["hs_target_in_band_m"] = sp.is_regular() ? io::Json() : io::Json(4.0 * std::sqrt(w.target_band_m0));
      wj["hs_components_m"] = 4.0 * std::sqrt(w.sea.components.variance());
      wj["hs_realised_4std_m"] = 4.0 * w.stats.std;
      wj["tp_target_s"] = sp.tp();
      wj["tp_realised_welch_s"] = w.tp_welch;
      wj["tz_target_in_band_s"] = w.target_band_m2 > 0 ? io::Json(kTwoPi * std::sqrt(w.target_band_m0 / w.target_band_m2)) : io::Json();
      wj["tz_realised_upcrossing_s"] = io::Json(w.tz_upcrossing);
      wj["statistics"] = statistics_json(w.stats);
      wj["spectrum_check"] = band_json(w.spectrum);
      if (!sp.is_regular() && w.spectrum.fraction_inside < 0.9)
        log::warning("sea state '" + ss.name + "': only " + format_number(100 * w.spectrum.fraction_inside, 3) +
                     " % of the Welch bins lie inside the 90 % band of the target");
      o["waves"] = wj;
    }
    for (const auto& w : winds) {
      if (w.name != ss.name) continue;
      io::Json wj = io::Json::object();
      wj["spectrum"] = w.wind.spectrum ? w.wind.spectrum->describe() : std::string("constant");
      wj["height_m"] = w.wind.height;
      wj["profile"] = w.wind.profile.describe();
      wj["discretisation"] = env::to_string(w.wind.method);
      wj["components"] = w.wind.components.size();
      wj["mean_target_m_s"] = w.wind.mean_speed;
      wj["mean_realised_m_s"] = w.stats.mean;
      wj["turbulence_intensity_target"] = w.wind.target_ti;
      wj["turbulence_intensity_source"] = w.wind.ti_source;
      if (w.wind.spectrum && !w.wind.components.frequency.empty()) {
        const double f0 = w.wind.components.frequency.front() - 0.5 * w.wind.components.d_frequency.front();
        const double band = w.wind.spectrum->cumulative_hz(opt.wind.f_max) - w.wind.spectrum->cumulative_hz(f0);
        wj["turbulence_intensity_target_in_band"] = std::sqrt(band) / w.wind.mean_speed;
      }
      wj["turbulence_intensity_components"] = w.wind.mean_speed > 0 ? std::sqrt(w.wind.components.variance()) / w.wind.mean_speed : 0.0;
      wj["turbulence_intensity_realised"] = w.stats.mean > 0 ? w.stats.std / w.stats.mean : 0.0;
      if (w.wind.spectrum) {
        wj["peak_frequency_hz"] = w.wind.spectrum->peak_frequency_hz();
        wj["f_min_hz"] = w.wind.components.frequency.front() - 0.5 * w.wind.components.d_frequency.front();
        wj["f_max_hz"] = opt.wind.f_max;
        wj["spectrum_check"] = band_json(w.spectrum);
      }
      wj["statistics"] = statistics_json(w.stats);
      o["wind"] = wj;
    }
    sj.push_back(o);
  }
  j["sea_states"] = sj;
  j["warnings"] = static_cast<long>(log::warning_count());
  if (opt.plots) {
    progress("writing plots ...");
    write_env_plots(out, waves, winds, t.dt, opt.excerpt);
  }
  out.open("summary.json") << j.dump(2);
  out.commit();
  log::info("coral-env: results in " + common.output_dir.string() + " (" + std::to_string(out.names().size()) + " files)");
}

}  // namespace coral::app
