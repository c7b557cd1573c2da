#include "static_run.hpp"

#include <algorithm>

#include "body_output.hpp"
#include "body_statics.hpp"
#include "connector_statics.hpp"
#include "coral/core/log.hpp"
#include "coral/io/csv.hpp"
#include "coral/io/json.hpp"
#include "coral/io/output_set.hpp"
#include "coral/lines/line_statics.hpp"
#include "offset_curve.hpp"
#include "common/frequency_model.hpp"
#include "common/line_model_build.hpp"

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

io::Json line_json(const io::LineSpec& spec, const lines::LineModel& m, const lines::StaticSolution& s) {
  io::Json o = io::Json::object();
  o["name"] = m.name;
  o["length_m"] = m.total_length();
  o["elements"] = static_cast<double>(m.element_count());
  o["end_a"] = end_json(s.end_a, m.end_a);
  o["end_b"] = end_json(s.end_b, m.end_b);
  o["laid_length_m"] = s.laid_length;
  o["min_tension_N"] = s.min_tension;
  o["min_tension_s_m"] = s.min_tension_s;
  const LineCapacity cap = line_capacity(spec, m, s);
  o["max_tension_N"] = cap.max_tension;
  o["mbl_N"] = cap.mbl > 0.0 ? io::Json(cap.mbl) : io::Json();
  o["safety_factor"] = cap.mbl > 0.0 ? io::Json(cap.safety_factor) : io::Json();
  o["anchor_uplift_N"] = cap.has_anchor ? io::Json(cap.anchor_uplift) : io::Json();
  io::Json conv = io::Json::object();
  conv["iterations"] = static_cast<double>(s.report.iterations);
  conv["load_steps"] = static_cast<double>(s.report.load_steps);
  conv["scaled_residual"] = s.report.residual;
  conv["start"] = s.report.start;
  o["convergence"] = conv;
  if (!spec.tension_at.empty()) {
    io::Json ta = io::Json::array();
    for (double f : spec.tension_at) {
      io::Json p = io::Json::object();
      p["fraction"] = f;
      p["tension_N"] = lines::tension_at(m, s.y, f * m.total_length());
      ta.push_back(p);
    }
    o["tension_at"] = ta;
  }
  return o;
}

}  // namespace

