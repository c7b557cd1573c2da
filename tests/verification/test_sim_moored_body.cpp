/// coral-sim verification on a moored body (three chains, FE lines coupled to the body points):
///  1. a steady force ramped on in a damped run settles to the static equilibrium that coral-static
///     computes (lines::MooringSystem, the moored statics of coral-static) within 0.1 %;
///  2. the surge free-decay period agrees with the period from the mooring stiffness of
///     lines::MooringSystem at the equilibrium, the body mass and the (Morison-free) added mass.
#include <gtest/gtest.h>

#include <cmath>

#include "../unit/sim/sim_test_loads.hpp"
#include "coral/core/rotation.hpp"
#include "coral/lines/mooring_system.hpp"
#include "coral/sim/line_coupling.hpp"
#include "coral/sim/simulator.hpp"

namespace coral::sim {
namespace {

constexpr double kMass = 2.7e6;  // heavy compared with the chains (31 t): their inertia adds < 1 %

lines::LineModel chain(const Vec3& anchor, const Vec3& fairlead, double cd) {
  lines::LineModel m;
  m.name = "chain";
  lines::LineType t;
  t.name = "chain";
  t.diameter = 0.1;
  t.mass_per_length = 60.0;
  t.displaced_area = 0.25 * kPi * 0.01;
  t.ea = 5.0e8;
  t.cd = cd;
  t.ca = 1.0;
  m.types = {t};
  m.segments = {{0, 170.0, 12}};
  m.end_a = {lines::LineEnd::Kind::kPinned, anchor, Vec3::UnitZ(), "anchor"};
  m.end_b = {lines::LineEnd::Kind::kPinned, fairlead, Vec3::UnitZ(), "fairlead"};
  m.seabed.enabled = true;
  m.seabed.depth = 50.0;
  m.seabed.stiffness = 2.0e4;
  m.build();
  return m;
}

struct Mooring {
  std::vector<Vec3> anchors, points;
};

Mooring layout() {
  Mooring m;
  for (int i = 0; i < 3; ++i) {
    const double a = kTwoPi * i / 3.0;
    m.anchors.emplace_back(150.0 * std::cos(a), 150.0 * std::sin(a), -50.0);
    m.points.emplace_back(3.0 * std::cos(a), 3.0 * std::sin(a), -8.0);
  }
  return m;
}

MatX hydrostatic() {
  MatX k = MatX::Zero(6, 6);
  k.diagonal() << 0.0, 0.0, 2.84e6, 4.0e7, 4.0e7, 0.0;  // waterplane of a 6 m column, metacentric terms
  return k;
}

RigidBody buoy() {
  RigidBody b = RigidBody::from_radii("buoy", kMass, Vec3(0, 0, -6.0), Vec3(4.0, 4.0, 3.0));
  b.gravity = false;  // weight and buoyancy balance at rest; the springs carry the restoring
  return b;
}

std::unique_ptr<Simulator> moored_sim(double dt, const MatX& damping, double cd) {
  SimulatorOptions o;
  o.dt = dt;
  auto s = std::make_unique<Simulator>(std::vector<RigidBody>{buoy()}, o);
  s->add_load(std::make_unique<test::SpringLoad>(hydrostatic(), damping, VecX::Zero(6)));
  const Mooring m = layout();
  lines::DynamicOptions dopt;
  dopt.dt = dt;
  for (size_t i = 0; i < 3; ++i)
    s->add_coupling(std::make_unique<LineCoupling>(chain(m.anchors[i], m.points[i], cd), Attachment{},
                                                   Attachment{0, m.points[i]}, dopt, lines::StaticOptions{}, 0.0));
  return s;
}

/// Reference: Newton on F + F_h(q) + L_lines(q) = 0 with the mooring statics of coral-static.
lines::BodyPose reference_equilibrium(const Vec6& force, lines::MooringState* state) {
  const Mooring m = layout();
  std::vector<lines::BodyLine> bl;
  for (size_t i = 0; i < 3; ++i) bl.push_back({chain(m.anchors[i], m.points[i], 1.2), 1, m.points[i]});
  lines::MooringSystem ms(std::move(bl));
  lines::BodyPose pose;
  const MatX kh = hydrostatic();
  for (int it = 0; it < 100; ++it) {
    const lines::MooringState st = ms.evaluate(pose, true);
    Vec6 xi;
    xi << pose.position, so3_log(pose.rotation);
    const Vec6 g = force - kh * xi + st.load;
    if (g.norm() < 1e-6 * (1.0 + force.norm())) {
      *state = st;
      return pose;
    }
    const Mat6 k = kh + st.stiffness;
    Vec6 dq = k.fullPivLu().solve(g);
    const double lim = std::min(1.0, 2.0 / std::max(dq.head<3>().norm(), 1e-12));  // at most 2 m per iteration
    pose = pose.moved(lim * dq);
  }
  ADD_FAILURE() << "reference equilibrium did not converge";
  return pose;
}

TEST(SimMooredBody, RampedForceSettlesToStaticEquilibrium) {
  Vec6 f = Vec6::Zero();
  f << 3.0e4, 1.0e4, 0.0, 0.0, 0.0, 0.0;
  lines::MooringState st;
  const lines::BodyPose ref = reference_equilibrium(f, &st);
  MatX c = MatX::Zero(6, 6);
  c.diagonal() << 1.5e5, 1.5e5, 2.0e6, 4.0e7, 4.0e7, 4.0e6;  // about critical in surge and sway
  auto s = moored_sim(0.2, c, 1.2);
  s->solve_static();
  s->add_load(std::make_unique<test::RampedForce>(0, f, 30.0));
  s->run(600.0);
  const Vec3 x = s->body(0).position, xr = ref.position;
  const double offset = xr.head<2>().norm();
  const double err = (x - xr).norm() / offset;
  std::printf("static reference offset (%.4f, %.4f, %.4f) m, simulated (%.4f, %.4f, %.4f) m, relative error %.2e\n",
              xr.x(), xr.y(), xr.z(), x.x(), x.y(), x.z(), err);
  EXPECT_GT(offset, 1.0) << "the force must move the body noticeably";
  EXPECT_LT(err, 1e-3) << "settled position vs coral-static equilibrium (0.1 %)";
}

TEST(SimMooredBody, SurgeDecayPeriodMatchesMooringStiffness) {
  lines::MooringState st;
  reference_equilibrium(Vec6::Zero(), &st);
  const MatX kh = hydrostatic();
  Mat6 k = kh + st.stiffness;
  Mat6 mass = buoy().mass_matrix();
  // linearised natural periods from K and M (the line mass is not in M: it adds a little inertia)
  // symmetric part of K (the follower-moment asymmetry of the mooring stiffness is small)
  const Mat6 ks = 0.5 * (k + k.transpose());
  Eigen::GeneralizedSelfAdjointEigenSolver<Mat6> ges(ks, mass);
  double t_expected = 0.0;
  for (int i = 0; i < 6; ++i) {
    const double lam = ges.eigenvalues()[i];
    const Vec6 v = ges.eigenvectors().col(i);
    if (lam > 0 && std::abs(v[0]) > 0.9 * v.head<3>().cwiseAbs().maxCoeff()) t_expected = std::max(t_expected, kTwoPi / std::sqrt(lam));
  }
  ASSERT_GT(t_expected, 0.0);
  auto s = moored_sim(0.5, MatX::Zero(6, 6), 0.0);  // no line drag: a nearly undamped decay
  // static offset of about 2 m under a held surge force, released after t0
  Vec6 push = Vec6::Zero();
  push[0] = 2.0 * k(0, 0);
  s->add_load(std::make_unique<test::HeldForce>(0, push, 0.1));
  s->solve_static();
  const double x_static = s->body(0).position.x();
  std::vector<double> up;  // down-crossings of the mid position
  double last = x_static;
  const double mid = 0.5 * x_static;
  s->run(6.0 * t_expected, [&](const Simulator& sim) {
    const double x = sim.body(0).position.x();
    if (last > mid && x <= mid) up.push_back(sim.time() - sim.dt() * (mid - x) / (last - x));
    last = x;
  });
  ASSERT_GE(up.size(), 3u) << "too few oscillations";
  const double t_sim = (up.back() - up.front()) / static_cast<double>(up.size() - 1);
  std::printf("surge period: from mooring stiffness %.3f s, simulated %.3f s (%.2f %%)\n", t_expected, t_sim,
              100.0 * (t_sim / t_expected - 1.0));
  EXPECT_NEAR(t_sim / t_expected, 1.0, 0.03) << "decay period vs the period from the mooring stiffness";
}

}  // namespace
}  // namespace coral::sim
