#pragma once
/// Radiation memory of the bodies of one WAMIT group (DESIGN.md, THEORY-NOTES §1, eq. 2.14):
///   F_rad(t) = −A(∞) ẍ(t) − μ(t),   μ(t) = ∫₀ᵗ K(t − τ) ẋ(τ) dτ,
/// all 6n×6n pairs of the group (cross-body terms included), ẋ the generalised velocities (ẋ, ω)
/// in inertial axes, zero before t = 0.
///
/// Convolution (RadiationLoad): K sampled at t_k = k Δt (Δt = the integrator step, the kernels
/// computed on that grid by hydro::compute_retardation), truncated at the kernel length
/// T_K = L Δt, trapezoidal rule over the committed velocities (ring buffer, L + 1 samples):
///   μ(t_c + h) ≈ h/2 [K(0) v + K(h) v_c] + Σ_{m≥1} w_m K(h + m Δt) v_{c−m},
/// w_m = Δt except Δt/2 at the oldest sample (τ = 0 or τ = t − T_K), v the trial velocity.
/// h = Δt (the normal step) uses the history part precomputed in commit(), so add() costs
/// O(pairs); any other h sums the history with K linearly interpolated (O(pairs L)).
/// Damping tangent: h/2 K(0); mass tangent: A(∞).
///
/// State space (RadiationStateSpaceLoad): μ = C z, ż = A z + B v (hydro::StateSpaceModel, the
/// coral-irf fit), integrated by the trapezoidal rule with the integrator step Δt:
///   z_{n+1} = P z_n + Q (v_n + v_{n+1}),  P = (I − Δt/2 A)⁻¹ (I + Δt/2 A),  Q = (I − Δt/2 A)⁻¹ Δt/2 B,
/// so μ_{n+1} = C P z_n + C Q v_n + C Q v (damping tangent C Q). A trial at t_c + h with h ≠ Δt
/// is interpolated linearly in h between μ(t_c) and the full step (documented approximation).
#include <span>
#include <string>
#include <vector>

#include "coral/core/types.hpp"
#include "coral/hydro/state_space.hpp"
#include "coral/sim/system_state.hpp"

namespace coral::sim {

/// Kernels of one group in its local DOFs (6 per body of the group).
struct RadiationKernels {
  std::vector<int> dofs;          ///< system DOF of every local DOF
  MatX a_inf;                     ///< local A(∞) [kg, kg m, kg m²]
  double dt = 0.0;                ///< [s] sample step (must equal the integrator step)
  struct Pair {
    int i = 0, j = 0;             ///< local DOFs (row: force, column: velocity)
    std::vector<double> k;        ///< K(m dt), m = 0..L [N/(m/s), N/(rad/s), N m/(m/s), N m/(rad/s)]
  };
  std::vector<Pair> pairs;        ///< non-negligible pairs only
  size_t samples() const { return pairs.empty() ? 1 : pairs.front().k.size(); }
};

class RadiationLoad final : public Load {
 public:
  /// `added_mass`: return −A(∞) ẍ with its mass tangent (false: the integrator holds A(∞)).
  RadiationLoad(std::string name, RadiationKernels kernels, bool added_mass = true);
  const std::string& name() const override { return name_; }
  void add(const SystemState& state, Eigen::Ref<VecX> force, LoadJacobian* jacobian) const override;
  void commit(const SystemState& state) override;
  void save_state(std::vector<double>& out) const override;
  void restore_state(std::span<const double>& in) override;
  const RadiationKernels& kernels() const { return kernels_; }
  /// μ(t) at the last committed state [N, N m] (local DOFs), for diagnostics.
  const VecX& memory() const { return last_memory_; }

 private:
  void velocities(const SystemState& state, VecX& v) const;
  double kernel_at(const RadiationKernels::Pair& p, double t) const;
  std::string name_;
  RadiationKernels kernels_;
  bool added_mass_;
  int n_ = 0;                     ///< local DOFs
  size_t capacity_ = 1;           ///< L + 1
  MatX history_;                  ///< n x capacity ring buffer of committed velocities
  size_t head_ = 0, count_ = 0;   ///< newest sample column, number of samples held
  double t_commit_ = 0.0;
  bool committed_ = false;
  VecX next_history_;             ///< history part of μ(t_c + dt) (all terms but h/2 K(0) v)
  VecX last_memory_;
  mutable VecX v_;                ///< scratch (sized once)
  std::vector<double> k0_;        ///< K(0) per pair
};

class RadiationStateSpaceLoad final : public Load {
 public:
  RadiationStateSpaceLoad(std::string name, std::vector<int> dofs, MatX a_inf, const hydro::StateSpaceModel& model,
                          double dt, bool added_mass = true);
  const std::string& name() const override { return name_; }
  void add(const SystemState& state, Eigen::Ref<VecX> force, LoadJacobian* jacobian) const override;
  void commit(const SystemState& state) override;
  void save_state(std::vector<double>& out) const override;
  void restore_state(std::span<const double>& in) override;

 private:
  std::string name_;
  std::vector<int> dofs_;
  MatX a_inf_;
  bool added_mass_;
  double dt_;
  MatX c_, p_, q_, cq_, cp_;
  VecX z_, zs_, v_c_, mu_c_, mu_next_base_;
  mutable VecX v_, mu_;
  double t_commit_ = 0.0;
  bool committed_ = false;
};

}  // namespace coral::sim
