// Morison members (hydro/morison_member.hpp) against closed forms: hydrostatics of surface-piercing
// vertical and inclined cylinders and of a rectangular column, added mass, long-wave inertia
// excitation vs the analytic depth integral of the Airy acceleration, keel-face Froude–Krylov
// pressure in finite depth, end-plate added mass and excitation, and a member above water.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coral/env/airy.hpp"
#include "coral/hydro/morison_member.hpp"

using namespace coral;
using namespace coral::hydro;

namespace {

const Water kWater{1025.0, 9.81, 100.0};
const double kRg = kWater.rho * kWater.g;

MorisonMember vertical_cylinder(double d, double draft, double freeboard, int elements, Vec3 at = Vec3::Zero()) {
  MorisonMember m;
  m.name = "column";
  m.end_a = at + Vec3(0, 0, freeboard);
  m.end_b = at + Vec3(0, 0, -draft);
  m.diameter = d;
  m.ca = 1.0;
  m.cm = 2.0;
  m.cd = 0.8;
  m.buoyancy = true;
  m.elements = elements;
  return m;
}

void expect_rel(double actual, double expected, double tol, const std::string& what) {
  EXPECT_NEAR(actual, expected, tol * std::abs(expected)) << what << ": expected " << expected << ", actual " << actual;
}

}  // namespace

TEST(MorisonMember, VerticalCylinderHydrostaticsExact) {
  const double d = 8.0, t = 20.0, a = kPi * d * d / 4.0, i = kPi * std::pow(d, 4) / 64.0;
  const MorisonBody body({vertical_cylinder(d, t, 10.0, 30)}, kWater, Vec3::Zero(), Mat3::Identity());
  const MemberHydrostatics& h = body.hydrostatics();
  const double v = a * t, zb = -t / 2.0;
  expect_rel(h.volume, v, 1e-14, "volume");
  EXPECT_NEAR((h.centre_of_buoyancy - Vec3(0, 0, zb)).norm(), 0.0, 1e-12) << "centre of buoyancy";
  expect_rel(h.waterplane_area, a, 1e-14, "waterplane area");
  expect_rel(h.stiffness(2, 2), kRg * a, 1e-14, "C33 = rho g A_wp");
  expect_rel(h.stiffness(3, 3), kRg * (i + v * zb), 1e-13, "C44 = rho g (pi D^4/64 + V z_b)");
  expect_rel(h.stiffness(4, 4), kRg * (i + v * zb), 1e-13, "C55");
  Mat6 rest = h.stiffness;
  rest(2, 2) = rest(3, 3) = rest(4, 4) = 0.0;
  EXPECT_LE(rest.cwiseAbs().maxCoeff(), 1e-9 * kRg * a) << "other entries of C\n" << h.stiffness;
  std::printf("vertical cylinder D 8 m, draft 20 m: V %.6f (exact %.6f) m^3, C33 %.6e (exact %.6e), C44 %.6e (exact %.6e)\n",
              h.volume, v, h.stiffness(2, 2), kRg * a, h.stiffness(3, 3), kRg * (i + v * zb));
}

TEST(MorisonMember, OffAxisColumnWaterplaneCouplings) {
  const double d = 4.0, t = 12.0, x = 6.0, y = -4.0, a = kPi * d * d / 4.0, i = kPi * std::pow(d, 4) / 64.0;
  const MorisonBody body({vertical_cylinder(d, t, 5.0, 12, Vec3(x, y, 0))}, kWater, Vec3(100, 50, 0),
                         Mat3::Identity());
  const Mat6& c = body.hydrostatics().stiffness;
  const double v = a * t, zb = -t / 2;
  expect_rel(c(2, 3), kRg * a * y, 1e-13, "C34 = rho g int y dA");
  expect_rel(c(2, 4), -kRg * a * x, 1e-13, "C35 = -rho g int x dA");
  expect_rel(c(3, 3), kRg * (i + a * y * y + v * zb), 1e-13, "C44");
  expect_rel(c(4, 4), kRg * (i + a * x * x + v * zb), 1e-13, "C55");
  expect_rel(c(3, 4), -kRg * a * x * y, 1e-13, "C45");
  expect_rel(c(3, 5), -kRg * v * x, 1e-13, "C46 = -rho g V x_b");
  expect_rel(c(4, 5), -kRg * v * y, 1e-13, "C56 = -rho g V y_b");
}

