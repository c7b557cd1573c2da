// Radiation state-space fit of hydro/state_space_fit.hpp on synthetic data with a known rational
// kernel: band choice (data end, negative damping, spike, user value), exact recovery with the
// quality numbers near zero, impulse response against the closed form, stability and passivity.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coral/core/error.hpp"
#include "coral/hydro/retardation.hpp"
#include "coral/hydro/state_space_fit.hpp"

using namespace coral;
using namespace coral::hydro;

namespace {

/// K(s) = 2 s / (s^2 + 0.6 s + 0.9) + 1.5 s / ((s + 1.5)(s + 2)), passive (Re K(i w) >= 0).
Complex k_diag(double w) {
  const Complex s(0, w);
  return 2.0 * s / (s * s + 0.6 * s + 0.9) + 1.5 * s / ((s + 1.5) * (s + 2.0));
}
/// Coupling term 0.3 s / (s^2 + 0.8 s + 1.2).
Complex k_cross(double w) {
  const Complex s(0, w);
  return 0.3 * s / (s * s + 0.8 * s + 1.2);
}

struct Tables {
  std::vector<double> omega;
  std::vector<MatX> a, b;
  MatX a_inf = MatX::Identity(2, 2) * 5.0;
};

/// 2-DOF tables B = Re K, A = A(inf) + Im K / w on 0.02 .. w_max (step 0.02).
Tables tables(double w_max) {
  Tables t;
  for (double w = 0.02; w <= w_max + 1e-9; w += 0.02) {
    MatX a(2, 2), b(2, 2);
    const Complex kd = k_diag(w), kc = k_cross(w);
    b << kd.real(), kc.real(), kc.real(), kd.real();
    a << kd.imag() / w, kc.imag() / w, kc.imag() / w, kd.imag() / w;
    t.omega.push_back(w);
    t.a.push_back(a + t.a_inf);
    t.b.push_back(b);
  }
  return t;
}

}  // namespace

TEST(StateSpaceFitBand, DataEndNegativeDampingSpikeAndUser) {
  Tables t = tables(10.0);
  FitBand r = radiation_fit_band(t.omega, t.a, t.b, {});
  EXPECT_EQ(r.reason, "data end");
  EXPECT_NEAR(r.omega_max, 10.0, 1e-9);
  // B_11 falls linearly from 7 rad/s on (a kink, not a spike) and turns negative: band 0.7 x that frequency
  size_t k7 = 0;
  while (t.omega[k7] < 7.0 - 1e-9) ++k7;
  const double b7 = t.b[k7](1, 1);
  double w_neg = 0;
  for (size_t k = k7; k < t.omega.size(); ++k) {
    t.b[k](1, 1) = b7 - 0.1 * (t.omega[k] - t.omega[k7]);
    if (w_neg == 0 && t.b[k](1, 1) < 0) w_neg = t.omega[k];
  }
  ASSERT_GT(w_neg, 7.0);
  r = radiation_fit_band(t.omega, t.a, t.b, {}, {"x", "y"});
  std::printf("band %.4f rad/s (%s: %s), first negative B at %.2f rad/s\n", r.omega_max, r.reason.c_str(), r.detail.c_str(), w_neg);
  EXPECT_EQ(r.reason, "negative damping");
  EXPECT_NEAR(r.omega_max, 0.7 * w_neg, 1e-6) << r.detail;
  EXPECT_NE(r.detail.find("B_y"), std::string::npos) << r.detail;
  // an isolated spike of A_00 at 6 rad/s: band 0.7 x 6 = 4.2 rad/s
  size_t k6 = 0;
  while (t.omega[k6] < 6.0 - 1e-9) ++k6;
  t.a[k6](0, 0) += 1.0;
  r = radiation_fit_band(t.omega, t.a, t.b, {});
  EXPECT_EQ(r.reason, "irregular frequency");
  EXPECT_NEAR(r.omega_max, 0.7 * t.omega[k6], 1e-6) << r.detail;
  // user value wins (clipped to the data)
  r = radiation_fit_band(t.omega, t.a, t.b, {7.5, 0.7});
  EXPECT_EQ(r.reason, "user");
  EXPECT_NEAR(r.omega_max, 7.5, 1e-12);
  r = radiation_fit_band(t.omega, t.a, t.b, {50.0, 0.7});
  EXPECT_NEAR(r.omega_max, 10.0, 1e-9);
  EXPECT_THROW(radiation_fit_band(t.omega, t.a, t.b, {0.0, 1.5}), ConfigError);
}

