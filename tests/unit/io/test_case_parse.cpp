// Parsing of whole cases into io::Case (SI values, defaults) and the validation
// messages of the sections. The malformed-file suite is driven through coral-rao
// by tests/cli/bad_inputs.sh; here the parser is checked directly.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "coral/core/error.hpp"
#include "coral/core/types.hpp"
#include "coral/io/case_model.hpp"
#include "coral/io/yaml_node.hpp"

using namespace coral;
using namespace coral::io;

namespace {

const std::string kHead =
    "coral: 1\n"
    "name: buoy-test\n"
    "environment:\n"
    "  water_depth: \"300 ft\"\n"
    "  sea_states:\n"
    "    - name: storm\n"
    "      waves: {spectrum: jonswap, hs: \"12.5 ft\", tp: 14, gamma: 2.4, heading_deg: \"0.5 rad\",\n"
    "              spreading: {type: cos2s, s: 10}}\n"
    "      current:\n"
    "        heading_deg: 90\n"
    "        profile: [[0, \"2 kn\"], [50, 0.5]]\n";
const std::string kBody =
    "bodies:\n"
    "  - name: buoy\n"
    "    mass: \"100 t\"\n"
    "    centre_of_gravity: [0, 0, -2]\n"
    "    radii_of_gyration: [3, 3, \"10 ft\"]\n"
    "    linear_stiffness: [[\"10 kN/m\", 0, 0, 0, 0, 0], [0, 1e4, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0],\n"
    "                       [0, 0, 0, \"1 kN m\", 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0]]\n"
    "    morison_members:\n"
    "      - {name: col, end_a: [0, 0, 2], end_b: [0, 0, -8], diameter: 4, cd: 0.6, ca: 1.0}\n"
    "    wind_areas:\n"
    "      - {coefficient: \"3184 N/(m/s)^2\", centre: [0, 0, 5]}\n";
const std::string kTail =
    "analysis:\n"
    "  frequency: {periods: [20, 10, 5], headings_deg: [0, \"45 deg\"]}\n"
    "outputs:\n"
    "  points: [{name: top, body: buoy, point: [0, 0, 2]}]\n";

Case parse(const std::string& text) { return parse_case(CaseNode::load_string(text, "c.yaml")); }

/// Parses text, expects an InputError and checks key path and message fragment.
void expect_error(const std::string& text, const std::string& key, const std::string& fragment, int line = -1) {
  try {
    parse(text);
    ADD_FAILURE() << "expected InputError at " << key << " (" << fragment << "), nothing thrown";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(e.where().key, key) << m;
    EXPECT_NE(m.find(fragment), std::string::npos) << "expected '" << fragment << "' in: " << m;
    EXPECT_GT(e.where().line, 0) << "no line number: " << m;
    if (line >= 0) {
      EXPECT_EQ(e.where().line, line) << m;
    }
  }
}

}  // namespace

