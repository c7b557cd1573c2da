// Static chain catenaries of MoorDyn's validation cases (tests/Mooring/WD*_Chain.txt,
// shared/data/mooring/moordyn_chain): fairlead and anchor tensions of the FE line
// against the reference values MoorDyn's own test uses (REFERENCE_VALUES.md).
#include <gtest/gtest.h>

#include "moordyn_chain.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "coral/lines/line_statics.hpp"

using namespace coral;
using namespace coral::lines;

namespace {

const std::string kDir = std::string(CORAL_SHARED_DATA) + "/mooring/moordyn_chain/";

/// Rows "| depth | fairlead kN | anchor kN |" of the reference table.
std::map<int, std::pair<double, double>> read_reference() {
  std::ifstream in(kDir + "REFERENCE_VALUES.md");
  std::map<int, std::pair<double, double>> out;
  for (std::string l; std::getline(in, l);) {
    if (l.empty() || l[0] != '|') continue;
    std::vector<std::string> cells;
    std::stringstream ss(l.substr(1));
    for (std::string cell; std::getline(ss, cell, '|');) cells.push_back(cell);
    if (cells.size() < 3) continue;
    try {
      size_t used = 0;
      const int depth = std::stoi(cells[0], &used);
      out[depth] = {std::stod(cells[1]) * 1e3, std::stod(cells[2]) * 1e3};
    } catch (...) {
    }
  }
  return out;
}


}  // namespace

TEST(LinesMoorDyn, StaticChainTensionsMatchReferenceValues) {
  const auto ref = read_reference();
  ASSERT_EQ(ref.size(), 3u) << "reference table rows in " << kDir << "REFERENCE_VALUES.md";
  std::printf("MoorDyn chain cases, static tensions [kN] (FE at MoorDyn's segment count, EI = 0, seabed k = kBot D)\n");
  std::printf("  depth  X     L     | ref fair  FE fair   diff   | ref anch  FE anch   diff   | laid [m]  iter\n");
  for (const char* file : {"WD0050_Chain.txt", "WD0200_Chain.txt", "WD0600_Chain.txt"}) {
    const test::MoorDynChain c = test::read_moordyn_chain(kDir + file);
    ASSERT_GT(c.length, 0.0) << file;
    const int depth = static_cast<int>(std::lround(c.options.at("WtrDpth")));
    ASSERT_TRUE(ref.count(depth)) << "no reference row for depth " << depth;
    const auto [tf, ta] = ref.at(depth);
    const LineModel m = test::moordyn_chain_model(c, c.segments, 0.0);
    const StaticSolution s = solve_statics(m);
    const double df = (s.end_b.tension - tf) / tf, da = (s.end_a.tension - ta) / ta;
    std::printf("  %5d  %4.0f  %4.0f  | %8.1f  %8.1f  %+5.2f%% | %8.1f  %8.1f  %+5.2f%% | %7.1f  %4d\n", depth,
                std::abs(c.fixed.x()), c.length, tf / 1e3, s.end_b.tension / 1e3, 100 * df, ta / 1e3,
                s.end_a.tension / 1e3, 100 * da, s.laid_length, s.report.iterations);
    // MoorDyn's own test accepts 10 %. The FE matches the exact elastic catenary to < 1e-4
    // (test_lines_catenary); the remaining difference (largest, 1.4 %, for the nearly taut
    // 50 m case, whose tension is most sensitive to the sag) is MoorDyn's lumped-mass
    // discretisation and its dynamic-relaxation start with seabed friction.
    EXPECT_LT(std::abs(df), 0.02) << file << ": fairlead expected " << tf << " N, got " << s.end_b.tension;
    EXPECT_LT(std::abs(da), 0.02) << file << ": anchor expected " << ta << " N, got " << s.end_a.tension;
    // Physical consistency (frictionless seabed, EI = 0): dT/ds = w t_z per unstretched length and
    // dz/ds = (1 + T/EA) t_z, so T_fair − T_anchor = ∫ w dz / (1 + T/EA) (≈ w h (1 − ε̄), not w h).
    const double w = m.types[0].wet_weight(m.environment.water_density, m.environment.gravity);
    const auto p = sample_line(m, s.y, 8);
    double expected = 0.0;
    for (size_t i = 1; i < p.size(); ++i)
      expected += w * (p[i].r.z() - p[i - 1].r.z()) / (1.0 + 0.5 * (p[i].tension + p[i - 1].tension) / m.types[0].ea);
    EXPECT_NEAR(s.end_b.tension - s.end_a.tension, expected, 1e-4 * expected);
  }
}
