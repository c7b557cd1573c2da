#pragma once
/// Linear and simple body loads: extra stiffness/damping matrices, quadratic damping, a constant
/// or ramped external force, and the linear hydrostatics of WAMIT / member hulls.
///
/// All act on the small-motion displacement ξ = (x − x₀, θ) (BodyState::displacement, θ the
/// rotation vector of R R₀ᵀ) and the generalised velocity v = (ẋ, ω), inertial axes. Forces that
/// are functions of ξ (−K ξ, F₀ − C_h ξ) are generalised forces conjugate to ξ: their moments reach
/// the body as J_l⁻ᵀ(θ) q_θ (load_common.hpp add_generalised_force), which keeps them conservative
/// at large rotation. Tangents are exact: ∂ξ/∂δq = diag(I, J_l⁻¹(θ)) plus the map's own derivative.
#include <string>
#include <vector>

#include "coral/core/types.hpp"
#include "coral/sim/system_state.hpp"

namespace coral::sim {

/// Extra matrices of one body (case keys linear_stiffness, linear_damping, quadratic_damping):
///   F = −K ξ − B v − B2 (|v| ∘ v),   i.e. F_i = −Σ_j B2_ij |v_j| v_j   [N, N m],
/// −K ξ mapped as a generalised force (above), the damping terms acting on v directly.
/// K and B are about the reference point in inertial axes (the builder rotates the case's
/// body-axis matrices with the rest orientation, as coral-rao does); B2 acts on v as given.
class LinearMatrixLoad final : public Load {
 public:
  LinearMatrixLoad(std::string name, int body, const Mat6& stiffness, const Mat6& damping, const Mat6& quadratic);
  const std::string& name() const override { return name_; }
  void add(const SystemState& state, Eigen::Ref<VecX> force, LoadJacobian* jacobian) const override;

 private:
  std::string name_;
  int body_;
  Mat6 k_, b_, b2_;
};

/// A force and moment [N, N m] in inertial axes on one body, applied at a body point p (body
/// frame, from the reference point; moment (R p) × f added), scaled by
///   s(t) = 0 before start, ramp_factor((t − start) / ramp) while ramping, 1 after, 0 from release on
/// (ramp_factor: half cosine, load_common.hpp). Static tests: ramp, no release; free decay: release.
struct ExternalForce {
  Vec3 force = Vec3::Zero();     ///< [N] inertial axes
  Vec3 moment = Vec3::Zero();    ///< [N m] inertial axes
  Vec3 point = Vec3::Zero();     ///< [m] body frame, from the reference point
  double start = 0.0;            ///< [s]
  double ramp = 0.0;             ///< [s] 0: full force from start
  double release = -1.0;         ///< [s] < 0: never released
  double factor(double t) const;
};

class ExternalForceLoad final : public Load {
 public:
  ExternalForceLoad(std::string name, int body, const ExternalForce& f);
  const std::string& name() const override { return name_; }
  void add(const SystemState& state, Eigen::Ref<VecX> force, LoadJacobian* jacobian) const override;

 private:
  std::string name_;
  int body_;
  ExternalForce f_;
};

/// Linear hydrostatics of all bodies: generalised force q = F₀ − C_h ξ (6N, mapped as above), with
///  - F₀ the buoyancy at rest (force ρ g ∇ up through the centre of buoyancy; generalised about
///    each reference point),
///  - C_h the 6N×6N restoring matrix WITHOUT the weight of the bodies (the rigid bodies apply
///    m g at their instantaneous CoG, whose linearisation is the weight term −m g z_G of C):
///    C_h = C_total − C_weight − K_linear with C_total as coral-rao (WAMIT C, weight term counted
///    once per hst_includes_weight, buoyant members). Cross-body blocks of multi-body WAMIT runs kept.
class HydrostaticLoad final : public Load {
 public:
  HydrostaticLoad(std::string name, VecX rest_force, MatX stiffness);
  const std::string& name() const override { return name_; }
  void add(const SystemState& state, Eigen::Ref<VecX> force, LoadJacobian* jacobian) const override;
  const MatX& stiffness() const { return c_; }
  const VecX& rest_force() const { return f0_; }

 private:
  std::string name_;
  VecX f0_;
  MatX c_;
  std::vector<int> active_;  ///< bodies with a non-zero block row
};

}  // namespace coral::sim
