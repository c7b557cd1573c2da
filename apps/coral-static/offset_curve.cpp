#include "offset_curve.hpp"

#include <algorithm>
#include <cmath>

#include "coral/core/error.hpp"
#include "coral/core/log.hpp"
#include "coral/core/text.hpp"
#include "coral/io/csv.hpp"
#include "coral/report/plot.hpp"

namespace coral::app {

namespace {

/// Largest effective tension along a solved line [N].
double max_tension(const lines::LineModel& m, const lines::StaticSolution& s) {
  double t = std::max(s.end_a.tension, s.end_b.tension);
  for (const lines::LineSample& p : lines::sample_line(m, s.y, 4)) t = std::max(t, p.tension);
  return t;
}

double smallest_mbl(const lines::LineModel& m) {
  double mbl = 0.0;
  for (const lines::LineElement& e : m.elements()) {
    const double v = m.types[static_cast<size_t>(e.type)].mbl;
    if (v > 0.0) mbl = mbl > 0.0 ? std::min(mbl, v) : v;
  }
  return mbl;
}

}  // namespace

void write_offset_curve(io::OutputSet& out, MooredModel& model, size_t slot, const VecX& external,
                        const OffsetCurveOptions& opt, const std::vector<std::string>& all_names) {
  std::vector<size_t> mine;  // network lines with an end on the body
  std::vector<std::string> line_names;
  for (size_t i = 0; i < model.network->size(); ++i)
    if (end_on_body(model, i, static_cast<int>(slot)) >= 0) {
      mine.push_back(i);
      line_names.push_back(all_names[i]);
    }
  std::vector<std::string> header{"force_N",  "offset_m", "surge_m",  "sway_m",  "heave_m",
                                  "set_down_m", "roll_deg", "pitch_deg", "yaw_deg"};
  for (const std::string& n : line_names) header.push_back("tension_" + n + "_N");
  for (const std::string& n : line_names) header.push_back("safety_factor_" + n);
  io::CsvWriter csv(out.open("offset_curve.csv"), header);
  const double a = opt.direction_deg * kDegToRad;
  const Vec3 dir(std::cos(a), std::sin(a), 0.0);
  const auto o6 = static_cast<Eigen::Index>(6 * slot);
  std::vector<double> force, offset, setdown, pitch;
  std::vector<std::vector<double>> tension(line_names.size());
  lines::Equilibrium prev;
  for (int k = 0; k <= opt.steps; ++k) {
    const double f = opt.max_force * k / opt.steps;
    VecX load = external;
    load.segment<3>(o6) += f * dir;
    // continuation from the previous point (the solver steps the load change when Newton fails)
    const lines::Equilibrium eq = solve_moored(model, load, k == 0 ? nullptr : &prev);
    const Vec3 d = eq.offset.segment<3>(o6);
    const Vec3 rpy = rotation_deg(model.models[slot].rest, eq.poses[slot]);
    // pitch about the axis normal to the force direction (positive: top leans along the force)
    const double tilt = rpy.y() * std::cos(a) - rpy.x() * std::sin(a);
    std::vector<io::CsvWriter::Cell> row{f, d.dot(dir), d.x(), d.y(), d.z(), -d.z(), rpy.x(), rpy.y(), rpy.z()};
    std::vector<io::CsvWriter::Cell> sf;
    for (size_t j = 0; j < mine.size(); ++j) {
      const size_t i = mine[j];
      const lines::LineModel& m = model.network->line(i).model;
      const lines::StaticSolution& s = eq.mooring.lines[i].solution;
      const double t = (end_on_body(model, i, static_cast<int>(slot)) == 0 ? s.end_a : s.end_b).tension;
      row.push_back(t);
      tension[j].push_back(t);
      const double mbl = smallest_mbl(m);
      sf.push_back(mbl > 0.0 ? io::CsvWriter::Cell(mbl / max_tension(m, s)) : io::CsvWriter::Cell(std::string()));
    }
    row.insert(row.end(), sf.begin(), sf.end());
    csv.row(row);
    force.push_back(f);
    offset.push_back(d.dot(dir));
    setdown.push_back(-d.z());
    pitch.push_back(tilt);
    prev = eq;
  }
  log::info("offset curve of body '" + model.models[slot].name + "': " + format_number(offset.back(), 4) + " m at " +
            format_number(opt.max_force, 4) + " N");
  report::Panel panel;
  panel.title = "Offset curve of " + model.models[slot].name + ", force towards " + format_number(opt.direction_deg, 4) + " deg";
  panel.rows = 2;
  panel.cols = 2;
  auto fig = [](std::string title, std::string ylabel) {
    report::Figure f;
    f.title = std::move(title);
    f.xlabel = "offset along the force [m]";
    f.ylabel = std::move(ylabel);
    return f;
  };
  report::Figure f1 = fig("Restoring force", "applied force [kN]");
  std::vector<double> fk;
  for (double v : force) fk.push_back(v / 1e3);
  f1.series.push_back({"", offset, fk, report::SeriesStyle::kLinesPoints, std::nullopt, report::Axis::kY1});
  f1.legend = report::LegendPosition::kNone;
  report::Figure f2 = fig("Set-down", "set-down [m]");
  f2.series.push_back({"", offset, setdown, report::SeriesStyle::kLinesPoints, std::nullopt, report::Axis::kY1});
  f2.legend = report::LegendPosition::kNone;
  report::Figure f3 = fig("Inclination", "tilt about the axis normal to the force [deg]");
  f3.series.push_back({"", offset, pitch, report::SeriesStyle::kLinesPoints, std::nullopt, report::Axis::kY1});
  f3.legend = report::LegendPosition::kNone;
  report::Figure f4 = fig("Line tensions at the body", "tension [kN]");
  for (size_t i = 0; i < line_names.size(); ++i) {
    std::vector<double> tk;
    for (double v : tension[i]) tk.push_back(v / 1e3);
    f4.series.push_back({line_names[i], offset, tk, report::SeriesStyle::kLinesPoints, std::nullopt, report::Axis::kY1});
  }
  panel.figures = {f1, f2, f3, f4};
  report::write_panel(panel, out.reserve("offset_curve.png"), out.reserve("offset_curve.svg"));
}

}  // namespace coral::app
