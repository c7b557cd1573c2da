#pragma once
#include "common/tool.hpp"
#include "coral/freq/natural_periods.hpp"
#include "coral/io/case_model.hpp"
#include "coral/io/json.hpp"
#include "rao_results.hpp"

namespace coral::app {

/// summary.json of coral-rao: case, model notes, natural periods, per sea state the drag
/// linearisation history and the statistics of every channel, and the WAMIT data diagnostics.
io::Json rao_summary(const io::Case& c, const CommonOptions& common, const FrequencyModel& model,
                     const std::vector<freq::NaturalMode>& modes, const std::vector<SeaResult>& seas,
                     const std::vector<freq::ResponseChannel>& channels, double duration);

}  // namespace coral::app
