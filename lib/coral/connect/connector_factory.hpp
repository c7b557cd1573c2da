#pragma once
/// Builds the connectors of a parsed case (`connectors:`, io/case_connectors.hpp) for coral-sim,
/// coral-static and coral-decay. Each instance carries its two node references; the caller maps
/// them to its own DOFs (body point, ground, line end, line node at an arc length) and passes node
/// states to Connector::evaluate/commit. Uses only the plain data of io (no io functions).
#include <memory>
#include <string>
#include <vector>

#include "coral/connect/connector.hpp"
#include "coral/io/case_model.hpp"

namespace coral::connect {

struct NodeRef {
  enum class Kind { kGround, kBody, kLineEnd, kLineNode };
  Kind kind = Kind::kGround;
  int body = -1;              ///< index into Case::bodies (kBody)
  Vec3 point = Vec3::Zero();  ///< body frame (kBody) or inertial (kGround) [m]
  int line = -1;              ///< index into Case::lines (kLineEnd, kLineNode)
  int line_end = 1;           ///< 0 end_a, 1 end_b (kLineEnd)
  double arc_length = 0.0;    ///< [m] from end_a (kLineNode)
};

struct ConnectorInstance {
  std::string type;                      ///< as in the case
  std::unique_ptr<Connector> connector;
  NodeRef a, b;
  NodeState rest_a, rest_b;              ///< node states at rest used to set the unstrained geometry
  /// Extra translational mass on node B [kg] (tensioner: surface tree, W/g) for the caller to add.
  double node_b_mass = 0.0;
  /// Condensed consistent mass of a beam on its end nodes (zero for other types), same DOF order as
  /// ConnectorLoad, for the caller to add to the two nodes.
  Mat12 mass = Mat12::Zero();
  SourceLocation where;
};

/// Rest state of a body point (body at its case position and orientation).
NodeState body_point_at_rest(const io::BodySpec& body, const Vec3& point);

/// Creates every connector of the case. Rest geometry: body points and the ground from the case,
/// line ends from their end specification, line nodes (keel guides) at the guide point.
std::vector<ConnectorInstance> make_connectors(const io::Case& c);

/// Re-sets the unstrained geometry of an instance from given node states (e.g. after statics, when
/// the springs and the tensioner stroke should be measured from the static equilibrium).
void set_rest(ConnectorInstance& inst, const NodeState& a, const NodeState& b);

}  // namespace coral::connect
