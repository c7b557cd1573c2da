// Floating hemisphere (WEC-Sim Sphere example, R = 5 m, depth 50 m, rho = 1000,
// g = 9.81, ULEN = 1) against Hulme (1982), and hand dimensionalisation.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "coral/hydro/hydro_database.hpp"
#include "coral/hydro/hydro_diagnostics.hpp"
#include "coral/io/wamit_radiation.hpp"

using namespace coral;
using namespace coral::hydro;

namespace {
const std::string kDir = std::string(CORAL_SHARED_DATA) + "/wamit/hemisphere/";
constexpr double kRho = 1000.0, kG = 9.81, kR = 5.0;

struct Hulme {
  std::vector<double> ka, a, b;
};
Hulme read_hulme() {
  Hulme h;
  std::ifstream in(kDir + "HulmeResult.dat");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    double ka, a, b;
    if (ss >> ka >> a >> b) {
      h.ka.push_back(ka);
      h.a.push_back(a);
      h.b.push_back(b);
    }
  }
  return h;
}
}  // namespace

TEST(WamitHemisphere, HeaveAddedMassAndDampingVsHulme) {
  const HydroDatabase db = HydroDatabase::read_wamit(kDir + "sphere", {kRho, kG, 1.0});
  ASSERT_EQ(db.ndof(), 6u);
  ASSERT_TRUE(db.has_a_zero() && db.has_a_infinite() && db.has_excitation() && db.has_hydrostatics() && db.has_mass());
  const Hulme h = read_hulme();
  ASSERT_GE(h.ka.size(), 20u);
  const double norm = kRho * 2.0 / 3.0 * kPi * kR * kR * kR;
  double worst_a = 0.0, worst_b = 0.0;
  int checked = 0;
  for (size_t k = 0; k < h.ka.size(); ++k) {
    if (h.ka[k] < 0.5 - 1e-12 || h.ka[k] > 3.0 + 1e-12) continue;
    // infinite-depth dispersion k = omega^2 / g (kh >= 5 here, tanh(kh) > 0.9999)
    const double omega = std::sqrt(h.ka[k] * kG / kR);
    const double a33 = db.added_mass(omega)(2, 2) / norm;
    const double b33 = db.damping(omega)(2, 2) / (norm * omega);
    const double ea = std::abs(a33 - h.a[k]) / h.a[k], eb = std::abs(b33 - h.b[k]) / h.b[k];
    worst_a = std::max(worst_a, ea);
    worst_b = std::max(worst_b, eb);
    ++checked;
    EXPECT_LE(ea, 0.02) << "ka " << h.ka[k] << ": A33 Hulme " << h.a[k] << ", WAMIT " << a33;
    EXPECT_LE(eb, 0.02) << "ka " << h.ka[k] << ": B33 Hulme " << h.b[k] << ", WAMIT " << b33;
  }
  EXPECT_EQ(checked, 13) << "Hulme points with 0.5 <= ka <= 3";
  std::printf("hemisphere vs Hulme, 0.5 <= ka <= 3 (%d points): max |dA33|/A33 = %.4f, max |dB33|/B33 = %.4f\n",
              checked, worst_a, worst_b);
}

