#include "coral/io/case_decay.hpp"

#include <algorithm>

#include "coral/core/text.hpp"
#include "coral/core/types.hpp"
#include "coral/core/units.hpp"
#include "coral/io/yaml_node.hpp"

namespace coral::io {

namespace {

void check_name(const CaseNode& n, const std::string& value, const std::vector<std::string>& names, const char* what) {
  if (std::find(names.begin(), names.end(), value) != names.end()) return;
  const std::string hint = closest_match(value, names);
  n.fail(std::string("no ") + what + " named '" + value + "'" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
}

DecayTestSpec parse_test(const CaseNode& n, const std::vector<std::string>& bodies) {
  DecayTestSpec t;
  t.where = n.where();
  if (!n.is_map()) n.fail("expected a map with body, dof and displacement, displacement_deg or force");
  n.allow_keys({"body", "dof", "displacement", "displacement_deg", "force", "duration", "dt", "name"});
  t.body = n.required("body").str();
  check_name(n["body"], t.body, bodies, "body");
  const CaseNode d = n.required("dof");
  t.dof = parse_dof_name(d.str());
  if (t.dof < 0) d.fail("'" + d.str() + "' is not a DOF (surge, sway, heave, roll, pitch, yaw or 1..6)");
  const bool rot = is_rotation(t.dof);
  const int given = n["displacement"].defined() + n["displacement_deg"].defined() + n["force"].defined();
  if (given > 1) n.fail("give one of displacement, displacement_deg or force");
  if (n["displacement"].defined()) {
    if (rot) n["displacement"].fail(std::string(dof_name(t.dof)) + " is a rotation: give displacement_deg");
    const double v = n["displacement"].quantity(dim::length);
    if (v == 0.0) n["displacement"].fail("must not be 0");
    t.displacement = v;
  }
  if (n["displacement_deg"].defined()) {
    if (!rot) n["displacement_deg"].fail(std::string(dof_name(t.dof)) + " is a translation: give displacement [m]");
    const double v = n["displacement_deg"].in_range(n["displacement_deg"].degrees(), -90.0, 90.0, "deg");
    if (v == 0.0) n["displacement_deg"].fail("must not be 0");
    t.displacement = v * kDegToRad;
  }
  if (n["force"].defined()) {
    const double v = n["force"].quantity(rot ? dim::moment : dim::force);
    if (v == 0.0) n["force"].fail("must not be 0");
    t.force = v;
  }
  if (n["duration"].defined()) t.duration = n["duration"].positive(n["duration"].quantity(dim::time), "s");
  if (n["dt"].defined()) t.dt = n["dt"].positive(n["dt"].quantity(dim::time), "s");
  if (t.duration > 0.0 && t.dt > 0.0 && t.dt * 8 > t.duration) n["dt"].fail("fewer than 8 steps in the duration");
  t.name = n.str_or("name", t.body + "_" + dof_name(t.dof));
  return t;
}

}  // namespace

int parse_dof_name(const std::string& s) {
  for (int i = 0; i < 6; ++i)
    if (s == dof_name(i) || s == std::to_string(i + 1)) return i;
  return -1;
}

DecayAnalysisSpec parse_decay_analysis(const CaseNode& n, const std::vector<std::string>& bodies,
                                       const std::vector<std::string>& sea_states) {
  DecayAnalysisSpec s;
  s.where = n.where();
  if (!n.defined()) return s;
  s.defined = true;
  n.allow_keys({"duration", "dt", "displacement", "rotation_deg", "sea_state", "static_equilibrium", "radiation", "drag",
                "skip_cycles", "min_amplitude_ratio", "drift_correction", "tests"});
  if (n["duration"].defined()) s.duration = n["duration"].non_negative(n["duration"].quantity(dim::time), "s");
  if (n["dt"].defined()) s.dt = n["dt"].non_negative(n["dt"].quantity(dim::time), "s");
  if (n["displacement"].defined()) s.displacement = n["displacement"].positive(n["displacement"].quantity(dim::length), "m");
  if (n["rotation_deg"].defined())
    s.rotation = n["rotation_deg"].in_range(n["rotation_deg"].degrees(), 1e-6, 90.0, "deg") * kDegToRad;
  if (n["sea_state"].defined()) {
    s.sea_state = n["sea_state"].str();
    check_name(n["sea_state"], s.sea_state, sea_states, "sea state");
  }
  s.static_equilibrium = n.boolean_or("static_equilibrium", true);
  s.radiation = n.str_or("radiation", "convolution");
  if (s.radiation != "convolution" && s.radiation != "state-space" && s.radiation != "none")
    n["radiation"].fail("'" + s.radiation + "' is not one of: convolution state-space none");
  s.drag = n.boolean_or("drag", true);
  s.skip_cycles = n.integer_or("skip_cycles", 0);
  if (s.skip_cycles < 0 || s.skip_cycles > 1000) n["skip_cycles"].fail("must be in [0, 1000]");
  if (n["min_amplitude_ratio"].defined())
    s.min_amplitude_ratio = n["min_amplitude_ratio"].in_range(n["min_amplitude_ratio"].number(), 0.0, 0.5);
  s.drift_correction = n.boolean_or("drift_correction", false);
  for (auto& t : n["tests"].items()) {
    s.tests.push_back(parse_test(t, bodies));
    for (size_t j = 0; j + 1 < s.tests.size(); ++j)
      if (s.tests[j].name == s.tests.back().name) t.fail("duplicate test name '" + s.tests.back().name + "'");
  }
  return s;
}

}  // namespace coral::io
