/// Parsing of the `connectors` and `events` sections.
#include "coral/io/case_connectors.hpp"

#include <algorithm>
#include <cmath>

#include "coral/core/text.hpp"
#include "coral/io/case_model.hpp"
#include "coral/io/yaml_node.hpp"

namespace coral::io {

namespace {

const Dimension kPerLength3{1, -2, -2, 0};  // N/m^3 (cubic stopper)
const Dimension kMomentPerAngle{1, 2, -2, -1};

[[noreturn]] void no_such(const CaseNode& n, const std::string& what, const std::string& name,
                          const std::vector<std::string>& names) {
  const std::string hint = closest_match(name, names);
  n.fail("no " + what + " named '" + name + "'" + (hint.empty() ? std::string() : " (did you mean '" + hint + "'?)"));
}

int body_index(const CaseNode& n, const std::string& name, const std::vector<BodySpec>& bodies) {
  std::vector<std::string> names;
  for (size_t i = 0; i < bodies.size(); ++i) {
    if (bodies[i].name == name) return static_cast<int>(i);
    names.push_back(bodies[i].name);
  }
  names.push_back("ground");
  no_such(n, "body", name, names);
}

int line_index(const CaseNode& n, const std::string& name, const std::vector<LineSpec>& lines) {
  std::vector<std::string> names;
  for (size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].name == name) return static_cast<int>(i);
    names.push_back(lines[i].name);
  }
  no_such(n, "line", name, names);
}

int parse_end(const CaseNode& n) {
  const std::string e = n.str();
  if (e == "end_a") return 0;
  if (e == "end_b") return 1;
  n.fail("must be 'end_a' or 'end_b' (got '" + e + "')");
}

/// Side `s` ("_a" / "_b") of a two-node connector: body_s + point_s (body "ground": point inertial),
/// or line_s + line_end_s (line end) / at_s (line node at an arc length from end_a).
ConnectorNodeSpec parse_side(const CaseNode& n, const std::string& s, const std::vector<BodySpec>& bodies,
                             const std::vector<LineSpec>& lines) {
  ConnectorNodeSpec c;
  const bool has_body = n.has("body" + s), has_line = n.has("line" + s);
  if (has_body == has_line) n.fail("give exactly one of body" + s + " or line" + s);
  if (has_body) {
    CaseNode b = n["body" + s];
    c.where = b.where();
    c.body = b.str();
    if (n.has("line_end" + s) || n.has("at" + s)) n.fail("line_end" + s + "/at" + s + " belong to line" + s);
    c.point = n.required("point" + s).vec3(dim::length);
    if (c.body == "ground") {
      c.kind = ConnectorNodeSpec::Kind::kGround;
    } else {
      c.kind = ConnectorNodeSpec::Kind::kBody;
      c.body_index = body_index(b, c.body, bodies);
    }
    return c;
  }
  CaseNode l = n["line" + s];
  c.where = l.where();
  c.line = l.str();
  c.line_index = line_index(l, c.line, lines);
  if (n.has("point" + s)) n.fail("point" + s + " belongs to body" + s + "; a line node is given by line_end" + s +
                                 " or at" + s);
  if (n.has("at" + s)) {
    if (n.has("line_end" + s)) n.fail("give line_end" + s + " or at" + s + ", not both");
    c.kind = ConnectorNodeSpec::Kind::kLineNode;
    CaseNode at = n["at" + s];
    c.arc_length = at.in_range(at.quantity(dim::length), 0.0, lines[c.line_index].length(), "m");
  } else {
    c.kind = ConnectorNodeSpec::Kind::kLineEnd;
    c.line_end = n.has("line_end" + s) ? parse_end(n["line_end" + s]) : 1;
  }
  return c;
}

/// Six values: three of dimension d1, three of d2.
Vec6 six(const CaseNode& n, const Dimension& d1, const Dimension& d2, bool non_negative) {
  if (!n.is_sequence() || n.size() != 6) n.fail("needs 6 values (3 translational, 3 rotational)");
  Vec6 v;
  for (size_t i = 0; i < 6; ++i) {
    v[static_cast<int>(i)] = n.at(i).quantity(i < 3 ? d1 : d2);
    if (non_negative) n.at(i).non_negative(v[static_cast<int>(i)]);
  }
  return v;
}

double nonneg_or(const CaseNode& n, const char* key, const Dimension& d, double def, const char* unit = "") {
  CaseNode c = n[key];
  return c.defined() ? c.non_negative(c.quantity(d), unit) : def;
}
double positive_req(const CaseNode& n, const char* key, const Dimension& d, const char* unit = "") {
  CaseNode c = n.required(key);
  return c.positive(c.quantity(d), unit);
}

