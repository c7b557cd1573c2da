// Retardation functions: Filon weights against closed forms, power-law tail fit, kernel
// length criteria, Ogilvie A(inf) and Kramers-Kronig on a rational kernel with known A(omega).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coral/core/error.hpp"
#include "coral/hydro/retardation.hpp"

using namespace coral;
using namespace coral::hydro;

namespace {

std::vector<double> grid(double a, double b, double h) {
  std::vector<double> x;
  for (size_t k = 0; a + static_cast<double>(k) * h <= b * (1 + 1e-12); ++k) x.push_back(a + static_cast<double>(k) * h);
  return x;
}

/// K(t) = exp(-a t) (cos(b t) - (a/b) sin(b t)) <=> K(s) = s / ((s + a)^2 + b^2), s = i w:
/// B(w) = Re K = 2 a w^2 / |D|^2 (B(0) = 0, B ~ 2a / w^2 at high frequency), A(w) - A_inf = Im K / w.
Complex rational_k(double a, double b, double w) {
  const Complex s(0.0, w);
  return s / ((s + a) * (s + a) + b * b);
}
double rational_kt(double a, double b, double t) { return std::exp(-a * t) * (std::cos(b * t) - a / b * std::sin(b * t)); }

}  // namespace

TEST(RetardationWeights, ExactForLinearFunctions) {
  // int_0^2 (1 + 3x) cos(x t) dx and the sine integral, closed form, on an irregular grid
  const std::vector<double> x = {0.0, 0.3, 0.35, 1.1, 2.0};
  std::vector<double> f, wc(x.size()), ws(x.size());
  for (double v : x) f.push_back(1 + 3 * v);
  for (double t : {0.0, 1e-7, 0.5, 3.0, 40.0}) {
    linear_fourier_weights(x, t, wc, ws);
    double c = 0, s = 0;
    for (size_t k = 0; k < x.size(); ++k) c += wc[k] * f[k], s += ws[k] * f[k];
    double ce, se;
    if (t < 1e-3) {  // limits: int f = 8, int x f dx = 10 (sin(xt) ~ x t)
      ce = 8, se = 10 * t;
    } else {  // int (1+3x) cos = (1+3x) sin/t + 3 cos/t^2 ; int (1+3x) sin = -(1+3x) cos/t + 3 sin/t^2
      ce = (7 * std::sin(2 * t) / t + 3 * std::cos(2 * t) / (t * t)) - (3 / (t * t));
      se = (-7 * std::cos(2 * t) / t + 3 * std::sin(2 * t) / (t * t)) - (-1 / t);
    }
    EXPECT_NEAR(c, ce, 1e-9 * (1 + std::abs(ce))) << "t = " << t;
    EXPECT_NEAR(s, se, 1e-9 * (1 + std::abs(se))) << "t = " << t;
  }
}

TEST(RetardationTail, FitsExactPowerLaw) {
  const auto w = grid(0.1, 5.0, 0.1);
  std::vector<double> b;
  for (double x : w) b.push_back(7.0 / std::pow(x, 3.0));
  const PowerTail t = fit_power_tail(w, b, 5);
  ASSERT_TRUE(t.active) << t.note;
  EXPECT_NEAR(t.p, 3.0, 1e-9);
  EXPECT_NEAR(t.c, 7.0, 1e-8);
  b.back() = -b.back();
  EXPECT_FALSE(fit_power_tail(w, b, 5).active);
  for (double& v : b) v = 1.0;  // p = 0: not integrable
  const PowerTail flat = fit_power_tail(w, b, 5);
  EXPECT_FALSE(flat.active);
  EXPECT_NE(flat.note.find("decay exponent"), std::string::npos) << flat.note;
}

TEST(RetardationTail, RemainderMatchesQuadrature) {
  // int_W^inf c w^-p cos(wt) dw by brute force vs the asymptotic formula, W t >= 4
  const double c = 2.0, p = 2.0, W = 50.0;
  for (double t : {0.2, 1.0, 3.0}) {
    double sum = 0;
    const double h = 2e-3;
    for (double w = W; w < 5000.0; w += h) {
      const double m = w + 0.5 * h;
      sum += c * std::pow(m, -p) * std::cos(m * t) * h;
    }
    const double r = power_tail_remainder(c, p, W, t);
    std::printf("tail remainder t = %.2f: quadrature %.6e, formula %.6e\n", t, sum, r);
    EXPECT_NEAR(r, sum, 2e-3 * c / W) << "t = " << t;
  }
  EXPECT_NEAR(power_tail_remainder(c, p, W, 0.0), c / W, 1e-15);
}

