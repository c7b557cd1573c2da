// io::OutputSet: files are written under temporary names; commit() renames
// them, an uncommitted set removes them, keep_incomplete() marks them.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "coral/core/error.hpp"
#include "coral/io/output_set.hpp"

using namespace coral;
using namespace coral::io;
namespace fs = std::filesystem;

namespace {

class OutputSetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("coral_outset_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  /// Names of all entries of the folder (hidden temporaries included), sorted.
  std::string listing() const {
    std::vector<std::string> v;
    if (fs::exists(dir_))
      for (const auto& e : fs::recursive_directory_iterator(dir_))
        if (e.is_regular_file()) v.push_back(fs::relative(e.path(), dir_).string());
    std::sort(v.begin(), v.end());
    std::string s;
    for (const auto& n : v) s += (s.empty() ? "" : " ") + n;
    return s;
  }
  static std::string content(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  fs::path dir_;
};

}  // namespace

TEST_F(OutputSetTest, CommitRenames) {
  {
    OutputSet out(dir_ / "nested" / "run");
    out.open("rao.csv") << "a,b\n1,2\n";
    out.open("sub/summary.json") << "{}";
    EXPECT_FALSE(fs::exists(dir_ / "nested/run/rao.csv")) << "final name must not exist before commit";
    EXPECT_EQ(out.names().size(), 2u);
    out.commit();
  }
  EXPECT_EQ(listing(), "nested/run/rao.csv nested/run/sub/summary.json");
  EXPECT_EQ(content(dir_ / "nested/run/rao.csv"), "a,b\n1,2\n");
}

TEST_F(OutputSetTest, UncommittedFilesAreRemoved) {
  {
    OutputSet out(dir_);
    out.open("rao.csv") << "partial";
    fs::path reserved = out.reserve("plot.png");
    std::ofstream(reserved) << "png";
    EXPECT_NE(listing(), "") << "temporaries exist while the run is going";
    EXPECT_EQ(listing().find("rao.csv "), std::string::npos);
  }
  EXPECT_EQ(listing(), "") << "no file may be left by an uncommitted set";
}

TEST_F(OutputSetTest, UncommittedAfterException) {
  try {
    OutputSet out(dir_);
    out.open("summary.json") << "{";
    throw std::runtime_error("solver failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(listing(), "");
  EXPECT_TRUE(fs::is_directory(dir_));
}

TEST_F(OutputSetTest, CommitDoesNotTouchOtherFiles) {
  fs::create_directories(dir_);
  std::ofstream(dir_ / "old.csv") << "old";
  {
    OutputSet out(dir_);
    out.open("rao.csv") << "new";
  }
  EXPECT_EQ(listing(), "old.csv");
  {
    OutputSet out(dir_);
    out.open("old.csv") << "replaced";
    out.commit();
  }
  EXPECT_EQ(content(dir_ / "old.csv"), "replaced");
}

TEST_F(OutputSetTest, ReservedButNeverWrittenIsSkipped) {
  {
    OutputSet out(dir_);
    out.reserve("figure.svg");
    out.open("a.txt") << "x";
    out.commit();
  }
  EXPECT_EQ(listing(), "a.txt");
}

TEST_F(OutputSetTest, KeepIncomplete) {
  {
    OutputSet out(dir_);
    out.open("rao.csv") << "half";
    out.open("summary.json") << "{";
    out.keep_incomplete();
  }
  EXPECT_EQ(listing(), "rao.csv.incomplete summary.json.incomplete");
  EXPECT_EQ(content(dir_ / "rao.csv.incomplete"), "half");
}

TEST_F(OutputSetTest, UnwritableFolderIsAnInputError) {
  fs::create_directories(dir_);
  std::ofstream(dir_ / "file") << "x";
  EXPECT_THROW(OutputSet(dir_ / "file" / "sub"), InputError) << "a folder below a regular file cannot be created";
}

TEST_F(OutputSetTest, WriteFileAtomic) {
  fs::create_directories(dir_);
  write_file_atomic(dir_ / "x.txt", "hello");
  EXPECT_EQ(content(dir_ / "x.txt"), "hello");
  EXPECT_EQ(listing(), "x.txt");
  EXPECT_THROW(write_file_atomic(dir_ / "missing" / "x.txt", "y"), std::runtime_error);
}
