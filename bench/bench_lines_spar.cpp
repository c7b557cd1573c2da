// Line-dynamics benchmark (issue 4, Performance): the seed spar's 9 chain–wire–chain mooring lines
// (Yang 2009 table 4.2: fairlead chain 209.1 m, wire 1377.6 m, anchor chain 106.7 m; 3 + 14 + 3
// elements), water depth 914.4 m, anchors on the seabed at 1400 m radius, fairleads at 14.3 m radius
// and 60 m depth; headings in 3 groups of 3 (0°, 120°, 240° ± 5°: the dissertation does not give
// them). Every fairlead is driven by the same rigid-body motion, surge 5 sin(2πt/100) m + heave
// 2 sin(2πt/15) m (C² ramp over the first 100 s), for 3 hours; the fairlead tensions are output
// every 0.05 s (cubic interpolation between steps when dt > 0.05 s).
//
// Prints the wall time of the time loop (one core), the real-time factor of all 9 lines together,
// Newton iterations and factorisations per step, and the tension accuracy against a run with dt/4
// over a shorter window: max and RMS fairlead-tension difference relative to the tension range.
//
// usage: bench_lines_spar [--dt S] [--duration S] [--ref-window S] [--tol X] [--full-newton]
//                         [--zeta X] [--csv FILE]   (--benchmark_* options are ignored)
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "coral/lines/line_dynamics.hpp"

using namespace coral;
using namespace coral::lines;

