#pragma once
/// The coral-env job: realise the waves and wind of every sea state, estimate their spectra,
/// write records, spectra, plots and summary.json.
#include <string>
#include <vector>

#include "common/sea_state_build.hpp"
#include "common/tool.hpp"
#include "coral/post/time_statistics.hpp"
#include "coral/post/welch.hpp"

namespace coral::app {

struct EnvRunOptions {
  bool plots = true;
  size_t segment_length = 0;  ///< Welch segment [samples]; 0: automatic (power of two <= N/8)
  WindOptions wind;
  double excerpt = 600.0;     ///< [s] of record shown in the history plots
};

/// Realised vs target spectrum of one record.
struct SpectrumCheck {
  post::WelchSpectrum welch;
  std::vector<double> target, lower, upper;  ///< on welch.omega [u^2 s/rad]
  double fraction_inside = 0.0;  ///< of the bins where target >= 1 % of its maximum (interior bins)
  size_t bins_checked = 0;
};

struct WaveResult {
  TimeDomainSea sea;
  std::vector<double> eta;
  post::TimeStatistics stats;
  SpectrumCheck spectrum;
  double tz_upcrossing = 0.0, tp_welch = 0.0;
  double target_band_m0 = 0.0, target_band_m2 = 0.0;  ///< of the spectrum over [omega_min, omega_max]
};

struct WindResult {
  std::string name;
  TimeDomainWind wind;
  std::vector<double> speed;
  post::TimeStatistics stats;
  SpectrumCheck spectrum;
};

void run_env(const CommonOptions& common, const EnvRunOptions& options);

}  // namespace coral::app
