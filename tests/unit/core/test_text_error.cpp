// Text helpers (closest-match suggestions, number formatting) and the message
// format of coral::InputError ("file:line: key: message").
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "coral/core/error.hpp"
#include "coral/core/text.hpp"

using namespace coral;

TEST(Text, EditDistance) {
  EXPECT_EQ(edit_distance("water_depth", "water_depth"), 0u);
  EXPECT_EQ(edit_distance("water_dept", "water_depth"), 1u);
  EXPECT_EQ(edit_distance("jonswop", "jonswap"), 1u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("Mass", "mass"), 0u) << "comparison ignores case";
}

TEST(Text, ClosestMatch) {
  const std::vector<std::string> keys{"water_depth", "water_density", "gravity", "air_density", "sea_states"};
  EXPECT_EQ(closest_match("water_dept", keys), "water_depth");
  EXPECT_EQ(closest_match("waterdepth", keys), "water_depth");
  EXPECT_EQ(closest_match("gravty", keys), "gravity");
  EXPECT_EQ(closest_match("seastates", keys), "sea_states");
  EXPECT_EQ(closest_match("temperature", keys), "") << "nothing close: no suggestion";
  EXPECT_EQ(closest_match("x", std::vector<std::string>{}), "");
}

TEST(Text, FormatNumber) {
  EXPECT_EQ(format_number(1.5), "1.5");
  EXPECT_EQ(format_number(-1.2e9, 6), "-1.2e+09");
  EXPECT_EQ(format_number(0.1 + 0.2, 6), "0.3");
  EXPECT_EQ(format_number(3.0), "3");
}

TEST(Text, SplitWhitespace) {
  auto v = split_whitespace("  a\tbb  c \r\n");
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0], "a");
  EXPECT_EQ(v[1], "bb");
  EXPECT_EQ(v[2], "c");
  EXPECT_TRUE(split_whitespace("   ").empty());
}

TEST(Error, MessageFormat) {
  InputError e({"spar.yaml", 42, "lines[3].segments[0].ea"}, "must be > 0 (got -1.2e9 N)");
  EXPECT_STREQ(e.what(), "spar.yaml:42: lines[3].segments[0].ea: must be > 0 (got -1.2e9 N)");
  EXPECT_EQ(e.where().line, 42);
  EXPECT_EQ(e.message(), "must be > 0 (got -1.2e9 N)");
  EXPECT_EQ(InputError({"a.yaml", 0, "k"}, "m").what(), std::string("a.yaml: k: m"));
  EXPECT_EQ(InputError({"a.yaml", 3, ""}, "m").what(), std::string("a.yaml:3: m"));
  EXPECT_EQ(InputError({"", 0, ""}, "m").what(), std::string("m"));
  EXPECT_EQ(InputError({"", 0, "k"}, "m").what(), std::string("k: m"));
  EXPECT_EQ(InputError({"", 5, ""}, "m").what(), std::string("line 5: m"));
}

TEST(Error, Hierarchy) {
  try {
    throw InputError({"x", 1, "k"}, "m");
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("x:1: k: m"), std::string::npos) << e.what();
  }
  EXPECT_EQ(static_cast<int>(ExitCode::kInput), 1);
  EXPECT_EQ(static_cast<int>(ExitCode::kNumerical), 2);
  EXPECT_EQ(static_cast<int>(ExitCode::kInternal), 3);
}
