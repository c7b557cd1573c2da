#pragma once
/// `connectors:` and `events:` sections of a case (CASE-FORMAT.md; every key in
/// doc/drafts/connectors.md §Input reference), parsed and validated into plain SI data. The
/// connector objects are built from these by connect::make_connectors.
#include <optional>
#include <string>
#include <vector>

#include "coral/core/error.hpp"
#include "coral/core/types.hpp"
#include "coral/io/case_lines.hpp"

namespace coral::io {

struct BodySpec;

/// One node of a connector: a body point, the ground, a line end or a line node at an arc length.
struct ConnectorNodeSpec {
  enum class Kind { kGround, kBody, kLineEnd, kLineNode };
  Kind kind = Kind::kGround;
  std::string body;                 ///< kBody
  int body_index = -1;
  Vec3 point = Vec3::Zero();        ///< body frame (kBody) or inertial (kGround) [m]
  std::string line;                 ///< kLineEnd / kLineNode
  int line_index = -1;
  int line_end = 1;                 ///< 0: end_a, 1: end_b (kLineEnd)
  double arc_length = 0.0;          ///< [m] from end_a (kLineNode)
  SourceLocation where;
};

struct ConnectorSpec {
  std::string name;
  std::string type;  ///< spring_damper | fender | friction | tensioner | keel_guide | lifting_line | beam
  ConnectorNodeSpec a, b;
  Vec3 axis = Vec3::UnitZ();        ///< fender normal / friction, tensioner, keel-guide axis (node A frame)
  // spring_damper
  Vec6 stiffness = Vec6::Zero(), damping = Vec6::Zero(), preload = Vec6::Zero();
  Vec3 axes_deg = Vec3::Zero();
  // fender
  double gap = 0.0, contact_stiffness = 0.0, contact_damping = 0.0;
  std::vector<double> curve_deflection, curve_force;
  // friction (fender tangential, friction element, keel guide)
  double mu_dynamic = 0.0, mu_static = 0.0, friction_width = 0.01;
  std::string friction_model = "smooth";  ///< smooth | stick-slip
  double stick_stiffness = 1e8, stick_damping = 0.0, normal_force = 0.0, preload_force = 0.0;
  // tensioner
  std::string model = "nonlinear";  ///< nonlinear | linear
  double nominal_tension = 0.0, accumulator_length = 0.0, gas_exponent = 1.1, tree_weight = 0.0;
  int count = 1;
  bool has_stroke_limits = false;
  double stroke_down = 0.0, stroke_up = 0.0;
  std::string stopper_law = "linear";  ///< linear | cubic
  double stopper_stiffness = 1.46e11;  ///< [N/m] or [N/m^3]
  double linear_stiffness = 0.0, linear_damping = 0.0;  ///< 0 stiffness: n T0 / z0
  double lateral_stiffness = 1e8, lateral_damping = 0.0, initial_stroke = 0.0;
  // lifting line
  double ea = 0.0, axial_damping = 0.0;
  std::vector<double> pay_out_time, pay_out_length;  ///< empty: the rest distance
  // beam
  double e = 0.0, g = 0.0, area = 0.0, iy = 0.0, iz = 0.0, j = 0.0, density = 0.0, ip = 0.0;
  double fibre_y = 0.0, fibre_z = 0.0, roll_deg = 0.0, damping_beta = 0.0;
  int elements = 10;
  SourceLocation where;
};

/// `events:` — disconnections during a run (THEORY-NOTES §7).
struct EventSpec {
  std::string type;                 ///< break | unlatch
  std::string line;
  int line_index = -1;
  int line_end = 1;                 ///< 0: end_a, 1: end_b
  enum class When { kTime, kTensionAbove, kTensionBelow, kMaxBetween, kMinBetween };
  When when = When::kTime;
  double time = 0.0;                ///< [s] (kTime)
  double tension = 0.0;             ///< [N] (kTensionAbove / kTensionBelow)
  double t0 = 0.0, t1 = 0.0;        ///< [s] window (kMaxBetween / kMinBetween)
  bool transient = true;            ///< false: the line is removed before the run (statics re-solved)
  bool has_downstroke = false;      ///< unlatch: the bottom connector slides before disconnecting
  double downstroke_travel = 0.0;   ///< [m] to the retaining pins
  double downstroke_friction = 0.0; ///< μ of the sliding connector
  SourceLocation where;
};

/// Parses `connectors` (may be undefined: empty) against the bodies and lines.
std::vector<ConnectorSpec> parse_connectors(const CaseNode& node, const std::vector<BodySpec>& bodies,
                                            const std::vector<LineSpec>& lines);
/// Parses `events` against the lines.
std::vector<EventSpec> parse_events(const CaseNode& node, const std::vector<LineSpec>& lines);

}  // namespace coral::io
