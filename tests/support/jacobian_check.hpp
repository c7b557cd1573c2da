#pragma once
/// Jacobian checker shared by tests: compares an analytic (consistent) tangent with
/// central finite differences of the residual, column by column.
///
/// Column error e_j = ||J_fd(:, j) − J(:, j)||∞ / max(||J(:, j)||∞, ||J_fd(:, j)||∞, floor),
/// where floor = column_floor · max_j ||J(:, j)||∞ keeps all-but-zero columns from
/// dominating. The step of unknown j is h_j = rel_step · max(|x_j|, typical_j).
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <string>

namespace coral::test {

struct JacobianCheck {
  double max_error = 0.0;  ///< largest column error
  int worst_column = -1;
  int worst_row = -1;
  double analytic = 0.0, numeric = 0.0;  ///< entries at the worst place
  std::string str() const {
    std::ostringstream o;
    o << "max column error " << max_error << " at column " << worst_column << " row " << worst_row << " (analytic "
      << analytic << ", finite difference " << numeric << ")";
    return o.str();
  }
};

/// residual(x, R) fills R; J is the analytic Jacobian at x.
inline JacobianCheck check_jacobian(const std::function<void(const Eigen::VectorXd&, Eigen::VectorXd&)>& residual,
                                    const Eigen::VectorXd& x, const Eigen::MatrixXd& J,
                                    const Eigen::VectorXd& typical = Eigen::VectorXd(), double rel_step = 1e-6,
                                    double column_floor = 1e-8) {
  const Eigen::Index n = x.size();
  Eigen::VectorXd xp = x, rp, rm;
  Eigen::MatrixXd Jfd(J.rows(), n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const double typ = typical.size() == n ? std::abs(typical[j]) : 1.0;
    const double h = rel_step * std::max(std::abs(x[j]), typ);
    xp[j] = x[j] + h;
    residual(xp, rp);
    xp[j] = x[j] - h;
    residual(xp, rm);
    xp[j] = x[j];
    Jfd.col(j) = (rp - rm) / (2.0 * h);
  }
  double jmax = 0.0;
  for (Eigen::Index j = 0; j < n; ++j) jmax = std::max(jmax, J.col(j).cwiseAbs().maxCoeff());
  JacobianCheck out;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double denom = std::max({J.col(j).cwiseAbs().maxCoeff(), Jfd.col(j).cwiseAbs().maxCoeff(), column_floor * jmax});
    if (!(denom > 0.0)) continue;
    Eigen::Index row;
    const double err = (Jfd.col(j) - J.col(j)).cwiseAbs().maxCoeff(&row) / denom;
    if (err > out.max_error || out.worst_column < 0) {
      out.max_error = err;
      out.worst_column = static_cast<int>(j);
      out.worst_row = static_cast<int>(row);
      out.analytic = J(row, j);
      out.numeric = Jfd(row, j);
    }
  }
  return out;
}

}  // namespace coral::test
