#include "coral/hydro/state_space_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <unsupported/Eigen/MatrixFunctions>

#include "coral/core/error.hpp"
#include "coral/core/text.hpp"
#include "coral/hydro/hydro_diagnostics.hpp"

namespace coral::hydro {

namespace {

std::string dof_label(const std::vector<std::string>& labels, size_t i) {
  return i < labels.size() ? labels[i] : std::to_string(i + 1);
}

std::string pair_label(const std::vector<std::string>& labels, size_t i, size_t j) {
  return "K_" + dof_label(labels, i) + "_" + dof_label(labels, j);
}

/// Passivity of a SISO fit on the log grid [lo, hi]: min Re K_fit and where (Re K_fit >= -1e-9 scale).
void siso_passivity(RationalFit& f, double lo, double hi, double scale, double& omega_min) {
  constexpr size_t kPoints = 2000;
  f.min_real = std::numeric_limits<double>::infinity();
  for (size_t q = 0; q < kPoints; ++q) {
    const double w = lo * std::pow(hi / lo, static_cast<double>(q) / static_cast<double>(kPoints - 1));
    const double r = f.eval(w).real();
    if (r < f.min_real) f.min_real = r, omega_min = w;
  }
  f.passive = f.min_real >= -1e-9 * scale;
}

/// Automatic order (header: lowest passive order within tolerance; then within the slack; then best).
RationalFit fit_auto(const std::vector<double>& w, const std::vector<Complex>& k, bool diagonal,
                     const RadiationFitOptions& o, double lo, double hi, double scale, double& omega_min) {
  std::optional<RationalFit> slack, best_passive, best;
  double wm_slack = 0, wm_bp = 0, wm_best = 0;
  for (size_t n = 2; n <= std::max<size_t>(o.max_order, 2) && n <= w.size(); ++n) {
    RationalFit f = fit_rational(w, k, n);
    double wm = 0;
    siso_passivity(f, lo, hi, scale, wm);
    const bool passive = !diagonal || f.passive;
    if (f.error <= o.tolerance && passive) {
      omega_min = wm;
      return f;
    }
    if (diagonal && !slack && f.error <= o.tolerance && f.min_real >= -o.passivity_slack * scale) slack = f, wm_slack = wm;
    if (passive && (!best_passive || f.error < best_passive->error)) best_passive = f, wm_bp = wm;
    if (!best || f.error < best->error) best = f, wm_best = wm;
  }
  if (slack) return omega_min = wm_slack, *slack;
  if (best_passive) return omega_min = wm_bp, *best_passive;
  if (!best) throw ConfigError("state-space fit: fewer than 2 frequencies in the fit band");
  return omega_min = wm_best, *best;
}

}  // namespace

FitBand radiation_fit_band(const std::vector<double>& omega, const std::vector<MatX>& a, const std::vector<MatX>& b,
                           const FitBandOptions& o, const std::vector<std::string>& labels) {
  if (omega.empty() || a.size() != omega.size() || b.size() != omega.size())
    throw ConfigError("state-space fit band: radiation tables do not match the frequencies");
  if (!(o.margin > 0 && o.margin <= 1)) throw ConfigError("state-space fit band: margin must be in (0, 1]");
  FitBand r;
  r.data_end = omega.back();
  const Eigen::Index nd = a.front().rows();
  std::vector<double> y(omega.size());
  std::string spike_at, neg_at;
  for (Eigen::Index i = 0; i < nd; ++i) {
    for (int q = 0; q < 2; ++q) {
      const auto& tab = q == 0 ? a : b;
      for (size_t k = 0; k < omega.size(); ++k) y[k] = tab[k](i, i);
      for (const Spike& s : find_spikes(omega, y))
        if (r.spike == 0 || s.omega < r.spike) {
          r.spike = s.omega;
          spike_at = std::string(q == 0 ? "A_" : "B_") + dof_label(labels, static_cast<size_t>(i)) + " at " +
                     format_number(s.omega, 4) + " rad/s";
        }
    }
    double bmax = 0;
    for (size_t k = 0; k < omega.size(); ++k) bmax = std::max(bmax, std::abs(b[k](i, i)));
    for (size_t k = 0; k < omega.size(); ++k)
      if (b[k](i, i) < -1e-6 * bmax) {
        if (r.negative == 0 || omega[k] < r.negative) {
          r.negative = omega[k];
          neg_at = "B_" + dof_label(labels, static_cast<size_t>(i)) + " < 0 at " + format_number(omega[k], 4) + " rad/s";
        }
        break;
      }
  }
  if (o.omega_max > 0) {
    r.omega_max = std::min(o.omega_max, r.data_end);
    r.reason = "user";
    r.detail = "given " + format_number(o.omega_max, 6) + " rad/s";
    return r;
  }
  r.omega_max = r.data_end;
  r.reason = "data end";
  r.detail = "last data frequency " + format_number(r.data_end, 4) + " rad/s";
  if (r.spike > 0 && o.margin * r.spike < r.omega_max) {
    r.omega_max = o.margin * r.spike;
    r.reason = "irregular frequency";
    r.detail = format_number(o.margin, 3) + " x spike of " + spike_at;
  }
  if (r.negative > 0 && o.margin * r.negative < r.omega_max) {
    r.omega_max = o.margin * r.negative;
    r.reason = "negative damping";
    r.detail = format_number(o.margin, 3) + " x " + neg_at;
  }
  return r;
}

std::vector<double> fit_impulse_response(const RationalFit& f, double dt, size_t samples) {
  const Eigen::Index n = static_cast<Eigen::Index>(f.order);
  MatX am = MatX::Zero(n, n);
  VecX c(n), x = VecX::Zero(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    am(0, k) = -f.den[static_cast<size_t>(n - 1 - k)];
    c(k) = f.num[static_cast<size_t>(n - 1 - k)];
    if (k > 0) am(k, k - 1) = 1.0;
  }
  x(0) = 1.0;
  const MatX phi = (am * dt).exp();
  std::vector<double> out(samples);
  for (size_t m = 0; m < samples; ++m) {
    out[m] = c.dot(x);
    x = phi * x;
  }
  return out;
}

std::vector<PairFit> RadiationFit::pair_fits() const {
  std::vector<PairFit> out;
  for (const auto& p : pairs) out.push_back({p.i, p.j, p.fit});
  return out;
}

double RadiationFit::worst_error() const {
  double e = 0;
  for (const auto& p : pairs) e = std::max(e, p.fit.error);
  return e;
}

RadiationFit fit_radiation_state_space(const std::vector<double>& omega, const std::vector<MatX>& a,
                                       const std::vector<MatX>& b, const MatX& a_inf, const RetardationResult& rr,
                                       const RadiationFitOptions& o, const std::vector<std::string>& labels) {
  if (o.order != 0 && (o.order < 2 || o.order > 40)) throw ConfigError("state-space fit: order must be in [2, 40]");
  if (o.max_order < 2 || o.max_order > 40) throw ConfigError("state-space fit: max_order must be in [2, 40]");
  if (!(o.tolerance > 0)) throw ConfigError("state-space fit: tolerance must be > 0");
  RadiationFit out;
  out.band = radiation_fit_band(omega, a, b, o.band, labels);
  std::vector<double> w;
  for (double x : omega)
    if (x <= out.band.omega_max * (1 + 1e-12)) w.push_back(x);
  if (w.size() < 3)
    throw ConfigError("state-space fit: fewer than 3 data frequencies below " + format_number(out.band.omega_max, 4) + " rad/s");
  out.check_lo = 0.1 * w.front();
  out.check_hi = 10 * w.back();
  // DOFs whose damping is numerical noise against the largest of their kind (translation / rotation)
  const size_t nd = static_cast<size_t>(b.front().rows());
  std::vector<double> bmax(nd, 0.0);
  double kind_max[2] = {0.0, 0.0};
  for (size_t d = 0; d < nd; ++d) {
    for (const MatX& bk : b) bmax[d] = std::max(bmax[d], std::abs(bk(static_cast<Eigen::Index>(d), static_cast<Eigen::Index>(d))));
    kind_max[d % 6 < 3 ? 0 : 1] = std::max(kind_max[d % 6 < 3 ? 0 : 1], bmax[d]);
  }
  const auto silent = [&](size_t d) { return bmax[d] < o.silent_fraction * kind_max[d % 6 < 3 ? 0 : 1]; };
  for (size_t pi = 0; pi < rr.pairs.size(); ++pi) {
    const PairKernel& p = rr.pairs[pi];
    if (p.negligible) continue;
    if (silent(p.i) || silent(p.j)) {
      out.silent.emplace_back(p.i, p.j);
      continue;
    }
    const Eigen::Index i = static_cast<Eigen::Index>(p.i), j = static_cast<Eigen::Index>(p.j);
    std::vector<Complex> k(w.size());
    double scale = 0;
    for (size_t q = 0; q < w.size(); ++q) {  // K(i w) = B + i w (A - A(inf))
      k[q] = Complex(b[q](i, j), w[q] * (a[q](i, j) - a_inf(i, j)));
      scale = std::max(scale, std::abs(k[q]));
    }
    PairFitReport r;
    r.i = p.i;
    r.j = p.j;
    r.points = w.size();
    if (o.order > 0) {
      r.fit = fit_rational(w, k, static_cast<size_t>(o.order));
      siso_passivity(r.fit, out.check_lo, out.check_hi, scale, r.omega_min_real);
    } else {
      r.fit = fit_auto(w, k, p.i == p.j, o, out.check_lo, out.check_hi, scale, r.omega_min_real);
    }
    double eb = 0, tb = 0, ea = 0, ta = 0;
    for (size_t q = 0; q < w.size(); ++q) {
      const Complex z = r.fit.eval(w[q]);
      eb += std::pow(z.real() - k[q].real(), 2), tb += std::pow(k[q].real(), 2);
      ea += std::pow((z.imag() - k[q].imag()) / w[q], 2), ta += std::pow(k[q].imag() / w[q], 2);
    }
    r.error_b = tb > 0 ? std::sqrt(eb / tb) : 0.0;
    r.error_a = ta > 0 ? std::sqrt(ea / ta) : 0.0;
    r.irf_length = p.length;
    const size_t ns = std::min(static_cast<size_t>(rr.k.rows()), static_cast<size_t>(std::ceil(p.length / rr.dt)) + 1);
    const std::vector<double> kf = fit_impulse_response(r.fit, rr.dt, ns);
    double e2 = 0, t2 = 0, emax = 0, kmax = 0;
    for (size_t m = 0; m < ns; ++m) {
      const double kd = rr.k(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(pi));
      e2 += std::pow(kf[m] - kd, 2), t2 += kd * kd;
      emax = std::max(emax, std::abs(kf[m] - kd)), kmax = std::max(kmax, std::abs(kd));
    }
    r.error_irf = t2 > 0 ? std::sqrt(e2 / t2) : 0.0;
    r.error_irf_max = kmax > 0 ? emax / kmax : 0.0;
    r.max_real_pole = -std::numeric_limits<double>::infinity();
    for (const auto& z : r.fit.poles) r.max_real_pole = std::max(r.max_real_pole, z.real());
    r.poor = std::max({r.fit.error, r.error_b, r.error_a}) > o.warn_error || r.error_irf > o.warn_irf;
    const std::string name = pair_label(labels, p.i, p.j);
    if (r.poor)
      out.warnings.push_back(name + ": poor state-space fit (order " + std::to_string(r.fit.order) + ", e_K " +
                             format_number(r.fit.error, 3) + ", e_B " + format_number(r.error_b, 3) + ", e_A " +
                             format_number(r.error_a, 3) + ", e_IRF " + format_number(r.error_irf, 3) + "; limits " +
                             format_number(o.warn_error, 3) + " and " + format_number(o.warn_irf, 3) + " for e_IRF)");
    if (p.i == p.j && !r.fit.passive)
      out.warnings.push_back(name + ": state-space fit not passive (min Re K_fit = " + format_number(r.fit.min_real / scale, 3) +
                             " max|K| at " + format_number(r.omega_min_real, 4) + " rad/s)");
    out.pairs.push_back(std::move(r));
  }
  out.model = assemble_state_space(rr.ndof, out.pair_fits());
  out.max_real_pole = out.model.max_real_pole();
  out.stable = out.max_real_pole < 0;
  if (!out.stable)
    throw NumericalError("state-space fit: the assembled model has a pole with Re = " + format_number(out.max_real_pole, 4) +
                         " >= 0 after stabilisation");
  out.passivity = check_passivity(out.model, out.check_lo, out.check_hi);
  if (!out.passivity.passive)
    out.warnings.push_back("state-space model not passive at " + std::to_string(out.passivity.violations.size()) +
                           " check frequencies (min eigenvalue of the Hermitian part of K_fit " +
                           format_number(out.passivity.min_eigenvalue, 4) + " = " +
                           format_number(1e-9 * out.passivity.min_eigenvalue / out.passivity.tolerance, 3) +
                           " of the largest, at " + format_number(out.passivity.omega_min_eigenvalue, 4) + " rad/s)");
  return out;
}

}  // namespace coral::hydro
