#pragma once
/// Gauss–Legendre quadrature used inside the env module (spectral shape integrals, spreading bins).
/// Internal helper (namespace detail); a general quadrature belongs in core and should replace it.
#include <array>
#include <cmath>

namespace coral::env::detail {

/// 20-point Gauss–Legendre rule on [-1, 1]; nodes from Newton iteration on P_20 (exact to ~1e-16).
struct GaussLegendre20 {
  static constexpr int kN = 20;
  std::array<double, kN> x{}, w{};
  GaussLegendre20() {
    for (int i = 0; i < kN; ++i) {
      double z = std::cos(3.14159265358979323846 * (i + 0.75) / (kN + 0.5));
      double dp = 0.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = z;
        for (int j = 2; j <= kN; ++j) {
          const double p2 = ((2.0 * j - 1.0) * z * p1 - (j - 1.0) * p0) / j;
          p0 = p1;
          p1 = p2;
        }
        dp = kN * (z * p1 - p0) / (z * z - 1.0);
        const double dz = p1 / dp;
        z -= dz;
        if (std::abs(dz) < 1e-16) break;
      }
      x[i] = z;
      w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
    }
  }
};

inline const GaussLegendre20& gauss_legendre20() {
  static const GaussLegendre20 rule;
  return rule;
}

/// Composite 20-point Gauss–Legendre integral of f over [a, b] with `panels` equal panels.
template <class F>
double integrate_gl(F&& f, double a, double b, int panels) {
  if (!(b > a)) return 0.0;
  const auto& r = gauss_legendre20();
  const double h = (b - a) / panels;
  double sum = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double c = a + (p + 0.5) * h, half = 0.5 * h;
    double s = 0.0;
    for (int i = 0; i < GaussLegendre20::kN; ++i) s += r.w[i] * f(c + half * r.x[i]);
    sum += s * half;
  }
  return sum;
}

}  // namespace coral::env::detail
