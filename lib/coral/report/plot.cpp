#include "coral/report/plot.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "coral/core/error.hpp"
#include "coral/core/log.hpp"
#include "coral/report/gnuplot.hpp"

namespace coral::report {
namespace fs = std::filesystem;
namespace {

/// Ten distinguishable line colours (matplotlib "tab10"), cycled by series index.
constexpr std::array<const char*, 10> kPalette{"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                               "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
constexpr const char* kMarkerColour = "#555555";

/// Shortest round-trip decimal form (locale-independent, as gnuplot expects).
std::string num(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string range_cmd(const char* axis, const std::optional<Range>& r) {
  return std::string("set ") + axis + "range " + (r ? "[" + num(r->min) + ":" + num(r->max) + "]" : "[*:*]") + "\n";
}

const char* with_clause(SeriesStyle s) {
  switch (s) {
    case SeriesStyle::kLines: return "with lines lw 2";
    case SeriesStyle::kPoints: return "with points pt 7 ps 0.7";
    case SeriesStyle::kLinesPoints: return "with linespoints lw 2 pt 7 ps 0.6";
    case SeriesStyle::kSteps: return "with steps lw 2";
    case SeriesStyle::kImpulses: return "with impulses lw 2";
  }
  return "with lines";
}

const char* key_cmd(LegendPosition p) {
  switch (p) {
    case LegendPosition::kTopRight: return "set key top right inside\n";
    case LegendPosition::kTopLeft: return "set key top left inside\n";
    case LegendPosition::kBottomRight: return "set key bottom right inside\n";
    case LegendPosition::kBottomLeft: return "set key bottom left inside\n";
    case LegendPosition::kOutsideRight: return "set key outside right top\n";
    case LegendPosition::kBelow: return "set key below\n";
    case LegendPosition::kNone: return "unset key\n";
  }
  return "set key\n";
}

/// Datablocks of a whole script; names are unique within it.
struct DataSink {
  std::string text;
  int count = 0;
  std::string open() {
    const std::string name = "$coral" + std::to_string(++count);
    text += name + " << EOD\n";
    return name;
  }
  void close() { text += "EOD\n"; }
};

void check_structure(const Figure& f, const std::string& what) {
  for (const auto& s : f.series)
    if (s.x.size() != s.y.size())
      throw Error("plotting " + what + ": series '" + s.label + "' has " + std::to_string(s.x.size()) +
                  " x values and " + std::to_string(s.y.size()) + " y values");
}

/// Commands drawing one Figure from a clean per-figure state (also inside a multiplot);
/// its data are appended to `data`.
std::string figure_body(const Figure& f, DataSink& data) {
  std::ostringstream b;
  b << "unset arrow\nunset label\nunset logscale\nunset grid\nunset y2tics\nunset y2label\n"
       "unset colorbox\nset ytics mirror\nset tics out\n";
  b << "set title " << gnuplot_quote(f.title) << " font ',13'\n";
  b << "set xlabel " << gnuplot_quote(f.xlabel) << "\nset ylabel " << gnuplot_quote(f.ylabel) << "\n";
  if (f.log_x) b << "set logscale x\n";
  if (f.log_y) b << "set logscale y\n";

  // Series data and plot clauses. Unusable points (NaN/Inf, <= 0 on a log axis) become a
  // blank line, which breaks the curve there.
  bool any_x = false, any_y1 = false, any_y2 = false, uses_y1 = false, uses_y2 = false;
  std::vector<std::string> clauses;
  for (size_t k = 0; k < f.series.size(); ++k) {
    const Series& s = f.series[k];
    const bool y2 = s.axis == Axis::kY2;
    (y2 ? uses_y2 : uses_y1) = true;
    const bool log_y = f.log_y && !y2;
    std::string points;
    bool gap = false;
    for (size_t i = 0; i < s.x.size(); ++i) {
      const double x = s.x[i], y = s.y[i];
      if (!std::isfinite(x) || !std::isfinite(y) || (f.log_x && x <= 0.0) || (log_y && y <= 0.0)) {
        gap = !points.empty();
        continue;
      }
      if (gap) points += "\n";
      gap = false;
      points += num(x) + " " + num(y) + "\n";
    }
    const std::string colour = s.colour ? *s.colour : kPalette[k % kPalette.size()];
    std::string clause;
    if (points.empty()) {
      // Keep the legend entry but plot nothing (gnuplot rejects a data set without points).
      clause = "NaN " + std::string(with_clause(s.style)) + " lc rgb " + gnuplot_quote(colour) +
               (s.label.empty() ? " notitle" : " title " + gnuplot_quote(s.label + " (no finite data)"));
    } else {
      any_x = true;
      (y2 ? any_y2 : any_y1) = true;
      const std::string name = data.open();
      data.text += points;
      data.close();
      clause = name + " using 1:2 " + with_clause(s.style) + " lc rgb " + gnuplot_quote(colour) +
               (s.label.empty() ? " notitle" : " title " + gnuplot_quote(s.label));
    }
    clauses.push_back(clause + (y2 ? " axes x1y2" : " axes x1y1"));
  }
  if (clauses.empty()) clauses.push_back("NaN notitle");

  // Ranges; an axis whose elements have no usable point gets a fixed range, otherwise
  // gnuplot stops with "all points undefined".
  const char* fallback_log = "[1:10]";
  const char* fallback_lin = "[0:1]";
  b << range_cmd("x", f.x_range);
  if (!any_x && !f.x_range) b << "set xrange " << (f.log_x ? fallback_log : fallback_lin) << "\n";
  b << range_cmd("y", f.y_range);
  if ((uses_y1 || f.series.empty()) && !any_y1 && !f.y_range)
    b << "set yrange " << (f.log_y ? fallback_log : fallback_lin) << "\n";
  b << range_cmd("y2", f.y2_range);
  if (uses_y2 || f.y2label) {
    b << "set ytics nomirror\nset y2tics\n";
    if (f.y2label) b << "set y2label " << gnuplot_quote(*f.y2label) << "\n";
    if (uses_y2 && !any_y2 && !f.y2_range) b << "set y2range " << fallback_lin << "\n";
  }

  if (f.grid) {
    b << "set grid xtics ytics" << (f.log_x ? " mxtics" : "") << (f.log_y ? " mytics" : "")
      << " lt 1 lc rgb '#d8d8d8' lw 1, lt 1 lc rgb '#eeeeee' lw 1\n";
  }
  b << key_cmd(f.legend);

  // Markers: dashed lines across the plot with a label beside them. gnuplot skips the ones
  // outside the plotted range.
  int tag = 0;
  for (const Marker& m : f.markers) {
    if (!std::isfinite(m.value)) continue;
    const bool vertical = m.orientation == Marker::Orientation::kVertical;
    if (m.value <= 0.0 && ((vertical && f.log_x) || (!vertical && f.log_y && m.axis == Axis::kY1))) continue;
    const std::string c = gnuplot_quote(m.colour ? *m.colour : kMarkerColour);
    const std::string v = num(m.value);
    const std::string sys = (!vertical && m.axis == Axis::kY2) ? "second " : "first ";
    ++tag;
    if (vertical) {
      b << "set arrow " << tag << " from first " << v << ", graph 0 to first " << v
        << ", graph 1 nohead dt 2 lw 1.5 lc rgb " << c << " front\n";
      if (!m.label.empty())
        b << "set label " << tag << " " << gnuplot_quote(m.label) << " at first " << v
          << ", graph 0.97 right rotate by 90 offset character -1.0,0 textcolor rgb " << c << " front\n";
    } else {
      b << "set arrow " << tag << " from graph 0, " << sys << v << " to graph 1, " << sys << v
        << " nohead dt 2 lw 1.5 lc rgb " << c << " front\n";
      if (!m.label.empty())
        b << "set label " << tag << " " << gnuplot_quote(m.label) << " at graph 0.01, " << sys << v
          << " left offset character 0.5,0.6 textcolor rgb " << c << " front\n";
    }
  }

  b << "plot ";
  for (size_t k = 0; k < clauses.size(); ++k) b << (k ? ", \\\n     " : "") << clauses[k];
  b << "\n";
  return b.str();
}

/// Whole script: datablocks, then the drawing commands once per requested terminal.
std::string assemble(const std::string& data, const std::string& body, const fs::path& png,
                     const fs::path& svg, ImageSize size) {
  const GnuplotSetup& gs = gnuplot_setup();
  const std::string dims = std::to_string(size.width) + "," + std::to_string(size.height);
  std::string s = "set encoding utf8\n" + data;
  if (!png.empty()) {
    if (gs.has_pngcairo)
      s += "set terminal pngcairo size " + dims + " noenhanced font " + gnuplot_quote(gs.font + ",11") +
           " background rgb 'white'\n";
    else
      s += "set terminal png size " + dims + " noenhanced font " + gnuplot_quote(gs.font + ",10") + "\n";
    s += "set output " + gnuplot_quote(png.string()) + "\n" + body + "set output\n";
  }
  if (!svg.empty()) {
    s += "set terminal svg size " + dims + " noenhanced font " + gnuplot_quote(gs.font + ",11") +
         " background rgb 'white'\n";
    s += "set output " + gnuplot_quote(svg.string()) + "\n" + body + "set output\n";
  }
  return s;
}

std::vector<fs::path> outputs_of(const fs::path& png, const fs::path& svg, const std::string& what) {
  std::vector<fs::path> out;
  if (!png.empty()) out.push_back(png);
  if (!svg.empty()) out.push_back(svg);
  if (out.empty()) throw Error("plotting " + what + ": neither a PNG nor an SVG path was given");
  return out;
}

void check_size(ImageSize size, const std::string& what) {
  if (size.width < 100 || size.height < 100 || size.width > 20000 || size.height > 20000)
    throw Error("plotting " + what + ": image size " + std::to_string(size.width) + " x " +
                std::to_string(size.height) + " is outside 100..20000 px");
}

void warn_problems(const std::vector<std::string>& problems, const std::string& what) {
  for (const auto& p : problems) log::warning(what + ": " + p);
}

std::string name_of(const std::string& title, const fs::path& png, const fs::path& svg) {
  return "figure '" + (title.empty() ? (png.empty() ? svg : png).filename().string() : title) + "'";
}

}  // namespace

ImageSize panel_size(int rows, int cols) { return {550 * std::max(cols, 1), 400 * std::max(rows, 1)}; }

void write_figure(const Figure& figure, const fs::path& png_path, const fs::path& svg_path, ImageSize size) {
  const std::string what = name_of(figure.title, png_path, svg_path);
  const auto outputs = outputs_of(png_path, svg_path, what);
  check_size(size, what);
  check_structure(figure, what);
  warn_problems(figure_check(figure), what);
  DataSink data;
  const std::string body = figure_body(figure, data);
  run_gnuplot(assemble(data.text, body, png_path, svg_path, size), outputs, what);
}

void write_panel(const Panel& panel, const fs::path& png_path, const fs::path& svg_path,
                 std::optional<ImageSize> size) {
  const std::string what = "panel " + name_of(panel.title, png_path, svg_path).substr(7);
  const auto outputs = outputs_of(png_path, svg_path, what);
  if (panel.rows < 1 || panel.cols < 1 || panel.rows * panel.cols < static_cast<int>(panel.figures.size()))
    throw Error("plotting " + what + ": " + std::to_string(panel.figures.size()) + " figures do not fit a " +
                std::to_string(panel.rows) + " x " + std::to_string(panel.cols) + " layout");
  const ImageSize sz = size ? *size : panel_size(panel.rows, panel.cols);
  check_size(sz, what);
  for (const auto& f : panel.figures) check_structure(f, what);
  warn_problems(panel_check(panel), what);
  DataSink data;
  std::string body = "set multiplot layout " + std::to_string(panel.rows) + "," + std::to_string(panel.cols);
  if (!panel.title.empty()) body += " title " + gnuplot_quote(panel.title) + " font ',14'";
  body += "\n";
  for (const auto& f : panel.figures) body += figure_body(f, data);
  body += "unset multiplot\n";
  run_gnuplot(assemble(data.text, body, png_path, svg_path, sz), outputs, what);
}

void write_heat_map(const HeatMap& map, const fs::path& png_path, const fs::path& svg_path, ImageSize size) {
  const std::string what = "heat map " + name_of(map.title, png_path, svg_path).substr(7);
  const auto outputs = outputs_of(png_path, svg_path, what);
  check_size(size, what);
  if (map.x.size() < 2 || map.y.size() < 2 || static_cast<size_t>(map.z.rows()) != map.x.size() ||
      static_cast<size_t>(map.z.cols()) != map.y.size())
    throw Error("plotting " + what + ": z is " + std::to_string(map.z.rows()) + " x " +
                std::to_string(map.z.cols()) + " for grids of " + std::to_string(map.x.size()) + " x " +
                std::to_string(map.y.size()) + " values (need equal sizes, >= 2 each)");
  for (const auto* g : {&map.x, &map.y})
    for (double v : *g)
      if (!std::isfinite(v)) throw Error("plotting " + what + ": grid value " + num(v) + " is not finite");
  warn_problems(heat_map_check(map), what);

  // Grid scan: one block per x value, blank line between blocks; missing z written as NaN.
  DataSink data;
  const std::string name = data.open();
  bool any_z = false;
  for (size_t i = 0; i < map.x.size(); ++i) {
    if (i) data.text += "\n";
    for (size_t j = 0; j < map.y.size(); ++j) {
      const double z = map.z(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
      any_z |= std::isfinite(z);
      data.text += num(map.x[i]) + " " + num(map.y[j]) + " " + (std::isfinite(z) ? num(z) : "NaN") + "\n";
    }
  }
  data.close();

  std::ostringstream b;
  b << "set title " << gnuplot_quote(map.title) << " font ',13'\n"
    << "set xlabel " << gnuplot_quote(map.xlabel) << "\nset ylabel " << gnuplot_quote(map.ylabel) << "\n"
    << "set cblabel " << gnuplot_quote(map.zlabel) << "\n"
    << "set view map\nset pm3d map corners2color mean\nset tics out\nunset key\n"
    << "set autoscale xfix\nset autoscale yfix\n"
    // Perceptually uniform palette (close to viridis), readable in grey scale.
    << "set palette defined (0 '#440154', 1 '#3b528b', 2 '#21918c', 3 '#5ec962', 4 '#fde725')\n";
  if (map.z_range)
    b << "set cbrange [" << num(map.z_range->min) << ":" << num(map.z_range->max) << "]\n";
  else if (!any_z)
    b << "set cbrange [0:1]\nset zrange [0:1]\n";
  b << "splot " << name << " using 1:2:3 with pm3d notitle\n";
  run_gnuplot(assemble(data.text, b.str(), png_path, svg_path, size), outputs, what);
}

}  // namespace coral::report
