#pragma once
/// statistics.csv, summary.json and the plots of a coral-sim run.
#include <string>

#include "common/sim_model_build.hpp"
#include "common/tool.hpp"
#include "coral/io/case_model.hpp"
#include "coral/io/output_set.hpp"
#include "sim_record.hpp"

namespace coral::app {

struct SimRunInfo {
  double wall_time = 0.0;      ///< [s] whole tool run
  double run_wall_time = 0.0;  ///< [s] time stepping only
  double simulated = 0.0;      ///< [s] simulated by this run (after a restart: from the checkpoint)
  long output_every = 1;
  std::string restart;
};

void write_sim_report(io::OutputSet& out, const io::Case& c, const SimModel& model, const SimRecord& rec,
                      const SimRunInfo& info, const CommonOptions& common, bool plots);

}  // namespace coral::app
