#pragma once
/// Per-channel statistics of simulated time series and the `statistics.csv` table of coral-sim:
///
///   channel,unit,mean,std,min,max,mpm_3h
///
/// one row per channel, the ramp excluded (samples with t < ramp_end are dropped), mean/std the
/// sample mean and standard deviation (1/n), min/max the extreme samples, mpm_3h the most probable
/// maximum in 10800 s from a peak distribution fitted to the record (post/extremes.hpp; default
/// 3-parameter Weibull on the maxima between mean up-crossings, scaled from the record's peak rate
/// to 3 h). Numbers in SI (the unit column names it); an undefined MPM is written as "nan".
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "coral/post/extremes.hpp"

namespace coral::post {

/// Column names of statistics.csv, in order.
const std::vector<std::string>& statistics_csv_header();

struct ChannelStatistics {
  std::string channel;  ///< e.g. "spar.surge", "mooring1.tension_a"
  std::string unit;     ///< e.g. "m", "rad", "N"
  size_t samples = 0;   ///< samples used (after the ramp)
  double mean = 0.0, std = 0.0, min = 0.0, max = 0.0;  ///< [unit]
  double mpm_3h = 0.0;  ///< [unit]; NaN when the record is too short for a fit
  ExtremeEstimate extreme;  ///< method, fit parameters and quality behind mpm_3h
};

/// Statistics of samples x_j at t_j = t0 + j dt with t_j < ramp_end [s] excluded. dt > 0.
/// The record left must have >= 4 samples (std::invalid_argument otherwise, naming the channel).
/// options.duration is the MPM duration (keep the default 10800 s for the mpm_3h column).
ChannelStatistics channel_statistics(const std::string& channel, const std::string& unit,
                                     std::span<const double> x, double dt, double t0 = 0.0,
                                     double ramp_end = 0.0, const ExtremeOptions& options = {});

/// Same, with the sample times given (uniform within 1e-6 dt, std::invalid_argument otherwise).
ChannelStatistics channel_statistics(const std::string& channel, const std::string& unit,
                                     std::span<const double> time, std::span<const double> x,
                                     double ramp_end = 0.0, const ExtremeOptions& options = {});

/// Writes statistics.csv (header above, one row per channel) to out.
void write_statistics_csv(std::ostream& out, const std::vector<ChannelStatistics>& rows);

}  // namespace coral::post
