// Writes real PNG/SVG files through gnuplot into a temporary folder and inspects them.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>

#include "coral/core/error.hpp"
#include "coral/core/types.hpp"
#include "coral/report/gnuplot.hpp"
#include "coral/report/plot.hpp"

namespace fs = std::filesystem;
using namespace coral::report;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::uintmax_t kMinPngBytes = 5 * 1024;  // a drawn figure is far larger than an empty frame

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Single-DOF RAO magnitude |H(T)| = 1/sqrt((1-r²)² + (2ζr)²), r = Tn/T (shape only).
Series rao_series(const std::string& label, double tn, double zeta) {
  Series s;
  s.label = label;
  for (int i = 0; i <= 200; ++i) {
    const double t = 3.0 + 0.2 * i;
    const double r = tn / t;
    s.x.push_back(t);
    s.y.push_back(1.0 / std::sqrt((1 - r * r) * (1 - r * r) + 4 * zeta * zeta * r * r));
  }
  return s;
}

class PlotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("coral_report_" + std::to_string(getpid()) + "_" + std::string(info->name()));
    fs::create_directories(dir_);
    start_ = std::chrono::steady_clock::now();
  }
  void TearDown() override {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    EXPECT_LT(s, 5.0) << "test took " << s << " s (limit 5 s)";
    if (std::getenv("CORAL_REPORT_TEST_KEEP")) {  // keep the figures for a visual check
      std::cout << "figures kept in " << dir_ << "\n";
      return;
    }
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path png(const std::string& n) const { return dir_ / (n + ".png"); }
  fs::path svg(const std::string& n) const { return dir_ / (n + ".svg"); }

  /// PNG signature and a size that only a drawn figure reaches.
  static void expect_png(const fs::path& p) {
    ASSERT_TRUE(fs::exists(p)) << p;
    const std::string bytes = read_all(p);
    const std::string sig("\x89PNG\r\n\x1a\n", 8);
    EXPECT_EQ(bytes.substr(0, 8), sig) << p << ": not a PNG signature";
    EXPECT_GT(bytes.size(), kMinPngBytes) << p << ": expected > " << kMinPngBytes << " bytes, got " << bytes.size();
  }
  /// SVG file holding every text in `texts` literally (no enhanced-text splitting).
  static std::string expect_svg(const fs::path& p, std::initializer_list<std::string> texts) {
    EXPECT_TRUE(fs::exists(p)) << p;
    const std::string s = read_all(p);
    EXPECT_NE(s.find("<svg"), std::string::npos) << p << ": no <svg element";
    for (const auto& t : texts) EXPECT_NE(s.find(t), std::string::npos) << p << ": text '" << t << "' not found";
    return s;
  }

  fs::path dir_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

TEST_F(PlotTest, LineFigureWithTwoSeriesAndMarker) {
  Figure f;
  f.title = "Heave RAO seed_spar, heading 0 deg";  // underscore must stay literal
  f.xlabel = "Period [s]";
  f.ylabel = "Heave RAO [m/m]";
  f.y2label = "Pitch RAO [deg/m]";
  f.series.push_back(rao_series("heave", 27.3, 0.05));
  Series pitch = rao_series("pitch (y2)", 45.0, 0.08);
  pitch.axis = Axis::kY2;
  pitch.style = SeriesStyle::kLinesPoints;
  pitch.colour = "#d62728";
  f.series.push_back(pitch);
  f.markers.push_back({Marker::Orientation::kVertical, 27.3, "Tn heave 27.3 s", Axis::kY1, {}});
  f.markers.push_back({Marker::Orientation::kHorizontal, 5.0, "limit 5 m/m", Axis::kY1, "#000000"});
  EXPECT_TRUE(figure_check(f).empty()) << "unexpected problem: " << figure_check(f).front();

  write_figure(f, png("line"), svg("line"));
  expect_png(png("line"));
  expect_svg(svg("line"), {f.title, "Period [s]", "Heave RAO [m/m]", "Pitch RAO [deg/m]", "Tn heave 27.3 s",
                           "limit 5 m/m", "pitch (y2)"});
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator{}), 2)
      << "only the two requested files may be written";
}

