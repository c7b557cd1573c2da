#pragma once
/// Slender (Morison) members on a rigid body: geometry, strip discretisation and
/// the linear frequency-domain quantities they contribute — added mass,
/// Froude–Krylov + inertia excitation, hydrostatics of buoyant members — plus the
/// per-strip data the stochastic drag linearisation needs.
///
/// Per unit length, normal to the axis t (THEORY-NOTES §3, dissertation eq. 2.103–2.110):
///   f_n = -rho C_a A r''_n + rho C_m A a_n + 1/2 rho C_d D |u_n - r'_n| (u_n - r'_n),  C_m = 1 + C_a,
/// axial: f_t = -rho C_a,ax A r''_t + rho C_a,ax A a_t + 1/2 rho C_d,ax (pi D) |u_t - r'_t| (u_t - r'_t).
/// End plates (heave plates, keel ends) at end_b: axial added mass rho C_a,p V_p with
/// V_p = 4/3 pi r_p^3, r_p = sqrt(area/pi) (C_a,p = 2/pi is the isolated thin disc), axial drag
/// 1/2 rho C_d,p area |u_t - r'_t| (u_t - r'_t). Buoyant members with full loads carry the dynamic
/// (Froude–Krylov) pressure on their submerged end faces.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "coral/core/types.hpp"

namespace coral::hydro {

using CVec3 = Eigen::Matrix<Complex, 3, 1>;

/// Water properties the member loads need.
struct Water {
  double rho = 1025.0;    ///< [kg/m^3]
  double g = 9.80665;     ///< [m/s^2]
  double depth = 1000.0;  ///< [m] (finite)
};

enum class MemberLoads { kFull, kDrag };
std::string to_string(MemberLoads l);

/// One member in the body frame (all lengths in m).
struct MorisonMember {
  std::string name;
  Vec3 end_a = Vec3::Zero(), end_b = Vec3::Zero();
  double diameter = 0.0;                 ///< circular section; 0 when rectangular
  double width = 0.0, height = 0.0;      ///< rectangular section
  double inner_diameter = 0.0;           ///< flooded core (moonpool): reduces displaced area only
  MemberLoads loads = MemberLoads::kFull;
  double cd = 0.0, ca = 0.0, cm = 1.0;   ///< normal drag, added-mass and inertia coefficients
  double axial_cd = 0.0, axial_ca = 0.0;
  double plate_area = 0.0, plate_ca = 0.0, plate_cd = 0.0;  ///< end plate at end_b
  bool buoyancy = false;                 ///< member displaces water (hydrostatics, end pressures)
  int elements = 10;

  double section_area() const;    ///< outer section area [m^2] (inertia, added mass)
  double displaced_area() const;  ///< section minus flooded core [m^2]
  double perimeter() const;       ///< wetted perimeter [m] (axial drag)
  /// Drag widths [m] across the two normal directions (D, D for circular; width, height for rectangular).
  std::pair<double, double> drag_widths() const;
  double plate_volume() const;    ///< reference volume of the end plate [m^3]
};

/// One integration strip of a member, at rest, inertial axes.
struct MorisonStrip {
  int member = 0;          ///< index of the member in its body
  Vec3 x = Vec3::Zero();   ///< strip centre, inertial frame [m]
  Vec3 r = Vec3::Zero();   ///< strip centre relative to the body reference point, inertial axes [m]
  Vec3 t = Vec3::UnitZ();  ///< unit axis
  Vec3 e1 = Vec3::UnitX(), e2 = Vec3::UnitY();  ///< unit normals (e1, e2, t right-handed)
  double dl = 0.0;         ///< strip length [m]
  bool full = true;        ///< inertia terms counted (loads: full)
  // coefficients already multiplied by the section quantities, per unit length:
  double added_mass_normal = 0.0;  ///< rho C_a A [kg/m]
  double added_mass_axial = 0.0;   ///< rho C_a,ax A [kg/m]
  double inertia_normal = 0.0;     ///< rho C_m A [kg/m]
  double drag_e1 = 0.0, drag_e2 = 0.0, drag_axial = 0.0;  ///< 1/2 rho C_d D [kg/m^2] per direction
};

/// A lumped axial term: an end plate (added mass, drag) or an end face (pressure).
struct MorisonPoint {
  int member = 0;
  Vec3 x = Vec3::Zero(), r = Vec3::Zero();  ///< inertial position, relative to reference point
  Vec3 t = Vec3::UnitZ();                   ///< member axis (a -> b)
  double added_mass = 0.0;    ///< [kg] along t (end plate)
  double drag = 0.0;          ///< 1/2 rho C_d area [kg/m] along t (end plate)
  double pressure_area = 0.0; ///< [m^2] end face: force = -p area n
  Vec3 normal = Vec3::Zero(); ///< outward normal of the end face
  bool full = true;
};

/// Hydrostatic data of the buoyant members of one body.
struct MemberHydrostatics {
  double volume = 0.0;                ///< displaced volume [m^3]
  Vec3 centre_of_buoyancy = Vec3::Zero();  ///< relative to the reference point, inertial axes [m]
  double waterplane_area = 0.0;       ///< [m^2]
  Mat6 stiffness = Mat6::Zero();      ///< buoyancy + waterplane terms (no weight), about the reference point
};

/// The members of one body, discretised at the body's rest position.
class MorisonBody {
 public:
  /// `position` / `rotation`: body reference point and orientation at rest (inertial).
  MorisonBody(std::vector<MorisonMember> members, const Water& water, const Vec3& position, const Mat3& rotation);

  const std::vector<MorisonMember>& members() const { return members_; }
  const std::vector<MorisonStrip>& strips() const { return strips_; }
  const std::vector<MorisonPoint>& points() const { return points_; }
  const Water& water() const { return water_; }
  bool empty() const { return members_.empty(); }
  bool has_drag() const;

  /// Added mass about the reference point [kg, kg m, kg m^2] (full members and plates).
  const Mat6& added_mass() const { return added_mass_; }
  const MemberHydrostatics& hydrostatics() const { return hydrostatics_; }

  /// Froude–Krylov + inertia excitation per unit wave amplitude (full members), [N, N m].
  CVec6 inertia_excitation(double omega, double heading_rad) const;

  /// Undisturbed wave velocity at each strip centre per unit amplitude (normal+axial, inertial).
  void strip_velocities(double omega, double heading_rad, std::vector<CVec3>& u) const;
  /// Same at the lumped points (end plates).
  void point_velocities(double omega, double heading_rad, std::vector<CVec3>& u) const;

 private:
  std::vector<MorisonMember> members_;
  Water water_;
  Vec3 position_;
  std::vector<MorisonStrip> strips_;
  std::vector<MorisonPoint> points_;
  Mat6 added_mass_ = Mat6::Zero();
  MemberHydrostatics hydrostatics_;
  void discretise(const Mat3& rotation);
  void compute_hydrostatics(const Mat3& rotation);
};

/// 6x6 rigid-body projection J^T P J of a 3x3 point matrix P at offset r (J = [I, -skew(r)]).
Mat6 point_matrix_to_body(const Mat3& p, const Vec3& r);
/// Generalised force of a point force f at offset r: [f; r x f].
CVec6 point_force_to_body(const CVec3& f, const Vec3& r);

}  // namespace coral::hydro
