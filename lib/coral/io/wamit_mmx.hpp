#pragma once
/// WAMIT `.mmx` listing (FORCE output with the mass, damping and stiffness
/// matrices used in the equations of motion). Read: the gravity and length
/// scale of the run, NBODY, and per body the volumes, centres of buoyancy and
/// gravity and every matrix listing of the form
///
///      <title line containing "matrix">
///          I     J     NAME1(I,J) [NAME2(I,J) ...]
///          1     1     2.613637E+02 ...
///
/// (e.g. "Normalized mass matrix:" with the column MASS(I,J)/RHO, or the
/// external damping/stiffness listings of other WAMIT versions). Indices are
/// body-local 1..6. Values are stored as printed, keyed by the column name.
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "coral/core/types.hpp"
#include "coral/io/wamit_common.hpp"

namespace coral::io {

struct WamitMmxBody {
  std::optional<Vec3> volumes;  ///< VOLX, VOLY, VOLZ (non-dimensional, L^3)
  std::optional<Vec3> cob;      ///< centre of buoyancy (L)
  std::optional<Vec3> cog;      ///< centre of gravity (L)
  std::map<std::string, Mat6> matrices;  ///< column name -> matrix, e.g. "MASS(I,J)/RHO"
  std::map<std::string, std::string> titles;  ///< column name -> title line of its listing
};

struct WamitMmx {
  std::string file;
  double gravity = 0.0;       ///< [m/s^2] as printed ("Gravity:")
  double length_scale = 0.0;  ///< ULEN [m] ("Length scale:")
  size_t nbody = 0;           ///< NBODY
  std::vector<WamitMmxBody> bodies;
  /// The normalised mass matrix MASS(I,J)/RHO of body b (0-based), or nullptr.
  const Mat6* mass_over_rho(size_t b) const;
};

/// Reads a `.mmx` file; throws InputError (file, line) when the gravity, length
/// scale or NBODY lines are missing or malformed, a body number is out of range,
/// or a matrix row is malformed.
WamitMmx read_wamit_mmx(const std::string& path);
/// Writes an `.mmx` listing in the same layout (one listing per matrix name).
void write_wamit_mmx(const std::string& path, const WamitMmx& data, const WamitWriteOptions& options = {});

}  // namespace coral::io
