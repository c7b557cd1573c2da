#include "static_run.hpp"

#include "coral/core/log.hpp"
#include "coral/io/csv.hpp"
#include "coral/io/json.hpp"
#include "coral/io/output_set.hpp"
#include "coral/lines/line_statics.hpp"
#include "static_model.hpp"

namespace coral::app {

namespace {

io::Json end_json(const lines::EndForce& f, const lines::LineEnd& e) {
  io::Json o = io::Json::object();
  o["support"] = e.label;
  io::Json p = io::Json::array();
  for (int k = 0; k < 3; ++k) p.push_back(e.position[k]);
  o["position_m"] = p;
  o["tension_N"] = f.tension;
  o["horizontal_force_N"] = f.horizontal;
  o["vertical_force_N"] = f.vertical;
  o["angle_deg"] = f.angle_deg;
  return o;
}

}  // namespace

void run_static(const CommonOptions& common, const StaticRunOptions& opt) {
  const io::Case c = io::read_case(common.case_file, common.overrides);
  if (c.lines.empty())
    throw ConfigError("coral-static: the case defines no lines (section `lines`)");
  io::OutputSet out(common.output_dir);
  io::CsvWriter shapes(out.open("line_shapes.csv"),
                       {"line", "s_m", "x_m", "y_m", "z_m", "tension_N", "wall_tension_N"});
  io::Json summary = io::Json::object();
  summary["case"] = c.name;
  summary["command"] = command_line(common);
  summary["sea_state"] = opt.sea_state.empty() ? io::Json() : io::Json(opt.sea_state);
  io::Json jl = io::Json::array();
  for (size_t i = 0; i < c.lines.size(); ++i) {
    const lines::LineModel m = build_line_model(c, i, opt.sea_state);
    if (common.progress) log::info("line '" + m.name + "': " + std::to_string(m.element_count()) + " elements");
    const lines::StaticSolution s = lines::solve_statics(m);
    io::Json o = io::Json::object();
    o["name"] = m.name;
    o["length_m"] = m.total_length();
    o["elements"] = static_cast<double>(m.element_count());
    o["end_a"] = end_json(s.end_a, m.end_a);
    o["end_b"] = end_json(s.end_b, m.end_b);
    o["laid_length_m"] = s.laid_length;
    o["min_tension_N"] = s.min_tension;
    o["min_tension_s_m"] = s.min_tension_s;
    io::Json conv = io::Json::object();
    conv["iterations"] = static_cast<double>(s.report.iterations);
    conv["load_steps"] = static_cast<double>(s.report.load_steps);
    conv["scaled_residual"] = s.report.residual;
    conv["start"] = s.report.start;
    o["convergence"] = conv;
    if (!c.lines[i].tension_at.empty()) {
      io::Json ta = io::Json::array();
      for (double f : c.lines[i].tension_at) {
        io::Json p = io::Json::object();
        p["fraction"] = f;
        p["tension_N"] = lines::tension_at(m, s.y, f * m.total_length());
        ta.push_back(p);
      }
      o["tension_at"] = ta;
    }
    jl.push_back(o);
    for (const lines::LineSample& p : lines::sample_line(m, s.y, opt.samples_per_element))
      shapes.row({m.name, p.s, p.r.x(), p.r.y(), p.r.z(), p.tension, p.wall_tension});
    log::info("line '" + m.name + "': fairlead/end_b tension " + std::to_string(s.end_b.tension / 1e3) +
              " kN, end_a " + std::to_string(s.end_a.tension / 1e3) + " kN, laid " + std::to_string(s.laid_length) +
              " m (" + std::to_string(s.report.iterations) + " Newton iterations)");
  }
  summary["lines"] = jl;
  out.open("equilibrium.json") << summary.dump(2) << "\n";
  out.commit();
}

}  // namespace coral::app
