#pragma once
/// FE slender-rod line model (Garrett 1982; Yang 2009 §2.5): line types, segments,
/// end conditions, seabed, current and attachments, and the finite-element mesh
/// along the unstretched arc length s.
///
/// Unknowns (Yang 2009 eq. 2.144–2.147, renumbered node by node): node i carries
/// r_i (3), r'_i (3) and λ_i; element e additionally carries the mid-element λ.
/// Global layout: node i at 8 i + {0..5, 6}, mid λ of element e at 8 e + 7, so
/// element e owns the contiguous block 8 e .. 8 e + 14 and a line of N elements has
/// 8 N + 7 unknowns (bandwidth 15).
#include <optional>
#include <string>
#include <vector>

#include "coral/core/error.hpp"
#include "coral/core/types.hpp"

namespace coral::lines {

/// Cross-section, material and hydrodynamic coefficients of a line type (SI).
struct LineType {
  std::string name;
  double diameter = 0.0;            ///< [m] hydrodynamic (drag) diameter, > 0
  double mass_per_length = 0.0;     ///< [kg/m] structure in air, per unstretched length
  double displaced_area = 0.0;      ///< [m^2] external displaced area A_e
  double ea = 0.0;                  ///< [N] axial stiffness, > 0
  double ei = 0.0;                  ///< [N m^2] bending stiffness, >= 0
  double mbl = 0.0;                 ///< [N] minimum breaking load (0: not given)
  double cd = 0.0, ca = 0.0;        ///< normal drag / added-mass coefficients
  double cd_axial = 0.0, ca_axial = 0.0;  ///< axial drag (on π D) / added mass
  double internal_diameter = 0.0;   ///< [m] bore of a riser (0: none), A_i = π d_i^2 / 4
  double internal_fluid_density = 0.0;  ///< [kg/m^3] content density
  double internal_pressure = 0.0;   ///< [Pa] content pressure at the top of the line (highest node)

  double internal_area() const { return 0.25 * kPi * internal_diameter * internal_diameter; }
  /// Weight per unstretched length in air of structure + contents [N/m].
  double dry_weight(double g) const { return (mass_per_length + internal_fluid_density * internal_area()) * g; }
  /// Submerged weight per length w̃ = (m + ρ_i A_i) g − ρ g A_e [N/m] (Yang 2009 eq. 2.110).
  double wet_weight(double rho, double g) const { return dry_weight(g) - rho * g * displaced_area; }
};

/// One segment of a line, from end A towards end B.
struct LineSegment {
  int type = 0;          ///< index into LineModel::types
  double length = 0.0;   ///< [m] unstretched, > 0
  int elements = 1;      ///< >= 1
};

/// Boundary condition of a line end.
struct LineEnd {
  enum class Kind { kPinned, kClamped, kFree };
  /// pinned: position prescribed, tangent free; clamped: tangent too; free: nothing prescribed
  /// (cantilever tip, a hanging line after a disconnection).
  Kind kind = Kind::kPinned;
  Vec3 position = Vec3::Zero();///< [m] inertial frame (start guess only for a free end)
  Vec3 direction = Vec3::UnitZ();  ///< unit tangent r' at the end, pointing from A towards B (clamped)
  std::string label;           ///< "anchor", "fixed", "pinned", "body spar" (for messages/outputs)
  /// Flex joint at a pinned end: rotational stiffness k_θ [N m/rad] about the rest tangent
  /// `direction` (energy ½ k_θ α², line_flex_joint.hpp). 0: plain pinned end.
  double flex_stiffness = 0.0;
  bool flex_joint() const { return kind == Kind::kPinned && flex_stiffness > 0.0; }
};

/// Seabed: plane through (0, 0, −depth) rising at slope θ towards the horizontal
/// direction ψ; contact is a penalty spring normal to the plane and regularised
/// Coulomb friction in the plane (statics: resisting displacement from the start shape).
struct Seabed {
  bool enabled = false;
  double depth = 0.0;          ///< [m] water depth at x = y = 0
  double stiffness = 0.0;      ///< [N/m^2] force per metre of line per metre of penetration
  double damping = 0.0;        ///< [N s/m^2] (dynamics)
  double friction = 0.0;       ///< Coulomb coefficient μ
  double slope_rad = 0.0;      ///< θ
  double slope_heading_rad = 0.0;  ///< ψ, direction (from +x, counter-clockwise) in which the seabed rises
  double friction_length = 0.01;   ///< [m] displacement at which friction reaches tanh(1) μ N (regularisation)

