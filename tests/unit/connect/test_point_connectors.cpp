// Fender, friction element, tensioner, keel guide and lifting line: force laws in their local frames
// and tangents (stiffness and damping) against central finite differences in every regime.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "connect_test_util.hpp"
#include "connector_check.hpp"
#include "coral/connect/contact_spring.hpp"
#include "coral/connect/friction_element.hpp"
#include "coral/connect/keel_guide.hpp"
#include "coral/connect/lifting_line.hpp"
#include "coral/connect/tensioner.hpp"

using namespace coral;
using namespace coral::connect;

namespace {

/// Node B placed at local coordinates `local` of the frame (R_A · frame_from_axis(axis)).
NodeState place(const NodeState& a, const Vec3& axis, const Vec3& local, const Vec3& local_velocity, std::mt19937& g) {
  NodeState b = tu::random_node(g, 0.0, 1.0, 1.0);
  const Mat3 S = a.rotation * frame_from_axis(axis);
  b.position = a.position + S * local;
  b.velocity = a.velocity + a.angular_velocity.cross(S * local) + S * local_velocity;
  return b;
}

double g_worst = 0.0;

void expect_tangents(const Connector& c, const NodeState& a, const NodeState& b, const char* what, double t = 0.0,
                     double vscale = 1.0) {
  const auto r = test::check_connector(c, t, a, b, 1.0, vscale);
  EXPECT_GT(r.force_norm, 0.0) << what << ": no force in this state";
  EXPECT_LT(r.stiffness.max_error, 1e-6) << what << ": stiffness " << r.stiffness.str();
  EXPECT_LT(r.damping.max_error, 1e-6) << what << ": damping " << r.damping.str();
  g_worst = std::max({g_worst, r.stiffness.max_error, r.damping.max_error});
}

void zero_rest(Connector& c) {
  NodeState a, b;
  c.set_rest(a, b);
  if (auto* f = dynamic_cast<KeelGuide*>(&c)) f->measure_rest(a, b);
}

}  // namespace

TEST(ContactSpring, NoForceWhileOpenLinearInContact) {
  ContactLaw law;
  law.gap = 0.3;
  law.stiffness = 2e6;
  ContactSpring f("f", law, Vec3::UnitZ());
  zero_rest(f);
  NodeState a, b;
  ConnectorLoad l;
  for (double z : {0.5, 0.0, -0.2999}) {
    b.position = Vec3(0.1, 0.2, z);
    f.evaluate(0.0, a, b, l);
    EXPECT_EQ(l.force.norm(), 0.0) << "gap open at z = " << z;
  }
  b.position = Vec3(0.0, 0.0, -0.4);
  f.evaluate(0.0, a, b, l);
  EXPECT_NEAR(l.force[8], 2e6 * 0.1, 1e-6);
  EXPECT_NEAR(l.force[2], -2e6 * 0.1, 1e-6);
}

TEST(ContactSpring, TabulatedCurveInterpolates) {
  ContactLaw law;
  law.deflection = {0.0, 0.1, 0.3};
  law.force = {0.0, 1e5, 5e5};
  double k;
  EXPECT_NEAR(law.curve(0.05, &k), 5e4, 1e-9);
  EXPECT_NEAR(k, 1e6, 1e-9);
  EXPECT_NEAR(law.curve(0.2, &k), 3e5, 1e-9);
  EXPECT_NEAR(law.curve(0.4, &k), 7e5, 1e-9);  // last slope beyond the table
  EXPECT_NEAR(k, 2e6, 1e-9);
}

