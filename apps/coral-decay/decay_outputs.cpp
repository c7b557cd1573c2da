#include "decay_outputs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/file_names.hpp"
#include "coral/core/error.hpp"
#include "coral/core/text.hpp"
#include "coral/core/types.hpp"
#include "coral/io/csv.hpp"
#include "coral/report/plot.hpp"

namespace coral::app::decay_io {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
using Cell = io::CsvWriter::Cell;

Cell num(double v) { return std::isfinite(v) ? Cell(v) : Cell(std::string("nan")); }

std::string column_name(const std::string& channel, const std::string& unit) {
  return unit == "-" || unit.empty() ? channel : channel + "_" + unit;
}
}  // namespace

DisplayUnit display_unit(const DecayRecord& r) {
  if (r.dof < 0) return {"-", 1.0};
  return r.rotation ? DisplayUnit{"deg", kRadToDeg} : DisplayUnit{"m", 1.0};
}

void write_series(io::OutputSet& out, const DecayOutcome& o) {
  const DecayRecord& r = o.record;
  const DisplayUnit u = display_unit(r);
  std::vector<std::string> header = {"time_s", column_name(r.channel, u.unit), "envelope_upper", "envelope_lower"};
  for (size_t e = 0; e < r.extra_names.size(); ++e) header.push_back(column_name(r.extra_names[e], r.extra_units[e]));
  io::CsvWriter w(out.open("decay_" + file_safe(r.name) + ".csv"), header);
  const double xe = o.result.equilibrium;
  const double t_first = o.result.cycles_used > 0 ? [&] {
    for (const auto& c : o.result.cycles)
      if (c.used) return c.t_start;
    return kNaN;
  }() : kNaN;
  std::vector<Cell> row(header.size());
  for (size_t j = 0; j < r.time.size(); ++j) {
    const double a = r.time[j] >= t_first ? post::decay_envelope(o.result, r.time[j]) : kNaN;
    row[0] = r.time[j];
    row[1] = r.value[j] * u.factor;
    row[2] = num((xe + a) * u.factor);
    row[3] = num((xe - a) * u.factor);
    for (size_t e = 0; e < r.extra_names.size(); ++e) row[4 + e] = r.extra_values[e][j];
    w.row(row);
  }
}

void write_cycles(io::OutputSet& out, const DecayOutcome& o) {
  const DisplayUnit u = display_unit(o.record);
  io::CsvWriter w(out.open("cycles_" + file_safe(o.record.name) + ".csv"),
                  {"cycle", "polarity", "t_start_s", "t_end_s", "period_s", "amplitude", "amplitude_start",
                   "amplitude_end", "unit", "log_decrement", "damping_ratio", "used"});
  long k = 0;
  for (const auto& c : o.result.cycles)
    w.row({++k, std::string(c.polarity > 0 ? "peak" : "trough"), c.t_start, c.t_end, c.period, c.amplitude * u.factor,
           c.amplitude_start * u.factor, c.amplitude_end * u.factor, u.unit, c.log_decrement, c.damping_ratio,
           static_cast<long>(c.used)});
}

void write_natural_periods(io::OutputSet& out, const std::vector<DecayOutcome>& all) {
  io::CsvWriter w(out.open("natural_periods.csv"),
                  {"body", "dof", "period_s", "damping_ratio", "cycles", "test", "undamped_period_s", "rao_period_s",
                   "period_difference_pct", "damping_std", "zeta1", "zeta2", "p1", "p2", "amplitude_unit",
                   "amplitude_max", "amplitude_min"});
  for (const auto& o : all) {
    const auto& r = o.result;
    const DisplayUnit u = display_unit(o.record);
    double amax = kNaN, amin = kNaN;
    for (const auto& c : r.cycles)
      if (c.used) {
        amax = std::isnan(amax) ? c.amplitude : std::max(amax, c.amplitude);
        amin = std::isnan(amin) ? c.amplitude : std::min(amin, c.amplitude);
      }
    const double diff = 100.0 * (r.undamped_period / o.record.rao_period - 1.0);
    // zeta2 and p2 per SI unit of amplitude (1/m, 1/rad)
    w.row({o.record.body.empty() ? std::string("-") : o.record.body,
           o.record.dof >= 0 ? std::string(dof_name(o.record.dof)) : o.record.channel, num(r.period), num(r.damping_ratio),
           static_cast<long>(r.cycles_used), o.record.name, num(r.undamped_period), num(o.record.rao_period), num(diff),
           num(r.damping_std), num(r.zeta1), num(r.zeta2), num(r.p1), num(r.p2), u.unit, num(amax * u.factor),
           num(amin * u.factor)});
  }
}

