// Radiation memory loads against the closed-form convolution of an exponential kernel
// K(t) = c e^{-a t} with v(t) = sin(w t):  mu(t) = c [a sin wt - w cos wt + w e^{-at}] / (a^2 + w^2).
// The state-space load uses the exact realisation (A = -a, B = 1, C = c). Both are second order
// in dt: errors below 2e-4 of max|mu| at dt = 0.02 s (measured ~1e-5), the h != dt path below 1e-3.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <span>

#include "coral/hydro/state_space.hpp"
#include "coral/sim/load_radiation.hpp"

using namespace coral;

namespace {

constexpr double kA = 0.8, kC = 5.0e4, kW = 1.3;

double mu_exact(double t) { return kC * (kA * std::sin(kW * t) - kW * std::cos(kW * t) + kW * std::exp(-kA * t)) / (kA * kA + kW * kW); }

sim::RadiationKernels kernels(double dt) {
  sim::RadiationKernels k;
  k.dofs = {0, 1, 2, 3, 4, 5};
  k.a_inf = MatX::Zero(6, 6);
  k.a_inf(2, 2) = 3.0e3;
  k.dt = dt;
  sim::RadiationKernels::Pair p;
  p.i = 2;
  p.j = 2;
  const auto n = static_cast<size_t>(std::ceil(25.0 / kA / dt));
  for (size_t m = 0; m <= n; ++m) p.k.push_back(kC * std::exp(-kA * dt * static_cast<double>(m)));
  k.pairs.push_back(p);
  return k;
}

sim::BodyState body(double t) {
  sim::BodyState b;
  b.velocity.z() = std::sin(kW * t);
  b.acceleration.z() = kW * std::cos(kW * t);
  return b;
}

double memory_force(const sim::Load& load, double t, const sim::BodyState& b, sim::LoadJacobian* jac = nullptr) {
  sim::SystemState s;
  s.time = t;
  s.bodies = std::span<const sim::BodyState>(&b, 1);
  VecX f = VecX::Zero(6);
  load.add(s, f, jac);
  return -f[2] - 3.0e3 * b.acceleration.z();  // mu
}

void commit(sim::Load& load, double t) {
  const sim::BodyState b = body(t);
  sim::SystemState s;
  s.time = t;
  s.bodies = std::span<const sim::BodyState>(&b, 1);
  load.commit(s);
}

}  // namespace

TEST(RadiationLoad, ConvolutionMatchesClosedForm) {
  const double dt = 0.02;
  sim::RadiationLoad load("rad", kernels(dt));
  const double scale = kC / std::sqrt(kA * kA + kW * kW);
  double worst = 0.0, worst_half = 0.0;
  commit(load, 0.0);
  for (int n = 1; n <= 3000; ++n) {  // 60 s: beyond the kernel length (31 s)
    const double t = n * dt;
    if (n % 7 == 0) worst_half = std::max(worst_half, std::abs(memory_force(load, t - 0.5 * dt, body(t - 0.5 * dt)) - mu_exact(t - 0.5 * dt)));
    worst = std::max(worst, std::abs(memory_force(load, t, body(t)) - mu_exact(t)));
    commit(load, t);
  }
  EXPECT_LT(worst / scale, 2e-4) << "max |mu - exact| / scale";
  EXPECT_LT(worst_half / scale, 1e-3) << "trial at t_c + dt/2";
  std::printf("convolution: max error %.3e, half-step %.3e (relative)\n", worst / scale, worst_half / scale);
}

TEST(RadiationLoad, Tangents) {
  const double dt = 0.05;
  sim::RadiationLoad load("rad", kernels(dt));
  commit(load, 0.0);
  commit(load, dt);
  sim::BodyState b = body(2 * dt);
  sim::LoadJacobian jac;
  jac.resize(6);
  memory_force(load, 2 * dt, b, &jac);
  const double h = 1e-6;
  sim::BodyState bp = b, bm = b;
  bp.velocity.z() += h;
  bm.velocity.z() -= h;
  sim::SystemState sp, sm;
  VecX fp = VecX::Zero(6), fm = VecX::Zero(6);
  sp.time = sm.time = 2 * dt;
  sp.bodies = std::span<const sim::BodyState>(&bp, 1);
  sm.bodies = std::span<const sim::BodyState>(&bm, 1);
  load.add(sp, fp, nullptr);
  load.add(sm, fm, nullptr);
  EXPECT_NEAR(jac.damping(2, 2), -(fp[2] - fm[2]) / (2 * h), 1e-6 * kC) << "damping = dt/2 K(0) = " << 0.5 * dt * kC;
  EXPECT_NEAR(jac.damping(2, 2), 0.5 * dt * kC, 1e-9 * kC);
  EXPECT_DOUBLE_EQ(jac.mass(2, 2), 3.0e3);
}

TEST(RadiationLoad, StateSpaceMatchesClosedForm) {
  const double dt = 0.02;
  hydro::StateSpaceModel m;
  m.a = MatX::Constant(1, 1, -kA);
  m.b = MatX::Zero(1, 6);
  m.b(0, 2) = 1.0;
  m.c = MatX::Zero(6, 1);
  m.c(2, 0) = kC;
  m.states_per_dof = {0, 0, 1, 0, 0, 0};
  MatX ainf = MatX::Zero(6, 6);
  ainf(2, 2) = 3.0e3;
  sim::RadiationStateSpaceLoad load("ss", {0, 1, 2, 3, 4, 5}, ainf, m, dt);
  const double scale = kC / std::sqrt(kA * kA + kW * kW);
  double worst = 0.0;
  commit(load, 0.0);
  for (int n = 1; n <= 3000; ++n) {
    const double t = n * dt;
    worst = std::max(worst, std::abs(memory_force(load, t, body(t)) - mu_exact(t)));
    commit(load, t);
  }
  EXPECT_LT(worst / scale, 2e-4);
  std::printf("state space: max error %.3e (relative)\n", worst / scale);
}

TEST(RadiationLoad, CheckpointRestoresExactly) {
  const double dt = 0.05;
  hydro::StateSpaceModel m;
  m.a = MatX::Constant(1, 1, -kA);
  m.b = MatX::Zero(1, 6);
  m.b(0, 2) = 1.0;
  m.c = MatX::Zero(6, 1);
  m.c(2, 0) = kC;
  m.states_per_dof = {0, 0, 1, 0, 0, 0};
  for (int kind = 0; kind < 2; ++kind) {
    auto make = [&]() -> std::unique_ptr<sim::Load> {
      if (kind == 0) return std::make_unique<sim::RadiationLoad>("rad", kernels(dt));
      return std::make_unique<sim::RadiationStateSpaceLoad>("ss", std::vector<int>{0, 1, 2, 3, 4, 5}, MatX::Zero(6, 6), m, dt);
    };
    auto a = make(), b = make();
    for (int n = 0; n <= 200; ++n) commit(*a, n * dt);
    std::vector<double> saved;
    a->save_state(saved);
    std::span<const double> in(saved);
    b->restore_state(in);
    EXPECT_TRUE(in.empty());
    for (int n = 201; n <= 260; ++n) {
      const double t = n * dt;
      EXPECT_EQ(memory_force(*a, t, body(t)), memory_force(*b, t, body(t))) << "kind " << kind << " t " << t;
      commit(*a, t);
      commit(*b, t);
    }
  }
}
