#pragma once
/// Wave forces given as functions of time only: the first-order excitation synthesised from
/// X(ω, β) for the components of the case's sea, and the second-order difference/sum force of
/// coral-qtf's synthesis. Both are evaluated at the bodies' mean (rest) positions — the linear
/// (first-order) and the second-order diffraction theories both define them there — and ramped
/// with load_ramp(t, T_r). They are generalised forces conjugate to the bodies' displacement ξ:
/// the moments reach the bodies as J_l⁻ᵀ(θ) q_θ (load_common.hpp add_generalised_force), so that
/// the mean drift moment of a pitched, yawing hull does no work over a closed cycle; the only
/// state dependence (and tangent) is that map's.
///
/// First order: F(t) = r(t) Re Σ_n c_n e^{iω_n t}, c_n = A_n X(ω_n, β_n) (A_n = a_n e^{iφ_n}, the
/// complex amplitude of component n at the inertial origin, env::WaveComponents; X per unit
/// amplitude with its phase referred to the inertial origin, as freq::FrequencySystem::excitation).
///  - direct: the sum at every call (O(components × DOFs));
///  - precomputed: the record on t_k = k Δt by env::WaveSynthesis (one inverse FFT per DOF on a
///    record-length grid, periodic with the record length; the direct sum otherwise), linearly
///    interpolated between samples (error ≈ (ω Δt)²/8 of the amplitude).
#include <string>
#include <vector>

#include "coral/core/types.hpp"
#include "coral/env/wave_realisation.hpp"
#include "coral/hydro/qtf_synthesis.hpp"
#include "coral/sim/system_state.hpp"

namespace coral::sim {

/// A force record on a uniform grid t_k = k dt (k < samples) for some system DOFs.
struct ForceSeries {
  double dt = 0.0;
  bool periodic = false;          ///< wrap with period samples dt (record-length grids)
  std::vector<int> dofs;          ///< system DOF of each column
  MatX values;                    ///< samples x dofs [N, N m]
  /// Linear interpolation at t (periodic wrap, or the end values held outside a non-periodic record).
  double at(size_t column, double t) const;
};

class WaveExcitationLoad final : public Load {
 public:
  enum class Mode { kDirect, kPrecomputed };
  /// coefficient: ndof x components (system DOFs), c_n per DOF; omega: the components' frequencies.
  /// kPrecomputed synthesises the record for t in [0, duration] with step dt.
  WaveExcitationLoad(std::string name, const env::WaveComponents& components, const CMatX& coefficient, Mode mode,
                     double ramp, double dt, double duration);
  const std::string& name() const override { return name_; }
  void add(const SystemState& state, Eigen::Ref<VecX> force, LoadJacobian* jacobian) const override;
  Mode mode() const { return mode_; }
  bool uses_fft() const { return fft_; }
  /// Generalised force without ramp at t (all system DOFs, as at rest), for tests.
  void force_at(double t, Eigen::Ref<VecX> force) const;

 private:
  /// r × the force of each DOF in dofs_ at t, into value_.
  void values_at(double t, double r) const;

  std::string name_;
  Mode mode_;
  double ramp_;
  bool fft_ = false;
  std::vector<int> dofs_;         ///< DOFs with a non-zero coefficient
  std::vector<double> omega_;
  CMatX coef_;                    ///< dofs_ x components
  ForceSeries series_;
  mutable VecX value_;            ///< work space of add() (one value per DOF of dofs_)
};

/// Second-order force from a synthesised record (hydro::QtfSynthesis): difference (mean + slow
/// drift) and sum frequency parts added, ramped. `dofs`: system DOF of each record DOF.
class SecondOrderLoad final : public Load {
 public:
  SecondOrderLoad(std::string name, const hydro::SecondOrderRecord& record, std::vector<int> dofs, double ramp,
                  bool periodic);
  const std::string& name() const override { return name_; }
  void add(const SystemState& state, Eigen::Ref<VecX> force, LoadJacobian* jacobian) const override;
  const ForceSeries& series() const { return series_; }

 private:
  std::string name_;
  double ramp_;
  ForceSeries series_;
  mutable VecX value_;            ///< work space of add() (one value per record DOF)
};

}  // namespace coral::sim
