#pragma once
/// Builds every body load of a time-domain case (coral-sim, coral-decay) from the parsed case: the
/// one place where the case is mapped onto the sim::Load models of lib/coral/sim/load_*.hpp.
///
/// Split of the static loads between the rigid bodies and the loads (agreed with the simulator core):
///  - the RIGID BODY applies its own weight m g at its instantaneous CoG (exact for any rotation);
///    nothing here adds gravity of the body mass;
///  - HydrostaticLoad adds the buoyancy at rest plus the linear restoring −C_h ξ with
///    C_h = C_total − C_weight − K_linear, so that at small motion weight + hydrostatics + extra
///    stiffness give exactly −C_total ξ with the C_total that coral-rao uses (weight term counted
///    once, CASE-FORMAT.md hst_includes_weight); member-built hulls may instead take buoyancy at the
///    instantaneous wetted position (options.member_buoyancy = exact).
/// The rest position of every body (case `position`, `orientation_deg`) is the reference of the
/// linear models: BodyState::displacement must be (x − x₀, θ) about it (integrator's job).
///
/// Added mass: RadiationLoad returns −A(∞) ẍ with its mass Jacobian A(∞) (LoadJacobian::mass);
/// SimLoads::added_mass_infinite holds the same 6N×6N matrix for integrators that prefer to move
/// it to the left-hand side (then build with options.radiation_added_mass = false so it is not
/// counted twice).
///
/// Ramp: the environmental loads (first- and second-order wave forces, wave kinematics of the
/// Morison members, wind, current) are multiplied by the ramp r(t) = (1 − cos(π t / T_r)) / 2 for
/// t < T_r (T_r = analysis.time.ramp) inside the loads; the integrator must not ramp them again.
/// External forces (bodies[].external_force) carry their own ramp.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "coral/core/types.hpp"
#include "coral/env/wave_realisation.hpp"
#include "coral/io/case_model.hpp"
#include "coral/sim/load_common.hpp"
#include "coral/sim/system_state.hpp"

namespace coral::app {

/// Choices that the case file does not (yet) hold; coral-sim may expose them as options.
struct SimLoadOptions {
  enum class Radiation { kConvolution, kStateSpace, kNone };
  Radiation radiation = Radiation::kConvolution;
  bool radiation_added_mass = true;   ///< RadiationLoad returns −A(∞) ẍ (false: integrator adds A(∞) to M)
  double state_space_tolerance = 0.01;///< target fit error e_K per pair (state-space option, as coral-irf)
  size_t state_space_max_order = 10;
  /// Second-order difference force: auto (full .12d if present, else Newman from .7/.9/.8 if
  /// present, else none), qtf, newman, none. Sum frequency: from .12s when present and not none.
  std::string second_order = "auto";
  bool sum_frequency = true;
  /// First-order excitation: precomputed on the dt grid (FFT on record-length grids) and linearly
  /// interpolated, or summed directly at every call; auto = direct below 64 components.
  enum class Excitation { kAuto, kPrecomputed, kDirect };
  Excitation excitation = Excitation::kAuto;
  bool wheeler = false;               ///< Wheeler stretching of the member kinematics
  bool wind_relative_velocity = false;///< wind force from the wind speed relative to the area
  enum class MemberBuoyancy { kLinear, kExact };
  /// kLinear: buoyant members enter HydrostaticLoad's C (as coral-rao); kExact: their buoyancy is
  /// integrated over the instantaneous submerged length by MorisonLoad (Mathieu instability).
  MemberBuoyancy member_buoyancy = MemberBuoyancy::kLinear;
  bool drag = true;                   ///< Morison and quadratic drag (false for the linear checks)
};

/// The loads of a case, ready for sim::Simulator.
struct SimLoads {
  std::vector<std::unique_ptr<sim::Load>> loads;
  MatX added_mass_infinite;           ///< 6N×6N A(∞), inertial axes (zero for bodies without WAMIT data)
  std::vector<std::string> notes;     ///< modelling notes for summary.json
  /// The wave realisation the loads use (the same as coral-env's for the case seed), for the wave
  /// elevation output channels; empty in calm water.
  env::WaveComponents waves;
  double wind_mean_speed = 0.0;       ///< [m/s] at the wind reference height
  std::vector<double> wind_speed;     ///< [m/s] on t_k = k dt (empty without wind)
  double ramp = 0.0;                  ///< [s] ramp duration used by the loads
};

/// Builds the body loads of case `c` for the run `time` (duration, dt, ramp, seed, sea state).
/// `bodies`: names of the simulator's bodies in system order (each a case body); empty: all case
/// bodies in case order. InputError (case location) on bad data.
SimLoads build_sim_loads(const io::Case& c, const io::TimeAnalysisSpec& time,
                         std::span<const std::string> bodies = {}, const SimLoadOptions& options = {});

using sim::load_ramp;  ///< ramp factor of the environmental loads (load_common.hpp)

}  // namespace coral::app
