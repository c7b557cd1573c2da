#pragma once
/// Time-domain vs frequency-domain harness of the sim-load verification tests
/// (test_sim_loads_linear.cpp, test_sim_loads_radiation.cpp): writes a case text to the test temp
/// folder, builds the rigid bodies of a case, runs sim::Simulator with the loads of
/// app::build_sim_loads, and compares a regular-wave steady state with coral-rao's RAO.
///
/// Steady state (run_rao_comparison): least-squares fit of c0 + a cos wt + b sin wt over the last
/// 4 periods of each DOF of body 0; X_sim = a - i b [m, rad], against X_rao = RAO(w, beta) times the
/// complex wave amplitude of the realisation (freq::ResponseSolver on app::build_frequency_model of
/// the same case). compare_with_rao checks the DOFs with |X_rao| >= 5 % of the largest of their kind
/// (translations, rotations) against 2 % in amplitude and 2 deg in phase.
///
/// The two WAMIT bodies with their soft springs and damping are the cases of the issue-5 linear
/// check (hemisphere_linear_case, barge_linear_case).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "coral/core/rotation.hpp"
#include "coral/freq/response_solver.hpp"
#include "coral/io/case_model.hpp"
#include "coral/sim/simulator.hpp"
#include "common/frequency_model.hpp"
#include "common/sim_loads_build.hpp"

namespace coral::test {

/// Writes `text` to <temp>/coral_sim_loads_verification/<name>.yaml and returns the path.
inline std::filesystem::path write_case(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "coral_sim_loads_verification";
  std::filesystem::create_directories(dir);
  const auto p = dir / (name + ".yaml");
  std::ofstream(p) << text;
  return p;
}

/// The case's bodies as simulator rigid bodies (mass, CoG, inertia, rest pose).
inline std::vector<sim::RigidBody> rigid_bodies(const io::Case& c) {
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

struct RaoComparison {
  CVec6 sim, rao;  ///< complex amplitudes of body 0 at the reference point [m, rad]
};

/// Runs the case text with a regular wave of `period` [s] (sea state 0), time step `dt` and
/// `duration` [s]; drag and second-order forces off.
inline RaoComparison run_rao_comparison(const std::string& text, const std::string& name, double period, double dt,
                                        double duration,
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
  RaoComparison r;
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

/// Prints and checks every DOF with |X_rao| >= 5 % of the largest of its kind: 2 % and 2 deg.
inline void compare_with_rao(const RaoComparison& r, const std::string& what) {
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

/// WEC-Sim hemisphere (shared/data/wamit/hemisphere, R = 5 m, depth 50 m, rho 1000, g 9.81), yawed
/// 30 deg, waves at 30 deg, reference point (40, -25, -2) m; soft surge/sway spring 1.1e5 N/m and
/// 8 % of critical damping in the soft modes.
inline std::string hemisphere_linear_case() {
  return R"(coral: 1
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
}

/// ITI barge (shared/data/wamit/barge, 40 x 40 m, draft 4 m, depth 150 m), waves at 30 deg,
/// reference point (30, 20, 0) m, soft surge/sway/yaw springs and damping.
inline std::string barge_linear_case() {
  return R"(coral: 1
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
}

}  // namespace coral::test
