#pragma once
/// Undamped natural periods of the coupled system: K phi = omega^2 (M + A(omega)) phi, with the
/// frequency-dependent added mass iterated per mode until omega is consistent with A(omega).
#include <string>
#include <vector>

#include "coral/core/types.hpp"
#include "coral/freq/frequency_system.hpp"

namespace coral::freq {

struct NaturalMode {
  double omega = 0.0;        ///< [rad/s]; 0 when the mode has no restoring (period infinite)
  double period = 0.0;       ///< [s]; +inf when there is no restoring
  int body = 0;              ///< body of the dominant DOF (0-based)
  int dof = 0;               ///< dominant DOF (0..5) by share of modal kinetic energy
  double energy_share = 0.0; ///< share of the dominant DOF in the modal kinetic energy
  int iterations = 0;        ///< added-mass iterations
  bool converged = true;
  VecX shape;                ///< mode shape (real part), normalised to unit max
};

/// Modes sorted by decreasing period. `tolerance`: relative change of omega between iterations.
std::vector<NaturalMode> natural_modes(const FrequencySystem& sys, double tolerance = 1e-8, int max_iterations = 200);

}  // namespace coral::freq
