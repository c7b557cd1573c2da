// Dynamic checks with the test-side Newmark integrator (point_mass_newmark.hpp; the simulator is
// not used): energy of a mass bouncing on a linear fender, the 4F/k amplitude decrement of a
// Coulomb oscillator (smooth and stick–slip friction) and the stuck-system period of a hull with a
// riser held by a keel guide (stick–slip) against the decaying slip-only case.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "coral/connect/contact_spring.hpp"
#include "coral/connect/friction_element.hpp"
#include "coral/connect/keel_guide.hpp"
#include "point_mass_newmark.hpp"

using namespace coral;
using namespace coral::connect;

TEST(FenderDynamics, BounceConservesEnergyPerImpact) {
  const double m = 1e3, g = 9.81, k = 1e6, gap = 1.0;
  ContactLaw law;
  law.gap = gap;
  law.stiffness = k;
  ContactSpring fender("fender", law, Vec3::UnitZ());
  NodeState r0;
  fender.set_rest(r0, r0);
  tu::PointMassSystem s;
  s.mass = {m};
  s.links = {{&fender, -1, 0}};
  s.spring = {Vec3::Zero()};
  s.external = {Vec3(0, 0, -m * g)};
  s.init(Vec3::Zero(), Vec3::Zero());
  auto energy = [&] {
    const double z = s.x[2];
    const double d = std::max(0.0, -z - gap);
    return 0.5 * m * s.v.squaredNorm() + m * g * z + 0.5 * k * d * d;
  };
  const double dt = 1e-3;  // contact lasts π sqrt(m/k) ≈ 0.099 s ≈ 100 steps
  double prev = energy(), worst = 0.0;
  int impacts = 0;
  bool in_contact = false;
  double ch[4];
  for (int i = 0; i < 4000; ++i) {
    s.step(dt);
    fender.channel_values(ch);
    const bool c = ch[1] > 0.0;
    if (ch[0] <= 0.0) {
      EXPECT_EQ(ch[1], 0.0) << "force while the gap is open at t = " << s.t;
    }
    if (in_contact && !c) {  // impact finished: compare energies
      const double e = energy();
      worst = std::max(worst, std::abs(e - prev) / (m * g * gap));
      prev = e;
      ++impacts;
    }
    in_contact = c;
  }
  // Energy scale: the kinetic energy at impact, m g gap.
  std::printf("fender bounce: %d impacts, worst energy change per impact %.3e of m g gap\n", impacts, worst);
  EXPECT_GE(impacts, 3);
  EXPECT_LT(worst, 5e-3) << "energy change per impact (fraction of m g gap)";
}

namespace {

/// Decrement per cycle of a mass on a spring with Coulomb friction F (analytic 4F/k).
double coulomb_decrement(FrictionLaw law, double* expected) {
  const double m = 1e3, k = 1e5, N = 1e4;
  law.mu_dynamic = 0.1;  // F = 1e3 N
  FrictionElement f("f", Vec3::UnitX(), N, law);
  NodeState r0;
  f.set_rest(r0, r0);
  tu::PointMassSystem s;
  s.mass = {m};
  s.links = {{&f, -1, 0}};
  s.spring = {Vec3(k, k, k)};
  s.init(Vec3(0.5, 0, 0), Vec3::Zero());
  const double T = 2.0 * kPi * std::sqrt(m / k), dt = T / 2000.0;
  std::vector<double> x{s.x[0]};
  for (int i = 0; i < 6 * 2000; ++i) {
    s.step(dt);
    x.push_back(s.x[0]);
  }
  // Positive maxima at least half a period apart (stick phases ring at the stick-spring frequency).
  std::vector<double> peaks{0.5};
  size_t last = 0;
  for (size_t i = 1; i + 1 < x.size(); ++i)
    if (x[i] > x[i - 1] && x[i] >= x[i + 1] && x[i] > 0.0 && i - last > 1000) {
      peaks.push_back(tu::peak_value(x, i));
      last = i;
    }
  *expected = 4.0 * 0.1 * N / k;
  double worst = 0.0;
  for (size_t i = 1; i < peaks.size(); ++i) {
    const double d = peaks[i - 1] - peaks[i];
    worst = std::max(worst, std::abs(d - *expected) / *expected);
    std::printf("  peak %zu: %.5f m, decrement %.5f m\n", i, peaks[i], d);
  }
  EXPECT_GE(peaks.size(), 6u);
  return worst;
}

}  // namespace

