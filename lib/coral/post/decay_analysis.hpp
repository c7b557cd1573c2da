#pragma once
/// Free-decay analysis: natural period and damping from a decaying oscillation x(t) about an
/// equilibrium x_e (one DOF of a free-decay test, or any record of the same kind).
///
/// Zero crossings of x - x_e are located by the cubic through the four samples around each sign
/// change (linear interpolation at the record ends). Between two successive crossings lies one
/// extreme (peak or trough, refined by a parabola through three samples); the first extreme is the
/// largest |x - x_e| before the first crossing (the release point of a test started from rest).
/// Successive extremes alternate in sign: E_0, E_1, E_2, ... (amplitudes a_j = |E_j - x_e|).
///
/// Per cycle j (extreme j to extreme j+2, one full oscillation; peak-to-peak for a peak, trough-to-
/// trough for a trough, so there are about two overlapping cycles per period):
///   period        T_j = c_{j+2} - c_j, the crossings following E_j and E_{j+2}   [s]
///   log decrement delta_j = ln(a_j / a_{j+2})                                   [-]
///   damping ratio zeta_j  = delta_j / sqrt(4 pi^2 + delta_j^2)                  [-]
///   amplitude     A_j     = (a_j + a_{j+2}) / 2                                 [u]
/// For the linear oscillator x'' + 2 zeta w_n x' + w_n^2 x = 0 the extremes are exactly T_d/2
/// apart with a_{j+2}/a_j = exp(-2 pi zeta / sqrt(1 - zeta^2)), so zeta_j = zeta exactly and
/// T_j = T_d = T_n / sqrt(1 - zeta^2) (e.g. Chakrabarti 1994, §2; Journee & Massie 2001, §6.4).
///
/// Amplitude dependence (equivalent linearisation, equal dissipated energy per cycle):
///   x'' + p1 x' + p2 |x'| x' + w_n^2 x = 0   =>   zeta(A) = zeta_1 + zeta_2 A,
///   zeta_1 = p1 / (2 w_n),   zeta_2 = 4 p2 / (3 pi)   (b_eq = b1 + 8/(3 pi) w A b2),
/// so p1 = 2 w_n zeta_1 [1/s] and p2 = 3 pi zeta_2 / 4 [1/u] are the linear and quadratic damping
/// coefficients per unit (total: structural + added) inertia; multiplied by that inertia they give
/// the B1 [N s/m] and B2 [N s^2/m^2] (rotations: N m s/rad, N m s^2/rad^2) of a Morison-type or
/// empirical damping model. For pure quadratic damping the averaged amplitude obeys
///   1/a(t) = 1/a_0 + (4/(3 pi)) p2 w_n t,   i.e. 1/a_{j+2} - 1/a_j = 8 p2 / 3 per cycle.
/// zeta_1, zeta_2 are the least-squares line through the (A_j, zeta_j) of the cycles used;
/// w_n = (2 pi / T_mean) / sqrt(1 - zeta_mean^2).
///
/// Equilibrium: given, or estimated from the record: the mean of the last 10 % of the samples,
/// refined twice by the median over successive extreme triples of Aitken's value
///   x_e = (E_0 E_2 - E_1^2) / (E_0 + E_2 - 2 E_1)   (exact for a linear, geometric decay).
#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace coral::post {

struct DecayOptions {
  double equilibrium = std::numeric_limits<double>::quiet_NaN();  ///< x_e [u]; NaN: estimate
  size_t skip_cycles = 0;           ///< leading cycles not used in the means and the fit
  size_t max_cycles = 0;            ///< at most this many cycles used (0: all)
  double min_amplitude_ratio = 0.01;  ///< extremes below this fraction of the largest end the analysis
  double t0 = 0.0;                  ///< time of the first sample [s]
  /// Remove a slow drift of the oscillation centre (e.g. the surge mode in a pitch decay of a
  /// coupled hull): y <- y - MA_T(y) three times, MA_T the centred moving average over one period T
  /// of the first pass (held inside the record at its ends). A slow mode of frequency W keeps the
  /// fraction (1 - sinc(W T / 2))^3 of its amplitude; the decaying oscillation itself changes by
  /// O((2 pi zeta)^2) of its amplitude, alternating between peaks and troughs.
  bool drift_correction = false;
};

struct DecayExtreme {
  double time = 0.0;   ///< [s]
  double value = 0.0;  ///< E_j - x_e [u] (signed)
};

struct DecayCycle {
  int polarity = 1;            ///< +1 peak to peak, -1 trough to trough
  double t_start = 0.0;        ///< time of E_j [s]
  double t_end = 0.0;          ///< time of E_{j+2} [s]
  double period = 0.0;         ///< T_j [s]
  double amplitude_start = 0.0, amplitude_end = 0.0;  ///< a_j, a_{j+2} [u]
  double amplitude = 0.0;      ///< A_j [u]
  double log_decrement = 0.0;  ///< delta_j [-]
  double damping_ratio = 0.0;  ///< zeta_j [-]
  bool used = false;           ///< counted in the means and the fit
};

struct DecayResult {
  double equilibrium = 0.0;          ///< x_e [u]
  std::vector<double> crossings;     ///< zero-crossing times of x - x_e [s]
  std::vector<DecayExtreme> extrema; ///< E_0, E_1, ...
  std::vector<DecayCycle> cycles;
  size_t cycles_used = 0;
  double period = 0.0;               ///< mean damped period T_d of the cycles used [s] (NaN if none)
  double period_std = 0.0;           ///< standard deviation of T_j [s]
  double undamped_period = 0.0;      ///< T_d sqrt(1 - zeta^2) [s]
  double damping_ratio = 0.0;        ///< mean zeta_j [-]
  double damping_std = 0.0;          ///< standard deviation of zeta_j [-]
  double omega_n = 0.0;              ///< [rad/s]
  bool fit_ok = false;               ///< zeta(A) line fitted (>= 3 cycles with distinct amplitudes)
  double zeta1 = 0.0, zeta2 = 0.0;   ///< zeta(A) = zeta1 + zeta2 A  [-], [1/u]
  double fit_r2 = 0.0;               ///< R^2 of the zeta(A) line [-]
  double p1 = 0.0;                   ///< [1/s]
  double p2 = 0.0;                   ///< [1/u]
  std::string note;                  ///< why something is missing (too few crossings, ...)
};

/// Analyses x sampled at dt [s] > 0 (std::invalid_argument on dt <= 0, < 8 samples or a bad
/// option). Records with fewer than 3 extremes give period = damping = NaN and a note.
DecayResult analyse_decay(std::span<const double> x, double dt, const DecayOptions& options = {});

/// Amplitude of the fitted envelope at time t [s], from the first used cycle's start amplitude a_s
/// at t_s: da/dt = -w_n (zeta1 + zeta2 a) a, i.e.
///   a(t) = zeta1 a_s e^{-zeta1 w_n tau} / (zeta1 + zeta2 a_s (1 - e^{-zeta1 w_n tau})),  tau = t - t_s
/// (a_s / (1 + zeta2 a_s w_n tau) when zeta1 = 0); the mean ratio when the line is not fitted.
double decay_envelope(const DecayResult& result, double t);

}  // namespace coral::post
