#include "common/line_model_build.hpp"

#include "coral/core/rotation.hpp"

namespace coral::app {

namespace {

lines::LineEnd make_end(const io::Case& c, const io::LineEndSpec& e) {
  lines::LineEnd end;
  end.label = io::to_string(e.kind);
  end.position = e.position;
  if (e.kind == io::LineEndSpec::Kind::kBody) {
    const io::BodySpec& b = c.bodies[static_cast<size_t>(c.body_index(e.body))];
    const Mat3 R = rotation_from_euler(b.orientation_deg * kDegToRad);
    end.position = b.position + R * e.position;
    end.label = "body " + e.body;
    if (e.direction) end.direction = R * *e.direction;
  } else if (e.direction) {
    end.direction = *e.direction;
  }
  end.kind = e.direction ? lines::LineEnd::Kind::kClamped : lines::LineEnd::Kind::kPinned;
  return end;
}

}  // namespace

lines::LineModel build_line_model(const io::Case& c, size_t index, const std::string& sea_state) {
  const io::LineSpec& s = c.lines.at(index);
  lines::LineModel m;
  m.name = s.name;
  m.where = s.where;
  m.environment.water_density = c.environment.water_density;
  m.environment.gravity = c.environment.gravity;
  // Only the types this line uses, re-indexed.
  std::vector<int> map(c.line_types.size(), -1);
  for (const io::LineSegmentSpec& g : s.segments) {
    const size_t ti = static_cast<size_t>(g.type_index);
    if (map[ti] < 0) {
      const io::LineTypeSpec& t = c.line_types[ti];
      lines::LineType lt;
      lt.name = t.name;
      lt.diameter = t.diameter;
      lt.mass_per_length = t.mass_per_length;
      lt.displaced_area = t.displaced_area;
      lt.ea = t.ea;
      lt.ei = t.ei;
      lt.mbl = t.mbl;
      lt.cd = t.cd;
      lt.ca = t.ca;
      lt.cd_axial = t.cd_axial;
      lt.ca_axial = t.ca_axial;
      lt.internal_diameter = t.internal_diameter;
      lt.internal_fluid_density = t.internal_fluid_density;
      lt.internal_pressure = t.internal_pressure;
      map[ti] = static_cast<int>(m.types.size());
      m.types.push_back(lt);
    }
    m.segments.push_back({map[ti], g.length, g.elements});
  }
  m.end_a = make_end(c, s.end_a);
  m.end_b = make_end(c, s.end_b);
  // The flat seabed at water_depth is always there; `seabed` sets its contact law.
  m.seabed.enabled = true;
  m.seabed.depth = c.environment.water_depth;
  m.seabed.stiffness = s.seabed.stiffness;
  m.seabed.damping = s.seabed.damping;
  m.seabed.friction = s.seabed.friction;
  m.seabed.slope_rad = s.seabed.slope_deg * kDegToRad;
  m.seabed.slope_heading_rad = s.seabed.slope_heading_deg * kDegToRad;
  m.seabed.friction_length = s.seabed.friction_length;
  const double L = s.length();
  for (const io::LineAttachmentSpec& a : s.attachments) {
    lines::Attachment at;
    at.s = a.arc_length(L);
    at.mass = a.mass;
    at.volume = a.volume;
    at.net_force = a.net_force;
    m.attachments.push_back(at);
  }
  if (!sea_state.empty()) {
    const int k = c.sea_state_index(sea_state);
    if (k < 0) throw InputError({c.file.string(), 0, "--sea-state"}, "no sea state named '" + sea_state + "'");
    const io::CurrentSpec& cur = c.sea_states[static_cast<size_t>(k)].current;
    m.current.heading_rad = cur.heading_deg * kDegToRad;
    m.current.depth = cur.depth;
    m.current.speed = cur.speed;
  }
  m.build();
  return m;
}

}  // namespace coral::app