void run_static(const CommonOptions& common, const StaticRunOptions& opt) {
  const io::Case c = io::read_case(common.case_file, common.overrides);
  if (c.lines.empty())
    throw ConfigError("coral-static: the case defines no lines (section `lines`)");
  if (opt.heave_curve && !has_line_connectors(c))
    throw ConfigError("coral-static --heave-curve: needs connectors on line nodes (tensioners, keel guides)");
  if (has_line_connectors(c) && (opt.moored || opt.heave_curve)) {
    run_connector_statics(c, common, opt);  // tensioners / keel guides: coupled static Newton
    return;
  }
  std::string removed = opt.remove_line;  // --remove-line, or the line of a non-transient event
  for (const io::EventSpec& e : c.events)
    if (!e.transient && e.line != removed) {
      if (!removed.empty())
        throw ConfigError("coral-static: one removed line at a time (--remove-line, non-transient events): '" +
                          removed + "' and '" + e.line + "'");
      removed = e.line;
    }
  // Moored bodies first: their equilibrium gives the shapes of the lines they carry.
  MooredModel mm;
  lines::Equilibrium eq;
  std::vector<int> line_slot(c.lines.size(), -1);  // network line of each case line
  std::vector<std::string> net_names, body_names;
  int loaded = 0;
  VecX force;
  if (opt.moored) {
    const FrequencyModel fm = build_frequency_model(c);
    mm = build_moored_model(c, fm, opt.sea_state, removed);
    if (mm.bodies.empty()) throw ConfigError("coral-static --moored: no line ends on a body");
    for (int b : mm.bodies) {
      const io::BodySpec& bs = c.bodies[static_cast<size_t>(b)];
      body_names.push_back(bs.name);
      if (bs.linear_stiffness != Mat6::Zero())
        log::warning("body '" + bs.name + "' carries lines and a linear_stiffness: both restore it in the statics "
                     "(is the linear_stiffness an equivalent of the same mooring?)");
    }
    if (!opt.body.empty()) {
      loaded = mm.slot(c.body_index(opt.body));
      if (loaded < 0) throw InputError({"--body", 0, ""}, "no moored body named '" + opt.body + "'");
    }
    for (size_t j = 0; j < mm.case_lines.size(); ++j) {
      line_slot[mm.case_lines[j]] = static_cast<int>(j);
      net_names.push_back(c.lines[mm.case_lines[j]].name);
    }
    force = VecX::Zero(static_cast<Eigen::Index>(6 * mm.bodies.size()));
    force.segment<6>(6 * loaded) = opt.force;
    eq = solve_moored(mm, mm.environmental_load() + force);
    for (size_t k = 0; k < mm.bodies.size(); ++k) {
      const Vec6 off = eq.offset.segment<6>(6 * static_cast<Eigen::Index>(k));
      log::info("body '" + body_names[k] + "': equilibrium in " + std::to_string(eq.iterations) +
                " Newton iterations, offset [" + std::to_string(off[0]) + ", " + std::to_string(off[1]) + ", " +
                std::to_string(off[2]) + "] m");
    }
  } else if (!opt.remove_line.empty() || opt.offset_curve || opt.force != Vec6::Zero()) {
    throw ConfigError("coral-static: --force, --remove-line and --offset-direction need --moored");
  }
  io::OutputSet out(common.output_dir);
  io::CsvWriter shapes(out.open("line_shapes.csv"),
                       {"line", "s_m", "x_m", "y_m", "z_m", "tension_N", "wall_tension_N"});
  io::Json summary = io::Json::object();
  summary["case"] = c.name;
  summary["command"] = command_line(common);
  summary["sea_state"] = opt.sea_state.empty() ? io::Json() : io::Json(opt.sea_state);
  summary["condition"] = removed.empty() ? io::Json("intact") : io::Json("damaged: line '" + removed + "' removed");
  io::Json jl = io::Json::array();
  for (size_t i = 0; i < c.lines.size(); ++i) {
    if (c.lines[i].name == removed) continue;
    lines::LineModel m;
    lines::StaticSolution s;
    if (line_slot[i] >= 0) {
      const size_t j = static_cast<size_t>(line_slot[i]);
      m = mm.network->line(j).model;
      m.end_a.position = eq.mooring.lines[j].position[0];
      m.end_b.position = eq.mooring.lines[j].position[1];
      s = eq.mooring.lines[j].solution;
    } else {
      m = build_line_model(c, i, opt.sea_state);
      if (common.progress) log::info("line '" + m.name + "': " + std::to_string(m.element_count()) + " elements");
      s = lines::solve_statics(m);
    }
    jl.push_back(line_json(c.lines[i], m, s));
    for (const lines::LineSample& p : lines::sample_line(m, s.y, opt.samples_per_element))
      shapes.row({m.name, p.s, p.r.x(), p.r.y(), p.r.z(), p.tension, p.wall_tension});
    log::info("line '" + m.name + "': fairlead/end_b tension " + std::to_string(s.end_b.tension / 1e3) +
              " kN, end_a " + std::to_string(s.end_a.tension / 1e3) + " kN, laid " + std::to_string(s.laid_length) +
              " m (" + std::to_string(s.report.iterations) + " Newton iterations)");
  }
  summary["lines"] = jl;
  if (opt.moored) {
    io::Json chk = io::Json::object();
    chk["max_relative_deviation"] = stiffness_check(mm, eq);
    chk["method"] = "central differences of all moored bodies' loads, 1 mm and 1e-5 rad";
    io::Json jb = io::Json::array();
    for (size_t k = 0; k < mm.bodies.size(); ++k) {
      io::Json b = body_json(mm, k, eq, force);
      b["stiffness_check"] = chk;
      jb.push_back(b);
    }
    summary["bodies"] = jb;
    write_stiffness_csv(out.open("stiffness.csv"), mm, eq, body_names);
    if (opt.offset_curve)
      write_offset_curve(out, mm, static_cast<size_t>(loaded), mm.environmental_load() + force,
                         {opt.offset_direction_deg, opt.max_force, opt.steps}, net_names);
  }
  out.open("equilibrium.json") << summary.dump(2) << "\n";
  out.open("summary.json") << summary.dump(2) << "\n";  // the same: what coral-report waits for
  out.commit();
}

}  // namespace coral::app
