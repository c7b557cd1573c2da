// `connectors:` and `events:` of a case: parsing of every connector type (values in SI), rejection
// of unknown keys and bad values with file:line:key, and connect::make_connectors building the
// connectors with their node references (checked through their loads at the rest geometry).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "coral/connect/connector_factory.hpp"
#include "coral/connect/line_events.hpp"
#include "coral/connect/tensioner.hpp"
#include "coral/io/case_model.hpp"
#include "coral/io/yaml_node.hpp"

using namespace coral;

namespace {

const char* kBase = R"(coral: 1
environment: {water_depth: 1000}
bodies:
  - {name: spar, position: [0, 0, 0], mass: 1.0e7, centre_of_gravity: [0, 0, -50], radii_of_gyration: [50, 50, 10]}
  - {name: float, position: [60, 0, 0], mass: 1.0e6, centre_of_gravity: [0, 0, 0], radii_of_gyration: [10, 10, 10]}
line_types:
  - {name: pipe, diameter: 0.34, mass_per_length: 547.7, wet_weight: 3138, ea: 5.52e9, ei: 5.91e7, cd: 2.4, ca: 1.0}
lines:
  - name: ttr1
    segments: [{type: pipe, length: 980, elements: 20}]
    end_a: {pinned: [2.29, 2.29, -1000]}
    end_b: {body: spar, point: [2.29, 2.29, 20.0]}
)";

io::Case parse(const std::string& extra) {
  return io::parse_case(io::CaseNode::load_string(std::string(kBase) + extra, "case.yaml"));
}

