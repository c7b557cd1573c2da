/// Parsing of the `environment` section (water properties, sea states: waves, wind, current).
#include <algorithm>
#include <fstream>

#include "coral/core/text.hpp"
#include "coral/io/case_model.hpp"
#include "coral/io/case_sections.hpp"
#include "coral/io/yaml_node.hpp"

namespace coral::io {

double CurrentSpec::speed_at(double d) const {
  if (depth.empty()) return 0.0;
  if (d <= depth.front()) return speed.front();
  if (d >= depth.back()) return speed.back();
  for (size_t i = 1; i < depth.size(); ++i) {
    if (d <= depth[i]) {
      double w = (d - depth[i - 1]) / (depth[i] - depth[i - 1]);
      return (1 - w) * speed[i - 1] + w * speed[i];
    }
  }
  return speed.back();
}

namespace {

const std::vector<std::string> kWaveSpectra{"jonswap", "pierson-moskowitz", "table", "regular", "none"};
const std::vector<std::string> kWindSpectra{"api", "npd", "constant", "none"};
const std::vector<std::string> kSpreading{"cos2s", "mitsuyasu"};
const std::vector<std::string> kWindDiscretisation{"equal-area", "uniform-period"};

std::string one_of(const CaseNode& n, const std::vector<std::string>& allowed) {
  std::string v = n.str();
  if (std::find(allowed.begin(), allowed.end(), v) != allowed.end()) return v;
  std::string msg = "'" + v + "' is not one of:";
  for (const auto& a : allowed) msg += " " + a;
  std::string hint = closest_match(v, allowed);
  if (!hint.empty()) msg += " (did you mean '" + hint + "'?)";
  n.fail(msg);
}

void read_table_file(const CaseNode& n, WaveSpec& w) {
  auto path = n.file_path();
  std::ifstream in(path);
  if (!in) n.fail("cannot open spectrum table " + path.string());
  std::string line;
  int ln = 0;
  while (std::getline(in, line)) {
    ++ln;
    auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    for (char& c : line)
      if (c == ',' || c == ';' || c == '\t') c = ' ';
    auto tok = split_whitespace(line);
    if (tok.empty()) continue;
    auto a = parse_number(tok[0]);
    if (!a && w.table_omega.empty()) continue;  // header line
    auto b = tok.size() == 2 ? parse_number(tok[1]) : std::nullopt;
    if (!a || !b) throw InputError({path.filename().string(), ln, ""}, "expected two numbers: omega [rad/s], S [m^2 s/rad]");
    w.table_omega.push_back(*a);
    w.table_s.push_back(*b);
  }
}

WaveSpec parse_waves(const CaseNode& n) {
  WaveSpec w;
  w.where = n.where();
  if (!n.defined()) return w;
  n.allow_keys({"spectrum", "hs", "tp", "gamma", "heading_deg", "spreading", "table", "height", "period"});
  w.spectrum = one_of(n.required("spectrum"), kWaveSpectra);
  w.heading_deg = n["heading_deg"].defined() ? n["heading_deg"].degrees() : 0.0;
  if (w.spectrum == "jonswap" || w.spectrum == "pierson-moskowitz") {
    w.hs = n.required("hs").positive(n.required("hs").quantity(dim::length), "m");
    w.tp = n.required("tp").positive(n.required("tp").quantity(dim::time), "s");
    if (w.spectrum == "jonswap" && n["gamma"].defined()) w.gamma = n["gamma"].in_range(n["gamma"].number(), 1.0, 20.0);
    if (w.spectrum == "pierson-moskowitz" && n["gamma"].defined()) n["gamma"].fail("not used by pierson-moskowitz (gamma = 1)");
  } else if (w.spectrum == "regular") {
    w.height = n.required("height").positive(n.required("height").quantity(dim::length), "m");
    w.period = n.required("period").positive(n.required("period").quantity(dim::time), "s");
  } else if (w.spectrum == "table") {
    CaseNode t = n.required("table");
    if (t.is_scalar()) read_table_file(t, w);
    else
      for (auto& row : t.items()) {
        auto v = row.quantities(dim::none, 2);
        w.table_omega.push_back(v[0]);
        w.table_s.push_back(v[1]);
      }
    if (w.table_omega.size() < 2) t.fail("a spectrum table needs at least two rows");
    for (size_t i = 0; i < w.table_omega.size(); ++i) {
      if (w.table_s[i] < 0) t.fail("spectral density must be >= 0 (row " + std::to_string(i + 1) + ")");
      if (i && !(w.table_omega[i] > w.table_omega[i - 1])) t.fail("omega must increase (row " + std::to_string(i + 1) + ")");
    }
  }
  CaseNode s = n["spreading"];
  if (s.defined()) {
    s.allow_keys({"type", "s", "s_max", "wind_speed", "directions"});
    w.spreading.where = s.where();
    w.spreading.type = one_of(s.required("type"), kSpreading);
    if (w.spreading.type == "cos2s") w.spreading.s = s.required("s").positive(s.required("s").number());
    else {
      if (s["s"].defined()) s["s"].fail("mitsuyasu takes s_max (or wind_speed), not s");
      if (s["s_max"].defined()) w.spreading.s = s["s_max"].positive(s["s_max"].number());
      else if (s["wind_speed"].defined())
        w.spreading.wind_speed = s["wind_speed"].positive(s["wind_speed"].quantity(dim::velocity), "m/s");
      else s.fail("mitsuyasu spreading needs s_max or wind_speed");
    }
    w.spreading.directions = static_cast<int>(s.integer_or("directions", 15));
    if (w.spreading.directions < 1 || w.spreading.directions > 361) s["directions"].fail("must be in [1, 361]");
  }
  return w;
}

WindSpec parse_wind(const CaseNode& n) {
  WindSpec w;
  w.where = n.where();
  if (!n.defined()) return w;
  n.allow_keys({"spectrum", "speed", "reference_height", "heading_deg", "turbulence_intensity", "api_peak_coefficient",
                "discretisation"});
  w.spectrum = one_of(n.required("spectrum"), kWindSpectra);
  if (w.spectrum != "none") w.speed = n.required("speed").non_negative(n.required("speed").quantity(dim::velocity), "m/s");
  w.reference_height = n["reference_height"].defined()
                           ? n["reference_height"].positive(n["reference_height"].quantity(dim::length), "m")
                           : 10.0;
  w.heading_deg = n["heading_deg"].defined() ? n["heading_deg"].degrees() : 0.0;
  if (n["turbulence_intensity"].defined())
    w.turbulence_intensity = n["turbulence_intensity"].in_range(n["turbulence_intensity"].number(), 0.0, 1.0);
  if (n["api_peak_coefficient"].defined())
    w.api_peak_coefficient = n["api_peak_coefficient"].in_range(n["api_peak_coefficient"].number(), 0.01, 0.1);
  if (n["discretisation"].defined()) w.discretisation = one_of(n["discretisation"], kWindDiscretisation);
  return w;
}

CurrentSpec parse_current(const CaseNode& n) {
  CurrentSpec c;
  if (!n.defined()) return c;
  n.allow_keys({"heading_deg", "profile"});
  c.heading_deg = n["heading_deg"].defined() ? n["heading_deg"].degrees() : 0.0;
  CaseNode p = n.required("profile");
  for (auto& row : p.items()) {
    CaseNode d = row.at(0);
    if (row.size() != 2) row.fail("expected [depth below MWL, speed]");
    c.depth.push_back(d.non_negative(d.quantity(dim::length), "m"));
    c.speed.push_back(row.at(1).non_negative(row.at(1).quantity(dim::velocity), "m/s"));
    if (c.depth.size() > 1 && !(c.depth.back() > c.depth[c.depth.size() - 2])) d.fail("depths must increase");
  }
  if (c.depth.empty()) p.fail("a current profile needs at least one [depth, speed] point");
  return c;
}

}  // namespace

EnvironmentSpec parse_environment(const CaseNode& n, std::vector<SeaStateSpec>& sea_states) {
  EnvironmentSpec e;
  n.allow_keys({"water_depth", "water_density", "gravity", "air_density", "sea_states"});
  e.water_depth = n.required("water_depth").positive(n.required("water_depth").quantity(dim::length), "m");
  e.water_density = n["water_density"].defined()
                        ? n["water_density"].positive(n["water_density"].quantity(dim::density), "kg/m^3")
                        : 1025.0;
  e.gravity = n["gravity"].defined() ? n["gravity"].positive(n["gravity"].quantity(dim::acceleration), "m/s^2")
                                     : 9.80665;
  e.air_density = n["air_density"].defined()
                      ? n["air_density"].positive(n["air_density"].quantity(dim::density), "kg/m^3")
                      : 1.225;
  for (auto& s : n["sea_states"].items()) {
    s.allow_keys({"name", "waves", "wind", "current"});
    SeaStateSpec ss;
    ss.where = s.where();
    ss.name = s.required("name").str();
    for (const auto& other : sea_states)
      if (other.name == ss.name) s["name"].fail("duplicate sea state name '" + ss.name + "'");
    ss.waves = parse_waves(s["waves"]);
    ss.wind = parse_wind(s["wind"]);
    ss.current = parse_current(s["current"]);
    if (!ss.current.depth.empty() && ss.current.depth.back() > e.water_depth * (1 + 1e-6))
      s["current"]["profile"].fail("profile goes below the water depth");
    sea_states.push_back(std::move(ss));
  }
  return e;
}

}  // namespace coral::io
