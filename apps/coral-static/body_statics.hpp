#pragma once
/// Moored-body statics: equilibrium of each body carrying lines under gravity, buoyancy,
/// its linear hydrostatic restoring about the rest position, the line loads (solved at
/// the body pose) and a steady external load.
///
/// Body residual (pose q = (X − X0, φ), φ the rotation vector of R R0ᵀ):
///   G(q) = L0 − K_h q + L_lines(q) + F_ext = 0                                    (1)
/// L0: weight and buoyancy at rest, [0, 0, ρ g V − m g] at the CoB/CoG about the reference
/// point; K_h: the frequency model's restoring matrix (weight term once, member hydrostatics,
/// WAMIT C, linear_stiffness). Newton on (1) with the Jacobian −(K_h + K_m), K_m the
/// mooring stiffness (mooring_system.hpp); pose updates X += δX, R = exp([δθ]×) R.
#include <optional>
#include <string>
#include <vector>

#include "coral/io/case_model.hpp"
#include "coral/lines/mooring_system.hpp"

namespace coral::app {

/// One body with its lines and hydrostatic model.
struct MooredBody {
  std::string name;
  size_t body = 0;                    ///< case body index
  std::vector<size_t> case_lines;     ///< case line index of each mooring line
  lines::MooringSystem mooring;
  lines::BodyPose rest;
  Mat6 hydro_stiffness = Mat6::Zero();///< [N/m, N, N m] about the reference point at rest
  Vec6 rest_load = Vec6::Zero();      ///< [N, N m] weight + buoyancy at rest (L0 of eq. 1)
  double mass = 0.0;                  ///< [kg]
  double displaced_volume = 0.0;      ///< [m^3] buoyant members (0 for a WAMIT body: see note)
  double force_scale = 1.0;           ///< [N] for convergence tests
  double length_scale = 1.0;          ///< [m]
  std::string note;                   ///< modelling note (WAMIT body: weight assumed balanced)
};

/// Result of a body equilibrium.
struct BodyEquilibrium {
  lines::BodyPose pose;
  Vec6 offset = Vec6::Zero();         ///< [m, rad] X − X0 and rotation vector of R R0ᵀ
  Vec6 hydro_load = Vec6::Zero();     ///< [N, N m] L0 − K_h q
  Vec6 external = Vec6::Zero();
  Vec6 residual = Vec6::Zero();       ///< G of eq. 1 at the solution
  lines::MooringState mooring;
  int iterations = 0;
};

/// Builds the moored bodies of a case: every body that carries at least one line end; a line
/// between two bodies is not supported yet (ConfigError). `remove_line`: a line left out
/// (damaged condition; InputError when no line has that name).
std::vector<MooredBody> build_moored_bodies(const io::Case& c, const std::string& sea_state,
                                            const std::string& remove_line);

/// Newton on eq. (1); `start`: previous equilibrium (continuation). NumericalError naming the body
/// when it does not converge.
BodyEquilibrium solve_body_equilibrium(MooredBody& b, const Vec6& external, const BodyEquilibrium* start = nullptr);

/// Roll, pitch, yaw [deg] of the rotation from rest to the pose (z-y'-x'').
Vec3 rotation_deg(const MooredBody& b, const lines::BodyPose& pose);

}  // namespace coral::app
