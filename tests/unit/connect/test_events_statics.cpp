// Event conditions (time, tension above/below, max/min within a window resolved from a history) and
// the static heave test of a hull with a riser on a tensioner (THEORY-NOTES §6, dissertation figs.
// 4.4–4.5): hull heave stiffness, riser axial stiffness and tensioner in series, solved with Newton
// on the connector tangent and compared with the analytic combination; stroke limits bind.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coral/connect/line_events.hpp"
#include "coral/connect/tensioner.hpp"
#include "point_mass_newmark.hpp"

using namespace coral;
using namespace coral::connect;

TEST(EventTrigger, TimeTensionAndWindowConditions) {
  io::EventSpec s;
  s.line = "tendon2";
  s.when = io::EventSpec::When::kTime;
  s.time = 2.0;
  EventTrigger t(s);
  EXPECT_FALSE(t.update(1.95, 1e6));
  EXPECT_TRUE(t.update(2.0, 1.1e6));
  EXPECT_FALSE(t.update(2.05, 1e6));  // fires once
  EXPECT_DOUBLE_EQ(t.fire_tension(), 1.1e6);

  s.when = io::EventSpec::When::kTensionAbove;
  s.tension = 5e6;
  EventTrigger a(s);
  EXPECT_FALSE(a.update(0.0, 4.9e6));
  EXPECT_TRUE(a.update(0.1, 5.1e6));
  s.when = io::EventSpec::When::kTensionBelow;
  s.tension = 0.0;
  EventTrigger b(s);
  EXPECT_FALSE(b.update(0.0, 10.0));
  EXPECT_TRUE(b.update(0.1, -1.0));

  s.when = io::EventSpec::When::kMaxBetween;
  s.t0 = 1.0;
  s.t1 = 3.0;
  EventTrigger w(s);
  EXPECT_TRUE(w.needs_history());
  EXPECT_FALSE(w.update(2.0, 1e9));  // unresolved: never fires
  std::vector<double> tt, T;
  for (int i = 0; i <= 400; ++i) {
    tt.push_back(0.01 * i);
    T.push_back(std::sin(2.0 * tt.back()) + (tt.back() > 3.0 ? 5.0 : 0.0));  // max inside the window at π/4
  }
  w.resolve(tt, T);
  EXPECT_NEAR(w.trigger_time(), 1.0, 1e-12);  // sin(2t) on [1, 3] peaks at the window start (t = π/4 is before)
  s.t0 = 3.5;
  s.t1 = 4.0;
  EventTrigger m(s);
  m.resolve(tt, T);
  EXPECT_NEAR(m.trigger_time(), 1.25 * kPi, 0.006);  // sin(2t) peaks at 2t = 5π/2 inside [3.5, 4]
  EXPECT_FALSE(m.update(3.9, 0.0));
  EXPECT_TRUE(m.update(3.93, 0.0));
  s.t0 = 1.0;
  s.t1 = 3.0;
  s.when = io::EventSpec::When::kMinBetween;
  EventTrigger n(s);
  n.resolve(tt, T);
  EXPECT_NEAR(n.trigger_time(), 0.75 * kPi, 0.006);
}