namespace {

struct Options {
  double dt = 0.2, duration = 10800.0, ref_window = 600.0, tol = 1e-5, zeta = 0.0;
  bool reuse = true;
  std::string csv;
};

constexpr double kDepth = 914.4, kOut = 0.05, kRamp = 100.0;

LineModel spar_line(double heading_deg) {
  LineModel m;
  const double rho = 1025.0;
  LineType chain, wire;
  chain.name = "chain";
  chain.diameter = 0.146;
  chain.mass_per_length = 445.8;
  chain.displaced_area = (445.8 - 385.3) / rho;  // W_dry − W_wet = ρ A_e
  chain.ea = 8.05e8;
  chain.cd = 2.4;
  chain.ca = 1.1;  // C_i = 1 + C_a = 2.1
  chain.cd_axial = 0.4;
  wire.name = "wire";
  wire.diameter = 0.133;
  wire.mass_per_length = 88.6;
  wire.displaced_area = (88.6 - 80.1) / rho;
  wire.ea = 1.64e9;
  wire.cd = 1.3;
  wire.ca = 1.0;  // C_i = 2
  wire.cd_axial = 0.1;
  m.types = {chain, wire};
  m.name = "line_" + std::to_string(static_cast<int>(std::lround(heading_deg)));
  // End A anchor, end B fairlead.
  m.segments = {{0, 106.7, 3}, {1, 1377.6, 14}, {0, 209.1, 3}};
  const double h = heading_deg * kPi / 180.0;
  const Vec3 dir(std::cos(h), std::sin(h), 0.0);
  m.end_a = {LineEnd::Kind::kPinned, Vec3(1400.0 * dir.x(), 1400.0 * dir.y(), -kDepth), Vec3::UnitZ(), "anchor"};
  m.end_b = {LineEnd::Kind::kPinned, Vec3(14.3 * dir.x(), 14.3 * dir.y(), -60.0), Vec3::UnitZ(), "fairlead"};
  m.seabed.enabled = true;
  m.seabed.depth = kDepth;
  m.seabed.stiffness = 1e5;   // [N/m²]: 4 cm penetration under the chain's wet weight
  m.seabed.damping = 1.5e4;   // [N s/m²]: about critical for the chain on that spring
  m.build();
  return m;
}

/// CPU time of the calling thread [s] (the wall time is noisy on a shared machine).
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// C² smoothstep and its derivatives.
void ramp(double t, double& s, double& s1, double& s2) {
  const double x = t / kRamp;
  if (x >= 1.0) {
    s = 1.0, s1 = 0.0, s2 = 0.0;
    return;
  }
  if (x <= 0.0) {
    s = 0.0, s1 = 0.0, s2 = 0.0;
    return;
  }
  s = x * x * x * (10.0 + x * (-15.0 + 6.0 * x));
  s1 = 30.0 * x * x * (1.0 - x) * (1.0 - x) / kRamp;
  s2 = 60.0 * x * (1.0 - x) * (1.0 - 2.0 * x) / (kRamp * kRamp);
}

/// Fairlead displacement, velocity, acceleration of the rigid-body motion.
void motion(double t, Vec3& d, Vec3& v, Vec3& a) {
  const double w1 = 2.0 * kPi / 100.0, w2 = 2.0 * kPi / 15.0;
  const Vec3 f(5.0 * std::sin(w1 * t), 0.0, 2.0 * std::sin(w2 * t));
  const Vec3 f1(5.0 * w1 * std::cos(w1 * t), 0.0, 2.0 * w2 * std::cos(w2 * t));
  const Vec3 f2(-5.0 * w1 * w1 * std::sin(w1 * t), 0.0, -2.0 * w2 * w2 * std::sin(w2 * t));
  double s, s1, s2;
  ramp(t, s, s1, s2);
  d = s * f;
  v = s1 * f + s * f1;
  a = s2 * f + 2.0 * s1 * f1 + s * f2;
}

struct RunResult {
  std::vector<std::vector<double>> tension;  ///< [line][output sample] fairlead tension [N]
  double seconds = 0.0, cpu_seconds = 0.0;  ///< wall time, CPU time of this thread
  long steps = 0, iterations = 0, factorisations = 0;
};

/// Runs all lines from t = 0 to `duration`, fairlead tension at every kOut.
RunResult run(const std::vector<LineModel>& lines, const std::vector<StaticSolution>& statics, double dt,
              double duration, const Options& o) {
  DynamicOptions opt;
  opt.dt = dt;
  opt.tolerance = o.tol;
  opt.reuse_tangent = o.reuse;
  opt.axial_damping_ratio = o.zeta;
  std::vector<std::unique_ptr<LineDynamics>> dyn;
  for (size_t i = 0; i < lines.size(); ++i) dyn.push_back(std::make_unique<LineDynamics>(lines[i], statics[i].y, opt));
  const long steps = std::lround(duration / dt);
  const long outputs = std::lround(duration / kOut) + 1;
  RunResult r;
  r.tension.assign(lines.size(), std::vector<double>(static_cast<size_t>(outputs), 0.0));
  // Tension history of the last 4 steps per line for cubic (Lagrange) output interpolation.
  std::vector<std::array<double, 4>> hist(lines.size());
  for (size_t i = 0; i < lines.size(); ++i) hist[i].fill(dyn[i]->end_b().tension);
  long next_out = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = thread_cpu_seconds();
  Vec3 d, v, a;
  for (long k = 1; k <= steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    motion(t, d, v, a);
    for (size_t i = 0; i < lines.size(); ++i) {
      LineDynamics& L = *dyn[i];
      L.set_end_target(LineDynamics::End::kB, lines[i].end_b.position + d, v, a);
      L.trial();
      L.commit();
      auto& h = hist[i];
      h[0] = h[1], h[1] = h[2], h[2] = h[3], h[3] = L.end_b().tension;
    }
    // Outputs in (t − dt, t]: cubic through t−3dt..t (exact at the step times; the last interval
    // uses the backward stencil, so no future step is needed — the way a running simulation writes).
    while (next_out < outputs && static_cast<double>(next_out) * kOut <= t + 1e-9) {
      const double x = (static_cast<double>(next_out) * kOut - t) / dt + 3.0;  // node coordinate 0..3
      const double l0 = -(x - 1) * (x - 2) * (x - 3) / 6.0, l1 = x * (x - 2) * (x - 3) / 2.0,
                   l2 = -x * (x - 1) * (x - 3) / 2.0, l3 = x * (x - 1) * (x - 2) / 6.0;
      for (size_t i = 0; i < lines.size(); ++i) {
        const auto& h = hist[i];
        r.tension[i][static_cast<size_t>(next_out)] =
            k < 3 ? h[3] + (x - 3.0) * (h[3] - h[2]) : l0 * h[0] + l1 * h[1] + l2 * h[2] + l3 * h[3];
      }
      ++next_out;
    }
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.cpu_seconds = thread_cpu_seconds() - c0;
  r.steps = steps;
  for (const auto& L : dyn) {
    r.iterations += L->total_iterations();
    r.factorisations += L->factorisations();
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> double {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "missing value after %s\n", a.c_str());
        std::exit(2);
      }
      return std::atof(argv[++i]);
    };
    if (a == "--dt") o.dt = next();
    else if (a == "--duration") o.duration = next();
    else if (a == "--ref-window") o.ref_window = next();
    else if (a == "--tol") o.tol = next();
    else if (a == "--zeta") o.zeta = next();
    else if (a == "--full-newton") o.reuse = false;
    else if (a == "--csv" && i + 1 < argc) o.csv = argv[++i];
    else if (a.rfind("--benchmark", 0) == 0) continue;
    else {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      return 2;
    }
  }
  std::vector<LineModel> lines;
  for (double g : {0.0, 120.0, 240.0})
    for (double s : {-5.0, 0.0, 5.0}) lines.push_back(spar_line(g + s));
  std::vector<StaticSolution> statics;
  for (const LineModel& m : lines) statics.push_back(solve_statics(m));
  const StaticSolution& s0 = statics[1];
  std::printf("seed spar mooring: 9 lines x %d elements (%d unknowns each); static fairlead tension %.1f kN, "
              "anchor %.1f kN, laid length %.1f m\n",
              lines[0].element_count(), lines[0].unknown_count(), s0.end_b.tension / 1e3, s0.end_a.tension / 1e3,
              s0.laid_length);
  std::printf("options: dt %.4g s, tolerance %.1e, %s, axial damping ratio %.2f, outputs every %.2f s\n", o.dt, o.tol,
              o.reuse ? "modified Newton (tangent reuse)" : "full Newton", o.zeta, kOut);

