// SpringDamper6: values in principal axes, k = T k' Tᵀ for small motions, exact tangents at large
// relative rotations (finite differences, tests/support/connector_check.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "connect_test_util.hpp"
#include "connector_check.hpp"
#include "coral/connect/spring_damper.hpp"

using namespace coral;
using namespace coral::connect;

namespace {
Vec6 v6(double a, double b, double c, double d, double e, double f) {
  Vec6 v;
  v << a, b, c, d, e, f;
  return v;
}
}  // namespace

TEST(SpringDamper6, PrincipalAxesSmallMotion) {
  const Mat3 axes = rotation_from_euler(Vec3(10, 20, 30) * kDegToRad);
  const Vec6 k = v6(1e6, 2e6, 3e6, 4e7, 5e7, 6e7);
  SpringDamper6 s("s", k, Vec6::Zero(), axes);
  NodeState a, b;
  b.position = Vec3(1, 2, 3);
  s.set_rest(a, b);
  ConnectorLoad l;
  s.evaluate(0.0, a, b, l);
  EXPECT_LT(l.force.norm(), 1e-9);
  // Stiffness on B's translation: T k' Tᵀ.
  const Mat3 kt = axes * k.head<3>().asDiagonal() * axes.transpose();
  const Mat3 kr = axes * k.tail<3>().asDiagonal() * axes.transpose();
  EXPECT_LT((l.stiffness.block<3, 3>(6, 6) - kt).norm(), 1e-6 * kt.norm());
  EXPECT_LT((l.stiffness.block<3, 3>(9, 9) - kr).norm(), 1e-6 * kr.norm());
  // A displacement along the first principal axis gives −k_x u along it.
  NodeState b2 = b;
  b2.position += 0.01 * axes.col(0);
  s.evaluate(0.0, a, b2, l);
  const Vec3 expected = -1e6 * 0.01 * axes.col(0);
  EXPECT_LT((l.force.segment<3>(6) - expected).norm(), 1e-9 * expected.norm()) << l.force.segment<3>(6).transpose();
  EXPECT_LT((l.force.head<3>() + expected).norm(), 1e-9 * expected.norm());
}

TEST(SpringDamper6, FiniteRotationIsRotationVector) {
  SpringDamper6 s("s", Vec6::Zero(), Vec6::Zero(), Mat3::Identity());
  SpringDamper6 s2("s", v6(0, 0, 0, 1e6, 1e6, 2e6), Vec6::Zero());
  NodeState a, b;
  s2.set_rest(a, b);
  b.rotation = rotation_exp(Vec3(0, 0, 1.2));  // 1.2 rad about z
  ConnectorLoad l;
  s2.evaluate(0.0, a, b, l);
  EXPECT_NEAR(l.force[11], -2e6 * 1.2, 1e-6);
  EXPECT_NEAR(l.force[5], 2e6 * 1.2, 1e-6);
}

TEST(SpringDamper6, TangentsMatchFiniteDifferences) {
  std::mt19937 g(7);
  double worst_k = 0.0, worst_c = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const Mat3 axes = rotation_from_euler(Vec3(15 * trial, 40, -25) * kDegToRad);
    SpringDamper6 s("s", v6(1e6, 2e6, 5e5, 3e7, 1e7, 8e6), v6(1e4, 2e4, 3e3, 1e5, 2e5, 5e4), axes,
                    v6(1e3, -2e3, 5e4, 0, 1e3, 0));
    NodeState a0 = tu::random_node(g, 5.0, 0.5, 0.0), b0 = tu::random_node(g, 5.0, 0.5, 0.0);
    s.set_rest(a0, b0);
    NodeState a = tu::random_node(g, 5.0, 1.0, 1.0), b = tu::random_node(g, 5.0, 1.0, 1.0);
    const auto r = test::check_connector(s, 0.0, a, b);
    EXPECT_LT(r.stiffness.max_error, 1e-6) << "trial " << trial << ": stiffness " << r.stiffness.str();
    EXPECT_LT(r.damping.max_error, 1e-6) << "trial " << trial << ": damping " << r.damping.str();
    worst_k = std::max(worst_k, r.stiffness.max_error);
    worst_c = std::max(worst_c, r.damping.max_error);
  }
  std::printf("SpringDamper6 worst tangent error: stiffness %.2e damping %.2e\n", worst_k, worst_c);
}
