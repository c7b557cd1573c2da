// Linear consistency of the time-domain body loads (issue 5, "What it must show"): with drag off and
// a small regular wave, the steady-state amplitude and phase of sim::Simulator with the loads of
// app::build_sim_loads equal coral-rao's RAO (freq::ResponseSolver on app::build_frequency_model of
// the same case) within 2 % and 2 deg, for
//  - the WEC-Sim hemisphere (shared/data/wamit/hemisphere, R = 5 m, depth 50 m, rho 1000, g 9.81;
//    WAMIT heading 0 only, so the body is yawed by 30 deg and the waves travel at 30 deg: oblique in
//    the inertial axes), reference point at (40, -25, -2) m (the WAMIT body origin 2 m under water);
//  - the ITI barge (shared/data/wamit/barge, 40 x 40 x 4 m draft, depth 150 m), waves at 30 deg,
//    reference point at (30, 20, 0) m,
// each with a soft surge/sway spring (linear_stiffness) so surge has a resonance, and 8 % of
// critical linear damping in the soft modes (so that the start-up transient dies out within the run).
// Periods: near the surge resonance, mid, near the heave resonance.
// Steady state: least-squares fit of c0 + a cos wt + b sin wt over the last 4 periods of each DOF;
// X_sim = a - i b. Compared DOFs: those with |X_rao| >= 5 % of the largest of their kind.
// Harness and cases: tests/support/rao_comparison.hpp (shared with test_sim_loads_radiation.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include "coral/io/case_model.hpp"
#include "common/sim_loads_build.hpp"
#include "rao_comparison.hpp"

using namespace coral;
using test::barge_linear_case;
using test::compare_with_rao;
using test::hemisphere_linear_case;
using test::run_rao_comparison;
using test::write_case;

TEST(SimLoadsLinear, HemisphereMatchesRao) {
  const auto t0 = std::chrono::steady_clock::now();
  for (double period : {12.5, 7.0, 4.6}) {
    const double dt = std::min(0.1, period / 50.0);
    compare_with_rao(run_rao_comparison(hemisphere_linear_case(), "hemisphere", period, dt, 300.0),
                     "hemisphere T=" + std::to_string(period).substr(0, 4));
  }
  std::printf("hemisphere: %.2f s wall\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}

TEST(SimLoadsLinear, BargeMatchesRao) {
  const auto t0 = std::chrono::steady_clock::now();
  for (double period : {40.0, 10.0, 6.0}) {
    const double dt = std::min(0.1, period / 50.0);
    compare_with_rao(run_rao_comparison(barge_linear_case(), "barge", period, dt, period > 20 ? 900.0 : 400.0),
                     "barge T=" + std::to_string(period).substr(0, 4));
  }
  std::printf("barge: %.2f s wall\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}

// bodies[].external_force (io/case_loads.hpp): parsed with units, built into one ExternalForceLoad
// with its ramp and release; a release before the end of the ramp is rejected with the key's line.
TEST(SimLoadsLinear, ExternalForceKeys) {
  const std::string base = R"(coral: 1
name: push
environment: {water_depth: 100}
bodies:
  - name: box
    mass: 1000
    radii_of_gyration: [1, 1, 1]
    external_force: {force: ["100 kN", 0, 0], moment: [0, 0, 5.0e3], ramp: 10, release_time: RELEASE}
analysis:
  time: {duration: 60, dt: 0.1}
)";
  auto text = [&](const std::string& r) { return std::string(base).replace(base.find("RELEASE"), 7, r); };
  const io::Case c = io::read_case(write_case("push", text("50")));
  ASSERT_TRUE(c.bodies[0].external_force.has_value());
  EXPECT_DOUBLE_EQ(c.bodies[0].external_force->force.x(), 1.0e5);
  app::SimLoads loads = app::build_sim_loads(c, c.time);
  ASSERT_EQ(loads.loads.size(), 1u);
  EXPECT_EQ(loads.loads[0]->name(), "external.box");
  sim::BodyState b;
  sim::SystemState s;
  s.bodies = std::span<const sim::BodyState>(&b, 1);
  VecX f = VecX::Zero(6);
  s.time = 5.0;
  loads.loads[0]->add(s, f, nullptr);
  EXPECT_NEAR(f[0], 0.5e5, 1e-6) << "half-way up the ramp";
  f.setZero();
  s.time = 50.0;
  loads.loads[0]->add(s, f, nullptr);
  EXPECT_EQ(f[0], 0.0) << "released";
  EXPECT_THROW(io::read_case(write_case("push_bad", text("5"))), InputError);
}
