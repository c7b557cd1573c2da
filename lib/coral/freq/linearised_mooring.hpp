#pragma once
/// Linearised mooring from the FE lines: the bodies of a frequency-domain model that carry line
/// ends are put in static equilibrium with their lines (lines/moored_equilibrium.hpp), and the
/// 6N x 6N mooring stiffness at that equilibrium (condensed consistent tangent of the lines,
/// mooring_system.hpp) is the linear restoring the lines add to the frequency-domain equations
///   [−ω² (M + A) + iω B + K_h + K_m] X = F.
/// The hydrodynamic model stays at the rest pose (small offsets); K_m is taken about the bodies'
/// reference points at their equilibrium poses, inertial axes.
#include <vector>

#include "coral/freq/frequency_system.hpp"
#include "coral/lines/moored_equilibrium.hpp"

namespace coral::freq {

/// Statics data of system bodies `bodies` (indices into sys.bodies()): rest pose, restoring about
/// the rest pose (the 6x6 diagonal block of sys.stiffness(): hydrostatics with the weight term once,
/// member buoyancy, WAMIT C, linear_stiffness), weight and buoyancy of the members at rest (a body
/// with WAMIT data is taken as free floating at rest: L0 = 0, it holds no displaced volume), and the
/// convergence scales (weight, buoyancy and the wet weight of the body's lines; attachment radius).
std::vector<lines::MooredBodyModel> moored_body_models(const FrequencySystem& sys, const std::vector<int>& bodies,
                                                       const lines::MooringNetwork& network);

/// Scatters the network's 6M x 6M stiffness (bodies `bodies` of the system) into a 6N x 6N matrix.
MatX system_mooring_stiffness(const MatX& network_stiffness, const std::vector<int>& bodies, size_t system_bodies);

}  // namespace coral::freq
