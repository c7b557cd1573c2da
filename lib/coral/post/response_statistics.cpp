#include "coral/post/response_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "coral/env/spectral_moments.hpp"

namespace coral::post {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

double rayleigh_mpm(double sigma, double tz, double duration) {
  if (!(sigma >= 0.0)) throw std::invalid_argument("rayleigh_mpm: sigma must be >= 0");
  if (!(duration > 0.0)) throw std::invalid_argument("rayleigh_mpm: duration must be > 0");
  if (sigma == 0.0) return 0.0;
  if (!(tz > 0.0) || !std::isfinite(tz)) return kNaN;
  const double n = duration / tz;
  if (n < 1.0) return kNaN;
  return sigma * std::sqrt(2.0 * std::log(n));
}

ResponseStatistics response_statistics(std::span<const double> omega, std::span<const double> s, double duration) {
  if (!(duration > 0.0)) throw std::invalid_argument("response_statistics: duration must be > 0");
  for (double v : s)
    if (!(v >= 0.0) || !std::isfinite(v))
      throw std::invalid_argument("response_statistics: spectrum values must be finite and >= 0");
  const env::SpectralMoments m = env::spectral_moments(omega, s);
  ResponseStatistics r;
  r.m0 = m.m0;
  r.m1 = m.m1;
  r.m2 = m.m2;
  r.m4 = m.m4;
  r.sigma = std::sqrt(m.m0);
  r.significant_amplitude = 2.0 * r.sigma;
  r.significant_double_amplitude = 4.0 * r.sigma;
  r.tz = m.tz;
  r.tm01 = m.tm01;
  r.tp = m.tp;
  r.bandwidth = (m.m0 > 0.0 && m.m4 > 0.0) ? std::sqrt(std::max(0.0, 1.0 - m.m2 * m.m2 / (m.m0 * m.m4))) : kNaN;
  r.duration = duration;
  r.cycles = std::isfinite(m.tz) ? duration / m.tz : 0.0;
  r.mpm = rayleigh_mpm(r.sigma, m.tz, duration);
  return r;
}

std::vector<NamedStatistic> named_values(const ResponseStatistics& r) {
  return {{"m0", "u^2", r.m0},
          {"m1", "u^2 rad/s", r.m1},
          {"m2", "u^2 (rad/s)^2", r.m2},
          {"m4", "u^2 (rad/s)^4", r.m4},
          {"sigma", "u", r.sigma},
          {"significant_amplitude", "u", r.significant_amplitude},
          {"significant_double_amplitude", "u", r.significant_double_amplitude},
          {"tz", "s", r.tz},
          {"tm01", "s", r.tm01},
          {"tp", "s", r.tp},
          {"bandwidth", "-", r.bandwidth},
          {"duration", "s", r.duration},
          {"cycles", "-", r.cycles},
          {"mpm", "u", r.mpm}};
}

}  // namespace coral::post
