#include "coral/env/wind_realisation.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

#include "coral/env/gauss_legendre.hpp"
#include "coral/env/wave_realisation.hpp"

namespace coral::env {

std::string to_string(WindDiscretisation d) { return d == WindDiscretisation::equal_area ? "equal-area" : "uniform-period"; }

WindDiscretisation parse_wind_discretisation(std::string_view text) {
  if (text == "equal-area") return WindDiscretisation::equal_area;
  if (text == "uniform-period") return WindDiscretisation::uniform_period;
  throw std::invalid_argument("unknown wind discretisation '" + std::string(text) + "' (equal-area, uniform-period)");
}

double WindComponents::variance() const {
  double v = 0.0;
  for (double a : amplitude) v += 0.5 * a * a;
  return v;
}

namespace {
/// int_a^b S(f) df by 20-point Gauss–Legendre in u = ln f.
double band_area(const WindSpectrum& sp, double a, double b) {
  static const detail::GaussLegendre20 gl;
  const double ua = std::log(a), ub = std::log(b);
  double sum = 0.0;
  for (int i = 0; i < detail::GaussLegendre20::kN; ++i) {
    const double f = std::exp(0.5 * (ua + ub) + 0.5 * (ub - ua) * gl.x[static_cast<size_t>(i)]);
    sum += gl.w[static_cast<size_t>(i)] * sp.density_hz(f) * f;
  }
  return 0.5 * (ub - ua) * sum;
}
}  // namespace

WindComponents make_wind_components(const WindSpectrum& sp, double mean_speed, const WindGridOptions& o) {
  if (o.n == 0) throw std::invalid_argument("wind components: n must be >= 1");
  if (!(o.f_min > 0.0) || !(o.f_max > o.f_min)) throw std::invalid_argument("wind components: need 0 < f_min < f_max [Hz]");
  WindComponents c;
  c.mean_speed = mean_speed;
  const size_t n = o.n;
  std::vector<double> edge(n + 1);
  if (o.method == WindDiscretisation::equal_area) {
    const double a0 = sp.cumulative_hz(o.f_min), a1 = sp.cumulative_hz(o.f_max);
    edge.front() = o.f_min;
    edge.back() = o.f_max;
    const double d_area = (a1 - a0) / static_cast<double>(n);
    for (size_t k = 1; k < n; ++k) {
      if (sp.type() == WindSpectrumType::api) {  // closed form (eq. 3.20)
        edge[k] = sp.inverse_cumulative_hz(a0 + d_area * static_cast<double>(k), edge[k - 1], o.f_max);
        continue;
      }
      // next edge from the previous one: area(edge[k-1], x) = d_area by safeguarded Newton, the band
      // area by 20-point Gauss–Legendre in ln f (S is smooth and slowly varying inside one band)
      const double a = edge[k - 1];
      double lo = a, hi = o.f_max, x = std::min(o.f_max, a + d_area / std::max(sp.density_hz(a), 1e-300));
      for (int it = 0; it < 100; ++it) {
        const double g = band_area(sp, a, x) - d_area;
        if (std::abs(g) <= 1e-13 * d_area) break;
        (g > 0 ? hi : lo) = x;
        const double xn = x - g / sp.density_hz(x);
        x = (xn > lo && xn < hi) ? xn : 0.5 * (lo + hi);
        if (hi - lo <= 1e-15 * hi) break;
      }
      edge[k] = x;
    }
  } else {
    const double t_lo = 1.0 / o.f_max, t_hi = 1.0 / o.f_min;  // edges ascending in f: periods descending
    for (size_t k = 0; k <= n; ++k) edge[k] = 1.0 / (t_hi - (t_hi - t_lo) * static_cast<double>(k) / static_cast<double>(n));
    edge.front() = o.f_min;
    edge.back() = o.f_max;
  }
  c.frequency.resize(n);
  c.d_frequency.resize(n);
  c.amplitude.resize(n);
  for (size_t k = 0; k < n; ++k) {
    const double f = o.method == WindDiscretisation::equal_area ? 0.5 * (edge[k] + edge[k + 1])
                                                                  : 2.0 / (1.0 / edge[k] + 1.0 / edge[k + 1]);
    c.frequency[k] = f;
    c.d_frequency[k] = edge[k + 1] - edge[k];
    c.amplitude[k] = std::sqrt(2.0 * sp.density_hz(f) * c.d_frequency[k]);
  }
  UniformStream rng(o.seed + kWindSeedOffset);
  c.phase.resize(n);
  for (auto& p : c.phase) p = kTwoPi * rng.next();
  return c;
}

void wind_speed_record(const WindComponents& c, double dt, double t0, std::span<double> out) {
  std::fill(out.begin(), out.end(), c.mean_speed);
  constexpr size_t kReseed = 512;
  for (size_t k = 0; k < c.size(); ++k) {
    const double w = kTwoPi * c.frequency[k];
    const double sr = std::cos(w * dt), si = std::sin(w * dt);
    for (size_t j0 = 0; j0 < out.size(); j0 += kReseed) {
      const double ph = w * (t0 + static_cast<double>(j0) * dt) + c.phase[k];
      double zr = c.amplitude[k] * std::cos(ph), zi = c.amplitude[k] * std::sin(ph);
      const size_t j1 = std::min(out.size(), j0 + kReseed);
      for (size_t j = j0; j < j1; ++j) {  // z <- z e^{i w dt} in real arithmetic (no __muldc3)
        out[j] += zr;
        const double t = zr * sr - zi * si;
        zi = zr * si + zi * sr;
        zr = t;
      }
    }
  }
}

std::vector<double> wind_speed_record(const WindComponents& c, double dt, size_t samples, double t0) {
  if (!(dt > 0.0)) throw std::invalid_argument("wind record: dt must be > 0 s");
  std::vector<double> v(samples);
  wind_speed_record(c, dt, t0, v);
  return v;
}

}  // namespace coral::env
