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
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "coral/core/rotation.hpp"
#include "coral/freq/response_solver.hpp"
#include "coral/io/case_model.hpp"
#include "coral/sim/simulator.hpp"
#include "common/frequency_model.hpp"
#include "common/sim_loads_build.hpp"

using namespace coral;

namespace {

std::filesystem::path write_case(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "coral_sim_loads_verification";
  std::filesystem::create_directories(dir);
  const auto p = dir / (name + ".yaml");
  std::ofstream(p) << text;
  return p;
}

std::vector<sim::RigidBody> rigid_bodies(const io::Case& c) {
  std::vector<sim::RigidBody> out;
  for (const auto& b : c.bodies) {
    sim::RigidBody r;
    r.name = b.name;
    r.mass = b.mass;
    r.cog = b.cog;
    r.inertia_cog = b.inertia_cog;
    r.rest_position = b.position;
    r.rest_rotation = rotation_from_euler(b.orientation_deg * kDegToRad);
    out.push_back(r);
  }
  return out;
}

struct Result {
  CVec6 sim, rao;
};

/// Runs the case with a regular wave of `period` and returns simulated and RAO complex amplitudes.
Result run(const std::string& text, const std::string& name, double period, double dt, double duration,
           app::SimLoadOptions::Radiation radiation = app::SimLoadOptions::Radiation::kConvolution) {
  const auto path = write_case(name, text);
  auto num = [](double v) {
    char b[64];
    std::snprintf(b, sizeof b, "%.10g", v);
    return std::string(b);
  };
  const std::vector<std::string> set{"environment.sea_states[0].waves.period=" + num(period), "analysis.time.dt=" + num(dt),
                                     "analysis.time.duration=" + num(duration)};
  const io::Case c = io::read_case(path, set);
  // frequency domain (coral-rao's model)
  const app::FrequencyModel fm = app::build_frequency_model(c);
  const double w = 2.0 * kPi / period, beta = c.sea_states[0].waves.heading_deg * kDegToRad;
  const freq::ResponseSolver solver(*fm.system, {w}, {beta});
  std::vector<CMatX> x;
  solver.solve(nullptr, x);
  // time domain
  app::SimLoadOptions opt;
  opt.drag = false;
  opt.second_order = "none";
  opt.radiation = radiation;
  app::SimLoads loads = app::build_sim_loads(c, c.time, {}, opt);
  EXPECT_EQ(loads.waves.size(), 1u);
  const Complex a = loads.waves.complex_amplitude(0);
  Result r;
  r.rao = x[0].col(0).head<6>() * a;
  sim::SimulatorOptions so;
  so.dt = dt;
  so.gravity = c.environment.gravity;
  sim::Simulator s(rigid_bodies(c), so);
  for (auto& l : loads.loads) s.add_load(std::move(l));
  s.initialise();
  // least squares over the last 4 periods
  const double t_fit = duration - 4.0 * period;
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Matrix<double, 3, 6> atb = Eigen::Matrix<double, 3, 6>::Zero();
  s.run(duration, [&](const sim::Simulator& sm) {
    if (sm.time() < t_fit) return;
    const sim::BodyState& b = sm.body(0);
    Vec6 q;
    q << b.position - c.bodies[0].position,
        sim::so3_log(b.rotation * rotation_from_euler(c.bodies[0].orientation_deg * kDegToRad).transpose());
    const Eigen::Vector3d phi(1.0, std::cos(w * sm.time()), std::sin(w * sm.time()));
    ata += phi * phi.transpose();
    atb += phi * q.transpose();
  });
  const Eigen::Matrix<double, 3, 6> coef = ata.ldlt().solve(atb);
  for (int d = 0; d < 6; ++d) r.sim[d] = Complex(coef(1, d), -coef(2, d));
  return r;
}

void compare(const Result& r, const std::string& what) {
  static const char* names[] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  const double tmax = r.rao.head<3>().cwiseAbs().maxCoeff(), rmax = r.rao.tail<3>().cwiseAbs().maxCoeff();
  for (int d = 0; d < 6; ++d) {
    const double ref = std::abs(r.rao[d]);
    if (ref < 0.05 * (d < 3 ? tmax : rmax)) continue;
    const double amp = std::abs(r.sim[d]) / ref - 1.0;
    double dph = std::arg(r.sim[d] / r.rao[d]) * kRadToDeg;
    std::printf("%-28s %-5s |X| rao %.5g sim %.5g (%+.3f %%), phase %+.3f deg\n", what.c_str(), names[d], ref,
                std::abs(r.sim[d]), 100 * amp, dph);
    EXPECT_LT(std::abs(amp), 0.02) << what << " " << names[d] << ": amplitude rao " << ref << " sim " << std::abs(r.sim[d]);
    EXPECT_LT(std::abs(dph), 2.0) << what << " " << names[d] << ": phase difference " << dph << " deg";
  }
}

const std::string kHemisphere = R"(coral: 1
name: hemisphere-linear
environment:
  water_depth: 50
  water_density: 1000
  gravity: 9.81
  sea_states:
    - name: regular
      waves: {spectrum: regular, height: 0.2, period: 6.0, heading_deg: 30}
bodies:
  - name: hemi
    position: [40, -25, -2]
    orientation_deg: [0, 0, 30]
    mass: 261363
    centre_of_gravity: [0, 0, 0]
    radii_of_gyration: [3.2, 3.2, 3.2]
    hydrodynamics:
      wamit: {path: )" + std::string(CORAL_SHARED_DATA) + R"(/wamit/hemisphere/sphere, ulen: 1, hst_includes_weight: false}
    linear_stiffness:
      - [1.1e5, 0, 0, 0, 0, 0]
      - [0, 1.1e5, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0]
    linear_damping:
      - [3.3e4, 0, 0, 0, 0, 0]
      - [0, 3.3e4, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 6.0e5, 0, 0]
      - [0, 0, 0, 0, 6.0e5, 0]
      - [0, 0, 0, 0, 0, 1.0e5]
analysis:
  time: {sea_state: regular, duration: 300, dt: 0.1, ramp: 20, seed: 3}
)";

