// Coupled-simulation benchmark (issue 5, Performance): the seed spar with 9 chain–wire–chain
// mooring lines (3 + 14 + 3 elements, Yang 2009 table 4.2 as in bench_lines_spar.cpp) and 8
// top-tensioned risers (20 elements each, pinned at the wellheads and at the keel guide,
// pretensioned by their stretch) coupled to the hull through sim::LineCoupling, all solved together
// by sim::Simulator; wind (API spectrum) and current of the sea state. Two hull models:
//   --case wamit   (default) templates/seed_spar_wamit.yaml: the coral-hydro database data/spar
//                  (radiation by convolution with the retardation functions, first-order excitation
//                  from X(ω, β), mean and slow drift by Newman's approximation from the .9 mean drift
//                  through coral-qtf's synthesis, hydrostatics from C) + Morison drag members
//   --case morison templates/seed_spar.yaml: Morison members for inertia and drag, linear hydrostatics
// The template's equivalent mooring matrix (A8) is replaced by the lines (heave term kept).
// The case: WAMIT-type hull (convolution radiation, first-order excitation, Newman second-
// order slow drift), wind (API spectrum on the topsides area), current (on the hull's drag members
// and, since this change, on the lines), 9 mooring lines + 8 risers of ~20 elements.
// 3-hour 100-year storm (doc/performance.md, "The 3-hour WAMIT-hull storm completes"): with
// --tensioner-risers both hulls complete at dt 0.2 s with sway and yaw at round-off. (Before the
// small-motion loads' moments were mapped as generalised forces, load_common.hpp
// add_generalised_force, the WAMIT hull's antisymmetric sway-roll-yaw mode grew from round-off
// until the spar spun at ~6,300-6,800 s.)
// Prints the build time, the wall and thread-CPU (CLOCK_THREAD_CPUTIME_ID) time of the time loop
// and their real-time factors, Newton iterations per step, and the motions; --accuracy repeats the
// run at dt/2 and prints the max / RMS difference of surge, heave, pitch and the fairlead tension of
// mooring_120 (the most loaded line group) at the common instants, relative to the channel's range.
//
// usage: bench_sim_spar [--case wamit|morison] [--duration S] [--dt S] [--sea-state NAME]
//                       [--components N] [--no-lines] [--no-risers] [--riser-full-newton]
//                       [--tensioner-risers] [--riser-axial-damping Z] [--tolerance TOL]
//                       [--set key=value] [--accuracy] [--series FILE] [--line-tolerance TOL]
//                       [--line-waves] [--no-line-current]
// The lines carry the sea state's current profile (drag) by default; --line-waves adds the Airy
// kinematics of the realisation (coral-sim gives its lines both). A run that fails keeps its
// series (--series) and exits with 2.
//   (--benchmark_* options are ignored)
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "common/frequency_model.hpp"
#include "common/sim_model_build.hpp"
#include "coral/io/case_model.hpp"
#include "coral/sim/line_coupling.hpp"

using namespace coral;

