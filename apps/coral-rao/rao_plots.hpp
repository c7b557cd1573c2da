#pragma once
#include "coral/freq/natural_periods.hpp"
#include "coral/io/output_set.hpp"
#include "rao_results.hpp"

namespace coral::app {

/// RAO amplitude vs period per body (2 x 3 panels: one per DOF, a curve per heading, natural
/// periods marked) for every linearisation, and response spectra per sea state and body.
void write_rao_plots(io::OutputSet& out, const std::vector<RaoSet>& sets, const std::vector<SeaResult>& seas,
                     const std::vector<double>& omega, const std::vector<double>& headings_deg,
                     const std::vector<freq::ResponseChannel>& channels, const std::vector<freq::NaturalMode>& modes,
                     const freq::FrequencySystem& sys);

}  // namespace coral::app