TEST(WamitHemisphere, HandDimensionalisation) {
  // sphere.1, line "  6.283188E+00     3     3  1.521805E+02  8.834739E+01" (omega ~ 1 rad/s): read
  // the raw line ourselves and compare with the database, B33 = Bbar rho omega L^3.
  std::ifstream in(kDir + "sphere.1");
  std::string line;
  double per = 0, abar = 0, bbar = 0;
  bool found = false;
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    double p, a, b;
    int i, j;
    if (ss >> p >> i >> j >> a >> b && i == 3 && j == 3 && p > 0 && std::abs(p - 6.283188) < 1e-6) {
      per = p;
      abar = a;
      bbar = b;
      found = true;
      break;
    }
  }
  ASSERT_TRUE(found) << "no PER = 6.283188 row for (3,3) in sphere.1";
  const HydroDatabase db = HydroDatabase::read_wamit(kDir + "sphere", {kRho, kG, 1.0});
  const double omega = 2 * kPi / per;
  const double b_hand = bbar * kRho * omega * 1.0, a_hand = abar * kRho;
  EXPECT_NEAR(db.damping(omega)(2, 2), b_hand, 1e-12 * b_hand) << "B33 at PER " << per;
  EXPECT_NEAR(db.added_mass(omega)(2, 2), a_hand, 1e-12 * a_hand) << "A33 at PER " << per;
  // ULEN = 2 scales B33 by L^3 and B55 by L^5 (same file, other scaling)
  const HydroDatabase d2 = HydroDatabase::read_wamit(kDir + "sphere", {kRho, kG, 2.0});
  EXPECT_NEAR(d2.damping(omega)(2, 2), 8.0 * b_hand, 1e-12 * 8 * b_hand);
  EXPECT_NEAR(d2.damping(omega)(4, 4), 32.0 * db.damping(omega)(4, 4), 1e-9 * std::abs(32.0 * db.damping(omega)(4, 4)));
  // hydrostatics C33 = Cbar rho g L^2 (sphere.hst 3 3 7.848768E+01) vs rho g pi R^2
  EXPECT_NEAR(db.hydrostatics()(2, 2), 78.48768 * kRho * kG, 1e-6);
  EXPECT_NEAR(db.hydrostatics()(2, 2), kRho * kG * kPi * kR * kR, 0.002 * kRho * kG * kPi * kR * kR)
      << "waterplane area pi R^2";
  // mass from .mmx: MASS/RHO 2.613637E+02 = displaced volume 2/3 pi R^3
  EXPECT_NEAR(db.mass()(0, 0), 261.3637 * kRho, 1e-6);
  std::printf("sphere.1 PER %.6f s (3,3): Bbar %.6e -> B33 %.6e kg/s; A33 %.6e kg\n", per, bbar, b_hand, a_hand);
}

TEST(WamitHemisphere, LimitsAndDiagnostics) {
  const HydroDatabase db = HydroDatabase::read_wamit(kDir + "sphere", {kRho, kG, 1.0});
  const double norm = kRho * 2.0 / 3.0 * kPi * kR * kR * kR;
  // A33(inf) of a hemisphere is 0.5 of the displaced mass... in infinite depth; PER = 0 row
  std::printf("hemisphere: A33(0)/norm = %.4f, A33(inf)/norm = %.4f, A11(inf)/norm = %.4f\n",
              db.a_zero()(2, 2) / norm, db.a_infinite()(2, 2) / norm, db.a_infinite()(0, 0) / norm);
  EXPECT_NEAR(db.a_infinite()(2, 2) / norm, 0.5, 0.02) << "A33(inf) -> 0.5 rho 2/3 pi a^3 (Hulme ka -> inf)";
  const auto spikes = irregular_frequency_spikes(db);
  for (const auto& s : spikes)
    std::printf("  spike %s%zu%zu at omega %.4f: %.5g (neighbours give %.5g, ratio %.1f)\n",
                to_string(s.quantity).c_str(), s.dof + 1, s.dof + 1, s.omega, s.value, s.predicted, s.ratio);
  const auto neg = negative_damping(db);
  for (const auto& n : neg)
    std::printf("  negative B%zu%zu at %zu frequencies, min %.3g (max |B| %.3g)\n", n.dof + 1, n.dof + 1,
                n.omega.size(), n.most_negative, n.max_abs);
  // the data has negative B33 only at its shortest periods (0.748-0.764 s, omega > 8 rad/s,
  // ka > 30), where A33 also turns up: the first irregular frequency, not removed in this run
  for (const auto& n : neg)
    if (n.dof == 2) {
      for (double w : n.omega) EXPECT_GT(w, 8.0) << "negative B33 at omega " << w << " rad/s";
    }
}
