// Study data extraction, tables with percentage differences, and the bundle files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "coral/io/csv.hpp"
#include "coral/io/json.hpp"
#include "coral/report/bundle.hpp"

namespace fs = std::filesystem;
using namespace coral::report;

namespace {

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("coral_bundle_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
void write(const fs::path& p, const std::string& s) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << s;
}
std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const char* kStudy = R"(name: t
base_case: base.yaml
tool: coral-rao
variants:
  - name: "{m}-{sea}"
    matrix: {m: [lin, non], sea: [a, b]}
quantities:
  - {name: heave, label: Heave std, unit: m, from: stats.csv, select: {channel: heave}, column: std, precision: 4}
  - {name: pmax, label: Pitch max, unit: deg, from: stats.csv, select: {channel: pitch}, column: max, reduce: abs_max}
  - {name: tn, label: Heave period, unit: s, from: summary.json, path: natural_periods, select: {dof: heave}, column: period_s}
  - {name: mass, from: summary.json, path: "bodies[0].mass", scale: 0.001, unit: t, precision: 6}
tables:
  - {name: stats, title: Statistics, quantities: [heave, pmax, tn, mass], reference: "lin-{sea}"}
)";

}  // namespace

TEST(StudyData, QuantitiesFromCsvAndJson) {
  const fs::path d = temp_dir("q");
  write(d / "stats.csv", "channel,std,max\nheave,1.234567,3\npitch,0.5,-7.25\npitch,0.4,2.0\n");
  write(d / "summary.json", R"({"natural_periods":[{"dof":"surge","period_s":270},{"dof":"heave","period_s":22.4}],
                               "bodies":[{"mass":4.17727e7}]})");
  const Study s = parse_study_text(kStudy, "s.yaml", d);
  const auto heave = read_quantity(*s.quantity("heave"), d);
  ASSERT_TRUE(heave.ok) << heave.error;
  EXPECT_DOUBLE_EQ(heave.value, 1.234567);
  const auto pmax = read_quantity(*s.quantity("pmax"), d);
  ASSERT_TRUE(pmax.ok) << pmax.error;
  EXPECT_DOUBLE_EQ(pmax.value, 7.25);
  const auto tn = read_quantity(*s.quantity("tn"), d);
  ASSERT_TRUE(tn.ok) << tn.error;
  EXPECT_DOUBLE_EQ(tn.value, 22.4);
  const auto mass = read_quantity(*s.quantity("mass"), d);
  ASSERT_TRUE(mass.ok) << mass.error;
  EXPECT_NEAR(mass.value, 41772.7, 1e-6);
  // two pitch rows without a reduction: an explained failure, not a guess
  QuantitySpec q = *s.quantity("pmax");
  q.reduce = Reduce::kSingle;
  const auto bad = read_quantity(q, d);
  EXPECT_FALSE(bad.ok);
  EXPECT_NE(bad.error.find("2 rows match"), std::string::npos) << bad.error;
  q.file = "nope.csv";
  EXPECT_NE(read_quantity(q, d).error.find("not written"), std::string::npos);
  EXPECT_TRUE(cell_matches("0", "0.0"));
  EXPECT_FALSE(cell_matches("heave", "surge"));
  fs::remove_all(d);
}

TEST(StudyData, RoundingAndPercentFormat) {
  EXPECT_EQ(format_significant(22.42746905, 4), "22.43");
  EXPECT_DOUBLE_EQ(round_significant(22.42746905, 4), 22.43);
  EXPECT_EQ(format_percent(12.345, 1), "+12.3");
  EXPECT_EQ(format_percent(-0.04, 1), "+0.0");
  EXPECT_EQ(format_percent(-3.96, 1), "-4.0");
  EXPECT_EQ(base64_encode("Man"), "TWFu");
  EXPECT_EQ(base64_encode("Ma"), "TWE=");
  EXPECT_EQ(base64_encode("M"), "TQ==");
  EXPECT_EQ(html_escape("<a&'\">"), "&lt;a&amp;&#39;&quot;&gt;");
}

