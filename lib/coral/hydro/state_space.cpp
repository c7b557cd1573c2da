#include "coral/hydro/state_space.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "coral/core/error.hpp"
#include "coral/core/text.hpp"

namespace coral::hydro {

namespace {

Complex polyval(const std::vector<double>& c, Complex s) {
  Complex v = 0;
  for (size_t k = c.size(); k-- > 0;) v = v * s + c[k];
  return v;
}

/// Roots of a monic polynomial (ascending coefficients, c.back() == 1) by the companion matrix.
std::vector<Complex> roots(const std::vector<double>& c) {
  const Eigen::Index n = static_cast<Eigen::Index>(c.size()) - 1;
  MatX m = MatX::Zero(n, n);
  for (Eigen::Index k = 0; k < n; ++k) m(0, k) = -c[static_cast<size_t>(n - 1 - k)];
  for (Eigen::Index k = 1; k < n; ++k) m(k, k - 1) = 1.0;
  Eigen::EigenSolver<MatX> es(m, false);
  std::vector<Complex> r(static_cast<size_t>(n));
  for (Eigen::Index k = 0; k < n; ++k) r[static_cast<size_t>(k)] = es.eigenvalues()(k);
  return r;
}

/// Real monic polynomial from roots closed under conjugation.
std::vector<double> from_roots(const std::vector<Complex>& r) {
  std::vector<Complex> p{1.0};
  for (const Complex& z : r) {
    std::vector<Complex> q(p.size() + 1, 0.0);
    for (size_t k = 0; k < p.size(); ++k) q[k + 1] += p[k], q[k] -= z * p[k];
    p = std::move(q);
  }
  std::vector<double> out(p.size());
  for (size_t k = 0; k < p.size(); ++k) out[k] = p[k].real();
  return out;
}

/// Least-squares numerator n_1..n_{n-1} (scaled) for fixed denominator: min sum |N/D - K|^2.
std::vector<double> fit_numerator(const std::vector<Complex>& s, std::span<const Complex> k, const std::vector<double>& den,
                                  size_t order) {
  const Eigen::Index rows = 2 * static_cast<Eigen::Index>(s.size()), nn = static_cast<Eigen::Index>(order) - 1;
  MatX m(rows, nn);
  VecX rhs(rows);
  for (size_t q = 0; q < s.size(); ++q) {
    const Complex d = polyval(den, s[q]);
    Complex sp = s[q];
    for (Eigen::Index c = 0; c < nn; ++c, sp *= s[q]) {
      const Complex v = sp / d;
      m(2 * static_cast<Eigen::Index>(q), c) = v.real();
      m(2 * static_cast<Eigen::Index>(q) + 1, c) = v.imag();
    }
    rhs(2 * static_cast<Eigen::Index>(q)) = k[q].real();
    rhs(2 * static_cast<Eigen::Index>(q) + 1) = k[q].imag();
  }
  const VecX x = m.colPivHouseholderQr().solve(rhs);
  std::vector<double> num(order, 0.0);
  for (Eigen::Index c = 0; c < nn; ++c) num[static_cast<size_t>(c) + 1] = x(c);
  return num;
}

}  // namespace

Complex RationalFit::eval(double omega) const {
  const Complex s(0.0, omega);
  return polyval(num, s) / polyval(den, s);
}

void check_siso_passivity(RationalFit& fit, double lo, double hi, double scale, size_t points) {
  fit.min_real = std::numeric_limits<double>::infinity();
  for (size_t q = 0; q < points; ++q) {
    const double w = lo * std::pow(hi / lo, static_cast<double>(q) / static_cast<double>(points - 1));
    fit.min_real = std::min(fit.min_real, fit.eval(w).real());
  }
  fit.passive = fit.min_real >= -1e-9 * scale;
}

RationalFit fit_rational(std::span<const double> omega, std::span<const Complex> k, size_t order, int max_iterations) {
  if (order < 2) throw ConfigError("state-space fit: order must be >= 2 (numerator with a zero at s = 0)");
  if (omega.size() != k.size() || omega.size() < order) throw ConfigError("state-space fit: too few frequencies for order " + std::to_string(order));
  double kscale = 0;
  for (const Complex& v : k) kscale = std::max(kscale, std::abs(v));
  if (!(kscale > 0) || !std::isfinite(kscale)) throw NumericalError("state-space fit: the kernel transfer function is zero or not finite");
  const double wc = 0.5 * omega.back();
  std::vector<Complex> s(omega.size()), ks(k.size());
  for (size_t q = 0; q < omega.size(); ++q) s[q] = Complex(0.0, omega[q] / wc), ks[q] = k[q] / kscale;
  const Eigen::Index n = static_cast<Eigen::Index>(order), rows = 2 * static_cast<Eigen::Index>(s.size());
  // start: D = (s + 1)^n, no root near the imaginary axis (weights ~ 1 on the scaled band)
  std::vector<double> den = from_roots(std::vector<Complex>(order, Complex(-1.0, 0.0)));
  RationalFit f;
  f.order = order;
  for (int it = 0; it < max_iterations; ++it) {
    // unknowns: d_0..d_{n-1}, n_1..n_{n-1}; rows: (N - K D_low) / |D_prev| = K s^n / |D_prev|
    MatX m(rows, 2 * n - 1);
    VecX rhs(rows);
    for (size_t q = 0; q < s.size(); ++q) {
      const double wgt = 1.0 / std::abs(polyval(den, s[q]));
      const Eigen::Index r = 2 * static_cast<Eigen::Index>(q);
      Complex sp = 1.0;
      for (Eigen::Index c = 0; c < n; ++c, sp *= s[q]) {
        const Complex v = -ks[q] * sp * wgt;
        m(r, c) = v.real(), m(r + 1, c) = v.imag();
      }
      sp = s[q];
      for (Eigen::Index c = 0; c < n - 1; ++c, sp *= s[q]) {
        const Complex v = sp * wgt;
        m(r, n + c) = v.real(), m(r + 1, n + c) = v.imag();
      }
      const Complex v = ks[q] * std::pow(s[q], static_cast<int>(order)) * wgt;
      rhs(r) = v.real(), rhs(r + 1) = v.imag();
    }
    const VecX x = m.colPivHouseholderQr().solve(rhs);
    if (!x.allFinite()) throw NumericalError("state-space fit: singular least-squares problem at order " + std::to_string(order));
    double change = 0, size = 0;
    for (Eigen::Index c = 0; c < n; ++c) {
      change = std::max(change, std::abs(x(c) - den[static_cast<size_t>(c)]));
      size = std::max(size, std::abs(x(c)));
      den[static_cast<size_t>(c)] = x(c);
    }
    f.iterations = it + 1;
    if (change <= 1e-10 * std::max(1.0, size)) break;
  }
  // stabilise: reflect right-half-plane poles, then refit N with D fixed
  std::vector<Complex> p = roots(den);
  for (Complex& z : p)
    if (z.real() >= 0) {
      z = Complex(-std::max(std::abs(z.real()), 1e-6 * std::abs(z) + 1e-9), z.imag());
      ++f.reflected_poles;
    }
  den = from_roots(p);
  std::vector<double> num = fit_numerator(s, ks, den, order);
  // unscale: s = wc s_hat, coefficients of s^k get wc^(n-k)
  f.den.assign(order + 1, 0.0);
  f.num.assign(order, 0.0);
  for (size_t c = 0; c <= order; ++c) f.den[c] = den[c] * std::pow(wc, static_cast<double>(order - c));
  for (size_t c = 0; c < order; ++c) f.num[c] = num[c] * kscale * std::pow(wc, static_cast<double>(order - c));
  f.poles.clear();
  for (const Complex& z : p) f.poles.push_back(z * wc);
  double e = 0, t = 0;
  for (size_t q = 0; q < omega.size(); ++q) {
    e += std::norm(f.eval(omega[q]) - k[q]);
    t += std::norm(k[q]);
  }
  f.error = std::sqrt(e / t);
  if (!std::isfinite(f.error)) throw NumericalError("state-space fit: non-finite fit at order " + std::to_string(order));
  return f;
}

RationalFit fit_rational_auto(std::span<const double> omega, std::span<const Complex> k, size_t max_order, double tolerance,
                              bool require_passive) {
  double kscale = 0;
  for (const Complex& v : k) kscale = std::max(kscale, std::abs(v));
  std::optional<RationalFit> best;
  for (size_t n = 2; n <= std::max<size_t>(max_order, 2); ++n) {
    if (omega.size() < n) break;
    RationalFit f = fit_rational(omega, k, n);
    check_siso_passivity(f, 0.1 * omega.front(), 10 * omega.back(), kscale);
    const bool ok = f.error <= tolerance && (!require_passive || f.passive);
    if (ok) return f;
    const auto rank = [&](const RationalFit& r) { return ((require_passive && !r.passive) ? 1e6 : 0.0) + r.error; };
    if (!best || rank(f) < rank(*best)) best = std::move(f);
  }
  return *best;
}

CMatX StateSpaceModel::transfer(double omega) const {
  const Eigen::Index n = a.rows();
  CMatX m = -a.cast<Complex>();
  for (Eigen::Index k = 0; k < n; ++k) m(k, k) += Complex(0.0, omega);
  const CMatX x = m.partialPivLu().solve(b.cast<Complex>());
  return c.cast<Complex>() * x;
}

double StateSpaceModel::max_real_pole() const {
  if (a.rows() == 0) return -std::numeric_limits<double>::infinity();
  Eigen::EigenSolver<MatX> es(a, false);
  return es.eigenvalues().real().maxCoeff();
}

StateSpaceModel assemble_state_space(size_t ndof, const std::vector<PairFit>& fits) {
  StateSpaceModel m;
  size_t n = 0;
  for (const auto& f : fits) n += f.fit.order;
  const Eigen::Index ni = static_cast<Eigen::Index>(n), nd = static_cast<Eigen::Index>(ndof);
  m.a = MatX::Zero(ni, ni);
  m.b = MatX::Zero(ni, nd);
  m.c = MatX::Zero(nd, ni);
  m.states_per_dof.assign(ndof, 0);
  Eigen::Index at = 0;
  for (size_t j = 0; j < ndof; ++j)
    for (const auto& pf : fits) {
      if (pf.j != j) continue;
      const RationalFit& f = pf.fit;
      const Eigen::Index o = static_cast<Eigen::Index>(f.order);
      for (Eigen::Index k = 0; k < o; ++k) {
        m.a(at, at + k) = -f.den[static_cast<size_t>(o - 1 - k)];
        m.c(static_cast<Eigen::Index>(pf.i), at + k) = f.num[static_cast<size_t>(o - 1 - k)];
        if (k > 0) m.a(at + k, at + k - 1) = 1.0;
      }
      m.b(at, static_cast<Eigen::Index>(j)) = 1.0;
      m.states_per_dof[j] += static_cast<int>(o);
      at += o;
    }
  return m;
}

PassivityReport check_passivity(const StateSpaceModel& m, double lo, double hi, size_t points) {
  PassivityReport r;
  r.min_eigenvalue = std::numeric_limits<double>::infinity();
  std::vector<std::pair<double, double>> lam;
  double largest = 0;
  for (size_t q = 0; q < points; ++q) {
    const double w = lo * std::pow(hi / lo, static_cast<double>(q) / static_cast<double>(points - 1));
    const CMatX h = m.transfer(w);
    const CMatX herm = 0.5 * (h + h.adjoint());
    Eigen::SelfAdjointEigenSolver<CMatX> es(herm, Eigen::EigenvaluesOnly);
    lam.emplace_back(w, es.eigenvalues().minCoeff());
    largest = std::max(largest, es.eigenvalues().cwiseAbs().maxCoeff());
  }
  r.tolerance = 1e-9 * largest;
  for (const auto& [w, l] : lam) {
    if (l < r.min_eigenvalue) r.min_eigenvalue = l, r.omega_min_eigenvalue = w;
    if (l < -r.tolerance) r.violations.push_back(w);
  }
  r.passive = r.violations.empty();
  return r;
}

io::SsFile to_hydrodyn(const StateSpaceModel& m, const std::string& header) {
  io::SsFile f;
  f.header = header;
  f.enabled.assign(m.ndof(), 0);
  for (size_t j = 0; j < m.ndof(); ++j) f.enabled[j] = m.states_per_dof[j] > 0 ? 1 : 0;
  f.states_per_dof = m.states_per_dof;
  f.a = m.a;
  f.b = m.b;
  f.c = -m.c;
  return f;
}

StateSpaceModel from_hydrodyn(const io::SsFile& f) {
  StateSpaceModel m;
  m.a = f.a;
  m.b = f.b;
  m.c = -f.c;
  m.states_per_dof = f.states_per_dof;
  return m;
}

}  // namespace coral::hydro
