// Static chain catenaries of MoorDyn's validation cases (tests/Mooring/WD*_Chain.txt,
// shared/data/mooring/moordyn_chain): fairlead and anchor tensions of the FE line
// against the reference values MoorDyn's own test uses (REFERENCE_VALUES.md).
#include <gtest/gtest.h>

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

/// The few MoorDyn v2 input items these cases use.
struct MoorDynCase {
  double diameter = 0, mass = 0, ea = 0, cd = 0, cdax = 0;
  Vec3 fixed = Vec3::Zero(), vessel = Vec3::Zero();
  double length = 0;
  int segments = 0;
  std::map<std::string, double> options;
};

std::vector<std::string> words(const std::string& line) {
  std::istringstream is(line);
  std::vector<std::string> w;
  for (std::string t; is >> t;) w.push_back(t);
  return w;
}

MoorDynCase read_moordyn(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot open " << path;
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  MoorDynCase c;
  std::string section;
  int skip = 0;
  for (const std::string& l : lines) {
    if (l.find("---") != std::string::npos) {
      section = l.find("LINE TYPES") != std::string::npos ? "types"
                : l.find("POINT") != std::string::npos    ? "points"
                : l.find("LINES") != std::string::npos    ? "lines"
                : l.find("OPTIONS") != std::string::npos  ? "options"
                                                          : "";
      skip = (section == "options" || section.empty()) ? 0 : 2;  // header and unit rows
      continue;
    }
    if (skip > 0) {
      --skip;
      continue;
    }
    const auto w = words(l);
    if (w.empty()) continue;
    if (section == "types" && w.size() >= 9) {
      c.diameter = std::stod(w[1]);
      c.mass = std::stod(w[2]);
      c.ea = std::stod(w[3]);
      c.cd = std::stod(w[6]);
      c.cdax = std::stod(w[8]);
    } else if (section == "points" && w.size() >= 5) {
      const Vec3 p(std::stod(w[2]), std::stod(w[3]), std::stod(w[4]));
      (w[1] == "Fixed" ? c.fixed : c.vessel) = p;
    } else if (section == "lines" && w.size() >= 6) {
      c.length = std::stod(w[4]);
      c.segments = std::stoi(w[5]);
    } else if (section == "options" && w.size() >= 2) {
      try {
        c.options[w[1]] = std::stod(w[0]);
      } catch (...) {
      }
    }
  }
  return c;
}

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

LineModel build(const MoorDynCase& c, int elements, double friction) {
  LineModel m;
  m.name = "chain";
  LineType t;
  t.name = "chain";
  t.diameter = c.diameter;
  t.mass_per_length = c.mass;
  t.displaced_area = 0.25 * kPi * c.diameter * c.diameter;  // MoorDyn: buoyancy of the volume-equivalent cylinder
  t.ea = c.ea;
  t.cd = c.cd;
  t.cd_axial = c.cdax;
  m.types = {t};
  m.segments = {{0, c.length, elements}};
  m.end_a = {LineEnd::Kind::kPinned, c.fixed, Vec3::UnitZ(), "anchor"};
  m.end_b = {LineEnd::Kind::kPinned, c.vessel, Vec3::UnitZ(), "fairlead"};
  m.environment.water_density = c.options.at("WtrDnsty");
  m.environment.gravity = 9.80665;
  m.seabed.enabled = true;
  m.seabed.depth = c.options.at("WtrDpth");
  // MoorDyn's kBot is a pressure per metre [Pa/m]; per metre of line it acts on the diameter.
  m.seabed.stiffness = c.options.at("kBot") * c.diameter;
  m.seabed.friction = friction;
  m.build();
  return m;
}

}  // namespace

TEST(LinesMoorDyn, StaticChainTensionsMatchReferenceValues) {
  const auto ref = read_reference();
  ASSERT_EQ(ref.size(), 3u) << "reference table rows in " << kDir << "REFERENCE_VALUES.md";
  std::printf("MoorDyn chain cases, static tensions [kN] (FE at MoorDyn's segment count, EI = 0, seabed k = kBot D)\n");
  std::printf("  depth  X     L     | ref fair  FE fair   diff   | ref anch  FE anch   diff   | laid [m]  iter\n");
  for (const char* file : {"WD0050_Chain.txt", "WD0200_Chain.txt", "WD0600_Chain.txt"}) {
    const MoorDynCase c = read_moordyn(kDir + file);
    ASSERT_GT(c.length, 0.0) << file;
    const int depth = static_cast<int>(std::lround(c.options.at("WtrDpth")));
    ASSERT_TRUE(ref.count(depth)) << "no reference row for depth " << depth;
    const auto [tf, ta] = ref.at(depth);
    const LineModel m = build(c, c.segments, 0.0);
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
