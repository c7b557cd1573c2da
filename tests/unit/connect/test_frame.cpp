// Frame elements and structures: cantilever natural frequencies vs Euler–Bernoulli (bending in both
// planes, axial, torsion), an oblique space frame vs a refined mesh, roll-angle convention, static
// tip load and end forces, and the condensed BeamConnector (exact condensation, tangents).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "connect_test_util.hpp"
#include "connector_check.hpp"
#include "coral/connect/frame_structure.hpp"

using namespace coral;
using namespace coral::connect;

namespace {

FrameSection steel(double Iy, double Iz) {
  FrameSection s;
  s.E = 2.1e11;
  s.G = 8.1e10;
  s.A = 0.01;
  s.Iy = Iy;
  s.Iz = Iz;
  s.J = 1.5e-4;
  s.density = 7850.0;
  s.fibre_y = 0.15;
  s.fibre_z = 0.1;
  return s;
}

}  // namespace

TEST(FrameStructure, CantileverFirstFiveFrequenciesEulerBernoulli) {
  const FrameSection s = steel(1e-4, 2.5e-4);
  const double L = 10.0;
  const Vec3 dir = Vec3(0.48, 0.6, 0.64).normalized();
  FrameStructure fs;
  const int a = fs.add_node(Vec3(1, 2, 3)), b = fs.add_node(Vec3(1, 2, 3) + L * dir);
  fs.add_member(a, b, s, 30.0 * kDegToRad, 10);
  fs.fix(a);
  const auto w = fs.natural_frequencies(5);
  // Analytic: bending (β_n L)² √(EI/(ρA L⁴)) in both planes, axial and torsion (2n−1)π/(2L) c.
  std::vector<double> ref;
  const double bl[5] = {1.875104, 4.694091, 7.854757, 10.995541, 14.137168};
  for (double I : {s.Iy, s.Iz})
    for (double x : bl) ref.push_back(x * x * std::sqrt(s.E * I / (s.density * s.A)) / (L * L));
  for (int n = 1; n <= 3; ++n) {
    ref.push_back((2 * n - 1) * kPi / (2 * L) * std::sqrt(s.E / s.density));
    ref.push_back((2 * n - 1) * kPi / (2 * L) * std::sqrt(s.G * s.J / (s.density * (s.Iy + s.Iz))));
  }
  std::sort(ref.begin(), ref.end());
  double worst = 0.0;
  for (int i = 0; i < 5; ++i) {
    const double e = std::abs(w[i] - ref[i]) / ref[i];
    worst = std::max(worst, e);
    EXPECT_LT(e, 0.005) << "mode " << i + 1 << ": " << w[i] << " rad/s vs Euler-Bernoulli " << ref[i];
  }
  std::printf("cantilever (10 elements): first five %.4f %.4f %.4f %.4f %.4f rad/s, worst error %.2e\n", w[0], w[1],
              w[2], w[3], w[4], worst);
}

namespace {

/// Tripod with oblique legs of unequal principal inertias and different roll angles, joined at the
/// apex by a horizontal brace to a fourth leg; all feet clamped.
FrameStructure space_frame(int n) {
  FrameStructure fs;
  const int f1 = fs.add_node(Vec3(0, 0, 0)), f2 = fs.add_node(Vec3(8, 0, 0)), f3 = fs.add_node(Vec3(3, 7, 0));
  const int f4 = fs.add_node(Vec3(12, 6, 0));
  const int apex = fs.add_node(Vec3(3.5, 2.5, 9)), top = fs.add_node(Vec3(10, 4, 8));
  fs.add_member(f1, apex, steel(1e-4, 3e-4), 0.0, n);
  fs.add_member(f2, apex, steel(2e-4, 0.8e-4), 35.0 * kDegToRad, n);
  fs.add_member(f3, apex, steel(1.5e-4, 4e-4), 70.0 * kDegToRad, n);
  fs.add_member(f4, top, steel(1e-4, 2e-4), -20.0 * kDegToRad, n);
  fs.add_member(apex, top, steel(0.6e-4, 1.8e-4), 15.0 * kDegToRad, n);
  for (int f : {f1, f2, f3, f4}) fs.fix(f);
  fs.add_mass(apex, 500.0);
  return fs;
}

}  // namespace

