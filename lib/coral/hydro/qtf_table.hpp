#pragma once
/// Second-order transfer functions ready for force synthesis: a full difference- or
/// sum-frequency QTF (.12d / .12s) or a Newman approximation built from mean-drift
/// coefficients (.7 / .8 / .9, or the diagonal of a .12d), held on a (omega1, omega2) grid
/// for unidirectional headings, in SI per unit amplitude squared [N/m^2, N m/m^2].
///
/// Convention (DESIGN.md, identical to WAMIT's own definition, WAMIT User Manual v7 ch. 11):
///   F2(t) = Re sum_i sum_j A_i A_j^* Q-(w_i, w_j) e^{i(w_i - w_j)t}
///         + Re sum_i sum_j A_i A_j   Q+(w_i, w_j) e^{i(w_i + w_j)t},
/// both sums over all (i, j), so a regular wave of amplitude A has the mean A^2 Q-(w, w)
/// (= A^2 times WAMIT's mean drift) and a bichromatic pair carries the slow force
/// 2 A_1 A_2 |Q-(w_1, w_2)| cos(...). No extra factor is applied to the WAMIT values.
///
/// Newman (1974): Q-(w_i, w_j) ~ 1/2 [Q(w_i, w_i) + Q(w_j, w_j)] (arithmetic, default), or
/// sgn(Q_ii + Q_jj) sqrt(|Q_ii Q_jj|) (geometric), real; Q(w, w) the mean-drift coefficient.
///
/// Interpolation: piecewise linear on triangles in (omega1, omega2) (interp2), real and imaginary
/// parts; outside the grid
/// the end values are held (the caller reports the wave energy that lies out of range).
/// Headings: unidirectional pairs (beta1 = beta2) only, linear in heading (hydro::bracket_heading
/// rules: wraps across 360 deg only on a full-circle grid, else ConfigError outside the grid).
/// Two components with different headings use the QTF at their mean heading (diagonal-heading
/// approximation, doc/qtf-draft.md); bidirectional pairs of the file are not used (noted).
#include <string>
#include <string_view>
#include <vector>

#include "coral/core/types.hpp"
#include "coral/hydro/hydro_database.hpp"

namespace coral::hydro {

enum class NewmanForm { kArithmetic, kGeometric };
std::string to_string(NewmanForm f);                ///< "arithmetic" | "geometric"
NewmanForm parse_newman_form(std::string_view text);  ///< std::invalid_argument if unknown

/// A second-order transfer function on its native grid.
struct QtfTable {
  QtfKind kind = QtfKind::kDifference;
  std::string source;                   ///< e.g. "full QTF (.12d)", "Newman arithmetic from .9 (pressure)"
  bool newman = false;
  std::vector<double> omega;            ///< ascending [rad/s], >= 2 points
  std::vector<double> headings_deg;     ///< unidirectional headings, ascending [deg]
  std::vector<std::vector<CMatX>> q;    ///< [heading][dof](i, j) = Q(omega_i, omega_j) [N/m^2, N m/m^2]
  io::MaskVecX present;                 ///< DOFs with data
  bool bidirectional_ignored = false;   ///< the source held beta1 != beta2 pairs that are not used
  size_t ndof() const { return static_cast<size_t>(present.size()); }
};

/// The unidirectional part of a full QTF (throws ConfigError when it has no beta1 = beta2 pair).
QtfTable qtf_table(const Qtf& qtf, const std::string& source = "");
/// Newman matrix from a diagonal d[heading][omega] -> 6N real values (difference kind).
QtfTable newman_table(const std::vector<double>& omega, const std::vector<double>& headings_deg,
                      const std::vector<std::vector<VecX>>& diagonal, const io::MaskVecX& present, NewmanForm form,
                      const std::string& source);
/// Newman matrix from a WAMIT mean-drift file (real parts of the unidirectional pairs).
QtfTable newman_table(const MeanDrift& drift, NewmanForm form);
/// Newman matrix from the diagonal of a full difference QTF (for comparisons with the full QTF).
QtfTable newman_table_from_diagonal(const Qtf& qtf, NewmanForm form);

/// Preferred drift file for Newman: control surface (.7: all six DOFs, converges like the far
/// field), then pressure (.9: all DOFs, most sensitive to the panel mesh), then momentum (.8:
/// surge, sway, yaw only). Returns false when none is present.
bool preferred_drift_method(const HydroDatabase& db, DriftMethod& method);

/// Position of a frequency on the table grid: value = (1 - w) v[i0] + w v[i1] (ends held).
struct OmegaBracket {
  size_t i0 = 0, i1 = 0;
  double w = 0.0;
  bool outside = false;  ///< the frequency lies outside the grid (end value held)
};
OmegaBracket bracket_omega(const std::vector<double>& grid, double omega);

/// Value of one matrix at two bracketed frequencies: piecewise linear on the two triangles of the
/// grid cell, split along its (omega_i0, omega_j0)-(omega_i1, omega_j1) diagonal (u = a.w, v = b.w):
///   u >= v: (1-u) M00 + (u-v) M10 + v M11,   u < v: (1-v) M00 + (v-u) M01 + u M11.
/// On the main diagonal omega1 = omega2 only diagonal values enter (the mean drift is interpolated
/// from the drift coefficients alone), the surface is continuous, it commutes with transposition
/// and it reproduces the arithmetic Newman form exactly.
inline Complex interp2(const CMatX& m, const OmegaBracket& a, const OmegaBracket& b) {
  const auto i0 = static_cast<Eigen::Index>(a.i0), i1 = static_cast<Eigen::Index>(a.i1);
  const auto j0 = static_cast<Eigen::Index>(b.i0), j1 = static_cast<Eigen::Index>(b.i1);
  const double u = a.w, v = b.w;
  if (u >= v) return (1.0 - u) * m(i0, j0) + (u - v) * m(i1, j0) + v * m(i1, j1);
  return (1.0 - v) * m(i0, j0) + (v - u) * m(i0, j1) + u * m(i1, j1);
}

/// Mean of two headings on the circle [deg] (beta1 + half the wrapped difference).
double mean_heading_deg(double beta1_deg, double beta2_deg);

/// Point evaluation: Q(omega1, omega2) at the (mean) heading of two components.
/// Throws ConfigError when the heading is outside a grid that does not cover the circle.
Complex qtf_value(const QtfTable& t, size_t dof, double omega1, double omega2, double beta1_deg, double beta2_deg);

/// The table blended to one heading [deg]: [dof] matrices on t.omega.
std::vector<CMatX> qtf_at_heading(const QtfTable& t, double heading_deg);

}  // namespace coral::hydro