std::string error_of(const std::string& extra) {
  try {
    parse(extra);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ConnectCase, ParsesEveryTypeAndBuildsConnectors) {
  const io::Case c = parse(R"(connectors:
  - {name: pto, type: spring_damper, body_a: float, point_a: [0, 0, 0], body_b: spar, point_b: [0, 0, 0],
     stiffness: [1e5, 1e5, 0, 0, 0, 0], damping: [0, 0, 1.2e6, 0, 0, 0], axes_deg: [0, 0, 30]}
  - {name: fender1, type: fender, body_a: spar, point_a: [20, 0, 0], body_b: float, point_b: [-40, 0, 0],
     normal: [1, 0, 0], gap: "1 ft", curve: [[0, 0], [0.1, 1e5], [0.3, 5e5]], damping: 1e4, mu: 0.2}
  - {name: fric, type: friction, body_a: ground, point_a: [0, 0, -10], body_b: spar, point_b: [0, 0, -10],
     axis: [1, 0, 0], normal_force: "100 kN", mu: 0.3, mu_static: 0.5, friction_model: stick-slip}
  - name: ttr1_tensioner
    type: tensioner
    body: spar
    point: [2.29, 2.29, 20.0]
    axis: [0, 0, 1]
    line: ttr1
    model: nonlinear
    nominal_tension: "1180 kips"
    accumulator_length: "25 ft"
    gas_exponent: 1.1
    count: 4
    tree_weight: "40 kips"
    friction: 0.025
    stroke_limits: ["-12.5 ft", "12.5 ft"]
    stopper: {law: cubic, stiffness: 1.46e11}
  - {name: keel1, type: keel_guide, body: spar, point: [2.29, 2.29, -150], line: ttr1, at: 830, gap: 0.05,
     stiffness: 1e8, preload: "40 kips", mu: 0.3, mu_static: 0.5}
  - {name: lift, type: lifting_line, body_a: spar, point_a: [30, 0, 10], body_b: float, point_b: [-30, 0, 10],
     ea: "2700 kips", pay_out: [[0, 0.5], [100, 0.4]]}
  - {name: tie, type: beam, body_a: spar, point_a: [0, 0, 30], body_b: float, point_b: [0, 0, 30],
     section: {e: 2.1e11, g: 8.1e10, area: 0.05, iy: 1e-3, iz: 2e-3, j: 1.5e-3, density: 7850}, roll_deg: 10}
events:
  - {type: break, line: ttr1, end: end_b, when: {max_tension_between_s: [2600, 3000]}}
  - {type: unlatch, line: ttr1, end: end_a, when: {tension_below: 0}, downstroke: {travel: 1.016, friction: 0.1}}
)");
  ASSERT_EQ(c.connectors.size(), 7u);
  const auto& t = c.connectors[3];
  EXPECT_NEAR(t.nominal_tension, 1180 * 4448.2216, 1.0);
  EXPECT_NEAR(t.accumulator_length, 7.62, 1e-9);
  EXPECT_NEAR(t.stroke_up, 3.81, 1e-9);
  EXPECT_EQ(t.stopper_law, "cubic");
  EXPECT_NEAR(c.connectors[1].gap, 0.3048, 1e-12);
  EXPECT_EQ(c.connectors[2].a.kind, io::ConnectorNodeSpec::Kind::kGround);
  EXPECT_EQ(c.connectors[4].b.kind, io::ConnectorNodeSpec::Kind::kLineNode);
  EXPECT_NEAR(c.connectors[4].b.arc_length, 830.0, 1e-12);
  ASSERT_EQ(c.events.size(), 2u);
  EXPECT_EQ(c.events[1].line_end, 0);
  EXPECT_NEAR(c.events[1].downstroke_travel, 1.016, 1e-12);
  EXPECT_TRUE(c.unparsed_sections.empty());

  auto inst = connect::make_connectors(c);
  ASSERT_EQ(inst.size(), 7u);
  EXPECT_EQ(inst[3].b.kind, connect::NodeRef::Kind::kLineEnd);
  EXPECT_EQ(inst[3].b.line, 0);
  EXPECT_NEAR(inst[3].node_b_mass, 40 * 4448.2216 / 9.80665, 1e-3);
  // Tensioner at its rest geometry: T0 − W on the riser top, −T0 on the hull.
  connect::ConnectorLoad l;
  inst[3].connector->evaluate(0.0, inst[3].rest_a, inst[3].rest_b, l);
  EXPECT_NEAR(l.force[8], (1180 - 40) * 4448.2216, 1.0);
  EXPECT_NEAR(l.force[2], -1180 * 4448.2216, 1.0);
  // Spring, fender (gap open), beam: unstrained at rest.
  for (int i : {0, 1, 6}) {
    inst[i].connector->evaluate(0.0, inst[i].rest_a, inst[i].rest_b, l);
    EXPECT_LT(l.force.norm(), 1e-6) << c.connectors[i].name;
  }
  EXPECT_GT(inst[6].mass.trace(), 0.0);
  connect::EventTrigger trig(c.events[0]);
  EXPECT_TRUE(trig.needs_history());
}

TEST(ConnectCase, RejectsBadInputWithLocation) {
  struct Bad {
    const char* text;
    const char* expect;
  } bad[] = {
      {"connectors:\n  - {name: a, type: spring_damper, body_a: spar, point_a: [0,0,0], body_b: float, point_b: [0,0,0], "
       "stifness: [1,1,1,1,1,1]}\n", "stifness"},
      {"connectors:\n  - {name: a, type: tensionr, body: spar, point: [0,0,0], line: ttr1}\n", "tensioner"},
      {"connectors:\n  - {name: a, type: tensioner, body: spar, point: [0,0,0], line: ttr2, nominal_tension: 1e6, "
       "accumulator_length: 7}\n", "ttr1"},
      {"connectors:\n  - {name: a, type: tensioner, body: spar, point: [0,0,0], line: ttr1, nominal_tension: 1e6, "
       "accumulator_length: 7, stroke_limits: [1, 2]}\n", "down < 0 < up"},
      {"connectors:\n  - {name: a, type: fender, body_a: spar, point_a: [0,0,0], body_b: float, point_b: [0,0,0]}\n",
       "exactly one of stiffness"},
      {"connectors:\n  - {name: a, type: keel_guide, body: spar, point: [0,0,0], line: ttr1, at: 2000, stiffness: 1e8, "
       "mu: 0.3}\n", "at"},
      {"events:\n  - {type: break, line: ttr1, when: {time_s: 10, tension_above: 1e6}}\n", "exactly one"},
      {"events:\n  - {type: brake, line: ttr1, when: {time_s: 10}}\n", "break"},
  };
  for (const auto& b : bad) {
    const std::string e = error_of(b.text);
    EXPECT_NE(e.find("case.yaml:"), std::string::npos) << "no file:line in '" << e << "' for\n" << b.text;
    EXPECT_NE(e.find(b.expect), std::string::npos) << "message '" << e << "' does not mention '" << b.expect << "'";
  }
}
