// Line dynamics (Newmark average acceleration + Newton): prescribed end motion, static
// equilibrium held over long times, and the observed order of accuracy in dt.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "coral/lines/line_dynamics.hpp"

using namespace coral;
using namespace coral::lines;

namespace {

/// A hanging line in 100 m of water, anchor on the seabed, fairlead near the surface.
LineModel catenary_line(int elements, bool current) {
  LineModel m;
  m.name = "test";
  LineType t;
  t.name = "wire";
  t.diameter = 0.1;
  t.mass_per_length = 60.0;
  t.displaced_area = 0.25 * kPi * 0.01;
  t.ea = 5e8;
  t.cd = 1.2;
  t.ca = 1.0;
  t.cd_axial = 0.1;
  m.types = {t};
  m.segments = {{0, 200.0, elements}};
  m.end_a = {LineEnd::Kind::kPinned, Vec3(-120.0, 0.0, -100.0), Vec3::UnitZ(), "anchor"};
  m.end_b = {LineEnd::Kind::kPinned, Vec3(0.0, 0.0, -5.0), Vec3::UnitZ(), "fairlead"};
  m.seabed.enabled = true;
  m.seabed.depth = 100.0;
  m.seabed.stiffness = 1e4;
  m.seabed.damping = 1e3;
  if (current) {
    m.current.heading_rad = 0.3;
    m.current.depth = {0.0, 100.0};
    m.current.speed = {0.8, 0.2};
  }
  m.build();
  return m;
}

/// A line hanging free of the seabed (smooth problem for the order test).
LineModel suspended_line(int elements) {
  LineModel m = catenary_line(elements, false);
  m.end_a.position = Vec3(-80.0, 0.0, -90.0);
  m.seabed.enabled = false;
  m.segments = {{0, 140.0, elements}};
  m.build();
  return m;
}

}  // namespace

TEST(LineDynamics, EndMotionHarmonicAndSeries) {
  const EndMotion h = EndMotion::harmonic(Vec3(2.0, 0.0, 1.0), 10.0, 0.0);
  EXPECT_NEAR(h.displacement(2.5).x(), 2.0, 1e-12);
  EXPECT_NEAR(h.displacement(2.5).z(), 1.0, 1e-12);
  const EndMotion r = EndMotion::harmonic(Vec3(2.0, 0.0, 0.0), 10.0, 10.0);
  EXPECT_NEAR(r.displacement(0.0).x(), 0.0, 1e-15);
  EXPECT_NEAR(r.displacement(12.5).x(), 2.0, 1e-12);
  // Linear data: the natural spline is exact; held outside the record.
  const EndMotion s = EndMotion::series({0.0, 1.0, 3.0}, {Vec3(0, 0, 0), Vec3(1, 0, 2), Vec3(3, 0, 6)});
  EXPECT_NEAR(s.displacement(0.5).x(), 0.5, 1e-14);
  EXPECT_NEAR(s.displacement(2.0).z(), 4.0, 1e-14);
  EXPECT_NEAR(s.displacement(9.0).z(), 6.0, 1e-14);
  // Sampled sine (0.1 s, 10 s period): spline displacement, velocity and acceleration vs exact.
  std::vector<double> ts;
  std::vector<Vec3> ds;
  const double w = 2.0 * kPi / 10.0;
  for (int i = 0; i <= 200; ++i) {
    ts.push_back(-10.0 + 0.1 * i);
    ds.emplace_back(0.0, 0.0, 2.0 * std::sin(w * ts.back()));
  }
  const EndMotion sp = EndMotion::series(ts, ds);
  Vec3 d, v, a;
  for (double t : {-2.05, 0.33, 4.71}) {
    ASSERT_TRUE(sp.kinematics(t, d, v, a));
    EXPECT_NEAR(d.z(), 2.0 * std::sin(w * t), 1e-6) << "t = " << t;
    EXPECT_NEAR(v.z(), 2.0 * w * std::cos(w * t), 1e-5) << "t = " << t;
    EXPECT_NEAR(a.z(), -2.0 * w * w * std::sin(w * t), 3e-4) << "t = " << t;
  }
  EXPECT_THROW(EndMotion::series({0.0, 0.0}, {Vec3::Zero(), Vec3::Zero()}), InputError);
}