TEST(StateSpaceFitModel, RecoversKnownKernelWithQualityReport) {
  const Tables t = tables(20.0);
  RetardationOptions ro;
  ro.dt = 0.05;
  ro.duration = 40.0;
  const RetardationResult rr = compute_retardation(t.omega, t.a, t.b, nullptr, ro);
  RadiationFitOptions o;
  o.tolerance = 1e-4;
  o.max_order = 8;
  const RadiationFit f = fit_radiation_state_space(t.omega, t.a, t.b, t.a_inf, rr, o, {"x", "y"});
  ASSERT_EQ(f.pairs.size(), 4u);
  for (const auto& p : f.pairs) {
    std::printf("pair %zu%zu: order %zu, e_K %.2e, e_B %.2e, e_A %.2e, e_IRF %.2e (max %.2e), max Re pole %.3f, passive %d\n",
                p.i, p.j, p.fit.order, p.fit.error, p.error_b, p.error_a, p.error_irf, p.error_irf_max, p.max_real_pole,
                p.fit.passive);
    EXPECT_EQ(p.fit.order, p.i == p.j ? 4u : 2u);
    EXPECT_LT(p.fit.error, 1e-6);
    EXPECT_LT(p.error_b, 1e-6);
    EXPECT_LT(p.error_a, 1e-6);
    // K(t) of the convolution comes from B sampled to 20 rad/s plus a power-law tail: ~1e-3
    EXPECT_LT(p.error_irf, 5e-3) << "e_IRF of pair " << p.i << p.j;
    EXPECT_LT(p.max_real_pole, 0.0);
    EXPECT_FALSE(p.poor);
    if (p.i == p.j) {
      EXPECT_TRUE(p.fit.passive);
    }
  }
  EXPECT_TRUE(f.stable);
  EXPECT_LT(f.max_real_pole, 0.0);
  EXPECT_EQ(f.model.states(), 12u);
  EXPECT_TRUE(f.passivity.passive) << "min eigenvalue " << f.passivity.min_eigenvalue;
  EXPECT_TRUE(f.warnings.empty()) << f.warnings.front();
  EXPECT_EQ(f.band.reason, "data end");
}

TEST(StateSpaceFitModel, ImpulseResponseMatchesClosedForm) {
  // K(s) = n1 s / ((s - p1)(s - p2)): K(t) = n1 (p1 e^{p1 t} - p2 e^{p2 t}) / (p1 - p2)
  RationalFit f;
  f.order = 2;
  const double p1 = -0.4, p2 = -1.7, n1 = 3.0;
  f.num = {0.0, n1};
  f.den = {p1 * p2, -(p1 + p2), 1.0};
  const auto k = fit_impulse_response(f, 0.05, 400);
  double worst = 0;
  for (size_t m = 0; m < k.size(); ++m) {
    const double t = 0.05 * static_cast<double>(m);
    const double exact = n1 * (p1 * std::exp(p1 * t) - p2 * std::exp(p2 * t)) / (p1 - p2);
    worst = std::max(worst, std::abs(k[m] - exact));
  }
  std::printf("impulse response: max error %.2e (K(0) = %.3f)\n", worst, n1);
  EXPECT_LT(worst, 1e-10 * n1);
}

TEST(StateSpaceFitModel, PoorFitIsFlagged) {
  const Tables t = tables(20.0);
  RetardationOptions ro;
  ro.dt = 0.05;
  ro.duration = 40.0;
  const RetardationResult rr = compute_retardation(t.omega, t.a, t.b, nullptr, ro);
  RadiationFitOptions o;
  o.order = 2;  // the 4-state diagonal kernel with 2 states
  const RadiationFit f = fit_radiation_state_space(t.omega, t.a, t.b, t.a_inf, rr, o, {"x", "y"});
  bool flagged = false;
  for (const auto& p : f.pairs)
    if (p.i == p.j) {
      std::printf("order 2 on the 4-state kernel: e_K %.3f, e_B %.3f, e_A %.3f, e_IRF %.3f\n", p.fit.error, p.error_b,
                  p.error_a, p.error_irf);
      EXPECT_TRUE(p.poor);
      flagged = true;
    }
  EXPECT_TRUE(flagged);
  ASSERT_FALSE(f.warnings.empty());
  EXPECT_NE(f.warnings.front().find("K_x_x"), std::string::npos) << f.warnings.front();
  EXPECT_THROW(fit_radiation_state_space(t.omega, t.a, t.b, t.a_inf, rr, RadiationFitOptions{{}, 1, 10, 0.01, 5e-3, 0.05, 0.15}),
               ConfigError);
}