TEST(MorisonMember, VerticalCylinderAddedMass) {
  const double d = 8.0, t = 20.0, a = kPi * d * d / 4.0;
  const MorisonBody body({vertical_cylinder(d, t, 10.0, 30)}, kWater, Vec3::Zero(), Mat3::Identity());
  ASSERT_EQ(body.strips().size(), 20u) << "30 elements over 30 m, 20 m submerged";
  const Mat6& m = body.added_mass();
  const double rca = kWater.rho * 1.0 * a;
  expect_rel(m(0, 0), rca * t, 1e-13, "A11 = rho ca A T");
  expect_rel(m(1, 1), rca * t, 1e-13, "A22");
  expect_rel(m(0, 4), -rca * t * t / 2.0, 1e-13, "A15 = rho ca A int z dz");
  expect_rel(m(4, 0), -rca * t * t / 2.0, 1e-13, "A51");
  expect_rel(m(1, 3), rca * t * t / 2.0, 1e-13, "A24");
  // A55 = rho ca A int z^2 dz by the midpoint rule: T^3/3 - T dl^2/12 exactly
  const double dl = 1.0;
  expect_rel(m(4, 4), rca * (t * t * t / 3.0 - t * dl * dl / 12.0), 1e-13, "A55 (midpoint rule)");
  EXPECT_EQ(m(2, 2), 0.0) << "no axial added mass";
}

TEST(MorisonMember, LongWaveHorizontalExcitationVsAnalyticIntegral) {
  const double d = 8.0, t = 20.0, a = kPi * d * d / 4.0, h = kWater.depth;
  const int n = 200;
  const MorisonBody body({vertical_cylinder(d, t, 0.5, n)}, kWater, Vec3::Zero(), Mat3::Identity());
  const double dl = t / static_cast<double>(body.strips().size());
  for (double w : {0.2, 0.4, 0.6}) {
    const double k = env::wave_number(w, h, kWater.g);
    // a_x = i omega^2 cosh k(z+h) / sinh kh at x = y = 0
    const double i1 = (std::sinh(k * h) - std::sinh(k * (h - t))) / k;
    const double iz = -std::cosh(k * h) / (k * k) + t * std::sinh(k * (h - t)) / k + std::cosh(k * (h - t)) / (k * k);
    const Complex f1 = Complex(0, 1) * kWater.rho * 2.0 * a * w * w * i1 / std::sinh(k * h);
    const Complex f5 = Complex(0, 1) * kWater.rho * 2.0 * a * w * w * iz / std::sinh(k * h);
    const Complex f3 = kRg * a * std::cosh(k * (h - t)) / std::cosh(k * h);  // keel face pressure
    const CVec6 f = body.inertia_excitation(w, 0.0);
    // midpoint-rule bounds (x2): dl^2/24 f''/f with f = cosh k(z+h) and f = z cosh k(z+h)
    const double tol = 2.0 * (k * dl) * (k * dl) / 24.0 + 1e-13;
    const double tol5 = 2.0 * dl * dl / 24.0 * (k * k + 4.0 * k / t) + 1e-13;
    const double e1 = std::abs(f(0) - f1) / std::abs(f1), e5 = std::abs(f(4) - f5) / std::abs(f5);
    const double e3 = std::abs(f(2) - f3) / std::abs(f3);
    std::printf("column D 8 m T 20 m, omega %.1f (kT %.3f): F1 %.8e vs %.8e (rel %.1e, tol %.1e), "
                "F5 rel %.1e (tol %.1e), F3 keel FK %.10e vs %.10e (rel %.1e)\n",
                w, k * t, std::abs(f(0)), std::abs(f1), e1, tol, e5, tol5, std::abs(f(2)), std::abs(f3), e3);
    EXPECT_LE(e1, tol) << "F1 at omega " << w << ": expected " << f1 << ", actual " << f(0);
    EXPECT_LE(e5, tol5) << "F5 at omega " << w << ": expected " << f5 << ", actual " << f(4);
    EXPECT_LE(e3, 1e-12) << "F3 at omega " << w << ": expected " << f3 << ", actual " << f(2);
    EXPECT_LE(std::abs(f(1)) + std::abs(f(3)) + std::abs(f(5)), 1e-9 * std::abs(f1)) << "sway/roll/yaw at heading 0";
  }
}

