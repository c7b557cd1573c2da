// Lines between two bodies (end_a on body A, end_b on body B) in a mooring network: the 12 x 12
// condensed consistent tangent (coupling blocks included) against central finite differences of the
// solved line loads within 0.1 % per 3x3 block; the loads of the joining line are equal and opposite
// at its two ends; and the two-body equilibrium of two buoyant bodies joined by a hawser and each
// anchored balances every body to round-off.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "coral/core/rotation.hpp"
#include "coral/lines/moored_equilibrium.hpp"

using namespace coral;
using namespace coral::lines;

namespace {

LineModel chain_model(const std::string& name, double length, int elements, const Vec3& a, const Vec3& b) {
  LineModel m;
  m.name = name;
  LineType t;
  t.name = "chain";
  t.diameter = 0.1;
  t.mass_per_length = 60.0;
  t.displaced_area = 0.25 * kPi * 0.1 * 0.1;
  t.ea = 5.0e8;
  m.types = {t};
  m.segments = {{0, length, elements}};
  m.end_a.position = a;
  m.end_b.position = b;
  m.seabed.enabled = true;
  m.seabed.depth = 50.0;
  m.seabed.stiffness = 1e4;
  m.build();
  return m;
}

/// Body 0 at the origin, body 1 at (40, 0, 0); each held by a chain to an anchor on its far side, and
/// a 45 m hawser from body 0 (3, 0, -4) to body 1 (-3, 0, -4) hanging between them.
MooringNetwork two_bodies() {
  std::vector<NetworkLine> l(3);
  l[0].model = chain_model("anchor0", 120.0, 24, Vec3(-110, 0, -50), Vec3(-2, 0, -4));
  l[0].end[1] = {0, Vec3(-2, 0, -4)};
  l[1].model = chain_model("anchor1", 120.0, 24, Vec3(150, 0, -50), Vec3(42, 0, -4));
  l[1].end[1] = {1, Vec3(2, 0, -4)};
  l[2].model = chain_model("hawser", 36.0, 12, Vec3(3, 0, -4), Vec3(37, 0, -4));
  l[2].end[0] = {0, Vec3(3, 0, -4)};
  l[2].end[1] = {1, Vec3(-3, 0, -4)};
  return MooringNetwork(std::move(l), 2);
}

std::vector<BodyPose> poses(const Vec3& x0, const Vec3& x1, const Vec3& rpy1) {
  std::vector<BodyPose> p(2);
  p[0].position = x0;
  p[1].position = x1;
  p[1].rotation = rotation_from_euler(rpy1);
  return p;
}

double block_deviation(const MatX& k, const MatX& fd) {
  double worst = 0.0;
  for (Eigen::Index bi = 0; bi < k.rows() / 3; ++bi)
    for (Eigen::Index bj = 0; bj < k.cols() / 3; ++bj) {
      const double scale = fd.block<3, 3>(3 * bi, 3 * bj).cwiseAbs().maxCoeff();
      if (scale < 1e-9 * fd.cwiseAbs().maxCoeff()) continue;
      worst = std::max(worst, (k.block<3, 3>(3 * bi, 3 * bj) - fd.block<3, 3>(3 * bi, 3 * bj)).cwiseAbs().maxCoeff() / scale);
    }
  return worst;
}

}  // namespace

TEST(MooringNetwork, TwoBodyStiffnessMatchesFiniteDifferences) {
  MooringNetwork net = two_bodies();
  const auto p = poses(Vec3(0.5, 0.2, 0.1), Vec3(40.0, -0.3, 0.0), Vec3(0.02, -0.03, 0.05));
  const NetworkState st = net.evaluate(p);
  const MatX fd = net.finite_difference_stiffness(p, 1e-3, 1e-5);
  const double dev = block_deviation(st.stiffness, fd);
  std::cout << "coupling block K(body0, body1):\n" << st.stiffness.block<6, 6>(0, 6) << "\nfinite differences:\n"
            << fd.block<6, 6>(0, 6) << "\nlargest block-relative deviation " << dev << " (tolerance 1e-3)\n";
  EXPECT_LT(dev, 1e-3);
  EXPECT_GT(std::abs(st.stiffness(0, 6)), 1.0) << "the hawser couples surge of the two bodies";
  // The hawser pulls the bodies towards each other with equal and opposite forces.
  const NetworkLineState& h = st.lines[2];
  EXPECT_GT(h.force[0].x(), 0.0) << "end_a (body 0) pulled towards +x";
  EXPECT_LT(h.force[1].x(), 0.0) << "end_b (body 1) pulled towards -x";
  const double weight = 36.0 * (60.0 - 1025.0 * 0.25 * kPi * 0.01) * 9.80665;
  EXPECT_NEAR(h.force[0].x() + h.force[1].x(), 0.0, 1e-6 * h.force[0].norm()) << "horizontal forces balance";
  EXPECT_NEAR(h.force[0].z() + h.force[1].z(), -weight, 1e-6 * weight) << "vertical forces carry the hawser's wet weight";
}

TEST(MooringNetwork, TwoBodyEquilibriumBalances) {
  MooringNetwork net = two_bodies();
  std::vector<MooredBodyModel> b(2);
  for (int k = 0; k < 2; ++k) {
    b[static_cast<size_t>(k)].name = "body" + std::to_string(k);
    b[static_cast<size_t>(k)].rest.position = Vec3(40.0 * k, 0, 0);
    Mat6 kh = Mat6::Zero();
    kh(2, 2) = 2.8e5;      // waterplane
    kh(3, 3) = kh(4, 4) = 3.0e6;
    b[static_cast<size_t>(k)].restoring = kh;
    b[static_cast<size_t>(k)].rest_load << 0, 0, 1.5e5, 0, 0, 0;  // net buoyancy
    b[static_cast<size_t>(k)].force_scale = 3e6;
    b[static_cast<size_t>(k)].length_scale = 3.0;
  }
  VecX f = VecX::Zero(12);
  f[0] = 2e4;  // push body 0 towards body 1
  const Equilibrium eq = solve_moored_equilibrium(b, net, f);
  std::cout << "offsets body0 " << eq.offset.head<3>().transpose() << ", body1 " << eq.offset.segment<3>(6).transpose()
            << "; residual " << eq.residual.cwiseAbs().maxCoeff() << " N; " << eq.iterations << " iterations\n";
  EXPECT_LT(eq.residual.cwiseAbs().maxCoeff(), 1e-2) << "every body in balance [N, N m]";
  EXPECT_GT(eq.offset[0], 0.0);
  EXPECT_GT(eq.offset[6], 0.0) << "the hawser slackens: body 1 follows its own anchor chain away (+x)";
}
