#pragma once
/// Brute-force time-domain reference for verification tests: a 1-DOF oscillator
///   m x'' + b1 x' + b2 |x'| x' + k x = F(t),
///   F(t) = sum_n |H_F(omega_n)| a_n cos(omega_n t + phi_n + arg H_F(omega_n)),
/// driven by a random-phase sea: omega_n = n d_omega (d_omega = 2 pi / duration) inside
/// [omega_min, omega_max], a_n = sqrt(2 S(omega_n) d_omega) (or Rayleigh-distributed amplitudes
/// with the same mean square when random_amplitudes is set), phases phi_n uniform in [0, 2 pi)
/// from std::mt19937_64(seed). Classical RK4 with the force evaluated exactly at the half steps.
///
/// The run simulates `transient + duration` seconds from rest and returns statistics over the last
/// `duration` seconds, i.e. over exactly one period of the force record. For a linear system
/// (b2 = 0) the steady response variance over one period is then phase-independent (Parseval):
/// with deterministic amplitudes it equals sum_n |H_x(omega_n)|^2 S(omega_n) d_omega up to the
/// decayed transient and the RK4 error; the seed only matters through the transient. With
/// random_amplitudes the estimate scatters like a real Gaussian record:
/// Var(sigma_hat^2) = sum_n (|H_x|^2 S d_omega)_n^2 (see discrete_variance_rel_std()).
///
/// Speed: the force is built once on the half-step grid by rotating phasors
/// z_n <- z_n exp(i omega_n dt/2) (re-seeded with exact cos/sin every 2048 samples), so a 3-hour
/// record costs n_components x 2 x duration/dt complex multiplications and no cos calls in the loop.
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

#include "coral/env/wave_spectrum.hpp"

