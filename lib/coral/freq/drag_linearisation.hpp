#pragma once
/// Equivalent linearisation of the quadratic drag of Morison members and of the bodies'
/// quadratic damping matrices, iterated to consistency with the response for one sea state.
///
/// Irregular sea (stochastic linearisation): each relative velocity is Gaussian with mean
/// (current) and covariance from the response spectrum,
///   Sigma = sum_d w_d int S(omega) Re{v(omega, beta_d) v^H} d omega,
/// and the drag law |v| v is replaced by E[grad(|v| v)] v (see gaussian_drag.hpp).
/// Body quadratic damping F_i = -B2_ij |x'_j| x'_j gives B_eq,ij = B2_ij sqrt(8/pi) sigma_j.
/// Regular wave (harmonic balance): the least-squares linear fit of the oscillating part of
/// |v| v over one period of v(phi) = U + Re{V e^{i phi}}; for a scalar without mean this is
/// 8/(3 pi) |V| (the same factor is used for the quadratic damping matrices).
#include <functional>
#include <string>
#include <vector>

#include "coral/core/types.hpp"
#include "coral/freq/frequency_system.hpp"

namespace coral::freq {

/// A sea state as the frequency solver sees it.
struct SeaInput {
  std::string name;
  /// Spectral density [m^2 s/rad] on the integration grid, or a single regular component.
  std::vector<double> omega;     ///< integration grid [rad/s] (regular: one value)
  std::vector<double> weight;    ///< quadrature weights d omega [rad/s] (regular: unused)
  std::vector<double> density;   ///< S(omega_k) (regular: unused)
  bool regular = false;
  double amplitude = 0.0;        ///< regular wave amplitude H/2 [m]
  std::vector<double> beta;      ///< directions [rad]
  std::vector<std::vector<double>> beta_weight;  ///< [direction][frequency], sum over directions = 1
  std::function<Vec3(const Vec3&)> current;  ///< mean current velocity at an inertial point [m/s] (may be empty)
};

/// Equivalent linear drag of one sea state.
struct DragLinearisation {
  MatX damping;                                  ///< 6N x 6N [N s/m, ...]
  std::vector<std::vector<Mat3>> strip_matrix;   ///< per body, per strip: force per length per velocity [N s/m^2]
  std::vector<std::vector<double>> point_coefficient;  ///< per body, per lumped point, axial [N s/m]
  std::vector<double> history;                   ///< relative change per iteration
  int iterations = 0;
  bool converged = false;

  /// Drag excitation F_d = sum J^T C u_wave at (omega, beta) per unit amplitude, added to `f`.
  void add_excitation(const FrequencySystem& sys, double omega, double beta, CVecX& f) const;
};

/// Iterates the linearisation for one sea state (tolerance on the relative change of the
/// drag damping matrix, Frobenius norm). Throws NumericalError if a solve fails.
DragLinearisation linearise_drag(const FrequencySystem& sys, const SeaInput& sea, double tolerance,
                                 int max_iterations);

}  // namespace coral::freq
