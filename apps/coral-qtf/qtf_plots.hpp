#pragma once
/// coral-qtf figures: |Q-| heat map (surge), drift coefficients vs period, force spectra.
#include <vector>

#include "coral/io/output_set.hpp"
#include "qtf_model.hpp"

namespace coral::app {

void write_qtf_plots(io::OutputSet& out, const std::vector<QtfGroup>& groups, const std::vector<QtfSeaResult>& seas);

}  // namespace coral::app
