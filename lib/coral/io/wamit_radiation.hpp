#pragma once
/// WAMIT `.1` (added mass and damping) and `.hst` (hydrostatic restoring)
/// numeric files, non-dimensional as written by WAMIT (User Manual v7, sec. 5.2
/// and 5.6). Dimensionalisation is done by coral::hydro::HydroDatabase.
#include <optional>
#include <string>
#include <vector>

#include "coral/core/types.hpp"
#include "coral/io/wamit_common.hpp"

namespace coral::io {

/// Contents of a `.1` file: rows `PER I J Abar Bbar` (limit rows `PER I J Abar`).
/// Pairs that WAMIT omitted (it skips negligible ones) are 0 with present = false;
/// a pair listed at some frequencies but not at others is an error.
struct WamitRadiation {
  std::string file;
  WamitFirstColumn first_column = WamitFirstColumn::kPeriod;
  size_t ndof = 0;                 ///< 6N
  std::vector<double> omega;       ///< regular frequencies, ascending [rad/s]
  std::vector<double> column;      ///< first-column value as read, one per omega
  std::vector<MatX> a, b;          ///< Abar, Bbar (ndof x ndof) per omega
  std::optional<MatX> a_zero;      ///< Abar at omega = 0 (PER = -1)
  std::optional<MatX> a_infinite;  ///< Abar at omega = inf (PER = 0)
  MaskX present;                   ///< pairs listed in the file (ndof x ndof)
};

/// Reads a `.1` file. Throws InputError (file, line, column) on any malformed row,
/// disagreeing duplicate, out-of-range index or missing (frequency, pair).
WamitRadiation read_wamit_1(const std::string& path, const WamitReadOptions& options = {});
/// Writes a `.1` file (limits first, then omega ascending; only `present` pairs).
void write_wamit_1(const std::string& path, const WamitRadiation& data, const WamitWriteOptions& options = {});

/// Contents of a `.hst` file: rows `I J Cbar`.
struct WamitHydrostatics {
  std::string file;
  size_t ndof = 0;
  MatX c;          ///< Cbar (ndof x ndof), absent entries 0
  MaskX present;   ///< entries listed in the file
};
WamitHydrostatics read_wamit_hst(const std::string& path, const WamitReadOptions& options = {});
void write_wamit_hst(const std::string& path, const WamitHydrostatics& data, const WamitWriteOptions& options = {});

}  // namespace coral::io
