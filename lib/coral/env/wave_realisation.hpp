#pragma once
/// Seeded, reproducible discretisation of an irregular (directional) sea into harmonic
/// components: eta(x, y, t) = sum_n a_n cos(omega_n t - k_n (x cos beta_n + y sin beta_n) + phi_n),
/// i.e. eta = Re{sum_n A_n e^{i omega_n t}} at the origin with A_n = a_n e^{i phi_n} (DESIGN.md
/// harmonic convention). coral-env, coral-qtf and coral-sim build the same realisation from the
/// same case keys (`analysis.time.wave_grid`, `analysis.time.seed`) through make_wave_components.
///
/// Grids: record-length (default): omega_n = n d omega, d omega = 2 pi / duration, for all n with
/// omega_min <= omega_n <= omega_max — the record does not repeat within its duration and every
/// first- and second-order sum is an inverse FFT; equal-energy: n components each holding m0/n of
/// the spectrum between omega_min and omega_max, at the energy midpoints; jittered: n uniform bins
/// with a random frequency inside each. Amplitudes a_n = sqrt(2 S(omega_n) d omega_n), or Rayleigh
/// distributed with that mean square (option). Directions: single summation — one direction per
/// component, drawn from the spreading function at that frequency.
/// Random numbers: std::mt19937_64 seeded with `seed`; draws in the order phases, then (if
/// enabled) amplitudes, then directions, then jitter, one per component in increasing frequency.
#include <cstdint>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "coral/core/types.hpp"

#include "coral/env/spreading.hpp"
#include "coral/env/wave_spectrum.hpp"

namespace coral::env {

enum class WaveGridMethod { record_length, equal_energy, jittered };
std::string to_string(WaveGridMethod m);  ///< "record-length", "equal-energy", "jittered"
WaveGridMethod parse_wave_grid_method(std::string_view text);  ///< std::invalid_argument if unknown

struct WaveGridOptions {
  WaveGridMethod method = WaveGridMethod::record_length;
  double omega_min = 0.2;     ///< [rad/s]
  double omega_max = 2.5;     ///< [rad/s]
  double duration = 10800.0;  ///< [s] record length (sets d omega for record-length grids)
  size_t n = 0;               ///< components (equal-energy, jittered)
  bool rayleigh_amplitudes = false;
  std::uint64_t seed = 1;
};

/// The discrete sea. All vectors have one entry per component, in increasing omega.
struct WaveComponents {
  std::vector<double> omega;      ///< [rad/s]
  std::vector<double> d_omega;    ///< bandwidth of each component [rad/s]
  std::vector<double> amplitude;  ///< a_n [m]
  std::vector<double> phase;      ///< phi_n [rad]
  std::vector<double> heading;    ///< beta_n, direction of propagation [rad]
  std::vector<double> wave_number;///< k_n [rad/m] (finite depth)
  bool record_length = false;     ///< omega_n = index[n] * d omega exactly
  std::vector<long> index;        ///< record-length grid: omega_n / d omega
  double grid_step = 0.0;         ///< record-length: d omega = 2 pi / duration [rad/s]
  double duration = 0.0;          ///< [s]
  /// Complex amplitude A_n = a_n e^{i phi_n} at the origin.
  Complex complex_amplitude(size_t n) const;
  size_t size() const { return omega.size(); }
  bool empty() const { return omega.empty(); }
  /// Variance of the discrete sea sum a_n^2 / 2 [m^2] (= m0 of the realisation at the origin).
  double variance() const;
};

/// Uniform random numbers in [0, 1) from a std::mt19937_64 stream: u = (x >> 11) 2^-53, so the
/// sequence for a seed is the same on every platform (std::uniform_real_distribution is not
/// specified bit for bit). Shared by the wave and wind realisations.
class UniformStream {
 public:
  explicit UniformStream(std::uint64_t seed) : engine_(seed) {}
  double next() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
 private:
  std::mt19937_64 engine_;
};

/// Direction drawn from the spreading at omega for a uniform number u in [0, 1): inverse of the
/// cumulative of D(theta; omega) tabulated on 1025 points over theta0 +- min(pi, 12 / sqrt(s + 1))
/// (trapezoid, linear inverse). none: theta0.
double draw_direction(const DirectionalSpreading& spreading, double omega, double u);

/// Record-length grid indices: all n with omega_min <= n 2pi/duration <= omega_max (1e-9 relative
/// slack at both ends). std::invalid_argument when the range holds no grid frequency.
std::vector<long> record_length_indices(double omega_min, double omega_max, double duration);

/// Builds the components of `spectrum` (regular: one component, phase from the seed) with the
/// spreading (none: all along `heading`) in water of `depth` [m] (<= 0 or inf: infinite depth).
/// A calm sea (none) gives no components. Equal-energy splits the energy between omega_min and
/// omega_max: band edges at cumulative = E_lo + k (E_hi - E_lo) / n, component at the energy
/// midpoint of its band, a_n = sqrt(2 (E_hi - E_lo) / n). std::invalid_argument on bad options
/// (duration <= 0, omega_max <= omega_min, n = 0 for equal-energy/jittered, empty grid).
WaveComponents make_wave_components(const WaveSpectrum& spectrum, const DirectionalSpreading& spreading,
                                    const WaveGridOptions& options, double depth, double g = kStandardGravity);

}  // namespace coral::env
