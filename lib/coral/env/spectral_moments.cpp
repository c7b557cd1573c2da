#include "coral/env/spectral_moments.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "coral/core/types.hpp"

namespace coral::env {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void derive_periods(SpectralMoments& m) {
  m.hs = 4.0 * std::sqrt(m.m0);
  m.tz = (m.m0 > 0.0 && m.m2 > 0.0) ? kTwoPi * std::sqrt(m.m0 / m.m2) : kNaN;
  m.tm01 = (m.m0 > 0.0 && m.m1 > 0.0) ? kTwoPi * m.m0 / m.m1 : kNaN;
}
}  // namespace

SpectralMoments spectral_moments(const WaveSpectrum& sp) {
  SpectralMoments m;
  m.m0 = sp.moment(0);
  m.m1 = sp.moment(1);
  m.m2 = sp.moment(2);
  m.m4 = sp.moment(4);
  derive_periods(m);
  m.tp = sp.is_none() ? kNaN : sp.tp();
  return m;
}

double sampled_moment(std::span<const double> w, std::span<const double> s, int n) {
  if (w.size() != s.size()) throw std::invalid_argument("sampled_moment: omega and S differ in length");
  double sum = 0.0, prev = 0.0;
  for (size_t i = 0; i < w.size(); ++i) {
    const double v = s[i] == 0.0 ? 0.0 : (n == 0 ? s[i] : std::pow(w[i], n) * s[i]);
    if (i > 0) sum += 0.5 * (v + prev) * (w[i] - w[i - 1]);
    prev = v;
  }
  return sum;
}

SpectralMoments spectral_moments(std::span<const double> w, std::span<const double> s) {
  if (w.size() != s.size()) throw std::invalid_argument("spectral_moments: omega and S differ in length");
  if (w.size() < 2) throw std::invalid_argument("spectral_moments: needs at least 2 samples");
  for (size_t i = 1; i < w.size(); ++i)
    if (!(w[i] > w[i - 1])) throw std::invalid_argument("spectral_moments: omega must be strictly ascending");
  SpectralMoments m;
  m.m0 = sampled_moment(w, s, 0);
  m.m1 = sampled_moment(w, s, 1);
  m.m2 = sampled_moment(w, s, 2);
  m.m4 = sampled_moment(w, s, 4);
  derive_periods(m);
  size_t imax = 0;
  for (size_t i = 1; i < s.size(); ++i)
    if (s[i] > s[imax]) imax = i;
  m.tp = s[imax] > 0.0 ? (w[imax] > 0.0 ? kTwoPi / w[imax] : std::numeric_limits<double>::infinity()) : kNaN;
  return m;
}

}  // namespace coral::env
