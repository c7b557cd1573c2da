/// Simulator on linear systems, a body + FE line, and checkpoint restart.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "coral/lines/line_model.hpp"
#include "coral/sim/line_coupling.hpp"
#include "coral/sim/simulator.hpp"
#include "sim_test_loads.hpp"

namespace coral::sim {
namespace {

RigidBody block(const std::string& name, double mass) {
  RigidBody b = RigidBody::from_radii(name, mass, Vec3::Zero(), Vec3(2.0, 2.0, 2.0));
  b.gravity = false;
  return b;
}

/// Two bodies joined by springs in surge/sway/heave plus springs to the ground: 6 translational
/// modes; initial displacement, no damping. Energy = kinetic + ½ ξᵀ K ξ.
double linear_energy_error(double steps_per_period, double periods, double* shortest_period = nullptr) {
  const double m1 = 1.0e3, m2 = 2.5e3;
  MatX k = MatX::Zero(12, 12);
  for (int d = 0; d < 3; ++d) {
    const double kc = 4.0e4 * (1 + d), kg = 1.0e4 * (1 + 0.5 * d);
    k(d, d) += kc + kg;
    k(6 + d, 6 + d) += kc + 2 * kg;
    k(d, 6 + d) -= kc;
    k(6 + d, d) -= kc;
    k(3 + d, 3 + d) = k(9 + d, 9 + d) = 1.0e5;  // rotations (stay at rest)
  }
  MatX mm = MatX::Zero(12, 12);
  for (int d = 0; d < 3; ++d) mm(d, d) = m1, mm(6 + d, 6 + d) = m2;
  for (int d = 3; d < 6; ++d) mm(d, d) = 4.0 * m1, mm(6 + d, 6 + d) = 4.0 * m2;
  Eigen::GeneralizedSelfAdjointEigenSolver<MatX> es(k, mm);
  const double wmax = std::sqrt(es.eigenvalues().maxCoeff());
  const double t_short = kTwoPi / wmax;
  if (shortest_period) *shortest_period = t_short;
  SimulatorOptions o;
  o.dt = t_short / steps_per_period;
  o.tolerance = 1e-13;
  Simulator s({block("a", m1), block("b", m2)}, o);
  s.add_load(std::make_unique<test::SpringLoad>(k, MatX::Zero(12, 12), VecX::Zero(12)));
  BodyState a, b;
  a.position = Vec3(0.3, -0.2, 0.1);
  b.position = Vec3(-0.1, 0.25, 0.2);
  s.set_body_state(0, a);
  s.set_body_state(1, b);
  auto energy = [&]() {
    VecX xi(12);
    xi << s.body(0).displacement, s.body(1).displacement;
    return s.kinetic_energy(0) + s.kinetic_energy(1) + 0.5 * xi.dot(k * xi);
  };
  s.initialise();
  const double e0 = energy();
  double worst = 0.0;
  s.run(periods * t_short, [&](const Simulator&) { worst = std::max(worst, std::abs(energy() - e0) / e0); });
  return worst;
}

TEST(SimLinear, UndampedMultiDofEnergy) {
  double tp = 0.0;
  const double e40 = linear_energy_error(40, 100, &tp), e80 = linear_energy_error(80, 100);
  std::printf("energy error over 100 shortest periods (%.3f s): 40 steps %.3e, 80 steps %.3e\n", tp, e40, e80);
  EXPECT_LT(e40, 1e-4) << "relative energy error at 40 steps per period";
  EXPECT_LT(e80, 1e-4);
}

TEST(SimLinear, SingleDofOrderTwo) {
  // x'' + w² x = 0, x(0) = 1: error at t = 10 periods for dt and dt/2
  const double m = 10.0, kk = 1000.0, w = std::sqrt(kk / m), tp = kTwoPi / w;
  auto err = [&](double n) {
    SimulatorOptions o;
    o.dt = tp / n;
    o.tolerance = 1e-14;
    Simulator s({block("a", m)}, o);
    MatX k = MatX::Zero(6, 6);
    k(0, 0) = kk;
    for (int d = 1; d < 6; ++d) k(d, d) = 1.0;
    s.add_load(std::make_unique<test::SpringLoad>(k, MatX::Zero(6, 6), VecX::Zero(6)));
    BodyState b;
    b.position.x() = 1.0;
    s.set_body_state(0, b);
    s.run(10.25 * tp);  // a quarter period past a maximum: the error is first order in the phase error
    return std::abs(s.body(0).position.x() - std::cos(w * s.time()));
  };
  const double e1 = err(40), e2 = err(80), e3 = err(160);
  const double p1 = std::log2(e1 / e2), p2 = std::log2(e2 / e3);
  std::printf("single DOF errors %.3e %.3e %.3e, orders %.3f %.3f\n", e1, e2, e3, p1, p2);
  EXPECT_NEAR(p2, 2.0, 0.1);
}

/// A chain from an anchor to a body point; the body (no gravity, soft springs) is pulled by a ramped
/// surge force after the static equilibrium.
lines::LineModel chain(const Vec3& anchor, const Vec3& fairlead, int elements) {
  lines::LineModel m;
  m.name = "chain";
  lines::LineType t;
  t.name = "chain";
  t.diameter = 0.1;
  t.mass_per_length = 80.0;
  t.displaced_area = 0.25 * kPi * 0.01;
  t.ea = 5.0e8;
  t.cd = 1.2;
  t.ca = 1.0;
  m.types = {t};
  m.segments = {{0, 150.0, elements}};
  m.end_a = {lines::LineEnd::Kind::kPinned, anchor, Vec3::UnitZ(), "anchor"};
  m.end_b = {lines::LineEnd::Kind::kPinned, fairlead, Vec3::UnitZ(), "fairlead"};
  m.build();
  return m;
}

std::unique_ptr<Simulator> moored(double dt) {
  SimulatorOptions o;
  o.dt = dt;
  o.tolerance = 1e-12;
  RigidBody b = RigidBody::from_radii("buoy", 2.0e5, Vec3(0, 0, -2.0), Vec3(4.0, 4.0, 3.0));
  b.gravity = false;
  auto s = std::make_unique<Simulator>(std::vector<RigidBody>{b}, o);
  MatX k = MatX::Zero(6, 6);
  k.diagonal() << 2.0e3, 2.0e3, 3.0e5, 5.0e6, 5.0e6, 1.0e6;
  s->add_load(std::make_unique<test::SpringLoad>(k, MatX::Zero(6, 6), VecX::Zero(6)));
  const Vec3 point(-3.0, 0.0, -8.0);
  lines::DynamicOptions dopt;
  dopt.dt = dt;
  dopt.tolerance = 1e-11;
  s->add_coupling(std::make_unique<LineCoupling>(chain(Vec3(-110.0, 0.0, -100.0), point, 16), Attachment{},
                                                 Attachment{0, point}, dopt, lines::StaticOptions{}, 0.0,
                                                 std::vector<double>{0.5}));
  s->solve_static();
  Vec6 f = Vec6::Zero();
  f[0] = 4.0e4;
  f[4] = 1.0e5;
  s->add_load(std::make_unique<test::RampedForce>(0, f, 4.0));
  return s;
}

TEST(SimCoupled, BodyLineStaticAndOrderTwo) {
  auto s0 = moored(0.1);
  const double x_static = s0->body(0).position.x();
  EXPECT_LT(x_static, -0.01) << "the chain pulls the body towards the anchor";
  const double t_end = 12.0;
  auto surge = [&](double dt) {
    auto s = moored(dt);
    s->run(t_end);
    return Vec3(s->body(0).position.x(), s->body(0).position.z(), s->body(0).displacement[4]);
  };
  const Vec3 ref = surge(0.0125), a = surge(0.1), b = surge(0.05), c = surge(0.025);
  const double ea = (a - ref).norm(), eb = (b - ref).norm(), ec = (c - ref).norm();
  // Richardson: with a reference at dt/8 the last ratio is biased; use the first two
  const double p1 = std::log2(ea / eb), p2 = std::log2(eb / ec);
  std::printf("body + line: errors %.3e %.3e %.3e, observed orders %.3f %.3f\n", ea, eb, ec, p1, p2);
  EXPECT_NEAR(p1, 2.0, 0.3);
}

TEST(SimCheckpoint, RestartIsBitExactWithoutLines) {
  auto make = [] {
    SimulatorOptions o;
    o.dt = 0.05;
    RigidBody b = RigidBody::from_radii("b", 1.0e4, Vec3(0.5, 0.0, -1.0), Vec3(2.0, 3.0, 1.5));
    auto s = std::make_unique<Simulator>(std::vector<RigidBody>{b, block("c", 5e3)}, o);
    MatX k = MatX::Identity(12, 12) * 1e5;
    k(2, 2) = 1e4 * 9.80665 / 1.0;  // hydrostatic-like heave
    VecX f0 = VecX::Zero(12);
    f0(2) = 1e4 * 9.80665;
    s->add_load(std::make_unique<test::SpringLoad>(k, MatX::Identity(12, 12) * 1e3, f0));
    Vec6 f = Vec6::Zero();
    f << 1e4, 2e3, 0, 0, 3e4, 1e3;
    s->add_load(std::make_unique<test::RampedForce>(0, f, 2.0));
    return s;
  };
  const auto path = std::filesystem::temp_directory_path() / "coral_sim_test_checkpoint.bin";
  auto a = make();
  a->run(5.0);
  a->save_checkpoint(path);
  a->run(10.0);
  auto b = make();
  b->load_checkpoint(path);
  EXPECT_NEAR(b->time(), 5.0, 1e-12);
  b->run(10.0);
  std::filesystem::remove(path);
  ASSERT_EQ(a->steps(), b->steps());
  std::vector<double> va(a->channels().size()), vb(va.size());
  a->channel_values(va.data());
  b->channel_values(vb.data());
  for (size_t i = 0; i < va.size(); ++i) EXPECT_EQ(va[i], vb[i]) << a->channels()[i].name;
}

}  // namespace
}  // namespace coral::sim
