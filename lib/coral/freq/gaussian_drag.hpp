#pragma once
/// Expectations of the quadratic drag law over Gaussian relative velocities, used by the
/// stochastic (equivalent) linearisation (Borgman 1967; Wolfram 1999): the linear
/// matrix minimising the mean-square error of f(v) = |v| v for v ~ N(mu, Sigma) is
/// E[grad f] = E[|v| I + v v^T / |v|].
#include <Eigen/Dense>

namespace coral::freq {

/// E|v| for a scalar v ~ N(mean, sigma^2):
/// sigma sqrt(2/pi) exp(-mean^2 / 2 sigma^2) + mean erf(mean / (sigma sqrt 2)).
double expected_abs(double mean, double sigma);

/// Equivalent linear coefficient of the scalar law |v| v: E[2 |v|]; = sqrt(8/pi) sigma for zero mean.
inline double equivalent_linear_1d(double mean, double sigma) { return 2.0 * expected_abs(mean, sigma); }

/// E[|v| I + v v^T / |v|] for a 2-vector v ~ N(mean, cov). Exact (closed form) when the
/// distribution is one-dimensional along a line through the origin; otherwise Gauss–Hermite
/// quadrature in the principal axes (40 x 40 nodes). The integrand has a kink at v = 0, which limits
/// the rule to about 1e-3 relative (measured: 1.06e-3 isotropic zero mean, 8e-4 anisotropic with a
/// mean, up to 1e-2 for a nearly one-dimensional covariance that still takes the 2-D branch; see
/// tests/unit/freq/test_gaussian_drag.cpp).
Eigen::Matrix2d equivalent_linear_2d(const Eigen::Vector2d& mean, const Eigen::Matrix2d& cov);

}  // namespace coral::freq
