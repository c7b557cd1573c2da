// Mooring stiffness of a body with three catenary chains: the condensed consistent
// tangent (with the rigid-body map and the geometric moment term) against central
// finite differences of the solved line loads, within 0.1 % of the largest entry of
// each 3x3 block family; also at an offset, rotated pose.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "coral/core/rotation.hpp"
#include "coral/lines/mooring_system.hpp"

using namespace coral;
using namespace coral::lines;

namespace {

BodyLine chain(double heading_deg, const Vec3& fairlead_body) {
  BodyLine bl;
  LineModel& m = bl.model;
  m.name = "chain" + std::to_string(static_cast<int>(heading_deg));
  LineType t;
  t.name = "chain";
  t.diameter = 0.1;
  t.mass_per_length = 60.0;
  t.displaced_area = 0.25 * kPi * 0.1 * 0.1;
  t.ea = 5.0e8;
  m.types = {t};
  m.segments = {{0, 120.0, 24}};
  const double a = heading_deg * kDegToRad;
  m.end_a.position = Vec3(110.0 * std::cos(a), 110.0 * std::sin(a), -50.0);
  m.end_a.label = "anchor";
  m.end_b.position = fairlead_body;
  m.end_b.label = "body";
  m.seabed.enabled = true;
  m.seabed.depth = 50.0;
  m.seabed.stiffness = 1e4;
  m.build();
  bl.body_end = 1;
  bl.point = fairlead_body;
  return bl;
}

MooringSystem three_chains() {
  std::vector<BodyLine> lines;
  for (double h : {0.0, 120.0, 240.0}) {
    const double a = h * kDegToRad;
    lines.push_back(chain(h, Vec3(2.0 * std::cos(a), 2.0 * std::sin(a), -4.0)));
  }
  return MooringSystem(std::move(lines));
}

/// Largest relative deviation per block (translation/rotation rows x columns), relative to the
/// largest entry of that block.
double compare(const Mat6& k, const Mat6& fd) {
  double worst = 0.0;
  for (int bi = 0; bi < 2; ++bi)
    for (int bj = 0; bj < 2; ++bj) {
      const Mat3 a = k.block<3, 3>(3 * bi, 3 * bj), b = fd.block<3, 3>(3 * bi, 3 * bj);
      const double scale = b.cwiseAbs().maxCoeff();
      if (scale < 1e-9 * fd.cwiseAbs().maxCoeff()) continue;
      worst = std::max(worst, (a - b).cwiseAbs().maxCoeff() / scale);
    }
  return worst;
}

void check_pose(MooringSystem& sys, const BodyPose& pose, const char* what) {
  const MooringState st = sys.evaluate(pose);
  const Mat6 fd = sys.finite_difference_stiffness(pose, 1e-3, 1e-5);
  const double dev = compare(st.stiffness, fd);
  std::cout << what << ": consistent tangent\n" << st.stiffness << "\nfinite differences\n" << fd
            << "\nlargest block-relative deviation " << dev << " (tolerance 1e-3)\n";
  EXPECT_LT(dev, 1e-3) << what;
}

}  // namespace

TEST(MooringSystem, StiffnessMatchesFiniteDifferencesAtRest) {
  MooringSystem sys = three_chains();
  check_pose(sys, BodyPose{}, "rest");
}

TEST(MooringSystem, StiffnessMatchesFiniteDifferencesOffsetRotated) {
  MooringSystem sys = three_chains();
  BodyPose p;
  p.position = Vec3(6.0, -2.0, 0.5);
  p.rotation = rotation_from_euler(Vec3(0.03, -0.05, 0.1));
  sys.evaluate(BodyPose{}, false);  // warm start path from the rest shape
  check_pose(sys, p, "offset 6 m, rotated");
}

TEST(MooringSystem, SymmetricPatternAtRest) {
  // Three equal chains at 120 deg: the surge and sway stiffnesses are equal and the net horizontal load vanishes.
  MooringSystem sys = three_chains();
  const MooringState st = sys.evaluate(BodyPose{});
  const double kxx = st.stiffness(0, 0), kyy = st.stiffness(1, 1);
  std::cout << "Kxx " << kxx << " Kyy " << kyy << " Fx " << st.load[0] << " Fy " << st.load[1] << " Fz " << st.load[2]
            << "\n";
  EXPECT_NEAR(kxx, kyy, 1e-4 * kxx);
  EXPECT_NEAR(st.load[0], 0.0, 1e-6 * std::abs(st.load[2]));
  EXPECT_NEAR(st.load[1], 0.0, 1e-6 * std::abs(st.load[2]));
  EXPECT_LT(st.load[2], 0.0);  // the chains pull the body down
}
