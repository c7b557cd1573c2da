// SS_Fitting .ss files: the shared barge file's layout, write/read round trip, error messages.
#include <gtest/gtest.h>

#include <sstream>

#include "coral/core/error.hpp"
#include "coral/io/ss_format.hpp"

using namespace coral;

TEST(SsFormat, ReadsBargeFile) {
  const io::SsFile f = io::read_ss_file(std::string(CORAL_SHARED_DATA) + "/wamit/barge/barge.ss");
  EXPECT_NE(f.header.find("SS_Fitting"), std::string::npos) << f.header;
  EXPECT_EQ(f.enabled, (std::vector<int>{1, 1, 1, 1, 1, 1}));
  EXPECT_EQ(f.states(), 30u);
  EXPECT_EQ(f.states_per_dof, (std::vector<int>{6, 6, 2, 6, 6, 4}));
  EXPECT_EQ(f.b.cols(), 6);
  EXPECT_EQ(f.c.rows(), 6);
  EXPECT_DOUBLE_EQ(f.a(0, 0), -2.535337);
  EXPECT_DOUBLE_EQ(f.c(0, 0), -3.099435e6);
  EXPECT_DOUBLE_EQ(f.c(5, 28), -8.731296e8);
  EXPECT_DOUBLE_EQ(f.b(12, 2), 1.0);  // heave block: states 13-14
}

TEST(SsFormat, RoundTrip) {
  io::SsFile f;
  f.header = "test model";
  f.enabled = {1, 0};
  f.states_per_dof = {2, 0};
  f.a = MatX(2, 2);
  f.a << -0.5, -1.25, 1.0, 0.0;
  f.b = MatX::Zero(2, 2);
  f.b(0, 0) = 1.0;
  f.c = MatX::Zero(2, 2);
  f.c(0, 0) = 3.5e6;
  std::ostringstream out;
  io::write_ss(out, f);
  const io::SsFile g = io::parse_ss(out.str(), "roundtrip.ss");
  EXPECT_EQ(g.header, f.header);
  EXPECT_EQ(g.enabled, f.enabled);
  EXPECT_EQ(g.states_per_dof, f.states_per_dof);
  EXPECT_LT((g.a - f.a).norm(), 1e-12);
  EXPECT_LT((g.c - f.c).norm(), 1e-6 * 3.5e6);
  f.states_per_dof = {1, 0};
  EXPECT_THROW(io::write_ss(out, f), std::invalid_argument);
}

TEST(SsFormat, ErrorsNameLineAndContent) {
  try {
    io::parse_ss("h\n1 1 %dofs\n3\n1 1\n", "bad.ss");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 4);
    EXPECT_NE(e.message().find("do not add up"), std::string::npos) << e.message();
  }
  try {
    io::parse_ss("h\n1\n1\n1\n-1.0\n1.0\nx\n", "bad.ss");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 7);
    EXPECT_NE(e.message().find("matrix C"), std::string::npos) << e.message();
  }
  EXPECT_THROW(io::parse_ss("h\n1\n1\n1\n-1.0\n", "short.ss"), InputError);
}
