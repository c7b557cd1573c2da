#pragma once
/// 3-D Euler–Bernoulli frame element (THEORY-NOTES §5, Yang 2009 §2.4 [2.74–2.80]): two nodes with
/// six DOFs each (u, v, w, θx, θy, θz), axial, torsion and bending in the two principal planes,
/// consistent mass (translational ρA and torsional ρI_p; bending rotary inertia neglected).
///
/// Local axes: x from node 1 to node 2; reference section axes z₀ = the component of global Z normal
/// to x (global X when the member is within 1e-6 of vertical), y₀ = z₀ × x; the principal axes are
/// y₀, z₀ turned by the roll angle β about x: y = cos β y₀ + sin β z₀, z = −sin β y₀ + cos β z₀.
/// I_y is the second moment about local y (bending in the x–z plane), I_z about local z (x–y plane).
/// Global matrices K = Tᵀ K_l T, M = Tᵀ M_l T, T = diag(λ, λ, λ, λ), λ rows = local axes.
#include "coral/connect/connector.hpp"

namespace coral::connect {

struct FrameSection {
  double E = 0.0;        ///< Young's modulus [Pa]
  double G = 0.0;        ///< shear modulus [Pa]
  double A = 0.0;        ///< area [m²]
  double Iy = 0.0;       ///< second moment about local y [m⁴]
  double Iz = 0.0;       ///< second moment about local z [m⁴]
  double J = 0.0;        ///< torsion constant [m⁴]
  double density = 0.0;  ///< [kg/m³] (0: massless)
  double Ip = 0.0;       ///< polar moment for the torsional inertia [m⁴] (0: Iy + Iz)
  double fibre_y = 0.0;  ///< extreme fibre distance along local y [m] (stress output)
  double fibre_z = 0.0;  ///< extreme fibre distance along local z [m]
};

/// Local stiffness [N/m, N, N m] and consistent mass [kg, kg m, kg m²] of an element of length L.
Mat12 frame_local_stiffness(const FrameSection& s, double L);
Mat12 frame_local_mass(const FrameSection& s, double L);
/// λ (rows: local x, y, z in global axes) of a member from x1 to x2 with roll angle β [rad].
Mat3 frame_axes(const Vec3& x1, const Vec3& x2, double roll);
/// T = diag(λ, λ, λ, λ).
Mat12 frame_transform(const Mat3& lambda);

/// End forces of an element in local axes (on the element at node 1 and node 2: N, Vy, Vz, T, My, Mz)
/// and the largest normal stress at each end |N|/A + |My| c_z / I_y + |Mz| c_y / I_z [Pa].
struct FrameEndForces {
  Vec12 local = Vec12::Zero();
  double stress[2] = {0.0, 0.0};
};
FrameEndForces frame_end_forces(const FrameSection& s, double L, const Mat3& lambda, const Vec12& u_global);

}  // namespace coral::connect
