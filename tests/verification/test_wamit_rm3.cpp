// RM3 two-body point absorber (WEC-Sim RM3 example, NBODY = 2): 12x12 reader,
// body-to-body coupling, asymmetry that the data actually has (reported values
// are checked against a direct computation from the raw file).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "coral/hydro/hydro_database.hpp"
#include "coral/hydro/hydro_diagnostics.hpp"

using namespace coral;
using namespace coral::hydro;

namespace {
const std::string kDir = std::string(CORAL_SHARED_DATA) + "/wamit/rm3/";
constexpr double kRho = 1000.0, kG = 9.81;
}  // namespace

TEST(WamitRm3, TwelveDofsWithCoupling) {
  const HydroDatabase db = HydroDatabase::read_wamit(kDir + "rm3", {kRho, kG, 1.0});
  ASSERT_EQ(db.nbody(), 2u);
  ASSERT_EQ(db.ndof(), 12u);
  EXPECT_EQ(db.omega().size(), 260u);
  ASSERT_TRUE(db.has_a_zero() && db.has_a_infinite() && db.has_hydrostatics() && db.has_excitation() && db.has_mass());
  // raw: "  3.141593E+02     3     9 -3.588350E+02  1.621013E-01"
  const double w = 2 * kPi / 314.1593;
  EXPECT_NEAR(db.added_mass(w)(2, 8), -358.8350 * kRho, 1e-9 * 358835.0) << "A(3,9) float-spar heave coupling";
  EXPECT_NEAR(db.damping(w)(2, 8), 0.1621013 * kRho * w, 1e-9);
  EXPECT_NEAR(db.a_zero()(2, 8), -358.7376 * kRho, 1e-6);
  EXPECT_NEAR(db.a_infinite()(8, 2), -142.0557 * kRho, 1e-6);
  // excitation of both bodies at every heading
  EXPECT_EQ(db.headings_deg().size(), 1u);
  EXPECT_GT(std::abs(db.excitation(1.0, 0.0)(2)), 0.0);
  EXPECT_GT(std::abs(db.excitation(1.0, 0.0)(8)), 0.0);
  // mass: block diagonal from the two body listings, MASS/RHO = 725.8333 and 886.6873
  EXPECT_NEAR(db.mass()(0, 0), 725.8333 * kRho, 1e-6);
  EXPECT_NEAR(db.mass()(6, 6), 886.6873 * kRho, 1e-6);
  EXPECT_EQ(db.mass()(0, 6), 0.0);
  const HydroDatabase spar = extract_body(db, 1);
  EXPECT_EQ(spar.added_mass(w)(2, 2), db.added_mass(w)(8, 8));
}

TEST(WamitRm3, AsymmetryMatchesRawFile) {
  const HydroDatabase db = HydroDatabase::read_wamit(kDir + "rm3", {kRho, kG, 1.0});
  const auto asym = radiation_asymmetry(db);
  ASSERT_FALSE(asym.empty());
  // direct computation from the raw text (regular periods only), non-dimensional
  std::map<std::tuple<double, int, int>, std::pair<double, double>> raw;
  std::ifstream in(kDir + "rm3.1");
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    double p, a, b;
    int i, j;
    if (ss >> p >> i >> j >> a >> b && p > 0) raw[{p, i, j}] = {a, b};
  }
  std::printf("RM3 largest asymmetries (|Xij-Xji|/max(|Xij|,|Xji|,1e-3 sqrt|XiiXjj|)):\n");
  int shown[2] = {0, 0};
  for (const auto& e : asym) {
    int& s = shown[e.quantity == RadiationQuantity::kAddedMass ? 0 : 1];
    if (s >= 4) continue;
    ++s;
    std::printf("  %s(%zu,%zu) = %.6g, %s(%zu,%zu) = %.6g at omega %.4f rad/s: %.3f %%\n", to_string(e.quantity).c_str(),
                e.i + 1, e.j + 1, e.x_ij, to_string(e.quantity).c_str(), e.j + 1, e.i + 1, e.x_ji, e.omega,
                100 * e.max_relative);
    // recompute from the raw file at the reported frequency
    const double per = 2 * kPi / e.omega;
    auto find = [&](int i, int j) {
      for (const auto& [k, v] : raw)
        if (std::get<1>(k) == i && std::get<2>(k) == j && std::abs(std::get<0>(k) - per) < 1e-6 * per) return v;
      ADD_FAILURE() << "no raw row for " << i << "," << j << " at PER " << per;
      return std::make_pair(0.0, 0.0);
    };
    const int i = static_cast<int>(e.i) + 1, j = static_cast<int>(e.j) + 1;
    const bool isa = e.quantity == RadiationQuantity::kAddedMass;
    const double xij = isa ? find(i, j).first : find(i, j).second;
    const double xji = isa ? find(j, i).first : find(j, i).second;
    const double xii = isa ? find(i, i).first : find(i, i).second;
    const double xjj = isa ? find(j, j).first : find(j, j).second;
    const double direct = std::abs(xij - xji) / std::max({std::abs(xij), std::abs(xji), 1e-3 * std::sqrt(std::abs(xii * xjj)), 1e-300});
    EXPECT_NEAR(e.max_relative, direct, 1e-9 * std::max(direct, 1e-12))
        << "reported " << e.max_relative << ", direct from rm3.1 " << direct;
  }
  // the data is not symmetric: A(3,9) vs A(9,3) differ by ~0.2 % at the first period (raw rows above)
  double a39 = 0;
  for (const auto& e : asym)
    if (e.quantity == RadiationQuantity::kAddedMass && e.i == 2 && e.j == 8) a39 = e.max_relative;
  EXPECT_GT(a39, 1e-3) << "A(3,9)/A(9,3) asymmetry should be reported";
  const auto neg = negative_damping(db);
  for (const auto& n : neg)
    std::printf("  RM3 negative B%zu%zu at %zu frequencies, min %.3g (max |B| %.3g)\n", n.dof + 1, n.dof + 1,
                n.omega.size(), n.most_negative, n.max_abs);
  const auto spikes = irregular_frequency_spikes(db);
  std::printf("  RM3 spikes flagged: %zu\n", spikes.size());
  for (size_t k = 0; k < std::min<size_t>(spikes.size(), 6); ++k)
    std::printf("    %s%zu%zu omega %.4f value %.5g predicted %.5g ratio %.1f\n", to_string(spikes[k].quantity).c_str(),
                spikes[k].dof + 1, spikes[k].dof + 1, spikes[k].omega, spikes[k].value, spikes[k].predicted,
                spikes[k].ratio);
}
