#include "coral/hydro/qtf_spectra.hpp"

#include <cmath>

#include "coral/core/error.hpp"
#include "coral/core/interpolation.hpp"

namespace coral::hydro {

DirectionalSea make_directional_sea(const env::WaveSpectrum& spectrum, const env::DirectionalSpreading& spreading,
                                    size_t directions, double omega_min, double omega_max, size_t n) {
  if (n < 2 || !(omega_max > omega_min) || !(omega_min >= 0))
    throw ConfigError("make_directional_sea: need n >= 2 and 0 <= omega_min < omega_max");
  DirectionalSea s;
  s.omega = linspace(omega_min, omega_max, n);
  for (double w : s.omega) s.density.push_back(spectrum.density(w));
  const size_t nd = spreading.type() == env::SpreadingType::none ? 1 : std::max<size_t>(directions, 1);
  const auto bins0 = spreading.discretise(nd, s.omega[0]);
  for (const auto& b : bins0) s.heading_deg.push_back(b.theta * kRadToDeg);
  s.weight.assign(bins0.size(), std::vector<double>(n, 0.0));
  for (size_t k = 0; k < n; ++k) {
    const auto bins = spreading.discretise(nd, s.omega[k]);
    for (size_t j = 0; j < bins.size(); ++j) s.weight[j][k] = bins[j].weight;
  }
  return s;
}

namespace {

/// |Q(w_i, w_j)|^2 summed over the direction bins with their weights, or Re Q(w_i, w_i) (mean).
struct PairEvaluator {
  const DirectionalSea& sea;
  const QtfTable& t;
  std::vector<OmegaBracket> br;
  std::vector<std::vector<HeadingBracket>> hb;  ///< [b1][b2] bracket of the mean heading
  std::vector<std::vector<CMatX>> mats;         ///< [table heading][dof]
  PairEvaluator(const DirectionalSea& s, const QtfTable& table) : sea(s), t(table) {
    for (double w : sea.omega) br.push_back(bracket_omega(t.omega, w));
    const size_t nb = sea.heading_deg.size();
    hb.assign(nb, std::vector<HeadingBracket>(nb));
    for (size_t a = 0; a < nb; ++a)
      for (size_t b = 0; b < nb; ++b)
        hb[a][b] = bracket_heading(t.headings_deg, mean_heading_deg(sea.heading_deg[a], sea.heading_deg[b]));
  }
  Complex value(size_t dof, size_t i, size_t j, size_t b1, size_t b2) const {
    const HeadingBracket& h = hb[b1][b2];
    Complex q = interp2(t.q[h.i0][dof], br[i], br[j]);
    if (h.i0 != h.i1) q = (1.0 - h.w) * q + h.w * interp2(t.q[h.i1][dof], br[i], br[j]);
    return q;
  }
  double squared(size_t dof, size_t i, size_t j) const {
    double s = 0;
    const size_t nb = sea.heading_deg.size();
    for (size_t b1 = 0; b1 < nb; ++b1)
      for (size_t b2 = 0; b2 < nb; ++b2) s += sea.weight[b1][i] * sea.weight[b2][j] * std::norm(value(dof, i, j, b1, b2));
    return s;
  }
};

double trapezoid_sum(const std::vector<double>& y, double h) {
  if (y.size() < 2) return 0.0;
  double s = 0.5 * (y.front() + y.back());
  for (size_t k = 1; k + 1 < y.size(); ++k) s += y[k];
  return s * h;
}

}  // namespace

SecondOrderSpectra second_order_spectra(const DirectionalSea& sea, const QtfTable* diff, const QtfTable* sum,
                                        const std::vector<size_t>& dofs) {
  SecondOrderSpectra r;
  r.dofs = dofs;
  const size_t n = sea.omega.size();
  if (n < 2) throw ConfigError("second_order_spectra: the sea needs at least two frequencies");
  const double h = sea.omega[1] - sea.omega[0];
  r.diagonal_heading = sea.heading_deg.size() > 1;
  r.mean.assign(dofs.size(), 0.0);
  r.slow_std.assign(dofs.size(), 0.0);
  r.sum_std.assign(dofs.size(), 0.0);
  if (diff) {
    const PairEvaluator ev(sea, *diff);
    for (size_t k = 0; k < n; ++k) r.mu.push_back(static_cast<double>(k) * h);
    for (size_t s = 0; s < dofs.size(); ++s) {
      const size_t d = dofs[s];
      std::vector<double> f(n);
      for (size_t i = 0; i < n; ++i) {
        double q = 0;
        for (size_t b = 0; b < sea.heading_deg.size(); ++b) q += sea.weight[b][i] * ev.value(d, i, i, b, b).real();
        f[i] = sea.density[i] * q;
      }
      r.mean[s] = 2.0 * trapezoid_sum(f, h);
      std::vector<double> spec(n, 0.0);
      for (size_t k = 0; k + 1 < n; ++k) {  // mu_k = k h; the integrand runs over i = 0 .. n-1-k
        std::vector<double> g(n - k);
        for (size_t i = 0; i + k < n; ++i) g[i] = sea.density[i] * sea.density[i + k] * ev.squared(d, i, i + k);
        spec[k] = 8.0 * trapezoid_sum(g, h);
      }
      r.slow_std[s] = std::sqrt(trapezoid_sum(spec, h));
      r.slow.push_back(std::move(spec));
    }
  }
  if (sum) {
    const PairEvaluator ev(sea, *sum);
    for (size_t m = 0; m + 1 < 2 * n; ++m) r.sigma.push_back(2.0 * sea.omega[0] + static_cast<double>(m) * h);
    for (size_t s = 0; s < dofs.size(); ++s) {
      const size_t d = dofs[s];
      std::vector<double> spec(2 * n - 1, 0.0);
      for (size_t m = 0; m + 1 < 2 * n; ++m) {  // omega_i + omega_j = sigma_m with i + j = m
        const size_t lo = m >= n ? m - (n - 1) : 0, hi = std::min(m, n - 1);
        std::vector<double> g;
        for (size_t i = lo; i <= hi; ++i) g.push_back(sea.density[i] * sea.density[m - i] * ev.squared(d, i, m - i));
        spec[m] = 4.0 * trapezoid_sum(g, h);
      }
      r.sum_std[s] = std::sqrt(trapezoid_sum(spec, h));
      r.sum.push_back(std::move(spec));
    }
  }
  return r;
}

double regular_mean_drift(const QtfTable& t, size_t dof, double a, double w, double heading) {
  return a * a * qtf_value(t, dof, w, w, heading, heading).real();
}

}  // namespace coral::hydro
