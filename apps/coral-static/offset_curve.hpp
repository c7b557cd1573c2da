#pragma once
/// Offset / set-down curve of a moored body: a horizontal force of growing magnitude in a
/// given direction (on top of the steady external load) and the body equilibrium at each step.
#include <string>
#include <vector>

#include "body_statics.hpp"
#include "coral/io/output_set.hpp"

namespace coral::app {

struct OffsetCurveOptions {
  double direction_deg = 0.0;   ///< [deg] direction of the applied horizontal force, from +x counter-clockwise
  double max_force = 0.0;       ///< [N] > 0
  int steps = 10;               ///< force increments (steps + 1 points including zero)
};

/// Writes offset_curve.csv and offset_curve.png/.svg. Columns: force_N, offset_m (horizontal
/// displacement along the direction), surge_m, sway_m, heave_m, set_down_m (= −heave), roll_deg,
/// pitch_deg, yaw_deg, then tension_<line>_N (body end) and safety_factor_<line> (MBL / max tension;
/// empty when no MBL) for each line. Continuation from the previous step.
/// `slot`: the moored body loaded; `external`: the 6M steady load the force is added to; the lines
/// reported are those with an end on the body (`line_names` per network line).
void write_offset_curve(io::OutputSet& out, MooredModel& model, size_t slot, const VecX& external,
                        const OffsetCurveOptions& opt, const std::vector<std::string>& line_names);

}  // namespace coral::app
