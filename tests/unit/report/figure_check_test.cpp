// figure_check & co.: every figure has a title, labelled axes with units, and data.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "coral/core/error.hpp"
#include "coral/report/figure.hpp"

using namespace coral::report;

namespace {

Figure good_figure() {
  Figure f;
  f.title = "Heave RAO";
  f.xlabel = "Period [s]";
  f.ylabel = "Heave (m/m)";
  f.series.push_back({"heave", {5, 10, 20}, {0.1, 0.5, 1.2}, SeriesStyle::kLines, {}, Axis::kY1});
  return f;
}

/// True when some problem contains `needle`; prints all problems otherwise.
::testing::AssertionResult mentions(const std::vector<std::string>& problems, const std::string& needle) {
  for (const auto& p : problems)
    if (p.find(needle) != std::string::npos) return ::testing::AssertionSuccess();
  std::string all;
  for (const auto& p : problems) all += "\n  " + p;
  return ::testing::AssertionFailure() << "expected a problem mentioning '" << needle << "', got:" << all;
}

}  // namespace

TEST(FigureCheck, GoodFigureHasNoProblems) {
  const auto problems = figure_check(good_figure());
  EXPECT_TRUE(problems.empty()) << problems.size() << " problems, first: " << (problems.empty() ? "" : problems[0]);
}

TEST(FigureCheck, FlagsMissingUnit) {
  Figure f = good_figure();
  f.xlabel = "Period";
  const auto problems = figure_check(f);
  EXPECT_EQ(problems.size(), 1u) << "only the x label is wrong";
  EXPECT_TRUE(mentions(problems, "x-axis label 'Period' has no unit"));
  f.ylabel = "Heave []";  // empty brackets are no unit
  EXPECT_TRUE(mentions(figure_check(f), "y-axis label 'Heave []' has no unit"));
}

TEST(FigureCheck, FlagsMissingTitleLabelsAndData) {
  Figure f;
  const auto problems = figure_check(f);
  EXPECT_TRUE(mentions(problems, "title is missing"));
  EXPECT_TRUE(mentions(problems, "x-axis label is missing"));
  EXPECT_TRUE(mentions(problems, "y-axis label is missing"));
  EXPECT_TRUE(mentions(problems, "no series"));

  Figure g = good_figure();
  g.series.push_back({"", {}, {}, SeriesStyle::kPoints, {}, Axis::kY1});
  g.series.push_back({"bad", {1, 2}, {1}, SeriesStyle::kPoints, {}, Axis::kY1});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  g.series.push_back({"nan", {1, 2}, {nan, nan}, SeriesStyle::kPoints, {}, Axis::kY2});
  const auto p2 = figure_check(g);
  EXPECT_TRUE(mentions(p2, "series 2 has no legend label"));
  EXPECT_TRUE(mentions(p2, "series 2 is empty"));
  EXPECT_TRUE(mentions(p2, "series 3 'bad': x has 2 points, y has 1"));
  EXPECT_TRUE(mentions(p2, "series 4 'nan' has no finite point"));
  EXPECT_TRUE(mentions(p2, "y2-axis label is missing"));
}

TEST(FigureCheck, LogAxesAndRanges) {
  Figure f = good_figure();
  f.log_y = true;
  f.series[0].y = {-1, 0, -2};
  f.x_range = Range{10, 5};
  const auto problems = figure_check(f);
  EXPECT_TRUE(mentions(problems, "has no finite point (> 0 on log axes)"));
  EXPECT_TRUE(mentions(problems, "x range must be finite with min < max"));
}

TEST(FigureCheck, HeatMapAndPanel) {
  HeatMap h{"QTF", "ω1 [rad/s]", "ω2 [rad/s]", "|Q|", {1, 2}, {1, 2, 3}, coral::MatX::Zero(2, 2), {}};
  const auto hp = heat_map_check(h);
  EXPECT_TRUE(mentions(hp, "colour-bar label '|Q|' has no unit"));
  EXPECT_TRUE(mentions(hp, "z is 2 x 2, grids are 2 x 3"));

  Panel p;
  p.rows = 1;
  p.cols = 1;
  Figure bad = good_figure();
  bad.ylabel = "Heave";
  p.figures = {good_figure(), bad};
  const auto pp = panel_check(p);
  EXPECT_TRUE(mentions(pp, "2 figures do not fit a 1 x 1 panel"));
  EXPECT_TRUE(mentions(pp, "panel 2 (Heave RAO): y-axis label 'Heave' has no unit"));
}

TEST(FigureCheck, HasUnit) {
  EXPECT_TRUE(has_unit("Period [s]"));
  EXPECT_TRUE(has_unit("RAO (deg/m)"));
  EXPECT_TRUE(has_unit("Ratio [-]"));
  EXPECT_FALSE(has_unit("Period"));
  EXPECT_FALSE(has_unit("Period [ ]"));
  EXPECT_FALSE(has_unit("Period [s"));
}

TEST(Enums, RoundTripAndErrors) {
  for (auto s : {SeriesStyle::kLines, SeriesStyle::kPoints, SeriesStyle::kLinesPoints, SeriesStyle::kSteps,
                 SeriesStyle::kImpulses})
    EXPECT_EQ(parse_series_style(to_string(s)), s) << to_string(s);
  for (auto l : {LegendPosition::kTopRight, LegendPosition::kTopLeft, LegendPosition::kBottomRight,
                 LegendPosition::kBottomLeft, LegendPosition::kOutsideRight, LegendPosition::kBelow,
                 LegendPosition::kNone})
    EXPECT_EQ(parse_legend_position(to_string(l)), l) << to_string(l);
  EXPECT_THROW(parse_series_style("dots"), coral::ConfigError);
  try {
    parse_legend_position("middle");
  } catch (const coral::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("valid: top-right"), std::string::npos) << e.what();
  }
}