TEST(CaseParse, ValuesInSi) {
  Case c = parse(kHead + kBody + kTail);
  EXPECT_EQ(c.name, "buoy-test");
  EXPECT_NEAR(c.environment.water_depth, 91.44, 1e-12);
  EXPECT_NEAR(c.environment.water_density, 1025.0, 0.0) << "default";
  ASSERT_EQ(c.sea_states.size(), 1u);
  const WaveSpec& w = c.sea_states[0].waves;
  EXPECT_NEAR(w.hs, 3.81, 1e-12);
  EXPECT_NEAR(w.tp, 14.0, 0.0);
  ASSERT_TRUE(w.gamma);
  EXPECT_NEAR(*w.gamma, 2.4, 0.0);
  EXPECT_NEAR(w.heading_deg, 28.6479, 1e-4);
  EXPECT_EQ(w.spreading.type, "cos2s");
  const CurrentSpec& cur = c.sea_states[0].current;
  ASSERT_EQ(cur.depth.size(), 2u);
  EXPECT_NEAR(cur.speed[0], 1.028889, 1e-6);
  EXPECT_NEAR(cur.speed_at(25.0), 0.5 * (1.028889 + 0.5), 1e-6);
  ASSERT_EQ(c.bodies.size(), 1u);
  const BodySpec& b = c.bodies[0];
  EXPECT_NEAR(b.mass, 1e5, 1e-9);
  EXPECT_NEAR(b.inertia_cog(2, 2), 1e5 * 3.048 * 3.048, 1e-6);
  EXPECT_NEAR(b.linear_stiffness(0, 0), 1e4, 1e-9);
  EXPECT_NEAR(b.linear_stiffness(3, 3), 1e3, 1e-9);
  ASSERT_EQ(b.members.size(), 1u);
  EXPECT_EQ(b.members[0].name, "col");
  EXPECT_NEAR(b.members[0].diameter, 4.0, 0.0);
  EXPECT_EQ(b.members[0].elements, 10) << "default";
  ASSERT_EQ(b.wind_areas.size(), 1u);
  ASSERT_TRUE(b.wind_areas[0].coefficient);
  EXPECT_NEAR(*b.wind_areas[0].coefficient, 3184.0, 0.0);
  ASSERT_EQ(c.frequency.omega.size(), 3u);
  EXPECT_TRUE(c.frequency.from_periods);
  EXPECT_NEAR(c.frequency.omega.front(), kTwoPi / 20.0, 1e-12) << "sorted ascending";
  ASSERT_EQ(c.frequency.headings_deg.size(), 2u);
  EXPECT_NEAR(c.frequency.headings_deg[1], 45.0, 1e-12);
  ASSERT_EQ(c.points.size(), 1u);
  EXPECT_EQ(c.points[0].body, "buoy");
}

TEST(CaseParse, LocationsKeptForLaterStages) {
  Case c = parse(kHead + kBody + kTail);
  EXPECT_EQ(c.bodies[0].where.str(), "c.yaml:13: bodies[0]");
  EXPECT_EQ(c.bodies[0].members[0].where.key, "bodies[0].morison_members[0]");
  EXPECT_EQ(c.sea_states[0].waves.where.key, "environment.sea_states[0].waves");
  EXPECT_EQ(c.sea_states[0].waves.where.line, 7);
}

TEST(CaseParse, SectionErrors) {
  const std::string ok_env = "coral: 1\nenvironment: {water_depth: 100}\n";
  const std::string body = "bodies:\n  - {name: b, mass: 1e5, radii_of_gyration: [1, 1, 1]}\n";
  expect_error("environment: {water_depth: 100}\n" + body, "coral", "required key is missing");
  expect_error("coral: 2\nenvironment: {water_depth: 100}\n" + body, "coral", "unsupported format version 2", 1);
  expect_error(ok_env + body + "bodys: []\n", "bodys", "did you mean 'bodies'?", 5);
  expect_error(ok_env + "bodies: []\n", "bodies", "at least one body");
  expect_error(ok_env + "bodies:\n  - {name: b, mass: -1e5, radii_of_gyration: [1, 1, 1]}\n", "bodies[0].mass",
               "must be > 0 (got -100000 kg)", 4);
  expect_error(ok_env + body + "  - {name: b, mass: 1e5, radii_of_gyration: [1, 1, 1]}\n", "bodies[1].name",
               "duplicate body name 'b'", 5);
  expect_error(ok_env + "bodies:\n  - {name: b, mass: 1e5, inertia: {ixx: 1, iyy: 1, izz: 1, ixy: 5}}\n",
               "bodies[0].inertia", "not positive definite");
  expect_error(ok_env + "bodies:\n  - {name: b, mass: 1e5}\n", "bodies[0].radii_of_gyration",
               "required key is missing");
  expect_error(ok_env + body + "analysis:\n  frequency: {periods: [10, 0, 5]}\n", "analysis.frequency.periods[1]",
               "must be > 0", 6);
  expect_error(ok_env + body + "analysis:\n  frequency: {omega: {min: 0.1, max: 1, n: 5}, periods: [1]}\n",
               "analysis.frequency", "exactly one of");
  expect_error(ok_env + body + "outputs:\n  points: [{name: p, body: c, point: [0, 0, 0]}]\n",
               "outputs.points[0].body", "no body named 'c'");
}

