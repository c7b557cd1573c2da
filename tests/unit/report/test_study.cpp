// Study files: parsing, matrix expansion, placeholders, errors with file:line:key, inputs hash.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "coral/report/study.hpp"

namespace fs = std::filesystem;
using namespace coral::report;

namespace {

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("coral_study_" + name + "_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& s) { std::ofstream(p) << s; }

std::string error_of(const std::string& text) {
  try {
    parse_study_text(text, "s.yaml", "/tmp");
  } catch (const coral::InputError& e) {
    return e.what();
  }
  return "";
}

const char* kMatrix = R"(coral_study: 1
name: tens
base_case: base.yaml
tool: coral-sim
arguments: [--no-plots]
set: {analysis.time.duration: 600}
variants:
  - name: decay-{model}
    tool: coral-decay
    matrix:
      model:
        linear: {set: {"tensioners[0].model": linear}}
        nonlinear: {set: {"tensioners[0].model": nonlinear, "tensioners[0].friction": 0.1}}
  - name: storm-{model}-{sea}-s{seed}
    set: {analysis.time.sea_state: "{sea}", analysis.time.seed: "{seed}"}
    matrix:
      model: [linear, nonlinear]
      sea: [10yr, 100yr, 1000yr]
      seed: [1, 2]
  - name: other
    case: other.yaml
    set: ["bodies[0].mass=4.2e7 kg"]
    tags: {model: linear}
)";

}  // namespace

TEST(Study, MatrixExpandsInOrderWithOverridesAndTools) {
  const Study s = parse_study_text(kMatrix, "s.yaml", "/cases");
  ASSERT_EQ(s.variants.size(), 2u + 12u + 1u);
  EXPECT_EQ(s.variants[0].name, "decay-linear");
  EXPECT_EQ(s.variants[0].tool, "coral-decay");
  ASSERT_EQ(s.variants[1].overrides.size(), 3u);
  EXPECT_EQ(s.variants[1].overrides[0], "analysis.time.duration=600");
  EXPECT_EQ(s.variants[1].overrides[1], "tensioners[0].model=nonlinear");
  EXPECT_EQ(s.variants[1].overrides[2], "tensioners[0].friction=0.1");
  // last axis varies fastest
  EXPECT_EQ(s.variants[2].name, "storm-linear-10yr-s1");
  EXPECT_EQ(s.variants[3].name, "storm-linear-10yr-s2");
  EXPECT_EQ(s.variants[4].name, "storm-linear-100yr-s1");
  EXPECT_EQ(s.variants[13].name, "storm-nonlinear-1000yr-s2");
  EXPECT_EQ(s.variants[13].tool, "coral-sim");
  ASSERT_EQ(s.variants[13].overrides.size(), 3u);
  EXPECT_EQ(s.variants[13].overrides[1], "analysis.time.sea_state=1000yr");
  EXPECT_EQ(s.variants[13].overrides[2], "analysis.time.seed=2");
  ASSERT_EQ(s.variants[13].axes.size(), 3u);
  EXPECT_EQ(s.variants[13].axes[1].second, "1000yr");
  EXPECT_EQ(s.variants[13].arguments, std::vector<std::string>{"--no-plots"});
  EXPECT_EQ(s.variants[13].case_file, fs::path("/cases/base.yaml"));
  EXPECT_EQ(s.variants[14].case_file, fs::path("/cases/other.yaml"));
  EXPECT_EQ(s.variants[14].overrides.back(), "bodies[0].mass=4.2e7 kg");
  EXPECT_EQ(s.variants[14].axes[0].first, "model");
}

TEST(Study, DefaultMatrixNameJoinsValues) {
  const Study s = parse_study_text("name: x\nbase_case: b.yaml\ntool: coral-rao\nvariants:\n"
                                   "  - matrix: {a: [1, 2], b: [p, q]}\n",
                                   "s.yaml", "/");
  ASSERT_EQ(s.variants.size(), 4u);
  EXPECT_EQ(s.variants[0].name, "1-p");
  EXPECT_EQ(s.variants[3].name, "2-q");
}

