#pragma once
/// Sample statistics of a (stationary) time record with their sampling standard errors.
///
///   mean, std s = sqrt(sum (x - mean)^2 / n), skewness g1 = m3 / m2^{3/2}, kurtosis g2 = m4 / m2^2
///   (not excess: 3 for a Gaussian), m_r the central sample moments.
/// Standard errors account for the correlation between samples of a Gaussian process with
/// autocorrelation rho_k (large-n results, e.g. Bendat & Piersol 2010 §8; Lutes & Sarkani 2004 §9):
///   se(mean)     = s sqrt(R1 / n),          R_p = sum_{|k| <= K} (1 - |k|/n) rho_k^p,
///   se(std)      = s sqrt(R2 / (2 n)),
///   se(skewness) = sqrt(6 R3 / n),
///   se(kurtosis) = sqrt(24 R4 / n),
/// which reduce to the i.i.d. values (R_p = 1: sqrt(6/n), sqrt(24/n)) for white noise. rho_k is
/// the biased sample autocorrelation (FFTW, zero padded), summed up to the lag K = n / 10.
/// (R1 is the least reliable: it is the normalised zero-frequency density; for records whose
/// spectrum vanishes at omega = 0, e.g. a record-length wave realisation, se(mean) is small.)
#include <span>
#include <vector>

namespace coral::post {

struct TimeStatistics {
  size_t n = 0;
  double mean = 0.0, std = 0.0, skewness = 0.0, kurtosis = 0.0, min = 0.0, max = 0.0;
  double se_mean = 0.0, se_std = 0.0, se_skewness = 0.0, se_kurtosis = 0.0;
  double correlation_sums[4] = {1.0, 1.0, 1.0, 1.0};  ///< R_1 .. R_4 (see file comment)
};

/// Statistics of x (n >= 4; std::invalid_argument otherwise; zero variance gives NaN g1, g2).
TimeStatistics time_statistics(std::span<const double> x);

/// Biased sample autocorrelation rho_k, k = 0 .. max_lag (< n), of x after removing its mean.
std::vector<double> autocorrelation(std::span<const double> x, size_t max_lag);

/// Mean zero-up-crossing period [s] of x - mean(x) sampled at dt: time between the first and the
/// last up-crossing (linear interpolation) divided by the number of intervals; NaN if < 2 crossings.
double zero_upcrossing_period(std::span<const double> x, double dt);

}  // namespace coral::post
