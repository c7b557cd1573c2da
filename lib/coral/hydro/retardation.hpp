#pragma once
/// Radiation retardation functions (impulse-response kernels) from a frequency-domain
/// radiation database, with the Ogilvie relation for A(inf), the Kramers-Kronig
/// reconstruction of A(omega) and an automatic kernel length.
///
/// Conventions (DESIGN.md): F_rad(t) = -A(inf) x''(t) - int_0^t K(t - tau) x'(tau) dtau,
///   K(t) = (2/pi) int_0^inf B(omega) cos(omega t) d omega                        (1)
/// Ogilvie (1964): A(omega) = A(inf) - (1/omega) int_0^inf K(t) sin(omega t) dt     (2)
///
/// Quadrature (doc/irf-draft.md, "Theory"): B(omega) is taken piecewise linear between the
/// data points, with B(0) = 0 added at omega = 0 (radiation damping vanishes at zero frequency),
/// and (1) is integrated exactly for that interpolant (Filon-type weights, closed form per
/// interval, see linear_fourier_weights). The same quadrature, with the roles of t and omega
/// exchanged, integrates (2) over the piecewise-linear K(t) on its time grid. Beyond the last
/// data frequency an optional power-law tail B(omega) = B(w_N) (w_N/omega)^p is added (p fitted
/// to the last points, eq. (3)); it is integrated on a geometric grid up to kTailExtent * w_N and
/// analytically (asymptotic series) beyond.
#include <cmath>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "coral/core/types.hpp"

