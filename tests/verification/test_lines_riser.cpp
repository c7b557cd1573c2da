// Cantilevered vertical riser (clamped at the seabed, free top, neutrally buoyant) in a
// uniform current against small-deflection Euler–Bernoulli beam theory:
// tip deflection q L^4 / (8 EI), root moment q L^2 / 2, root shear q L, q = ½ ρ Cd D U².
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coral/lines/line_statics.hpp"

using namespace coral;
using namespace coral::lines;

namespace {

LineModel riser(int elements, double U) {
  LineModel m;
  m.name = "riser";
  LineType t;
  t.name = "pipe";
  t.diameter = 0.5;
  t.displaced_area = 0.25 * kPi * 0.25;
  t.mass_per_length = 1025.0 * t.displaced_area;  // wet weight 0: no axial force, a pure beam
  t.ea = 5e9;
  t.ei = 8e9;
  t.cd = 1.0;
  m.types = {t};
  m.segments = {{0, 100.0, elements}};
  m.end_a = {LineEnd::Kind::kClamped, Vec3(0, 0, -150), Vec3::UnitZ(), "clamped base"};
  m.end_b = {LineEnd::Kind::kFree, Vec3(0, 0, -50), Vec3::UnitZ(), "free top"};
  m.current.heading_rad = 0.0;
  m.current.depth = {0.0, 1000.0};
  m.current.speed = {U, U};
  m.build();
  return m;
}

}  // namespace

TEST(LinesRiser, CantileverUnderUniformCurrentMatchesBeamTheory) {
  const double U = 0.5, L = 100.0;
  const LineModel m0 = riser(1, U);
  const LineType& t = m0.types[0];
  const double q = 0.5 * 1025.0 * t.cd * t.diameter * U * U;
  const double tip = q * std::pow(L, 4) / (8 * t.ei), moment = q * L * L / 2, shear = q * L;
  std::printf("cantilever riser: q %.3f N/m, beam theory tip %.6f m, root moment %.1f N m, shear %.1f N\n", q, tip,
              moment, shear);
  std::printf("  elements  tip rel err  root moment rel err  shear rel err\n");
  double last_tip = 1, last_m = 1, last_s = 1;
  for (int n : {2, 4, 8, 16}) {
    const LineModel m = riser(n, U);
    const StaticSolution s = solve_statics(m);
    const Vec3 top = position_at(m, s.y, L);
    Vec3 r, a, b;
    double lam;
    element_interpolate(m, 0, s.y.data(), 0.0, &r, &a, &lam, &b);
    const double m_root = t.ei * b.norm();
    last_tip = std::abs(top.x() - tip) / tip;
    last_m = std::abs(m_root - moment) / moment;
    last_s = std::abs(s.end_a.force.x() - shear) / shear;  // the riser pushes its base downstream
    std::printf("  %8d  %11.3e  %19.3e  %13.3e\n", n, last_tip, last_m, last_s);
  }
  // Hermite elements are nodally exact for the linear beam; what remains is the geometric
  // nonlinearity (δ/L ~ 1e-3 -> ~1e-6) and the drag on the slightly inclined riser.
  EXPECT_LT(last_tip, 1e-3) << "tip deflection vs beam theory " << tip << " m";
  EXPECT_LT(last_m, 2e-2) << "root moment vs " << moment << " N m";
  EXPECT_LT(last_s, 1e-3) << "root shear vs " << shear << " N";
}
