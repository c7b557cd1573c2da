#pragma once
/// The coral-rao job: build the model, solve, write outputs.
#include <string>

#include "common/tool.hpp"

namespace coral::app {

struct RaoRunOptions {
  bool plots = true;
  double duration = 10800.0;  ///< [s] for the most probable maximum
  std::string mooring;        ///< auto | lines | matrix | none; empty: analysis.frequency.mooring (rao_mooring.hpp)
  std::string mooring_sea_state;  ///< mean loads and current of the moored equilibrium (empty: calm)
};

void run_rao(const CommonOptions& common, const RaoRunOptions& options);

}  // namespace coral::app
