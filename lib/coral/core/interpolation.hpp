#pragma once
/// Interpolation helpers on sorted grids.
#include <span>
#include <vector>

namespace coral {

/// Bracket of x in an ascending grid: indices i0, i1 = i0+1 and weight w of i1
/// (value = (1-w) y[i0] + w y[i1]). Outside the grid the end value is used
/// (w clamped to 0 or 1) and `outside` is set.
struct Bracket {
  size_t i0 = 0, i1 = 0;
  double w = 0.0;
  bool outside = false;
  bool exact = false;  ///< x coincides with a grid point (then i0 == i1)
};
Bracket bracket(std::span<const double> grid, double x, double exact_tol = 1e-9);

/// Piecewise-linear interpolation of y(x) on an ascending grid, constant beyond the ends.
double interp_linear(std::span<const double> x, std::span<const double> y, double xi);

/// Trapezoidal integral of y over x.
double trapezoid(std::span<const double> x, std::span<const double> y);

/// n points evenly spaced from a to b inclusive (n >= 2; n == 1 gives {a}).
std::vector<double> linspace(double a, double b, size_t n);

}  // namespace coral