  /// Unit normal of the seabed plane (pointing up into the water).
  Vec3 normal() const;
  /// Height of the plane above point p along the normal (> 0: p is below the seabed) [m].
  double penetration(const Vec3& p) const;
};

/// Steady current: speed profile over depth below MWL, one heading.
struct Current {
  double heading_rad = 0.0;
  std::vector<double> depth, speed;   ///< [m] ascending, [m/s]
  bool defined() const { return !depth.empty(); }
  /// Velocity at height z [m] and its derivative d V / d z. Above the mean water level the surface
  /// value holds: the dynamic drag is faded by the submerged fraction over ± half a diameter about
  /// z = 0 (line_dynamic_element.cpp), and a current cut off at z = 0 would make that residual jump
  /// by half the surface drag there (a line Newton cycling between two iterates).
  Vec3 velocity(double z, Vec3* dvdz = nullptr) const;
  /// Speed at height z [m/s] (the profile only; velocity = speed · (cos, sin, 0) of the heading);
  /// slope: d speed / d z [1/s] if not null.
  double speed_at(double z, double* slope = nullptr) const;
};

/// Point attachment (clump weight, buoy) at arc length s from end A.
struct Attachment {
  double s = 0.0;              ///< [m] unstretched arc length from end A
  double mass = 0.0;           ///< [kg]
  double volume = 0.0;         ///< [m^3] displaced (buoyancy when submerged)
  std::optional<double> net_force;  ///< [N] vertical, upward positive; overrides mass/volume in statics
  /// Vertical static force [N] (upward positive) at height z.
  double vertical_force(double rho, double g, double z) const;
};

/// Fluid and gravity the line lives in.
struct LineEnvironment {
  double water_density = 1025.0;  ///< [kg/m^3]
  double gravity = 9.80665;       ///< [m/s^2]
};

/// One element of the mesh.
struct LineElement {
  int type = 0;        ///< line type index
  double s0 = 0.0;     ///< [m] arc length of its first node
  double length = 0.0; ///< [m] unstretched
};

/// A complete line: data plus its mesh.
class LineModel {
 public:
  std::string name;
  std::vector<LineType> types;
  std::vector<LineSegment> segments;
  LineEnd end_a, end_b;
  Seabed seabed;
  Current current;
  std::vector<Attachment> attachments;
  LineEnvironment environment;
  SourceLocation where;        ///< case location of the line (messages)

  /// Checks the data (throws InputError naming the line) and builds the mesh.
  void build();

  int element_count() const { return static_cast<int>(elements_.size()); }
  int node_count() const { return element_count() + 1; }
  int unknown_count() const { return 8 * element_count() + 7; }
  double total_length() const { return total_length_; }
  const std::vector<LineElement>& elements() const { return elements_; }
  const LineType& type_of(int element) const { return types[static_cast<size_t>(elements_[static_cast<size_t>(element)].type)]; }
  /// Arc length of node i [m].
  double node_s(int i) const;
  /// Element containing arc length s and the local coordinate ξ ∈ [0, 1].
  int locate(double s, double* xi) const;

  /// Index helpers of the global unknown vector.
  static int r_index(int node) { return 8 * node; }
  static int a_index(int node) { return 8 * node + 3; }   ///< r' (tangent) of a node
  static int lambda_index(int node) { return 8 * node + 6; }
  static int mid_lambda_index(int element) { return 8 * element + 7; }

  /// z of the highest node of a straight line between the ends (reference for internal pressure) [m].
  double top_z() const { return std::max(end_a.position.z(), end_b.position.z()); }

 private:
  std::vector<LineElement> elements_;
  double total_length_ = 0.0;
};

}  // namespace coral::lines
