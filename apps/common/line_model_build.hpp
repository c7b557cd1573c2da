#pragma once
/// Case data -> FE line models (coral::lines). Lines attached to bodies use the body's
/// rest position and orientation (body point in the inertial frame); in this stage a
/// body end is a prescribed position.
#include <string>

#include "coral/io/case_model.hpp"
#include "coral/lines/line_model.hpp"

namespace coral::app {

/// Builds the FE model of case line `index`; `sea_state` (empty: none) selects the current.
lines::LineModel build_line_model(const io::Case& c, size_t index, const std::string& sea_state);

}  // namespace coral::app