TEST(FrictionDynamics, CoulombDecrementFourFOverK) {
  double expected;
  FrictionLaw smooth;
  smooth.width = 1e-4;  // velocity amplitude 5 m/s
  const double e1 = coulomb_decrement(smooth, &expected);
  FrictionLaw stick;
  stick.mode = FrictionLaw::Mode::kStickSlip;
  stick.mu_static = 0.1;
  stick.stick_stiffness = 1e9;
  stick.stick_damping = 2e5;
  const double e2 = coulomb_decrement(stick, &expected);
  std::printf("Coulomb 1-DOF: 4F/k = %.4f m; worst relative error of the decrement per cycle: smooth %.2e, "
              "stick-slip %.2e\n", expected, e1, e2);
  EXPECT_LT(e1, 0.01) << "smooth friction: decrement vs 4F/k = " << expected;
  EXPECT_LT(e2, 0.01) << "stick-slip friction: decrement vs 4F/k = " << expected;
}

namespace {

struct GuideRun {
  double period = 0.0, first_amp = 0.0, last_amp = 0.0, before_last_amp = 0.0;
  bool stuck_at_end = false;
};

/// Hull (mass 0) on a heave spring; riser node (mass 1) on its axial spring; keel guide between them.
GuideRun guided_hull(FrictionLaw::Mode mode) {
  const double M = 1e6, Kh = 1e6, mr = 1e4, kr = 5e5;
  KeelGuideParams p;
  p.gap = 0.0;
  p.stiffness = 1e7;
  p.preload = 1e5;
  p.friction.mode = mode;
  p.friction.mu_dynamic = 0.3;
  p.friction.mu_static = 0.5;
  p.friction.width = 0.02;  // slip only: ε = 2 % of the initial hull velocity amplitude
  // Stick spring: sqrt(k_s / m_r) dt = 0.5 (the trapezoidal rule does not damp a stiffer stick mode,
  // whose ringing would flip the relative velocity every step); its compliance changes the stuck
  // period by about k_r / (2 k_s) of the riser share, 0.1 %.
  p.friction.stick_stiffness = 1e8;
  p.friction.stick_damping = 2.0 * 0.3 * std::sqrt(1e8 * mr);
  KeelGuide guide("keel", p, Vec3::UnitZ());
  NodeState r0;
  guide.measure_rest(r0, r0);
  tu::PointMassSystem s;
  s.mass = {M, mr};
  s.spring = {Vec3(Kh, Kh, Kh), Vec3(kr, kr, kr)};
  s.links = {{&guide, 0, 1}};
  VecX x0 = VecX::Zero(6);
  x0[2] = 1.0;
  s.init(x0, VecX::Zero(6));
  const double dt = 0.005;
  std::vector<double> z, t;
  for (int i = 0; i < 24000; ++i) {
    s.step(dt);
    z.push_back(s.x[2]);
    t.push_back(s.t);
  }
  GuideRun r;
  r.stuck_at_end = guide.friction_state().stuck;
  // Upward zero crossings over the last 30 s give the period.
  std::vector<double> up;
  for (size_t i = 1; i < z.size(); ++i)
    if (z[i - 1] < 0.0 && z[i] >= 0.0 && t[i] > t.back() - 30.0)
      up.push_back(t[i - 1] + (t[i] - t[i - 1]) * (-z[i - 1]) / (z[i] - z[i - 1]));
  if (up.size() >= 2) r.period = (up.back() - up.front()) / static_cast<double>(up.size() - 1);
  double a0 = 0.0, a1 = 0.0;
  for (size_t i = 0; i < z.size(); ++i) {
    if (t[i] < 20.0) a0 = std::max(a0, std::abs(z[i]));
    if (t[i] > t.back() - 20.0) a1 = std::max(a1, std::abs(z[i]));
    if (t[i] > t.back() - 40.0 && t[i] <= t.back() - 20.0) r.before_last_amp = std::max(r.before_last_amp, std::abs(z[i]));
  }
  r.first_amp = a0;
  r.last_amp = a1;
  return r;
}

}  // namespace

TEST(KeelGuideDynamics, StuckRiserOscillatesAtStuckSystemPeriod) {
  const GuideRun ss = guided_hull(FrictionLaw::Mode::kStickSlip);
  const double expected = 2.0 * kPi * std::sqrt((1e6 + 1e4) / (1e6 + 5e5));
  std::printf("keel guide stick-slip: stuck %d, period %.4f s (analytic stuck system %.4f s), amplitude %.3f -> "
              "%.4f -> %.4f m\n", ss.stuck_at_end, ss.period, expected, ss.first_amp, ss.before_last_amp, ss.last_amp);
  EXPECT_TRUE(ss.stuck_at_end);
  EXPECT_NEAR(ss.period, expected, 0.01 * expected);
  EXPECT_NEAR(ss.last_amp, ss.before_last_amp, 0.01 * ss.before_last_amp) << "stuck: no friction damping left";
  const GuideRun so = guided_hull(FrictionLaw::Mode::kSmooth);
  std::printf("keel guide slip only: amplitude %.3f -> %.4f -> %.4f m\n", so.first_amp, so.before_last_amp,
              so.last_amp);
  EXPECT_LT(so.last_amp, 0.8 * so.before_last_amp) << "slip only: the motion keeps decaying";
}