TEST(MorisonMember, InclinedMemberStripsAndWaterplane) {
  const double th = 20.0 * kDegToRad, d = 3.0, a = kPi * d * d / 4.0, i = kPi * std::pow(d, 4) / 64.0;
  const Vec3 t(std::sin(th), 0.0, -std::cos(th)), c(2.0, 0.0, 0.0);
  MorisonMember m;
  m.end_a = c - 8.0 * t;
  m.end_b = c + 25.0 * t;
  m.diameter = d;
  m.ca = 1.0;
  m.cd = 1.0;
  m.buoyancy = true;
  m.elements = 33;
  const MorisonBody body({m}, kWater, Vec3::Zero(), Mat3::Identity());
  ASSERT_EQ(body.strips().size(), 25u);
  double len = 0.0;
  for (size_t k = 0; k < body.strips().size(); ++k) {
    const MorisonStrip& s = body.strips()[k];
    len += s.dl;
    EXPECT_NEAR((s.x - (c + (k + 0.5) * t)).norm(), 0.0, 1e-12) << "strip centre " << k;
    EXPECT_NEAR((s.t - t).norm(), 0.0, 1e-15);
    EXPECT_NEAR((s.e1 - Vec3(std::cos(th), 0, std::sin(th))).norm(), 0.0, 1e-14) << "e1 = normal closest to x";
    EXPECT_NEAR((s.e1.cross(s.e2) - s.t).norm(), 0.0, 1e-14) << "right-handed (e1, e2, t)";
  }
  EXPECT_NEAR(len, 25.0, 1e-12);
  const MemberHydrostatics& h = body.hydrostatics();
  const double v = a * 25.0;
  const Vec3 b = c + 12.5 * t;
  expect_rel(h.volume, v, 1e-13, "volume");
  EXPECT_NEAR((h.centre_of_buoyancy - b).norm(), 0.0, 1e-12) << "centre of buoyancy on the axis";
  const double awp = a / std::cos(th);
  expect_rel(h.waterplane_area, awp, 1e-13, "elliptic waterplane A / cos");
  // ellipse with semi-axes R / cos (along x) and R: int x^2 dA = i / cos^3, int y^2 dA = i / cos
  const double sxx = awp * c.x() * c.x() + i / std::pow(std::cos(th), 3), syy = i / std::cos(th);
  std::printf("inclined cylinder 20 deg: C55 %.8e (ellipse %.8e), C44 %.8e (ellipse %.8e)\n", h.stiffness(4, 4),
              kRg * (sxx + v * b.z()), h.stiffness(3, 3), kRg * (syy + v * b.z()));
  expect_rel(h.stiffness(4, 4), kRg * (sxx + v * b.z()), 1e-12, "C55 of the inclined member");
  expect_rel(h.stiffness(3, 3), kRg * (syy + v * b.z()), 1e-12, "C44 of the inclined member");
  expect_rel(h.stiffness(2, 4), -kRg * awp * c.x(), 1e-13, "C35");
  expect_rel(h.stiffness(3, 5), -kRg * v * b.x(), 1e-13, "C46");
  // normal added mass rho ca A L (I - t t^T)
  const double ml = kWater.rho * a * 25.0;
  expect_rel(body.added_mass()(0, 0), ml * std::cos(th) * std::cos(th), 1e-13, "A11");
  expect_rel(body.added_mass()(2, 2), ml * std::sin(th) * std::sin(th), 1e-13, "A33");
  expect_rel(body.added_mass()(0, 2), ml * std::sin(th) * std::cos(th), 1e-13, "A13");
  expect_rel(body.added_mass()(1, 1), ml, 1e-13, "A22");
}

