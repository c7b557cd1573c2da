// CaseNode: source locations (file, line, key path), unknown-key suggestions,
// required keys, typed reads with units and the checks' messages.
#include <gtest/gtest.h>

#include <string>

#include "coral/core/error.hpp"
#include "coral/io/yaml_node.hpp"

using namespace coral;
using namespace coral::io;

namespace {

// Line numbers are 1-based; the comment on each line is its number.
const char* kDoc =
    "coral: 1                      # 1\n"
    "environment:                  # 2\n"
    "  water_depth: 914.4          # 3\n"
    "  water_density: \"1025 kg/m^3\" # 4\n"
    "bodies:                       # 5\n"
    "  - name: spar                # 6\n"
    "    mass: \"4.177e4 t\"         # 7\n"
    "    morison_members:          # 8\n"
    "      - name: a               # 9\n"
    "        cd: 0.6               # 10\n"
    "      - name: b               # 11\n"
    "        end_a: [0, 0, 0]      # 12\n"
    "        cd: 0.7               # 13\n"
    "    position: [1, 2,          # 14\n"
    "               3]             # 15\n"
    "    heading_deg: \"0.5 rad\"    # 16\n"
    "    flag: yes                 # 17\n";

CaseNode doc() { return CaseNode::load_string(kDoc, "case.yaml"); }

/// Runs f, expects an InputError and returns it (message in the failure output).
template <class F>
InputError expect_input_error(F f, const std::string& context) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << context << ": expected InputError, nothing thrown";
  return InputError({}, "");
}

}  // namespace

TEST(CaseNode, LinesOfNestedKeysAndListItems) {
  CaseNode r = doc();
  EXPECT_EQ(r["environment"]["water_depth"].line(), 3);
  EXPECT_EQ(r["environment"]["water_density"].line(), 4);
  CaseNode b0 = r["bodies"].at(0);
  EXPECT_EQ(b0.line(), 6) << "a list item (map) starts at its first key";
  EXPECT_EQ(b0["mass"].line(), 7);
  CaseNode m1 = b0["morison_members"].at(1);
  EXPECT_EQ(m1.line(), 11);
  EXPECT_EQ(m1["cd"].line(), 13);
  EXPECT_EQ(m1["end_a"].at(2).line(), 12);
  EXPECT_EQ(b0["position"].at(2).line(), 15) << "flow list item on a continuation line";
}

TEST(CaseNode, KeyPaths) {
  CaseNode r = doc();
  CaseNode cd = r["bodies"].at(0)["morison_members"].at(1)["cd"];
  EXPECT_EQ(cd.path(), "bodies[0].morison_members[1].cd");
  EXPECT_EQ(r["environment"]["water_depth"].path(), "environment.water_depth");
  EXPECT_EQ(r["bodies"].at(0)["position"].at(2).path(), "bodies[0].position[2]");
  SourceLocation w = cd.where();
  EXPECT_EQ(w.file, "case.yaml");
  EXPECT_EQ(w.line, 13);
  EXPECT_EQ(w.str(), "case.yaml:13: bodies[0].morison_members[1].cd");
  auto e = expect_input_error([&] { cd.positive(-cd.number()); }, "negative cd");
  EXPECT_STREQ(e.what(), "case.yaml:13: bodies[0].morison_members[1].cd: must be > 0 (got -0.7)");
}

TEST(CaseNode, TypedReadsWithUnits) {
  CaseNode r = doc();
  EXPECT_NEAR(r["environment"]["water_depth"].quantity(dim::length), 914.4, 1e-12);
  EXPECT_NEAR(r["environment"]["water_density"].quantity(dim::density), 1025.0, 1e-12);
  EXPECT_NEAR(r["bodies"].at(0)["mass"].quantity(dim::mass), 4.177e7, 1e-3);
  EXPECT_NEAR(r["bodies"].at(0)["heading_deg"].degrees(), 28.6479, 1e-4);
  EXPECT_TRUE(r["bodies"].at(0)["flag"].boolean());
  EXPECT_EQ(r["coral"].integer(), 1);
  Vec3 p = r["bodies"].at(0)["position"].vec3(dim::length);
  EXPECT_NEAR(p.z(), 3.0, 0.0);
  EXPECT_NEAR(r.quantity_or("absent", dim::length, 7.5), 7.5, 0.0);
  EXPECT_EQ(r.str_or("name", "dflt"), "dflt");
}

TEST(CaseNode, WrongDimensionNamesLocation) {
  CaseNode r = CaseNode::load_string("environment:\n  water_depth: 10 kg\n", "u.yaml");
  auto e = expect_input_error([&] { r["environment"]["water_depth"].quantity(dim::length); }, "10 kg as length");
  const std::string m = e.what();
  EXPECT_EQ(m.rfind("u.yaml:2: environment.water_depth: ", 0), 0u) << m;
  EXPECT_NE(m.find("10 kg"), std::string::npos) << m;
}

TEST(CaseNode, NonNumericValue) {
  CaseNode r = CaseNode::load_string("a:\n  b: heavy\n  c: [1, x]\n", "n.yaml");
  auto e = expect_input_error([&] { r["a"]["b"].number(); }, "heavy");
  EXPECT_NE(std::string(e.what()).find("n.yaml:2: a.b: expected a number (got 'heavy')"), std::string::npos)
      << e.what();
  auto f = expect_input_error([&] { r["a"]["c"].quantities(dim::length); }, "list with x");
  EXPECT_EQ(f.where().key, "a.c[1]") << f.what();
  EXPECT_EQ(f.where().line, 3) << f.what();
}

