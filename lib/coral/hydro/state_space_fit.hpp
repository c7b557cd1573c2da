#pragma once
/// Fit of a complete radiation state-space model from frequency-domain data: choice of the fit
/// band, automatic order per DOF pair, fit-quality report (B, A and the kernel in time), stability
/// and passivity. Used by coral-irf (`--state-space`) and by coral-sim/coral-decay
/// (`radiation: state-space`), so that both tools build the same model from the same data.
///
/// Fit band (doc/drafts/state-space-fit.md, "Theory"). The SISO fits of state_space.hpp follow
/// K_ij(i w) = B_ij(w) + i w (A_ij(w) - A_ij(inf)) only on [w_1, w_fit]. Data disturbed by
/// irregular frequencies or by a truncated panel resolution must stay out of the band: the
/// automatic upper end is
///   w_fit = min(w_N, m * w_spike, m * w_neg)                                              (1)
/// with w_N the last data frequency, w_spike the lowest irregular-frequency spike of a diagonal
/// A_ii or B_ii (hydro_diagnostics.hpp, find_spikes), w_neg the lowest frequency where a diagonal
/// damping B_ii turns negative (B_ii < -1e-6 max|B_ii|: non-physical, the sign that a spike just
/// beyond the data is already felt), and the margin m (default 0.7). A user value replaces (1).
///
/// Order (automatic, tolerance default 1 %): the lowest n in [2, max_order] whose relative error e_K (below) is at most
/// `tolerance` and whose diagonal fit is passive; if no order meets both, the lowest order that
/// meets the tolerance with a passivity violation no larger than `passivity_slack` max|K|
/// (reported as not passive); otherwise the smallest error among the passive fits, else overall.
///
/// Quality per pair, over the band's data frequencies (sums over the data points):
///   e_K = ||K_fit - K|| / ||K||,  e_B = ||Re K_fit - B|| / ||B||,
///   e_A = ||A_fit - A|| / ||A - A(inf)||,  A_fit = A(inf) + Im K_fit / w,
/// and in time over [0, L_ij] (L_ij the pair's kernel length of the convolution):
///   e_IRF = ||K_fit(t) - K(t)||_2 / ||K(t)||_2,  e_IRF,max = max|K_fit - K| / max|K|,
/// with K(t) the retardation function of the convolution (all data + tail; its high-frequency
/// part outside the band is what e_IRF,max mostly measures) and K_fit(t) = c^T e^{A t} b.
/// Pairs of a DOF whose damping is numerical noise (RadiationFit::silent) are not fitted.
#include <string>
#include <utility>
#include <vector>

#include "coral/core/types.hpp"
#include "coral/hydro/retardation.hpp"
#include "coral/hydro/state_space.hpp"

namespace coral::hydro {

struct FitBandOptions {
  double omega_max = 0.0;  ///< [rad/s] > 0: fixed upper end of the band (case/CLI override); 0: eq. (1)
  double margin = 0.7;     ///< m of eq. (1), in (0, 1]
};

/// The band of eq. (1) and why it ends there.
struct FitBand {
  double omega_max = 0.0;   ///< [rad/s] upper end used (<= last data frequency)
  double data_end = 0.0;    ///< [rad/s] w_N
  double spike = 0.0;       ///< [rad/s] lowest diagonal irregular-frequency spike (0: none)
  double negative = 0.0;    ///< [rad/s] lowest frequency of a negative diagonal damping (0: none)
  std::string reason;       ///< "data end", "irregular frequency", "negative damping" or "user"
  std::string detail;       ///< e.g. "B_33 < 0 at 8.22 rad/s"
};

/// Eq. (1) on radiation tables a, b (ndof x ndof per frequency, omega ascending > 0); `labels`
/// (optional, one per DOF) name the DOFs in `detail`.
FitBand radiation_fit_band(const std::vector<double>& omega, const std::vector<MatX>& a, const std::vector<MatX>& b,
                           const FitBandOptions& options, const std::vector<std::string>& labels = {});

struct RadiationFitOptions {
  FitBandOptions band;
  int order = 0;                  ///< > 0: this order for every pair; 0: automatic
  size_t max_order = 10;          ///< largest automatic order, [2, 40]
  double tolerance = 0.01;        ///< target e_K of the automatic order
  double passivity_slack = 5e-3;  ///< accepted -min Re K_fit / max|K| when no passive order meets the tolerance
  double warn_error = 0.05;       ///< a pair is flagged when e_K, e_B or e_A exceeds this
  /// ... or when e_IRF exceeds this: K(t) of the convolution also holds the data above the band, which
  /// the fit leaves out on purpose, so e_IRF of a good fit is larger than its e_K (hemisphere surge: 7 %)
  double warn_irf = 0.15;
  double silent_fraction = 1e-3;  ///< see RadiationFit::silent
};

/// One pair's fit and its quality.
struct PairFitReport {
  size_t i = 0, j = 0;
  RationalFit fit;
  size_t points = 0;              ///< data frequencies in the band
  double error_b = 0.0, error_a = 0.0;         ///< e_B, e_A
  double error_irf = 0.0, error_irf_max = 0.0; ///< e_IRF, e_IRF,max
  double irf_length = 0.0;        ///< [s] L_ij
  double omega_min_real = 0.0;    ///< [rad/s] where Re K_fit is smallest on the check grid
  double max_real_pole = 0.0;     ///< [rad/s] largest Re of the pair's poles (< 0: stable)
  bool poor = false;              ///< e_K, e_B or e_A above warn_error, or e_IRF above warn_irf
};

struct RadiationFit {
  FitBand band;
  std::vector<PairFitReport> pairs;  ///< non-negligible pairs of the retardation result
  /// Pairs left out because a DOF's damping is numerical noise: max|B_ii| < silent_fraction x the
  /// largest max|B_kk| of the same kind (translations / rotations), e.g. the yaw of an axisymmetric hull.
  std::vector<std::pair<size_t, size_t>> silent;
  StateSpaceModel model;             ///< all pairs assembled
  double max_real_pole = 0.0;        ///< [rad/s] of the assembled A (< 0: stable)
  bool stable = false;
  PassivityReport passivity;         ///< Hermitian part of K_fit(i w) of the matrix model
  double check_lo = 0.0, check_hi = 0.0;  ///< [rad/s] passivity check grid (w_1/10, 10 w_fit)
  std::vector<std::string> warnings; ///< poor or non-passive pairs, non-passive matrix model
  std::vector<PairFit> pair_fits() const;
  double worst_error() const;        ///< max e_K over the pairs
};

/// Fits every non-negligible pair of `rr` (computed from the same a, b) to K(i w) with `a_inf`
/// (ndof x ndof; the convolution's Ogilvie A(inf) keeps both radiation options consistent).
/// `labels` name DOFs in the warnings. Throws NumericalError if the assembled model is unstable.
RadiationFit fit_radiation_state_space(const std::vector<double>& omega, const std::vector<MatX>& a,
                                       const std::vector<MatX>& b, const MatX& a_inf, const RetardationResult& rr,
                                       const RadiationFitOptions& options, const std::vector<std::string>& labels = {});

/// Impulse response c^T e^{A t} b of one SISO fit on t_k = k dt, k < samples.
std::vector<double> fit_impulse_response(const RationalFit& f, double dt, size_t samples);

}  // namespace coral::hydro
