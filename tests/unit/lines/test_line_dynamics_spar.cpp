// Smoke version of bench/bench_lines_spar.cpp: one chain–wire–chain line of the seed spar mooring
// (Yang 2009 table 4.2, 3 + 14 + 3 elements, 914.4 m depth) driven by surge 5 sin(2πt/100) m +
// heave 2 sin(2πt/15) m (C² ramp over 100 s) for 150 s at dt = 0.2 s with the modified Newton;
// the fairlead tension against dt/4 and the Newton work per step.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "coral/lines/line_dynamics.hpp"

using namespace coral;
using namespace coral::lines;

namespace {

LineModel spar_line() {
  LineModel m;
  m.name = "spar line";
  LineType chain, wire;
  chain.name = "chain";
  chain.diameter = 0.146;
  chain.mass_per_length = 445.8;
  chain.displaced_area = (445.8 - 385.3) / 1025.0;
  chain.ea = 8.05e8;
  chain.cd = 2.4;
  chain.ca = 1.1;
  chain.cd_axial = 0.4;
  wire.name = "wire";
  wire.diameter = 0.133;
  wire.mass_per_length = 88.6;
  wire.displaced_area = (88.6 - 80.1) / 1025.0;
  wire.ea = 1.64e9;
  wire.cd = 1.3;
  wire.ca = 1.0;
  wire.cd_axial = 0.1;
  m.types = {chain, wire};
  m.segments = {{0, 106.7, 3}, {1, 1377.6, 14}, {0, 209.1, 3}};
  m.end_a = {LineEnd::Kind::kPinned, Vec3(1400.0, 0.0, -914.4), Vec3::UnitZ(), "anchor"};
  m.end_b = {LineEnd::Kind::kPinned, Vec3(14.3, 0.0, -60.0), Vec3::UnitZ(), "fairlead"};
  m.seabed.enabled = true;
  m.seabed.depth = 914.4;
  m.seabed.stiffness = 1e5;
  m.seabed.damping = 1.5e4;
  m.build();
  return m;
}

void motion(double t, Vec3& d, Vec3& v, Vec3& a) {
  const double w1 = 2.0 * kPi / 100.0, w2 = 2.0 * kPi / 15.0, T = 100.0, x = std::min(t / T, 1.0);
  const double s = x * x * x * (10.0 + x * (-15.0 + 6.0 * x));
  const double s1 = x < 1.0 ? 30.0 * x * x * (1.0 - x) * (1.0 - x) / T : 0.0;
  const double s2 = x < 1.0 ? 60.0 * x * (1.0 - x) * (1.0 - 2.0 * x) / (T * T) : 0.0;
  const Vec3 f(5.0 * std::sin(w1 * t), 0.0, 2.0 * std::sin(w2 * t));
  const Vec3 f1(5.0 * w1 * std::cos(w1 * t), 0.0, 2.0 * w2 * std::cos(w2 * t));
  const Vec3 f2(-5.0 * w1 * w1 * std::sin(w1 * t), 0.0, -2.0 * w2 * w2 * std::sin(w2 * t));
  d = s * f;
  v = s1 * f + s * f1;
  a = s2 * f + 2.0 * s1 * f1 + s * f2;
}

/// Fairlead tension every 0.2 s.
std::vector<double> run(const LineModel& m, const VecX& y0, double dt, double duration, int* steps, int* iters) {
  DynamicOptions opt;
  opt.dt = dt;
  opt.tolerance = 1e-6;
  opt.reuse_tangent = true;
  LineDynamics dyn(m, y0, opt);
  const int every = static_cast<int>(std::lround(0.2 / dt));
  const int n = static_cast<int>(std::lround(duration / dt));
  std::vector<double> out{dyn.end_b().tension};
  Vec3 d, v, a;
  for (int k = 1; k <= n; ++k) {
    motion(k * dt, d, v, a);
    dyn.set_end_target(LineDynamics::End::kB, m.end_b.position + d, v, a);
    dyn.trial();
    dyn.commit();
    if (k % every == 0) out.push_back(dyn.end_b().tension);
  }
  *steps = n;
  *iters = dyn.total_iterations();
  return out;
}

}  // namespace

TEST(LineDynamicsSpar, SmokeRunAgainstQuarterStep) {
  const LineModel m = spar_line();
  const StaticSolution st = solve_statics(m);
  int steps = 0, iters = 0, steps_ref = 0, iters_ref = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<double> T = run(m, st.y, 0.2, 150.0, &steps, &iters);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::vector<double> R = run(m, st.y, 0.05, 150.0, &steps_ref, &iters_ref);
  ASSERT_EQ(T.size(), R.size());
  double lo = 1e300, hi = -1e300, err = 0.0;
  for (size_t k = 0; k < R.size(); ++k) {
    lo = std::min(lo, R[k]);
    hi = std::max(hi, R[k]);
    err = std::max(err, std::abs(T[k] - R[k]));
  }
  std::printf("spar line, 150 s: static fairlead tension %.1f kN, range %.1f kN; dt 0.2 s vs 0.05 s: max difference "
              "%.2f %% of the range; %.2f Newton iterations per step; %.3f s wall for %d steps\n",
              st.end_b.tension / 1e3, (hi - lo) / 1e3, 100.0 * err / (hi - lo), double(iters) / steps, secs, steps);
  EXPECT_GT(hi - lo, 50e3) << "the motion must move the tension";
  EXPECT_LT(err, 0.03 * (hi - lo)) << "dt = 0.2 s against dt = 0.05 s";
  EXPECT_LT(double(iters) / steps, 4.0) << "Newton iterations per step";
}
