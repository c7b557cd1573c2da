#pragma once
/// Reader and writer of the state-space radiation files of the SS_Fitting tool (read by
/// FAST/OpenFAST HydroDyn, extension .ss). Layout found in shared/data/wamit/barge/barge.ss:
///
///   line 1   free header text (tool, method, date)
///   line 2   one 0/1 flag per DOF (6 per body) "enabled DoFs", then an optional %-comment
///   line 3   total number of states n, optional %-comment
///   line 4   states driven by each DOF's velocity (one integer per DOF, sum = n), optional comment
///   then     A: n rows of n numbers; B: n rows of m numbers (m = number of DOFs);
///            C: m rows of n numbers
///
/// The model is dx/dt = A x + B v, y = C x with v the 6N body velocities. The states are grouped
/// by the input DOF (column of B): each group holds one block per radiation kernel K_ij driven
/// by DOF j, in controllable-canonical form (first state of the block fed by B, C row i reading
/// the block). The physical meaning of y (sign, density scaling) is not part of the file; CORAL's
/// reading of it is documented in doc/irf-draft.md (hydro::StateSpaceModel::from_hydrodyn).
///
/// Numbers are read as a token stream (rows may wrap); everything after '%' on a line is a comment.
#include <iosfwd>
#include <string>
#include <vector>

#include "coral/core/types.hpp"

namespace coral::io {

struct SsFile {
  std::string header;
  std::vector<int> enabled;         ///< per DOF, 0 or 1
  std::vector<int> states_per_dof;  ///< per DOF, sum = number of states
  MatX a, b, c;                     ///< n x n, n x m, m x n
  size_t states() const { return static_cast<size_t>(a.rows()); }
  size_t dofs() const { return enabled.size(); }
};

/// Reads a .ss file; InputError naming the file, the line and what was expected on bad content.
SsFile read_ss_file(const std::string& path);
/// Parses .ss text (`name` is used in error messages).
SsFile parse_ss(const std::string& text, const std::string& name);
/// Writes the layout above (numbers with 7 significant digits in e-format, as SS_Fitting).
/// Throws std::invalid_argument on inconsistent sizes.
void write_ss(std::ostream& out, const SsFile& f);

}  // namespace coral::io
