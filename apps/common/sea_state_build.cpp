#include "common/sea_state_build.hpp"

#include <cmath>
#include <stdexcept>

#include "coral/core/log.hpp"
#include "coral/core/types.hpp"

namespace coral::app {

std::unique_ptr<env::WaveSpectrum> wave_spectrum_of(const io::WaveSpec& w) {
  env::WaveSpectrumSpec s;
  auto t = env::parse_wave_spectrum_type(w.spectrum);
  if (!t) throw InputError(w.where, "unknown spectrum '" + w.spectrum + "'");
  s.type = *t;
  s.hs = w.hs;
  s.tp = w.tp;
  if (w.gamma) s.gamma = *w.gamma;
  s.table_omega = w.table_omega;
  s.table_s = w.table_s;
  s.height = w.height;
  s.period = w.period;
  s.where = w.where;
  return env::make_wave_spectrum(s);
}

env::DirectionalSpreading spreading_of(const io::WaveSpec& w, const env::WaveSpectrum& spectrum, double g) {
  const double theta0 = w.heading_deg * kDegToRad;
  if (w.spreading.type.empty()) return env::DirectionalSpreading::none(theta0);
  if (spectrum.is_regular()) throw InputError(w.spreading.where, "a regular wave cannot be spread");
  env::SpreadingSpec sp;
  sp.where = w.spreading.where;
  const auto type = env::parse_spreading_type(w.spreading.type);
  if (!type) throw InputError(w.spreading.where, "unknown spreading '" + w.spreading.type + "'");
  sp.type = *type;
  sp.s = w.spreading.s;
  sp.s_max = w.spreading.s;
  sp.wind_speed = w.spreading.wind_speed;
  return env::make_spreading(sp, theta0, spectrum.omega_peak(), g);
}

env::WaveGridOptions wave_grid_options(const io::TimeAnalysisSpec& t) {
  env::WaveGridOptions o;
  try {
    o.method = env::parse_wave_grid_method(t.wave_grid.method);
  } catch (const std::invalid_argument& e) {
    throw InputError(t.wave_grid.where, e.what());
  }
  o.omega_min = t.wave_grid.omega_min;
  o.omega_max = t.wave_grid.omega_max;
  o.duration = t.duration;
  o.n = static_cast<size_t>(std::max(0, t.wave_grid.n));
  o.rayleigh_amplitudes = t.wave_grid.rayleigh_amplitudes;
  o.seed = static_cast<std::uint64_t>(t.seed);
  return o;
}

TimeDomainSea make_time_domain_sea(const io::Case& c, const io::SeaStateSpec& ss, const io::TimeAnalysisSpec& t) {
  TimeDomainSea s;
  s.name = ss.name;
  s.spectrum = wave_spectrum_of(ss.waves);
  s.spreading = spreading_of(ss.waves, *s.spectrum, c.environment.gravity);
  s.grid = wave_grid_options(t);
  try {
    s.components = env::make_wave_components(*s.spectrum, s.spreading, s.grid, c.environment.water_depth,
                                             c.environment.gravity);
  } catch (const std::invalid_argument& e) {
    SourceLocation where = t.wave_grid.where;
    where.key = "analysis.time.wave_grid";
    throw InputError(where, std::string("sea state '") + ss.name + "': " + e.what());
  }
  return s;
}

TimeDomainWind make_time_domain_wind(const io::SeaStateSpec& ss, const io::TimeAnalysisSpec& t, const WindOptions& o) {
  const io::WindSpec& w = ss.wind;
  TimeDomainWind r;
  r.type = env::parse_wind_spectrum_type(w.spectrum);
  r.height = o.height > 0 ? o.height : w.reference_height;
  if (r.type == env::WindSpectrumType::none) return r;
  try {
    r.method = env::parse_wind_discretisation(w.discretisation);
    const bool npd_profile = o.profile.empty() ? r.type == env::WindSpectrumType::npd
                                               : env::parse_wind_profile_type(o.profile) == env::WindProfileType::npd_logarithmic;
    r.profile = npd_profile ? env::WindProfile::npd(w.speed, w.reference_height)
                            : env::WindProfile::power_law(w.speed, w.reference_height, o.power_law_exponent);
    r.mean_speed = r.profile.speed(r.height);
    if (r.type == env::WindSpectrumType::constant) {
      r.ti_source = "constant";
      return r;
    }
    if (r.type == env::WindSpectrumType::api) {
      r.target_ti = w.turbulence_intensity.value_or(env::api_turbulence_intensity(r.height));
      r.ti_source = w.turbulence_intensity ? "case" : "API RP 2A formula";
      r.spectrum = std::make_unique<env::ApiWindSpectrum>(r.mean_speed, r.height, r.target_ti * r.mean_speed,
                                                          w.api_peak_coefficient);
    } else {
      if (w.turbulence_intensity)
        log::warning(w.where.str() + ": turbulence_intensity is not used by the NPD spectrum (its variance follows from U0 and z)");
      auto npd = std::make_unique<env::NpdWindSpectrum>(r.profile.u10(), r.height);
      r.target_ti = std::sqrt(npd->variance()) / npd->mean_speed();
      r.mean_speed = npd->mean_speed();
      r.ti_source = "NPD spectrum";
      r.spectrum = std::move(npd);
    }
    env::WindGridOptions g;
    g.method = r.method;
    g.n = o.components;
    g.f_min = o.f_min > 0 ? o.f_min : 1.0 / t.duration;
    g.f_max = o.f_max;
    g.seed = static_cast<std::uint64_t>(t.seed);
    if (!(g.f_max > g.f_min)) throw std::invalid_argument("wind cut-off frequency must exceed the lowest frequency " + std::to_string(g.f_min) + " Hz");
    if (g.f_max >= 0.5 / t.dt)
      throw std::invalid_argument("wind cut-off " + std::to_string(g.f_max) + " Hz is not below the Nyquist frequency 1/(2 dt) = " +
                                  std::to_string(0.5 / t.dt) + " Hz");
    r.components = env::make_wind_components(*r.spectrum, r.mean_speed, g);
  } catch (const std::invalid_argument& e) {
    throw InputError(w.where, "sea state '" + ss.name + "': wind: " + e.what());
  }
  return r;
}

}  // namespace coral::app
