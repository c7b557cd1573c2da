// Natural modes (freq/natural_periods.hpp) of spring–mass systems with analytic eigenvalues.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coral/freq/frequency_system.hpp"
#include "coral/freq/natural_periods.hpp"

using namespace coral;

namespace {
freq::FrequencySystem one_body(const Mat6& m, const Mat6& k) {
  freq::BodyModel b;
  b.name = "chain";
  b.mass = m;
  b.stiffness = k;
  return freq::FrequencySystem({b}, {}, hydro::Water{});
}
}  // namespace

// Two masses in a chain, wall - k1 - m1 - k2 - m2, on the surge (x1) and sway (x2) DOFs of one body:
//   K = [[k1 + k2, -k2], [-k2, k2]], M = diag(m1, m2);
//   omega^2 = (b -+ sqrt(b^2 - 4 m1 m2 k1 k2)) / (2 m1 m2), b = m1 k2 + m2 (k1 + k2).
// The other DOFs are uncoupled with omega_j = sqrt(k_j / m_j), yaw has no stiffness (infinite period).
TEST(NaturalModes, TwoDofSpringMassChainMatchesAnalyticEigenvalues) {
  const double m1 = 2.0e5, m2 = 5.0e4, k1 = 3.0e5, k2 = 1.2e5;
  Mat6 m = Mat6::Zero(), k = Mat6::Zero();
  m(0, 0) = m1;
  m(1, 1) = m2;
  k(0, 0) = k1 + k2;
  k(0, 1) = k(1, 0) = -k2;
  k(1, 1) = k2;
  m(2, 2) = 1.0e5;
  k(2, 2) = 4.0e6;  // 6.325 rad/s
  m(3, 3) = 1.0e7;
  k(3, 3) = 2.5e6;  // 0.5 rad/s
  m(4, 4) = 1.0e7;
  k(4, 4) = 9.0e6;  // 0.949 rad/s
  m(5, 5) = 1.0e7;
  const auto modes = freq::natural_modes(one_body(m, k));
  ASSERT_EQ(modes.size(), 6u);
  const double b = m1 * k2 + m2 * (k1 + k2);
  const double disc = std::sqrt(b * b - 4.0 * m1 * m2 * k1 * k2);
  const double wl = std::sqrt((b - disc) / (2 * m1 * m2)), wh = std::sqrt((b + disc) / (2 * m1 * m2));
  // expected, sorted by decreasing period: yaw (inf), chain low, roll, pitch, chain high, heave
  std::vector<double> expected = {0.0, wl, 0.5, std::sqrt(0.9), wh, std::sqrt(40.0)};
  std::sort(expected.begin() + 1, expected.end());
  for (size_t i = 0; i < modes.size(); ++i) {
    std::printf("mode %zu: omega %.12f rad/s (expected %.12f), period %.6f s, dominant DOF %s (share %.3f)\n", i,
                modes[i].omega, expected[i], modes[i].period, dof_name(modes[i].dof), modes[i].energy_share);
    EXPECT_NEAR(modes[i].omega, expected[i], 1e-10 * std::max(expected[i], 1.0)) << "mode " << i;
  }
  EXPECT_TRUE(std::isinf(modes[0].period));
  EXPECT_EQ(modes[0].dof, 5) << "the free mode is yaw";
  // chain mode shapes: x2/x1 = (k1 + k2 - omega^2 m1) / k2
  for (size_t i = 0; i < modes.size(); ++i) {
    const double w = modes[i].omega;
    if (std::abs(w - wl) > 1e-6 && std::abs(w - wh) > 1e-6) continue;
    const double ratio = (k1 + k2 - w * w * m1) / k2;
    EXPECT_NEAR(modes[i].shape(1) / modes[i].shape(0), ratio, 1e-9 * std::abs(ratio)) << "shape of mode " << i;
  }
}
