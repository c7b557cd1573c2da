#pragma once
/// coral-decay: free-decay tests per DOF with sim::Simulator (or an analysis of recorded time
/// series), natural periods and damping per cycle, damping versus amplitude (post/decay_analysis).
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "common/tool.hpp"
#include "coral/post/decay_analysis.hpp"

namespace coral::app {

struct DecayRunOptions {
  bool plots = true;
  std::filesystem::path from_csv;           ///< analyse this CSV instead of simulating
  std::vector<std::string> columns;         ///< --column: channels of the CSV (default: all but time)
  std::string time_column = "time";         ///< time column of the CSV (also accepted: time_s, t)
  std::vector<std::string> only;            ///< --test: run only these test names
};

/// One decay record: the DOF analysed plus the companion motions of its body.
struct DecayRecord {
  std::string name;                 ///< test label (file names)
  std::string body;                 ///< body name ("" for a CSV column)
  int dof = -1;                     ///< 0..5, or -1 when unknown (CSV column)
  bool rotation = false;            ///< the analysed values are angles (stored in rad)
  std::string channel;              ///< e.g. "spar.heave"
  std::vector<double> time;         ///< [s] uniform
  std::vector<double> value;        ///< analysed DOF [m | rad]
  std::vector<std::string> extra_names;             ///< other channels written to the CSV
  std::vector<std::vector<double>> extra_values;    ///< [m | deg]
  std::vector<std::string> extra_units;
  double equilibrium = std::numeric_limits<double>::quiet_NaN();  ///< known equilibrium [m | rad]
  double initial = std::numeric_limits<double>::quiet_NaN();      ///< initial offset / force applied
  std::string excitation;           ///< "displacement" | "force" | "record"
  double rao_period = std::numeric_limits<double>::quiet_NaN();   ///< coral-rao undamped period [s]
  double wall_time = 0.0;           ///< [s]
  long steps = 0;
  std::vector<std::string> notes;
};

struct DecayOutcome {
  DecayRecord record;
  post::DecayResult result;
};

/// The whole tool: read the case (or CSV), run, analyse, write every output (OutputSet).
void run_decay(const CommonOptions& common, const DecayRunOptions& options);

/// Output writers (decay_outputs.cpp).
namespace decay_io {
/// Reads the channels of a CSV time series (uniform time column) into records.
std::vector<DecayRecord> read_records(const DecayRunOptions& options);
}  // namespace decay_io

}  // namespace coral::app
