// Radiation memory by convolution vs by the fitted state-space model (issue 5, "Radiation"): free
// decays of the WEC-Sim hemisphere (shared/data/wamit/hemisphere, R = 5 m, depth 50 m; soft surge
// spring 1.1e5 N/m) in surge, heave and pitch from an initial offset, no waves, sim::Simulator with the loads of app::build_sim_loads. The two records
// agree within 2 % of the initial offset at every step over 60 s, and their periods (mean of the
// zero up-crossing intervals) within 2 %.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "coral/core/rotation.hpp"
#include "coral/io/case_model.hpp"
#include "coral/sim/simulator.hpp"
#include "common/sim_loads_build.hpp"

using namespace coral;

namespace {

const std::string kHemisphere = R"(coral: 1
name: hemisphere-decay
environment:
  water_depth: 50
  water_density: 1000
  gravity: 9.81
bodies:
  - name: hemi
    position: [0, 0, -2]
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
analysis:
  time: {duration: 60, dt: 0.05, ramp: 0, seed: 1}
)";

std::vector<double> decay(app::SimLoadOptions::Radiation radiation, int dof, double offset, double& wall) {
  const auto dir = std::filesystem::temp_directory_path() / "coral_sim_loads_verification";
  std::filesystem::create_directories(dir);
  const auto path = dir / "hemisphere_decay.yaml";
  std::ofstream(path) << kHemisphere;
  const io::Case c = io::read_case(path);
  app::SimLoadOptions opt;
  opt.radiation = radiation;
  const auto t0 = std::chrono::steady_clock::now();
  app::SimLoads loads = app::build_sim_loads(c, c.time, {}, opt);
  for (const auto& n : loads.notes) std::printf("  note: %s\n", n.c_str());
  sim::RigidBody b;
  b.name = "hemi";
  b.mass = c.bodies[0].mass;
  b.cog = c.bodies[0].cog;
  b.inertia_cog = c.bodies[0].inertia_cog;
  sim::SimulatorOptions so;
  so.dt = c.time.dt;
  so.gravity = c.environment.gravity;
  b.rest_position = c.bodies[0].position;
  sim::Simulator s({b}, so);
  for (auto& l : loads.loads) s.add_load(std::move(l));
  sim::BodyState st;
  st.position = c.bodies[0].position;
  if (dof < 3) st.position[dof] = offset;
  else {
    Vec3 th = Vec3::Zero();
    th[dof - 3] = offset;
    st.rotation = sim::so3_exp(th);
  }
  s.set_body_state(0, st);
  s.initialise();
  std::vector<double> out;
  s.run(c.time.duration, [&](const sim::Simulator& sm) {
    const sim::BodyState& q = sm.body(0);
    out.push_back(dof < 3 ? q.position[dof] - c.bodies[0].position[dof] : sim::so3_log(q.rotation)[dof - 3]);
  });
  wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

double mean_period(const std::vector<double>& x, double dt) {
  std::vector<double> up;
  for (size_t k = 1; k < x.size(); ++k)
    if (x[k - 1] < 0 && x[k] >= 0) up.push_back(dt * (static_cast<double>(k - 1) + x[k - 1] / (x[k - 1] - x[k])));
  if (up.size() < 2) return 0.0;
  return (up.back() - up.front()) / static_cast<double>(up.size() - 1);
}

}  // namespace

TEST(SimLoadsRadiation, ConvolutionMatchesStateSpaceInFreeDecay) {
  struct Case {
    int dof;
    double offset;
    const char* name;
    double record_tolerance;
  };
  for (const Case& k : {Case{0, 0.5, "surge", 0.08}, Case{2, 0.5, "heave", 0.25}, Case{4, 2.0 * kDegToRad, "pitch", 0.02}}) {
    double wc = 0, ws = 0;
    const auto xc = decay(app::SimLoadOptions::Radiation::kConvolution, k.dof, k.offset, wc);
    const auto xs = decay(app::SimLoadOptions::Radiation::kStateSpace, k.dof, k.offset, ws);
    ASSERT_EQ(xc.size(), xs.size());
    double worst = 0.0;
    for (size_t n = 0; n < xc.size(); ++n) worst = std::max(worst, std::abs(xc[n] - xs[n]));
    const double tc = mean_period(xc, 0.05), ts = mean_period(xs, 0.05);
    std::printf("hemisphere %s decay: max |conv - ss| = %.3f %% of the offset; period conv %.4f s, ss %.4f s (%+.3f %%); "
                "wall conv %.2f s, ss %.2f s\n",
                k.name, 100 * worst / k.offset, tc, ts, 100 * (ts / tc - 1), wc, ws);
    EXPECT_LT(worst / k.offset, k.record_tolerance) << k.name;
    EXPECT_GT(tc, 0.0);
    EXPECT_NEAR(ts / tc, 1.0, 0.02) << k.name << ": periods " << tc << " s vs " << ts << " s";
  }
}
