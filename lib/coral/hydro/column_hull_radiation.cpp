// Kramers-Kronig step of the column-hull generator (column_hull.hpp): A(omega) from A(inf) and
// B(omega) through the retardation function, with coral-irf's quadrature (retardation.hpp).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "coral/core/error.hpp"
#include "coral/hydro/column_hull.hpp"
#include "coral/hydro/retardation.hpp"

namespace coral::hydro {

CausalAddedMass causal_added_mass(const std::vector<double>& omega, const std::vector<MatX>& b, const MatX& a_inf,
                                  const std::vector<double>& omega_out) {
  if (omega.size() < 2 || omega.size() != b.size()) throw std::invalid_argument("causal_added_mass: bad grid");
  const Eigen::Index n = a_inf.rows();
  CausalAddedMass r;
  r.a.assign(omega_out.size(), a_inf);
  r.a_zero = a_inf;
  // time grid: dt resolves the highest internal frequency (16 samples per period); the horizon is
  // 250 s, extended to pi / (smallest step) for a pair whose |K| has not decayed by then
  double min_step = omega.back();
  for (size_t k = 1; k < omega.size(); ++k) min_step = std::min(min_step, omega[k] - omega[k - 1]);
  const double dt = kPi / (8.0 * omega.back());
  auto grid = [&](double horizon) {
    std::vector<double> t(static_cast<size_t>(std::ceil(horizon / dt)) + 1);
    for (size_t q = 0; q < t.size(); ++q) t[q] = q * dt;
    return t;
  };
  const double full_horizon = std::min(kPi / min_step, 3000.0);
  const std::vector<double> short_time = grid(std::min(250.0, full_horizon));
  double scale = 0;
  for (const auto& m : b) scale = std::max(scale, m.cwiseAbs().maxCoeff());
  std::vector<double> curve(omega.size());
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = i; j < n; ++j) {
      double peak = 0;
      for (size_t k = 0; k < omega.size(); ++k) {
        curve[k] = b[k](i, j);
        peak = std::max(peak, std::abs(curve[k]));
      }
      if (!(peak > 1e-14 * scale)) continue;  // zero pair (e.g. yaw, other body): A = A(inf)
      const PowerTail tail = fit_power_tail(omega, curve, 5);
      std::vector<double> time = short_time;
      std::vector<double> kern = retardation_kernel(omega, curve, time, tail);
      KernelLength len = kernel_length(time, kern, 1e-3, 1e-6);
      if (!len.decayed && full_horizon > time.back() * 1.01) {
        time = grid(full_horizon);
        kern = retardation_kernel(omega, curve, time, tail);
        len = kernel_length(time, kern, 1e-3, 1e-6);
      }
      for (double v : kern)
        if (!std::isfinite(v)) throw NumericalError("coral-hydro: non-finite retardation function of pair (" +
                                                    std::to_string(i + 1) + ", " + std::to_string(j + 1) + ")");
      r.kernel_length = std::max(r.kernel_length, len.amplitude);
      const size_t nt = time.size();
      const std::vector<double> s = kernel_sine_transform(time, kern, omega_out);
      for (size_t q = 0; q < omega_out.size(); ++q) {
        const double v = a_inf(i, j) - s[q] / omega_out[q];
        r.a[q](i, j) = v;
        r.a[q](j, i) = v;
      }
      // A(0) = A(inf) - int t K dt (trapezoid on the piecewise-linear K)
      double m1 = 0;
      for (size_t q = 1; q < nt; ++q) m1 += 0.5 * (time[q] * kern[q] + time[q - 1] * kern[q - 1]) * dt;
      r.a_zero(i, j) = r.a_zero(j, i) = a_inf(i, j) - m1;
    }
  }
  return r;
}

}  // namespace coral::hydro
