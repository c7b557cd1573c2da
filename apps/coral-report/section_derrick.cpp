#include "section_derrick.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>

#include "coral/core/error.hpp"
#include "coral/io/csv.hpp"
#include "coral/io/json.hpp"
#include "coral/io/output_set.hpp"
#include "coral/report/figure.hpp"
#include "coral/report/plot.hpp"
#include "coral/report/study_data.hpp"

namespace coral::app {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// One printed cell: text and the number it stands for (NaN: a label); flagged = below 1.
struct Cell {
  std::string text;
  double value = kNaN;
  bool flag = false;
};
struct Table {
  std::string name, title, note;
  std::vector<std::string> header;
  std::vector<std::vector<Cell>> rows;
};
struct Storm {
  std::string variant, sea_state;
  double years = kNaN;  ///< return period read from the sea-state name ("100yr" -> 100)
  io::Json j;
  const io::Json* ref = nullptr;  ///< sea_states.<name> of the reference file
};

Cell num(double v, int digits = 4) {
  if (!std::isfinite(v)) return {"—", kNaN, false};
  const double r = report::round_significant(v, digits);
  return {report::format_significant(r, digits), r, false};
}
Cell sf(double v) {  // safety factor: 3 significant digits, +inf = no demand
  if (std::isinf(v) && v > 0) return {"∞", kNaN, false};
  Cell c = num(v, 3);
  c.flag = std::isfinite(c.value) && c.value < 1.0;
  return c;
}
Cell txt(const std::string& s) { return {s, kNaN, false}; }

/// Follows "a.b[2].c"; nullptr when a step is missing.
const io::Json* at(const io::Json* j, const std::string& path) {
  size_t i = 0;
  while (j && i < path.size()) {
    if (path[i] == '.') { ++i; continue; }
    if (path[i] == '[') {
      const size_t close = path.find(']', i);
      const size_t k = std::stoul(path.substr(i + 1, close - i - 1));
      j = j->is_array() && k < j->size() ? &j->at(k) : nullptr;
      i = close + 1;
      continue;
    }
    size_t e = i;
    while (e < path.size() && path[e] != '.' && path[e] != '[') ++e;
    const std::string key = path.substr(i, e - i);
    j = j->is_object() && j->contains(key) ? &j->at(key) : nullptr;
    i = e;
  }
  return j;
}
double value(const io::Json* j, const std::string& path) {
  const io::Json* v = at(j, path);
  return v && v->is_number() ? v->number() : kNaN;
}
double value_or_inf(const io::Json* j, const std::string& path) {  // null SF = infinite (no demand)
  const io::Json* v = at(j, path);
  if (v && v->is_number()) return v->number();
  return v && v->is_null() ? std::numeric_limits<double>::infinity() : kNaN;
}
/// Element of the array at `path` whose `key` equals `name`.
const io::Json* element(const io::Json& j, const std::string& path, const std::string& key, const std::string& name) {
  const io::Json* a = at(&j, path);
  if (!a || !a->is_array()) return nullptr;
  for (const auto& e : a->array_items())
    if (e.is_object() && e.contains(key) && e.at(key).is_string() && e.at(key).string() == name) return &e;
  return nullptr;
}

double years_of(const std::string& sea_state) {
  size_t k = 0;
  while (k < sea_state.size() && std::isdigit(static_cast<unsigned char>(sea_state[k]))) ++k;
  return k > 0 ? std::stod(sea_state.substr(0, k)) : kNaN;
}

std::string body_label(const std::string& b) {
  return b == "substructure" ? "derrick + substructure" : b == "derrick" ? "upper derrick" : b;
}

// ---------------------------------------------------------------- tables

Table acceleration_table(const Storm& s) {
  Table t;
  t.name = "derrick_acc_" + s.sea_state;
  t.title = "Accelerations by method, " + s.sea_state + " (Yang tables 6.10-6.12)";
  t.note = "Maxima after the ramp; horizontal = max |(a_x, a_y)| and vertical = max |a_z| in the deck frame, the "
           "heeled weight g sin θ included. API-4F: a_x = r θ (2π/T_θ)² + g sin θ, a_z = z (2π/T_z)² + r_h θ "
           "(2π/T_θ)², θ and z the wave-band maxima; '+ surge' adds x (2π/T_x)² (wave-band offset). Yang's API-4F row "
           "is printed beside the '+ surge' rows (it equals his wave-band row, C6-20).";
  t.header = {"Method", "Pitch period [s]", "Heave period [s]", "Horizontal sub-CG [m/s²]", "Yang sub-CG [m/s²]",
              "Horizontal up-CG [m/s²]", "Yang up-CG [m/s²]", "Vertical up-CG [m/s²]", "Yang vertical [m/s²]"};
  const io::Json* sub = element(s.j, "accelerations", "point", "sub_cg");
  const io::Json* up = element(s.j, "accelerations", "point", "up_cg");
  const io::Json* m = at(&s.j, "hull_motion");
  const io::Json* r = s.ref ? at(s.ref, "acc") : nullptr;
  auto row = [&](const std::string& label, Cell tp, Cell tz, const std::string& key, const std::string& ref_h,
                 const std::string& vkey, const std::string& ref_v) {
    t.rows.push_back({txt(label), tp, tz, num(value(sub, key), 4), num(value(r, ref_h + "_sub"), 4),
                      num(value(up, key), 4), num(value(r, ref_h + "_up"), 4), num(value(up, vkey), 4),
                      num(value(r, ref_v), 4)});
  };
  row("Coupled simulation (record maximum)", txt("record"), txt("record"), "coupled_horizontal_m_s2", "coupled_h",
      "coupled_vertical_m_s2", "coupled_v");
  row("API revised: low + wave + high band maxima", txt("bands"), txt("bands"), "revised_horizontal_m_s2",
      "revised_h", "revised_vertical_m_s2", "revised_v");
  const char* band_names[3] = {"low band (T > 25 s)", "wave band (5-25 s)", "high band (T < 5 s)"};
  for (int b = 0; b < 3; ++b) {
    const std::string k = "[" + std::to_string(b) + "]";
    t.rows.push_back({txt("API revised part: " + std::string(band_names[b]) + " maximum"),
                      num(value(m, "tilt_deg_band_peak_period_s" + k), 4), num(value(m, "heave_m_band_peak_period_s" + k), 4),
                      num(value(sub, "band_horizontal_m_s2" + k), 4), num(value(r, "band_h_sub" + k), 4),
                      num(value(up, "band_horizontal_m_s2" + k), 4), num(value(r, "band_h_up" + k), 4),
                      num(value(up, "band_vertical_m_s2" + k), 4), num(value(r, "band_v" + k), 4)});
  }
  for (const char* v : {"wave", "natural"}) {
    const std::string key = std::string("api4f_") + v + "_period";
    const std::string per = std::string(v) == "wave" ? "wave-band peak periods" : "natural periods";
    const Cell tp = num(value(sub, key + ".period_theta_s"), 4), tz = num(value(sub, key + ".period_z_s"), 4);
    t.rows.push_back({txt("API-4F, " + per + " (pitch and heave only)"), tp, tz,
                      num(value(sub, key + ".horizontal_m_s2"), 4), txt("—"), num(value(up, key + ".horizontal_m_s2"), 4),
                      txt("—"), num(value(up, key + ".vertical_m_s2"), 4), num(value(r, "api4f_v"), 4)});
    const std::string surge = report::format_significant(value(sub, key + ".period_x_s"), 4);
    t.rows.push_back({txt("API-4F + surge, " + per + " (surge at " + surge + " s)"), tp, tz,
                      num(value(sub, key + ".horizontal_with_surge_m_s2"), 4), num(value(r, "api4f_h_sub"), 4),
                      num(value(up, key + ".horizontal_with_surge_m_s2"), 4), num(value(r, "api4f_h_up"), 4),
                      num(value(up, key + ".vertical_m_s2"), 4), num(value(r, "api4f_v"), 4)});
  }
  return t;
}

Table band_table(const std::vector<Storm>& storms) {
  Table t;
  t.name = "derrick_bands";
  t.title = "Hull pitch and heave per frequency band: RMS about the mean and periodogram peak period (tables 6.10-6.12)";
  t.note = "The high band (T < 5 s) holds the TLP heave/pitch resonance; Yang's high-band peaks are at 3.7-4.2 s.";
  t.header = {"Storm", "Band", "Pitch RMS [deg]", "Yang pitch RMS [deg]", "Pitch peak period [s]", "Yang pitch peak [s]",
              "Heave RMS [m]", "Yang heave RMS [m]", "Heave peak period [s]", "Yang heave peak [s]"};
  const char* names[3] = {"low", "wave", "high"};
  for (const auto& s : storms) {
    const io::Json* m = at(&s.j, "hull_motion");
    const io::Json* r = s.ref ? at(s.ref, "acc") : nullptr;
    for (int b = 0; b < 3; ++b) {
      const std::string k = "[" + std::to_string(b) + "]";
      t.rows.push_back({txt(s.sea_state), txt(names[b]), num(value(m, "pitch_deg_band_rms" + k), 3),
                        num(value(r, "pitch_rms_deg" + k), 3), num(value(m, "pitch_deg_band_peak_period_s" + k), 4),
                        num(value(r, "pitch_peak_s" + k), 4), num(value(m, "heave_m_band_rms" + k), 3),
                        num(value(r, "heave_rms_m" + k), 3), num(value(m, "heave_m_band_peak_period_s" + k), 4),
                        num(value(r, "heave_peak_s" + k), 4)});
    }
  }
  return t;
}

const std::vector<std::pair<std::string, std::string>>& quantities() {
  static const std::vector<std::pair<std::string, std::string>> q{
      {"fx", "Fx [kN]"}, {"fy", "Fy [kN]"}, {"fz", "Fz [kN]"}, {"mx", "Mx [kN·m]"}, {"my", "My [kN·m]"},
      {"f_horizontal", "|(Fx, Fy)| [kN]"}, {"m_overturning", "|(Mx, My)| [kN·m]"}};
  return q;
}

Table breakdown_table(const std::vector<Storm>& storms, const std::string& body) {
  Table t;
  t.name = "derrick_breakdown_" + body;
  t.title = "Load breakdown, " + body_label(body) + ": maxima of inertia, gravity, wind and the phased total "
            "vs the sum of the maxima (figs. 6.13-6.17)";
  t.note = "Deck frame, moments about the footing level; the substructure row group carries the derrick.";
  t.header = {"Storm", "Quantity", "Inertia", "Gravity", "Wind", "Total", "Sum of maxima", "Total / sum [-]"};
  for (const auto& s : storms) {
    const io::Json* b = element(s.j, "bodies", "body", body);
    for (const auto& [q, label] : quantities()) {
      const std::string p = "maxima_N_Nm." + q + ".";
      t.rows.push_back({txt(s.sea_state), txt(label), num(value(b, p + "inertia") / 1e3), num(value(b, p + "gravity") / 1e3),
                        num(value(b, p + "wind") / 1e3), num(value(b, p + "total") / 1e3),
                        num(value(b, p + "sum_of_maxima") / 1e3), num(value(b, p + "total_over_sum"), 3)});
    }
  }
  return t;
}

Table sf_table(const Storm& s, const std::string& body) {
  Table t;
  t.name = "derrick_sf_" + body + "_" + s.sea_state;
  t.title = "Footing safety factors, " + body_label(body) + ", " + s.sea_state +
            " (Yang tables 6.13-6.18; values below 1 flagged)";
  t.note = "Slip force along the rail, shear across it, uplift = largest tensile footing reaction (all footings, "
           "whole record after the ramp). Slip capacity μ (n T0 + weight share), shear n_v R_v, tensile R_t − T0 "
           "per bolt vs uplift / n (C6-17 for the substructure weight share).";
  const io::Json* b = element(s.j, "bodies", "body", body);
  const io::Json* checks = b ? at(b, "bolt_checks") : nullptr;
  std::vector<double> t0s, mus;
  if (checks && checks->is_array())
    for (const auto& c : checks->array_items()) {
      const double t0 = value(&c, "pretension_N"), mu = value(&c, "friction");
      if (std::find(t0s.begin(), t0s.end(), t0) == t0s.end()) t0s.push_back(t0);
      if (std::find(mus.begin(), mus.end(), mu) == mus.end()) mus.push_back(mu);
    }
  t.header = {"Pretension T0 [kN]", "Source", "Slip force [kN]", "Shear force [kN]", "Uplift [kN]", "Shear SF [-]"};
  for (double mu : mus) t.header.push_back("Slip SF μ=" + report::format_significant(mu, 3) + " [-]");
  t.header.insert(t.header.end(), {"T per bolt [kN]", "Tensile SF [-]", "Below 1"});
  const io::Json* fr = s.ref ? at(s.ref, "footings." + body) : nullptr;
  for (size_t i = 0; i < t0s.size(); ++i) {
    const io::Json* first = nullptr;
    std::vector<Cell> row{num(t0s[i] / 1e3, 5), txt("CORAL")};
    std::vector<Cell> slips;
    for (double mu : mus)
      for (const auto& c : checks->array_items())
        if (value(&c, "pretension_N") == t0s[i] && value(&c, "friction") == mu) {
          if (!first) first = &c;
          slips.push_back(sf(value_or_inf(&c, "slip_sf")));
        }
    row.push_back(num(value(b, "footing_demand.slip_N") / 1e3));
    row.push_back(num(value(b, "footing_demand.shear_N") / 1e3));
    row.push_back(num(value(b, "footing_demand.uplift_N") / 1e3));
    row.push_back(sf(value_or_inf(first, "shear_sf")));
    row.insert(row.end(), slips.begin(), slips.end());
    row.push_back(num(value(first, "tension_per_bolt_N") / 1e3));
    row.push_back(sf(value_or_inf(first, "tensile_sf")));
    auto flags = [&](const std::vector<Cell>& r) {
      std::string f;
      for (size_t k = 0; k < r.size(); ++k)
        if (r[k].flag) f += (f.empty() ? "" : ", ") + t.header[k].substr(0, t.header[k].find(" ["));
      return f.empty() ? std::string("none") : f;
    };
    row.push_back(txt(flags(row)));
    t.rows.push_back(row);
    if (!fr) continue;
    const std::string k = "[" + std::to_string(i) + "]";
    std::vector<Cell> y{num(t0s[i] / 1e3, 5), txt("Yang 2009"), num(value(fr, "slip")), num(value(fr, "shear")),
                        num(value(fr, "uplift")), sf(value(fr, "shear_sf"))};
    for (size_t m = 0; m < mus.size(); ++m) y.push_back(sf(value(fr, "slip_sf" + k + "[" + std::to_string(m) + "]")));
    y.push_back(num(value(fr, "t_per_bolt")));
    y.push_back(sf(value_or_inf(fr, "tensile_sf" + k)));
    y.push_back(txt(flags(y)));
    t.rows.push_back(y);
  }
  return t;
}

// ---------------------------------------------------------------- figures

report::Range year_range(const std::vector<Storm>& st) {
  double lo = 1e300, hi = 0.0;
  for (const auto& s : st) lo = std::min(lo, s.years), hi = std::max(hi, s.years);
  return {lo / 2.0, hi * 2.0};
}

report::Figure years_figure(const std::string& title, const std::string& ylabel, const std::vector<Storm>& st) {
  report::Figure f;
  f.title = title;
  f.xlabel = "Return period [years]";
  f.ylabel = ylabel;
  f.log_x = true;
  f.x_range = year_range(st);
  f.legend = report::LegendPosition::kOutsideRight;
  return f;
}

report::Series series(const std::string& label, const std::vector<Storm>& st, report::SeriesStyle style,
                      const std::function<double(const Storm&)>& y) {
  report::Series s;
  s.label = label;
  s.style = style;
  for (const auto& x : st) {
    s.x.push_back(x.years);
    s.y.push_back(y(x));
  }
  return s;
}

/// One colour per storm (CORAL lines and Yang points of a storm share it).
std::string storm_colour(size_t k) {
  static const char* c[] = {"#1f77b4", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#ff7f0e"};
  return c[k % 6];
}

bool any_finite(const report::Series& s) {
  return std::any_of(s.y.begin(), s.y.end(), [](double v) { return std::isfinite(v); });
}

report::Panel breakdown_panel(const std::vector<Storm>& st, const std::string& q, const std::string& label) {
  report::Panel p;
  p.title = "Maximum " + label.substr(0, label.find(' ')) + " on the derrick and its breakdown (Yang fig. 6.1" +
            (q == "fx" ? "3" : q == "fy" ? "4" : q == "fz" ? "5" : q == "mx" ? "6" : "7") + ")";
  p.rows = 1;
  p.cols = 2;
  for (const std::string body : {"substructure", "derrick"}) {
    report::Figure f = years_figure("(" + std::string(body == "substructure" ? "a" : "b") + ") " + body_label(body),
                                    label, st);
    f.legend = report::LegendPosition::kTopLeft;
    for (const auto& kn : std::vector<std::pair<std::string, std::string>>{
             {"inertia", "Inertia"}, {"gravity", "Gravity"}, {"wind", "Wind"}, {"total", "Total (phased)"},
             {"sum_of_maxima", "Sum of maxima"}}) {
      const std::string path = "maxima_N_Nm." + q + "." + kn.first;
      f.series.push_back(series(kn.second, st, report::SeriesStyle::kLinesPoints, [&](const Storm& s) {
        return value(element(s.j, "bodies", "body", body), path) / 1e3;
      }));
    }
    p.figures.push_back(std::move(f));
  }
  return p;
}

report::Panel acceleration_panel(const std::vector<Storm>& st) {
  report::Panel p;
  p.title = "Accelerations at the upper-derrick CoG by method vs Yang (2009) tables 6.10-6.12";
  p.rows = 1;
  p.cols = 2;
  const auto up = [](const Storm& s) { return element(s.j, "accelerations", "point", "up_cg"); };
  const auto ref = [](const Storm& s) { return s.ref ? at(s.ref, "acc") : nullptr; };
  const auto L = report::SeriesStyle::kLinesPoints, P = report::SeriesStyle::kPoints;
  auto coloured = [](report::Series s, const char* c) {
    s.colour = c;
    return s;
  };
  const char *blue = "#1f77b4", *orange = "#ff7f0e", *green = "#2ca02c", *red = "#d62728";
  report::Figure h = years_figure("(a) horizontal", "Horizontal acceleration [m/s²]", st);
  h.series.push_back(coloured(series("CORAL coupled", st, L, [&](const Storm& s) { return value(up(s), "coupled_horizontal_m_s2"); }), blue));
  h.series.push_back(coloured(series("CORAL API revised", st, L, [&](const Storm& s) { return value(up(s), "revised_horizontal_m_s2"); }), orange));
  h.series.push_back(coloured(series("CORAL API-4F + surge (wave T)", st, L,
                            [&](const Storm& s) { return value(up(s), "api4f_wave_period.horizontal_with_surge_m_s2"); }), green));
  h.series.push_back(coloured(series("CORAL API-4F (natural T)", st, L,
                            [&](const Storm& s) { return value(up(s), "api4f_natural_period.horizontal_m_s2"); }), red));
  h.series.push_back(coloured(series("CORAL API-4F pitch + heave (wave T)", st, L,
                            [&](const Storm& s) { return value(up(s), "api4f_wave_period.horizontal_m_s2"); }), "#9467bd"));
  h.series.push_back(coloured(series("Yang coupled", st, P, [&](const Storm& s) { return value(ref(s), "coupled_h_up"); }), blue));
  h.series.push_back(coloured(series("Yang API revised", st, P, [&](const Storm& s) { return value(ref(s), "revised_h_up"); }), orange));
  h.series.push_back(coloured(series("Yang API-4F", st, P, [&](const Storm& s) { return value(ref(s), "api4f_h_up"); }), green));
  report::Figure v = years_figure("(b) vertical", "Vertical acceleration [m/s²]", st);
  v.series.push_back(coloured(series("CORAL coupled", st, L, [&](const Storm& s) { return value(up(s), "coupled_vertical_m_s2"); }), blue));
  v.series.push_back(coloured(series("CORAL API revised", st, L, [&](const Storm& s) { return value(up(s), "revised_vertical_m_s2"); }), orange));
  v.series.push_back(coloured(series("CORAL API-4F (wave T)", st, L,
                            [&](const Storm& s) { return value(up(s), "api4f_wave_period.vertical_m_s2"); }), green));
  v.series.push_back(coloured(series("Yang coupled", st, P, [&](const Storm& s) { return value(ref(s), "coupled_v"); }), blue));
  v.series.push_back(coloured(series("Yang API revised", st, P, [&](const Storm& s) { return value(ref(s), "revised_v"); }), orange));
  v.series.push_back(coloured(series("Yang API-4F", st, P, [&](const Storm& s) { return value(ref(s), "api4f_v"); }), green));
  h.legend = v.legend = report::LegendPosition::kTopLeft;
  p.figures = {h, v};
  return p;
}

report::Panel sf_panel(const std::vector<Storm>& st, const std::string& body) {
  report::Panel p;
  p.title = "Footing safety factors, " + body_label(body) + " (lowest friction factor), CORAL lines, Yang points";
  p.rows = 1;
  p.cols = 2;
  report::Figure slip, ten;
  for (auto* f : {&slip, &ten}) {
    f->xlabel = "Bolt pretension T0 [kN]";
    f->legend = report::LegendPosition::kOutsideRight;
    report::Marker m;
    m.orientation = report::Marker::Orientation::kHorizontal;
    m.value = 1.0;
    m.label = "SF = 1";
    f->markers.push_back(m);
  }
  slip.title = "(a) slip";
  slip.ylabel = "Slip SF [-]";
  ten.title = "(b) tensile";
  ten.ylabel = "Tensile SF [-]";
  for (const auto& s : st) {
    const io::Json* b = element(s.j, "bodies", "body", body);
    const io::Json* checks = b ? at(b, "bolt_checks") : nullptr;
    if (!checks || !checks->is_array() || checks->size() == 0) continue;
    const double mu0 = value(&checks->at(0), "friction");
    report::Series a, c;
    a.label = c.label = "CORAL " + s.sea_state;
    a.style = c.style = report::SeriesStyle::kLinesPoints;
    for (const auto& e : checks->array_items())
      if (value(&e, "friction") == mu0) {
        a.x.push_back(value(&e, "pretension_N") / 1e3);
        a.y.push_back(value(&e, "slip_sf"));
        c.x.push_back(a.x.back());
        c.y.push_back(value(&e, "tensile_sf"));  // null (no uplift) -> NaN: not drawn
      }
    const io::Json* fr = s.ref ? at(s.ref, "footings." + body) : nullptr;
    const std::string colour = storm_colour(static_cast<size_t>(&s - st.data()));
    a.colour = c.colour = colour;
    if (any_finite(a)) slip.series.push_back(a);
    if (any_finite(c)) ten.series.push_back(c);
    if (!fr) continue;
    report::Series ya, yc;
    ya.label = yc.label = "Yang " + s.sea_state;
    ya.style = yc.style = report::SeriesStyle::kPoints;
    for (size_t i = 0; i < a.x.size(); ++i) {
      ya.x.push_back(a.x[i]);
      yc.x.push_back(a.x[i]);
      ya.y.push_back(value(fr, "slip_sf[" + std::to_string(i) + "][0]"));
      yc.y.push_back(value(fr, "tensile_sf[" + std::to_string(i) + "]"));
    }
    ya.colour = yc.colour = colour;
    if (any_finite(ya)) slip.series.push_back(ya);
    if (any_finite(yc)) ten.series.push_back(yc);
  }
  p.figures = {slip, ten};
  return p;
}

// ---------------------------------------------------------------- output

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string insert_before(const std::string& doc, const std::string& marker, const std::string& part) {
  const size_t k = doc.find(marker);
  return k == std::string::npos ? doc + part : doc.substr(0, k) + part + doc.substr(k);
}

}  // namespace

DerrickSection add_derrick_section(const report::Study& study, const std::vector<report::VariantRecord>& records,
                                   const fs::path& dir, bool plots) {
  DerrickSection out;
  io::Json reference;
  const fs::path ref_file = fs::absolute(study.file).parent_path() / "derrick_reference.json";
  if (fs::exists(ref_file)) {
    try {
      reference = io::read_json_file(ref_file.string());
    } catch (const std::exception& e) {
      out.problems.push_back("derrick section: " + ref_file.string() + ": " + e.what());
    }
  }
  std::vector<Storm> storms;
  for (const auto& r : records) {
    const fs::path f = r.folder / "out" / "derrick.json";
    if (r.status != report::VariantRecord::Status::kDone || !fs::exists(f)) continue;
    Storm s;
    s.variant = r.variant->name;
    try {
      s.j = io::read_json_file(f.string());
    } catch (const std::exception& e) {
      out.problems.push_back("derrick section: " + f.string() + ": " + e.what());
      continue;
    }
    s.sea_state = s.j.contains("sea_state") && s.j.at("sea_state").is_string() ? s.j.at("sea_state").string() : s.variant;
    s.years = years_of(s.sea_state);
    if (!std::isfinite(s.years)) s.years = static_cast<double>(storms.size() + 1);
    s.ref = at(&reference, "sea_states." + s.sea_state);
    storms.push_back(std::move(s));
  }
  if (storms.empty()) return out;
  out.present = true;

  std::vector<Table> tables;
  for (const auto& s : storms) tables.push_back(acceleration_table(s));
  tables.push_back(band_table(storms));
  for (const std::string body : {"derrick", "substructure"}) tables.push_back(breakdown_table(storms, body));
  for (const std::string body : {"derrick", "substructure"})
    for (const auto& s : storms) tables.push_back(sf_table(s, body));

  io::OutputSet set(dir);
  std::ostringstream html, md;
  html << "<h2 id=\"derrick\">Derrick tie-down (Yang 2009, chapter 6)</h2>\n<p>Added by coral-report's derrick "
          "section from the storms' <code>derrick.json</code> ("
       << storms.size() << " storms)" << (reference.is_object() ? "; dissertation values from <code>derrick_reference.json</code>" : "")
       << ". Cells below 1 are flagged.</p>\n";
  md << "## Derrick tie-down (Yang 2009, chapter 6)\n\n" << storms.size() << " storms; cells below 1 in **bold**.\n\n";
  io::Json jt = io::Json::array();
  for (const auto& t : tables) {
    io::CsvWriter w(set.open("tables/" + t.name + ".csv"), t.header);
    html << "<h3 id=\"table-" << report::html_escape(t.name) << "\">" << report::html_escape(t.title)
         << "</h3>\n<table class=\"study-table\" data-table=\"" << report::html_escape(t.name) << "\">\n<tr>";
    md << "### " << t.title << "\n\n|";
    for (const auto& h : t.header) html << "<th>" << report::html_escape(h) << "</th>", md << ' ' << h << " |";
    html << "</tr>\n";
    md << "\n|";
    for (size_t i = 0; i < t.header.size(); ++i) md << (i < 2 ? "---|" : "---:|");
    md << "\n";
    io::Json rows = io::Json::array();
    for (const auto& r : t.rows) {
      std::vector<io::CsvWriter::Cell> cells;
      io::Json jr = io::Json::array();
      html << "<tr>";
      md << '|';
      for (const auto& c : r) {
        cells.emplace_back(c.text);
        jr.push_back(std::isfinite(c.value) ? io::Json(c.value) : io::Json(c.text));
        html << "<td" << (std::isfinite(c.value) ? " class=\"num\"" : "")
             << (c.flag ? " data-below-one=\"1\" style=\"color:#b00000;font-weight:bold\"" : "") << ">"
             << report::html_escape(c.text) << "</td>";
        md << ' ' << (c.flag ? "**" + c.text + "**" : c.text) << " |";
      }
      html << "</tr>\n";
      md << "\n";
      w.row(cells);
      rows.push_back(jr);
    }
    html << "</table>\n<p class=\"note\">" << report::html_escape(t.note) << " <a href=\"tables/" << t.name
         << ".csv\">tables/" << t.name << ".csv</a></p>\n";
    md << "\n" << t.note << " (`tables/" << t.name << ".csv`)\n\n";
    io::Json o = io::Json::object();
    o["name"] = t.name;
    o["title"] = t.title;
    o["csv"] = "tables/" + t.name + ".csv";
    io::Json hd = io::Json::array();
    for (const auto& h : t.header) hd.push_back(h);
    o["header"] = hd;
    o["rows"] = rows;
    jt.push_back(o);
  }
  out.tables = tables.size();

  io::Json jf = io::Json::array();
  io::Json summary = io::read_json_file((dir / "summary.json").string());
  if (plots) {
    std::vector<std::pair<std::string, report::Panel>> panels;
    for (const auto& [q, label] : quantities())
      if (q.size() == 2) panels.emplace_back("derrick_breakdown_" + q, breakdown_panel(storms, q, label));
    panels.emplace_back("derrick_acc", acceleration_panel(storms));
    for (const std::string body : {"derrick", "substructure"}) panels.emplace_back("derrick_sf_" + body, sf_panel(storms, body));
    for (auto& [name, panel] : panels) {
      const std::string png = "figures/" + name + ".png", svg = "figures/" + name + ".svg";
      try {
        const fs::path tmp_png = set.reserve(png);
        report::write_panel(panel, tmp_png, set.reserve(svg), report::ImageSize{1300, 480});
        html << "<figure id=\"figure-" << name << "\">\n<img alt=\"" << report::html_escape(panel.title)
             << "\" data-figure=\"" << name << "\" src=\"data:image/png;base64,"
             << report::base64_encode(read_text(tmp_png)) << "\">\n<figcaption>" << report::html_escape(panel.title)
             << " — <a href=\"" << png << "\">" << png << "</a>, <a href=\"" << svg << "\">" << svg
             << "</a></figcaption>\n</figure>\n";
        md << "![" << panel.title << "](" << png << ")\n\n(SVG: `" << svg << "`)\n\n";
        io::Json fo = io::Json::object();
        fo["name"] = name;
        fo["title"] = panel.title;
        fo["png"] = png;
        fo["svg"] = svg;
        io::Json dv = io::Json::array();
        for (const auto& s : storms) dv.push_back(s.variant);
        fo["variants"] = dv;
        summary["figures"].push_back(fo);
        jf.push_back(name);
        ++out.figures;
      } catch (const ConfigError&) {
        throw;
      } catch (const Error& e) {
        out.problems.push_back("derrick section: figure " + name + " not drawn: " + e.what());
      }
    }
  }
  io::Json sec = io::Json::object();
  sec["storms"] = io::Json::array();
  for (const auto& s : storms) sec["storms"].push_back(s.variant);
  sec["reference"] = reference.is_object() ? io::Json(ref_file.string()) : io::Json();
  sec["tables"] = jt;
  sec["figures"] = jf;
  io::Json pr = io::Json::array();
  for (const auto& p : out.problems) pr.push_back(p);
  sec["problems"] = pr;
  if (!summary.contains("sections")) summary["sections"] = io::Json::object();
  summary["sections"]["derrick"] = sec;
  set.open("summary.json") << summary.dump(2) << "\n";
  set.open("report.html") << insert_before(read_text(dir / "report.html"), "<h2>Variants</h2>", html.str());
  set.open("report.md") << insert_before(read_text(dir / "report.md"), "## Variants", md.str());
  set.commit();
  return out;
}

}  // namespace coral::app
