#pragma once
/// Figure descriptions of the report module, independent of the plotting back end.
///
/// A tool fills a `Figure` (x–y curves), a `HeatMap` (a matrix over two grids, e.g. a
/// QTF) or a `Panel` (rows x cols of Figures in one image, e.g. the RAOs of six DOFs)
/// and hands it to `write_figure` / `write_heat_map` / `write_panel` (plot.hpp).
/// `figure_check` & co. list what a reader would miss: a title, labelled axes, units.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "coral/core/types.hpp"

namespace coral::report {

/// How a series is drawn.
enum class SeriesStyle { kLines, kPoints, kLinesPoints, kSteps, kImpulses };
/// "lines", "points", "linespoints", "steps", "impulses".
std::string to_string(SeriesStyle style);
/// Inverse of to_string; throws coral::ConfigError naming the valid spellings.
SeriesStyle parse_series_style(std::string_view text);

/// Which vertical axis a series or horizontal marker refers to.
enum class Axis { kY1, kY2 };

/// Where the legend goes. kNone hides it.
enum class LegendPosition { kTopRight, kTopLeft, kBottomRight, kBottomLeft, kOutsideRight, kBelow, kNone };
/// "top-right", "top-left", "bottom-right", "bottom-left", "outside-right", "below", "none".
std::string to_string(LegendPosition position);
/// Inverse of to_string; throws coral::ConfigError naming the valid spellings.
LegendPosition parse_legend_position(std::string_view text);

/// Closed interval of an axis, in the axis' own units. min < max (min > 0 on a log axis).
struct Range {
  double min = 0.0;
  double max = 1.0;
};

/// One curve. Points whose x or y is NaN/Inf (or <= 0 on a log axis) are written as
/// missing: the curve is broken there, nothing else happens.
struct Series {
  std::string label;            ///< legend text (may be empty for a single series)
  std::vector<double> x, y;     ///< same length
  SeriesStyle style = SeriesStyle::kLines;
  std::optional<std::string> colour;  ///< gnuplot colour name or "#rrggbb"; default: palette
  Axis axis = Axis::kY1;
};

/// A labelled straight line across the plot: a natural period, a stroke limit.
struct Marker {
  enum class Orientation { kVertical, kHorizontal };
  Orientation orientation = Orientation::kVertical;
  double value = 0.0;   ///< x for vertical, y (on `axis`) for horizontal markers
  std::string label;    ///< written beside the line, e.g. "Tn heave 27.3 s"
  Axis axis = Axis::kY1;  ///< horizontal markers only
  std::optional<std::string> colour;  ///< default dark grey
};

/// x–y plot. Labels carry units in brackets or parentheses: "Period [s]", "Heave RAO (m/m)".
/// Text is written literally (gnuplot's enhanced-text markup is off): use UTF-8 for
/// superscripts and Greek letters ("m²·s/rad", "ω [rad/s]"); DejaVu Sans has the glyphs.
struct Figure {
  std::string title;
  std::string xlabel;
  std::string ylabel;
  std::optional<std::string> y2label;  ///< needed when a series uses Axis::kY2
  bool log_x = false;
  bool log_y = false;
  std::optional<Range> x_range, y_range, y2_range;  ///< default: autoscale
  bool grid = true;
  LegendPosition legend = LegendPosition::kTopRight;
  std::vector<Series> series;
  std::vector<Marker> markers;
};

/// Colour map of z over an x–y grid: z(i, j) is the value at (x[i], y[j]), so
/// z.rows() == x.size() and z.cols() == y.size() (>= 2 each; grids may be non-uniform).
/// Non-finite z values are missing (cells touching them are left blank).
struct HeatMap {
  std::string title;
  std::string xlabel;
  std::string ylabel;
  std::string zlabel;  ///< colour-bar label with unit, e.g. "|Q⁻| [N/m²]"
  std::vector<double> x, y;
  MatX z;
  std::optional<Range> z_range;  ///< default: autoscale
};

/// rows x cols Figures in one image, filled row by row; unused cells stay empty.
struct Panel {
  std::string title;  ///< overall title above the grid (optional)
  int rows = 1;
  int cols = 1;
  std::vector<Figure> figures;  ///< at most rows*cols
};

/// What a reader would miss in the figure, one sentence each (empty = fine): no title,
/// axis label without a unit in [..] or (..), no series, empty or mismatched series,
/// series without any finite point, unlabelled series in a multi-series legend,
/// y2 series without y2label, bad ranges.
std::vector<std::string> figure_check(const Figure& figure);
/// Same for a heat map (title, three labels with units, grid/matrix sizes).
std::vector<std::string> heat_map_check(const HeatMap& map);
/// Layout problems plus figure_check of every panel, prefixed "panel N (title): ".
std::vector<std::string> panel_check(const Panel& panel);

/// True when `label` contains a non-empty unit in brackets or parentheses: "[s]", "(m/m)".
bool has_unit(std::string_view label);

}  // namespace coral::report