TEST(Study, UnknownKeysAndBadValuesNameFileLineKey) {
  const std::string e1 = error_of("name: x\nbase_case: b.yaml\ntool: coral-rao\nvariants:\n  - name: a\n    sett: {}\n");
  EXPECT_NE(e1.find("s.yaml:6"), std::string::npos) << e1;
  EXPECT_NE(e1.find("sett"), std::string::npos) << e1;
  const std::string e2 = error_of("name: x\nbase_case: b.yaml\ntool: coral-rao\nvariantz: []\n");
  EXPECT_NE(e2.find("s.yaml:4"), std::string::npos) << e2;
  EXPECT_NE(e2.find("variantz"), std::string::npos) << e2;
  const std::string e3 =
      error_of("name: x\nbase_case: b.yaml\ntool: coral-rao\nvariants:\n  - name: a-{nope}\n    matrix: {m: [1]}\n");
  EXPECT_NE(e3.find("{nope}"), std::string::npos) << e3;
  const std::string e4 =
      error_of("name: x\nbase_case: b.yaml\ntool: coral-rao\nvariants:\n  - name: a\n  - name: a\n");
  EXPECT_NE(e4.find("twice"), std::string::npos) << e4;
  const std::string e5 = error_of("name: x\nbase_case: b.yaml\ntool: rm\nvariants:\n  - name: a\n");
  EXPECT_NE(e5.find("s.yaml:3"), std::string::npos) << e5;
  const std::string e6 = error_of(
      "name: x\nbase_case: b.yaml\ntool: coral-rao\nvariants:\n  - name: a\nfigures:\n"
      "  - {name: f, title: T, xlabel: Time, ylabel: \"Heave [m]\", from: a.csv, x: t, y: z}\n");
  EXPECT_NE(e6.find("xlabel"), std::string::npos) << e6;
  EXPECT_NE(e6.find("unit"), std::string::npos) << e6;
  const std::string e7 = error_of(
      "name: x\nbase_case: b.yaml\ntool: coral-rao\nvariants:\n  - name: a\nquantities:\n"
      "  - {name: q, from: summary.json}\n");
  EXPECT_NE(e7.find("path"), std::string::npos) << e7;
  const std::string e8 = error_of(
      "name: x\nbase_case: b.yaml\ntool: coral-rao\nvariants:\n  - name: a\nquantities:\n"
      "  - {name: q, from: r.csv, column: c}\ntables:\n  - {name: t, title: T, quantities: [q, r]}\n");
  EXPECT_NE(e8.find("s.yaml:9"), std::string::npos) << e8;
  const std::string e9 = error_of(
      "name: x\nbase_case: b.yaml\ntool: coral-rao\nvariants:\n  - name: a\n    arguments: [-o, elsewhere]\n");
  EXPECT_NE(e9.find("output folder"), std::string::npos) << e9;
  const std::string e10 = error_of("name: x\ntool: coral-rao\nvariants:\n  - name: a\n");
  EXPECT_NE(e10.find("no case file"), std::string::npos) << e10;
}

TEST(Study, ValidErrorlessMessagesAreEmptyForAGoodStudy) {
  EXPECT_EQ(error_of("name: x\nbase_case: b.yaml\ntool: coral-rao\nvariants:\n  - name: a\n"), "");
}

TEST(Study, GlobAndSubstitute) {
  EXPECT_TRUE(glob_match("storm-*-100yr", "storm-linear-100yr"));
  EXPECT_FALSE(glob_match("storm-*-100yr", "storm-linear-1000yr"));
  EXPECT_TRUE(glob_match("a?c", "abc"));
  EXPECT_TRUE(glob_match("*", ""));
  EXPECT_TRUE(selected({}, "anything"));
  EXPECT_FALSE(selected({"x*"}, "y"));
  EXPECT_EQ(substitute("r-{m}-{s}", {{"m", "lin"}, {"s", "10yr"}}, {}), "r-lin-10yr");
  EXPECT_EQ(substitute("{a: 1}", {}, {}), "{a: 1}");  // YAML flow maps are left alone
  EXPECT_THROW(substitute("{zz}", {{"m", "1"}}, {}), coral::InputError);
}

TEST(Study, HashFollowsResolvedCaseToolArgumentsAndBinary) {
  const fs::path d = temp_dir("hash");
  write(d / "base.yaml", "coral: 1\nname: c\nbodies:\n  - {name: b, mass: 10}\n");
  write(d / "s.yaml", "name: h\nbase_case: base.yaml\ntool: coral-rao\nvariants:\n"
                      "  - name: a\n  - name: b\n    set: {\"bodies[0].mass\": 20}\n  - name: c\n    arguments: [--x]\n");
  const Study s = parse_study(d / "s.yaml");
  ASSERT_EQ(s.variants.size(), 3u);
  const std::string ra = resolved_case_text(s.variants[0]), rb = resolved_case_text(s.variants[1]);
  EXPECT_NE(ra.find("mass: 10"), std::string::npos) << ra;
  EXPECT_NE(rb.find("mass: 20"), std::string::npos) << rb;
  const std::string ha = variant_hash(s.variants[0], ra, "size=1 mtime=2");
  EXPECT_EQ(ha.size(), 16u);
  EXPECT_EQ(ha, variant_hash(s.variants[0], resolved_case_text(s.variants[0]), "size=1 mtime=2"));
  EXPECT_NE(ha, variant_hash(s.variants[1], rb, "size=1 mtime=2"));
  EXPECT_NE(ha, variant_hash(s.variants[2], resolved_case_text(s.variants[2]), "size=1 mtime=2"));
  EXPECT_NE(ha, variant_hash(s.variants[0], ra, "size=1 mtime=3"));
  // --set on the study file itself
  const Study s2 = parse_study(d / "s.yaml", {"tool=coral-static"});
  EXPECT_EQ(s2.variants[0].tool, "coral-static");
  EXPECT_EQ(fnv1a_hex(""), "cbf29ce484222325");  // FNV-1a 64 offset basis
  fs::remove_all(d);
}
