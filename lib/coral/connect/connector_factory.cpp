#include "coral/connect/connector_factory.hpp"

#include "coral/connect/contact_spring.hpp"
#include "coral/connect/frame_structure.hpp"
#include "coral/connect/friction_element.hpp"
#include "coral/connect/keel_guide.hpp"
#include "coral/connect/lifting_line.hpp"
#include "coral/connect/spring_damper.hpp"
#include "coral/connect/tensioner.hpp"
#include "coral/core/rotation.hpp"

namespace coral::connect {

NodeState body_point_at_rest(const io::BodySpec& body, const Vec3& point) {
  NodeState s;
  s.rotation = rotation_from_euler(body.orientation_deg * kDegToRad);
  s.position = body.position + s.rotation * point;
  return s;
}

namespace {

NodeRef to_ref(const io::ConnectorNodeSpec& n) {
  NodeRef r;
  r.kind = static_cast<NodeRef::Kind>(static_cast<int>(n.kind));
  r.body = n.body_index;
  r.point = n.point;
  r.line = n.line_index;
  r.line_end = n.line_end;
  r.arc_length = n.arc_length;
  return r;
}

NodeState rest_state(const io::Case& c, const io::ConnectorNodeSpec& n, const NodeState& fallback) {
  using K = io::ConnectorNodeSpec::Kind;
  switch (n.kind) {
    case K::kGround: {
      NodeState s;
      s.position = n.point;
      return s;
    }
    case K::kBody: return body_point_at_rest(c.bodies[n.body_index], n.point);
    case K::kLineEnd: {
      const io::LineEndSpec& e = n.line_end == 0 ? c.lines[n.line_index].end_a : c.lines[n.line_index].end_b;
      if (e.kind == io::LineEndSpec::Kind::kBody) {
        for (const auto& b : c.bodies)
          if (b.name == e.body) return body_point_at_rest(b, e.position);
      }
      NodeState s;
      s.position = e.position;
      return s;
    }
    case K::kLineNode: break;
  }
  NodeState s = fallback;  // keel guide: the riser passes through the guide point at rest
  s.velocity.setZero();
  s.angular_velocity.setZero();
  return s;
}

FrictionLaw friction_law(const io::ConnectorSpec& s) {
  FrictionLaw f;
  f.mode = s.friction_model == "stick-slip" ? FrictionLaw::Mode::kStickSlip : FrictionLaw::Mode::kSmooth;
  f.mu_dynamic = s.mu_dynamic;
  f.mu_static = s.mu_static;
  f.width = s.friction_width;
  f.stick_stiffness = s.stick_stiffness;
  f.stick_damping = s.stick_damping;
  return f;
}

}  // namespace

void set_rest(ConnectorInstance& inst, const NodeState& a, const NodeState& b) {
  inst.rest_a = a;
  inst.rest_b = b;
  inst.connector->set_rest(a, b);  // keel guides, lifting lines and beams keep their construction geometry
}

std::vector<ConnectorInstance> make_connectors(const io::Case& c) {
  std::vector<ConnectorInstance> out;
  const double g = c.environment.gravity;
  for (const auto& s : c.connectors) {
    ConnectorInstance inst;
    inst.type = s.type;
    inst.where = s.where;
    inst.a = to_ref(s.a);
    inst.b = to_ref(s.b);
    inst.rest_a = rest_state(c, s.a, NodeState{});
    inst.rest_b = rest_state(c, s.b, inst.rest_a);
    if (s.type == "spring_damper") {
      inst.connector = std::make_unique<SpringDamper6>(s.name, s.stiffness, s.damping,
                                                       rotation_from_euler(s.axes_deg * kDegToRad), s.preload);
    } else if (s.type == "fender") {
      ContactLaw law;
      law.gap = s.gap;
      law.stiffness = s.contact_stiffness;
      law.deflection = s.curve_deflection;
      law.force = s.curve_force;
      law.damping = s.contact_damping;
      law.friction = s.mu_dynamic;
      law.friction_width = s.friction_width;
      inst.connector = std::make_unique<ContactSpring>(s.name, law, s.axis);
    } else if (s.type == "friction") {
      inst.connector = std::make_unique<FrictionElement>(s.name, s.axis, s.normal_force, friction_law(s));
    } else if (s.type == "tensioner") {
      TensionerParams p;
      p.model = s.model == "linear" ? TensionerParams::Model::kLinear : TensionerParams::Model::kNonlinear;
      p.nominal_tension = s.nominal_tension;
      p.accumulator_length = s.accumulator_length;
      p.gas_exponent = s.gas_exponent;
      p.count = s.count;
      p.tree_weight = s.tree_weight;
      p.friction = s.mu_dynamic;
      p.friction_width = s.friction_width;
      if (s.has_stroke_limits) {
        p.stroke_down = s.stroke_down;
        p.stroke_up = s.stroke_up;
      }
      p.stopper = s.stopper_law == "cubic" ? TensionerParams::Stopper::kCubic : TensionerParams::Stopper::kLinear;
      p.stopper_stiffness = s.stopper_stiffness;
      p.linear_stiffness = s.linear_stiffness;
      p.linear_damping = s.linear_damping;
      p.lateral_stiffness = s.lateral_stiffness;
      p.lateral_damping = s.lateral_damping;
      p.initial_stroke = s.initial_stroke;
      inst.connector = std::make_unique<Tensioner>(s.name, p, s.axis);
      inst.node_b_mass = s.tree_weight / g;
    } else if (s.type == "keel_guide") {
      KeelGuideParams p;
      p.gap = s.gap;
      p.stiffness = s.contact_stiffness;
      p.preload = s.preload_force;
      p.friction = friction_law(s);
      inst.connector = std::make_unique<KeelGuide>(s.name, p, s.axis);
    } else if (s.type == "lifting_line") {
      std::vector<double> t = s.pay_out_time, l = s.pay_out_length;
      if (l.empty()) {
        t = {0.0};
        l = {(inst.rest_b.position - inst.rest_a.position).norm()};
      }
      inst.connector = std::make_unique<LiftingLine>(s.name, s.ea, t, l, s.axial_damping);
    } else if (s.type == "beam") {
      FrameSection sec;
      sec.E = s.e;
      sec.G = s.g;
      sec.A = s.area;
      sec.Iy = s.iy;
      sec.Iz = s.iz;
      sec.J = s.j;
      sec.density = s.density;
      sec.Ip = s.ip;
      sec.fibre_y = s.fibre_y;
      sec.fibre_z = s.fibre_z;
      auto beam = std::make_unique<BeamConnector>(s.name, inst.rest_a, inst.rest_b, sec, s.roll_deg * kDegToRad,
                                                  s.elements, s.damping_beta);
      inst.mass = beam->condensed_mass();
      inst.connector = std::move(beam);
    }
    set_rest(inst, inst.rest_a, inst.rest_b);
    out.push_back(std::move(inst));
  }
  return out;
}

}  // namespace coral::connect
