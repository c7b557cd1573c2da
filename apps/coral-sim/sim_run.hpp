#pragma once
/// coral-sim run: case → simulator → time series, statistics, summary and plots.
#include <filesystem>
#include <string>

#include "common/tool.hpp"

namespace coral::app {

struct SimRunOptions {
  std::filesystem::path restart;   ///< checkpoint to continue from (empty: fresh run)
  bool plots = true;
};

void run_sim(const CommonOptions& common, const SimRunOptions& options);

}  // namespace coral::app
