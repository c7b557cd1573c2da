#pragma once
/// The one mapping from the case (environment.sea_states[], analysis.time) to the env objects of
/// a time-domain realisation, shared by coral-env, coral-qtf and coral-sim so that they all build
/// the same sea from the same keys; the frequency tools (frequency_model.cpp) use the same
/// wave_spectrum_of / spreading_of.
#include <memory>
#include <string>

#include "coral/env/spreading.hpp"
#include "coral/env/wave_realisation.hpp"
#include "coral/env/wave_spectrum.hpp"
#include "coral/env/wind_profile.hpp"
#include "coral/env/wind_realisation.hpp"
#include "coral/env/wind_spectrum.hpp"
#include "coral/io/case_model.hpp"

namespace coral::app {

/// Wave spectrum of `environment.sea_states[].waves` (InputError at the waves' location).
std::unique_ptr<env::WaveSpectrum> wave_spectrum_of(const io::WaveSpec& waves);
/// Spreading of the waves about their heading (none when no spreading is given).
env::DirectionalSpreading spreading_of(const io::WaveSpec& waves, const env::WaveSpectrum& spectrum, double g);
/// Grid options from `analysis.time` (duration, seed, wave_grid).
env::WaveGridOptions wave_grid_options(const io::TimeAnalysisSpec& time);

/// A sea state's waves discretised for the time domain.
struct TimeDomainSea {
  std::string name;
  std::shared_ptr<const env::WaveSpectrum> spectrum;
  env::DirectionalSpreading spreading = env::DirectionalSpreading::none(0.0);
  env::WaveGridOptions grid;
  env::WaveComponents components;
};
/// The realisation of `sea_state` under `time` in the case's water (InputError naming
/// analysis.time.wave_grid when the grid options do not fit the spectrum).
TimeDomainSea make_time_domain_sea(const io::Case& c, const io::SeaStateSpec& sea_state, const io::TimeAnalysisSpec& time);

/// Wind options that the case does not hold (yet): coral-env command-line options.
struct WindOptions {
  size_t components = 1000;       ///< N
  double f_min = 0.0;             ///< [Hz]; 0: 1 / duration
  double f_max = 0.5;             ///< [Hz] cut-off (must stay below the Nyquist frequency 1 / (2 dt))
  double height = 0.0;            ///< output height [m] above MWL; 0: the case's reference_height
  std::string profile;            ///< "power-law" | "npd-logarithmic"; empty: by spectrum (api: power law, npd: logarithmic)
  double power_law_exponent = env::kApiPowerLawExponent;
};

/// A sea state's wind at one height.
struct TimeDomainWind {
  env::WindSpectrumType type = env::WindSpectrumType::none;
  double height = 10.0;            ///< [m]
  double mean_speed = 0.0;         ///< V(height) [m/s]
  double target_ti = 0.0;          ///< target turbulence intensity sigma / V [-]
  std::string ti_source;           ///< "case", "API RP 2A formula", "NPD spectrum", "constant"
  std::unique_ptr<env::WindSpectrum> spectrum;  ///< api / npd only
  env::WindProfile profile = env::WindProfile::power_law(0.0, 10.0);
  env::WindDiscretisation method = env::WindDiscretisation::equal_area;
  env::WindComponents components;  ///< empty for constant / none
};
TimeDomainWind make_time_domain_wind(const io::SeaStateSpec& sea_state, const io::TimeAnalysisSpec& time,
                                     const WindOptions& options);

}  // namespace coral::app