io::Json test_json(const DecayOutcome& o) {
  const auto& r = o.result;
  const DecayRecord& d = o.record;
  const DisplayUnit u = display_unit(d);
  io::Json j = io::Json::object();
  j["name"] = d.name;
  j["body"] = d.body;
  j["dof"] = d.dof >= 0 ? std::string(dof_name(d.dof)) : std::string();
  j["channel"] = d.channel;
  j["excitation"] = d.excitation;
  j["initial"] = d.rotation && d.excitation == "displacement" ? d.initial * kRadToDeg : d.initial;
  j["initial_unit"] = d.excitation == "force" ? std::string(d.rotation ? "N m" : "N") : u.unit;
  j["duration_s"] = d.time.empty() ? 0.0 : d.time.back() - d.time.front();
  j["dt_s"] = d.time.size() > 1 ? (d.time.back() - d.time.front()) / static_cast<double>(d.time.size() - 1) : 0.0;
  j["steps"] = d.steps;
  j["wall_time_s"] = d.wall_time;
  j["equilibrium"] = r.equilibrium * u.factor;
  j["equilibrium_given"] = std::isfinite(d.equilibrium);
  j["period_s"] = r.period;
  j["period_std_s"] = r.period_std;
  j["undamped_period_s"] = r.undamped_period;
  j["rao_period_s"] = d.rao_period;
  j["damping_ratio"] = r.damping_ratio;
  j["damping_std"] = r.damping_std;
  j["cycles"] = r.cycles_used;
  j["cycles_found"] = r.cycles.size();
  io::Json fit = io::Json::object();
  fit["fitted"] = r.fit_ok;
  fit["zeta1"] = r.zeta1;
  fit["zeta2_per_si_unit"] = r.zeta2;
  fit["r2"] = r.fit_r2;
  fit["p1_per_s"] = r.p1;
  fit["p2_per_si_unit"] = r.p2;
  fit["omega_n_rad_s"] = r.omega_n;
  j["damping_fit"] = fit;
  io::Json notes = io::Json::array();
  for (const auto& n : d.notes) notes.push_back(n);
  if (!r.note.empty()) notes.push_back(r.note);
  j["notes"] = notes;
  return j;
}

void write_plots(io::OutputSet& out, const DecayOutcome& o) {
  const DecayRecord& d = o.record;
  const auto& r = o.result;
  const DisplayUnit u = display_unit(d);
  const std::string yl = d.channel + (u.unit == "-" ? "" : " [" + u.unit + "]");
  report::Panel panel;
  panel.rows = 1;
  panel.cols = 2;
  panel.title = "Free decay " + d.name + ": T = " + format_number(r.period, 4) + " s, zeta = " +
                format_number(100.0 * r.damping_ratio, 3) + " %";
  report::Figure trace;
  trace.title = "Decay record and fitted envelope";
  trace.xlabel = "Time [s]";
  trace.ylabel = yl;
  report::Series x{"record", d.time, {}, report::SeriesStyle::kLines, std::nullopt, report::Axis::kY1};
  for (double v : d.value) x.y.push_back(v * u.factor);
  report::Series up{"envelope +", {}, {}, report::SeriesStyle::kLines, std::string("red"), report::Axis::kY1};
  report::Series lo{"envelope −", {}, {}, report::SeriesStyle::kLines, std::string("red"), report::Axis::kY1};
  double t_first = kNaN;
  for (const auto& c : r.cycles)
    if (c.used) {
      t_first = c.t_start;
      break;
    }
  if (std::isfinite(t_first)) {
    const size_t stride = std::max<size_t>(1, d.time.size() / 800);
    for (size_t j = 0; j < d.time.size(); j += stride)
      if (d.time[j] >= t_first) {
        const double a = post::decay_envelope(r, d.time[j]);
        up.x.push_back(d.time[j]);
        lo.x.push_back(d.time[j]);
        up.y.push_back((r.equilibrium + a) * u.factor);
        lo.y.push_back((r.equilibrium - a) * u.factor);
      }
  }
  trace.series.push_back(std::move(x));
  if (!up.x.empty()) {
    trace.series.push_back(std::move(up));
    trace.series.push_back(std::move(lo));
  }
  report::Figure damp;
  damp.title = "Damping ratio versus amplitude";
  damp.xlabel = "Cycle amplitude [" + u.unit + "]";
  damp.ylabel = "Damping ratio [-]";
  report::Series peaks{"peak to peak", {}, {}, report::SeriesStyle::kPoints, std::nullopt, report::Axis::kY1};
  report::Series troughs{"trough to trough", {}, {}, report::SeriesStyle::kPoints, std::nullopt, report::Axis::kY1};
  double amin = std::numeric_limits<double>::infinity(), amax = 0.0;
  for (const auto& c : r.cycles) {
    if (!c.used) continue;
    auto& s = c.polarity > 0 ? peaks : troughs;
    s.x.push_back(c.amplitude * u.factor);
    s.y.push_back(c.damping_ratio);
    amin = std::min(amin, c.amplitude);
    amax = std::max(amax, c.amplitude);
  }
  if (!peaks.x.empty()) damp.series.push_back(std::move(peaks));
  if (!troughs.x.empty()) damp.series.push_back(std::move(troughs));
  if (r.fit_ok) {
    report::Series fit{"fit zeta1 + zeta2 A", {}, {}, report::SeriesStyle::kLines, std::string("red"), report::Axis::kY1};
    for (double a : {0.0, amax}) {
      fit.x.push_back(a * u.factor);
      fit.y.push_back(r.zeta1 + r.zeta2 * a);
    }
    damp.series.push_back(std::move(fit));
  }
  if (damp.series.empty()) {
    report::Series none{"no full cycle", {0.0, 1.0}, {kNaN, kNaN}, report::SeriesStyle::kPoints, std::nullopt,
                        report::Axis::kY1};
    damp.series.push_back(std::move(none));
  }
  damp.legend = report::LegendPosition::kBottomRight;
  (void)amin;
  panel.figures.push_back(std::move(trace));
  panel.figures.push_back(std::move(damp));
  const std::string stem = "decay_" + file_safe(d.name);
  report::write_panel(panel, out.reserve(stem + ".png"), out.reserve(stem + ".svg"));
}

