#pragma once
/// The time series of a coral-sim run: kept in memory for the statistics and plots and written as it
/// goes to `timeseries.incomplete.csv` in the output folder (renamed to timeseries.csv when the run
/// completes), numbers in the shortest form that reads back to the same double, so that a restart
/// can reload the rows written before its checkpoint and continue bit-for-bit.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "coral/sim/coupling.hpp"

namespace coral::app {

class SimRecord {
 public:
  /// `channels` excludes time (the first column `time` [s] is added).
  SimRecord(std::filesystem::path dir, std::vector<sim::Channel> channels);
  const std::vector<sim::Channel>& channels() const { return channels_; }
  /// Starts a new incomplete file with the header.
  void start();
  /// Restart: keeps the rows with time ≤ t_end (+1e-9 s) of the time series in `source_dir`
  /// (timeseries.incomplete.csv, else timeseries.csv) and appends after them. InputError when
  /// neither exists or the header differs.
  void resume(double t_end, const std::filesystem::path& source_dir);
  void append(double t, const double* values);
  void flush();
  /// Closes and renames timeseries.incomplete.csv to timeseries.csv.
  void finish();
  const std::vector<double>& time() const { return time_; }
  const std::vector<double>& values(size_t channel) const { return data_[channel]; }
  std::filesystem::path incomplete_path() const { return dir_ / "timeseries.incomplete.csv"; }
  std::filesystem::path final_path() const { return dir_ / "timeseries.csv"; }

 private:
  std::string header() const;
  std::filesystem::path dir_;
  std::vector<sim::Channel> channels_;
  std::vector<double> time_;
  std::vector<std::vector<double>> data_;
  std::ofstream out_;
  std::string line_;
};

}  // namespace coral::app
