#pragma once
/// Case keys of the free-decay tests (`analysis.decay`, read by coral-decay):
///
/// analysis:
///   decay:                           # optional; without it coral-decay tests all six DOFs of every body
///     duration: 0                    # [s] >= 0 per test; 0 = automatic: 20 natural periods of the DOF
///                                    #     (coral-rao's undamped period), within [120, 3600] s; default 0
///     dt: 0                          # [s] >= 0; 0 = automatic: natural period / 200 within [0.01, 0.5] s; default 0
///     displacement: 1.0              # [m] > 0 default initial offset of translational DOFs; default 1 m
///     rotation_deg: 1.0              # [deg] > 0 default initial rotation of roll/pitch/yaw; default 1 deg
///     sea_state: null                # name of a case sea state whose waves/wind/current act; default calm water
///     static_equilibrium: true       # start from the static equilibrium of the model (else the case position)
///     radiation: convolution         # convolution | state-space | none (memory of WAMIT bodies)
///     drag: true                     # Morison and quadratic drag on (false: linear damping only)
///     skip_cycles: 0                 # leading cycles left out of the means and the zeta(A) fit; default 0
///     min_amplitude_ratio: 0.01      # the analysis stops at the first extreme below this fraction of the largest
///     drift_correction: false        # remove a slow drift of the oscillation centre (another mode of a coupled
///                                    #   hull) by moving averages over one period (post/decay_analysis.hpp)
///     tests:                         # default: every body, every DOF, with the default offsets
///       - body: spar                 # case body name (required)
///         dof: heave                 # surge | sway | heave | roll | pitch | yaw, or 1..6 (required)
///         displacement: 2.0          # [m] translational DOFs: initial offset from equilibrium, released at rest
///         displacement_deg: 2.0      # [deg] rotational DOFs: initial rotation (give this or displacement)
///         force: "1000 kN"           # instead of a displacement: static force [N] (moment [N m] for
///                                    #   rotations) along the DOF, held during the static solve, released at t0
///         duration: 600              # [s] overrides the default
///         dt: 0.05                   # [s] overrides the default
///         name: spar_heave           # label of the output files; default <body>_<dof>
#include <optional>
#include <string>
#include <vector>

#include "coral/core/error.hpp"

namespace coral::io {

class CaseNode;

struct DecayTestSpec {
  std::string name;                    ///< output label, default <body>_<dof>
  std::string body;
  int dof = 0;                         ///< 0-based: surge .. yaw
  std::optional<double> displacement;  ///< [m] or [rad] (rotations)
  std::optional<double> force;         ///< [N] or [N m] (rotations)
  double duration = 0.0;               ///< [s]; 0: the section default
  double dt = 0.0;                     ///< [s]; 0: the section default
  SourceLocation where;
};

struct DecayAnalysisSpec {
  bool defined = false;
  double duration = 0.0;               ///< [s]; 0: automatic
  double dt = 0.0;                     ///< [s]; 0: automatic
  double displacement = 1.0;           ///< [m]
  double rotation = 1.0 * 3.14159265358979323846 / 180.0;  ///< [rad]
  std::string sea_state;               ///< empty: calm water
  bool static_equilibrium = true;
  std::string radiation = "convolution";
  bool drag = true;
  long skip_cycles = 0;
  double min_amplitude_ratio = 0.01;
  bool drift_correction = false;
  std::vector<DecayTestSpec> tests;    ///< empty: all DOFs of all bodies
  SourceLocation where;
};

/// Parses `analysis.decay` (n may be undefined: defaults). Body names are checked against
/// `body_names`, sea_state against `sea_state_names` (InputError with location and a suggestion).
DecayAnalysisSpec parse_decay_analysis(const CaseNode& n, const std::vector<std::string>& body_names,
                                       const std::vector<std::string>& sea_state_names);

/// 0-based DOF index of "surge".."yaw" or "1".."6"; -1 when not a DOF name.
int parse_dof_name(const std::string& s);

}  // namespace coral::io