Vec3 unit_axis(const CaseNode& n, const char* key, const Vec3& def) {
  CaseNode c = n[key];
  if (!c.defined()) return def;
  const Vec3 v = c.vec3(dim::none);
  if (!(v.norm() > 0.0)) c.fail("axis must be a non-zero vector");
  return v.normalized();
}

void parse_friction(const CaseNode& n, ConnectorSpec& c, const char* default_model, bool mu_required) {
  if (mu_required || n.has("mu")) {
    CaseNode m = n.required("mu");
    c.mu_dynamic = m.in_range(m.number(), 0.0, 10.0);
  }
  c.mu_static = c.mu_dynamic;
  if (n.has("mu_static")) {
    CaseNode m = n["mu_static"];
    c.mu_static = m.in_range(m.number(), c.mu_dynamic, 10.0);
  }
  c.friction_model = n.str_or("friction_model", default_model);
  if (c.friction_model != "smooth" && c.friction_model != "stick-slip")
    n["friction_model"].fail("must be 'smooth' or 'stick-slip' (got '" + c.friction_model + "')");
  if (n.has("friction_width")) {
    CaseNode w = n["friction_width"];
    c.friction_width = w.positive(w.quantity(dim::velocity), "m/s");
  }
  c.stick_stiffness = n.has("stick_stiffness") ? positive_req(n, "stick_stiffness", dim::force_per_length, "N/m") : 1e8;
  c.stick_damping = nonneg_or(n, "stick_damping", {1, 0, -1, 0}, 0.0, "N s/m");
}

const std::vector<std::string> kCommon{"name", "type"};
std::vector<std::string> keys(std::initializer_list<const char*> extra, bool two_sided) {
  std::vector<std::string> k = kCommon;
  for (const char* e : extra) k.push_back(e);
  if (two_sided)
    for (const char* s : {"_a", "_b"})
      for (const char* p : {"body", "point", "line", "line_end", "at"}) k.push_back(std::string(p) + s);
  return k;
}

