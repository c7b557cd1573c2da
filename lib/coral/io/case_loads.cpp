#include "coral/io/case_loads.hpp"

#include "coral/core/units.hpp"
#include "coral/io/yaml_node.hpp"

namespace coral::io {

ExternalForceSpec parse_external_force(const CaseNode& n) {
  ExternalForceSpec s;
  s.where = n.where();
  if (!n.is_map()) n.fail("expected a map with force, moment, point, start, ramp, release_time");
  n.allow_keys({"force", "moment", "point", "start", "ramp", "release_time"});
  if (n["force"].defined()) s.force = n["force"].vec3(dim::force);
  if (n["moment"].defined()) s.moment = n["moment"].vec3(dim::moment);
  if (n["point"].defined()) s.point = n["point"].vec3(dim::length);
  if (n["start"].defined()) s.start = n["start"].non_negative(n["start"].quantity(dim::time), "s");
  if (n["ramp"].defined()) s.ramp = n["ramp"].non_negative(n["ramp"].quantity(dim::time), "s");
  CaseNode r = n["release_time"];
  if (r.defined()) {  // null: never released
    const double t = r.quantity(dim::time);
    if (!(t > s.start + s.ramp))
      r.fail("must be later than start + ramp (" + std::to_string(s.start + s.ramp) + " s), got " + std::to_string(t) + " s");
    s.release = t;
  }
  return s;
}

}  // namespace coral::io
