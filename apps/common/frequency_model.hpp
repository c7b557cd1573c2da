#pragma once
/// Builds the frequency-domain model of a case: bodies (mass, hydrostatics with the weight
/// term counted once, extra matrices, Morison members), WAMIT groups (one per database,
/// shared by the bodies of a multi-body run), sea states and output points.
#include <memory>
#include <string>
#include <vector>

#include "coral/env/wave_spectrum.hpp"
#include "coral/freq/drag_linearisation.hpp"
#include "coral/freq/frequency_system.hpp"
#include "coral/freq/response_channels.hpp"
#include "coral/io/case_model.hpp"

namespace coral::app {

/// A sea state ready for the frequency solver, with its spectrum kept for reporting.
struct SeaState {
  std::string name;
  std::shared_ptr<const env::WaveSpectrum> spectrum;
  freq::SeaInput input;
  std::string spreading;  ///< description ("none", "cos2s s=10", ...)
  double lost_energy_fraction = 0.0;  ///< part of m0 outside the hydrodynamic data's frequency range
  SourceLocation where;               ///< the sea state in the case file
};

struct FrequencyModel {
  std::unique_ptr<freq::FrequencySystem> system;
  std::vector<SeaState> sea_states;       ///< those with waves (spectrum != none)
  std::vector<freq::OutputPoint> points;
  std::vector<std::string> notes;         ///< modelling notes for the summary
};

/// Number of frequencies of the spectral integration grid.
inline constexpr size_t kSpectralGridPoints = 1000;
/// Wave energy left out below / above the integration grid. The low tail is cut far deeper than
/// the high one: lightly damped resonances below the spectral peak (spar heave and pitch) amplify
/// the little energy there, while the response above the peak falls off with the RAO.
inline constexpr double kLowTailFraction = 1e-9;
inline constexpr double kHighTailFraction = 1e-4;

/// Builds everything from a parsed case (InputError with the case location on bad data).
FrequencyModel build_frequency_model(const io::Case& c);

/// The mass matrix about the reference point in body axes from mass, CoG and inertia about the CoG.
Mat6 rigid_body_mass_matrix(double mass, const Vec3& cog, const Mat3& inertia_cog);

}  // namespace coral::app