TEST(ConnectorTangents, AllPointConnectorsAllRegimes) {
  std::mt19937 g(11);
  for (int trial = 0; trial < 6; ++trial) {
    const NodeState a = tu::random_node(g, 10.0, 1.0, 1.0);
    const Vec3 axis = Vec3(0.2, -0.3, 1.0).normalized();
    {  // fender: tabulated, damping, friction
      ContactLaw law;
      law.gap = 0.2;
      law.deflection = {0.0, 0.1, 0.3};
      law.force = {0.0, 1e5, 5e5};
      law.damping = 1e4;
      law.friction = 0.3;
      law.friction_width = 0.05;
      ContactSpring f("fender", law, axis);
      zero_rest(f);
      expect_tangents(f, a, place(a, axis, Vec3(0.3, -0.2, -0.35), Vec3(0.1, -0.05, -0.2), g), "fender");
    }
    {  // friction element, smooth
      FrictionLaw fl;
      fl.mu_dynamic = 0.3;
      fl.width = 0.05;
      FrictionElement f("fric", axis, 1e5, fl);
      zero_rest(f);
      expect_tangents(f, a, place(a, axis, Vec3(0.3, -0.2, 0.35), Vec3(0.1, -0.05, 0.02), g), "friction smooth");
      fl.mode = FrictionLaw::Mode::kStickSlip;
      fl.mu_static = 0.5;
      fl.stick_stiffness = 1e8;
      fl.stick_damping = 1e5;
      FrictionElement s("stick", axis, 1e5, fl);
      zero_rest(s);
      expect_tangents(s, a, place(a, axis, Vec3(0.3, -0.2, 1e-4), Vec3(0.1, -0.05, 0.02), g), "friction stuck");
    }
    for (int model = 0; model < 2; ++model) {
      for (double z : {0.5, 1.2, -1.3}) {
        TensionerParams p;
        p.model = model == 0 ? TensionerParams::Model::kNonlinear : TensionerParams::Model::kLinear;
        p.nominal_tension = 5.249e6;
        p.accumulator_length = 7.62;
        p.gas_exponent = 1.1;
        p.count = 4;
        p.tree_weight = 1.78e5;
        p.friction = 0.025;
        p.friction_width = 0.05;
        p.stroke_down = -1.0;
        p.stroke_up = 1.0;
        p.stopper_stiffness = 1e9;
        p.stopper = trial % 2 ? TensionerParams::Stopper::kLinear : TensionerParams::Stopper::kCubic;
        p.linear_damping = 5e5;
        Tensioner t("ttr", p, axis);
        SCOPED_TRACE("trial " + std::to_string(trial) + " model " + std::to_string(model) + " z " + std::to_string(z));
        zero_rest(t);
        expect_tangents(t, a, place(a, axis, Vec3(0.01, -0.02, z), Vec3(0.01, 0.02, -0.1), g), "tensioner");
      }
    }
    for (int mode = 0; mode < 3; ++mode) {
      KeelGuideParams p;
      p.gap = mode == 1 ? 0.0 : 0.05;
      p.stiffness = 1e7;
      p.preload = 1.78e5;
      p.friction.mu_dynamic = 0.3;
      p.friction.mu_static = 0.5;
      p.friction.width = 0.05;
      p.friction.mode = mode == 2 ? FrictionLaw::Mode::kStickSlip : FrictionLaw::Mode::kSmooth;
      p.friction.stick_stiffness = 1e8;
      KeelGuide k("keel", p, axis);
      zero_rest(k);
      expect_tangents(k, a, place(a, axis, Vec3(0.08, -0.06, 1e-3), Vec3(0.1, -0.05, 0.03), g), "keel guide");
    }
    {
      LiftingLine l("lift", 1.2e10, {0.0, 100.0}, {30.0, 20.0}, 1e6);
      NodeState b = tu::random_node(g, 0.0, 1.0, 1.0);
      b.position = a.position + Vec3(3.0, -4.0, -30.0);
      expect_tangents(l, a, b, "lifting line", 37.0);
    }
  }
  std::printf("point connectors: worst tangent error %.2e\n", g_worst);
}

