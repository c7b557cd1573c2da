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
/// The two WAMIT bodies (hemisphere_body, barge_body: one WamitBodyCase each, written by
/// wamit_body_case) are the cases of the issue-5 linear check (hemisphere_linear_case,
/// barge_linear_case: soft springs, damping, a regular wave) and of the radiation free decays
/// (test_sim_loads_radiation.cpp: calm water, no damping). simulator_with_loads builds the run of
/// either.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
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

/// The loads of app::build_sim_loads for the case's own run (c.time) and a sim::Simulator of the
/// case's rigid bodies (dt and gravity of the case) that owns them.
struct SimWithLoads {
  app::SimLoads loads;                    ///< loads moved into `simulator`; notes, waves, A(inf) stay
  std::unique_ptr<sim::Simulator> simulator;
};
inline SimWithLoads simulator_with_loads(const io::Case& c, const app::SimLoadOptions& opt) {
  SimWithLoads r;
  r.loads = app::build_sim_loads(c, c.time, {}, opt);
  sim::SimulatorOptions so;
  so.dt = c.time.dt;
  so.gravity = c.environment.gravity;
  r.simulator = std::make_unique<sim::Simulator>(rigid_bodies(c), so);
  for (auto& l : r.loads.loads) r.simulator->add_load(std::move(l));
  return r;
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
  SimWithLoads run = simulator_with_loads(c, opt);  // c.time.dt = dt (set above)
  EXPECT_EQ(run.loads.waves.size(), 1u);
  const Complex a = run.loads.waves.complex_amplitude(0);
  RaoComparison r;
  r.rao = x[0].col(0).head<6>() * a;
  sim::Simulator& s = *run.simulator;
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

/// One WAMIT body in a case of its own: environment, the body (mass, CoG, radii of gyration, WAMIT
/// data with hst_includes_weight: false, diagonal linear stiffness and damping about the reference
/// point), an optional regular wave (sea state "regular") and analysis.time.
struct WamitBodyCase {
  std::string name{};                  ///< case name
  double water_depth = 0.0, water_density = 0.0, gravity = 0.0;  ///< [m], [kg/m^3], [m/s^2]
  std::string body{};                  ///< body name
  std::string wamit{};                 ///< WAMIT prefix below CORAL_SHARED_DATA/wamit/
  std::string wamit_keys{};            ///< more keys of hydrodynamics.wamit, e.g. ", state_space_omega_max: 4"
  Vec3 position = Vec3::Zero();        ///< [m] reference point at rest
  Vec3 orientation_deg = Vec3::Zero();
  double mass = 0.0;                   ///< [kg]
  Vec3 cog = Vec3::Zero(), radii = Vec3::Zero();  ///< [m]
  Vec6 stiffness = Vec6::Zero();       ///< diagonal of linear_stiffness [N/m, N m/rad]
  Vec6 damping = Vec6::Zero();         ///< diagonal of linear_damping [N s/m, N m s/rad]; zero: no key
  std::optional<Vec3> wave{};          ///< regular wave height [m], period [s], heading [deg]; none: calm water
  double duration = 0.0, dt = 0.0, ramp = 0.0;  ///< analysis.time [s]
  int seed = 1;
};

/// The case text of `k`.
inline std::string wamit_body_case(const WamitBodyCase& k) {
  auto num = [](double v) {
    char b[64];
    std::snprintf(b, sizeof b, "%.10g", v);
    return std::string(b);
  };
  auto vec = [&](const auto& v) {
    std::string t = "[";
    for (Eigen::Index i = 0; i < v.size(); ++i) t += (i ? ", " : "") + num(v[i]);
    return t + "]";
  };
  auto diagonal = [&](const char* key, const Vec6& d) {
    std::string t = std::string("    ") + key + ":\n";
    for (int i = 0; i < 6; ++i) {
      Vec6 row = Vec6::Zero();
      row[i] = d[i];
      t += "      - " + vec(row) + "\n";
    }
    return t;
  };
  std::string t = "coral: 1\nname: " + k.name + "\nenvironment:\n  water_depth: " + num(k.water_depth) +
                  "\n  water_density: " + num(k.water_density) + "\n  gravity: " + num(k.gravity) + "\n";
  if (k.wave)
    t += "  sea_states:\n    - name: regular\n      waves: {spectrum: regular, height: " + num(k.wave->x()) +
         ", period: " + num(k.wave->y()) + ", heading_deg: " + num(k.wave->z()) + "}\n";
  t += "bodies:\n  - name: " + k.body + "\n    position: " + vec(k.position) + "\n    orientation_deg: " +
       vec(k.orientation_deg) + "\n    mass: " + num(k.mass) + "\n    centre_of_gravity: " + vec(k.cog) +
       "\n    radii_of_gyration: " + vec(k.radii) + "\n    hydrodynamics:\n      wamit: {path: " +
       std::string(CORAL_SHARED_DATA) + "/wamit/" + k.wamit + ", ulen: 1, hst_includes_weight: false" + k.wamit_keys +
       "}\n";
  t += diagonal("linear_stiffness", k.stiffness);
  if (!k.damping.isZero()) t += diagonal("linear_damping", k.damping);
  t += "analysis:\n  time: {" + std::string(k.wave ? "sea_state: regular, " : "") + "duration: " + num(k.duration) +
       ", dt: " + num(k.dt) + ", ramp: " + num(k.ramp) + ", seed: " + std::to_string(k.seed) + "}\n";
  return t;
}

/// Diagonal of a 6x6 matrix.
inline Vec6 diagonal6(double a, double b, double c, double d, double e, double f) {
  Vec6 v;
  v << a, b, c, d, e, f;
  return v;
}

/// WEC-Sim hemisphere (shared/data/wamit/hemisphere, R = 5 m, depth 50 m, rho 1000, g 9.81) at
/// (0, 0, -2) m, soft surge/sway spring 1.1e5 N/m, calm water, no damping, 60 s at dt 0.05 s.
inline WamitBodyCase hemisphere_body() {
  return {.name = "hemisphere-decay", .water_depth = 50, .water_density = 1000, .gravity = 9.81, .body = "hemi",
          .wamit = "hemisphere/sphere", .position = Vec3(0, 0, -2), .mass = 261363, .radii = Vec3(3.2, 3.2, 3.2),
          .stiffness = diagonal6(1.1e5, 1.1e5, 0, 0, 0, 0), .duration = 60, .dt = 0.05};
}

/// ITI barge (shared/data/wamit/barge, 40 x 40 m, draft 4 m, depth 150 m) at the origin, soft
/// surge/sway springs 2e5 N/m and yaw spring 2e8 N m/rad, calm water, no damping, 120 s at dt 0.05 s.
inline WamitBodyCase barge_body() {
  return {.name = "barge-decay", .water_depth = 150, .water_density = 1025, .gravity = 9.80665, .body = "barge",
          .wamit = "barge/barge", .mass = 6.56e6, .cog = Vec3(0, 0, -1.0), .radii = Vec3(17, 17, 23),
          .stiffness = diagonal6(2.0e5, 2.0e5, 0, 0, 0, 2.0e8), .duration = 120, .dt = 0.05};
}

/// Body `k` of a linear check (hemisphere_linear_case, barge_linear_case): moved to `position` /
/// `orientation_deg`, linear `damping` (diagonal), regular `wave` (height [m], period [s], heading
/// [deg]); dt 0.1 s, 20 s ramp.
inline std::string linear_case(WamitBodyCase k, const std::string& name, const Vec3& position, const Vec3& orientation_deg,
                               const Vec6& damping, const Vec3& wave, double duration, int seed) {
  k.name = name;
  k.position = position;
  k.orientation_deg = orientation_deg;
  k.damping = damping;
  k.wave = wave;
  k.duration = duration;
  k.dt = 0.1;
  k.ramp = 20;
  k.seed = seed;
  return wamit_body_case(k);
}

/// The hemisphere yawed 30 deg at (40, -25, -2) m, waves of 0.2 m at 30 deg, 8 % of critical
/// damping in the soft modes; 300 s.
inline std::string hemisphere_linear_case() {
  return linear_case(hemisphere_body(), "hemisphere-linear", Vec3(40, -25, -2), Vec3(0, 0, 30),
                     diagonal6(3.3e4, 3.3e4, 0, 6.0e5, 6.0e5, 1.0e5), Vec3(0.2, 6.0, 30), 300, 3);
}

/// The barge at (30, 20, 0) m, waves of 0.2 m at 30 deg, soft-mode and roll/pitch damping; 400 s.
inline std::string barge_linear_case() {
  return linear_case(barge_body(), "barge-linear", Vec3(30, 20, 0), Vec3::Zero(),
                     diagonal6(2.8e5, 2.8e5, 0, 2.0e8, 2.0e8, 2.0e8), Vec3(0.2, 8.0, 30), 400, 5);
}

}  // namespace coral::test
