#pragma once
/// Seeded wind-speed time series at one height from a wind spectrum (Yang 2009 §3.2):
///   V(t) = V_mean + sum_n a_n cos(2 pi f_n t + phi_n),  phi_n uniform on [0, 2 pi).
/// Discretisations of [f_min, f_max] into N components:
///  - equal-area (eq. 3.17-3.23): band edges f_k with cumulative(f_k) - cumulative(f_min) =
///    k/N (cumulative(f_max) - cumulative(f_min)) (closed form for API, eq. 3.20), frequency at the
///    band middle f_n = (f_{n-1} + f_n)/2, a_n = sqrt(2 S(f_n) df_n) (nearly uniform amplitudes);
///  - uniform-period: periods T uniformly spaced between 1/f_max and 1/f_min (N + 1 band edges),
///    f_n = 1/T at the band middle period, df_n = band width in f, a_n = sqrt(2 S(f_n) df_n)
///    (the scheme used before; sparse at high frequency).
/// Random numbers: UniformStream (wave_realisation.hpp) seeded with seed + kWindSeedOffset, so the
/// wind phases of a case are independent of its wave phases for the same `seed`.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "coral/env/wind_spectrum.hpp"

namespace coral::env {

enum class WindDiscretisation { equal_area, uniform_period };
std::string to_string(WindDiscretisation d);                     ///< "equal-area", "uniform-period"
WindDiscretisation parse_wind_discretisation(std::string_view text);  ///< std::invalid_argument if unknown

inline constexpr std::uint64_t kWindSeedOffset = 0x9E3779B97F4A7C15ULL;

struct WindGridOptions {
  WindDiscretisation method = WindDiscretisation::equal_area;
  size_t n = 1000;          ///< components, >= 1
  double f_min = 1e-4;      ///< [Hz] > 0
  double f_max = 1.0;       ///< [Hz] > f_min (the cut-off)
  std::uint64_t seed = 1;   ///< the case seed (offset by kWindSeedOffset inside)
};

struct WindComponents {
  double mean_speed = 0.0;              ///< V(z) [m/s]
  std::vector<double> frequency;        ///< f_n [Hz], ascending
  std::vector<double> d_frequency;      ///< df_n [Hz]
  std::vector<double> amplitude;        ///< a_n [m/s]
  std::vector<double> phase;            ///< phi_n [rad]
  double variance() const;              ///< sum a_n^2 / 2 [(m/s)^2]
  size_t size() const { return frequency.size(); }
};

/// Components of `spectrum` about `mean_speed` [m/s] (std::invalid_argument on bad options).
WindComponents make_wind_components(const WindSpectrum& spectrum, double mean_speed, const WindGridOptions& options);

/// V(t_j), t_j = t0 + j dt, j < samples: direct sum, each component by a complex rotation
/// e^{i 2 pi f dt} re-seeded exactly every 512 samples (O(N samples), allocation-free inside).
std::vector<double> wind_speed_record(const WindComponents& c, double dt, size_t samples, double t0 = 0.0);
/// Same into an existing buffer of `samples` values.
void wind_speed_record(const WindComponents& c, double dt, double t0, std::span<double> out);

}  // namespace coral::env
