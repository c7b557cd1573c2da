#pragma once
#include <string>

#include "common/tool.hpp"

namespace coral::app {

struct StaticRunOptions {
  std::string sea_state;     ///< current from this sea state (empty: no current)
  int samples_per_element = 4;
};

/// Solves every line of the case and writes equilibrium.json and line_shapes.csv.
void run_static(const CommonOptions& common, const StaticRunOptions& opt);

}  // namespace coral::app