  const RunResult main_run = run(lines, statics, o.dt, o.duration, o);
  std::printf("run: %.0f s simulated, %ld steps of %.4g s; wall %.2f s -> real-time factor %.0f x; CPU time %.2f s "
              "(one core) -> real-time factor %.0f x (9 lines together); CPU per line-step %.2f us; Newton "
              "iterations/step %.2f, factorisations/step %.3f\n",
              o.duration, main_run.steps, o.dt, main_run.seconds, o.duration / main_run.seconds, main_run.cpu_seconds,
              o.duration / main_run.cpu_seconds,
              1e6 * main_run.cpu_seconds / (9.0 * static_cast<double>(main_run.steps)),
              static_cast<double>(main_run.iterations) / (9.0 * static_cast<double>(main_run.steps)),
              static_cast<double>(main_run.factorisations) / (9.0 * static_cast<double>(main_run.steps)));
  if (!o.csv.empty()) {
    std::ofstream out(o.csv);
    out << "time_s";
    for (const LineModel& m : lines) out << "," << m.name << "_N";
    out << "\n";
    for (size_t k = 0; k < main_run.tension[0].size(); ++k) {
      out << static_cast<double>(k) * kOut;
      for (const auto& tl : main_run.tension) out << "," << tl[k];
      out << "\n";
    }
  }
  if (o.ref_window > 0.0) {
    const double win = std::min(o.ref_window, o.duration);
    const RunResult ref = run(lines, statics, o.dt / 4.0, win, o);
    const RunResult cur = run(lines, statics, o.dt, win, o);
    double worst_max = 0.0, worst_rms = 0.0, range_all = 0.0;
    for (size_t i = 0; i < lines.size(); ++i) {
      const auto& a = cur.tension[i];
      const auto& b = ref.tension[i];
      const auto [lo, hi] = std::minmax_element(b.begin(), b.end());
      const double range = *hi - *lo;
      double mx = 0.0, ss = 0.0;
      for (size_t k = 0; k < b.size(); ++k) {
        const double e = a[k] - b[k];
        mx = std::max(mx, std::abs(e));
        ss += e * e;
      }
      const double rms = std::sqrt(ss / static_cast<double>(b.size()));
      worst_max = std::max(worst_max, mx / range);
      worst_rms = std::max(worst_rms, rms / range);
      range_all = std::max(range_all, range);
    }
    std::printf("accuracy over 0..%.0f s vs dt/4 = %.4g s (outputs every %.2f s): fairlead tension range up to "
                "%.1f kN; worst line: max difference %.3f %%, RMS %.4f %% of its range\n",
                win, o.dt / 4.0, kOut, range_all / 1e3, 100.0 * worst_max, 100.0 * worst_rms);
  }
  return 0;
}
