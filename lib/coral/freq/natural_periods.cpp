#include "coral/freq/natural_periods.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace coral::freq {

namespace {

struct EigenResult {
  std::vector<double> lambda;  ///< omega^2 (real part)
  std::vector<VecX> shape;
};

EigenResult solve_eigen(const MatX& k, const MatX& m) {
  Eigen::EigenSolver<MatX> es(m.partialPivLu().solve(k));
  EigenResult r;
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) {
    r.lambda.push_back(es.eigenvalues()(i).real());
    VecX v = es.eigenvectors().col(i).real();
    if (v.norm() < 1e-12) v = es.eigenvectors().col(i).imag();
    r.shape.push_back(v / v.cwiseAbs().maxCoeff());
  }
  return r;
}

/// Modal assurance criterion between two real shapes.
double mac(const VecX& a, const VecX& b) {
  const double d = a.squaredNorm() * b.squaredNorm();
  return d > 0 ? std::pow(a.dot(b), 2) / d : 0.0;
}

/// Dominant DOF of every mode by its share of the modal kinetic energy phi_j (M + A)_jj phi_j,
/// assigned greedily so that degenerate pairs (roll/pitch of an axisymmetric body) get distinct
/// DOFs. Modes without restoring are given the DOFs whose stiffness row and column vanish.
void assign_dominant_dofs(const FrequencySystem& sys, std::vector<NaturalMode>& modes, double w0) {
  const Eigen::Index n = static_cast<Eigen::Index>(sys.ndof());
  MatX a(n, n), b(n, n);
  std::vector<VecX> share(modes.size());
  for (size_t i = 0; i < modes.size(); ++i) {
    sys.radiation(modes[i].omega > 0 ? modes[i].omega : w0, a, b);
    const MatX mt = sys.mass() + a;
    VecX e(n);
    for (Eigen::Index j = 0; j < n; ++j) e(j) = modes[i].shape(j) * modes[i].shape(j) * mt(j, j);
    share[i] = e.sum() > 0 ? VecX(e / e.sum()) : e;
  }
  const double kmax = std::max(sys.stiffness().cwiseAbs().maxCoeff(), 1e-300);
  std::vector<Eigen::Index> free_dofs;
  for (Eigen::Index j = 0; j < n; ++j)
    if (sys.stiffness().row(j).cwiseAbs().maxCoeff() <= 1e-12 * kmax &&
        sys.stiffness().col(j).cwiseAbs().maxCoeff() <= 1e-12 * kmax)
      free_dofs.push_back(j);
  std::vector<bool> taken(static_cast<size_t>(n), false), done(modes.size(), false);
  size_t next_free = 0;
  for (size_t i = 0; i < modes.size(); ++i)
    if (modes[i].omega == 0.0 && next_free < free_dofs.size()) {
      const Eigen::Index j = free_dofs[next_free++];
      modes[i].shape = VecX::Unit(n, j);
      share[i] = VecX::Unit(n, j);
    }
  for (size_t round = 0; round < modes.size(); ++round) {
    double best = -1;
    size_t bi = 0;
    Eigen::Index bj = 0;
    for (size_t i = 0; i < modes.size(); ++i) {
      if (done[i]) continue;
      for (Eigen::Index j = 0; j < n; ++j)
        if (!taken[static_cast<size_t>(j)] && share[i](j) > best) {
          best = share[i](j);
          bi = i;
          bj = j;
        }
    }
    if (best < 0) break;
    done[bi] = true;
    taken[static_cast<size_t>(bj)] = true;
    modes[bi].body = static_cast<int>(bj / 6);
    modes[bi].dof = static_cast<int>(bj % 6);
    modes[bi].energy_share = share[bi](bj);
  }
}

}  // namespace

std::vector<NaturalMode> natural_modes(const FrequencySystem& sys, double tolerance, int max_iterations) {
  const Eigen::Index n = static_cast<Eigen::Index>(sys.ndof());
  MatX a(n, n), b(n, n);
  // start from the added mass in the middle of the WAMIT range (or the constant Morison one)
  auto [lo, hi] = sys.wamit_range();
  const double w0 = std::isfinite(hi) ? 0.5 * (lo + hi) : 1.0;
  sys.radiation(w0, a, b);
  const EigenResult first = solve_eigen(sys.stiffness(), sys.mass() + a);
  const double kscale = std::max(sys.stiffness().cwiseAbs().maxCoeff(), 1e-300);
  const double mscale = std::max((sys.mass() + a).cwiseAbs().maxCoeff(), 1e-300);
  const double lambda_floor = 1e-12 * kscale / mscale;
  std::vector<NaturalMode> modes;
  for (size_t i = 0; i < first.lambda.size(); ++i) {
    NaturalMode mode;
    double lambda = first.lambda[i];
    VecX shape = first.shape[i];
    if (lambda > lambda_floor) {
      double w = std::sqrt(lambda);
      for (int it = 1; it <= max_iterations; ++it) {
        sys.radiation(w, a, b);
        EigenResult r = solve_eigen(sys.stiffness(), sys.mass() + a);
        size_t best = 0;
        double best_mac = -1;
        for (size_t j = 0; j < r.shape.size(); ++j) {
          double m = mac(r.shape[j], shape);
          if (m > best_mac) {
            best_mac = m;
            best = j;
          }
        }
        const double w_new = std::sqrt(std::max(r.lambda[best], 0.0));
        shape = r.shape[best];
        mode.iterations = it;
        const bool done = std::abs(w_new - w) <= tolerance * std::max(w, 1e-12);
        w = w_new;
        if (done) break;
        if (it == max_iterations) mode.converged = false;
      }
      mode.omega = w;
      mode.period = w > 0 ? kTwoPi / w : std::numeric_limits<double>::infinity();
    } else {
      mode.omega = 0.0;
      mode.period = std::numeric_limits<double>::infinity();
    }
    mode.shape = shape;
    modes.push_back(mode);
  }
  assign_dominant_dofs(sys, modes, w0);
  std::sort(modes.begin(), modes.end(), [](const NaturalMode& x, const NaturalMode& y) { return x.period > y.period; });
  return modes;
}

}  // namespace coral::freq
