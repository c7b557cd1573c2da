#include "coral/freq/response_solver.hpp"

#include <cmath>
#include <string>

#include "coral/core/error.hpp"
#include "coral/core/text.hpp"
#include "coral/freq/drag_linearisation.hpp"

namespace coral::freq {

ResponseSolver::ResponseSolver(const FrequencySystem& sys, std::vector<double> omega, std::vector<double> beta)
    : sys_(sys), omega_(std::move(omega)), beta_(std::move(beta)) {
  const Eigen::Index n = static_cast<Eigen::Index>(sys.ndof());
  MatX a(n, n), b(n, n);
  z0_.reserve(omega_.size());
  for (double w : omega_) {
    sys.radiation(w, a, b);
    CMatX z(n, n);
    z.real() = sys.stiffness() - w * w * (sys.mass() + a);
    z.imag() = w * (b + sys.linear_damping());
    z0_.push_back(std::move(z));
  }
  CVecX col(n);
  for (double bt : beta_) {
    CMatX f(n, static_cast<Eigen::Index>(omega_.size()));
    for (size_t k = 0; k < omega_.size(); ++k) {
      sys.excitation(omega_[k], bt, col);
      f.col(static_cast<Eigen::Index>(k)) = col;
    }
    f_.push_back(std::move(f));
  }
}

void ResponseSolver::solve(const DragLinearisation* drag, std::vector<CMatX>& x,
                           const std::vector<CMatX>* drag_force) const {
  const Eigen::Index n = static_cast<Eigen::Index>(sys_.ndof());
  const Eigen::Index nw = static_cast<Eigen::Index>(omega_.size());
  x.assign(beta_.size(), CMatX(n, nw));
  CMatX z(n, n);
  CVecX rhs(n);
  for (Eigen::Index k = 0; k < nw; ++k) {
    const double w = omega_[static_cast<size_t>(k)];
    z = z0_[static_cast<size_t>(k)];
    if (drag) z.imag() += w * drag->damping;
    Eigen::PartialPivLU<CMatX> lu(z);
    const double rcond = lu.rcond();
    if (!(rcond > 1e-14))
      throw NumericalError("frequency-domain system is singular at omega = " + format_number(w, 6) +
                           " rad/s (reciprocal condition " + format_number(rcond, 3) +
                           "): a DOF without mass, stiffness and damping?");
    for (size_t h = 0; h < beta_.size(); ++h) {
      rhs = f_[h].col(k);
      if (drag_force) rhs += (*drag_force)[h].col(k);
      else if (drag) drag->add_excitation(sys_, w, beta_[h], rhs);
      x[h].col(k) = lu.solve(rhs);
      if (!x[h].col(k).allFinite())
        throw NumericalError("non-finite response at omega = " + format_number(w, 6) + " rad/s");
    }
  }
}

}  // namespace coral::freq