TEST(FrameStructure, ObliqueSpaceFrameAgainstRefinedMesh) {
  const auto w10 = space_frame(10).natural_frequencies(5);
  const auto w80 = space_frame(40).natural_frequencies(5);
  double worst = 0.0;
  for (int i = 0; i < 5; ++i) {
    const double e = std::abs(w10[i] - w80[i]) / w80[i];
    worst = std::max(worst, e);
    EXPECT_LT(e, 0.005) << "mode " << i + 1 << ": 10 elements " << w10[i] << " vs 40 elements " << w80[i];
  }
  std::printf("space frame: 40-element reference %.4f %.4f %.4f %.4f %.4f rad/s; 10 elements worst error %.2e\n",
              w80[0], w80[1], w80[2], w80[3], w80[4], worst);
}

TEST(FrameStructure, RollAngleTurnsSectionAxes) {
  // Roll 90° with I_y and I_z swapped is the same member.
  const Vec3 x1(0, 0, 0), x2(3, 4, 5);
  const double L = (x2 - x1).norm();
  auto global = [&](const FrameSection& s, double roll) {
    const Mat12 T = frame_transform(frame_axes(x1, x2, roll));
    return Mat12(T.transpose() * frame_local_stiffness(s, L) * T);
  };
  const Mat12 k1 = global(steel(1e-4, 3e-4), 0.0), k2 = global(steel(3e-4, 1e-4), 0.5 * kPi);
  EXPECT_LT((k1 - k2).norm(), 1e-9 * k1.norm()) << "difference " << (k1 - k2).norm();
  // Vertical member: reference axis falls back to global X without breaking orthonormality.
  const Mat3 lam = frame_axes(Vec3::Zero(), Vec3(0, 0, 4), 0.3);
  EXPECT_LT((lam * lam.transpose() - Mat3::Identity()).norm(), 1e-12);
}

TEST(FrameStructure, TipLoadDeflectionAndEndForces) {
  const FrameSection s = steel(1e-4, 2.5e-4);
  FrameStructure fs;
  const int a = fs.add_node(Vec3::Zero()), b = fs.add_node(Vec3(6, 0, 0));
  fs.add_member(a, b, s, 0.0, 4);
  fs.fix(a);
  VecX F = VecX::Zero(fs.dofs());
  const double P = 1e4;
  F[6 * b + 2] = -P;  // downward tip load: bending about local y (x–z plane)
  const VecX u = fs.solve_static(F);
  EXPECT_NEAR(u[6 * b + 2], -P * 216.0 / (3.0 * s.E * s.Iy), 1e-9);
  const auto ef = fs.end_forces(u);
  // Root element: moment about y at the clamp = P L (hogging), stress = P L c_z / I_y.
  EXPECT_NEAR(std::abs(ef.front().local[4]), P * 6.0, 1e-6);
  EXPECT_NEAR(ef.front().stress[0], P * 6.0 * s.fibre_z / s.Iy, 1e-3);
}

TEST(BeamConnector, CondensationExactAndTangents) {
  NodeState ra, rb;
  ra.position = Vec3(1, 0, -2);
  rb.position = Vec3(4, 3, 5);
  const FrameSection s = steel(1e-4, 3e-4);
  BeamConnector one("b1", ra, rb, s, 0.4, 1), many("b8", ra, rb, s, 0.4, 8, 0.01);
  EXPECT_LT((one.condensed_stiffness() - many.condensed_stiffness()).norm(), 1e-7 * one.condensed_stiffness().norm());
  std::mt19937 g(5);
  NodeState a = tu::random_node(g, 0.1, 0.3, 0.5), b = tu::random_node(g, 0.1, 0.3, 0.5);
  a.position += ra.position;
  b.position += rb.position;
  const auto r = test::check_connector(many, 0.0, a, b, 1.0, 1.0);
  EXPECT_LT(r.stiffness.max_error, 1e-6) << r.stiffness.str();
  EXPECT_LT(r.damping.max_error, 1e-6) << r.damping.str();
  std::printf("beam connector tangent error: stiffness %.2e damping %.2e\n", r.stiffness.max_error,
              r.damping.max_error);
}