TEST(MorisonMember, RectangularMemberDragWidthsAndWaterplane) {
  MorisonMember m;
  m.end_a = Vec3(0, 0, 5);
  m.end_b = Vec3(0, 0, -15);
  m.width = 4.0;   // along e1 = body x
  m.height = 10.0; // along e2
  m.cd = 1.2;
  m.axial_cd = 0.3;
  m.buoyancy = true;
  m.elements = 20;
  EXPECT_EQ(m.drag_widths(), (std::pair<double, double>{10.0, 4.0}));
  const MorisonBody body({m}, kWater, Vec3::Zero(), Mat3::Identity());
  ASSERT_EQ(body.strips().size(), 15u);
  const MorisonStrip& s = body.strips()[0];
  EXPECT_NEAR((s.e1 - Vec3::UnitX()).norm(), 0.0, 1e-15);
  expect_rel(s.drag_e1, 0.5 * kWater.rho * 1.2 * 10.0, 1e-15, "flow along x meets the 10 m face");
  expect_rel(s.drag_e2, 0.5 * kWater.rho * 1.2 * 4.0, 1e-15, "flow along y meets the 4 m face");
  expect_rel(s.drag_axial, 0.5 * kWater.rho * 0.3 * 28.0, 1e-15, "axial drag on the perimeter");
  const MemberHydrostatics& h = body.hydrostatics();
  const double v = 40.0 * 15.0, zb = -7.5;
  expect_rel(h.stiffness(2, 2), kRg * 40.0, 1e-14, "C33");
  expect_rel(h.stiffness(4, 4), kRg * (10.0 * 64.0 / 12.0 + v * zb), 1e-13, "C55 = rho g (h w^3/12 + V z_b)");
  expect_rel(h.stiffness(3, 3), kRg * (4.0 * 1000.0 / 12.0 + v * zb), 1e-13, "C44 = rho g (w h^3/12 + V z_b)");
}

TEST(MorisonMember, EndPlateAddedMassAndExcitation) {
  MorisonMember m;
  m.end_a = Vec3(3, 0, -10);
  m.end_b = Vec3(3, 0, -30);
  m.diameter = 1.0;
  m.ca = 0.0;
  m.cm = 0.0;
  m.plate_area = 50.0;
  m.plate_ca = 0.8;
  m.plate_cd = 2.0;
  m.elements = 4;
  const MorisonBody body({m}, kWater, Vec3::Zero(), Mat3::Identity());
  const double r = std::sqrt(50.0 / kPi), mp = kWater.rho * 0.8 * 4.0 / 3.0 * kPi * r * r * r;
  ASSERT_EQ(body.points().size(), 1u);
  expect_rel(body.points()[0].added_mass, mp, 1e-14, "plate added mass rho ca 4/3 pi r^3");
  expect_rel(body.points()[0].drag, 0.5 * kWater.rho * 2.0 * 50.0, 1e-14, "plate drag");
  expect_rel(body.added_mass()(2, 2), mp, 1e-14, "A33");
  expect_rel(body.added_mass()(2, 4), -3.0 * mp, 1e-14, "A35 = -m_p x");
  expect_rel(body.added_mass()(4, 4), 9.0 * mp, 1e-14, "A55 = m_p x^2");
  EXPECT_EQ(body.added_mass()(0, 0), 0.0);
  // the 2/pi coefficient reproduces the thin-disc value 8/3 rho r^3
  MorisonMember disc = m;
  disc.plate_ca = 2.0 / kPi;
  const MorisonBody db({disc}, kWater, Vec3::Zero(), Mat3::Identity());
  expect_rel(db.points()[0].added_mass, 8.0 / 3.0 * kWater.rho * r * r * r, 1e-14, "disc 8/3 rho r^3");
  for (double w : {0.3, 0.9}) {
    const double k = env::wave_number(w, kWater.depth, kWater.g);
    const Complex az = -w * w * std::sinh(k * (kWater.depth - 30.0)) / std::sinh(k * kWater.depth) *
                       std::exp(Complex(0.0, -k * 3.0));
    const CVec6 f = body.inertia_excitation(w, 0.0);
    EXPECT_LE(std::abs(f(2) - mp * az), 1e-12 * std::abs(mp * az)) << "plate heave excitation at omega " << w;
    EXPECT_LE(std::abs(f(4) + 3.0 * mp * az), 1e-12 * std::abs(mp * az)) << "plate pitch excitation";
  }
}

TEST(MorisonMember, MemberAboveWaterContributesNothing) {
  MorisonMember m = vertical_cylinder(2.0, -1.0, 10.0, 10);  // from z = 10 down to z = +1
  m.plate_area = 5.0;
  m.plate_ca = 1.0;
  m.plate_cd = 1.0;
  const MorisonBody body({m}, kWater, Vec3::Zero(), Mat3::Identity());
  EXPECT_TRUE(body.strips().empty());
  EXPECT_TRUE(body.points().empty());
  EXPECT_EQ(body.added_mass().cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(body.hydrostatics().volume, 0.0);
  EXPECT_EQ(body.hydrostatics().waterplane_area, 0.0);
  EXPECT_EQ(body.hydrostatics().stiffness.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(body.inertia_excitation(0.5, 0.3).cwiseAbs().maxCoeff(), 0.0);
}