const std::string kBarge = R"(coral: 1
name: barge-linear
environment:
  water_depth: 150
  water_density: 1025
  gravity: 9.80665
  sea_states:
    - name: regular
      waves: {spectrum: regular, height: 0.2, period: 8.0, heading_deg: 30}
bodies:
  - name: barge
    position: [30, 20, 0]
    mass: 6.56e6
    centre_of_gravity: [0, 0, -1.0]
    radii_of_gyration: [17, 17, 23]
    hydrodynamics:
      wamit: {path: )" + std::string(CORAL_SHARED_DATA) + R"(/wamit/barge/barge, ulen: 1, hst_includes_weight: false}
    linear_stiffness:
      - [2.0e5, 0, 0, 0, 0, 0]
      - [0, 2.0e5, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 2.0e8]
    linear_damping:
      - [2.8e5, 0, 0, 0, 0, 0]
      - [0, 2.8e5, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 2.0e8, 0, 0]
      - [0, 0, 0, 0, 2.0e8, 0]
      - [0, 0, 0, 0, 0, 2.0e8]
analysis:
  time: {sea_state: regular, duration: 400, dt: 0.1, ramp: 20, seed: 5}
)";

}  // namespace

TEST(SimLoadsLinear, HemisphereMatchesRao) {
  const auto t0 = std::chrono::steady_clock::now();
  for (double period : {12.5, 7.0, 4.6}) {
    const double dt = std::min(0.1, period / 50.0);
    compare(run(kHemisphere, "hemisphere", period, dt, 300.0), "hemisphere T=" + std::to_string(period).substr(0, 4));
  }
  std::printf("hemisphere: %.2f s wall\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}

TEST(SimLoadsLinear, BargeMatchesRao) {
  const auto t0 = std::chrono::steady_clock::now();
  for (double period : {40.0, 10.0, 6.0}) {
    const double dt = std::min(0.1, period / 50.0);
    compare(run(kBarge, "barge", period, dt, period > 20 ? 900.0 : 400.0), "barge T=" + std::to_string(period).substr(0, 4));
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
