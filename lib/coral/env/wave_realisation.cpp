#include "coral/env/wave_realisation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "coral/env/airy.hpp"
#include "coral/env/gauss_legendre.hpp"

namespace coral::env {

std::string to_string(WaveGridMethod m) {
  switch (m) {
    case WaveGridMethod::record_length: return "record-length";
    case WaveGridMethod::equal_energy: return "equal-energy";
    case WaveGridMethod::jittered: return "jittered";
  }
  return "?";
}

WaveGridMethod parse_wave_grid_method(std::string_view text) {
  if (text == "record-length") return WaveGridMethod::record_length;
  if (text == "equal-energy") return WaveGridMethod::equal_energy;
  if (text == "jittered") return WaveGridMethod::jittered;
  throw std::invalid_argument("unknown wave grid method '" + std::string(text) +
                              "' (record-length, equal-energy, jittered)");
}

Complex WaveComponents::complex_amplitude(size_t n) const { return std::polar(amplitude[n], phase[n]); }

double WaveComponents::variance() const {
  double v = 0.0;
  for (double a : amplitude) v += 0.5 * a * a;
  return v;
}

double draw_direction(const DirectionalSpreading& spreading, double omega, double u) {
  const double theta0 = spreading.theta0();
  if (spreading.type() == SpreadingType::none) return theta0;
  constexpr int kPoints = 1025;
  const double s = spreading.s(omega);
  const double half = std::min(kPi, 12.0 / std::sqrt(s + 1.0));
  // cumulative of D on a uniform grid by the trapezoid rule; hot enough to keep on the stack
  std::array<double, kPoints> cum{};
  const double h = 2.0 * half / (kPoints - 1);
  // unnormalised cos^{2s}(x/2) (the normalisation cancels in the inverse CDF)
  auto shape = [s](double x) {
    const double c = std::cos(0.5 * x);
    return c > 0.0 ? std::exp(2.0 * s * std::log(c)) : 0.0;
  };
  double prev = shape(-half);
  for (int i = 1; i < kPoints; ++i) {
    const double d = shape(-half + i * h);
    cum[static_cast<size_t>(i)] = cum[static_cast<size_t>(i - 1)] + 0.5 * h * (prev + d);
    prev = d;
  }
  const double total = cum.back();
  if (!(total > 0.0)) return theta0;
  const double target = u * total;
  const auto it = std::upper_bound(cum.begin(), cum.end(), target);
  const size_t i = std::clamp<size_t>(static_cast<size_t>(it - cum.begin()), 1, kPoints - 1);
  const double c0 = cum[i - 1], c1 = cum[i];
  const double f = c1 > c0 ? (target - c0) / (c1 - c0) : 0.5;
  return theta0 - half + (static_cast<double>(i - 1) + f) * h;
}

std::vector<long> record_length_indices(double omega_min, double omega_max, double duration) {
  if (!(duration > 0.0)) throw std::invalid_argument("record-length grid: duration must be > 0 s");
  const double dw = kTwoPi / duration;
  const long lo = std::max(1L, static_cast<long>(std::ceil(omega_min / dw * (1.0 - 1e-9))));
  const long hi = static_cast<long>(std::floor(omega_max / dw * (1.0 + 1e-9)));
  if (hi < lo)
    throw std::invalid_argument("record-length grid: no multiple of d omega = 2 pi / duration = " + std::to_string(dw) +
                                " rad/s lies in [omega_min, omega_max]");
  std::vector<long> idx;
  idx.reserve(static_cast<size_t>(hi - lo + 1));
  for (long n = lo; n <= hi; ++n) idx.push_back(n);
  return idx;
}

namespace {

/// Energy of the spectrum above omega_min, int_{omega_min}^{omega} S, from a table of panel
/// integrals (2000 uniform panels, 20-point Gauss–Legendre each) plus a Gauss–Legendre integral
/// inside the panel: accurate to rounding for smooth spectra, and inverted by bisection + Newton.
class EnergyTable {
 public:
  EnergyTable(const WaveSpectrum& sp, double lo, double hi) : sp_(sp), lo_(lo), h_((hi - lo) / kPanels) {
    prefix_.resize(kPanels + 1, 0.0);
    for (size_t i = 0; i < kPanels; ++i) prefix_[i + 1] = prefix_[i] + local(lo_ + i * h_, lo_ + (i + 1) * h_);
  }
  double total() const { return prefix_.back(); }
  double energy(double w) const {
    const size_t i = panel(w);
    return prefix_[i] + local(lo_ + i * h_, w);
  }
  /// omega with energy(omega) = target, 0 <= target <= total().
  double invert(double target) const {
    const size_t i = std::clamp<size_t>(static_cast<size_t>(std::upper_bound(prefix_.begin(), prefix_.end(), target) -
                                                            prefix_.begin()), 1, kPanels) - 1;
    double a = lo_ + i * h_, b = a + h_, x = 0.5 * (a + b);
    for (int it = 0; it < 100; ++it) {
      const double f = prefix_[i] + local(lo_ + i * h_, x) - target;
      if (std::abs(f) <= 1e-15 * total()) break;
      (f > 0 ? b : a) = x;
      const double d = sp_.density(x);
      const double xn = d > 0 ? x - f / d : 0.5 * (a + b);
      x = (xn > a && xn < b) ? xn : 0.5 * (a + b);
      if (b - a < 1e-14 * b) break;
    }
    return x;
  }

