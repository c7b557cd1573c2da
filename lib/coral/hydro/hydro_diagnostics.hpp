#pragma once
/// Quality checks of a hydrodynamic database, returned as plain structs so tools
/// can print or export them. None of them modifies the data.
///
/// Criteria (doc/drafts/wamit.md, "Diagnostics"):
/// - Asymmetry of A (or B) for each pair i < j:
///     r_ij = max over omega of |X_ij - X_ji| / max(|X_ij|, |X_ji|, f sqrt|X_ii X_jj|)
///   with floor factor f (default 1e-3): the floor is dimensionally consistent and
///   keeps couplings at round-off level (e.g. +-11 against diagonals ~1e5 in RM3)
///   from reporting 200 %.
/// - Negative diagonal damping: B_ii(omega) < -tol * max_omega |B_ii| (tol default
///   1e-6), reported per DOF with every offending frequency.
/// - Irregular-frequency spikes on diagonal A_ii and B_ii: at an interior grid point
///   k the residual r_k = y_k - (linear interpolation of y_{k-1}, y_{k+1} at omega_k)
///   is a spike when |r_k| > ratio * (median of |r| over the 2*half_window nearest
///   interior points, k excluded) and |r_k| > floor_rel * max|y| of the curve; of
///   consecutive flagged points only the one with the largest |r| is reported.
///   Defaults: ratio 20, half_window 5, floor_rel 1e-3.
#include <string>
#include <vector>

#include "coral/hydro/hydro_database.hpp"

namespace coral::hydro {

/// Which radiation coefficient a diagnostic refers to.
enum class RadiationQuantity { kAddedMass, kDamping };
std::string to_string(RadiationQuantity q);  ///< "A" | "B"

struct AsymmetryEntry {
  RadiationQuantity quantity = RadiationQuantity::kAddedMass;
  size_t i = 0, j = 0;   ///< 0-based DOFs, i < j
  double max_relative = 0.0;  ///< r_ij
  double omega = 0.0;         ///< [rad/s] where r_ij occurs
  double x_ij = 0.0, x_ji = 0.0;  ///< SI values there
};
struct AsymmetryOptions {
  double floor_factor = 1e-3;
};
/// All pairs i < j, sorted by decreasing max_relative (A entries, then B entries).
std::vector<AsymmetryEntry> radiation_asymmetry(const HydroDatabase& db, const AsymmetryOptions& o = {});

struct NegativeDamping {
  size_t dof = 0;                 ///< 0-based
  std::vector<double> omega;      ///< [rad/s] frequencies with B_ii < threshold
  double most_negative = 0.0;     ///< smallest B_ii [SI]
  double omega_most_negative = 0.0;
  double max_abs = 0.0;           ///< max over omega of |B_ii| (the scale of the threshold)
};
std::vector<NegativeDamping> negative_damping(const HydroDatabase& db, double tol = 1e-6);

struct Spike {
  RadiationQuantity quantity = RadiationQuantity::kAddedMass;
  size_t dof = 0;
  size_t index = 0;       ///< grid index in db.omega()
  double omega = 0.0;     ///< [rad/s]
  double value = 0.0;     ///< y_k [SI]
  double predicted = 0.0; ///< interpolation of the neighbours
  double ratio = 0.0;     ///< |r_k| / local median |r|
};
struct SpikeOptions {
  double ratio = 20.0;
  size_t half_window = 5;
  double floor_rel = 1e-3;
};
std::vector<Spike> irregular_frequency_spikes(const HydroDatabase& db, const SpikeOptions& o = {});
/// The same test on one curve y(omega) (exposed for tests and other tools).
std::vector<Spike> find_spikes(const std::vector<double>& omega, const std::vector<double>& y, const SpikeOptions& o = {});

}  // namespace coral::hydro
