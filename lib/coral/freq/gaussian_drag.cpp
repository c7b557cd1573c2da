#include "coral/freq/gaussian_drag.hpp"

#include <cmath>
#include <vector>

#include "coral/core/types.hpp"

namespace coral::freq {

double expected_abs(double mean, double sigma) {
  if (sigma <= 0.0) return std::abs(mean);
  const double z = mean / (sigma * std::sqrt(2.0));
  return sigma * std::sqrt(2.0 / kPi) * std::exp(-z * z) + mean * std::erf(z);
}

namespace {

/// Gauss–Hermite nodes/weights for the standard normal (probabilists'), by Golub–Welsch.
struct NormalQuadrature {
  std::vector<double> x, w;
  explicit NormalQuadrature(int n) {
    Eigen::MatrixXd j = Eigen::MatrixXd::Zero(n, n);
    for (int i = 1; i < n; ++i) j(i, i - 1) = j(i - 1, i) = std::sqrt(static_cast<double>(i));
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(j);
    for (int i = 0; i < n; ++i) {
      x.push_back(es.eigenvalues()(i));
      const double v = es.eigenvectors()(0, i);
      w.push_back(v * v);
    }
  }
};

const NormalQuadrature& quadrature() {
  static const NormalQuadrature q(40);
  return q;
}

}  // namespace

Eigen::Matrix2d equivalent_linear_2d(const Eigen::Vector2d& mean, const Eigen::Matrix2d& cov) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(0.5 * (cov + cov.transpose()));
  Eigen::Vector2d lam = es.eigenvalues().cwiseMax(0.0);
  const Eigen::Matrix2d p = es.eigenvectors();  // columns: principal directions (ascending variance)
  const double s_max = std::sqrt(lam(1)), s_min = std::sqrt(lam(0));
  const double scale = std::max(s_max, mean.norm());
  if (scale <= 0.0) return Eigen::Matrix2d::Zero();
  const Eigen::Vector2d d = p.col(1);
  const double mu_par = mean.dot(d);
  const double mu_perp = (mean - mu_par * d).norm();
  if (s_min <= 1e-6 * scale && mu_perp <= 1e-9 * scale) {
    // one-dimensional along d: v = w d, |v| = |w|: E[|w|] (I + d d^T)
    const double e = expected_abs(mu_par, s_max);
    return e * (Eigen::Matrix2d::Identity() + d * d.transpose());
  }
  const auto& q = quadrature();
  Eigen::Matrix2d g = Eigen::Matrix2d::Zero();
  const bool degenerate = s_min <= 1e-6 * scale;
  const size_t n = q.x.size();
  for (size_t a = 0; a < n; ++a) {
    for (size_t b = 0; b < (degenerate ? 1 : n); ++b) {
      const double wz = degenerate ? q.w[a] : q.w[a] * q.w[b];
      const Eigen::Vector2d v = mean + s_max * q.x[a] * p.col(1) + (degenerate ? 0.0 : s_min * q.x[b]) * p.col(0);
      const double r = v.norm();
      if (r <= 0.0) continue;
      g += wz * (r * Eigen::Matrix2d::Identity() + v * v.transpose() / r);
    }
  }
  return g;
}

}  // namespace coral::freq
