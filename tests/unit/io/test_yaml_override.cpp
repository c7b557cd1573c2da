// --set key.path=value overrides (apply_override, load_case) and the location of
// errors in overridden values.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "coral/core/error.hpp"
#include "coral/io/case_model.hpp"
#include "coral/io/yaml_node.hpp"

using namespace coral;
using namespace coral::io;

namespace {

const char* kCase =
    "coral: 1\n"
    "environment:\n"
    "  water_depth: 100\n"
    "  sea_states:\n"
    "    - name: s1\n"
    "      waves: {spectrum: jonswap, hs: 2.0, tp: 8.0}\n"
    "bodies:\n"
    "  - name: buoy\n"
    "    mass: 1.0e5\n"
    "    radii_of_gyration: [3, 3, 3]\n"
    "    morison_members:\n"
    "      - {end_a: [0, 0, 1], end_b: [0, 0, -9], diameter: 4, cd: 0.6, ca: 1.0}\n"
    "      - {end_a: [0, 0, -9], end_b: [0, 0, -10], diameter: 8, cd: 1.0}\n"
    "analysis:\n"
    "  frequency: {omega: {min: 0.1, max: 2.0, n: 20}, headings_deg: [0]}\n";

YAML::Node root() { return YAML::Load(kCase); }

/// A case file in a temporary folder, removed at the end of the test.
class TempCase {
 public:
  explicit TempCase(const std::string& text) {
    dir_ = std::filesystem::temp_directory_path() / ("coral_override_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    path_ = dir_ / "ovr.yaml";
    std::ofstream(path_) << text;
  }
  ~TempCase() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path dir_, path_;
};

InputError override_error(YAML::Node r, const std::string& assignment) {
  try {
    apply_override(r, assignment);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "--set " << assignment << ": expected InputError, nothing thrown";
  return InputError({}, "");
}

}  // namespace

TEST(Override, Scalar) {
  YAML::Node r = root();
  EXPECT_EQ(apply_override(r, "environment.water_depth=250"), "environment.water_depth");
  EXPECT_EQ(r["environment"]["water_depth"].as<double>(), 250.0);
}

TEST(Override, NestedMapIsCreated) {
  YAML::Node r = root();
  EXPECT_EQ(apply_override(r, "environment.sea_states[0].current.heading_deg=30"),
            "environment.sea_states[0].current.heading_deg");
  EXPECT_EQ(r["environment"]["sea_states"][0]["current"]["heading_deg"].as<double>(), 30.0);
  apply_override(r, "a.b.c=x");
  EXPECT_EQ(r["a"]["b"]["c"].as<std::string>(), "x");
}

TEST(Override, ListIndexAndAppend) {
  YAML::Node r = root();
  EXPECT_EQ(apply_override(r, "bodies[0].morison_members[1].cd=1.2"), "bodies[0].morison_members[1].cd");
  EXPECT_EQ(r["bodies"][0]["morison_members"][1]["cd"].as<double>(), 1.2);
  // index == size appends
  apply_override(r, "bodies[0].morison_members[2]={end_a: [0, 0, 0], end_b: [1, 0, 0], diameter: 1}");
  ASSERT_EQ(r["bodies"][0]["morison_members"].size(), 3u);
  EXPECT_EQ(r["bodies"][0]["morison_members"][2]["diameter"].as<double>(), 1.0);
  // a list that does not exist yet is created by appending at [0]
  apply_override(r, "outputs.points[0]={name: p, body: buoy, point: [0, 0, 0]}");
  ASSERT_TRUE(r["outputs"]["points"].IsSequence());
  EXPECT_EQ(r["outputs"]["points"].size(), 1u);
  // a value read as YAML gives a list
  apply_override(r, "analysis.frequency.headings_deg=[0, 45, 90]");
  EXPECT_EQ(r["analysis"]["frequency"]["headings_deg"].size(), 3u);
}

TEST(Override, BadPaths) {
  struct Bad {
    const char* assignment;
    const char* fragment;
  };
  const Bad bad[] = {
      {"environment.water_depth", "key.path=value"},
      {"=3", "key.path=value"},
      {"bodies[5].mass=1", "bodies[5]"},
      {"bodies[0].morison_members[7]=1", "out of range"},
      {"bodies[x].mass=1", "list index"},
      {"bodies[0.5].mass=1", "list index"},
      {"bodies[-1].mass=1", "list index"},
      {"bodies[0.mass=1", "']'"},
      {"coral.x=1", "not a mapping"},
      {"bodies.mass=1", "is a list"},
      {"name=[1, 2", "not valid YAML"},
  };
  for (const auto& b : bad) {
    YAML::Node r = root();
    InputError e = override_error(r, b.assignment);
    const std::string m = e.what();
    EXPECT_NE(m.find(b.fragment), std::string::npos)
        << "--set " << b.assignment << ": expected message containing '" << b.fragment << "', actual: " << m;
    EXPECT_NE(m.find("--set"), std::string::npos) << "message must name --set: " << m;
  }
}

TEST(Override, TypeChangeFromNumberToUnitString) {
  TempCase t(kCase);
  Case c = read_case(t.path(), {"environment.sea_states[0].waves.hs=3 m", "environment.water_depth=\"0.1 km\""});
  ASSERT_EQ(c.sea_states.size(), 1u);
  EXPECT_NEAR(c.sea_states[0].waves.hs, 3.0, 1e-12);
  EXPECT_NEAR(c.environment.water_depth, 100.0, 1e-9);
}

TEST(Override, LaterOverrideWins) {
  TempCase t(kCase);
  Case c = read_case(t.path(), {"bodies[0].mass=2e5", "bodies[0].mass=3e5 kg"});
  EXPECT_NEAR(c.bodies[0].mass, 3e5, 1e-6);
}

TEST(Override, ErrorsInOverriddenValuesNameSet) {
  TempCase t(kCase);
  struct Bad {
    std::string assignment;
    std::string key;       // key path in the message
    std::string fragment;  // part of the message
  };
  const Bad bad[] = {
      {"environment.water_depth=10 kg", "environment.water_depth", "dimension"},
      {"environment.sea_states[0].waves.hs=-3 m", "environment.sea_states[0].waves.hs", "must be > 0"},
      {"environment.sea_states[0].waves={spectrum: jonswap, hz: 3, tp: 8}", "environment.sea_states[0].waves.hz",
       "did you mean 'hs'"},
      {"environment.sea_states[0].waves={spectrum: jonswap, tp: 8}", "environment.sea_states[0].waves.hs",
       "required key is missing"},
      {"environment.water_dept=100", "environment.water_dept", "did you mean 'water_depth'"},
      {"bodies[0].mass=heavy", "bodies[0].mass", "not a number"},
      {"environment.sea_states=5", "environment.sea_states", "expected a list"},
  };
  for (const auto& b : bad) {
    try {
      read_case(t.path(), {b.assignment});
      ADD_FAILURE() << "--set " << b.assignment << ": expected InputError";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind("--set", 0), 0u) << "--set " << b.assignment << ": message must start with --set: " << m;
      EXPECT_EQ(e.where().key, b.key) << "--set " << b.assignment << ": " << m;
      EXPECT_NE(m.find(b.fragment), std::string::npos)
          << "--set " << b.assignment << ": expected '" << b.fragment << "' in: " << m;
      EXPECT_EQ(m.find("ovr.yaml"), std::string::npos) << "the case file did not hold this value: " << m;
    }
  }
}

TEST(Override, ErrorsElsewhereKeepFileAndLine) {
  // an override must not hide the location of an unrelated error in the file
  TempCase t(std::string(kCase) + "outputs:\n  points:\n    - {name: p, body: bouy, point: [0, 0, 0]}\n");
  try {
    read_case(t.path(), {"environment.water_depth=200"});
    ADD_FAILURE() << "expected InputError for an unknown body";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "ovr.yaml:18: outputs.points[0].body: no body named 'bouy' (did you mean 'buoy'?)");
  }
}