ConnectorSpec parse_connector(const CaseNode& n, const std::vector<BodySpec>& bodies,
                              const std::vector<LineSpec>& lines) {
  ConnectorSpec c;
  c.where = n.where();
  c.name = n.required("name").str();
  c.type = n.required("type").str();
  const std::vector<std::string> types{"spring_damper", "fender", "friction", "tensioner", "keel_guide",
                                       "lifting_line", "beam"};
  if (std::find(types.begin(), types.end(), c.type) == types.end()) {
    const std::string hint = closest_match(c.type, types);
    n["type"].fail("unknown connector type '" + c.type + "'" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                   "; one of: spring_damper fender friction tensioner keel_guide lifting_line beam");
  }
  const bool hull_riser = c.type == "tensioner" || c.type == "keel_guide";
  if (hull_riser) {
    // Node A: hull point; node B: the riser (line end or node).
    c.a.kind = ConnectorNodeSpec::Kind::kBody;
    CaseNode b = n.required("body");
    c.a.where = b.where();
    c.a.body = b.str();
    c.a.body_index = body_index(b, c.a.body, bodies);
    c.a.point = n.required("point").vec3(dim::length);
    CaseNode l = n.required("line");
    c.b.where = l.where();
    c.b.line = l.str();
    c.b.line_index = line_index(l, c.b.line, lines);
    c.axis = unit_axis(n, "axis", Vec3::UnitZ());
  } else {
    c.a = parse_side(n, "_a", bodies, lines);
    c.b = parse_side(n, "_b", bodies, lines);
  }

  if (c.type == "spring_damper") {
    n.allow_keys(keys({"stiffness", "damping", "axes_deg", "preload"}, true));
    const Dimension lin_damp{1, 0, -1, 0}, rot_damp{1, 2, -1, -1};
    if (n.has("stiffness")) c.stiffness = six(n["stiffness"], dim::force_per_length, kMomentPerAngle, true);
    if (n.has("damping")) c.damping = six(n["damping"], lin_damp, rot_damp, true);
    if (n.has("preload")) c.preload = six(n["preload"], dim::force, dim::moment, false);
    if (n.has("axes_deg")) {
      CaseNode ax = n["axes_deg"];
      if (!ax.is_sequence() || ax.size() != 3) ax.fail("needs 3 angles (roll, pitch, yaw of the spring axes) [deg]");
      for (size_t i = 0; i < 3; ++i) c.axes_deg[static_cast<int>(i)] = ax.at(i).degrees();
    }
    if (c.stiffness.isZero() && c.damping.isZero()) n.fail("spring_damper needs a non-zero stiffness or damping");
  } else if (c.type == "fender") {
    n.allow_keys(keys({"normal", "gap", "stiffness", "curve", "damping", "mu", "friction_width"}, true));
    c.axis = unit_axis(n, "normal", Vec3::UnitZ());
    c.gap = nonneg_or(n, "gap", dim::length, 0.0, "m");
    if (n.has("stiffness") == n.has("curve")) n.fail("give exactly one of stiffness (N/m) or curve ([[m, N], ...])");
    if (n.has("stiffness")) c.contact_stiffness = positive_req(n, "stiffness", dim::force_per_length, "N/m");
    if (n.has("curve")) {
      CaseNode cv = n["curve"];
      for (auto& row : cv.items()) {
        if (!row.is_sequence() || row.size() != 2) row.fail("each curve row is [deflection, force]");
        c.curve_deflection.push_back(row.at(0).quantity(dim::length));
        c.curve_force.push_back(row.at(1).quantity(dim::force));
      }
      if (c.curve_deflection.size() < 2) cv.fail("a curve needs at least 2 points");
      if (c.curve_deflection[0] != 0.0 || c.curve_force[0] != 0.0) cv.fail("the curve must start at [0, 0]");
      for (size_t i = 1; i < c.curve_deflection.size(); ++i) {
        if (!(c.curve_deflection[i] > c.curve_deflection[i - 1])) cv.at(i).fail("deflections must increase");
        if (c.curve_force[i] < c.curve_force[i - 1]) cv.at(i).fail("forces must not decrease (stable contact)");
      }
    }
    c.contact_damping = nonneg_or(n, "damping", {1, 0, -1, 0}, 0.0, "N s/m");
    if (n.has("mu")) c.mu_dynamic = n["mu"].in_range(n["mu"].number(), 0.0, 10.0);
    if (n.has("friction_width")) c.friction_width = positive_req(n, "friction_width", dim::velocity, "m/s");
  } else if (c.type == "friction") {
    n.allow_keys(keys({"axis", "normal_force", "mu", "mu_static", "friction_model", "friction_width",
                       "stick_stiffness", "stick_damping"}, true));
    c.axis = unit_axis(n, "axis", Vec3::UnitZ());
    c.normal_force = positive_req(n, "normal_force", dim::force, "N");
    parse_friction(n, c, "smooth", true);
  } else if (c.type == "tensioner") {
    n.allow_keys({"name", "type", "body", "point", "axis", "line", "model", "nominal_tension", "accumulator_length",
                  "gas_exponent", "count", "tree_weight", "friction", "friction_width", "stroke_limits", "stopper",
                  "linear", "lateral_stiffness", "lateral_damping", "initial_stroke"});
    c.b.kind = ConnectorNodeSpec::Kind::kLineEnd;
    c.b.line_end = 1;
    c.model = n.str_or("model", "nonlinear");
    if (c.model != "nonlinear" && c.model != "linear") n["model"].fail("must be 'nonlinear' or 'linear'");
    c.nominal_tension = positive_req(n, "nominal_tension", dim::force, "N");
    c.accumulator_length = positive_req(n, "accumulator_length", dim::length, "m");
    if (n.has("gas_exponent")) c.gas_exponent = n["gas_exponent"].in_range(n["gas_exponent"].number(), 0.5, 2.0);
    c.count = static_cast<int>(n.integer_or("count", 1));
    if (c.count < 1 || c.count > 100) n["count"].fail("must be in [1, 100]");
    c.tree_weight = nonneg_or(n, "tree_weight", dim::force, 0.0, "N");
    if (c.tree_weight >= c.nominal_tension) n["tree_weight"].fail("must be below nominal_tension (T0 includes it)");
    if (n.has("friction")) c.mu_dynamic = n["friction"].in_range(n["friction"].number(), 0.0, 1.0);
    if (n.has("friction_width")) c.friction_width = nonneg_or(n, "friction_width", dim::velocity, 0.01, "m/s");
    if (n.has("stroke_limits")) {
      CaseNode s = n["stroke_limits"];
      if (!s.is_sequence() || s.size() != 2) s.fail("needs [down, up] [m]");
      c.has_stroke_limits = true;
      c.stroke_down = s.at(0).quantity(dim::length);
      c.stroke_up = s.at(1).quantity(dim::length);
      if (!(c.stroke_down < 0.0) || !(c.stroke_up > 0.0)) s.fail("needs down < 0 < up");
      if (!(c.stroke_down > -c.accumulator_length)) s.at(0).fail("down-stroke limit must be above -accumulator_length");
    }
    if (n.has("stopper")) {
      CaseNode st = n["stopper"];
      st.allow_keys({"law", "stiffness"});
      c.stopper_law = st.str_or("law", "linear");
      if (c.stopper_law != "linear" && c.stopper_law != "cubic") st["law"].fail("must be 'linear' or 'cubic'");
      CaseNode k = st.required("stiffness");
      c.stopper_stiffness = k.positive(k.quantity(c.stopper_law == "linear" ? dim::force_per_length : kPerLength3));
    }
    if (n.has("linear")) {
      CaseNode l = n["linear"];
      l.allow_keys({"stiffness", "damping"});
      c.linear_stiffness = nonneg_or(l, "stiffness", dim::force_per_length, 0.0, "N/m");
      c.linear_damping = nonneg_or(l, "damping", {1, 0, -1, 0}, 0.0, "N s/m");
    }
    c.lateral_stiffness = nonneg_or(n, "lateral_stiffness", dim::force_per_length, 1e8, "N/m");
    c.lateral_damping = nonneg_or(n, "lateral_damping", {1, 0, -1, 0}, 0.0, "N s/m");
    if (n.has("initial_stroke")) c.initial_stroke = n["initial_stroke"].quantity(dim::length);
  } else if (c.type == "keel_guide") {
    n.allow_keys({"name", "type", "body", "point", "axis", "line", "at", "gap", "stiffness", "preload", "mu",
                  "mu_static", "friction_model", "friction_width", "stick_stiffness", "stick_damping"});
    c.b.kind = ConnectorNodeSpec::Kind::kLineNode;
    CaseNode at = n.required("at");
    c.b.arc_length = at.in_range(at.quantity(dim::length), 0.0, lines[c.b.line_index].length(), "m");
    c.gap = nonneg_or(n, "gap", dim::length, 0.0, "m");
    c.contact_stiffness = positive_req(n, "stiffness", dim::force_per_length, "N/m");
    c.preload_force = nonneg_or(n, "preload", dim::force, 0.0, "N");
    parse_friction(n, c, "stick-slip", true);
  } else if (c.type == "lifting_line") {
    n.allow_keys(keys({"ea", "length", "pay_out", "damping"}, true));
    c.ea = positive_req(n, "ea", dim::force, "N");
    c.axial_damping = nonneg_or(n, "damping", {1, 0, -1, 0}, 0.0, "N s/m");
    if (n.has("length") && n.has("pay_out")) n.fail("give length or pay_out, not both");
    if (n.has("length")) {
      c.pay_out_time = {0.0};
      c.pay_out_length = {positive_req(n, "length", dim::length, "m")};
    }
    if (n.has("pay_out")) {
      CaseNode p = n["pay_out"];
      for (auto& row : p.items()) {
        if (!row.is_sequence() || row.size() != 2) row.fail("each pay_out row is [time, length]");
        c.pay_out_time.push_back(row.at(0).quantity(dim::time));
        c.pay_out_length.push_back(row.at(1).positive(row.at(1).quantity(dim::length), "m"));
        if (c.pay_out_time.size() > 1 && !(c.pay_out_time.back() > c.pay_out_time[c.pay_out_time.size() - 2]))
          row.fail("times must increase");
      }
      if (c.pay_out_time.empty()) p.fail("empty pay_out table");
    }
  } else if (c.type == "beam") {
    n.allow_keys(keys({"section", "roll_deg", "elements", "damping_beta"}, true));
    CaseNode s = n.required("section");
    s.allow_keys({"e", "g", "area", "iy", "iz", "j", "density", "ip", "fibre_y", "fibre_z"});
    c.e = positive_req(s, "e", dim::pressure, "Pa");
    c.g = positive_req(s, "g", dim::pressure, "Pa");
    c.area = positive_req(s, "area", dim::area, "m^2");
    const Dimension m4{0, 4, 0, 0};
    c.iy = positive_req(s, "iy", m4, "m^4");
    c.iz = positive_req(s, "iz", m4, "m^4");
    c.j = positive_req(s, "j", m4, "m^4");
    c.density = nonneg_or(s, "density", dim::density, 0.0, "kg/m^3");
    c.ip = nonneg_or(s, "ip", m4, 0.0, "m^4");
    c.fibre_y = nonneg_or(s, "fibre_y", dim::length, 0.0, "m");
    c.fibre_z = nonneg_or(s, "fibre_z", dim::length, 0.0, "m");
    if (n.has("roll_deg")) c.roll_deg = n["roll_deg"].degrees();
    c.elements = static_cast<int>(n.integer_or("elements", 10));
    if (c.elements < 1 || c.elements > 1000) n["elements"].fail("must be in [1, 1000]");
    c.damping_beta = nonneg_or(n, "damping_beta", dim::time, 0.0, "s");
    if (c.a.kind == ConnectorNodeSpec::Kind::kLineNode || c.b.kind == ConnectorNodeSpec::Kind::kLineNode)
      n.fail("a beam connects body points, the ground or line ends");
  }
  if (c.a.kind == ConnectorNodeSpec::Kind::kGround && c.b.kind == ConnectorNodeSpec::Kind::kGround)
    n.fail("both nodes are on the ground");
  return c;
}

}  // namespace

