// CSV writer quoting and reader round trip; JSON dump/parse round trip
// (escapes, non-finite numbers -> null) and strict parse errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <unistd.h>

#include "coral/core/error.hpp"
#include "coral/io/csv.hpp"
#include "coral/io/json.hpp"

using namespace coral;
using namespace coral::io;

namespace {

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("coral_csvjson_" + std::to_string(::getpid()) + "_" + name);
}

}  // namespace

TEST(Csv, Quoting) {
  EXPECT_EQ(csv_escape("plain"), "plain");
  EXPECT_EQ(csv_escape("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_escape("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_escape("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csv_escape("cr\r"), "\"cr\r\"");
  EXPECT_EQ(csv_escape(""), "");
}

TEST(Csv, WriterFormatsNumbers) {
  std::ostringstream s;
  CsvWriter w(s, {"name", "x", "n"});
  w.row({std::string("a"), 0.1 + 0.2, 7L});
  w.row({std::string("b"), 1.0 / 3.0, -1L});
  EXPECT_EQ(s.str(), "name,x,n\na,0.3,7\nb,0.3333333333,-1\n");
  EXPECT_THROW(w.row({std::string("short")}), std::logic_error);
}

TEST(Csv, RoundTrip) {
  const auto path = temp_file("rt.csv");
  const std::vector<std::string> texts{"plain", "a,b", "say \"hi\"", "two\nlines", "", " padded ", "semi;colon"};
  const std::vector<double> values{0.0, -1.5e-300, 6.02214076e23, 1.0 / 3.0, 1e10, -0.0, 123456.789};
  {
    std::ofstream out(path);
    CsvWriter w(out, {"label", "value, with comma", "i"});
    for (size_t i = 0; i < texts.size(); ++i) w.row({texts[i], values[i], static_cast<long>(i)});
  }
  CsvTable t = read_csv(path.string());
  std::filesystem::remove(path);
  ASSERT_EQ(t.header.size(), 3u);
  EXPECT_EQ(t.header[1], "value, with comma");
  ASSERT_EQ(t.rows.size(), texts.size());
  for (size_t i = 0; i < texts.size(); ++i) {
    EXPECT_EQ(t.rows[i][0], texts[i]) << "row " << i;
    const double v = t.number(i, "value, with comma");
    EXPECT_NEAR(v, values[i], 1e-9 * std::abs(values[i])) << "row " << i << ": expected " << values[i] << ", actual " << v;
    EXPECT_NEAR(t.number(i, "i"), static_cast<double>(i), 0.0);
  }
  EXPECT_THROW(t.column("nope"), std::out_of_range);
  EXPECT_THROW(t.number(0, "label"), std::invalid_argument);
}

TEST(Csv, ReaderErrorsHaveLines) {
  const auto path = temp_file("bad.csv");
  std::ofstream(path) << "a,b\n1,2\n3\n";
  try {
    read_csv(path.string());
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 3) << e.what();
    EXPECT_NE(std::string(e.what()).find("expected 2 columns, got 1"), std::string::npos) << e.what();
  }
  std::ofstream(path) << "a,b\n1,\"2\n";
  try {
    read_csv(path.string());
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 2) << e.what();
    EXPECT_NE(std::string(e.what()).find("unterminated"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
  EXPECT_THROW(read_csv("/nonexistent/x.csv"), InputError);
}

TEST(Csv, CrLfInput) {
  const auto path = temp_file("crlf.csv");
  std::ofstream(path) << "a,b\r\n1,2\r\n";
  CsvTable t = read_csv(path.string());
  std::filesystem::remove(path);
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.header[1], "b");
  EXPECT_EQ(t.rows[0][1], "2");
}

TEST(Json, DumpAndParseRoundTrip) {
  Json j = Json::object();
  j["name"] = "quote \" backslash \\ newline \n tab \t cr \r bell \x07 end";
  j["utf8"] = "\xc3\xa9t\xc3\xa9 \xe2\x82\xac";
  j["pi"] = 3.14159265358979;
  j["tiny"] = -1.25e-300;
  j["int"] = 42;
  j["flag"] = true;
  j["nothing"] = nullptr;
  j["list"] = Json::numbers({1.0, 2.5, -3.0});
  Json nested = Json::array();
  nested.push_back(Json::object());
  nested.push_back("s");
  j["nested"] = nested;
  j["empty_obj"] = Json::object();
  j["empty_arr"] = Json::array();
  for (int indent : {0, 2}) {
    const std::string text = j.dump(indent);
    Json k = Json::parse(text);
    EXPECT_EQ(k.at("name").string(), j.at("name").string()) << text;
    EXPECT_EQ(k.at("utf8").string(), j.at("utf8").string());
    EXPECT_NEAR(k.at("pi").number(), 3.14159265358979, 1e-9);
    EXPECT_NEAR(k.at("tiny").number(), -1.25e-300, 1e-309);
    EXPECT_EQ(k.at("int").number(), 42.0);
    EXPECT_TRUE(k.at("flag").boolean());
    EXPECT_TRUE(k.at("nothing").is_null());
    ASSERT_EQ(k.at("list").size(), 3u);
    EXPECT_EQ(k.at("list").at(1).number(), 2.5);
    EXPECT_TRUE(k.at("nested").at(0).is_object());
    EXPECT_EQ(k.at("nested").at(1).string(), "s");
    EXPECT_TRUE(k.at("empty_obj").is_object());
    EXPECT_TRUE(k.at("empty_arr").is_array());
    EXPECT_EQ(k.dump(indent), text) << "dump of the parsed value is identical";
  }
  // key order is insertion order
  EXPECT_EQ(j.object_items().front().first, "name");
  EXPECT_EQ(j.object_items().back().first, "empty_arr");
}

TEST(Json, NonFiniteBecomesNull) {
  Json j = Json::object();
  j["nan"] = std::numeric_limits<double>::quiet_NaN();
  j["inf"] = std::numeric_limits<double>::infinity();
  j["list"] = Json::numbers({1.0, -std::numeric_limits<double>::infinity()});
  const std::string text = j.dump(0);
  EXPECT_EQ(text, "{\"nan\":null,\"inf\":null,\"list\":[1, null]}");
  Json k = Json::parse(text);
  EXPECT_TRUE(k.at("nan").is_null());
  EXPECT_TRUE(k.at("list").at(1).is_null());
}

TEST(Json, ParseEscapes) {
  Json j = Json::parse(R"({"a": "x\u00e9y\u20ac\"\\\/\b\f", "s": "\ud83d\ude00"})");
  EXPECT_EQ(j.at("a").string(), "x\xc3\xa9y\xe2\x82\xac\"\\/\b\f");
  EXPECT_EQ(j.at("s").string(), "\xf0\x9f\x98\x80") << "surrogate pair decodes to one UTF-8 code point";
}

TEST(Json, StrictParseErrors) {
  const char* bad[] = {"",          "{",         "[1, 2",      "{\"a\" 1}",    "{\"a\": 1,}", "[1,]",
                       "tru",       "\"abc",     "1.2.3",      "1e",           "-",           "01x",
                       "{\"a\":1} x", "\"\\u12\"", "\"\\uZZZZ\"", "{a: 1}",       "[1 2]",       "\"\\q\""};
  for (const char* t : bad) {
    try {
      Json j = Json::parse(t);
      ADD_FAILURE() << "'" << t << "': expected a parse error, got " << j.dump(0);
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("offset"), std::string::npos) << "'" << t << "': " << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "'" << t << "': wrong exception type: " << e.what();
    }
  }
}

TEST(Json, ReadFile) {
  const auto path = temp_file("x.json");
  std::ofstream(path) << "{\"a\": [1, 2]}";
  EXPECT_EQ(read_json_file(path.string()).at("a").size(), 2u);
  std::ofstream(path) << "{\"a\": [1, 2}";
  try {
    read_json_file(path.string());
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.filename().string()), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}