TEST(LineDynamics, HeldStillForOneHourKeepsTheStaticSolution) {
  // Seabed contact, current drag on the line at rest, seabed damping: all dynamic terms present,
  // the static solution must be a fixed point of the integrator.
  const LineModel m = catenary_line(20, true);
  DynamicOptions opt;
  opt.dt = 0.2;
  opt.min_iterations = 1;  // a Newton correction every step: round-off may accumulate
  const auto t0 = std::chrono::steady_clock::now();
  const TensionHistory h = simulate(m, EndMotion::harmonic(Vec3::Zero(), 10.0, 0.0), 0.0, 3600.0, opt, 100);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  double drift_top = 0.0, drift_bottom = 0.0;
  for (size_t k = 0; k < h.time.size(); ++k) {
    drift_top = std::max(drift_top, std::abs(h.top[k] - h.statics.end_b.tension) / h.statics.end_b.tension);
    drift_bottom = std::max(drift_bottom, std::abs(h.bottom[k] - h.statics.end_a.tension) / h.statics.end_a.tension);
  }
  std::printf("held 1 h (18000 steps of 0.2 s, %d Newton iterations, %.2f s): static top %.3f kN, bottom %.3f kN, "
              "max relative drift top %.2e bottom %.2e\n",
              h.iterations, secs, h.statics.end_b.tension / 1e3, h.statics.end_a.tension / 1e3, drift_top, drift_bottom);
  EXPECT_NEAR(h.time.back(), 3600.0, 1e-6);
  EXPECT_LT(drift_top, 1e-6) << "top tension drift (expected < 1e-6 relative)";
  EXPECT_LT(drift_bottom, 1e-6) << "bottom tension drift (expected < 1e-6 relative)";
}

TEST(LineDynamics, ObservedOrderIsTwoInDt) {
  // Harmonic surge + heave of the fairlead (C² ramp over one period), 6 s; errors of the top
  // tension history at the common 0.04 s grid against dt/8. EA = 5e7 N puts the first axial mode
  // at ≈ 0.3 s, resolved by these steps. With EA = 5e8 N (axial period ≈ 0.1 s, not resolved by
  // dt = 0.04 s) the undamped trapezoidal rule leaves step-dependent axial ringing in the tension and
  // the observed order drops to ≈ 0.8–1.7 over this dt range (measured; see doc/line-dynamics-draft.md).
  LineModel m = suspended_line(10);
  m.types[0].ea = 5e7;
  m.build();
  const EndMotion motion = EndMotion::harmonic(Vec3(3.0, 0.0, 1.6), 8.0, 8.0);
  const double T = 6.0, dt0 = 0.04;
  std::vector<TensionHistory> runs;
  for (int k = 0; k < 4; ++k) {
    DynamicOptions opt;
    opt.dt = dt0 / (1 << k);
    opt.tolerance = 1e-10;
    runs.push_back(simulate(m, motion, 0.0, T, opt, 1 << k));
  }
  const TensionHistory& ref = runs.back();
  double range = 0.0;
  for (double v : ref.top) range = std::max(range, std::abs(v - ref.top.front()));
  std::vector<double> err;
  for (int k = 0; k < 3; ++k) {
    ASSERT_EQ(runs[static_cast<size_t>(k)].top.size(), ref.top.size());
    double e = 0.0;
    for (size_t i = 0; i < ref.top.size(); ++i) e = std::max(e, std::abs(runs[static_cast<size_t>(k)].top[i] - ref.top[i]));
    err.push_back(e);
  }
  const double p1 = std::log2(err[0] / err[1]), p2 = std::log2(err[1] / err[2]);
  // Against the dt/8 reference an exact order-2 error C h² gives ratios (1 − 1/64)/(1/4 − 1/64) = 4.2
  // (log2: 2.07) and (1/4 − 1/64)/(1/16 − 1/64) = 5 (log2: 2.32).
  std::printf("order test: tension variation %.1f kN; max error dt=%.3f: %.4e N, dt/2: %.4e N, dt/4: %.4e N; "
              "observed order %.2f, %.2f\n",
              range / 1e3, dt0, err[0], err[1], err[2], p1, p2);
  EXPECT_GT(range, 1e3);
  EXPECT_NEAR(p1, 2.07, 0.3) << "observed order (dt, dt/2), exact order 2 gives 2.07";
  EXPECT_NEAR(p2, 2.32, 0.35) << "observed order (dt/2, dt/4), exact order 2 gives 2.32";
}
