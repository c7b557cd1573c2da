#include "sim_report.hpp"

#include "sim_events.hpp"

#include <cmath>
#include <stdexcept>

#include "common/file_names.hpp"
#include "coral/core/log.hpp"
#include "coral/core/text.hpp"
#include "coral/io/json.hpp"
#include "coral/post/channel_table.hpp"
#include "coral/report/plot.hpp"

namespace coral::app {

namespace {

std::vector<post::ChannelStatistics> statistics(const SimRecord& rec, double dt_out, double ramp) {
  std::vector<post::ChannelStatistics> rows;
  const double t0 = rec.time().empty() ? 0.0 : rec.time().front();
  for (size_t k = 0; k < rec.channels().size(); ++k) {
    const sim::Channel& ch = rec.channels()[k];
    try {
      rows.push_back(post::channel_statistics(ch.name, ch.unit, rec.values(k), dt_out, t0, ramp));
    } catch (const std::invalid_argument& e) {
      post::ChannelStatistics r;
      r.channel = ch.name;
      r.unit = ch.unit;
      r.mean = r.std = r.min = r.max = r.mpm_3h = std::nan("");
      r.extreme.note = e.what();
      rows.push_back(r);
    }
  }
  return rows;
}

void plot_group(io::OutputSet& out, const SimRecord& rec, const std::string& title, const std::string& stem,
                const std::vector<size_t>& idx, int cols) {
  if (idx.empty()) return;
  report::Panel p;
  p.cols = cols;
  p.rows = static_cast<int>((idx.size() + static_cast<size_t>(cols) - 1) / static_cast<size_t>(cols));
  p.title = title;
  const size_t n = rec.time().size(), stride = std::max<size_t>(1, n / 4000);  // at most ~4000 points per curve
  for (size_t k : idx) {
    report::Figure f;
    const sim::Channel& ch = rec.channels()[k];
    f.title = ch.name;
    f.xlabel = "Time [s]";
    f.ylabel = ch.name + " [" + ch.unit + "]";
    report::Series s;
    for (size_t i = 0; i < n; i += stride) {
      s.x.push_back(rec.time()[i]);
      s.y.push_back(rec.values(k)[i]);
    }
    f.series.push_back(std::move(s));
    p.figures.push_back(std::move(f));
  }
  report::write_panel(p, out.reserve(stem + ".png"), out.reserve(stem + ".svg"));
}

/// Per coupled element with a solver of its own: the work of its dynamic trials (sim::SolverWork);
/// trials and restarts summed into `total`.
io::Json solver_work_json(const sim::Simulator& s, sim::SolverWork& total) {
  io::Json a = io::Json::array();
  for (size_t i = 0; i < s.coupling_count(); ++i) {
    const sim::SolverWork w = s.coupling(i).solver_work();
    total.trials += w.trials;
    total.restarts += w.restarts;
    if (w.calls == 0 && w.trials == 0) continue;
    io::Json o = io::Json::object();
    o["name"] = s.coupling(i).name();
    o["calls"] = static_cast<double>(w.calls);
    o["trials"] = static_cast<double>(w.trials);
    o["residual_assemblies"] = static_cast<double>(w.assemblies);
    o["tangent_assemblies"] = static_cast<double>(w.tangents);
    o["restarts"] = static_cast<double>(w.restarts);
    o["regime_switches"] = static_cast<double>(w.regime_switches);
    a.push_back(o);
  }
  return a;
}

}  // namespace

void write_sim_report(io::OutputSet& out, const io::Case& c, const SimModel& model, const SimRecord& rec,
                      const SimRunInfo& info, const CommonOptions& common, bool plots) {
  const double dt_out = c.time.dt * static_cast<double>(info.output_every);
  const std::vector<post::ChannelStatistics> stats = statistics(rec, dt_out, c.time.ramp);
  post::write_statistics_csv(out.open("statistics.csv"), stats);

  const sim::Simulator& s = *model.simulator;
  io::Json j = io::Json::object();
  j["tool"] = "coral-sim";
  j["case"] = c.file.string();
  j["command"] = command_line(common);
  io::Json run = io::Json::object();
  run["sea_state"] = c.time.sea_state;
  run["duration_s"] = c.time.duration;
  run["dt_s"] = c.time.dt;
  run["ramp_s"] = c.time.ramp;
  run["seed"] = c.time.seed;
  run["output_interval_s"] = dt_out;
  run["initial"] = info.restart.empty() ? c.simulation.initial : "restart";
  if (!info.restart.empty()) run["restart_from"] = info.restart;
  run["static_iterations"] = model.static_iterations;
  run["steps"] = s.steps();
  run["newton_iterations"] = s.total_iterations();
  run["mean_newton_iterations"] = s.steps() > 0 ? static_cast<double>(s.total_iterations()) / static_cast<double>(s.steps()) : 0.0;
  run["wall_time_s"] = info.wall_time;
  run["stepping_wall_time_s"] = info.run_wall_time;
  run["real_time_factor"] = info.run_wall_time > 0 ? info.simulated / info.run_wall_time : 0.0;
  sim::SolverWork total;
  const io::Json line_solver = solver_work_json(s, total);
  run["line_trials"] = static_cast<double>(total.trials);
  run["line_restarts"] = static_cast<double>(total.restarts);
  j["run"] = run;
  io::Json bodies = io::Json::array();
  for (size_t i = 0; i < s.body_count(); ++i) {
    const sim::RigidBody& b = s.body_properties(i);
    io::Json o = io::Json::object();
    o["name"] = b.name;
    o["mass_kg"] = b.mass;
    o["cog_m"] = io::Json::numbers({b.cog.x(), b.cog.y(), b.cog.z()});
    const Vec6 d = s.body(i).displacement;
    o["final_displacement"] = io::Json::numbers({d[0], d[1], d[2], d[3], d[4], d[5]});
    bodies.push_back(o);
  }
  j["bodies"] = bodies;
  io::Json lines = io::Json::array();
  for (size_t i = 0; i < s.coupling_count(); ++i) lines.push_back(io::Json(s.coupling(i).name()));
  j["lines"] = lines;
  j["line_solver"] = line_solver;
  io::Json ch = io::Json::array();
  for (const post::ChannelStatistics& r : stats) {
    io::Json o = io::Json::object();
    o["channel"] = r.channel;
    o["unit"] = r.unit;
    o["mean"] = r.mean;
    o["std"] = r.std;
    o["min"] = r.min;
    o["max"] = r.max;
    o["mpm_3h"] = r.mpm_3h;
    o["mpm_method"] = r.extreme.method;
    if (!r.extreme.note.empty()) o["note"] = r.extreme.note;
    ch.push_back(o);
  }
  j["channels"] = ch;
  io::Json notes = io::Json::array();
  for (const std::string& n : model.notes) notes.push_back(io::Json(n));
  notes.push_back(io::Json(std::string("angles roll/pitch/yaw: z-y'-x'' Euler angles of R R0^T in degrees; "
                                       "translations: displacement of the point from its rest position")));
  j["notes"] = notes;
  if (model.events) j["events"] = write_line_events(out, *model.events);  // and events.csv
  out.open("summary.json") << j.dump(2) << '\n';

  if (!plots) return;
  try {
    for (size_t i = 0; i < s.body_count(); ++i) {
      const std::string& name = s.body_properties(i).name;
      std::vector<size_t> idx;
      for (size_t k = 0; k < rec.channels().size(); ++k)
        for (int d = 0; d < 6; ++d)
          if (rec.channels()[k].name == name + "." + dof_name(d)) idx.push_back(k);
      plot_group(out, rec, "Motions of " + name + " (reference point)", "motions_" + file_safe(name), idx, 3);
    }
    std::vector<size_t> tens, env;
    for (size_t k = 0; k < rec.channels().size(); ++k) {
      const std::string& n = rec.channels()[k].name;
      if (n.size() > 10 && (n.ends_with(".tension_a") || n.ends_with(".tension_b"))) tens.push_back(k);
      if (n == "wave.elevation" || n == "wind.speed") env.push_back(k);
    }
    if (tens.size() > 12) tens.resize(12);
    plot_group(out, rec, "Line end tensions", "tensions", tens, 2);
    plot_group(out, rec, "Environment", "environment", env, 1);
  } catch (const ConfigError& e) {
    log::warning(std::string("plots skipped: ") + e.what());
  }
}

}  // namespace coral::app
