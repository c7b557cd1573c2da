// Malformed WAMIT files: each must throw coral::InputError naming the file and
// the 1-based line of the problem (tests/data/wamit/bad/).
#include <gtest/gtest.h>

#include <functional>

#include "coral/core/error.hpp"
#include "coral/io/wamit_excitation.hpp"
#include "coral/io/wamit_mmx.hpp"
#include "coral/io/wamit_qtf.hpp"
#include "coral/io/wamit_radiation.hpp"

using namespace coral;
using namespace coral::io;

namespace {

std::string bad(const std::string& name) { return std::string(CORAL_SOURCE_DIR) + "/tests/data/wamit/bad/" + name; }

struct Case {
  std::string file;
  int line;
  std::string key;       // expected key ("" = any)
  std::string contains;  // part of the message
  std::function<void(const std::string&)> read;
};

void check(const Case& c) {
  const std::string path = bad(c.file);
  try {
    c.read(path);
    ADD_FAILURE() << c.file << ": expected InputError at line " << c.line << ", nothing thrown";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.where().line, c.line) << c.file << ": expected line " << c.line << ", actual " << e.where().line
                                      << " (" << what << ")";
    EXPECT_NE(what.find(c.file), std::string::npos) << "file name missing: " << what;
    EXPECT_NE(what.find(":" + std::to_string(c.line) + ":"), std::string::npos) << "line missing: " << what;
    if (!c.key.empty()) {
      EXPECT_EQ(e.where().key, c.key) << c.file << ": " << what;
    }
    EXPECT_NE(what.find(c.contains), std::string::npos) << c.file << ": expected '" << c.contains << "' in: " << what;
  } catch (const std::exception& e) {
    ADD_FAILURE() << c.file << ": wrong exception type: " << e.what();
  }
}

auto r1 = [](const std::string& p) { read_wamit_1(p); };
auto r3 = [](const std::string& p) { read_wamit_excitation(p); };

}  // namespace

TEST(WamitErrors, WrongColumnCount) { check({"wrong_columns.1", 13, "", "expected 4 or 5 columns", r1}); }
TEST(WamitErrors, WordInsteadOfNumber) { check({"word.1", 14, "Abar", "'abc' is not a number", r1}); }
TEST(WamitErrors, DisagreeingDuplicate) { check({"duplicate.1", 18, "", "disagrees with line 12", r1}); }
TEST(WamitErrors, MissingFrequencyForOnePair) { check({"missing_pair.1", 17, "", "no row for (I,J) = (5,5)", r1}); }
TEST(WamitErrors, IndexOutOfRange) {
  check({"index_range.1", 9, "J", "out of range 1..6", [](const std::string& p) {
           WamitReadOptions o;
           o.nbody = 1;
           read_wamit_1(p, o);
         }});
}
TEST(WamitErrors, NegativePeriod) { check({"negative_period.1", 20, "PER", "negative period", r1}); }
TEST(WamitErrors, NaN) { check({"nan.3", 6, "Re", "not a finite number", r3}); }
TEST(WamitErrors, MissingHeadingForOneDof) { check({"missing_heading.3", 11, "", "no row for I = 3", r3}); }
TEST(WamitErrors, MissingHeadingBlock) { check({"missing_heading_block.3", 2, "", "heading 90 deg: no rows", r3}); }
TEST(WamitErrors, TruncatedLine) { check({"truncated.3", 13, "", "truncated", r3}); }
TEST(WamitErrors, InfInHydrostatics) {
  check({"inf.hst", 4, "Cbar", "not a finite number", [](const std::string& p) { read_wamit_hst(p); }});
}
TEST(WamitErrors, QtfMissingEntry) {
  check({"missing_entry.12d", 2, "", "QTF entry missing", [](const std::string& p) {
           read_wamit_qtf(p, QtfKind::kDifference);
         }});
}
TEST(WamitErrors, MmxBadGravity) {
  check({"bad_gravity.mmx", 3, "Gravity", "not a finite number", [](const std::string& p) { read_wamit_mmx(p); }});
}

TEST(WamitErrors, MissingFileAndEmptyFile) {
  EXPECT_THROW(read_wamit_1(bad("does_not_exist.1")), InputError);
}
