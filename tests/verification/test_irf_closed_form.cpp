// IRF verification against closed forms: B(w) = w^2 exp(-w^2) has
// K(t) = (2/pi) int_0^inf w^2 e^{-w^2} cos(wt) dw = (1/sqrt(pi)) e^{-t^2/4} (1/2 - t^2/4)
// (second t-derivative of int e^{-w^2} cos(wt) dw = (sqrt(pi)/2) e^{-t^2/4}), reproduced to 1e-4
// of K(0) on a 0.01 rad/s grid with observed order 2 in the grid step; and the sine transform used by Ogilvie/Kramers-Kronig:
// int_0^inf K(t) sin(wt) dt for K = e^{-a t} is w / (a^2 + w^2).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coral/hydro/retardation.hpp"

using namespace coral;
using namespace coral::hydro;

namespace {
double k_exact(double t) { return std::exp(-t * t / 4) * (0.5 - t * t / 4) / std::sqrt(kPi); }
/// max |K - K_exact| / K(0) over t in [0, 20] s for data on a grid of step h up to 8 rad/s.
double gaussian_error(double h, bool tail) {
  std::vector<double> w, b, t;
  for (int k = 1; h * k <= 8.0 + 1e-12; ++k) w.push_back(h * k), b.push_back(w.back() * w.back() * std::exp(-w.back() * w.back()));
  for (int n = 0; n <= 2000; ++n) t.push_back(0.01 * n);
  const auto k = retardation_kernel(w, b, t, tail ? fit_power_tail(w, b, 5) : PowerTail{});
  double err = 0;
  for (size_t n = 0; n < t.size(); ++n) err = std::max(err, std::abs(k[n] - k_exact(t[n])));
  return err / k_exact(0.0);
}
}  // namespace

TEST(IrfClosedForm, GaussianDampingCurve) {
  // the quadrature is exact for the piecewise-linear interpolant: the error is that of the
  // interpolant, O(h^2); 1e-4 needs h <= 0.02 rad/s for this curve
  const double e05 = gaussian_error(0.05, false), e02 = gaussian_error(0.02, false), e01 = gaussian_error(0.01, false);
  const double order = std::log(e02 / e01) / std::log(2.0);
  std::printf("Gaussian B: max |K - K_exact| / K(0) = %.3e (h = 0.05), %.3e (h = 0.02), %.3e (h = 0.01); order %.2f\n", e05,
              e02, e01, order);
  EXPECT_LT(e01, 1e-4);
  EXPECT_NEAR(order, 2.0, 0.2);
  const double et = gaussian_error(0.01, true);  // the tail fit (p >> 1 here) must not spoil it
  std::printf("  with the power-law tail: %.3e\n", et);
  EXPECT_LT(et, 1e-4);
}

TEST(IrfClosedForm, SineTransformOfExponential) {
  const double a = 0.4;
  std::vector<double> t, k;
  for (int n = 0; n <= 8000; ++n) t.push_back(0.01 * n), k.push_back(std::exp(-a * t.back()));
  const std::vector<double> w = {0.05, 0.3, 1.0, 4.0};
  const auto s = kernel_sine_transform(t, k, w);
  for (size_t q = 0; q < w.size(); ++q) {
    const double e = w[q] / (a * a + w[q] * w[q]);
    std::printf("sine transform w = %.2f: %.8f exact %.8f\n", w[q], s[q], e);
    EXPECT_NEAR(s[q], e, 1e-5 * e) << "w = " << w[q];
  }
}
