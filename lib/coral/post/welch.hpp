#pragma once
/// Welch (1967) averaged-periodogram spectral estimate of a sampled record, with the
/// chi-square confidence band from its equivalent degrees of freedom.
///
/// The record x_j (step dt) is cut into K segments of L samples overlapping by a fraction r
/// (step S = L - round(r L)); each segment has its mean removed (option), is multiplied by the
/// periodic Hann window w_t = sin^2(pi t / L) and transformed (FFTW r2c, planned once):
///   S(omega_k) = c_k dt |sum_t w_t x_t e^{-2 pi i k t / L}|^2 / (2 pi sum_t w_t^2),
///   omega_k = 2 pi k / (L dt),  c_k = 2 (one-sided) except c_0 = c_{L/2} = 1,
/// averaged over the segments: one-sided density [u^2 s/rad], sum_k S_k d omega ~ variance.
/// Equivalent degrees of freedom (Welch 1967; Percival & Walden 1993, eq. 292b):
///   nu = 2 K / (1 + 2 sum_{m=1}^{K-1} (1 - m/K) rho_m^2),  rho_m = sum_t w_t w_{t+mS} / sum_t w_t^2;
/// Hann with 50 % overlap: rho_1 = 1/6 (exactly, for the periodic window with even L),
/// rho_m = 0 beyond, so nu = 36 K^2 / (19 K - 1) (about 1.89 K). nu S_hat / S ~ chi^2_nu, so a
/// realised estimate lies with probability p inside the band around the true (target) S
///   [S chi^2_nu((1-p)/2) / nu,  S chi^2_nu((1+p)/2) / nu]   (0 < k < L/2; DC and Nyquist bins
/// have half the degrees of freedom and are left out of band checks).
#include <span>
#include <utility>
#include <vector>

namespace coral::post {

struct WelchOptions {
  size_t segment_length = 0;  ///< L [samples], even, >= 8; 0: the largest power of two <= N/8 (>= 8)
  double overlap = 0.5;       ///< r in [0, 1)
  bool remove_mean = true;    ///< per segment
};

struct WelchSpectrum {
  std::vector<double> omega;    ///< omega_k = 2 pi k / (L dt), k = 0 .. L/2 [rad/s]
  std::vector<double> density;  ///< one-sided S(omega_k) [u^2 s/rad]
  double d_omega = 0.0;         ///< 2 pi / (L dt) [rad/s]
  size_t segments = 0;          ///< K
  size_t segment_length = 0;    ///< L
  double dof = 0.0;             ///< equivalent degrees of freedom nu (interior bins)
};

/// Welch estimate of x sampled at dt [s] > 0. std::invalid_argument when the record is shorter
/// than one segment, L is odd or < 8, or the overlap is out of range.
WelchSpectrum welch(std::span<const double> x, double dt, const WelchOptions& options = {});

/// Factors (lo, hi) = (chi^2_nu((1-p)/2) / nu, chi^2_nu((1+p)/2) / nu) of the probability-p band of
/// an estimate with nu degrees of freedom around the true density (Boost.Math quantiles).
std::pair<double, double> chi_square_band(double dof, double probability = 0.9);

/// Equivalent degrees of freedom of K segments of a window w with segment step S (formula above).
double welch_dof(std::span<const double> window, size_t step, size_t segments);

}  // namespace coral::post
