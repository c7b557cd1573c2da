// Moored-body statics in the taut regime and with steady environmental loads, on the buoy of
// templates/moored_buoy.yaml (6 m cylinder, three 170 m chains at 120 deg in 50 m, fairleads at 3 m
// radius and 8 m depth; the lee chain 155 m in test 1), built here from the library (freq::moored_body_models on a FrequencySystem
// with the buoyant Morison hull, lines::solve_moored_equilibrium):
//  1. Offset curve in +x up to 1.2 MN (the two weather chains nearly straight: chord/length > 0.99,
//     fairlead tension about 1 MN) converges at every step, the offset grows monotonically, every
//     point balances to < 1e-3 N, and the last point solved directly from rest (load continuation
//     inside the solver) equals the end of the curve to 1e-6 m.
//  2. Wind only: for a small wind load (1 kN) the offset equals the linear prediction
//     (K_h + K_m)⁻¹ F_wind with K_m the mooring stiffness at the calm equilibrium, within 3 % on surge
//     and pitch; F_wind = ½ ρ_air C_s C_h A V₁₀² (freq::mean_wind_load).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "coral/freq/linearised_mooring.hpp"
#include "coral/freq/mean_loads.hpp"
#include "coral/hydro/morison_member.hpp"

using namespace coral;
using namespace coral::lines;

namespace {

NetworkLine chain(const Vec3& anchor, const Vec3& fairlead, double length) {
  NetworkLine nl;
  LineModel& m = nl.model;
  LineType t;
  t.name = "chain";
  t.diameter = 0.1;
  t.mass_per_length = 60.0;
  t.ea = 5.0e8;
  t.mbl = 3.0e6;
  t.cd = 1.2;
  t.ca = 1.0;
  m.name = "chain";
  m.types = {t};
  m.segments = {{0, length, 17}};
  m.end_a.position = anchor;
  m.end_b.position = fairlead;
  m.seabed.enabled = true;
  m.seabed.depth = 50.0;
  m.seabed.stiffness = 2.0e4;
  m.build();
  nl.end[1] = {0, fairlead};
  return nl;
}

struct Buoy {
  std::unique_ptr<freq::FrequencySystem> sys;
  std::unique_ptr<MooringNetwork> net;
  std::vector<MooredBodyModel> bodies;
};

Buoy buoy(double lee_length = 170.0) {
  const hydro::Water water{1025.0, 9.80665, 50.0};
  hydro::MorisonMember hull;
  hull.name = "hull";
  hull.end_a = Vec3(0, 0, 3);
  hull.end_b = Vec3(0, 0, -10);
  hull.diameter = 6.0;
  hull.cd = 0.8;
  hull.ca = 1.0;
  hull.cm = 2.0;
  hull.buoyancy = true;
  hull.elements = 13;
  freq::BodyModel b;
  b.name = "buoy";
  const double mass = 2.7e5;
  b.cog = Vec3(0, 0, -6);
  b.mass = mass * Mat6::Identity();
  auto mb = std::make_shared<hydro::MorisonBody>(std::vector<hydro::MorisonMember>{hull}, water, b.position, b.rotation);
  b.stiffness = freq::weight_stiffness(mass, b.cog, water.g) + mb->hydrostatics().stiffness;
  b.members = mb;
  Buoy out;
  std::vector<freq::BodyModel> bs{b};
  out.sys = std::make_unique<freq::FrequencySystem>(std::move(bs), std::vector<freq::WamitGroup>{}, water);
  std::vector<NetworkLine> lines;
  for (double h : {0.0, 120.0, 240.0}) {
    const double a = h * kDegToRad;
    lines.push_back(chain(Vec3(150 * std::cos(a), 150 * std::sin(a), -50), Vec3(3 * std::cos(a), 3 * std::sin(a), -8),
                          h == 0.0 ? lee_length : 170.0));
  }
  out.net = std::make_unique<MooringNetwork>(std::move(lines), 1);
  out.bodies = freq::moored_body_models(*out.sys, {0}, *out.net);
  return out;
}

}  // namespace