std::vector<ConnectorSpec> parse_connectors(const CaseNode& node, const std::vector<BodySpec>& bodies,
                                            const std::vector<LineSpec>& lines) {
  std::vector<ConnectorSpec> out;
  if (!node.defined()) return out;
  if (!node.is_sequence()) node.fail("must be a list of connectors");
  for (auto& n : node.items()) {
    if (!n.is_map()) n.fail("each connector is a map with name and type");
    out.push_back(parse_connector(n, bodies, lines));
    for (size_t j = 0; j + 1 < out.size(); ++j)
      if (out[j].name == out.back().name) n["name"].fail("duplicate connector name '" + out.back().name + "'");
  }
  return out;
}

std::vector<EventSpec> parse_events(const CaseNode& node, const std::vector<LineSpec>& lines) {
  std::vector<EventSpec> out;
  if (!node.defined()) return out;
  if (!node.is_sequence()) node.fail("must be a list of events");
  for (auto& n : node.items()) {
    EventSpec e;
    e.where = n.where();
    n.allow_keys({"type", "line", "end", "when", "downstroke", "transient"});
    e.type = n.required("type").str();
    if (e.type != "break" && e.type != "unlatch") n["type"].fail("must be 'break' or 'unlatch' (got '" + e.type + "')");
    e.line = n.required("line").str();
    e.line_index = line_index(n["line"], e.line, lines);
    e.line_end = n.has("end") ? parse_end(n["end"]) : (e.type == "break" ? 1 : 0);
    e.transient = n.boolean_or("transient", true);
    CaseNode w = n["when"];
    if (!e.transient) {
      if (w.defined()) w.fail("a non-transient event removes the line before the run: drop 'when'");
    } else {
      w = n.required("when");
      w.allow_keys({"time_s", "tension_above", "tension_below", "max_tension_between_s", "min_tension_between_s"});
      if (w.keys().size() != 1)
        w.fail("give exactly one of time_s, tension_above, tension_below, max_tension_between_s, min_tension_between_s");
      const std::string k = w.keys().front();
      CaseNode v = w[k];
      if (k == "time_s") {
        e.when = EventSpec::When::kTime;
        e.time = v.non_negative(v.quantity(dim::time), "s");
      } else if (k == "tension_above" || k == "tension_below") {
        e.when = k == "tension_above" ? EventSpec::When::kTensionAbove : EventSpec::When::kTensionBelow;
        e.tension = v.quantity(dim::force);
      } else {
        e.when = k == "max_tension_between_s" ? EventSpec::When::kMaxBetween : EventSpec::When::kMinBetween;
        if (!v.is_sequence() || v.size() != 2) v.fail("needs [t_start, t_end] [s]");
        e.t0 = v.at(0).non_negative(v.at(0).quantity(dim::time), "s");
        e.t1 = v.at(1).quantity(dim::time);
        if (!(e.t1 > e.t0)) v.at(1).fail("window end must be after its start");
      }
    }
    if (n.has("downstroke")) {
      CaseNode d = n["downstroke"];
      if (e.type != "unlatch") d.fail("downstroke applies to unlatch events");
      d.allow_keys({"travel", "friction"});
      e.has_downstroke = true;
      e.downstroke_travel = positive_req(d, "travel", dim::length, "m");
      e.downstroke_friction = nonneg_or(d, "friction", dim::none, 0.0);
    }
    out.push_back(e);
  }
  return out;
}

}  // namespace coral::io
