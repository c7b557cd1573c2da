// Cost of one evaluation (add() without and with the tangent) of every body load that
// app::build_sim_loads makes for (a) the seed spar template (member-built hull: hydrostatics, extra
// matrices, Morison members in a 100-yr JONSWAP sea with current, API wind) on a record-length
// grid of 600 s (220 wave components), and (b) the ITI barge with convolution radiation, first-order
// excitation (FFT record) at dt = 0.05 s. Prints microseconds per call (doc/drafts/sim-loads.md,
// Performance); checks only that every force is finite.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "coral/core/rotation.hpp"
#include "coral/io/case_model.hpp"
#include "common/sim_loads_build.hpp"

using namespace coral;

namespace {

void time_loads(app::SimLoads& loads, const std::string& what) {
  sim::BodyState b;
  b.position = Vec3(1.0, 0.5, -0.2);
  b.rotation = rotation_from_euler(Vec3(0.01, 0.02, 0.005));
  b.velocity = Vec3(0.3, 0.1, 0.05);
  b.angular_velocity = Vec3(0.001, 0.002, 0.0);
  sim::BodyState init;
  sim::SystemState s;
  s.bodies = std::span<const sim::BodyState>(&init, 1);
  for (auto& l : loads.loads) l->commit(s);  // t = 0
  s.bodies = std::span<const sim::BodyState>(&b, 1);
  VecX f = VecX::Zero(6);
  sim::LoadJacobian jac;
  jac.resize(6);
  for (auto& l : loads.loads) {
    const int calls = 300;
    const double dt = 0.05;
    auto t0 = std::chrono::steady_clock::now();
    s.time = dt;  // the trial at t_c + dt (committed at t = 0): the normal step of the integrator
    for (int k = 0; k < calls; ++k) l->add(s, f, nullptr);
    const double plain = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / calls;
    t0 = std::chrono::steady_clock::now();
    const int jcalls = 20;
    for (int k = 0; k < jcalls; ++k) l->add(s, f, &jac);
    const double with = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / jcalls;
    t0 = std::chrono::steady_clock::now();
    const int commits = 200;
    for (int k = 1; k <= commits; ++k) {
      s.time = k * dt;
      l->commit(s);
    }
    const double com = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / commits;
    s.time = dt;
    std::printf("%-6s %-30s add %9.2f us   add+tangent %9.2f us   commit %9.2f us\n", what.c_str(), l->name().c_str(),
                plain, with, com);
  }
  EXPECT_TRUE(f.allFinite());
}

}  // namespace

TEST(SimLoadsPerformance, SeedSparAndBarge) {
  {
    const io::Case c = io::read_case(std::filesystem::path(CORAL_SOURCE_DIR) / "templates/seed_spar.yaml",
                                     {"analysis.time.duration=600", "analysis.time.dt=0.05", "analysis.time.sea_state=100yr",
                                      "analysis.time.ramp=0"});
    const auto t0 = std::chrono::steady_clock::now();
    app::SimLoads loads = app::build_sim_loads(c, c.time);
    std::printf("seed spar: %zu loads built in %.2f s, %zu wave components\n", loads.loads.size(),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), loads.waves.size());
    for (const auto& n : loads.notes) std::printf("  note: %s\n", n.c_str());
    time_loads(loads, "spar");
  }
  {
    const auto dir = std::filesystem::temp_directory_path() / "coral_sim_loads_verification";
    std::filesystem::create_directories(dir);
    const auto path = dir / "barge_perf.yaml";
    std::ofstream(path) << R"(coral: 1
name: barge-perf
environment:
  water_depth: 150
  water_density: 1025
  sea_states:
    - name: storm
      waves: {spectrum: jonswap, hs: 4.0, tp: 9.0, gamma: 3.3, heading_deg: 30}
bodies:
  - name: barge
    mass: 6.56e6
    centre_of_gravity: [0, 0, -1.0]
    radii_of_gyration: [17, 17, 23]
    hydrodynamics:
      wamit: {path: )" + std::string(CORAL_SHARED_DATA) +
                                R"(/wamit/barge/barge, ulen: 1, hst_includes_weight: false}
analysis:
  time: {duration: 1200, dt: 0.05, ramp: 0, seed: 1}
)";
    const io::Case c = io::read_case(path);
    const auto t0 = std::chrono::steady_clock::now();
    app::SimLoads loads = app::build_sim_loads(c, c.time);
    std::printf("barge: %zu loads built in %.2f s, %zu wave components\n", loads.loads.size(),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), loads.waves.size());
    for (const auto& n : loads.notes) std::printf("  note: %s\n", n.c_str());
    time_loads(loads, "barge");
  }
}