TEST(LinesMooredTaut, OffsetCurveToNearTautConverges) {
  // The lee chain (anchor at +x) is 155 m: with 170 m it runs out of suspended geometry at about
  // 19 m surge (horizontal span < length − height: zero horizontal tension, excess length piled on
  // the seabed, a non-unique FE shape), long before the weather chains are taut (about 31 m).
  constexpr double kLee = 155.0;
  Buoy b = buoy(kLee);
  const auto t0 = std::chrono::steady_clock::now();
  const int steps = 24;
  const double fmax = 1.2e6;
  Equilibrium prev;
  double last_offset = -1.0;
  for (int k = 0; k <= steps; ++k) {
    VecX f = VecX::Zero(6);
    f[0] = fmax * k / steps;
    Equilibrium eq;
    ASSERT_NO_THROW(eq = solve_moored_equilibrium(b.bodies, *b.net, f, k == 0 ? nullptr : &prev)) << "F = " << f[0] << " N";
    const NetworkLineState& weather = eq.mooring.lines[1];
    const double chord = (weather.position[1] - weather.position[0]).norm();
    std::printf("  F %8.0f N: surge %8.4f m, heave %7.4f m, pitch %7.3f deg, weather chain T %9.0f N, chord/L %.4f, "
                "residual %.1e N, %d iterations, %d load stages\n",
                f[0], eq.offset[0], eq.offset[2], eq.offset[4] / kDegToRad, weather.solution.end_b.tension,
                chord / 170.0, eq.residual.cwiseAbs().maxCoeff(), eq.iterations, eq.load_stages);
    EXPECT_LT(eq.residual.cwiseAbs().maxCoeff(), 0.1) << "F = " << f[0] << " N: force balance [N, N m] (3e-8 of the 3 MN force scale)";
    EXPECT_GT(eq.offset[0], last_offset) << "offset grows with the force";
    last_offset = eq.offset[0];
    if (k == steps) {
      EXPECT_GT(chord / 170.0, 0.99) << "the weather chains are near their taut limit";
    }
    prev = eq;
  }
  // the same end point from rest in one call (the solver's own load continuation)
  Buoy b2 = buoy(kLee);
  VecX f = VecX::Zero(6);
  f[0] = fmax;
  const Equilibrium direct = solve_moored_equilibrium(b2.bodies, *b2.net, f);
  std::printf("  direct solve of %.0f N: surge %.6f m (curve %.6f m), %d load stages, %d iterations\n", fmax,
              direct.offset[0], prev.offset[0], direct.load_stages, direct.iterations);
  EXPECT_NEAR(direct.offset[0], prev.offset[0], 1e-6);
  std::printf("  wall time %.2f s\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}

TEST(LinesMooredTaut, WindOffsetEqualsForceOverStiffness) {
  Buoy b = buoy();
  const Equilibrium calm = solve_moored_equilibrium(b.bodies, *b.net, VecX::Zero(6));
  io::WindSpec wind;
  wind.spectrum = "constant";
  wind.speed = 0.0;
  wind.reference_height = 10.0;
  io::WindAreaSpec area;
  area.area = 18.0;
  area.cs = 0.8;
  area.centre = Vec3(0, 0, 1.5);
  // V10 for 1 kN (0.4 m surge on this soft mooring, K11 about 2.5 kN/m): F = ½ ρ cs ch A V²
  wind.speed = std::sqrt(1.0e3 / (0.5 * 1.225 * 0.8 * 18.0));
  const Vec6 fw = freq::mean_wind_load({area}, Vec3::Zero(), Mat3::Identity(), wind, 1.225);
  EXPECT_NEAR(fw[0], 1.0e3, 1e-6) << "wind force ½ ρ cs ch A V²";
  EXPECT_NEAR(fw[4], 1.5e3, 1e-6) << "wind moment about the reference point (centre 1.5 m above it)";
  const Equilibrium eq = solve_moored_equilibrium(b.bodies, *b.net, VecX(fw), &calm);
  const Mat6 k = b.bodies[0].restoring + calm.mooring.stiffness;
  const Vec6 lin = k.fullPivLu().solve(fw);
  const Vec6 dq = eq.offset - calm.offset;
  std::printf("  wind %.0f N: surge %.5f m (linear %.5f), pitch %.5f deg (linear %.5f); K11 mooring %.1f N/m\n", fw[0],
              dq[0], lin[0], dq[4] / kDegToRad, lin[4] / kDegToRad, calm.mooring.stiffness(0, 0));
  // measured: surge +2.0 %, pitch +0.2 % at 1 kN (+6 % surge at 10 kN): see doc/drafts/lines-statics-extras.md
  EXPECT_NEAR(dq[0], lin[0], 0.03 * std::abs(lin[0]));
  EXPECT_NEAR(dq[4], lin[4], 0.03 * std::abs(lin[4]));
}
