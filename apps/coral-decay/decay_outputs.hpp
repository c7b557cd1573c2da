#pragma once
/// Output files of coral-decay (see main.cpp --help and doc/drafts/post-decay.md):
///   decay_<test>.csv   time series: time_s, the analysed DOF, its fitted envelope (upper, lower), the
///                      body's other DOFs
///   cycles_<test>.csv  per-cycle period, amplitude, log decrement and damping ratio
///   natural_periods.csv, summary.json, decay_<test>.png/svg
#include <vector>

#include "coral/io/json.hpp"
#include "coral/io/output_set.hpp"
#include "decay_run.hpp"

namespace coral::app::decay_io {

/// Display unit and factor from SI of a record's values ("m", 1) or ("deg", 180/pi); ("-", 1) for CSV data.
struct DisplayUnit {
  std::string unit;
  double factor = 1.0;
};
DisplayUnit display_unit(const DecayRecord& r);

void write_series(io::OutputSet& out, const DecayOutcome& o);
void write_cycles(io::OutputSet& out, const DecayOutcome& o);
void write_natural_periods(io::OutputSet& out, const std::vector<DecayOutcome>& all);
io::Json test_json(const DecayOutcome& o);
void write_plots(io::OutputSet& out, const DecayOutcome& o);

}  // namespace coral::app::decay_io
