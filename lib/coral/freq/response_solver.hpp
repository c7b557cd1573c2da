#pragma once
/// Solution of the frequency-domain equations on a grid of frequencies for several headings.
#include <vector>

#include "coral/core/types.hpp"
#include "coral/freq/frequency_system.hpp"

namespace coral::freq {

struct DragLinearisation;

class ResponseSolver {
 public:
  /// Precomputes Z0(omega) = K - omega^2 (M + A) + i omega (B + B_lin) for every omega of the grid
  /// and the wave excitation for every heading beta [rad].
  ResponseSolver(const FrequencySystem& sys, std::vector<double> omega, std::vector<double> beta);

  const std::vector<double>& omega() const { return omega_; }
  const FrequencySystem& system() const { return sys_; }

  const std::vector<double>& beta() const { return beta_; }

  /// Responses per unit wave amplitude: x[h] is ndof x n_omega for heading beta[h].
  /// With `drag` the linearised drag damping and excitation are included; `drag_force`, when
  /// given, holds that drag excitation per heading (ndof x n_omega) instead of recomputing it.
  void solve(const DragLinearisation* drag, std::vector<CMatX>& x,
             const std::vector<CMatX>* drag_force = nullptr) const;

  /// Wave excitation per unit amplitude, ndof x n_omega, for heading index h.
  const CMatX& excitation(size_t h) const { return f_[h]; }

 private:
  const FrequencySystem& sys_;
  std::vector<double> omega_, beta_;
  std::vector<CMatX> z0_;
  std::vector<CMatX> f_;
};

}  // namespace coral::freq