namespace coral::test {

struct Oscillator1Dof {
  double mass = 1.0;  ///< [kg]
  double b1 = 0.0;    ///< linear damping [N s/m]
  double b2 = 0.0;    ///< quadratic damping [N s^2/m^2]
  double k = 1.0;     ///< stiffness [N/m]
};

struct RandomSeaSettings {
  double duration = 10800.0;  ///< statistics window = record period [s]; d_omega = 2 pi / duration
  double transient = 600.0;   ///< simulated before the window and discarded [s]
  double dt = 0.1;            ///< RK4 step [s] (<< natural period; omega_max dt < pi)
  double omega_min = 0.2;     ///< [rad/s]
  double omega_max = 2.5;     ///< [rad/s]
  std::uint64_t seed = 1;
  bool random_amplitudes = false;  ///< Rayleigh amplitudes instead of sqrt(2 S d_omega)
};

struct RandomSeaResult {
  double sigma_x = 0.0;  ///< standard deviation of x over the window [m]
  double sigma_v = 0.0;  ///< standard deviation of x' [m/s]
  double mean_x = 0.0;   ///< [m]
  double sigma_f = 0.0;  ///< standard deviation of F over the window [N]
  size_t components = 0;
  size_t steps = 0;      ///< RK4 steps in total
};

/// Discrete record-length grid omega_n = n 2 pi / duration inside [omega_min, omega_max].
inline std::vector<double> record_length_grid(const RandomSeaSettings& s) {
  const double dw = 2.0 * 3.14159265358979323846 / s.duration;
  std::vector<double> w;
  for (long n = static_cast<long>(std::ceil(s.omega_min / dw)); n * dw <= s.omega_max; ++n)
    if (n > 0) w.push_back(n * dw);
  return w;
}

/// Runs the simulation. `excitation(omega)` returns the complex force per unit wave amplitude [N/m].
template <class Excitation>
RandomSeaResult simulate_random_sea_1dof(const Oscillator1Dof& osc, Excitation&& excitation,
                                         const env::WaveSpectrum& spectrum, const RandomSeaSettings& set) {
  if (!(set.dt > 0.0) || !(set.duration > 0.0) || !(set.transient >= 0.0) || !(osc.mass > 0.0))
    throw std::invalid_argument("simulate_random_sea_1dof: bad settings");
  const double dw = 2.0 * 3.14159265358979323846 / set.duration;
  const std::vector<double> w = record_length_grid(set);
  const size_t nc = w.size();
  std::mt19937_64 rng(set.seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::vector<double> amp(nc), ph(nc), re(nc), im(nc), cr(nc), ci(nc);
  for (size_t n = 0; n < nc; ++n) {
    const std::complex<double> h = excitation(w[n]);
    double a2 = 2.0 * spectrum.density(w[n]) * dw;
    if (set.random_amplitudes) a2 *= -std::log(1.0 - uni(rng));  // exponential mean-square factor
    amp[n] = std::abs(h) * std::sqrt(a2);
    ph[n] = 2.0 * 3.14159265358979323846 * uni(rng) + std::arg(h);
    cr[n] = std::cos(0.5 * w[n] * set.dt);
    ci[n] = std::sin(0.5 * w[n] * set.dt);
  }
  const size_t n_window = static_cast<size_t>(std::llround(set.duration / set.dt));
  const size_t n_skip = static_cast<size_t>(std::llround(set.transient / set.dt));
  const size_t steps = n_skip + n_window;
  const size_t n_half = 2 * steps + 1;  // force samples at t = j dt/2
  std::vector<double> force(n_half);
  for (size_t j = 0; j < n_half; ++j) {
    if (j % 2048 == 0) {
      const double t = 0.5 * set.dt * static_cast<double>(j);
      for (size_t n = 0; n < nc; ++n) {
        re[n] = amp[n] * std::cos(w[n] * t + ph[n]);
        im[n] = amp[n] * std::sin(w[n] * t + ph[n]);
      }
    }
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    size_t n = 0;
    for (; n + 4 <= nc; n += 4) {
      s0 += re[n];
      s1 += re[n + 1];
      s2 += re[n + 2];
      s3 += re[n + 3];
      for (size_t q = n; q < n + 4; ++q) {
        const double r = re[q] * cr[q] - im[q] * ci[q];
        im[q] = re[q] * ci[q] + im[q] * cr[q];
        re[q] = r;
      }
    }
    for (; n < nc; ++n) {
      s0 += re[n];
      const double r = re[n] * cr[n] - im[n] * ci[n];
      im[n] = re[n] * ci[n] + im[n] * cr[n];
      re[n] = r;
    }
    force[j] = (s0 + s1) + (s2 + s3);
  }
  auto acc = [&](double f, double x, double v) {
    return (f - osc.b1 * v - osc.b2 * std::abs(v) * v - osc.k * x) / osc.mass;
  };
  double x = 0.0, v = 0.0, sx = 0.0, sxx = 0.0, sv = 0.0, svv = 0.0, sf = 0.0, sff = 0.0;
  const double h = set.dt;
  for (size_t i = 0; i < steps; ++i) {
    if (i >= n_skip) {
      const double f = force[2 * i];
      sx += x, sxx += x * x, sv += v, svv += v * v, sf += f, sff += f * f;
    }
    const double f0 = force[2 * i], f1 = force[2 * i + 1], f2 = force[2 * i + 2];
    const double k1x = v, k1v = acc(f0, x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acc(f1, x + 0.5 * h * k1x, k2x);
    const double k3x = v + 0.5 * h * k2v, k3v = acc(f1, x + 0.5 * h * k2x, k3x);
    const double k4x = v + h * k3v, k4v = acc(f2, x + h * k3x, k4x);
    x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    if (!std::isfinite(x)) throw std::runtime_error("simulate_random_sea_1dof: diverged (dt too large?)");
  }
  RandomSeaResult r;
  const double nw = static_cast<double>(n_window);
  r.mean_x = sx / nw;
  r.sigma_x = std::sqrt(std::max(0.0, sxx / nw - r.mean_x * r.mean_x));
  r.sigma_v = std::sqrt(std::max(0.0, svv / nw - (sv / nw) * (sv / nw)));
  r.sigma_f = std::sqrt(std::max(0.0, sff / nw - (sf / nw) * (sf / nw)));
  r.components = nc;
  r.steps = steps;
  return r;
}

/// Linear (b2 = 0) response transfer function H_x = H_F / (k - m omega^2 + i b1 omega) [m/m].
template <class Excitation>
std::complex<double> displacement_rao(const Oscillator1Dof& osc, Excitation&& excitation, double omega) {
  return excitation(omega) / std::complex<double>(osc.k - osc.mass * omega * omega, osc.b1 * omega);
}

/// sum_n |H_x(omega_n)|^2 S(omega_n) d_omega on the record-length grid: the variance the b2 = 0
/// simulation reproduces with deterministic amplitudes [m^2].
template <class Excitation>
double discrete_variance(const Oscillator1Dof& osc, Excitation&& excitation, const env::WaveSpectrum& spectrum,
                         const RandomSeaSettings& set) {
  const double dw = 2.0 * 3.14159265358979323846 / set.duration;
  double s = 0.0;
  for (double w : record_length_grid(set)) s += std::norm(displacement_rao(osc, excitation, w)) * spectrum.density(w) * dw;
  return s;
}

/// Relative standard deviation of the variance estimate with random_amplitudes:
/// sqrt(sum c_n^2) / sum c_n, c_n = |H_x|^2 S d_omega (exponential mean squares). The relative
/// standard error of sigma_x is half of it.
template <class Excitation>
double discrete_variance_rel_std(const Oscillator1Dof& osc, Excitation&& excitation,
                                 const env::WaveSpectrum& spectrum, const RandomSeaSettings& set) {
  const double dw = 2.0 * 3.14159265358979323846 / set.duration;
  double s = 0.0, s2 = 0.0;
  for (double w : record_length_grid(set)) {
    const double c = std::norm(displacement_rao(osc, excitation, w)) * spectrum.density(w) * dw;
    s += c;
    s2 += c * c;
  }
  return std::sqrt(s2) / s;
}

}  // namespace coral::test
