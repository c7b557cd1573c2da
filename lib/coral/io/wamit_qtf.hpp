#pragma once
/// WAMIT second-order QTF files `.12d` (difference frequency) and `.12s` (sum
/// frequency): rows `PER1 PER2 BETA1 BETA2 I Mod Pha Re Im`, non-dimensional
/// per unit amplitude squared (WAMIT User Manual v7, ch. 11 / sec. 5.2).
/// WAMIT stores one triangle of the (omega1, omega2) plane; the reader fills the
/// other one with Q-(wj, wi; b2, b1) = conj Q-(wi, wj; b1, b2) (difference) and
/// Q+(wj, wi; b2, b1) = Q+(wi, wj; b1, b2) (sum). Entries given in the file are
/// kept exactly as given (both triangles given: nothing is symmetrised).
#include <array>
#include <string>
#include <vector>

#include "coral/core/types.hpp"
#include "coral/io/wamit_common.hpp"

namespace coral::io {

enum class QtfKind { kDifference, kSum };
std::string to_string(QtfKind k);

struct WamitQtf {
  std::string file;
  QtfKind kind = QtfKind::kDifference;
  WamitFirstColumn first_column = WamitFirstColumn::kPeriod;
  size_t ndof = 0;
  std::vector<double> omega;   ///< union of the PER1 and PER2 frequencies, ascending [rad/s]
  std::vector<double> column;  ///< first-column value as read, one per omega
  std::vector<std::array<double, 2>> headings_deg;  ///< (BETA1, BETA2), sorted
  /// q[pair][dof](i, j) = Qbar(omega_i, omega_j) (row: PER1 frequency, column: PER2).
  std::vector<std::vector<CMatX>> q;
  /// given[pair](i, j): the entry was a row of the file (else it was filled by symmetry).
  std::vector<MaskX> given;
  MaskVecX present;  ///< DOFs listed in the file
};

/// Reads a `.12d` / `.12s` file. After the symmetric fill every (omega_i, omega_j)
/// of every heading pair must be known for every listed DOF, else InputError.
WamitQtf read_wamit_qtf(const std::string& path, QtfKind kind, const WamitReadOptions& options = {});
/// Writes the `given` entries only (so a file read back is identical).
void write_wamit_qtf(const std::string& path, const WamitQtf& data, const WamitWriteOptions& options = {});

}  // namespace coral::io
