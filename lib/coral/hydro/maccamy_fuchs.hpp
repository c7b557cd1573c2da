#pragma once
/// Linear wave diffraction by a vertical circular column (MacCamy & Fuchs 1954, "Wave forces
/// on piles: a diffraction theory", Beach Erosion Board TM-69; Sarpkaya & Isaacson 1981,
/// Mechanics of Wave Forces on Offshore Structures, sec. 6.3), finite depth h, applied strip
/// by strip over the wetted length of a column (no free-surface or end correction of the
/// diffraction: each horizontal slice sees the two-dimensional solution).
///
/// Convention (DESIGN.md / env/airy.hpp): eta = Re{A e^{i(omega t - k(x cos b + y sin b))}},
/// Z(z) = cosh k(z+h)/cosh kh, outgoing waves H^(2)_m(kr). Per unit length and unit amplitude
/// the horizontal force along the propagation direction of a column of radius a centred at
/// (x_c, y_c) is
///
///   f(z) = rho g a Z(z) C(ka) exp(-i k (x_c cos b + y_c sin b)),   C(ka) = 4 / (ka H1'(ka))   (MF1)
///
/// with H1' = J1' - i Y1' (derivative of the Hankel function of the second kind). Written as a
/// Morison inertia force, f = rho C_M pi a^2 du/dt e^{-i delta} with
///
///   C_M(ka) = 4 / (pi (ka)^2 |H1'(ka)|),   delta(ka) = atan2(J1'(ka), Y1'(ka))                 (MF2)
///
/// (delta: phase lag behind the Morison inertia force; ka -> 0: C_M -> 2, delta -> 0).
///
/// Mean drift (far field, momentum flux of the scattered waves, Maruo 1960 / Newman 1967):
/// for a column through the whole depth the mean force per unit amplitude squared is
///
///   F = (1/2) rho g (c_g / c) sigma_tr,   k sigma_tr = 4 sum_{n=-inf}^{inf} (|c_|n||^2 - Re c_|n| c*_|n+1|),
///   c_m = -J_m'(ka) / H_m'(ka)                                                                (MF3)
///
/// along the wave direction (deep water, ka -> inf: F -> (2/3) rho g a, Havelock 1940). For a
/// column of draft d < h it is multiplied by the part of the incident energy flux above z = -d,
/// int_{-d}^0 Z^2 dz / int_{-h}^0 Z^2 dz (an approximation: the truncated column's own scattering
/// below its keel is ignored). Bessel functions: Boost.Math.
#include "coral/core/types.hpp"

namespace coral::hydro {

/// C(ka) of (MF1) [-]; ka > 0.
Complex maccamy_fuchs_coefficient(double ka);
/// C_M of (MF2) [-].
double maccamy_fuchs_inertia_coefficient(double ka);
/// delta of (MF2) [rad], in [0, pi/2).
double maccamy_fuchs_phase_lag(double ka);
/// k sigma_tr of (MF3) [-] (a bottom-mounted column; depth enters only through k).
double maccamy_fuchs_drift_cross_section(double ka);

/// Depth integrals of Z(z) = cosh k(z+h)/cosh kh between z1 < z2 <= 0 (stable exponential
/// forms; depth <= 0 or inf: deep water, Z = e^{kz}).
struct DepthIntegrals {
  double z = 0.0;    ///< int Z dz [m]
  double zz = 0.0;   ///< int z Z dz [m^2]
  double z2 = 0.0;   ///< int Z^2 dz [m]
};
DepthIntegrals depth_integrals(double k, double depth, double z1, double z2);

/// A vertical circular column in the inertial frame (axis at (x, y), wetted from z_bottom to
/// min(z_top, 0)).
struct VerticalColumn {
  double x = 0.0, y = 0.0;    ///< axis position [m]
  double radius = 0.0;        ///< [m]
  double z_bottom = 0.0;      ///< [m] < 0
  double z_top = 0.0;         ///< [m]
};

/// Horizontal diffraction force and its moments (MF1 integrated over the wetted length)
/// about `ref` (inertial), per unit wave amplitude [N/m, N m/m]; heave and yaw are 0.
CVec6 maccamy_fuchs_excitation(const VerticalColumn& c, const Vec3& ref, double omega, double heading_rad,
                               double depth, double rho, double g);

/// Mean drift force of the column per unit amplitude squared [N/m^2, N m/m^2] from (MF3):
/// force along the heading applied on the axis at the waterline, so the yaw moment about
/// `ref` is (x_c - x_ref) F_y - (y_c - y_ref) F_x and heave, roll and pitch are 0.
Vec6 maccamy_fuchs_mean_drift(const VerticalColumn& c, const Vec3& ref, double omega, double heading_rad,
                              double depth, double rho, double g);

/// The heading-independent part of the two functions above for one column and frequency
/// (Bessel functions and depth integrals evaluated once; then each heading is cheap).
struct ColumnWave {
  double k = 0.0;            ///< wave number [rad/m]
  Complex force{0.0, 0.0};   ///< int f dz / phase [N/m]
  Complex moment{0.0, 0.0};  ///< int (z - z_ref) f dz / phase [N m/m]
  double drift = 0.0;        ///< mean drift force magnitude [N/m^2]
};
ColumnWave column_wave(const VerticalColumn& c, double z_ref, double omega, double depth, double rho, double g);
CVec6 maccamy_fuchs_excitation(const VerticalColumn& c, const ColumnWave& w, const Vec3& ref, double heading_rad);
Vec6 maccamy_fuchs_mean_drift(const VerticalColumn& c, const ColumnWave& w, const Vec3& ref, double heading_rad);

}  // namespace coral::hydro