TEST(CaseParse, EnvironmentErrors) {
  const std::string body = "bodies:\n  - {name: b, mass: 1e5, radii_of_gyration: [1, 1, 1]}\n";
  auto env = [&](const std::string& sea) {
    return "coral: 1\nenvironment:\n  water_depth: 100\n  sea_states:\n    - name: s\n" + sea + body;
  };
  expect_error(env("      waves: {spectrum: jonswop, hs: 2, tp: 8}\n"), "environment.sea_states[0].waves.spectrum",
               "did you mean 'jonswap'?", 6);
  expect_error(env("      waves: {spectrum: jonswap, hs: -2, tp: 8}\n"), "environment.sea_states[0].waves.hs",
               "must be > 0 (got -2 m)");
  expect_error(env("      waves: {spectrum: jonswap, hs: 2, tp: 8, spreading: {type: cos3s, s: 4}}\n"),
               "environment.sea_states[0].waves.spreading.type", "did you mean 'cos2s'?");
  expect_error(env("      waves: {spectrum: jonswap, hs: 2, tp: 8, gamma: 30}\n"),
               "environment.sea_states[0].waves.gamma", "must be in [1, 20]");
  expect_error(env("      waves: {spectrum: regular, height: 2}\n"), "environment.sea_states[0].waves.period",
               "required key is missing");
  expect_error(env("      current: {profile: [[0, 1], [0, 0.5]]}\n"),
               "environment.sea_states[0].current.profile[1][0]", "depths must increase");
  expect_error(env("      current: {profile: [[0, 1], [200, 0.5]]}\n"), "environment.sea_states[0].current.profile",
               "below the water depth");
  expect_error("coral: 1\nenvironment:\n  water_depth: 10 kg\n" + body, "environment.water_depth", "dimension", 3);
}

TEST(CaseParse, MemberAndMatrixErrors) {
  auto body = [](const std::string& extra) {
    return "coral: 1\nenvironment: {water_depth: 100}\nbodies:\n  - name: b\n    mass: 1e5\n"
           "    radii_of_gyration: [1, 1, 1]\n" + extra;
  };
  expect_error(body("    morison_members:\n      - {end_a: [0, 0, 0], end_b: [0, 0, 0], diameter: 1}\n"),
               "bodies[0].morison_members[0].end_b", "zero length", 8);
  expect_error(body("    morison_members:\n      - {end_a: [0, 0, 0], end_b: [0, 0, -1], diamter: 1}\n"),
               "bodies[0].morison_members[0].diamter", "did you mean 'diameter'?");
  expect_error(body("    morison_members:\n      - {end_a: [0, 0, 0], end_b: [0, 0, -1], diameter: 1, cd: -1}\n"),
               "bodies[0].morison_members[0].cd", "must be >= 0");
  expect_error(body("    linear_stiffness: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]\n"), "bodies[0].linear_stiffness",
               "6x6");
  expect_error(body("    linear_stiffness: [[0,0,0,0,0,0],[0,0,0,0,0,0],[0,0,0,0,0],[0,0,0,0,0,0],[0,0,0,0,0,0],"
                    "[0,0,0,0,0,0]]\n"),
               "bodies[0].linear_stiffness[2]", "row of 6 values");
  expect_error(body("    linear_stiffness: [[\"1 kg\",0,0,0,0,0],[0,0,0,0,0,0],[0,0,0,0,0,0],[0,0,0,0,0,0],"
                    "[0,0,0,0,0,0],[0,0,0,0,0,0]]\n"),
               "bodies[0].linear_stiffness[0][0]", "dimension");
  expect_error(body("    mass_matrix: [[1,0,0,0,0,0],[0,1,0,0,0,0],[0,0,1,0,0,0],[0,0,0,1,0,0],[0,0,0,0,1,0],"
                    "[0,0,0,0,0,1]]\n"),
               "bodies[0].mass", "either mass_matrix or mass");
  expect_error(body("    hydrodynamics:\n      wamit: {path: /nonexistent/prefix, body_index: 0}\n"),
               "bodies[0].hydrodynamics.wamit.path", "does not exist");
  expect_error(body("    hydrodynamics:\n      wamit: {path: /tmp/coral_no_such_prefix}\n"),
               "bodies[0].hydrodynamics.wamit.path", "no WAMIT file found for prefix");
}
