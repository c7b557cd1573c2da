#pragma once
/// Peaks of a sampled record, fitted peak distributions and the most probable maximum (MPM) of a
/// storm of duration D (default 3 h) without a Gaussian assumption.
///
/// Peaks (PeakDefinition):
///   crossing-maxima: the largest sample between two successive up-crossings of the record's mean
///     (one peak per zero-up-crossing cycle; the peaks of the cycle cut at the ends are dropped);
///   local-maxima: every sample larger than both neighbours (all maxima, also those below the mean).
/// The peak value is refined by the parabola through the sample and its two neighbours.
/// Distributions are fitted to the excursions above the mean, y = x_peak - mean (y > 0 only).
///
/// Weibull (2-parameter: x0 = 0; 3-parameter: location x0 fitted):
///   F(y) = 1 - exp(-((y - x0)/c)^k)   (Ochi 1998 §8; DNV-RP-C205 §10.5)
/// fitted by least squares with the plotting positions F_i = i/(n+1) of the sorted sample (Weibull
/// 1939), over the upper `tail_fraction` of the peaks (ranks taken in the whole sample):
///   2-parameter: on the Weibull plot  ln(-ln(1 - F_i)) = k ln(y_i - x0) - k ln c  (x0 given);
///   3-parameter: in data units  y_i = x0 + c (-ln(1 - F_i))^{1/k}  (linear in x0, c for a given k;
///     k searched in [0.3, 20]); fitting in data units weights the upper tail, which sets the MPM,
///     more than the Weibull plot does (on Rayleigh peaks the Weibull-plot 3-parameter fit was
///     biased by -1.3 to -2.2 % in the MPM, the data-unit fit by -0.2 to +1.5 %).
/// Rayleigh peaks of a narrow-band Gaussian record of standard deviation sigma: k = 2,
/// c = sqrt(2) sigma, x0 = 0.  Fit quality: R^2 of the regression (Weibull plot for 2 parameters,
/// data units for 3) and the Kolmogorov-Smirnov distance of the fitted CDF from the empirical one.
/// Gumbel (maximum type):  F(x) = exp(-exp(-(x - mu)/beta)), least squares on the Gumbel plot
///   -ln(-ln F_i) = (x_i - mu)/beta, fitted either to block maxima (the record cut into blocks of
///   equal length T_b) or to the peak excursions. On peaks it is an upper-tail model (exponential
///   tail): use tail_fraction <= 0.2 (on Rayleigh peaks all peaks give +21 %, the top 20 % +6 %).
///   Block maxima see the real clustering of large peaks: for a narrow-band record (peaks
///   correlated through the envelope) they give a lower MPM than the independent-peak methods.
///
/// MPM in a duration D ("characteristic largest value", the mode of the largest of N independent
/// peaks for large N; Ochi 1998 eq. 8.30): the value exceeded by one peak in N = nu_p D, where
/// nu_p = peaks / record length is the record's peak rate [1/s]:  1 - F(y_N) = 1/N, so
///   Weibull:            MPM = mean + x0 + c (ln N)^{1/k}          (Rayleigh: sigma sqrt(2 ln N))
///   Gumbel on peaks:    MPM = mean + mu - beta ln(-ln(1 - 1/N))
///   Gumbel on blocks:   MPM = mu + beta ln(D / T_b)  (mode of the D-maximum; blocks of raw x)
///   Gaussian reference: MPM = mean + sigma sqrt(2 ln(D / Tz))      (Rayleigh; for comparison only)
#include <span>
#include <string>
#include <vector>

#include "coral/post/response_statistics.hpp"  // kDefaultStormDuration

