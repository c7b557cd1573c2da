#include "connector_statics.hpp"

#include <string>
#include <vector>

#include "common/sim_model_build.hpp"
#include "coral/core/error.hpp"
#include "coral/core/log.hpp"
#include "coral/io/csv.hpp"
#include "coral/io/json.hpp"
#include "coral/io/output_set.hpp"

namespace coral::app {

namespace {

bool on_line(const io::ConnectorNodeSpec& n) {
  return n.kind == io::ConnectorNodeSpec::Kind::kLineEnd || n.kind == io::ConnectorNodeSpec::Kind::kLineNode;
}

/// Static equilibrium of the case with an extra vertical force F [N] on body `b` (at its reference point),
/// in calm water: no waves and no wind; the steady current only of the sea state named by --sea-state
/// (`current_of`, empty: none). The simulator's loads are taken at t0 with no ramp, so the sea state of
/// analysis.time would otherwise enter with its instantaneous wave, wind and current loads at t = 0.
SimModel equilibrium(const io::Case& base, int b, double F, const std::string& current_of) {
  io::Case c = base;
  if (!current_of.empty() && c.sea_state_index(current_of) < 0)
    throw InputError({"--sea-state", 0, ""}, "no sea state named '" + current_of + "'");
  for (io::SeaStateSpec& ss : c.sea_states) {
    ss.waves = io::WaveSpec{};
    ss.wind = io::WindSpec{};
    if (ss.name != current_of) ss.current = io::CurrentSpec{};
  }
  if (!current_of.empty()) c.time.sea_state = current_of;
  io::BodySpec& bs = c.bodies[static_cast<size_t>(b)];
  if (!bs.external_force) bs.external_force = io::ExternalForceSpec{};
  bs.external_force->force.z() += F;
  bs.external_force->release.reset();
  SimModelOptions mo = sim_model_options(c);
  mo.static_start = true;
  io::TimeAnalysisSpec time = c.time;
  time.ramp = 0.0;
  return build_sim_model(c, time, mo);
}

std::string column(const sim::Channel& ch) { return ch.name + "_" + (ch.unit == "-" ? std::string("flag") : ch.unit); }

}  // namespace

bool has_line_connectors(const io::Case& c) {
  for (const io::ConnectorSpec& s : c.connectors)
    if (on_line(s.a) || on_line(s.b)) return true;
  return false;
}

void run_connector_statics(const io::Case& c, const CommonOptions& common, const StaticRunOptions& opt) {
  if (!opt.remove_line.empty() || opt.offset_curve)
    throw ConfigError("coral-static: --remove-line and --offset-direction are not available with connectors on line "
                      "nodes yet (use --heave-curve / --force)");
  int body = -1;
  if (!opt.body.empty()) {
    body = c.body_index(opt.body);
    if (body < 0) throw InputError({"--body", 0, ""}, "no body named '" + opt.body + "'");
  } else {
    for (const io::ConnectorSpec& s : c.connectors)
      if (on_line(s.b) && s.a.kind == io::ConnectorNodeSpec::Kind::kBody) {
        body = s.a.body_index;
        break;
      }
  }
  if (body < 0) body = 0;
  if (opt.force.tail<3>() != Vec3::Zero() || opt.force.head<2>() != Eigen::Vector2d::Zero())
    throw InputError({"--force", 0, ""}, "with connectors on line nodes only a vertical force FZ is supported");
  io::OutputSet out(common.output_dir);
  SimModel m = equilibrium(c, body, opt.force[2], opt.sea_state);
  const sim::Simulator& s = *m.simulator;
  std::vector<double> v(s.channels().size());
  s.channel_values(v.data());
  io::Json summary = io::Json::object();
  summary["case"] = c.name;
  summary["command"] = command_line(common);
  summary["method"] = "coupled static Newton of bodies, lines and connectors (sim::Simulator::solve_static); "
                      "riser tops and guided nodes free; friction off; calm water (no waves, no wind)" +
                      std::string(opt.sea_state.empty() ? ", no current" : ", steady current of " + opt.sea_state);
  summary["static_iterations"] = static_cast<double>(m.static_iterations);
  summary["force_z_N"] = opt.force[2];
  io::Json jb = io::Json::array();
  for (size_t i = 0; i < s.body_count(); ++i) {
    io::Json b = io::Json::object();
    b["name"] = s.body_properties(i).name;
    io::Json off = io::Json::array();
    for (int k = 0; k < 6; ++k) off.push_back(s.body(i).displacement[k]);
    b["offset_m_rad"] = off;
    jb.push_back(b);
  }
  summary["bodies"] = jb;
  io::Json ch = io::Json::object();
  for (size_t k = 0; k < v.size(); ++k) ch[column(s.channels()[k])] = v[k];
  summary["channels"] = ch;
  for (const std::string& n : m.notes) log::info(n);
  log::info("connector statics: equilibrium in " + std::to_string(m.static_iterations) + " Newton iterations, heave " +
            std::to_string(s.body(static_cast<size_t>(body)).displacement[2]) + " m");
  if (opt.heave_curve) {
    std::vector<std::string> header{"force_N"};
    for (const sim::Channel& cc : s.channels()) header.push_back(column(cc));
    io::CsvWriter csv(out.open("heave_curve.csv"), header);
    for (int k = 0; k <= opt.steps; ++k) {
      const double F = opt.force[2] + opt.max_force * (2.0 * k / opt.steps - 1.0);
      const SimModel mk = equilibrium(c, body, F, opt.sea_state);
      std::vector<double> vk(mk.simulator->channels().size());
      mk.simulator->channel_values(vk.data());
      std::vector<io::CsvWriter::Cell> row{F};
      for (double x : vk) row.push_back(x);
      csv.row(row);
      if (common.progress) log::info("heave curve: F = " + std::to_string(F) + " N");
    }
  }
  out.open("equilibrium.json") << summary.dump(2) << "\n";
  out.open("summary.json") << summary.dump(2) << "\n";  // the same: what coral-report waits for
  out.commit();
}

}  // namespace coral::app