TEST(CaseNode, UnknownKeySuggestsClosest) {
  CaseNode r = CaseNode::load_string("environment:\n  water_dept: 100\n  gravity: 9.8\n", "k.yaml");
  auto e = expect_input_error(
      [&] { r["environment"].allow_keys({"water_depth", "water_density", "gravity", "air_density", "sea_states"}); },
      "water_dept");
  const std::string m = e.what();
  EXPECT_EQ(m, "k.yaml:2: environment.water_dept: unknown key 'water_dept'; did you mean 'water_depth'?") << m;
  // far from every valid key: lists them
  CaseNode s = CaseNode::load_string("temperature: 4\n", "t.yaml");
  auto f = expect_input_error([&] { s.allow_keys({"coral", "name"}); }, "temperature");
  EXPECT_NE(std::string(f.what()).find("valid keys here: coral name"), std::string::npos) << f.what();
}

TEST(CaseNode, DuplicateKeyIsRejected) {
  CaseNode r = CaseNode::load_string("body:\n  mass: 1\n  name: x\n  mass: 2\n", "d.yaml");
  auto e = expect_input_error([&] { r["body"].allow_keys({"mass", "name"}); }, "duplicate mass");
  EXPECT_EQ(e.where().line, 4) << e.what();
  EXPECT_NE(std::string(e.what()).find("duplicate key 'mass'"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
}

TEST(CaseNode, RequiredKeyMissing) {
  CaseNode r = doc();
  auto e = expect_input_error([&] { r["environment"].required("gravity"); }, "gravity");
  EXPECT_STREQ(e.what(), "case.yaml:3: environment.gravity: required key is missing");
  auto f = expect_input_error([&] { r["bodies"].at(0)["morison_members"].at(0).required("end_b"); }, "end_b");
  EXPECT_STREQ(f.what(), "case.yaml:9: bodies[0].morison_members[0].end_b: required key is missing");
  // a key with no value counts as missing
  CaseNode n = CaseNode::load_string("a:\n  b:\n  c: 1\n", "null.yaml");
  auto g = expect_input_error([&] { n["a"].required("b"); }, "null b");
  EXPECT_EQ(g.where().key, "a.b") << g.what();
  EXPECT_EQ(g.where().line, 2) << g.what();
}

TEST(CaseNode, ShapeErrors) {
  CaseNode r = doc();
  auto e = expect_input_error([&] { r["environment"].str(); }, "map as scalar");
  EXPECT_NE(std::string(e.what()).find("expected a single value"), std::string::npos) << e.what();
  auto f = expect_input_error([&] { r["environment"].at(0); }, "map as list");
  EXPECT_NE(std::string(f.what()).find("expected a list"), std::string::npos) << f.what();
  auto g = expect_input_error([&] { r["bodies"]["name"]; }, "list as map");
  EXPECT_NE(std::string(g.what()).find("expected a mapping"), std::string::npos) << g.what();
  auto h = expect_input_error([&] { r["bodies"].at(0)["position"].matrix(2, 2, dim::length); }, "matrix");
  EXPECT_NE(std::string(h.what()).find("2x2 matrix"), std::string::npos) << h.what();
  auto i = expect_input_error([&] { r["bodies"].at(0)["position"].quantities(dim::length, 2); }, "size");
  EXPECT_NE(std::string(i.what()).find("expected 2 values (got 3)"), std::string::npos) << i.what();
}

TEST(CaseNode, BooleanAndIntegerChecks) {
  CaseNode r = CaseNode::load_string("a: True\nb: maybe\nc: 1.5\nd: 3\n", "b.yaml");
  EXPECT_TRUE(r["a"].boolean()) << "YAML 1.2 core schema spells True";
  auto e = expect_input_error([&] { r["b"].boolean(); }, "maybe");
  EXPECT_NE(std::string(e.what()).find("b.yaml:2: b: expected true or false (got 'maybe')"), std::string::npos)
      << e.what();
  auto f = expect_input_error([&] { r["c"].integer(); }, "1.5");
  EXPECT_NE(std::string(f.what()).find("expected an integer"), std::string::npos) << f.what();
  EXPECT_EQ(r["d"].integer(), 3);
  auto g = expect_input_error([&] { r["d"].in_range(3.0, 0.0, 1.0, "m"); }, "range");
  EXPECT_NE(std::string(g.what()).find("must be in [0, 1] (got 3 m)"), std::string::npos) << g.what();
}

TEST(CaseNode, SyntaxErrorHasLine) {
  try {
    CaseNode::load_string("a: 1\nb: [1, 2\nc: 3\n", "s.yaml");
    ADD_FAILURE() << "expected a YAML syntax error";
  } catch (const InputError& e) {
    EXPECT_GT(e.where().line, 0) << e.what();
    EXPECT_NE(std::string(e.what()).find("s.yaml:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("YAML syntax error"), std::string::npos) << e.what();
  }
  try {
    CaseNode::load_string("a: 1\n  b: 2\n", "i.yaml");
    ADD_FAILURE() << "expected a YAML syntax error (bad indentation)";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 2) << e.what();
  }
}

TEST(CaseNode, LoadFileErrors) {
  try {
    CaseNode::load_file("/nonexistent/dir/no_such_case.yaml");
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_case.yaml"), std::string::npos) << e.what();
  }
  try {
    CaseNode::load_file(CORAL_SOURCE_DIR);
    ADD_FAILURE() << "expected InputError for a folder";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("folder"), std::string::npos) << e.what();
  }
}

TEST(CaseNode, FilePathRelativeToCase) {
  CaseNode r = CaseNode::load_string("p: ../data/x\nq: /abs/y\n", "/cases/sub/c.yaml");
  EXPECT_EQ(r["p"].file_path(), std::filesystem::path("/cases/sub/../data/x"));
  EXPECT_EQ(r["q"].file_path(), std::filesystem::path("/abs/y"));
}