TEST(Bundle, TablesWithTemplatedReferenceAndSummaryEqualsPrintedNumbers) {
  const fs::path d = temp_dir("b");
  const Study s = parse_study_text(kStudy, "s.yaml", d);
  std::vector<VariantRecord> recs;
  const double heave[4] = {1.0, 2.0, 1.5, 2.5};  // lin-a lin-b non-a non-b
  for (size_t i = 0; i < s.variants.size(); ++i) {
    VariantRecord r;
    r.variant = &s.variants[i];
    r.folder = d / "variants" / s.variants[i].name;
    r.status = i == 3 ? VariantRecord::Status::kFailed : VariantRecord::Status::kDone;
    if (i == 3) r.message = "exit code 2";
    write(r.folder / "out" / "stats.csv", "channel,std,max\nheave," + std::to_string(heave[i]) + ",0\npitch,0,1.5\n");
    write(r.folder / "out" / "summary.json",
          R"({"natural_periods":[{"dof":"heave","period_s":22.4}],"bodies":[{"mass":4.17727e7}]})");
    recs.push_back(r);
  }
  std::vector<std::string> problems;
  read_values(s, recs);
  const auto tables = compute_tables(s, recs, problems);
  ASSERT_EQ(tables.size(), 1u);
  const auto& t = tables[0];
  ASSERT_EQ(t.columns.size(), 8u);
  ASSERT_EQ(t.rows.size(), 4u);
  EXPECT_EQ(t.rows[2].variant, "non-a");
  EXPECT_EQ(t.rows[2].reference, "lin-a");
  EXPECT_EQ(t.rows[2].cells[1].text, "+50.0");  // (1.5 - 1.0) / 1.0
  EXPECT_EQ(t.rows[0].cells[1].text, "+0.0");
  EXPECT_EQ(t.rows[3].cells[0].text, "—");       // failed variant
  EXPECT_TRUE(problems.empty()) << problems.front();  // the failed variant is reported once, by write_bundle

  const BundleSummary bs = write_bundle(s, recs, d, "coral-report s.yaml", false);
  EXPECT_FALSE(bs.complete);
  ASSERT_EQ(bs.problems.size(), 1u);
  EXPECT_EQ(bs.problems[0], "variant non-b is failed: exit code 2");
  for (const char* f : {"report.html", "report.md", "summary.json", "tables/stats.csv"})
    EXPECT_TRUE(fs::exists(d / f)) << f;
  const auto j = coral::io::read_json_file((d / "summary.json").string());
  EXPECT_FALSE(j.at("complete").boolean());
  EXPECT_EQ(j.at("missing_variants").size(), 1u);
  // every number of the CSV table equals summary.json
  const auto csv = coral::io::read_csv((d / "tables/stats.csv").string());
  const auto& rows = j.at("tables").at(0).at("rows");
  ASSERT_EQ(csv.rows.size(), rows.size());
  size_t compared = 0;
  for (size_t r = 0; r < csv.rows.size(); ++r)
    for (size_t c = 2; c < csv.header.size(); ++c) {
      const auto& v = rows.at(r).at("values").at(c - 2);
      const std::string& cell = csv.rows[r][c];
      if (cell.empty()) {
        EXPECT_TRUE(v.is_null()) << "row " << r << " col " << csv.header[c];
        continue;
      }
      ASSERT_TRUE(v.is_number()) << "row " << r << " col " << csv.header[c];
      EXPECT_EQ(std::stod(cell), v.number()) << "row " << r << " col " << csv.header[c] << " csv " << cell;
      ++compared;
    }
  EXPECT_EQ(compared, 3u * 8u);
  const std::string html = slurp(d / "report.html");
  EXPECT_NE(html.find("Incomplete report"), std::string::npos);
  EXPECT_NE(html.find("non-b"), std::string::npos);
  fs::remove_all(d);
}
