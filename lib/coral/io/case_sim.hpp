#pragma once
/// Case keys of the coupled time-domain simulation (`analysis.simulation`, read by coral-sim; the
/// run itself — sea state, duration, dt, ramp, seed, wave grid — is `analysis.time`):
///
/// analysis:
///   simulation:                      # optional; every key has a default
///     initial: static                # static: start from the static equilibrium of bodies + lines
///                                    #   (environmental loads at zero ramp); rest: from the case
///                                    #   position/orientation with the lines' static shapes there
///     tolerance: 1.0e-9              # [m | rad] > 0 Newton tolerance per step (residual converted to
///                                    #   an equivalent displacement, |r| dt^2 / (4 m)); default 1e-9
///     max_iterations: 25             # Newton iterations per step, [1, 200]
///     output_interval: 0             # [s] >= 0 time between rows of timeseries.csv; 0: every step.
///                                    #   Must be a whole multiple of dt.
///     checkpoint_interval: 600       # [s] >= 0 simulated time between checkpoints (checkpoint.bin in
///                                    #   the output folder); 0: none. Default 600 s
///     radiation: convolution         # convolution | state-space | none (memory of WAMIT bodies)
///     second_order: auto             # auto | qtf | newman | none (difference-frequency wave force)
///     sum_frequency: true            # sum-frequency QTF force when the data hold it
///     drag: true                     # Morison and quadratic drag (false: linear checks)
///     member_buoyancy: linear        # linear | exact (instantaneous submerged members: Mathieu)
///     wheeler: false                 # Wheeler stretching of the member wave kinematics
///     line_axial_damping: 0.0        # ratio of critical damping of one element's axial mode, [0, 10]
///     wave_point: [0, 0]             # [m] x, y of the wave-elevation channel `wave.elevation`
///     max_displacement: 1.0e5        # [m] > 0 divergence guard (distance from rest)
///     max_angular_velocity: 50       # [rad/s] > 0 divergence guard
#include <string>

#include "coral/core/error.hpp"
#include "coral/core/types.hpp"

namespace coral::io {

class CaseNode;

struct SimulationSpec {
  bool defined = false;
  std::string initial = "static";      ///< static | rest
  double tolerance = 1e-9;             ///< [m | rad]
  int max_iterations = 25;
  double output_interval = 0.0;        ///< [s]; 0: every step
  double checkpoint_interval = 600.0;  ///< [s]; 0: none
  std::string radiation = "convolution";
  std::string second_order = "auto";
  bool sum_frequency = true;
  bool drag = true;
  std::string member_buoyancy = "linear";
  bool wheeler = false;
  double line_axial_damping = 0.0;
  double wave_x = 0.0, wave_y = 0.0;   ///< [m]
  double max_displacement = 1e5;       ///< [m]
  double max_angular_velocity = 50.0;  ///< [rad/s]
  SourceLocation where;
};

/// Parses `analysis.simulation` (undefined node: defaults).
SimulationSpec parse_simulation(const CaseNode& node);

}  // namespace coral::io
