#include "coral/freq/drag_linearisation.hpp"

#include <cmath>

#include "coral/core/error.hpp"
#include "coral/core/log.hpp"
#include "coral/core/rotation.hpp"
#include "coral/core/text.hpp"
#include "coral/freq/gaussian_drag.hpp"
#include "coral/freq/response_solver.hpp"

namespace coral::freq {

using hydro::CVec3;

namespace {

constexpr int kPhases = 64;  ///< phase samples of the harmonic-balance average (regular waves)

/// Harmonic balance for a regular wave: the linear matrix C that best reproduces the oscillating
/// part of |v| v over one period of v = U + v'(phi), v' = Re{V e^{i phi}} (least squares):
/// C = <f(v) v'^T> <v' v'^T>^+ (pseudo-inverse for rectilinear motion). Without current this
/// gives the classical 8/(3 pi) |V| of the scalar law.
Eigen::Matrix2d harmonic_linear_2d(const Eigen::Vector2d& u, const Eigen::Vector2cd& amp) {
  Eigen::Matrix2d fv = Eigen::Matrix2d::Zero(), vv = Eigen::Matrix2d::Zero();
  for (int p = 0; p < kPhases; ++p) {
    const Complex e = std::exp(Complex(0.0, kTwoPi * p / kPhases));
    const Eigen::Vector2d vp = (amp * e).real();
    const Eigen::Vector2d v = u + vp;
    fv += v.norm() * v * vp.transpose();
    vv += vp * vp.transpose();
  }
  if (vv.trace() <= 0.0) return Eigen::Matrix2d::Zero();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(vv);
  Eigen::Vector2d inv = Eigen::Vector2d::Zero();
  for (int i = 0; i < 2; ++i)
    if (es.eigenvalues()(i) > 1e-12 * es.eigenvalues().maxCoeff()) inv(i) = 1.0 / es.eigenvalues()(i);
  return fv * es.eigenvectors() * inv.asDiagonal() * es.eigenvectors().transpose();
}

/// Scalar harmonic balance: <|v| v v'> / <v'^2> for v = u + Re{a e^{i phi}}.
double harmonic_linear_1d(double u, Complex amp) {
  double fv = 0.0, vv = 0.0;
  for (int p = 0; p < kPhases; ++p) {
    const double vp = (amp * std::exp(Complex(0.0, kTwoPi * p / kPhases))).real();
    const double v = u + vp;
    fv += std::abs(v) * v * vp;
    vv += vp * vp;
  }
  return vv > 0.0 ? fv / vv : 0.0;
}

/// Per-strip statistics of the relative velocity over the sea state.
struct VelocityStats {
  Mat3 cov = Mat3::Zero();       ///< Gaussian: covariance [m^2/s^2]
  CVec3 amp = CVec3::Zero();     ///< regular: complex amplitude [m/s]
};

/// Equivalent 3x3 matrix of a strip from its statistics (normal plane + axial).
Mat3 strip_matrix(const hydro::MorisonStrip& s, const Vec3& mean, const VelocityStats& st, bool regular) {
  Eigen::Matrix<double, 3, 2> e;
  e.col(0) = s.e1;
  e.col(1) = s.e2;
  const Eigen::Vector2d un = e.transpose() * mean;
  const double ut = s.t.dot(mean);
  Eigen::Matrix2d g;
  double gt;
  if (regular) {
    const Eigen::Vector2cd an = e.transpose().cast<Complex>() * st.amp;
    g = harmonic_linear_2d(un, an);
    gt = harmonic_linear_1d(ut, s.t.cast<Complex>().dot(st.amp));
  } else {
    g = equivalent_linear_2d(un, e.transpose() * st.cov * e);
    gt = equivalent_linear_1d(ut, std::sqrt(std::max(0.0, s.t.dot(st.cov * s.t))));
  }
  const Eigen::Matrix2d c = Eigen::Vector2d(s.drag_e1, s.drag_e2).asDiagonal() * g;
  return e * c * e.transpose() + s.drag_axial * gt * s.t * s.t.transpose();
}

/// Builds the damping matrix of a linearisation from its strip/point coefficients and B2_eq.
void assemble_damping(const FrequencySystem& sys, DragLinearisation& d, const std::vector<Mat6>& quad_eq) {
  const Eigen::Index n = static_cast<Eigen::Index>(sys.ndof());
  d.damping = MatX::Zero(n, n);
  for (size_t b = 0; b < sys.nbody(); ++b) {
    Mat6 m = quad_eq[b];
    const auto& mem = sys.bodies()[b].members;
    if (mem) {
      const auto& strips = mem->strips();
      for (size_t s = 0; s < strips.size(); ++s)
        m += hydro::point_matrix_to_body(d.strip_matrix[b][s] * strips[s].dl, strips[s].r);
      const auto& pts = mem->points();
      for (size_t p = 0; p < pts.size(); ++p)
        if (d.point_coefficient[b][p] > 0)
          m += hydro::point_matrix_to_body(d.point_coefficient[b][p] * pts[p].t * pts[p].t.transpose(), pts[p].r);
    }
    d.damping.block<6, 6>(static_cast<Eigen::Index>(6 * b), static_cast<Eigen::Index>(6 * b)) = m;
  }
}

/// Drag excitation of body b from given wave velocities at its strips and points.
CVec6 body_drag_force(const hydro::MorisonBody& mem, const std::vector<Mat3>& cs, const std::vector<double>& cp,
                      const CVec3* us, const CVec3* up) {
  CVec6 f = CVec6::Zero();
  const auto& strips = mem.strips();
  for (size_t s = 0; s < strips.size(); ++s)
    f += hydro::point_force_to_body(cs[s].cast<Complex>() * us[s] * strips[s].dl, strips[s].r);
  const auto& pts = mem.points();
  for (size_t p = 0; p < pts.size(); ++p)
    if (cp[p] > 0) {
      const Vec3& t = pts[p].t;
      f += hydro::point_force_to_body(cp[p] * t.cast<Complex>() * t.cast<Complex>().dot(up[p]), pts[p].r);
    }
  return f;
}

}  // namespace

void DragLinearisation::add_excitation(const FrequencySystem& sys, double omega, double beta, CVecX& f) const {
  std::vector<CVec3> us, up;
  for (size_t b = 0; b < sys.nbody(); ++b) {
    const auto& mem = sys.bodies()[b].members;
    if (!mem || strip_matrix.empty()) continue;
    mem->strip_velocities(omega, beta, us);
    mem->point_velocities(omega, beta, up);
    f.segment<6>(static_cast<Eigen::Index>(6 * b)) +=
        body_drag_force(*mem, strip_matrix[b], point_coefficient[b], us.data(), up.data());
  }
}

DragLinearisation linearise_drag(const FrequencySystem& sys, const SeaInput& sea, double tolerance,
                                 int max_iterations) {
  const size_t nb = sys.nbody(), nd = sea.beta.size(), nw = sea.omega.size();
  const Eigen::Index n = static_cast<Eigen::Index>(sys.ndof());
  DragLinearisation d;
  d.strip_matrix.resize(nb);
  d.point_coefficient.resize(nb);
  // wave velocities at strips and points, cached per (direction, frequency)
  std::vector<std::vector<std::vector<CVec3>>> us(nb), up(nb);  // [body][d*nw + k][strip]
  std::vector<std::vector<Vec3>> mean_s(nb), mean_p(nb);
  for (size_t b = 0; b < nb; ++b) {
    const auto& mem = sys.bodies()[b].members;
    if (!mem) continue;
    d.strip_matrix[b].assign(mem->strips().size(), Mat3::Zero());
    d.point_coefficient[b].assign(mem->points().size(), 0.0);
    us[b].resize(nd * nw);
    up[b].resize(nd * nw);
    for (size_t j = 0; j < nd; ++j)
      for (size_t k = 0; k < nw; ++k) {
        mem->strip_velocities(sea.omega[k], sea.beta[j], us[b][j * nw + k]);
        mem->point_velocities(sea.omega[k], sea.beta[j], up[b][j * nw + k]);
      }
    for (const auto& s : mem->strips()) mean_s[b].push_back(sea.current ? sea.current(s.x) : Vec3::Zero());
    for (const auto& p : mem->points()) mean_p[b].push_back(sea.current ? sea.current(p.x) : Vec3::Zero());
  }
  ResponseSolver solver(sys, sea.omega, sea.beta);
  std::vector<CMatX> x(nd, CMatX::Zero(n, static_cast<Eigen::Index>(nw)));  // start: body at rest
  std::vector<Mat6> quad_eq(nb, Mat6::Zero());
  MatX previous;
  for (int it = 0; it <= max_iterations; ++it) {
    // statistics of the relative velocities for the current response
    for (size_t b = 0; b < nb; ++b) {
      const Eigen::Index o = static_cast<Eigen::Index>(6 * b);
      const auto& mem = sys.bodies()[b].members;
      // body DOF velocities for the quadratic damping matrix
      const Mat6& b2 = sys.bodies()[b].quadratic_damping;
      quad_eq[b].setZero();
      if (b2.cwiseAbs().maxCoeff() > 0) {
        Vec6 coef = Vec6::Zero();
        for (int dof = 0; dof < 6; ++dof) {
          if (sea.regular) {
            coef[dof] = 8.0 / (3.0 * kPi) * sea.amplitude * sea.omega[0] * std::abs(x[0](o + dof, 0));
          } else {
            double var = 0.0;
            for (size_t j = 0; j < nd; ++j)
              for (size_t k = 0; k < nw; ++k)
                var += sea.beta_weight[j][k] * sea.density[k] * sea.weight[k] * sea.omega[k] * sea.omega[k] *
                       std::norm(x[j](o + dof, static_cast<Eigen::Index>(k)));
            coef[dof] = std::sqrt(8.0 / kPi) * std::sqrt(var);
          }
        }
        quad_eq[b] = b2 * coef.asDiagonal();
      }
      if (!mem) continue;
      auto stats_of = [&](const Vec3& r, const std::vector<std::vector<CVec3>>& vel, size_t idx) {
        VelocityStats st;
        const Eigen::Matrix<double, 3, 6> jac = point_jacobian(r);
        for (size_t j = 0; j < nd; ++j)
          for (size_t k = 0; k < nw; ++k) {
            const CVec6 xb = x[j].col(static_cast<Eigen::Index>(k)).segment<6>(o);
            const CVec3 v = vel[j * nw + k][idx] - Complex(0.0, sea.omega[k]) * (jac.cast<Complex>() * xb);
            if (sea.regular) st.amp = sea.amplitude * v;
            else st.cov += sea.beta_weight[j][k] * sea.density[k] * sea.weight[k] * (v * v.adjoint()).real();
          }
        return st;
      };
      const auto& strips = mem->strips();
      for (size_t s = 0; s < strips.size(); ++s) {
        if (strips[s].drag_e1 <= 0 && strips[s].drag_e2 <= 0 && strips[s].drag_axial <= 0) continue;
        d.strip_matrix[b][s] = strip_matrix(strips[s], mean_s[b][s], stats_of(strips[s].r, us[b], s), sea.regular);
      }
      const auto& pts = mem->points();
      for (size_t p = 0; p < pts.size(); ++p) {
        if (pts[p].drag <= 0) continue;
        VelocityStats st = stats_of(pts[p].r, up[b], p);
        const double ut = pts[p].t.dot(mean_p[b][p]);
        const double g = sea.regular ? harmonic_linear_1d(ut, pts[p].t.cast<Complex>().dot(st.amp))
                                     : equivalent_linear_1d(ut, std::sqrt(std::max(0.0, pts[p].t.dot(st.cov * pts[p].t))));
        d.point_coefficient[b][p] = pts[p].drag * g;
      }
    }
    assemble_damping(sys, d, quad_eq);
    if (!d.damping.allFinite())
      throw NumericalError("drag linearisation of sea state '" + sea.name + "' produced non-finite damping at iteration " +
                           std::to_string(it));
    if (it > 0) {
      const double scale = std::max(d.damping.norm(), 1e-300);
      const double change = (d.damping - previous).norm() / scale;
      d.history.push_back(change);
      d.iterations = it;
      if (change < tolerance) {
        d.converged = true;
        break;
      }
      if (it == max_iterations) break;
    }
    previous = d.damping;
    // drag excitation on the integration grid for the new coefficients
    std::vector<CMatX> fd(nd, CMatX::Zero(n, static_cast<Eigen::Index>(nw)));
    for (size_t b = 0; b < nb; ++b) {
      const auto& mem = sys.bodies()[b].members;
      if (!mem) continue;
      for (size_t j = 0; j < nd; ++j)
        for (size_t k = 0; k < nw; ++k)
          fd[j].col(static_cast<Eigen::Index>(k)).segment<6>(static_cast<Eigen::Index>(6 * b)) =
              body_drag_force(*mem, d.strip_matrix[b], d.point_coefficient[b], us[b][j * nw + k].data(),
                              up[b][j * nw + k].data());
    }
    solver.solve(&d, x, &fd);
  }
  if (!d.converged)
    log::warning("drag linearisation of sea state '" + sea.name + "' did not converge in " +
                 std::to_string(max_iterations) + " iterations (last relative change " +
                 format_number(d.history.empty() ? 0.0 : d.history.back(), 3) + ")");
  return d;
}

}  // namespace coral::freq
