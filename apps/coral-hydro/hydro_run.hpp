#pragma once
/// The coral-hydro job: case -> hull bodies -> generated database -> WAMIT files + README.
#include <string>

#include "common/tool.hpp"

namespace coral::app {

struct HydroRunOptions {
  std::string prefix;        ///< file prefix; empty = case name
  double omega_top = 0.0;    ///< [rad/s] 0 = auto
  double heading_step = 15;  ///< [deg]
  int digits = 17;           ///< significant digits of the WAMIT files
};

void run_hydro(const CommonOptions& common, const HydroRunOptions& options);

}  // namespace coral::app
