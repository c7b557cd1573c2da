#pragma once
/// Moored-body statics of coral-static: the moored model of the case (common/line_model_build.hpp)
/// solved by the library's body + line Newton (lines/moored_equilibrium.hpp):
///   G_b(q) = L0_b − K_h,b q_b + L_lines,b(q) + F_b = 0,
/// F_b = the mean environmental loads of the sea state (wind, current on members, mean drift)
/// + the --force load on the chosen body + the offset-curve force.
#include <string>
#include <vector>

#include "common/line_model_build.hpp"
#include "coral/lines/moored_equilibrium.hpp"

namespace coral::app {

/// Equilibrium of the moored model under the 6M load `external` (continuation from `start`).
lines::Equilibrium solve_moored(MooredModel& m, const VecX& external, const lines::Equilibrium* start = nullptr);

/// Roll, pitch, yaw [deg] of the rotation from rest to the pose (z-y'-x'').
Vec3 rotation_deg(const lines::BodyPose& rest, const lines::BodyPose& pose);

/// Index of network line i's end on moored body `slot` (0: end_a, 1: end_b), or -1.
int end_on_body(const MooredModel& m, size_t line, int slot);

}  // namespace coral::app
