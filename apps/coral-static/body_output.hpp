#pragma once
/// Result records of moored-body statics: per line capacity (safety factor against the
/// minimum breaking load, anchor uplift), per body the equilibrium summary (offsets, rotations,
/// load balance with the applied mean environmental loads, stiffness diagonal and its check),
/// and the 6N x 6N mooring stiffness table.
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

/// Largest block-relative deviation of the consistent stiffness from central finite differences
/// (re-solves the lines 12 M times); per 3x3 block, relative to the block's largest entry.
double stiffness_check(MooredModel& m, const lines::Equilibrium& eq);

/// Body summary for equilibrium.json (moored body `slot`).
io::Json body_json(const MooredModel& m, size_t slot, const lines::Equilibrium& eq, const VecX& force);

/// stiffness.csv: header `dof,<body>.surge,...`, one row per DOF of the moored bodies (6M x 6M; the
/// off-diagonal blocks couple bodies joined by lines), K = −∂(line load)/∂(pose) in N/m, N/rad,
/// N m/m, N m/rad.
void write_stiffness_csv(std::ostream& os, const MooredModel& m, const lines::Equilibrium& eq,
                         const std::vector<std::string>& names);

}  // namespace coral::app
