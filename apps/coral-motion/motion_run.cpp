#include "motion_run.hpp"

#include <cmath>
#include <sstream>

#include "coral/core/error.hpp"
#include "coral/core/log.hpp"
#include "coral/io/case_model.hpp"
#include "coral/io/csv.hpp"
#include "coral/io/json.hpp"
#include "coral/io/output_set.hpp"
#include "coral/lines/line_dynamics.hpp"
#include "coral/report/plot.hpp"
#include "common/line_model_build.hpp"

namespace coral::app {

namespace {

lines::EndMotion make_motion(const MotionRunOptions& opt, double* period) {
  if (!opt.motion_file.empty()) return lines::EndMotion::read(opt.motion_file);
  std::stringstream ss(opt.harmonic);
  double v[3];
  char comma = 0;
  if (!(ss >> v[0] >> comma >> v[1] >> comma >> v[2]))
    throw InputError({"--motion", 0, ""}, "expected harmonic:SURGE_AMP,HEAVE_AMP,PERIOD (got '" + opt.harmonic + "')");
  *period = v[2];
  return lines::EndMotion::harmonic(Vec3(v[0], 0.0, v[1]), v[2], v[2]);
}

/// Statistics of x over the samples with time >= from.
io::Json stats(const std::vector<double>& time, const std::vector<double>& x, double from, double static_value) {
  double lo = 1e300, hi = -1e300, sum = 0.0, sq = 0.0, n = 0.0;
  for (size_t k = 0; k < x.size(); ++k) {
    if (time[k] < from - 1e-9) continue;
    const double v = x[k];
    lo = std::min(lo, v), hi = std::max(hi, v), sum += v, sq += v * v, n += 1.0;
  }
  const double mean = sum / std::max(n, 1.0);
  io::Json o = io::Json::object();
  o["static_N"] = static_value;
  o["min_N"] = lo;
  o["max_N"] = hi;
  o["mean_N"] = mean;
  o["std_N"] = std::sqrt(std::max(sq / n - mean * mean, 0.0));
  o["peak_to_peak_N"] = hi - lo;
  return o;
}

}  // namespace

void run_motion(const CommonOptions& common, const MotionRunOptions& opt) {
  const io::Case c = io::read_case(common.case_file, common.overrides);
  if (c.lines.empty()) throw ConfigError("coral-motion: the case defines no lines (section `lines`)");
  double period = 0.0;
  const lines::EndMotion motion = make_motion(opt, &period);
  const double t0 = motion.start_time();
  const double t1 = opt.duration >= 0.0 ? t0 + opt.duration : (motion.is_series() ? motion.end_time() : 5.0 * period);
  lines::DynamicOptions dopt;
  dopt.dt = opt.dt;
  dopt.axial_damping_ratio = opt.axial_damping;
  std::vector<lines::TensionHistory> hist;
  std::vector<std::string> names;
  io::Json summary = io::Json::object();
  summary["case"] = c.name;
  summary["command"] = command_line(common);
  summary["time_step_s"] = opt.dt;
  summary["start_s"] = t0;
  summary["end_s"] = t1;
  // A record starting at negative time has a ramp-in (MoorDyn's convention): statistics from t = 0.
  const double stats_from = std::min(std::max(t0, 0.0), t1);
  summary["statistics_from_s"] = stats_from;
  summary["scheme"] = "Newmark average acceleration (beta 1/4, gamma 1/2), Newton per step, Eigen SparseLU";
  io::Json jl = io::Json::array();
  for (size_t i = 0; i < c.lines.size(); ++i) {
    const lines::LineModel m = build_line_model(c, i, opt.sea_state);
    if (common.progress) log::info("line '" + m.name + "': " + std::to_string(m.element_count()) + " elements");
    hist.push_back(lines::simulate(m, motion, t0, t1, dopt));
    names.push_back(m.name);
    const lines::TensionHistory& h = hist.back();
    io::Json o = io::Json::object();
    o["name"] = m.name;
    o["top"] = stats(h.time, h.top, stats_from, h.statics.end_b.tension);
    o["bottom"] = stats(h.time, h.bottom, stats_from, h.statics.end_a.tension);
    o["newton_iterations"] = static_cast<double>(h.iterations);
    jl.push_back(o);
    log::info("line '" + m.name + "': top tension " + std::to_string(h.statics.end_b.tension / 1e3) + " kN static, " +
              std::to_string(o["top"]["peak_to_peak_N"].number() / 1e3) + " kN peak-to-peak");
  }
  summary["lines"] = jl;
  io::OutputSet out(common.output_dir);
  std::vector<std::string> header = {"time_s"};
  for (const std::string& n : names) header.push_back(n + "_top_N"), header.push_back(n + "_bottom_N");
  io::CsvWriter csv(out.open("tensions.csv"), header);
  for (size_t k = 0; k < hist.front().time.size(); ++k) {
    std::vector<io::CsvWriter::Cell> row = {hist.front().time[k]};
    for (const auto& h : hist) row.emplace_back(h.top[k]), row.emplace_back(h.bottom[k]);
    csv.row(row);
  }
  out.open("summary.json") << summary.dump(2) << "\n";
  report::Figure fig;
  fig.title = "Top (end_b) tension, prescribed motion";
  fig.xlabel = "time [s]";
  fig.ylabel = "tension [kN]";
  for (size_t i = 0; i < hist.size(); ++i) {
    report::Series s;
    s.label = names[i];
    s.x = hist[i].time;
    for (double v : hist[i].top) s.y.push_back(v / 1e3);
    fig.series.push_back(std::move(s));
  }
  report::write_figure(fig, out.reserve("tensions.png"), out.reserve("tensions.svg"));
  out.commit();
}

}  // namespace coral::app
