// Coupled-simulation benchmark (issue 5, Performance): the seed spar of templates/seed_spar.yaml
// (Morison hull, hydrostatics, wind, current, the loads of app::build_sim_loads for its sea state)
// with 9 chain–wire–chain mooring lines (3 + 14 + 3 elements, Yang 2009 table 4.2 as in
// bench_lines_spar.cpp) and 8 top-tensioned risers (20 elements each, pinned at the wellheads and at
// the keel guide, pretensioned by their stretch) coupled to the hull through sim::LineCoupling,
// all solved together by sim::Simulator. The template's equivalent mooring matrix (A8) is replaced
// by the lines. Prints the wall time of the time loop (one core) and the real-time factor.
//
// usage: bench_sim_spar [--duration S] [--dt S] [--sea-state NAME] [--no-lines]
//   (--benchmark_* options are ignored)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "common/sim_model_build.hpp"
#include "coral/io/case_model.hpp"
#include "coral/sim/line_coupling.hpp"

using namespace coral;

namespace {

constexpr double kDepth = 914.4;

lines::LineModel mooring_line(double heading_deg, const Vec3& fairlead) {
  lines::LineModel m;
  const double rho = 1025.0;
  lines::LineType chain, wire;
  chain.name = "chain";
  chain.diameter = 0.146;
  chain.mass_per_length = 445.8;
  chain.displaced_area = (445.8 - 385.3) / rho;
  chain.ea = 8.05e8;
  chain.cd = 2.4;
  chain.ca = 1.1;
  chain.cd_axial = 0.4;
  wire.name = "wire";
  wire.diameter = 0.133;
  wire.mass_per_length = 88.6;
  wire.displaced_area = (88.6 - 80.1) / rho;
  wire.ea = 1.64e9;
  wire.cd = 1.3;
  wire.ca = 1.0;
  wire.cd_axial = 0.1;
  m.types = {chain, wire};
  m.name = "mooring_" + std::to_string(static_cast<int>(std::lround(heading_deg)));
  m.segments = {{0, 106.7, 3}, {1, 1377.6, 14}, {0, 209.1, 3}};
  const double h = heading_deg * kPi / 180.0;
  m.end_a = {lines::LineEnd::Kind::kPinned, Vec3(1400.0 * std::cos(h), 1400.0 * std::sin(h), -kDepth), Vec3::UnitZ(),
             "anchor"};
  m.end_b = {lines::LineEnd::Kind::kPinned, fairlead, Vec3::UnitZ(), "fairlead"};
  m.seabed.enabled = true;
  m.seabed.depth = kDepth;
  m.seabed.stiffness = 1e5;
  m.seabed.damping = 1.5e4;
  m.build();
  return m;
}

/// A riser from the wellhead below the keel-guide point, stretched to about 2.5 MN.
lines::LineModel riser(int k, const Vec3& top) {
  lines::LineModel m;
  lines::LineType t;
  t.name = "riser";
  t.diameter = 0.27;
  t.mass_per_length = 180.0;
  t.displaced_area = 0.25 * kPi * 0.27 * 0.27;
  t.ea = 8.0e9;
  t.ei = 2.0e7;
  t.cd = 1.0;
  t.ca = 1.0;
  m.types = {t};
  m.name = "riser_" + std::to_string(k + 1);
  const Vec3 bottom(top.x(), top.y(), -kDepth);
  const double chord = (top - bottom).norm();
  m.segments = {{0, chord / (1.0 + 2.5e6 / t.ea), 20}};
  m.end_a = {lines::LineEnd::Kind::kPinned, bottom, Vec3::UnitZ(), "wellhead"};
  m.end_b = {lines::LineEnd::Kind::kPinned, top, Vec3::UnitZ(), "keel guide"};
  m.build();
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  double duration = 10800.0, dt = 0.1;
  std::string sea = "100yr";
  bool with_lines = true;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--duration") && i + 1 < argc) duration = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--dt") && i + 1 < argc) dt = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--sea-state") && i + 1 < argc) sea = argv[++i];
    else if (!std::strcmp(argv[i], "--no-lines")) with_lines = false;
  }
  const std::string path = std::string(CORAL_SOURCE_DIR) + "/templates/seed_spar.yaml";
  io::Case c = io::read_case(path, {"bodies[0].linear_stiffness=[[0,0,0,0,0,0],[0,0,0,0,0,0],[0,0,6.062e6,0,0,0],"
                                    "[0,0,0,0,0,0],[0,0,0,0,0,0],[0,0,0,0,0,0]]"});
  io::TimeAnalysisSpec time;
  time.defined = true;
  time.sea_state = sea;
  time.duration = duration;
  time.dt = dt;
  time.ramp = 100.0;
  time.seed = 1;
  time.wave_grid.method = "equal-energy";
  time.wave_grid.n = 100;
  app::SimModelOptions mo = app::sim_model_options(c);
  mo.static_start = false;
  const auto b0 = std::chrono::steady_clock::now();
  app::SimModel model = app::build_sim_model(c, time, mo);
  sim::Simulator& s = *model.simulator;
  if (with_lines) {
    lines::DynamicOptions dopt;
    dopt.dt = dt;
    dopt.reuse_tangent = true;
    for (int i = 0; i < 9; ++i) {
      const double hd = 120.0 * (i / 3) + 5.0 * (i % 3 - 1);
      const double h = hd * kDegToRad;
      const Vec3 p(14.3 * std::cos(h), 14.3 * std::sin(h), -60.0);
      s.add_coupling(std::make_unique<sim::LineCoupling>(mooring_line(hd, p), sim::Attachment{},
                                                         sim::Attachment{0, p}, dopt, lines::StaticOptions{}, 0.0));
    }
    for (int k = 0; k < 8; ++k) {
      const double h = kTwoPi * k / 8.0;
      const Vec3 p(4.0 * std::cos(h), 4.0 * std::sin(h), -163.4);
      s.add_coupling(std::make_unique<sim::LineCoupling>(riser(k, p), sim::Attachment{}, sim::Attachment{0, p},
                                                         dopt, lines::StaticOptions{}, 0.0));
    }
  }
  const int static_it = s.solve_static();
  s.initialise();
  const double build = std::chrono::duration<double>(std::chrono::steady_clock::now() - b0).count();
  std::vector<double> row(s.channels().size());
  double max_surge = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  s.run(duration, [&](const sim::Simulator& sim) {
    max_surge = std::max(max_surge, std::abs(sim.body(0).displacement[0]));
    if (sim.steps() % 10 == 0) sim.channel_values(row.data());
  });
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("bench_sim_spar: sea state %s, %zu lines (%s), dt %.3f s, duration %.0f s\n", sea.c_str(),
              s.coupling_count(), with_lines ? "9 mooring + 8 risers" : "none", dt, duration);
  std::printf("  build + statics %.2f s (%d static Newton iterations)\n", build, static_it);
  std::printf("  time loop wall %.2f s, real-time factor %.1f x, %ld steps, %.2f Newton iterations per step\n", wall,
              duration / wall, s.steps(), static_cast<double>(s.total_iterations()) / static_cast<double>(s.steps()));
  std::printf("  max |surge| %.3f m, final offset (%.3f, %.3f, %.3f) m\n", max_surge, s.body(0).displacement[0],
              s.body(0).displacement[1], s.body(0).displacement[2]);
  return 0;
}