 private:
  static constexpr size_t kPanels = 2000;
  size_t panel(double w) const {
    const double r = (w - lo_) / h_;
    return r <= 0 ? 0 : std::min(kPanels - 1, static_cast<size_t>(r));
  }
  double local(double a, double b) const {
    static const detail::GaussLegendre20 gl;
    double s = 0.0;
    for (int k = 0; k < detail::GaussLegendre20::kN; ++k)
      s += gl.w[static_cast<size_t>(k)] * sp_.density(0.5 * (a + b) + 0.5 * (b - a) * gl.x[static_cast<size_t>(k)]);
    return 0.5 * (b - a) * s;
  }
  const WaveSpectrum& sp_;
  double lo_, h_;
  std::vector<double> prefix_;
};

void check_options(const WaveGridOptions& o) {
  if (!(o.duration > 0.0)) throw std::invalid_argument("wave grid: duration must be > 0 s");
  if (!(o.omega_min > 0.0) || !(o.omega_max > o.omega_min))
    throw std::invalid_argument("wave grid: need 0 < omega_min < omega_max [rad/s]");
  if (o.method != WaveGridMethod::record_length && o.n == 0)
    throw std::invalid_argument("wave grid: " + to_string(o.method) + " needs n >= 1 components");
}

}  // namespace

WaveComponents make_wave_components(const WaveSpectrum& spectrum, const DirectionalSpreading& spreading,
                                    const WaveGridOptions& o, double depth, double g) {
  WaveComponents c;
  c.duration = o.duration;
  if (spectrum.is_none()) return c;
  UniformStream rng(o.seed);
  if (spectrum.is_regular()) {
    const auto line = spectrum.lines().front();
    c.omega = {line.omega};
    c.d_omega = {0.0};
    c.amplitude = {line.amplitude};
    c.phase = {kTwoPi * rng.next()};
    c.heading = {spreading.theta0()};
    c.wave_number = {wave_number(line.omega, depth, g)};
    if (o.duration > 0.0) {  // on the record-length grid when omega is a multiple of 2 pi / duration
      const double dw = kTwoPi / o.duration, m = line.omega / dw;
      if (std::abs(m - std::round(m)) < 1e-9 * m) {
        c.record_length = true;
        c.grid_step = dw;
        c.index = {std::lround(m)};
      }
    }
    return c;
  }
  check_options(o);
  // frequencies and bandwidths (jittered: bin edges now, frequencies after the draws)
  size_t n = 0;
  double e_band = 0.0;
  switch (o.method) {
    case WaveGridMethod::record_length: {
      c.record_length = true;
      c.grid_step = kTwoPi / o.duration;
      c.index = record_length_indices(o.omega_min, o.omega_max, o.duration);
      n = c.index.size();
      for (long k : c.index) {
        c.omega.push_back(static_cast<double>(k) * c.grid_step);
        c.d_omega.push_back(c.grid_step);
      }
      break;
    }
    case WaveGridMethod::equal_energy: {
      n = o.n;
      const EnergyTable table(spectrum, o.omega_min, o.omega_max);
      e_band = table.total();
      if (!(e_band > 0.0)) throw std::invalid_argument("equal-energy grid: the spectrum has no energy in [omega_min, omega_max]");
      std::vector<double> edge(n + 1);
      edge.front() = o.omega_min;
      edge.back() = o.omega_max;
      const double dn = static_cast<double>(n);
      for (size_t k = 1; k < n; ++k) edge[k] = table.invert(e_band * static_cast<double>(k) / dn);
      for (size_t k = 0; k < n; ++k) {
        c.omega.push_back(table.invert(e_band * (static_cast<double>(k) + 0.5) / dn));
        c.d_omega.push_back(edge[k + 1] - edge[k]);
      }
      break;
    }
    case WaveGridMethod::jittered: {
      n = o.n;
      const double w = (o.omega_max - o.omega_min) / static_cast<double>(n);
      c.omega.assign(n, 0.0);
      c.d_omega.assign(n, w);
      break;
    }
  }
  // random draws, in blocks: phases, amplitudes (Rayleigh), directions, jitter
  c.phase.resize(n);
  for (auto& p : c.phase) p = kTwoPi * rng.next();
  std::vector<double> u_amp, u_dir, u_jit;
  if (o.rayleigh_amplitudes) {
    u_amp.resize(n);
    for (auto& u : u_amp) u = rng.next();
  }
  if (spreading.type() != SpreadingType::none) {
    u_dir.resize(n);
    for (auto& u : u_dir) u = rng.next();
  }
  if (o.method == WaveGridMethod::jittered) {
    u_jit.resize(n);
    for (auto& u : u_jit) u = rng.next();
    for (size_t k = 0; k < n; ++k) c.omega[k] = o.omega_min + (static_cast<double>(k) + u_jit[k]) * c.d_omega[k];
  }
  c.amplitude.resize(n);
  c.heading.resize(n);
  c.wave_number.resize(n);
  for (size_t k = 0; k < n; ++k) {
    // mean square a^2 = 2 S d omega (equal-energy: 2 E_band / n)
    const double mean_square = o.method == WaveGridMethod::equal_energy ? 2.0 * e_band / static_cast<double>(n)
                                                                         : 2.0 * spectrum.density(c.omega[k]) * c.d_omega[k];
    // Rayleigh: a = sqrt(-mean_square ln U), U in (0, 1], so a^2 is exponential with that mean
    c.amplitude[k] = o.rayleigh_amplitudes ? std::sqrt(-mean_square * std::log(1.0 - u_amp[k])) : std::sqrt(mean_square);
    c.heading[k] = u_dir.empty() ? spreading.theta0() : draw_direction(spreading, c.omega[k], u_dir[k]);
    c.wave_number[k] = wave_number(c.omega[k], depth, g);
  }
  return c;
}

}  // namespace coral::env
