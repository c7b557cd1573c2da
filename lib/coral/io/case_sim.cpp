/// Parsing of `analysis.simulation` (keys and defaults in case_sim.hpp).
#include "coral/io/case_sim.hpp"

#include <initializer_list>

#include "coral/core/units.hpp"
#include "coral/io/yaml_node.hpp"

namespace coral::io {

namespace {

std::string one_of(const CaseNode& n, std::string_view key, const std::string& def,
                   std::initializer_list<const char*> allowed) {
  if (!n[key].defined()) return def;
  const std::string v = n[key].str();
  std::string list;
  for (const char* a : allowed) {
    if (v == a) return v;
    list += std::string(" ") + a;
  }
  n[key].fail("'" + v + "' is not one of:" + list);
}

}  // namespace

SimulationSpec parse_simulation(const CaseNode& n) {
  SimulationSpec s;
  s.where = n.where();
  if (!n.defined()) return s;
  s.defined = true;
  n.allow_keys({"initial", "tolerance", "max_iterations", "output_interval", "checkpoint_interval", "radiation",
                "second_order", "sum_frequency", "drag", "member_buoyancy", "wheeler", "line_axial_damping",
                "wave_point", "max_displacement", "max_angular_velocity"});
  s.initial = one_of(n, "initial", s.initial, {"static", "rest"});
  if (n["tolerance"].defined()) s.tolerance = n["tolerance"].in_range(n["tolerance"].number(), 1e-15, 1e-2);
  s.max_iterations = static_cast<int>(n.integer_or("max_iterations", s.max_iterations));
  if (s.max_iterations < 1 || s.max_iterations > 200) n["max_iterations"].fail("must be in [1, 200]");
  if (n["output_interval"].defined())
    s.output_interval = n["output_interval"].non_negative(n["output_interval"].quantity(dim::time), "s");
  if (n["checkpoint_interval"].defined())
    s.checkpoint_interval = n["checkpoint_interval"].non_negative(n["checkpoint_interval"].quantity(dim::time), "s");
  s.radiation = one_of(n, "radiation", s.radiation, {"convolution", "state-space", "none"});
  s.second_order = one_of(n, "second_order", s.second_order, {"auto", "qtf", "newman", "none"});
  s.sum_frequency = n.boolean_or("sum_frequency", s.sum_frequency);
  s.drag = n.boolean_or("drag", s.drag);
  s.member_buoyancy = one_of(n, "member_buoyancy", s.member_buoyancy, {"linear", "exact"});
  s.wheeler = n.boolean_or("wheeler", s.wheeler);
  if (n["line_axial_damping"].defined())
    s.line_axial_damping = n["line_axial_damping"].in_range(n["line_axial_damping"].number(), 0.0, 10.0);
  if (n["wave_point"].defined()) {
    const std::vector<double> p = n["wave_point"].quantities(dim::length, 2);
    s.wave_x = p[0];
    s.wave_y = p[1];
  }
  if (n["max_displacement"].defined())
    s.max_displacement = n["max_displacement"].positive(n["max_displacement"].quantity(dim::length), "m");
  if (n["max_angular_velocity"].defined())
    s.max_angular_velocity = n["max_angular_velocity"].positive(n["max_angular_velocity"].number(), "rad/s");
  return s;
}

}  // namespace coral::io
