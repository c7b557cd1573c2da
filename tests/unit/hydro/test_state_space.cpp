// State-space identification on synthetic kernels with known poles: recovery of the poles and
// of K(i w), stabilisation of a forced unstable fit, passivity checks, MIMO assembly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "coral/core/error.hpp"
#include "coral/hydro/state_space.hpp"

using namespace coral;
using namespace coral::hydro;

namespace {
/// K(s) = 2 s / (s^2 + 0.6 s + 0.9) + 1.5 s / ((s + 1.5)(s + 2)): 4 states, poles -0.3 +- 0.9i,
/// -1.5, -2; each term has Re K(i w) = 2 a c w^2 / |D|^2 >= 0 (passive).
Complex k3(double w) {
  const Complex s(0, w);
  return 2.0 * s / (s * s + 0.6 * s + 0.9) + 1.5 * s / ((s + 1.5) * (s + 2.0));
}
std::vector<double> grid() {
  std::vector<double> w;
  for (int k = 1; k <= 100; ++k) w.push_back(0.05 * k);
  return w;
}
}  // namespace

TEST(StateSpaceFit, RecoversKnownPoles) {
  const auto w = grid();
  std::vector<Complex> k;
  for (double x : w) k.push_back(k3(x));
  const RationalFit f = fit_rational(w, k, 4);
  std::printf("order 4: error %.2e after %d iterations; poles", f.error, f.iterations);
  for (const auto& p : f.poles) std::printf(" (%.6f, %.6f)", p.real(), p.imag());
  std::printf("\n");
  EXPECT_LT(f.error, 1e-8);
  std::vector<Complex> want = {{-0.3, 0.9}, {-0.3, -0.9}, {-1.5, 0.0}, {-2.0, 0.0}};
  for (const auto& p : want) {
    double best = 1e9;
    for (const auto& q : f.poles) best = std::min(best, std::abs(p - q));
    EXPECT_LT(best, 1e-6) << "pole " << p;
  }
  for (double x : {0.01, 0.7, 3.0, 20.0}) EXPECT_LT(std::abs(f.eval(x) - k3(x)), 1e-6 * std::abs(k3(x)) + 1e-9) << "w = " << x;
  EXPECT_EQ(f.num[0], 0.0);
  EXPECT_EQ(f.den.back(), 1.0);
}

TEST(StateSpaceFit, AutoOrderStableAndPassive) {
  const auto w = grid();
  std::vector<Complex> k;
  for (double x : w) k.push_back(k3(x));
  const RationalFit f = fit_rational_auto(w, k, 8, 1e-4, true);
  std::printf("auto: order %zu, error %.2e, passive %d, min Re %.3e\n", f.order, f.error, f.passive, f.min_real);
  EXPECT_EQ(f.order, 4u);
  EXPECT_TRUE(f.passive);
  for (const auto& p : f.poles) EXPECT_LT(p.real(), 0.0);
  // order 2 on the same data: coarse but stable
  const RationalFit f2 = fit_rational(w, k, 2);
  for (const auto& p : f2.poles) EXPECT_LT(p.real(), 0.0);
  EXPECT_GT(f2.error, 1e-3);
}

TEST(StateSpaceFit, ReflectsUnstablePoles) {
  // data of an unstable system K(s) = s / (s^2 - 0.2 s + 1): the fit must come out stable
  const auto w = grid();
  std::vector<Complex> k;
  for (double x : w) {
    const Complex s(0, x);
    k.push_back(s / (s * s - 0.2 * s + 1.0));
  }
  const RationalFit f = fit_rational(w, k, 2);
  std::printf("unstable data: reflected %d, poles (%.4f, %.4f), error %.3e\n", f.reflected_poles, f.poles[0].real(),
              f.poles[0].imag(), f.error);
  EXPECT_EQ(f.reflected_poles, 2);
  for (const auto& p : f.poles) EXPECT_LT(p.real(), 0.0);
  EXPECT_THROW(fit_rational(w, std::vector<Complex>(w.size(), 0.0), 2), NumericalError);
  EXPECT_THROW(fit_rational(w, k, 1), ConfigError);
}

TEST(StateSpaceModel, AssemblyTransferAndPassivity) {
  const auto w = grid();
  std::vector<Complex> k11, k12;
  for (double x : w) k11.push_back(k3(x)), k12.push_back(0.2 * k3(x));
  std::vector<PairFit> fits = {{0, 0, fit_rational(w, k11, 4)}, {1, 1, fit_rational(w, k11, 4)},
                               {0, 1, fit_rational(w, k12, 4)}, {1, 0, fit_rational(w, k12, 4)}};
  const StateSpaceModel m = assemble_state_space(2, fits);
  EXPECT_EQ(m.states(), 16u);
  EXPECT_EQ(m.states_per_dof, (std::vector<int>{8, 8}));
  EXPECT_LT(m.max_real_pole(), 0.0);
  for (double x : {0.3, 1.0, 2.5}) {
    const CMatX h = m.transfer(x);
    EXPECT_LT(std::abs(h(0, 0) - k3(x)), 1e-6 * std::abs(k3(x)));
    EXPECT_LT(std::abs(h(0, 1) - 0.2 * k3(x)), 1e-6 * std::abs(k3(x)));
  }
  const PassivityReport ok = check_passivity(m, 0.005, 50.0, 400);
  std::printf("passive model: min eigenvalue %.3e at %.3f rad/s\n", ok.min_eigenvalue, ok.omega_min_eigenvalue);
  EXPECT_TRUE(ok.passive);
  // a coupling larger than the diagonal makes Re K indefinite
  std::vector<Complex> big;
  for (double x : w) big.push_back(1.5 * k3(x));
  fits[2].fit = fit_rational(w, big, 4);
  fits[3].fit = fits[2].fit;
  const PassivityReport bad = check_passivity(assemble_state_space(2, fits), 0.005, 50.0, 400);
  std::printf("non-passive model: min eigenvalue %.3e, %zu violations\n", bad.min_eigenvalue, bad.violations.size());
  EXPECT_FALSE(bad.passive);
  EXPECT_LT(bad.min_eigenvalue, 0.0);
  // HydroDyn export flips the output sign only
  const io::SsFile f = to_hydrodyn(m, "test");
  EXPECT_DOUBLE_EQ(f.c(0, 0), -m.c(0, 0));
  EXPECT_LT(std::abs(from_hydrodyn(f).transfer(1.0)(0, 0) - m.transfer(1.0)(0, 0)), 1e-12);
}