TEST_F(PlotTest, LogScaleFigure) {
  // JONSWAP-like spectrum on log-log axes, including non-positive values that a log axis must skip.
  Figure f;
  f.title = "Response spectrum";
  f.xlabel = "ω [rad/s]";
  f.ylabel = "S(ω) [m²·s/rad]";
  f.log_x = f.log_y = true;
  f.legend = LegendPosition::kBottomLeft;
  Series s{"surge", {}, {}, SeriesStyle::kLines, {}, Axis::kY1};
  for (int i = 0; i <= 300; ++i) {
    const double w = 0.05 + 0.01 * i;
    s.x.push_back(w);
    s.y.push_back(i == 10 ? 0.0 : std::pow(w, -5) * std::exp(-1.25 * std::pow(0.6 / w, 4)));
  }
  s.x.push_back(-1.0);  // x <= 0 on a log axis: skipped
  s.y.push_back(1.0);
  f.series.push_back(s);
  f.markers.push_back({Marker::Orientation::kVertical, 0.6, "ωp 0.6 rad/s", Axis::kY1, {}});
  write_figure(f, png("log"), svg("log"));
  expect_png(png("log"));
  expect_svg(svg("log"), {"Response spectrum", "ω [rad/s]", "S(ω) [m²·s/rad]", "ωp 0.6 rad/s"});
}

TEST_F(PlotTest, HeatMap) {
  HeatMap h;
  h.title = "Difference-frequency QTF surge";
  h.xlabel = "ω1 [rad/s]";
  h.ylabel = "ω2 [rad/s]";
  h.zlabel = "|Q-| [N/m²]";
  for (int i = 0; i < 30; ++i) h.x.push_back(0.2 + 0.03 * i + 0.0005 * i * i);  // non-uniform grid
  for (int j = 0; j < 25; ++j) h.y.push_back(0.2 + 0.04 * j);
  h.z = coral::MatX(30, 25);
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 25; ++j) h.z(i, j) = 1e4 * std::exp(-std::pow(h.x[i] - h.y[j], 2) / 0.05) * h.x[i];
  h.z(3, 4) = kNaN;  // missing cell
  EXPECT_TRUE(heat_map_check(h).empty()) << heat_map_check(h).front();
  write_heat_map(h, png("qtf"), svg("qtf"), {800, 700});
  expect_png(png("qtf"));
  expect_svg(svg("qtf"), {h.title, h.xlabel, h.ylabel, h.zlabel});
}

TEST_F(PlotTest, SixDofPanel) {
  const char* dofs[] = {"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"};
  const char* units[] = {"m/m", "m/m", "m/m", "deg/m", "deg/m", "deg/m"};
  const double tn[] = {180.0, 180.0, 27.3, 45.0, 45.0, 90.0};
  Panel p;
  p.title = "RAO amplitude, heading 0 deg";
  p.rows = 2;
  p.cols = 3;
  for (int k = 0; k < 6; ++k) {
    Figure f;
    f.title = std::string(dofs[k]) + " RAO";
    f.xlabel = "Period [s]";
    f.ylabel = std::string(dofs[k]) + " [" + units[k] + "]";
    f.series.push_back(rao_series(dofs[k], tn[k], 0.05));
    f.markers.push_back({Marker::Orientation::kVertical, tn[k], "Tn " + std::to_string(int(tn[k])) + " s",
                         Axis::kY1, {}});
    p.figures.push_back(f);
  }
  EXPECT_TRUE(panel_check(p).empty()) << panel_check(p).front();
  write_panel(p, png("panel"), svg("panel"));
  expect_png(png("panel"));
  const std::string s = expect_svg(svg("panel"), {p.title, "Surge RAO", "Yaw RAO", "Roll [deg/m]", "Tn 27 s"});
  const ImageSize sz = panel_size(2, 3);
  EXPECT_EQ(sz.width, 1650) << "default 2x3 panel width";
  EXPECT_EQ(sz.height, 800) << "default 2x3 panel height";
  EXPECT_NE(s.find("width=\"1650\""), std::string::npos) << "SVG should be 1650 wide";
}

