#pragma once
/// Internal: parsers of the case sections (one file per section).
#include <vector>

#include "coral/io/case_model.hpp"

namespace coral::io {
EnvironmentSpec parse_environment(const CaseNode& node, std::vector<SeaStateSpec>& sea_states);
BodySpec parse_body(const CaseNode& node);
FrequencyAnalysisSpec parse_frequency_analysis(const CaseNode& node);
TimeAnalysisSpec parse_time_analysis(const CaseNode& node);
OutputPointSpec parse_output_point(const CaseNode& node);
}  // namespace coral::io
