#include "coral/core/interpolation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace coral {

Bracket bracket(std::span<const double> g, double x, double exact_tol) {
  Bracket b;
  if (g.empty()) throw std::invalid_argument("bracket: empty grid");
  const double scale = std::max(std::abs(g.front()), std::abs(g.back())) + 1e-300;
  if (g.size() == 1 || x <= g.front()) {
    b.outside = x < g.front() - exact_tol * scale;
    b.exact = !b.outside && std::abs(x - g.front()) <= exact_tol * scale;
    return b;
  }
  if (x >= g.back()) {
    b.i0 = b.i1 = g.size() - 1;
    b.outside = x > g.back() + exact_tol * scale;
    b.exact = !b.outside;
    return b;
  }
  auto it = std::upper_bound(g.begin(), g.end(), x);
  size_t i1 = static_cast<size_t>(it - g.begin());
  size_t i0 = i1 - 1;
  if (std::abs(x - g[i0]) <= exact_tol * scale) {
    b.i0 = b.i1 = i0;
    b.exact = true;
    return b;
  }
  if (std::abs(x - g[i1]) <= exact_tol * scale) {
    b.i0 = b.i1 = i1;
    b.exact = true;
    return b;
  }
  b.i0 = i0;
  b.i1 = i1;
  b.w = (x - g[i0]) / (g[i1] - g[i0]);
  return b;
}

double interp_linear(std::span<const double> x, std::span<const double> y, double xi) {
  if (x.size() != y.size()) throw std::invalid_argument("interp_linear: size mismatch");
  Bracket b = bracket(x, xi);
  return (1.0 - b.w) * y[b.i0] + b.w * y[b.i1];
}

double trapezoid(std::span<const double> x, std::span<const double> y) {
  double s = 0.0;
  for (size_t i = 1; i < x.size(); ++i) s += 0.5 * (y[i] + y[i - 1]) * (x[i] - x[i - 1]);
  return s;
}

std::vector<double> linspace(double a, double b, size_t n) {
  std::vector<double> v(n);
  if (n == 1) {
    v[0] = a;
    return v;
  }
  for (size_t i = 0; i < n; ++i) v[i] = a + (b - a) * static_cast<double>(i) / static_cast<double>(n - 1);
  return v;
}

}  // namespace coral
