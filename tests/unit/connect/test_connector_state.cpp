// Checkpoint of the connectors' internal states (Connector::save_state / restore_state): a keel
// guide, a friction element and a tensioner driven through stick and slip, saved, restored into a
// fresh instance built from the same parameters, then driven further side by side: every load and
// channel value must be bit-identical (coral-sim --restart continues bit-exactly).
#include <gtest/gtest.h>

#include <cmath>
#include <span>
#include <vector>

#include "coral/connect/friction_element.hpp"
#include "coral/connect/keel_guide.hpp"
#include "coral/connect/tensioner.hpp"
#include "coral/core/error.hpp"

namespace coral::connect {
namespace {

/// Riser node B moving vertically (sinusoid) and sideways relative to a fixed guide node A.
void drive(double t, NodeState& a, NodeState& b) {
  a = NodeState{};
  b = NodeState{};
  b.position = Vec3(0.01 * std::sin(0.7 * t), 0.004 * std::cos(0.3 * t), 0.05 * std::sin(1.3 * t));
  b.velocity = Vec3(0.007 * std::cos(0.7 * t), -0.0012 * std::sin(0.3 * t), 0.065 * std::cos(1.3 * t));
}

/// Runs `c1` for n1 steps, saves, restores into `c2`, then runs both for n2 steps comparing bits.
/// Returns the number of regime changes reported by commit() over the whole run.
int round_trip(Connector& c1, Connector& c2, int n1, int n2) {
  const double dt = 0.05;
  int changes = 0;
  NodeState a, b;
  for (int k = 0; k < n1; ++k) {
    drive(k * dt, a, b);
    changes += c1.commit(k * dt, a, b) ? 1 : 0;
  }
  std::vector<double> blob;
  c1.save_state(blob);
  EXPECT_FALSE(blob.empty()) << c1.name() << ": empty state";
  std::span<const double> in(blob);
  c2.restore_state(in);
  EXPECT_TRUE(in.empty()) << c1.name() << ": " << in.size() << " values left after restore";
  const size_t nch = c1.channels().size();
  std::vector<double> v1(nch), v2(nch);
  c1.channel_values(v1.data());
  c2.channel_values(v2.data());
  for (size_t i = 0; i < nch; ++i) EXPECT_EQ(v1[i], v2[i]) << c1.name() << " channel " << i << " after restore";
  for (int k = n1; k < n1 + n2; ++k) {
    drive(k * dt, a, b);
    ConnectorLoad l1, l2;
    c1.evaluate(k * dt, a, b, l1);
    c2.evaluate(k * dt, a, b, l2);
    for (int i = 0; i < 12; ++i) EXPECT_EQ(l1.force[i], l2.force[i]) << c1.name() << " step " << k << " force " << i;
    const bool s1 = c1.commit(k * dt, a, b), s2 = c2.commit(k * dt, a, b);
    EXPECT_EQ(s1, s2) << c1.name() << " regime change at step " << k;
    changes += s1 ? 1 : 0;
    c1.channel_values(v1.data());
    c2.channel_values(v2.data());
    for (size_t i = 0; i < nch; ++i) EXPECT_EQ(v1[i], v2[i]) << c1.name() << " step " << k << " channel " << i;
  }
  return changes;
}

FrictionLaw stick_slip() {
  FrictionLaw f;
  f.mode = FrictionLaw::Mode::kStickSlip;
  f.mu_dynamic = 0.3;
  f.mu_static = 0.5;
  f.stick_stiffness = 1e7;
  return f;
}

TEST(ConnectorState, KeelGuideStickSlipRoundTrip) {
  KeelGuideParams p;
  p.stiffness = 1e8;
  p.preload = 1e4;
  p.friction = stick_slip();
  KeelGuide g1("keel", p, Vec3::UnitZ()), g2("keel", p, Vec3::UnitZ());
  const int changes = round_trip(g1, g2, 37, 120);
  EXPECT_GE(changes, 2) << "the test must pass through stick and slip";
}

TEST(ConnectorState, FrictionElementRoundTrip) {
  FrictionElement f1("fr", Vec3::UnitZ(), 2e4, stick_slip()), f2("fr", Vec3::UnitZ(), 2e4, stick_slip());
  const int changes = round_trip(f1, f2, 23, 120);
  EXPECT_GE(changes, 2);
}

TEST(ConnectorState, TensionerLaggedSignRoundTrip) {
  TensionerParams p;
  p.nominal_tension = 5.2489e6;
  p.accumulator_length = 7.62;
  p.friction = 0.025;
  p.friction_width = 0.0;  // exact sign lagged one step: the sign is state
  p.stroke_down = -0.04;
  p.stroke_up = 0.04;
  p.stopper = TensionerParams::Stopper::kLinear;
  p.stopper_stiffness = 1e9;
  Tensioner t1("ten", p, Vec3::UnitZ()), t2("ten", p, Vec3::UnitZ());
  const NodeState rest;
  t1.set_rest(rest, rest);
  t2.set_rest(rest, rest);
  const int changes = round_trip(t1, t2, 41, 100);
  EXPECT_GE(changes, 2) << "the stroke velocity must reverse";
}

TEST(ConnectorState, TruncatedStateIsReported) {
  KeelGuideParams p;
  p.stiffness = 1e8;
  p.friction = stick_slip();
  KeelGuide g("keel", p, Vec3::UnitZ());
  std::vector<double> blob{1.0, 0.0};
  std::span<const double> in(blob);
  EXPECT_THROW(g.restore_state(in), ConfigError);
}

}  // namespace
}  // namespace coral::connect
