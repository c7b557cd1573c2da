#pragma once
/// Short-term statistics of a linear (Gaussian, zero-mean) response from its one-sided spectrum.
///   m_n = int omega^n S d omega (trapezoid on the given grid),  sigma = sqrt(m0),
///   significant amplitude 2 sigma, significant double amplitude (height) 4 sigma,
///   Tz = 2 pi sqrt(m0/m2),  Tm01 = 2 pi m0/m1,  epsilon = sqrt(1 - m2^2/(m0 m4))
///   (Cartwright & Longuet-Higgins 1956), and the Rayleigh most probable maximum in a duration D:
///   N = D / Tz cycles, MPM = sigma sqrt(2 ln N) (Ochi 1998, ch. 8, narrow-band limit).
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace coral::post {

constexpr double kDefaultStormDuration = 10800.0;  ///< 3 hours [s]

/// Statistics of one response channel; u = the response's unit (m, rad, N, ...).
struct ResponseStatistics {
  double m0 = 0.0;     ///< [u^2]
  double m1 = 0.0;     ///< [u^2 rad/s]
  double m2 = 0.0;     ///< [u^2 (rad/s)^2]
  double m4 = 0.0;     ///< [u^2 (rad/s)^4]
  double sigma = 0.0;  ///< standard deviation sqrt(m0) [u]
  double significant_amplitude = 0.0;         ///< 2 sigma [u]
  double significant_double_amplitude = 0.0;  ///< 4 sigma [u]
  double tz = 0.0;     ///< zero-up-crossing period [s]; NaN when m0 = 0 or m2 = 0
  double tm01 = 0.0;   ///< mean period [s]; NaN when m0 = 0 or m1 = 0
  double tp = 0.0;     ///< period of the spectral peak (grid point) [s]; NaN when S = 0 everywhere
  double bandwidth = 0.0;  ///< epsilon in [0, 1] (rounding below 0 set to 0); NaN when m0 or m4 is 0
  double duration = kDefaultStormDuration;  ///< D [s]
  double cycles = 0.0;  ///< N = D / Tz [-] (0 when Tz is undefined)
  double mpm = 0.0;     ///< most probable maximum [u]; 0 when m0 = 0; NaN when N < 1 (incl. m2 = 0)
};

/// One named statistic for tables/logs: name (snake_case, the field name), unit, value.
struct NamedStatistic {
  std::string name;
  std::string unit;  ///< "u", "u^2", "u^2 (rad/s)^2", "s", "-": u = the channel's unit
  double value;
};
std::vector<NamedStatistic> named_values(const ResponseStatistics& stats);

/// Rayleigh MPM sigma sqrt(2 ln(D/Tz)) [u]; NaN when D/Tz < 1 or Tz not finite and > 0; 0 if sigma = 0.
double rayleigh_mpm(double sigma, double tz, double duration = kDefaultStormDuration);

/// Statistics of the response spectrum S(omega) [u^2 s/rad] sampled on an ascending omega grid
/// [rad/s] (trapezoid). duration > 0 [s]. std::invalid_argument on size mismatch, < 2 points,
/// non-ascending grid or negative/non-finite S.
ResponseStatistics response_statistics(std::span<const double> omega, std::span<const double> s,
                                       double duration = kDefaultStormDuration);

}  // namespace coral::post
