#pragma once
/// The coral-rao job: build the model, solve, write outputs.
#include "common/tool.hpp"

namespace coral::app {

struct RaoRunOptions {
  bool plots = true;
  double duration = 10800.0;  ///< [s] for the most probable maximum
};

void run_rao(const CommonOptions& common, const RaoRunOptions& options);

}  // namespace coral::app
