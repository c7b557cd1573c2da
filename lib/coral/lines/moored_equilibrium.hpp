#pragma once
/// Static equilibrium of N rigid bodies held by a network of FE lines (mooring_system.hpp).
///
/// Residual of body b (pose q_b = (X_b − X_b0, φ_b), φ the rotation vector of R_b R_b0ᵀ):
///   G_b(q) = L0_b − K_h,b q_b + L_lines,b(q) + F_b = 0                                  (1)
/// L0: weight and buoyancy at rest about the reference point; K_h: linear restoring about the rest
/// pose (hydrostatics, weight term once, extra linear stiffness); F: steady external load
/// (force, wind, current drag, mean drift, ...), inertial axes, about the reference point.
/// Newton on (1) with the Jacobian −(K_h + K_m), K_m the 6N x 6N mooring stiffness; pose updates
/// X += δX, R = exp([δθ]×) R. Globalisation:
///  - steps limited to 5 % of the shortest line (translation) and 0.1 rad (rotation);
///  - backtracking on the 2-norm of the residual scaled per body (force scale F0_b, moments
///    F0_b ℓ_b), trial poses where a line fails or goes into compression are rejected;
///  - load continuation: when Newton from the start stalls, the load change from the start's
///    load to F is applied in growing/halving fractions (each from the last converged pose).
#include <string>
#include <vector>

#include "coral/lines/mooring_system.hpp"

namespace coral::lines {

/// What a body contributes besides its lines.
struct MooredBodyModel {
  std::string name;
  BodyPose rest;
  Mat6 restoring = Mat6::Zero();   ///< K_h [N/m, N/rad, N m/m, N m/rad] about the reference point at rest, inertial axes
  Vec6 rest_load = Vec6::Zero();   ///< L0 [N, N m]
  double force_scale = 1.0;        ///< F0 [N] (convergence test)
  double length_scale = 1.0;       ///< ℓ [m]
};

struct EquilibriumOptions {
  double tolerance = 1e-9;         ///< scaled max-norm of G
  double stall_tolerance = 1e-5;   ///< a stall below this counts as converged (round-off of the line solves)
  int max_iterations = 100;        ///< Newton iterations per load stage
  int max_stages = 60;             ///< load-continuation stages (after halvings)
  double max_turn = 0.1;           ///< [rad] rotation step limit
  double move_fraction = 0.05;     ///< translation step limit as a fraction of the shortest line
};

struct Equilibrium {
  std::vector<BodyPose> poses;
  VecX offset;                     ///< 6N [m, rad] X − X0 and rotation vector of R R0ᵀ
  VecX hydro_load;                 ///< 6N [N, N m] L0 − K_h q
  VecX external;                   ///< 6N F
  VecX residual;                   ///< 6N G at the solution
  NetworkState mooring;
  int iterations = 0;              ///< Newton iterations (all stages)
  int load_stages = 1;             ///< 1: the load converged directly
};

/// Pose offset q = (X − X0, rotation vector of R R0ᵀ).
Vec6 pose_offset(const BodyPose& rest, const BodyPose& pose);

/// Solves eq. (1) for `external` (6N). `start`: a previous equilibrium (continuation from its
/// poses and load); otherwise from rest with no load. NumericalError naming the body with the
/// largest residual when it does not converge.
Equilibrium solve_moored_equilibrium(const std::vector<MooredBodyModel>& bodies, MooringNetwork& lines,
                                     const VecX& external, const Equilibrium* start = nullptr,
                                     const EquilibriumOptions& options = {});

}  // namespace coral::lines
