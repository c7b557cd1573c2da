#pragma once
/// coral-rao's mooring stiffness (analysis.frequency.mooring, --mooring):
///   lines   the bodies carrying line ends are put in static equilibrium with their FE lines
///           (calm water, or the mean loads of --mooring-sea-state) and the 6x6 mooring stiffness
///           at that equilibrium (condensed consistent tangent, freq/linearised_mooring.hpp) is
///           added to each body's restoring, with the bodies' linear_stiffness (warning when a
///           moored body also has one: it would count a mooring twice if it is an equivalent);
///   matrix  only the bodies' linear_stiffness (the lines are not used);
///   none    neither: the lines are not used and linear_stiffness is dropped (free floating);
///   auto    (default) lines when lines end on bodies and none of those bodies has a
///           linear_stiffness, matrix otherwise.
#include <string>
#include <vector>

#include "coral/io/case_model.hpp"
#include "coral/io/json.hpp"

namespace coral::app {

struct RaoMooring {
  std::string mode;            ///< lines | matrix | none (resolved)
  std::string reason;          ///< why (given, or the auto rule)
  std::string sea_state;       ///< mean loads of the equilibrium ("" calm)
  io::Json json;               ///< summary.json "mooring" object
};

/// Resolves the mode (`cli_mode` empty: the case key) and applies it to `c`: the lines' stiffness is
/// added to linear_stiffness (body axes) of the moored bodies, or linear_stiffness is cleared (none).
/// Lines joining two different bodies (coupling blocks) are not supported here (ConfigError).
RaoMooring apply_mooring(io::Case& c, const std::string& cli_mode, const std::string& sea_state);

}  // namespace coral::app