namespace {

constexpr double kDepth = 914.4;

lines::LineModel mooring_line(double heading_deg, const Vec3& fairlead, const lines::Current& current) {
  lines::LineModel m;
  m.current = current;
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

/// A riser from the wellhead to the keel-guide point, pretensioned to about 2.5 MN by its stretch.
/// tensioner = true: the top 10 m (unstretched) is a soft segment whose axial stiffness EA/L equals
/// a hydro-pneumatic tensioner's, 757.75 kN/m (CASE-FORMAT.md example), so that the riser tension
/// follows the hull offset and heave as with a tensioner (the 8 segments give the 6.06 MN/m heave
/// stiffness of A8); false: the whole riser is steel (EA 8e9 N) pinned at both ends (its tension
/// then grows by ~10.7 MN per metre of set-up or stretch: tens of MN at 80 m offset).
lines::LineModel riser(int k, const Vec3& top, bool tensioner, const lines::Current& current) {
  lines::LineModel m;
  m.current = current;
  lines::LineType t;
  t.name = "riser";
  t.diameter = 0.27;
  t.mass_per_length = 180.0;
  t.displaced_area = 0.25 * kPi * 0.27 * 0.27;
  t.ea = 8.0e9;
  t.ei = 2.0e7;
  t.cd = 1.0;
  t.ca = 1.0;
  lines::LineType soft = t;
  soft.name = "tensioner";
  // The soft segment stands for the tensioner's AXIAL compliance only: the riser is steel through
  // the keel guide, so the segment keeps the riser's bending stiffness. (With EI = 0 the 10 m
  // segment is a cable hinge between the keel pin and the steel riser; the first 3-hour storm with
  // it (dt 0.1 s) blew up at 4,830-4,880 s in a fast hull pitch / riser-top oscillation.)
  constexpr double kSoftLength = 10.0, kTension = 2.5e6;
  soft.ea = 757.75e3 * kSoftLength;
  // Breaking loads, used only by the statics' reachability check (which otherwise assumes 0.1 EA,
  // 0.76 MN for the soft segment: less than the 2.5 MN pretension): a steel riser of this size
  // and a tensioner's capacity, both 10 MN.
  t.mbl = 1.0e7;
  soft.mbl = 1.0e7;
  m.types = {t, soft};
  m.name = "riser_" + std::to_string(k + 1);
  const Vec3 bottom(top.x(), top.y(), -kDepth);
  const double chord = (top - bottom).norm();
  if (tensioner) {
    const double soft_stretched = kSoftLength * (1.0 + kTension / soft.ea);
    m.segments = {{0, (chord - soft_stretched) / (1.0 + kTension / t.ea), 20}, {1, kSoftLength, 1}};
  } else {
    m.segments = {{0, chord / (1.0 + kTension / t.ea), 20}};
  }
  m.end_a = {lines::LineEnd::Kind::kPinned, bottom, Vec3::UnitZ(), "wellhead"};
  m.end_b = {lines::LineEnd::Kind::kPinned, top, Vec3::UnitZ(), "keel guide"};
  m.build();
  return m;
}

struct RunOptions {
  std::string hull = "wamit", sea = "100yr";
  double duration = 10800.0, dt = 0.1;
  int components = 100;
  bool lines = true;
  bool risers = true;
  bool riser_full_newton = false;
  bool tensioners = false;         ///< risers with the soft tensioner segment (default: steel pinned to the keel)
  bool line_current = true;        ///< the sea state's current profile on the lines (drag)
  bool line_waves = false;         ///< Airy kinematics of the realisation on the lines (as coral-sim does)
  double riser_axial_damping = 0.0;  ///< axial damping ratio of the risers (lines::DynamicOptions)  ///< risers: full Newton (default: modified Newton as the mooring lines)
  double body_tolerance = 0.0;     ///< simulator Newton tolerance [m | rad] (0: the case's)
  double line_tolerance = 0.0;     ///< lines' scaled Newton tolerance (0: lines::DynamicOptions' 1e-8)
  std::vector<std::string> set;    ///< extra case overrides (--set key=value)
};

/// Sampled channels of one run (every step): surge, sway, heave [m], roll, pitch, yaw [deg], fairlead
/// tension [N]. Sway, roll and yaw show the antisymmetric mode of a head sea (round-off if stable).
struct Series {
  std::vector<double> t, surge, sway, heave, roll, pitch, yaw, tension, riser;  ///< riser: riser_1 top tension [N]
  std::string error;  ///< the failure of a run that stopped early (empty: completed)
};

double thread_cpu() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

Series run(const RunOptions& ro) {
  const bool wamit = ro.hull == "wamit";
  const std::string path = std::string(CORAL_SOURCE_DIR) + (wamit ? "/templates/seed_spar_wamit.yaml" : "/templates/seed_spar.yaml");
  // A8's equivalent matrix is replaced by the lines; its heave term (the TTR tensioners) stays
  // unless the risers carry the soft tensioner segment (--tensioner-risers: then the 8 soft
  // segments give that heave stiffness themselves)
  std::vector<std::string> set{std::string("bodies[0].linear_stiffness=[[0,0,0,0,0,0],[0,0,0,0,0,0],[0,0,") +
                               (ro.tensioners ? "0" : "6.062e6") + ",0,0,0],[0,0,0,0,0,0],[0,0,0,0,0,0],[0,0,0,0,0,0]]"};
  set.insert(set.end(), ro.set.begin(), ro.set.end());
  if (ro.body_tolerance > 0) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "analysis.simulation.tolerance=%.3g", ro.body_tolerance);
    set.emplace_back(buf);
  }
  io::Case c = io::read_case(path, set);
  if (wamit) {
    // data/spar holds no volume: HydrostaticLoad then sets the buoyancy at rest equal to the weight.
    // The hull's excess buoyancy that carries the lines (ρ g V of the Morison hull − m g, at its
    // centre of buoyancy) is added as a constant vertical force, so both hull models float alike.
    const io::Case cm = io::read_case(std::string(CORAL_SOURCE_DIR) + "/templates/seed_spar.yaml");
    const app::FrequencyModel fm = app::build_frequency_model(cm);
    const auto& hs = fm.system->bodies()[0].members->hydrostatics();
    io::ExternalForceSpec ef;
    ef.force = Vec3(0.0, 0.0, c.environment.water_density * c.environment.gravity * hs.volume -
                                  c.bodies[0].mass * c.environment.gravity);
    ef.point = hs.centre_of_buoyancy;
    std::printf("excess buoyancy %.4g N at (%.2f, %.2f, %.2f) m (displaced volume %.1f m^3)\n", ef.force.z(),
                ef.point.x(), ef.point.y(), ef.point.z(), hs.volume);
    c.bodies[0].external_force = ef;
  }
  io::TimeAnalysisSpec time;
  time.defined = true;
  time.sea_state = ro.sea;
  time.duration = ro.duration;
  time.dt = ro.dt;  // the radiation kernels are sampled at this step: the simulator uses the same
  time.ramp = 100.0;
  time.seed = 1;
  time.wave_grid.method = "equal-energy";
  time.wave_grid.n = ro.components;
  app::SimModelOptions mo = app::sim_model_options(c);
  mo.static_start = false;
  const auto b0 = std::chrono::steady_clock::now();
  app::SimModel model = app::build_sim_model(c, time, mo);
  sim::Simulator& s = *model.simulator;
  std::vector<const sim::LineCoupling*> couplings;
  if (ro.lines) {
    lines::DynamicOptions dopt;
    dopt.dt = ro.dt;
    dopt.reuse_tangent = true;
    if (ro.line_tolerance > 0.0) dopt.tolerance = ro.line_tolerance;
    // The sea state's current profile on the lines (drag on the relative velocity), as coral-sim's
    // case -> line glue sets it (apps/common/line_model_build.cpp).
    lines::Current current;
    for (const io::SeaStateSpec& ss : c.sea_states)
      if (ss.name == ro.sea && ro.line_current && ss.current.defined()) {
        current.heading_rad = ss.current.heading_deg * kDegToRad;
        current.depth = ss.current.depth;
        current.speed = ss.current.speed;
      }
    // Waves on the lines (--line-waves): the Airy kinematics of the same realisation, ramped like
    // the body loads, as coral-sim gives its lines (apps/common/sim_model_build.cpp).
    std::shared_ptr<const lines::WaveField> waves;
    if (ro.line_waves && !model.waves.empty())
      waves = std::make_shared<sim::RampedWaveField>(
          std::make_shared<lines::AiryWaveField>(model.waves, c.environment.water_depth), time.ramp);
    auto add = [&](std::unique_ptr<sim::LineCoupling> lc) {
      if (waves) lc->set_wave_field(waves);
      couplings.push_back(lc.get());
      s.add_coupling(std::move(lc));
    };
    for (int i = 0; i < 9; ++i) {
      const double hd = 120.0 * (i / 3) + 5.0 * (i % 3 - 1);
      const double h = hd * kDegToRad;
      const Vec3 p(14.3 * std::cos(h), 14.3 * std::sin(h), -60.0);
      add(std::make_unique<sim::LineCoupling>(mooring_line(hd, p, current), sim::Attachment{}, sim::Attachment{0, p},
                                              dopt, lines::StaticOptions{}, 0.0));
    }
    lines::DynamicOptions ropt = dopt;
    ropt.reuse_tangent = !ro.riser_full_newton;
    ropt.axial_damping_ratio = ro.riser_axial_damping;
    for (int k = 0; k < (ro.risers ? 8 : 0); ++k) {
      const double h = kTwoPi * k / 8.0;
      const Vec3 p(4.0 * std::cos(h), 4.0 * std::sin(h), -163.4);
      add(std::make_unique<sim::LineCoupling>(riser(k, p, ro.tensioners, current), sim::Attachment{},
                                              sim::Attachment{0, p}, ropt, lines::StaticOptions{}, 0.0));
    }
  }
  const int static_it = s.solve_static();
  s.initialise();
  const double build = std::chrono::duration<double>(std::chrono::steady_clock::now() - b0).count();
  int tension = -1;
  for (size_t k = 0; k < s.channels().size(); ++k)
    if (s.channels()[k].name == "mooring_120.tension_b") tension = static_cast<int>(k);
  int riser_t = -1;
  for (size_t k = 0; k < s.channels().size(); ++k)
    if (s.channels()[k].name == "riser_1.tension_b") riser_t = static_cast<int>(k);
  std::vector<double> row(s.channels().size());
  Series out;
  const auto nsteps = static_cast<size_t>(std::llround(ro.duration / ro.dt)) + 1;
  for (auto* v : {&out.t, &out.surge, &out.sway, &out.heave, &out.roll, &out.pitch, &out.yaw, &out.tension, &out.riser})
    v->reserve(nsteps);
  double max_surge = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = thread_cpu();
  try {
  s.run(ro.duration, [&](const sim::Simulator& sim) {
    const Vec6& d = sim.body(0).displacement;
    max_surge = std::max(max_surge, std::abs(d[0]));
    sim.channel_values(row.data());
    out.t.push_back(sim.time());
    out.surge.push_back(d[0]);
    out.sway.push_back(d[1]);
    out.heave.push_back(d[2]);
    out.roll.push_back(d[3] / kDegToRad);
    out.pitch.push_back(d[4] / kDegToRad);
    out.yaw.push_back(d[5] / kDegToRad);
    out.tension.push_back(tension >= 0 ? row[static_cast<size_t>(tension)] : 0.0);
    out.riser.push_back(riser_t >= 0 ? row[static_cast<size_t>(riser_t)] : 0.0);
  });
  } catch (const std::exception& e) {  // keep what was simulated (--series) and report the failure
    out.error = e.what();
  }
  const double cpu = thread_cpu() - c0;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  double load[3] = {0, 0, 0};
  if (std::ifstream la("/proc/loadavg"); la) la >> load[0] >> load[1] >> load[2];
  std::printf("bench_sim_spar: %s hull, sea state %s, %d wave components, %zu lines (%s), dt %.3f s, duration %.0f s\n",
              ro.hull.c_str(), ro.sea.c_str(), static_cast<int>(model.waves.size()), s.coupling_count(),
              ro.lines ? "9 mooring + 8 risers" : "none", ro.dt, ro.duration);
  for (const auto& n : model.notes) std::printf("  note: %s\n", n.c_str());
  std::printf("  build + statics %.2f s wall (%d static Newton iterations)\n", build, static_it);
  if (!out.error.empty())
    std::printf("  FAILED after %.1f s simulated: %s\n", out.t.empty() ? 0.0 : out.t.back(), out.error.c_str());
  std::printf("  time loop: CPU %.2f s (real-time factor %.1f x), wall %.2f s (%.1f x), load average %.2f\n", cpu,
              s.time() / cpu, wall, s.time() / wall, load[0]);
  std::printf("  %ld steps, %.3f Newton iterations per step, %.1f us CPU per step\n", s.steps(),
              static_cast<double>(s.total_iterations()) / static_cast<double>(s.steps()),
              1e6 * cpu / static_cast<double>(s.steps()));
  if (!couplings.empty()) {
    // Line work per step (sums over the lines): trials, residual assemblies, tangents, band solves.
    lines::LineDynamics::WorkCounters w;
    long it = 0, fac = 0;
    for (const sim::LineCoupling* lc : couplings) {
      const auto& k = lc->dynamics().work_counters();
      w.trials += k.trials, w.assemblies += k.assemblies, w.tangents += k.tangents, w.solves += k.solves;
      it += lc->dynamics().total_iterations();
      fac += lc->dynamics().factorisations();
    }
    const double per = 1.0 / (static_cast<double>(s.steps()) * static_cast<double>(couplings.size()));
    std::printf("  per line and step: %.2f trials, %.2f Newton iterations, %.2f assemblies, %.3f tangents, %.3f "
                "factorisations, %.2f band solves\n",
                per * static_cast<double>(w.trials), per * static_cast<double>(it), per * static_cast<double>(w.assemblies),
                per * static_cast<double>(w.tangents), per * static_cast<double>(fac), per * static_cast<double>(w.solves));
  }
  double max_sway = 0.0, max_yaw = 0.0;
  for (size_t k = 0; k < out.t.size(); ++k) max_sway = std::max(max_sway, std::abs(out.sway[k])), max_yaw = std::max(max_yaw, std::abs(out.yaw[k]));
  std::printf("  max |surge| %.3f m, max |sway| %.3g m, max |yaw| %.3g deg, final offset (%.3f, %.3f, %.3f) m\n", max_surge,
              max_sway, max_yaw, s.body(0).displacement[0], s.body(0).displacement[1], s.body(0).displacement[2]);
  return out;
}

