#pragma once
/// coral-qtf result files: drift.csv, force_spectra.csv, qtf_force.csv, summary.json.
#include <vector>

#include "coral/io/json.hpp"
#include "coral/io/output_set.hpp"
#include "qtf_model.hpp"

namespace coral::app {

void write_drift_csv(io::OutputSet& out, const std::vector<QtfGroup>& groups);
void write_force_spectra_csv(io::OutputSet& out, const std::vector<QtfGroup>& groups,
                             const std::vector<QtfSeaResult>& seas);
void write_force_csv(io::OutputSet& out, const std::vector<QtfGroup>& groups, const QtfRealisation& rec);
io::Json qtf_summary(const io::Case& c, const CommonOptions& common, const QtfRunOptions& opt,
                     const std::vector<QtfGroup>& groups, const std::vector<QtfSeaResult>& seas,
                     const QtfRealisation* rec);

}  // namespace coral::app
