#pragma once
/// Figures of coral-env: per sea state, the elevation (wind speed) record excerpt and the
/// realised vs target spectrum with its 90 % band (wind on log-log axes).
#include <vector>

#include "coral/io/output_set.hpp"
#include "env_run.hpp"

namespace coral::app {

void write_env_plots(io::OutputSet& out, const std::vector<WaveResult>& waves, const std::vector<WindResult>& winds,
                     double dt, double excerpt);

}  // namespace coral::app