/// Max and RMS of the difference of two channels at the coarse instants (fine: every other sample),
/// relative to the coarse channel's range, after the ramp (t > 100 s).
void compare(const char* name, const std::vector<double>& t, const std::vector<double>& coarse,
             const std::vector<double>& fine) {
  double lo = 1e300, hi = -1e300, mx = 0.0, ss = 0.0;
  size_t n = 0;
  for (size_t k = 0; k < coarse.size() && 2 * k + 1 < fine.size(); ++k) {
    if (t[k] <= 100.0) continue;
    lo = std::min(lo, coarse[k]);
    hi = std::max(hi, coarse[k]);
    const double d = coarse[k] - fine[2 * k + 1];
    mx = std::max(mx, std::abs(d));
    ss += d * d;
    ++n;
  }
  const double range = hi - lo, rms = n ? std::sqrt(ss / static_cast<double>(n)) : 0.0;
  std::printf("  %-10s range %.4g, max |diff| %.4g (%.2f %% of range), RMS %.4g (%.3f %%)\n", name, range, mx,
              100.0 * mx / range, rms, 100.0 * rms / range);
}

}  // namespace

int main(int argc, char** argv) {
  RunOptions ro;
  bool accuracy = false;
  std::string series;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--duration") && i + 1 < argc) ro.duration = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--dt") && i + 1 < argc) ro.dt = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--sea-state") && i + 1 < argc) ro.sea = argv[++i];
    else if (!std::strcmp(argv[i], "--case") && i + 1 < argc) ro.hull = argv[++i];
    else if (!std::strcmp(argv[i], "--components") && i + 1 < argc) ro.components = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--series") && i + 1 < argc) series = argv[++i];
    else if (!std::strcmp(argv[i], "--no-lines")) ro.lines = false;
    else if (!std::strcmp(argv[i], "--accuracy")) accuracy = true;
    else if (!std::strcmp(argv[i], "--no-risers")) ro.risers = false;
    else if (!std::strcmp(argv[i], "--tensioner-risers")) ro.tensioners = true;
    else if (!std::strcmp(argv[i], "--line-waves")) ro.line_waves = true;
    else if (!std::strcmp(argv[i], "--no-line-current")) ro.line_current = false;
    else if (!std::strcmp(argv[i], "--set") && i + 1 < argc) ro.set.emplace_back(argv[++i]);
    else if (!std::strcmp(argv[i], "--riser-full-newton")) ro.riser_full_newton = true;
    else if (!std::strcmp(argv[i], "--riser-axial-damping") && i + 1 < argc) ro.riser_axial_damping = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--tolerance") && i + 1 < argc) ro.body_tolerance = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--line-tolerance") && i + 1 < argc) ro.line_tolerance = std::atof(argv[++i]);
  }
  if (ro.hull != "wamit" && ro.hull != "morison") {
    std::fprintf(stderr, "bench_sim_spar: --case must be wamit or morison\n");
    return 1;
  }
  const Series a = run(ro);
  if (!series.empty()) {
    std::ofstream f(series);
    f << "time,surge_m,sway_m,heave_m,roll_deg,pitch_deg,yaw_deg,tension_N,riser_1_tension_N\n";
    for (size_t k = 0; k < a.t.size(); ++k)
      f << a.t[k] << ',' << a.surge[k] << ',' << a.sway[k] << ',' << a.heave[k] << ',' << a.roll[k] << ',' << a.pitch[k]
        << ',' << a.yaw[k] << ',' << a.tension[k] << ',' << a.riser[k] << '\n';
  }
  if (!a.error.empty()) return 2;
  if (!accuracy) return 0;
  RunOptions half = ro;
  half.dt = 0.5 * ro.dt;
  const Series b = run(half);
  if (!b.error.empty()) return 2;
  std::printf("accuracy of dt %.3f s vs dt %.3f s (t > 100 s):\n", ro.dt, half.dt);
  compare("surge", a.t, a.surge, b.surge);
  compare("heave", a.t, a.heave, b.heave);
  compare("pitch", a.t, a.pitch, b.pitch);
  compare("tension", a.t, a.tension, b.tension);
  compare("riser_1", a.t, a.riser, b.riser);
  return 0;
}
