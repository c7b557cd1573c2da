#pragma once
/// Result records of moored-body statics: per line capacity (safety factor against the
/// minimum breaking load, anchor uplift), per body the equilibrium summary, and the
/// 6N x 6N mooring stiffness table.
#include <ostream>
#include <vector>

#include "body_statics.hpp"
#include "coral/io/json.hpp"

namespace coral::app {

struct LineCapacity {
  double max_tension = 0.0;     ///< [N] largest effective tension along the line (ends included)
  double mbl = 0.0;             ///< [N] smallest MBL of the line's types (0: none given)
  double safety_factor = 0.0;   ///< MBL / max_tension (when MBL > 0)
  bool has_anchor = false;
  double anchor_uplift = 0.0;   ///< [N] upward force of the line on its anchor, max(0, F_z)
};
LineCapacity line_capacity(const io::LineSpec& spec, const lines::LineModel& m, const lines::StaticSolution& s);

/// Body summary for equilibrium.json: offsets, rotations, force balance, the mooring stiffness
/// and its check against central finite differences (re-solves the lines 12 times).
io::Json body_json(MooredBody& b, const BodyEquilibrium& eq);

/// stiffness.csv: header `dof,<body>.surge,...`, one row per DOF (6 per body, block diagonal:
/// lines join a body to fixed points), K = −∂(line load)/∂(pose) in N/m, N/rad, N m/m, N m/rad.
void write_stiffness_csv(std::ostream& os, const std::vector<MooredBody>& bodies,
                         const std::vector<BodyEquilibrium>& eqs);

}  // namespace coral::app