namespace coral::hydro {

class HydroDatabase;

/// High-frequency treatment of B(omega) beyond the data.
enum class TailModel { kNone, kPowerLaw };
std::string to_string(TailModel t);                  ///< "none" | "fit"
std::optional<TailModel> parse_tail_model(std::string_view s);  ///< "none" | "fit" (also "power")

/// Which DOF pairs get a kernel.
enum class PairSelection { kAll, kDiagonal };
std::string to_string(PairSelection p);              ///< "all" | "diagonal"
std::optional<PairSelection> parse_pair_selection(std::string_view s);

/// The power-law tail B(omega) = c omega^-p for omega > omega0 (eq. 3), anchored at the last
/// data point (c = B(omega0) omega0^p) so that B stays continuous.
struct PowerTail {
  bool active = false;
  double c = 0.0;       ///< [unit of B * (rad/s)^p]
  double p = 0.0;       ///< decay exponent [-], > 1 (integrable)
  double omega0 = 0.0;  ///< [rad/s] last data frequency
  std::string note;     ///< why the tail is not applied (when inactive)
  double value(double omega) const { return c * std::pow(omega, -p); }
};

/// Fits p by least squares on log|B| vs log(omega) over the last `points` data points. The tail
/// is applied only when those points share one sign and p > kMinTailExponent; otherwise it is
/// inactive and `note` says why.
PowerTail fit_power_tail(std::span<const double> omega, std::span<const double> b, size_t points);
inline constexpr double kMinTailExponent = 1.2;
/// The tail is integrated numerically up to kTailExtent * omega0 (geometric grid, ratio kTailRatio).
inline constexpr double kTailExtent = 100.0;
inline constexpr double kTailRatio = 1.01;

/// Node weights of the exact Fourier integrals of the piecewise-linear interpolant of f on the
/// ascending nodes x: int f(x) cos(x t) dx = sum_k wc[k] f[k], int f(x) sin(x t) dx = sum_k ws[k] f[k].
/// Per interval [a, b], h = b - a, m = (a + b)/2, u = h t / 2 (stable for all t, including 0):
///   wc(a) += h/2 (sinc(u) cos(mt) + j1(u) sin(mt)),  wc(b) += h/2 (sinc(u) cos(mt) - j1(u) sin(mt))
///   ws(a) += h/2 (sinc(u) sin(mt) - j1(u) cos(mt)),  ws(b) += h/2 (sinc(u) sin(mt) + j1(u) cos(mt))
/// with j1(u) = (sin u - u cos u)/u^2. Either output span may be empty (not computed).
void linear_fourier_weights(std::span<const double> x, double t, std::span<double> wc, std::span<double> ws);

/// int_W^inf c w^-p cos(w t) dw: exact at t = 0, leading two terms of the asymptotic
/// (integration by parts) series for W t >= 4, the t = 0 value below (a bound; the remainder
/// is < (omega0/W)^(p-1) of the tail's own integral).
double power_tail_remainder(double c, double p, double w, double t);

struct RetardationOptions {
  double dt = 0.0;              ///< [s] time step of K; 0 = auto: pi / (20 omega_max)
  double duration = 0.0;        ///< [s] horizon of K; 0 = auto: search up to pi / max(d omega), then cut at the kernel length
  TailModel tail = TailModel::kPowerLaw;
  size_t tail_points = 5;       ///< data points for the tail fit
  PairSelection pairs = PairSelection::kAll;
  double negligible = 1e-3;     ///< pair negligible if max|B_ij| < negligible * sqrt(max|B_ii| max|B_jj|)
  double decay_fraction = 1e-3; ///< kernel length: |K| stays below this fraction of max|K|
  double energy_fraction = 1e-6;///< kernel length: int_T^inf K^2 below this fraction of the total
  /// [rad/s] the Ogilvie median and the KK errors use omega <= this (0 = all data frequencies);
  /// set it below the first irregular frequency of the data (coral-irf does so by default).
  double check_omega_max = 0.0;
};

/// Results for one DOF pair (i, j) (0-based DOFs of the database, 6 per body).
struct PairKernel {
  size_t i = 0, j = 0;
  bool negligible = false;
  PowerTail tail;
  double k0 = 0.0;                     ///< K(0)
  double k_max = 0.0;                  ///< max |K(t)|
  double length_amplitude = 0.0;       ///< [s] |K| < decay_fraction max|K| after this
  double length_energy = 0.0;          ///< [s] energy criterion
  double length = 0.0;                 ///< [s] max of the two
  bool decayed = true;                 ///< false when |K| had not decayed within the horizon
  double a_inf = 0.0;                  ///< Ogilvie A(inf): median over the check band
  double a_inf_min = 0.0, a_inf_max = 0.0;  ///< spread of the per-frequency values
  std::optional<double> a_inf_given;   ///< PER = 0 row
  double a_inf_mismatch = 0.0;         ///< |A_og - A_given| / sqrt(|A_given,ii A_given,jj|) (0 when absent)
  double kk_error = 0.0;               ///< ||A_kk - A|| / ||A - A_inf|| over the check band, A_kk with the Ogilvie A(inf)
  std::optional<double> kk_error_given;///< the same with the PER = 0 A(inf)
  std::vector<double> a_kk;            ///< A_kk(omega) with the Ogilvie A(inf), at the data frequencies
  std::vector<double> a_inf_per_omega; ///< eq. (2) solved for A(inf) at every data frequency
};

struct RetardationResult {
  size_t ndof = 0;
  double dt = 0.0;
  std::vector<double> time;            ///< [s] 0, dt, ... (the computation horizon)
  std::vector<double> omega;           ///< [rad/s] data frequencies
  std::vector<PairKernel> pairs;       ///< the selected pairs (negligible ones included, flagged)
  MatX k;                              ///< time x pairs, SI [N/m/s, N/rad/s, N m/m/s, N m/rad/s]
  MatX a_inf;                          ///< ndof x ndof Ogilvie A(inf) (0 for unselected pairs)
  double kernel_length = 0.0;          ///< [s] max over the non-negligible pairs
  double horizon = 0.0;                ///< [s]
  double check_omega_max = 0.0;        ///< [rad/s] upper end of the check band used
  /// Index of pair (i, j) in `pairs`, or -1.
  long pair_index(size_t i, size_t j) const;
  /// Number of time samples up to the overall kernel length (inclusive).
  size_t samples_to_length() const;
};

/// Computes K(t), A(inf) and the checks from radiation tables on ascending omega (> 0).
/// `a_inf_given` may be null. Throws NumericalError on non-finite data.
RetardationResult compute_retardation(const std::vector<double>& omega, const std::vector<MatX>& a,
                                      const std::vector<MatX>& b, const MatX* a_inf_given,
                                      const RetardationOptions& options);
/// Same, from a database with radiation data (its PER = 0 row when present).
RetardationResult compute_retardation(const HydroDatabase& db, const RetardationOptions& options);

/// K(t) of one scalar damping curve on the time grid (same quadrature and tail as above).
std::vector<double> retardation_kernel(std::span<const double> omega, std::span<const double> b,
                                       std::span<const double> time, const PowerTail& tail);

/// S(omega) = int_0^T K(t) sin(omega t) dt for K piecewise linear on `time` (exact for that interpolant).
std::vector<double> kernel_sine_transform(std::span<const double> time, std::span<const double> k,
                                          std::span<const double> omega);

/// Kernel length [s]: amplitude criterion (the last time |K| >= fraction max|K|) and energy criterion.
struct KernelLength {
  double amplitude = 0.0, energy = 0.0;
  bool decayed = true;
};
KernelLength kernel_length(std::span<const double> time, std::span<const double> k, double decay_fraction,
                           double energy_fraction);

}  // namespace coral::hydro
