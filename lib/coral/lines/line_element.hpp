#pragma once
/// Static element residual and consistent tangent of the slender-rod element
/// (Garrett 1982; Yang 2009 eq. 2.113–2.143).
///
/// Element of unstretched length L, ξ = (s − s0)/L. Position: cubic Hermite
///   r(ξ) = N1 r1 + N2 r1' + N3 r2 + N4 r2',
///   N1 = 1 − 3ξ² + 2ξ³, N2 = L(ξ − 2ξ² + ξ³), N3 = 3ξ² − 2ξ³, N4 = L(ξ³ − ξ²)   [eq. 2.119]
/// Multiplier: quadratic Lagrange λ(ξ) = P1 λ1 + P2 λm + P3 λ2,
///   P1 = 1 − 3ξ + 2ξ², P2 = 4ξ(1 − ξ), P3 = ξ(2ξ − 1)                            [eq. 2.120]
/// Weak form (statics, [eq. 2.117–2.118, 2.139–2.140]) with a stretch measure c(r'):
///   R_U = ∫ [ EI r''·δr'' + λ ∇c(r')·δr' − q(r, r')·δr ] ds − Σ F_point·δr(s_p)
///   G_m = ∫ P_m [ c(r') − λ/EA ] ds
/// Garrett: c = ½(r'·r' − 1) (λ r' is the axial force, so T ≈ λ|r'|);
/// Hookean (default): c = |r'| − 1, ∇c = t = r'/|r'|, so λ is exactly the effective
/// tension T = EA ε of a linear-elastic line with strain ε on the unstretched length
/// (the elastic catenary's law) when EI = 0. Either law gives a symmetric elastic tangent:
///   ∂R/∂U = ∫ EI C''C'' + λ C'ᵀ∇²c C' − C ∂q/∂U,  ∂R/∂λ = ∫ C'ᵀ∇c P,
///   ∂G/∂U = (∂R/∂λ)ᵀ,  ∂G/∂λ = −∫ P Pᵀ/EA.
/// Drag and friction loads make the load part non-symmetric.
#include <Eigen/Dense>

#include "coral/lines/line_model.hpp"

namespace coral::lines {

using Vec15 = Eigen::Matrix<double, 15, 1>;
using Mat15 = Eigen::Matrix<double, 15, 15>;

/// Stretch measure c(r') of the constraint c(r') = λ/EA.
enum class StretchLaw { kHookean, kGarrett };
const char* to_string(StretchLaw law);

/// Shape functions of the element at ξ (already divided by L for derivatives in s).
struct ElementShape {
  double c0[4], c1[4], c2[4];  ///< N_k, dN_k/ds, d²N_k/ds² for (r1, r1', r2, r2')
  double p[3];                 ///< P1, P2, P3 for (λ1, λm, λ2)
  static ElementShape at(double xi, double length);
};
/// Offsets of (r1, r1', r2, r2') and of (λ1, λm, λ2) within the 15 element unknowns.
inline constexpr int kGroupOffset[4] = {0, 3, 8, 11};
inline constexpr int kLambdaOffset[3] = {6, 7, 14};

/// Controls of the static load evaluation.
struct StaticLoadOptions {
  double load_factor = 1.0;    ///< multiplies current drag and attachment forces (load stepping)
  StretchLaw stretch = StretchLaw::kHookean;
  double ei_floor = 0.0;       ///< [N m^2] numerical minimum EI (keeps slack EI = 0 lines non-singular)
};

/// Distributed static load per unstretched length q(r, r') [N/m] at a point of a line of
/// type `type`: wet weight, steady Morison drag on the normal (and axial) relative
/// velocity [Yang 2009 eq. 2.109], seabed penalty contact and regularised friction
/// (relative to the reference position r_ref). Fills ∂q/∂r and ∂q/∂r' when non-null.
Vec3 static_line_load(const LineModel& model, const LineType& type, const Vec3& r, const Vec3& a, const Vec3& r_ref,
                      double load_factor, Mat3* dq_dr, Mat3* dq_da);

/// Residual (and tangent when K != nullptr) of element e at unknowns y_e (15 values,
/// layout r1, r1', λ1, λm, r2, r2', λ2); y_ref: reference unknowns for seabed friction.
void element_statics(const LineModel& model, int e, const double* y_e, const double* y_ref,
                     const StaticLoadOptions& opt, Vec15& R, Mat15* K);

/// Seabed reaction of element e divided by its wet weight per length, ∫ N ds / w̃ [m], with the
/// element's own quadrature (so it balances the end reactions exactly: the laid length).
double element_seabed_length(const LineModel& model, int e, const double* y_e);

/// Position, tangent r' and λ at local coordinate ξ of element e.
void element_interpolate(const LineModel& model, int e, const double* y_e, double xi, Vec3* r, Vec3* a, double* lambda,
                         Vec3* r2 = nullptr);

}  // namespace coral::lines
