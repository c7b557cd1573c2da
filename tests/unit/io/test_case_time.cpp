// Parsing of analysis.time and its wave grid (io::TimeAnalysisSpec).
#include <gtest/gtest.h>

#include <string>

#include "coral/core/error.hpp"
#include "coral/io/case_model.hpp"
#include "coral/io/yaml_node.hpp"

using namespace coral;
using namespace coral::io;

namespace {

const std::string kBase =
    "coral: 1\n"
    "environment:\n"
    "  water_depth: 200\n"
    "  sea_states:\n"
    "    - {name: a, waves: {spectrum: jonswap, hs: 2, tp: 8}}\n"
    "    - {name: b, waves: {spectrum: jonswap, hs: 4, tp: 10}}\n"
    "bodies:\n"
    "  - {name: buoy, mass: 1e5, radii_of_gyration: [3, 3, 3],\n"
    "     morison_members: [{end_a: [0, 0, 2], end_b: [0, 0, -8], diameter: 4}]}\n";

Case parse(const std::string& analysis) { return parse_case(CaseNode::load_string(kBase + analysis, "t.yaml")); }

std::string error_of(const std::string& analysis) {
  try {
    parse(analysis);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(CaseTime, DefaultsAndUnits) {
  Case c = parse("analysis:\n  time: {duration: \"1 h\", dt: 0.1}\n");
  ASSERT_TRUE(c.time.defined);
  EXPECT_EQ(c.time.sea_state, "a") << "defaults to the first sea state";
  EXPECT_DOUBLE_EQ(c.time.duration, 3600.0);
  EXPECT_DOUBLE_EQ(c.time.dt, 0.1);
  EXPECT_EQ(c.time.seed, 1);
  EXPECT_EQ(c.time.wave_grid.method, "record-length");
  EXPECT_DOUBLE_EQ(c.time.wave_grid.omega_min, 0.2);
  EXPECT_DOUBLE_EQ(c.time.wave_grid.omega_max, 2.5);
  EXPECT_FALSE(c.time.wave_grid.rayleigh_amplitudes);
}

TEST(CaseTime, WaveGridOptions) {
  Case c = parse(
      "analysis:\n  time:\n    sea_state: b\n    seed: 7\n"
      "    wave_grid: {omega_min: 0.3, omega_max: \"2 rad/s\", method: equal-energy, n: 300, amplitudes: rayleigh}\n");
  EXPECT_EQ(c.time.sea_state, "b");
  EXPECT_EQ(c.time.seed, 7);
  EXPECT_EQ(c.time.wave_grid.method, "equal-energy");
  EXPECT_EQ(c.time.wave_grid.n, 300);
  EXPECT_DOUBLE_EQ(c.time.wave_grid.omega_max, 2.0);
  EXPECT_TRUE(c.time.wave_grid.rayleigh_amplitudes);
}

TEST(CaseTime, Errors) {
  struct Bad {
    std::string yaml, expect;
  };
  const Bad cases[] = {
      {"analysis:\n  time: {sea_state: c}\n", "analysis.time.sea_state: no sea state named 'c'"},
      {"analysis:\n  time: {duration: 10, dt: 20}\n", "analysis.time.dt"},
      {"analysis:\n  time: {duration: 100, ramp: 100}\n", "analysis.time.ramp"},
      {"analysis:\n  time: {wave_grid: {method: fft}}\n", "analysis.time.wave_grid.method"},
      {"analysis:\n  time: {wave_grid: {method: jittered}}\n", "analysis.time.wave_grid.n"},
      {"analysis:\n  time: {wave_grid: {n: 100}}\n", "record-length grids take their size from the duration"},
      {"analysis:\n  time: {wave_grid: {omega_min: 2, omega_max: 1}}\n", "analysis.time.wave_grid.omega_max"},
      {"analysis:\n  time: {duration: \"10 m\"}\n", "analysis.time.duration"},
      {"analysis:\n  time: {durations: 10}\n", "did you mean 'duration'"},
  };
  for (const auto& b : cases) {
    const std::string msg = error_of(b.yaml);
    EXPECT_NE(msg.find(b.expect), std::string::npos) << "case:\n" << b.yaml << "expected fragment: " << b.expect
                                                     << "\nactual: " << msg;
    EXPECT_NE(msg.find("t.yaml:"), std::string::npos) << "message names the file: " << msg;
  }
}
