#pragma once
/// Dynamic residual and tangent of one slender-rod element (statics of line_element.hpp plus
/// inertia, added mass, Morison drag and inertia with waves and current, seabed damping and
/// internal axial damping), evaluated in one pass with precomputed Gauss-point shape functions.
///
/// Per unstretched length at a Gauss point (t = r'/|r'|, l = |r'|, "sub" the submerged fraction,
/// smoothed over one diameter around z = 0):
///   f = M_g r̈ − sub ρ A_e l C_m (u̇ − (u̇·t) t) − sub ½ρ C_d D l |V_n| V_n − sub ½ρ C_d,ax π D l |V_t| V_t t
///       + c_b (ṙ·n) n (seabed) − (buoyancy smoothing),
///   M_g = m̃ I + sub ρ A_e l (C_a (I − t tᵀ) + C_a,ax t tᵀ),  C_m = 1 + C_a,
///   V = U_current(z) + u_wave − ṙ (relative velocity), V_t = V·t, V_n = V − V_t t,
/// added to the static residual ∫ [EI r''·δr'' + λ ∇c·δr' − q_s·δr] ds (weight, buoyancy, seabed
/// penalty and friction). The λ rows: ∫ P_m [c(r') + (BA/EA) ċ − λ/EA] ds.
/// Tangent J = ∂R/∂y + cc ∂R/∂ẏ + cm ∂R/∂ÿ (cm = 1/(β dt²), cc = γ/(β dt)), consistent, including
/// the direction dependence of the added mass and of the wave inertia load. The wave kinematics are
/// data of the step (evaluated once per step at the predicted Gauss-point positions, see
/// line_dynamics.hpp), so they carry no position derivative.
#include <vector>

#include "coral/lines/line_element.hpp"
#include "coral/lines/line_model.hpp"

namespace coral::lines {

inline constexpr int kGaussPoints = 5;

/// Everything about element e that does not change in time.
struct DynamicElementData {
  ElementShape sh[kGaussPoints];
  double W[kGaussPoints];     ///< Gauss weight × L [m]
  double ml = 0.0;            ///< m̃ = m + ρ_i A_i [kg/m]
  double ei = 0.0;            ///< max(EI, floor) [N m²]
  double inv_ea = 0.0;        ///< 1/EA [1/N]
  double ba_ea = 0.0;         ///< BA/EA [s] internal axial damping
  double cn0 = 0.0, ct0 = 0.0;  ///< ½ρ C_d D, ½ρ C_d,ax π D [kg/m²]
  double bw = 0.0;            ///< ρ g A_e [N/m]
  double dry_weight = 0.0;    ///< (m + ρ_i A_i) g [N/m]
  double add_n = 0.0, add_t = 0.0;  ///< ρ A_e C_a, ρ A_e C_a,ax [kg/m]
  double fk_n = 0.0;          ///< ρ A_e (1 + C_a) [kg/m]
  double diameter = 0.0;
  int type = 0;
  /// Residual fast path (dynamic_element without tangent): the Gauss-point shape values as matrix
  /// columns and the terms linear in the unknowns integrated once (same 5-point rule):
  ///   kb = EI Σ W N'' N''ᵀ (bending), mc = m̃ Σ W N Nᵀ (structural mass), wz = m̃ g Σ W N (dry
  ///   weight, vertical), pw = [W P_m] (λ rows), gl = Σ W P Pᵀ / EA (λ rows, −λ/EA term).
  Eigen::Matrix<double, 4, kGaussPoints> n0, n1;
  Eigen::Matrix<double, 3, kGaussPoints> pw;
  Eigen::Matrix4d kb, mc;
  Eigen::Vector4d wz;
  Eigen::Matrix3d gl;
  /// Point masses / forces inside the element: shape at the attachment and the attachment.
  struct Point {
    ElementShape sh;
    const Attachment* at = nullptr;
  };
  std::vector<Point> points;
};

/// Shared constants of the evaluation.
struct DynamicEvalContext {
  const LineModel* model = nullptr;          ///< the line (current, seabed, environment)
  const LineModel* static_model = nullptr;   ///< the same line without current (static loads)
  StretchLaw stretch = StretchLaw::kHookean;
  double cm = 0.0, cc = 0.0;                 ///< 1/(β dt²), γ/(β dt)
  /// Seabed plane cached (LineModel::Seabed recomputes its normal per call): penetration of p is
  /// seabed_offset − p·n.
  bool seabed = false;
  Vec3 seabed_normal = Vec3::UnitZ();
  double seabed_offset = 0.0, seabed_k = 0.0, seabed_mu = 0.0, seabed_l2 = 0.0;
  /// Current direction (cos, sin, 0) of model->current's heading, cached with the seabed.
  Vec3 current_dir = Vec3::UnitX();
  /// Fills the seabed and current-direction caches from ctx.model.
  void cache_seabed();
};

/// Builds the per-element data (ei_floor: numerical minimum EI per element).
DynamicElementData make_dynamic_element_data(const LineModel& model, int e, double ei_floor, double axial_damping_ratio);

/// Residual (and, when K != nullptr, tangent) of element e. Without K the residual is evaluated by
/// dynamic_element_residual (the same terms, linear parts precomputed). y, v, acc, y_ref: the element's 15
/// unknowns, their velocities and accelerations, and the friction reference. u_wave/du_wave: wave
/// velocity and acceleration at the element's Gauss points (nullptr: still water).
void dynamic_element(const DynamicEvalContext& ctx, const DynamicElementData& d, const double* y, const double* v,
                     const double* acc, const double* y_ref, const Vec3* u_wave, const Vec3* du_wave, Vec15& R,
                     Mat15* K);

/// Residual only (the K == nullptr case of dynamic_element): the linear terms (bending, structural
/// inertia, dry weight, λ/EA) by the element's precomputed matrices, the rest per Gauss point.
void dynamic_element_residual(const DynamicEvalContext& ctx, const DynamicElementData& d, const double* y,
                              const double* v, const double* acc, const double* y_ref, const Vec3* u_wave,
                              const Vec3* du_wave, Vec15& R);

/// Morison load per unstretched length [N/m] of the fluid on the line at one point (drag on the
/// relative normal and axial velocity plus Froude–Krylov + added-mass inertia of the normal wave
/// acceleration; not the added-mass reaction −ρ A_e C_a r̈_n), for diagnostics and tests.
Vec3 morison_load(const LineModel& model, const LineType& type, const Vec3& r, const Vec3& r_prime, const Vec3& rdot,
                  const Vec3& u_wave, const Vec3& du_wave);

}  // namespace coral::lines