namespace {

struct HeaveCase {
  double Kh = 1.0e7;  // hull heave (ρ g A_wp of a 35 m hard tank, plus mooring) [N/m]
  double kr = 6.0e6;  // riser axial EA/L [N/m]
  TensionerParams p;
  HeaveCase(bool nonlinear) {
    p.model = nonlinear ? TensionerParams::Model::kNonlinear : TensionerParams::Model::kLinear;
    p.nominal_tension = 5.249e6;
    p.accumulator_length = 7.62;
    p.gas_exponent = 1.1;
    p.tree_weight = 1.78e5;
    if (nonlinear) {
      p.stroke_up = 3.81;
      p.stroke_down = -3.0;  // the gas stiffens on the down-stroke: a -3.81 m stop is not reached at 10,000 kips
      p.stopper = TensionerParams::Stopper::kLinear;
      p.stopper_stiffness = 1.46e11;
    }
    p.lateral_stiffness = 0.0;
  }
  /// Analytic combination: hull heave z_h and riser top z_t with the riser equation
  /// T'(z_t − z_h) − W = (T0 − W) + k_r z_t solved by bisection; returns the applied force.
  double force(const Tensioner& t, double zh, double* stroke) const {
    // Bisection on the stroke (monotonic: T' decreases and k_r z_t increases with it).
    double lo = -0.9 * p.accumulator_length, hi = 10.0;
    auto f = [&](double st) {
      return t.axial(0.0, st, 0.0).total - p.tree_weight - (p.nominal_tension - p.tree_weight) - kr * (zh + st);
    };
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (f(mid) > 0.0 ? lo : hi) = mid;
    }
    const double zt = zh + 0.5 * (lo + hi);
    *stroke = zt - zh;
    return Kh * zh + t.axial(0.0, zt - zh, 0.0).total - p.nominal_tension;
  }
};

}  // namespace

TEST(TensionerStatics, HeaveTestMatchesSeriesCombinationAndLimitsBind) {
  for (int nl = 0; nl < 2; ++nl) {
    HeaveCase hc(nl == 1);
    Tensioner ten("ttr", hc.p, Vec3::UnitZ());
    NodeState r0;
    ten.set_rest(r0, r0);
    double worst = 0.0, stroke_min = 0.0, stroke_max = 0.0;
    // ±10,000 kips as in the dissertation, by continuation from F = 0 towards each side.
    std::vector<double> loads;
    for (int i = 0; i <= 20; ++i) loads.push_back(4.4482e7 * i / 20.0);
    for (int i = 1; i <= 20; ++i) loads.push_back(-4.4482e7 * i / 20.0);
    VecX x = VecX::Zero(6);
    for (double F : loads) {
      if (F < 0.0 && F > -4.4482e7 / 19.0) x.setZero();
      // Static Newton on (z_h, z_t): hull spring Kh with the weight/buoyancy balance T0 at rest; riser
      // spring kr with its rest tension T0 − W (applied as constant forces).
      tu::PointMassSystem s;
      s.mass = {1.0, 1.0};
      s.spring = {Vec3(hc.Kh, hc.Kh, hc.Kh), Vec3(hc.kr, hc.kr, hc.kr)};
      s.external = {Vec3(0, 0, F + hc.p.nominal_tension), Vec3(0, 0, -(hc.p.nominal_tension - hc.p.tree_weight))};
      s.links = {{&ten, 0, 1}};
      VecX f, dx;
      MatX K, C;
      for (int it = 0; it < 100; ++it) {
        s.forces(x, VecX::Zero(6), 0.0, f, K, C);
        dx = K.partialPivLu().solve(f);
        x += dx;
        if (dx.norm() < 1e-12) break;
      }
      double stroke;
      const double Fa = hc.force(ten, x[2], &stroke);
      worst = std::max(worst, std::abs(Fa - F) / 4.4482e7);
      EXPECT_NEAR(x[5] - x[2], stroke, 1e-6) << "stroke at F = " << F;
      stroke_min = std::min(stroke_min, stroke);
      stroke_max = std::max(stroke_max, stroke);
    }
    std::printf("static heave (%s tensioner): worst |F - F_analytic| %.2e of 10,000 kips; stroke range [%.3f, %.3f] m\n",
                nl ? "nonlinear" : "linear", worst, stroke_min, stroke_max);
    EXPECT_LT(worst, 1e-9);
    if (nl) {  // the stoppers bind: the stroke stays within 1 cm of the limits
      EXPECT_GT(stroke_min, -3.0 - 0.01);
      EXPECT_LT(stroke_max, 3.81 + 0.01);
      EXPECT_LT(stroke_min, -2.99);
      EXPECT_GT(stroke_max, 3.80);
    }
  }
}
