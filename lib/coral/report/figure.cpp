#include "coral/report/figure.hpp"

#include <array>
#include <cmath>
#include <utility>

#include "coral/core/error.hpp"

namespace coral::report {
namespace {

constexpr std::array<std::pair<SeriesStyle, const char*>, 5> kStyles{{
    {SeriesStyle::kLines, "lines"},
    {SeriesStyle::kPoints, "points"},
    {SeriesStyle::kLinesPoints, "linespoints"},
    {SeriesStyle::kSteps, "steps"},
    {SeriesStyle::kImpulses, "impulses"},
}};

constexpr std::array<std::pair<LegendPosition, const char*>, 7> kLegends{{
    {LegendPosition::kTopRight, "top-right"},
    {LegendPosition::kTopLeft, "top-left"},
    {LegendPosition::kBottomRight, "bottom-right"},
    {LegendPosition::kBottomLeft, "bottom-left"},
    {LegendPosition::kOutsideRight, "outside-right"},
    {LegendPosition::kBelow, "below"},
    {LegendPosition::kNone, "none"},
}};

template <typename Enum, size_t N>
std::string name_of(const std::array<std::pair<Enum, const char*>, N>& table, Enum value) {
  for (const auto& [e, name] : table)
    if (e == value) return name;
  return "?";
}

template <typename Enum, size_t N>
Enum parse_of(const std::array<std::pair<Enum, const char*>, N>& table, std::string_view text,
              const char* what) {
  std::string valid;
  for (const auto& [e, name] : table) {
    if (text == name) return e;
    valid += valid.empty() ? "" : ", ";
    valid += name;
  }
  throw ConfigError(std::string("unknown ") + what + " '" + std::string(text) + "' (valid: " + valid + ")");
}

/// "axis label 'Period' has no unit ..." style message for one label.
void check_label(std::vector<std::string>& out, const std::string& which, const std::string& label) {
  if (label.empty())
    out.push_back(which + " is missing");
  else if (!has_unit(label))
    out.push_back(which + " '" + label + "' has no unit in [..] or (..), e.g. 'Period [s]'");
}

void check_range(std::vector<std::string>& out, const std::string& which, const std::optional<Range>& r,
                 bool log) {
  if (!r) return;
  if (!std::isfinite(r->min) || !std::isfinite(r->max) || !(r->min < r->max))
    out.push_back(which + " range must be finite with min < max");
  else if (log && r->min <= 0.0)
    out.push_back(which + " range must be > 0 on a log axis");
}

}  // namespace

std::string to_string(SeriesStyle style) { return name_of(kStyles, style); }
SeriesStyle parse_series_style(std::string_view text) { return parse_of(kStyles, text, "series style"); }
std::string to_string(LegendPosition position) { return name_of(kLegends, position); }
LegendPosition parse_legend_position(std::string_view text) {
  return parse_of(kLegends, text, "legend position");
}

bool has_unit(std::string_view label) {
  for (auto [open, close] : {std::pair{'[', ']'}, std::pair{'(', ')'}}) {
    for (size_t a = label.find(open); a != std::string_view::npos; a = label.find(open, a + 1)) {
      const size_t b = label.find(close, a + 1);
      if (b == std::string_view::npos) break;
      if (label.substr(a + 1, b - a - 1).find_first_not_of(' ') != std::string_view::npos) return true;
    }
  }
  return false;
}

std::vector<std::string> figure_check(const Figure& f) {
  std::vector<std::string> out;
  if (f.title.empty()) out.push_back("title is missing");
  check_label(out, "x-axis label", f.xlabel);
  check_label(out, "y-axis label", f.ylabel);
  bool uses_y2 = false;
  for (const auto& m : f.markers)
    uses_y2 |= m.orientation == Marker::Orientation::kHorizontal && m.axis == Axis::kY2;
  if (f.series.empty()) out.push_back("figure has no series");
  for (size_t k = 0; k < f.series.size(); ++k) {
    const Series& s = f.series[k];
    const std::string name = "series " + std::to_string(k + 1) + (s.label.empty() ? "" : " '" + s.label + "'");
    uses_y2 |= s.axis == Axis::kY2;
    if (s.label.empty() && f.series.size() > 1) out.push_back(name + " has no legend label");
    if (s.x.size() != s.y.size()) {
      out.push_back(name + ": x has " + std::to_string(s.x.size()) + " points, y has " +
                    std::to_string(s.y.size()));
      continue;
    }
    if (s.x.empty()) {
      out.push_back(name + " is empty");
      continue;
    }
    const bool log_y = f.log_y && s.axis == Axis::kY1;
    size_t finite = 0;
    for (size_t i = 0; i < s.x.size(); ++i)
      finite += std::isfinite(s.x[i]) && std::isfinite(s.y[i]) && (!f.log_x || s.x[i] > 0.0) &&
                (!log_y || s.y[i] > 0.0);
    if (finite == 0)
      out.push_back(name + " has no finite point" + std::string(f.log_x || log_y ? " (> 0 on log axes)" : ""));
  }
  if (uses_y2) {
    if (!f.y2label)
      out.push_back("y2-axis label is missing (a series or marker uses the y2 axis)");
    else
      check_label(out, "y2-axis label", *f.y2label);
  }
  check_range(out, "x", f.x_range, f.log_x);
  check_range(out, "y", f.y_range, f.log_y);
  check_range(out, "y2", f.y2_range, false);
  for (const auto& m : f.markers)
    if (!std::isfinite(m.value)) out.push_back("marker '" + m.label + "' has a non-finite value");
  return out;
}

std::vector<std::string> heat_map_check(const HeatMap& h) {
  std::vector<std::string> out;
  if (h.title.empty()) out.push_back("title is missing");
  check_label(out, "x-axis label", h.xlabel);
  check_label(out, "y-axis label", h.ylabel);
  check_label(out, "colour-bar label", h.zlabel);
  if (h.x.size() < 2 || h.y.size() < 2)
    out.push_back("heat map needs at least 2 x and 2 y grid values (has " + std::to_string(h.x.size()) +
                  " x " + std::to_string(h.y.size()) + ")");
  if (static_cast<size_t>(h.z.rows()) != h.x.size() || static_cast<size_t>(h.z.cols()) != h.y.size())
    out.push_back("z is " + std::to_string(h.z.rows()) + " x " + std::to_string(h.z.cols()) +
                  ", grids are " + std::to_string(h.x.size()) + " x " + std::to_string(h.y.size()));
  for (const auto* g : {&h.x, &h.y})
    for (double v : *g)
      if (!std::isfinite(v)) {
        out.push_back(std::string(g == &h.x ? "x" : "y") + " grid has a non-finite value");
        break;
      }
  check_range(out, "z", h.z_range, false);
  return out;
}

std::vector<std::string> panel_check(const Panel& p) {
  std::vector<std::string> out;
  if (p.rows < 1 || p.cols < 1)
    out.push_back("panel layout must be at least 1 x 1 (got " + std::to_string(p.rows) + " x " +
                  std::to_string(p.cols) + ")");
  else if (p.figures.size() > static_cast<size_t>(p.rows) * static_cast<size_t>(p.cols))
    out.push_back(std::to_string(p.figures.size()) + " figures do not fit a " + std::to_string(p.rows) + " x " +
                  std::to_string(p.cols) + " panel");
  if (p.figures.empty()) out.push_back("panel has no figures");
  for (size_t k = 0; k < p.figures.size(); ++k) {
    const std::string prefix = "panel " + std::to_string(k + 1) +
                               (p.figures[k].title.empty() ? "" : " (" + p.figures[k].title + ")") + ": ";
    for (auto& msg : figure_check(p.figures[k])) out.push_back(prefix + msg);
  }
  return out;
}

}  // namespace coral::report