namespace coral::post {

enum class PeakDefinition { CrossingMaxima, LocalMaxima };
std::string to_string(PeakDefinition d);  ///< "crossing-maxima" | "local-maxima"
/// std::invalid_argument listing the valid names on an unknown name.
PeakDefinition parse_peak_definition(const std::string& s);

/// Peaks of a record x sampled at dt (sample j at time t0 + j dt).
struct Peaks {
  std::vector<double> values;  ///< peak values x_p (not excursions) [u]
  std::vector<double> times;   ///< times of the peaks [s]
  double mean = 0.0;           ///< mean of the record [u]
  double std = 0.0;            ///< standard deviation of the record [u]
  double duration = 0.0;       ///< record length n dt [s]
  double rate = 0.0;           ///< peaks per second over the record [1/s]
  size_t upcrossings = 0;      ///< number of mean up-crossings
  double tz = 0.0;             ///< duration / upcrossings [s] (NaN when none)
};
/// std::invalid_argument when dt <= 0 or fewer than 3 samples.
Peaks extract_peaks(std::span<const double> x, double dt, PeakDefinition definition = PeakDefinition::CrossingMaxima,
                    double t0 = 0.0);

enum class ExtremeMethod { Weibull2, Weibull3, GumbelPeaks, GumbelBlocks, Rayleigh };
/// "weibull-2", "weibull-3", "gumbel-peaks", "gumbel-blocks", "rayleigh"
std::string to_string(ExtremeMethod m);
ExtremeMethod parse_extreme_method(const std::string& s);

struct ExtremeOptions {
  ExtremeMethod method = ExtremeMethod::Weibull3;
  PeakDefinition peaks = PeakDefinition::CrossingMaxima;
  double duration = kDefaultStormDuration;  ///< D [s] of the MPM
  double tail_fraction = 1.0;  ///< fit the largest fraction (0, 1] of the positive excursions
  size_t blocks = 20;          ///< number of blocks for gumbel-blocks (>= 5)
  size_t min_peaks = 20;       ///< fewer fitted peaks: no estimate (NaN, method "none")
  bool maxima = true;          ///< false: extremes of -x (minima); results are reported for -x
};

/// Fitted distribution parameters and quality.
struct DistributionFit {
  double shape = 0.0;     ///< Weibull k [-]
  double scale = 0.0;     ///< Weibull c or Gumbel beta [u]
  double location = 0.0;  ///< Weibull x0 or Gumbel mu [u] (excursion for peaks; raw for blocks)
  double r2 = 0.0;        ///< coefficient of determination of the least-squares fit [-]
  double ks = 0.0;        ///< Kolmogorov-Smirnov distance between the fitted and empirical CDF [-]
  size_t n = 0;           ///< sample size fitted
  bool ok = false;
};

/// Least-squares fits (see file comment); samples need not be sorted; fewer than 3 fitted points or
/// a degenerate sample give ok = false. fit_weibull: location fixed when fit_location is false
/// (x0 = location). std::invalid_argument when tail_fraction is outside (0, 1].
DistributionFit fit_weibull(std::span<const double> y, bool fit_location, double location = 0.0,
                            double tail_fraction = 1.0);
DistributionFit fit_gumbel(std::span<const double> x, double tail_fraction = 1.0);

/// Result of an extreme estimate of one record.
struct ExtremeEstimate {
  double mpm = 0.0;          ///< most probable maximum in options.duration [u] (NaN if none)
  double gaussian_mpm = 0.0; ///< Rayleigh reference mean + sigma sqrt(2 ln(D/Tz)) [u]
  double cycles = 0.0;       ///< N used: peaks (or blocks) in the duration [-]
  std::string method;        ///< to_string(ExtremeMethod) or "none" (too few peaks, zero variance)
  DistributionFit fit;
  size_t peaks = 0;          ///< number of peaks found
  double peak_rate = 0.0;    ///< [1/s]
  std::string note;          ///< why there is no estimate, or a fallback that was used
};

/// Extreme estimate of x sampled at dt; std::invalid_argument on bad options.
ExtremeEstimate estimate_extreme(std::span<const double> x, double dt, const ExtremeOptions& options = {});

/// Weibull quantile at exceedance 1/N: x0 + c (ln N)^{1/k}.
double weibull_characteristic_largest(const DistributionFit& fit, double n);

}  // namespace coral::post