TEST(Tensioner, GasLawStopperAndLinearModel) {
  TensionerParams p;
  p.nominal_tension = 5.249e6;
  p.accumulator_length = 7.62;
  p.gas_exponent = 1.1;
  p.count = 2;
  p.tree_weight = 1.78e5;
  p.stroke_down = -3.81;
  p.stroke_up = 3.81;
  p.stopper = TensionerParams::Stopper::kCubic;
  p.stopper_stiffness = 1.46e11;
  Tensioner t("t", p, Vec3::UnitZ());
  for (double z : {-3.0, -1.0, 0.0, 2.0, 3.5}) {
    const auto ax = t.axial(0.0, z, 0.0);
    EXPECT_NEAR(ax.total, 5.249e6 * std::pow(1.0 + z / 7.62, -1.1), 1e-6) << "z = " << z;
  }
  EXPECT_NEAR(-t.axial(0.0, 0.0, 0.0).dz, 757.7e3, 0.1e3);  // n T0 / z0 (THEORY-NOTES §6)
  const auto up = t.axial(0.0, 3.81 + 0.01, 0.0);
  EXPECT_NEAR(up.stopper, -1.46e11 * 1e-6, 1e-3);
  // Riser top load at rest: T0 − W upwards, hull −T0.
  zero_rest(t);
  NodeState a, b;
  ConnectorLoad l;
  t.evaluate(0.0, a, b, l);
  EXPECT_NEAR(l.force[8], 5.249e6 - 1.78e5, 1e-6);
  EXPECT_NEAR(l.force[2], -5.249e6, 1e-6);
  // Linear alternative: default k_L = n T0 / z0, no limits.
  p.model = TensionerParams::Model::kLinear;
  Tensioner lin("l", p, Vec3::UnitZ());
  EXPECT_NEAR(lin.axial(0.0, 5.0, 0.0).total, 5.249e6 - 1.1 * 5.249e6 / 7.62 * 5.0, 1e-6);
}

TEST(LiftingLine, TensionOnlyAndPayOut) {
  LiftingLine l("lift", 1e9, {0.0, 10.0}, {20.0, 10.0});
  EXPECT_NEAR(l.paid_out(5.0), 15.0, 1e-12);
  NodeState a, b;
  b.position = Vec3(0, 0, -16.0);
  ConnectorLoad ld;
  l.evaluate(0.0, a, b, ld);
  EXPECT_EQ(ld.force.norm(), 0.0);  // slack: 16 m < 20 m
  l.evaluate(5.0, a, b, ld);
  EXPECT_NEAR(ld.force[8], 1e9 * 1.0 / 15.0, 1e-3);  // pulls B up towards A
}

TEST(ConnectorCost, EvaluateTimePerCall) {
  TensionerParams p;
  p.nominal_tension = 5.249e6;
  p.accumulator_length = 7.62;
  p.friction = 0.025;
  p.stroke_down = -3.81;
  p.stroke_up = 3.81;
  Tensioner t("t", p, Vec3::UnitZ());
  KeelGuideParams k;
  k.stiffness = 1e8;
  k.gap = 0.05;
  k.preload = 1e5;
  k.friction.mu_dynamic = 0.3;
  k.friction.mu_static = 0.5;
  k.friction.mode = FrictionLaw::Mode::kStickSlip;
  KeelGuide g("k", k, Vec3::UnitZ());
  std::mt19937 rng(3);
  const NodeState a = tu::random_node(rng, 1.0, 0.05, 0.5);
  NodeState b = a;
  b.position += Vec3(0.07, 0.02, 0.3);
  ConnectorLoad l;
  const int n = 200000;
  double sink = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i) {
    b.velocity.z() = 1e-6 * i;
    t.evaluate(0.0, a, b, l);
    sink += l.force[8];
    g.evaluate(0.0, a, b, l);
    sink += l.force[6];
  }
  const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / n;
  std::printf("tensioner + keel guide evaluate (load and 12x12 tangents): %.3f us per pair (checksum %.3e)\n", us, sink);
  EXPECT_LT(us, 50.0);
}
