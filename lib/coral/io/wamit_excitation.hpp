#pragma once
/// WAMIT first-order wave-force files `.2` (Haskind), `.3` (diffraction),
/// `.4` (RAO) with rows `PER BETA I Mod Pha Re Im`, and the mean-drift files
/// `.7` (control surface), `.8` (momentum), `.9` (pressure) with rows
/// `PER BETA1 BETA2 I Mod Pha Re Im` (WAMIT User Manual v7, sec. 5.2).
/// Values are non-dimensional; the complex value is taken from Re and Im
/// (Mod and Pha are read and checked to be numbers but not used).
/// Rows at the zero/infinite-frequency limits are skipped with a logged warning.
#include <array>
#include <string>
#include <vector>

#include "coral/core/types.hpp"
#include "coral/io/wamit_common.hpp"

namespace coral::io {

/// `.2`, `.3` or `.4`: complex value per DOF, for every (heading, frequency).
/// A DOF missing from the file entirely is 0 with present = false; a DOF listed
/// at some (frequency, heading) but not at another is an error, and so is a
/// (frequency, heading) combination without any row.
struct WamitExcitation {
  std::string file;
  WamitFirstColumn first_column = WamitFirstColumn::kPeriod;
  size_t ndof = 0;
  std::vector<double> omega;          ///< ascending [rad/s]
  std::vector<double> column;         ///< first-column value as read
  std::vector<double> headings_deg;   ///< ascending, as in the file [deg]
  std::vector<std::vector<CVecX>> x;  ///< [heading][omega] -> ndof values
  MaskVecX present;                   ///< DOFs listed in the file
};
WamitExcitation read_wamit_excitation(const std::string& path, const WamitReadOptions& options = {});
void write_wamit_excitation(const std::string& path, const WamitExcitation& data,
                            const WamitWriteOptions& options = {});

/// `.7`, `.8` or `.9`: complex value per DOF, for every (heading pair, frequency).
/// WAMIT also writes rows with negative mode index -4..-6 (moment variants of the
/// control-surface/pressure outputs); they are kept, uninterpreted, in `alt`.
struct WamitMeanDrift {
  std::string file;
  WamitFirstColumn first_column = WamitFirstColumn::kPeriod;
  size_t ndof = 0;
  std::vector<double> omega;
  std::vector<double> column;
  std::vector<std::array<double, 2>> headings_deg;  ///< (BETA1, BETA2), sorted
  std::vector<std::vector<CVecX>> f;                ///< [pair][omega] -> ndof values (I > 0)
  std::vector<std::vector<CVecX>> alt;              ///< [pair][omega] -> ndof values (I < 0, at |I|)
  MaskVecX present, present_alt;
};
WamitMeanDrift read_wamit_drift(const std::string& path, const WamitReadOptions& options = {});
void write_wamit_drift(const std::string& path, const WamitMeanDrift& data, const WamitWriteOptions& options = {});

}  // namespace coral::io
