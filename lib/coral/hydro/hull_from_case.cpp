#include "coral/hydro/hull_from_case.hpp"

#include <algorithm>
#include <cmath>

#include "coral/core/error.hpp"

namespace coral::hydro {

namespace {

SourceLocation at_key(const SourceLocation& w, const std::string& key) { return {w.file, w.line, w.key + "." + key}; }

MorisonMember to_member(const io::MorisonMemberSpec& s) {
  MorisonMember m;
  m.name = s.name;
  m.end_a = s.end_a;
  m.end_b = s.end_b;
  m.diameter = s.diameter;
  m.width = s.width;
  m.height = s.height;
  m.inner_diameter = s.inner_diameter;
  m.loads = s.loads == "drag" ? MemberLoads::kDrag : MemberLoads::kFull;
  m.ca = s.ca;
  m.cm = s.cm.value_or(1.0 + s.ca);
  m.plate_area = s.end_plate_area;
  m.plate_ca = s.end_plate_ca;
  m.buoyancy = s.buoyancy.value_or(true);  // the generating case has no WAMIT data
  m.elements = s.elements;
  return m;
}

}  // namespace

std::vector<HullBody> hull_bodies(const io::Case& c) {
  std::vector<HullBody> bodies;
  bool any_buoyant = false;
  for (const auto& b : c.bodies) {
    if (b.wamit)
      throw InputError(at_key(b.where, "hydrodynamics.wamit"),
                       "coral-hydro generates the WAMIT data of this body; remove hydrodynamics.wamit from the generating case");
    if (b.orientation_deg.norm() > 0)
      throw InputError(at_key(b.where, "orientation_deg"), "coral-hydro needs body axes parallel to the inertial axes ([0, 0, 0])");
    if (b.members.empty())
      throw InputError(at_key(b.where, "morison_members"), "body '" + b.name + "' has no members to generate data from");
    HullBody hb;
    hb.name = b.name;
    hb.position = b.position;
    for (const auto& m : b.members) {
      hb.members.push_back(to_member(m));
      const MemberRole r = classify_member(hb.members.back());
      any_buoyant = any_buoyant || r == MemberRole::kColumn || r == MemberRole::kHull;
    }
    bodies.push_back(std::move(hb));
  }
  for (const auto& is : check_hull(bodies, c.environment.water_depth))
    throw InputError(at_key(c.bodies[is.body].members[is.member].where, is.key), is.message);
  if (!any_buoyant) throw InputError(at_key(c.bodies.front().where, "morison_members"), "no buoyant member: nothing floats");
  return bodies;
}

HullOptions hull_options(const io::Case& c, double step) {
  if (!c.frequency.defined || c.frequency.omega.size() < 2)
    throw InputError({c.file.string(), 1, "analysis.frequency"}, "coral-hydro needs analysis.frequency with at least 2 frequencies");
  HullOptions o;
  o.rho = c.environment.water_density;
  o.g = c.environment.gravity;
  o.depth = c.environment.water_depth;
  o.omega = c.frequency.omega;
  std::vector<double> h;
  const int n = static_cast<int>(std::lround(360.0 / step));
  for (int k = 0; k < n; ++k) h.push_back(k * step);
  for (double b : c.frequency.headings_deg) {
    double w = std::fmod(b, 360.0);
    if (w < 0) w += 360.0;
    h.push_back(w);
  }
  std::sort(h.begin(), h.end());
  for (double b : h)
    if ((o.headings_deg.empty() || b - o.headings_deg.back() > 1e-9) && b < 360.0 - 1e-9) o.headings_deg.push_back(b);
  return o;
}

}  // namespace coral::hydro
