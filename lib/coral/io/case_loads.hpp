#pragma once
/// Case keys of the time-domain body loads that CASE-FORMAT.md does not list yet:
///
/// bodies[].external_force:          # optional: a constant or ramped force (static and decay tests)
///   force: [fx, fy, fz]             # [N] inertial axes (units allowed, e.g. "100 kN"); default 0
///   moment: [mx, my, mz]            # [N m] inertial axes, about the reference point; default 0
///   point: [x, y, z]                # [m] body frame, where the force acts (moment (R p) × f added); default 0
///   start: 0                        # [s] >= 0, the force is 0 before; default 0
///   ramp: 0                         # [s] >= 0, half-cosine ramp from start; 0 = full at once; default 0
///   release_time: null              # [s] > start + ramp: the force drops to 0 (free decay); default never
#include <optional>

#include "coral/core/error.hpp"
#include "coral/core/types.hpp"

namespace coral::io {

class CaseNode;

struct ExternalForceSpec {
  Vec3 force = Vec3::Zero();      ///< [N]
  Vec3 moment = Vec3::Zero();     ///< [N m]
  Vec3 point = Vec3::Zero();      ///< [m] body frame
  double start = 0.0;             ///< [s]
  double ramp = 0.0;              ///< [s]
  std::optional<double> release;  ///< [s]
  SourceLocation where;
};

/// Parses `bodies[].external_force` (InputError with location on bad values or unknown keys).
ExternalForceSpec parse_external_force(const CaseNode& n);

}  // namespace coral::io
