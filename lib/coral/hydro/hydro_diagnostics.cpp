#include "coral/hydro/hydro_diagnostics.hpp"

#include <algorithm>
#include <cmath>

namespace coral::hydro {

std::string to_string(RadiationQuantity q) { return q == RadiationQuantity::kAddedMass ? "A" : "B"; }

std::vector<AsymmetryEntry> radiation_asymmetry(const HydroDatabase& db, const AsymmetryOptions& o) {
  std::vector<AsymmetryEntry> out;
  const size_t n = db.ndof();
  for (RadiationQuantity q : {RadiationQuantity::kAddedMass, RadiationQuantity::kDamping}) {
    const auto& tab = q == RadiationQuantity::kAddedMass ? db.added_mass_table() : db.damping_table();
    std::vector<AsymmetryEntry> part;
    for (size_t i = 0; i < n; ++i)
      for (size_t j = i + 1; j < n; ++j) {
        AsymmetryEntry e;
        e.quantity = q;
        e.i = i;
        e.j = j;
        bool any = false;
        for (size_t k = 0; k < tab.size(); ++k) {
          const MatX& m = tab[k];
          const auto ii = static_cast<Eigen::Index>(i), jj = static_cast<Eigen::Index>(j);
          const double xij = m(ii, jj), xji = m(jj, ii);
          const double den = std::max({std::abs(xij), std::abs(xji),
                                       o.floor_factor * std::sqrt(std::abs(m(ii, ii) * m(jj, jj))), 1e-300});
          const double r = std::abs(xij - xji) / den;
          if (!any || r > e.max_relative) {
            any = true;
            e.max_relative = r;
            e.omega = db.omega()[k];
            e.x_ij = xij;
            e.x_ji = xji;
          }
        }
        if (any) part.push_back(e);
      }
    std::stable_sort(part.begin(), part.end(),
                     [](const AsymmetryEntry& a, const AsymmetryEntry& b) { return a.max_relative > b.max_relative; });
    out.insert(out.end(), part.begin(), part.end());
  }
  return out;
}

std::vector<NegativeDamping> negative_damping(const HydroDatabase& db, double tol) {
  std::vector<NegativeDamping> out;
  const auto& b = db.damping_table();
  for (size_t i = 0; i < db.ndof(); ++i) {
    const auto ii = static_cast<Eigen::Index>(i);
    NegativeDamping d;
    d.dof = i;
    for (const MatX& m : b) d.max_abs = std::max(d.max_abs, std::abs(m(ii, ii)));
    const double threshold = -tol * d.max_abs;
    for (size_t k = 0; k < b.size(); ++k) {
      const double v = b[k](ii, ii);
      if (v < threshold && v < 0.0) {
        d.omega.push_back(db.omega()[k]);
        if (v < d.most_negative) {
          d.most_negative = v;
          d.omega_most_negative = db.omega()[k];
        }
      }
    }
    if (!d.omega.empty()) out.push_back(d);
  }
  return out;
}

std::vector<Spike> find_spikes(const std::vector<double>& w, const std::vector<double>& y, const SpikeOptions& o) {
  std::vector<Spike> out;
  const size_t n = w.size();
  if (n < 5 || y.size() != n) return out;
  std::vector<double> r(n, 0.0);
  double ymax = 0.0;
  for (double v : y) ymax = std::max(ymax, std::abs(v));
  for (size_t k = 1; k + 1 < n; ++k) {
    const double t = (w[k] - w[k - 1]) / (w[k + 1] - w[k - 1]);
    r[k] = y[k] - ((1.0 - t) * y[k - 1] + t * y[k + 1]);
  }
  std::vector<char> flag(n, 0);
  std::vector<double> ratio(n, 0.0), window;
  for (size_t k = 1; k + 1 < n; ++k) {
    window.clear();
    // the 2*half_window interior points nearest to k (k excluded), shifted at the ends
    size_t lo = k > o.half_window ? k - o.half_window : 1;
    size_t hi = std::min(n - 2, k + o.half_window);
    while (hi - lo < 2 * o.half_window && (lo > 1 || hi < n - 2)) {
      if (hi < n - 2) ++hi;
      else --lo;
    }
    for (size_t m = lo; m <= hi; ++m)
      if (m != k) window.push_back(std::abs(r[m]));
    if (window.empty()) continue;
    std::nth_element(window.begin(), window.begin() + static_cast<long>(window.size() / 2), window.end());
    const double med = window[window.size() / 2];
    const double a = std::abs(r[k]);
    ratio[k] = med > 0 ? a / med : (a > 0 ? HUGE_VAL : 0.0);
    if (a > o.ratio * med && a > o.floor_rel * ymax) flag[k] = 1;
  }
  for (size_t k = 1; k + 1 < n;) {
    if (!flag[k]) {
      ++k;
      continue;
    }
    size_t best = k;
    size_t m = k;
    for (; m + 1 < n && flag[m]; ++m)
      if (std::abs(r[m]) > std::abs(r[best])) best = m;
    Spike s;
    s.index = best;
    s.omega = w[best];
    s.value = y[best];
    s.predicted = y[best] - r[best];
    s.ratio = ratio[best];
    out.push_back(s);
    k = m;
  }
  return out;
}

std::vector<Spike> irregular_frequency_spikes(const HydroDatabase& db, const SpikeOptions& o) {
  std::vector<Spike> out;
  std::vector<double> y(db.omega().size());
  for (RadiationQuantity q : {RadiationQuantity::kAddedMass, RadiationQuantity::kDamping}) {
    const auto& tab = q == RadiationQuantity::kAddedMass ? db.added_mass_table() : db.damping_table();
    for (size_t i = 0; i < db.ndof(); ++i) {
      const auto ii = static_cast<Eigen::Index>(i);
      for (size_t k = 0; k < tab.size(); ++k) y[k] = tab[k](ii, ii);
      for (Spike s : find_spikes(db.omega(), y, o)) {
        s.quantity = q;
        s.dof = i;
        out.push_back(s);
      }
    }
  }
  return out;
}

}  // namespace coral::hydro