TEST_F(PlotTest, NanSeriesAreSkippedNotFatal) {
  Figure f;
  f.title = "Tension with gaps";
  f.xlabel = "Time [s]";
  f.ylabel = "Tension [kN]";
  Series gaps{"line 1", {}, {}, SeriesStyle::kLines, {}, Axis::kY1};
  for (int i = 0; i < 200; ++i) {
    gaps.x.push_back(0.1 * i);
    gaps.y.push_back(i % 37 == 5 ? kNaN : (i % 53 == 7 ? kInf : 1000 + 50 * std::sin(0.3 * i)));
  }
  gaps.x[100] = kNaN;
  f.series.push_back(gaps);
  f.series.push_back({"line 2 (broken)", {0, 1, 2}, {kNaN, kNaN, -kInf}, SeriesStyle::kPoints, {}, Axis::kY1});
  write_figure(f, png("nan"), svg("nan"));
  expect_png(png("nan"));
  expect_svg(svg("nan"), {"Tension with gaps", "line 2 (broken) (no finite data)"});

  // Nothing finite at all still gives a (framed, empty) figure rather than a gnuplot error.
  Figure empty = f;
  empty.title = "All NaN";
  empty.series.erase(empty.series.begin());
  write_figure(empty, png("allnan"), svg("allnan"));
  EXPECT_TRUE(fs::file_size(png("allnan")) > 0 && fs::file_size(svg("allnan")) > 0) << "all-NaN figure";
}

TEST_F(PlotTest, GnuplotErrorIsReportedAndOutputsRemoved) {
  Figure f{"Bad colour", "Period [s]", "RAO [m/m]", {}, false, false, {}, {}, {}, true,
           LegendPosition::kTopRight, {rao_series("heave", 20, 0.1)}, {}};
  f.series[0].colour = "no-such-colour";
  try {
    write_figure(f, png("bad"), svg("bad"));
    FAIL() << "expected coral::Error for an unknown colour";
  } catch (const coral::Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("Bad colour"), std::string::npos) << msg;
    EXPECT_NE(msg.find("gnuplot says"), std::string::npos) << "gnuplot's message missing: " << msg;
  }
  EXPECT_FALSE(fs::exists(png("bad"))) << "failed PNG must not be left behind";
  EXPECT_FALSE(fs::exists(svg("bad"))) << "failed SVG must not be left behind";
}

TEST_F(PlotTest, StructuralErrorsThrowBeforeGnuplot) {
  Figure f{"Mismatch", "Period [s]", "RAO [m/m]", {}, false, false, {}, {}, {}, true,
           LegendPosition::kTopRight, {{"a", {1, 2, 3}, {1, 2}, SeriesStyle::kLines, {}, Axis::kY1}}, {}};
  EXPECT_THROW(write_figure(f, png("m"), svg("m")), coral::Error);
  Panel p;
  p.rows = 1;
  p.cols = 1;
  p.figures = {f, f};
  EXPECT_THROW(write_panel(p, png("p"), svg("p")), coral::Error);
  HeatMap h{"H", "x [m]", "y [m]", "z [m]", {1, 2}, {1, 2, 3}, coral::MatX::Zero(3, 2), {}};
  EXPECT_THROW(write_heat_map(h, png("h"), svg("h")), coral::Error);
  EXPECT_THROW(write_figure(f, "", ""), coral::Error);
}

TEST_F(PlotTest, SvgOnlyWhenPngPathEmpty) {
  Figure f{"SVG only", "Period [s]", "RAO [m/m]", {}, false, false, {}, {}, {}, true,
           LegendPosition::kNone, {rao_series("heave", 20, 0.1)}, {}};
  write_figure(f, "", svg("only"));
  expect_svg(svg("only"), {"SVG only"});
  EXPECT_FALSE(fs::exists(png("only")));
}

TEST(GnuplotGuard, MissingExecutableIsConfigError) {
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  setenv("PATH", "/nonexistent-coral-dir", 1);
  try {
    find_gnuplot();
    ADD_FAILURE() << "find_gnuplot() should throw with an empty PATH";
  } catch (const coral::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("gnuplot not found: install gnuplot-nox (make deps)"),
              std::string::npos)
        << e.what();
  }
  Figure f{"x", "a [s]", "b [m]", {}, false, false, {}, {}, {}, true, LegendPosition::kNone,
           {{"", {1, 2}, {1, 2}, SeriesStyle::kLines, {}, Axis::kY1}}, {}};
  EXPECT_THROW(write_figure(f, fs::temp_directory_path() / "coral_never.png", ""), coral::ConfigError);
  setenv("PATH", saved.c_str(), 1);
  EXPECT_NO_THROW(find_gnuplot()) << "PATH restored: " << saved;
}

TEST(GnuplotQuote, QuotesAndControlCharacters) {
  EXPECT_EQ(gnuplot_quote("it's"), "'it''s'");
  EXPECT_EQ(gnuplot_quote("a\nb\tc"), "'a b c'");
  EXPECT_EQ(gnuplot_quote("a_b \"q\" \\n"), "'a_b \"q\" \\n'");
}
