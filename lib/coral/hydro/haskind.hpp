#pragma once
/// Radiation damping from wave excitation by the Haskind relation (energy
/// conservation of the radiated waves), finite depth:
///
///   B_ij(omega) = k / (8 pi rho g c_g) int_0^{2 pi} Re{ X_i(beta) conj(X_j(beta)) } d beta     (H1)
///
/// with X the excitation per unit wave amplitude [N/m, N m/m], k the wave number of
/// omega^2 = g k tanh kh and c_g = (omega / 2k)(1 + 2kh / sinh 2kh) the group velocity
/// (Newman 1962, "The exciting forces on fixed bodies in waves", J. Ship Res. 6;
/// Newman 1977, Marine Hydrodynamics, sec. 6.18, eq. 165 in deep water; WAMIT User
/// Manual v7 sec. 4.4 for finite depth). Deep water (c_g = g / 2 omega):
/// B_ij = omega^3 / (4 pi rho g^3) int X_i X_j* d beta.
///
/// The heading integral needs X over the whole circle. Data given on part of it are
/// completed by a declared symmetry:
/// - kNone: the headings already cover the circle (the gap between the last heading
///   and the first + 360 deg is no larger than the largest step of the grid);
/// - kXzPlane: body symmetric about the xz plane (y -> -y): X_i(-beta) = s_i X_i(beta)
///   with s = (+1, -1, +1, -1, +1, -1) for surge..yaw; the data must cover [0, 180] deg
///   (or [-180, 0]); the mirrored headings are added;
/// - kAxisymmetric: body symmetric about the z axis; one heading beta0 is enough and
///   X(beta) is X(beta0) rotated by beta - beta0: force (F_x, F_y) and moment (M_x, M_y)
///   rotate as plane vectors, heave and yaw are unchanged.
/// The completed periodic data are integrated by the trapezoidal rule (exact for
/// trigonometric polynomials of order below the number of intervals; heading values
/// listed twice, e.g. -180 and 180, are used once).
#include <string>
#include <string_view>
#include <vector>

#include "coral/core/types.hpp"

namespace coral::hydro {

class HydroDatabase;

enum class HeadingSymmetry { kNone, kXzPlane, kAxisymmetric };
std::string to_string(HeadingSymmetry s);                 ///< "none" | "xz" | "axisymmetric"
HeadingSymmetry parse_heading_symmetry(std::string_view s);  ///< throws std::invalid_argument

/// Excitation of one frequency on a set of headings: x[h] are the ndof values at headings_deg[h].
struct HeadingSamples {
  std::vector<double> headings_deg;
  std::vector<CVecX> x;
};

/// Completes the samples over the full circle (symmetry rules above) and returns them on
/// distinct headings in [0, 360) deg, ascending. Throws std::invalid_argument when the
/// symmetry cannot complete the circle (e.g. kNone on 0..180 only).
HeadingSamples complete_circle(const HeadingSamples& s, HeadingSymmetry symmetry);

/// int_0^{2 pi} Re{X_i conj X_j} d beta [N^2/m^2 rad ...] over the completed circle (trapezoid,
/// non-uniform steps allowed). ndof x ndof, symmetric.
MatX heading_integral(const HeadingSamples& full_circle);

/// Factor k / (8 pi rho g c_g) of (H1) [s/(kg m^... )]; depth <= 0 or inf = deep water.
double haskind_factor(double omega, double depth, double rho, double g);

/// B(omega) [kg/s, kg m/s, kg m^2/s] from (H1) for one frequency.
MatX haskind_damping(double omega, const HeadingSamples& samples, HeadingSymmetry symmetry, double depth,
                     double rho, double g);

/// B(omega) at every excitation frequency of a database (its excitation table, SI).
/// Returns one matrix per db.excitation_omega() entry.
std::vector<MatX> haskind_damping(const HydroDatabase& db, HeadingSymmetry symmetry, double depth, double rho,
                                  double g);

}  // namespace coral::hydro