std::vector<DecayRecord> read_records(const DecayRunOptions& o) {
  const io::CsvTable t = io::read_csv(o.from_csv.string());
  const std::string file = o.from_csv.string();
  size_t tc = t.header.size();
  for (const std::string& name : {o.time_column, std::string("time_s"), std::string("t"), std::string("time")})
    for (size_t i = 0; i < t.header.size() && tc == t.header.size(); ++i)
      if (t.header[i] == name) tc = i;
  if (tc == t.header.size()) throw InputError({file, 1, o.time_column}, "no time column '" + o.time_column + "' (also tried time_s, t)");
  std::vector<size_t> cols;
  if (o.columns.empty()) {
    for (size_t i = 0; i < t.header.size(); ++i)
      if (i != tc) cols.push_back(i);
  } else {
    for (const auto& name : o.columns) {
      const auto it = std::find(t.header.begin(), t.header.end(), name);
      if (it == t.header.end()) {
        const std::string hint = closest_match(name, t.header);
        throw InputError({file, 1, name}, "no column '" + name + "'" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
      }
      cols.push_back(static_cast<size_t>(it - t.header.begin()));
    }
  }
  if (t.rows.size() < 8) throw InputError({file, 1, ""}, "fewer than 8 rows");
  std::vector<double> time(t.rows.size());
  for (size_t j = 0; j < t.rows.size(); ++j) {
    try {
      time[j] = t.number(j, t.header[tc]);
    } catch (const std::exception&) {
      throw InputError({file, static_cast<int>(j + 2), t.header[tc]}, "not a number: '" + t.rows[j][tc] + "'");
    }
  }
  const double dt = (time.back() - time.front()) / static_cast<double>(time.size() - 1);
  if (!(dt > 0)) throw InputError({file, 2, t.header[tc]}, "time must increase");
  for (size_t j = 0; j < time.size(); ++j)
    if (std::abs(time[j] - time[0] - static_cast<double>(j) * dt) > 1e-3 * dt)
      throw InputError({file, static_cast<int>(j + 2), t.header[tc]},
                       "time step not uniform (expected " + format_number(time[0] + j * dt, 8) + " s)");
  std::vector<DecayRecord> out;
  for (size_t c : cols) {
    DecayRecord r;
    r.name = file_safe(t.header[c]);
    r.channel = t.header[c];
    r.excitation = "record";
    r.time = time;
    r.value.resize(time.size());
    for (size_t j = 0; j < time.size(); ++j) {
      try {
        r.value[j] = t.number(j, t.header[c]);
      } catch (const std::exception&) {
        throw InputError({file, static_cast<int>(j + 2), t.header[c]}, "not a number: '" + t.rows[j][c] + "'");
      }
    }
    r.notes.push_back("recorded time series from " + file + ", column " + t.header[c] + " (analysed in its own unit)");
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace coral::app::decay_io