TEST(RetardationKernel, RationalKernelWithTail) {
  // B(w) = 2 a w^2 / |D|^2 decays like 2a / w^2: the tail fit must recover most of the missing K(0)
  const double a = 0.8, bb = 1.2;
  const auto w = grid(0.05, 5.0, 0.05);
  std::vector<double> bw;
  for (double x : w) bw.push_back(rational_k(a, bb, x).real());
  const auto t = grid(0.0, 30.0, 0.01);
  const PowerTail tail = fit_power_tail(w, bw, 5);
  ASSERT_TRUE(tail.active) << tail.note;
  EXPECT_NEAR(tail.p, 2.0, 0.15);  // local exponent at 5 rad/s is not yet the asymptotic 2
  const auto k_fit = retardation_kernel(w, bw, t, tail);
  const auto k_none = retardation_kernel(w, bw, t, PowerTail{});
  double e_fit = 0, e_none = 0;
  for (size_t n = 0; n < t.size(); ++n) {
    const double ke = rational_kt(a, bb, t[n]);
    e_fit = std::max(e_fit, std::abs(k_fit[n] - ke));
    e_none = std::max(e_none, std::abs(k_none[n] - ke));
  }
  std::printf("rational kernel: p = %.4f, max |K - K_exact| / K(0): tail %.3e, no tail %.3e\n", tail.p, e_fit, e_none);
  EXPECT_LT(e_fit, 2e-2);
  EXPECT_GT(e_none, 10 * e_fit);
}

TEST(RetardationKernel, LengthCriteria) {
  const auto t = grid(0.0, 100.0, 0.05);
  std::vector<double> k;
  for (double x : t) k.push_back(std::exp(-0.5 * x));
  const KernelLength len = kernel_length(t, k, 1e-3, 1e-6);
  // |K| = 1e-3 at t = 2 ln(1000) = 13.8155; energy exp(-T) = 1e-6 at T = 13.8155
  EXPECT_NEAR(len.amplitude, 2 * std::log(1000.0), 0.06);
  EXPECT_NEAR(len.energy, std::log(1e6), 0.06);
  EXPECT_TRUE(len.decayed);
  std::vector<double> slow;
  for (double x : t) slow.push_back(std::cos(x) / (1 + x));
  EXPECT_FALSE(kernel_length(t, slow, 1e-3, 1e-6).decayed);
}

TEST(RetardationDatabase, OgilvieAndKramersKronigOnRationalKernel) {
  // 2 DOFs: diagonal rational kernels, coupling 0 (negligible), A_inf = 3 and 5
  const double a1 = 0.8, b1 = 1.2, a2 = 0.5, b2 = 0.7;
  const auto w = grid(0.05, 6.0, 0.05);
  std::vector<MatX> am, bm;
  for (double x : w) {
    MatX A = MatX::Zero(2, 2), B = MatX::Zero(2, 2);
    const Complex k1 = rational_k(a1, b1, x), k2 = rational_k(a2, b2, x);
    B(0, 0) = k1.real(), A(0, 0) = 3.0 + k1.imag() / x;
    B(1, 1) = k2.real(), A(1, 1) = 5.0 + k2.imag() / x;
    am.push_back(A), bm.push_back(B);
  }
  MatX ainf(2, 2);
  ainf << 3.0, 0.0, 0.0, 5.0;
  RetardationOptions opt;
  opt.dt = 0.02;
  const RetardationResult r = compute_retardation(w, am, bm, &ainf, opt);
  ASSERT_EQ(r.pairs.size(), 4u);
  for (const auto& p : r.pairs) {
    std::printf("pair %zu%zu: negligible %d, K(0) %.5f, A_inf %.5f (spread %.2e), mismatch %.2e, KK %.2e, length %.2f s\n",
                p.i, p.j, p.negligible, p.k0, p.a_inf, p.a_inf_max - p.a_inf_min, p.a_inf_mismatch, p.kk_error, p.length);
    if (p.i != p.j) {
      EXPECT_TRUE(p.negligible);
      continue;
    }
    EXPECT_FALSE(p.negligible);
    EXPECT_NEAR(p.k0, 1.0, 1e-2);  // pre-asymptotic tail, see RationalKernelWithTail
    EXPECT_LT(p.a_inf_mismatch, 1e-3);
    EXPECT_LT(p.kk_error, 1e-2);
    ASSERT_TRUE(p.kk_error_given.has_value());
    EXPECT_LT(*p.kk_error_given, 2e-2);
    EXPECT_TRUE(p.decayed);
  }
  // kernel lengths: |K| < 1e-3 after about ln(1000)/a
  EXPECT_NEAR(r.pairs[0].length_amplitude, std::log(1000.0) / a1, 1.5);
  EXPECT_NEAR(r.kernel_length, std::max(r.pairs[0].length, r.pairs[3].length), 1e-12);
  RetardationOptions diag = opt;
  diag.pairs = PairSelection::kDiagonal;
  EXPECT_EQ(compute_retardation(w, am, bm, nullptr, diag).pairs.size(), 2u);
}

TEST(RetardationDatabase, RejectsBadTables) {
  std::vector<double> w = {0.5, 0.4};
  std::vector<MatX> m(2, MatX::Zero(1, 1));
  EXPECT_THROW(compute_retardation(w, m, m, nullptr, {}), ConfigError);
  w = {0.4, 0.5};
  m[1](0, 0) = NAN;
  EXPECT_THROW(compute_retardation(w, m, m, nullptr, {}), NumericalError);
}
