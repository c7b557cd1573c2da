#pragma once
/// Hydrodynamic database of column-and-pontoon hulls without a diffraction code
/// (issue 7, coral-hydro). A hull is a set of members (coral::hydro::MorisonMember, body
/// frame relative to the body reference point) of one or more bodies. Each member gets a role:
///
/// - column: circular, vertical, buoyant, `full` loads. Horizontal excitation from
///   MacCamy-Fuchs (maccamy_fuchs.hpp, eq. MF1) integrated over the wetted length;
///   horizontal added mass rho C_a pi a^2 per length with the 2-D circle value C_a = 1;
///   vertical load: Froude-Krylov pressure on the submerged end faces plus the added mass of
///   the bottom (a disc on one side, (4/3) rho a^3, i.e. C_a = 1/pi on the end-plate
///   reference volume) times the incident vertical acceleration there (diffraction-corrected
///   Froude-Krylov); an end plate given on the member replaces the disc.
/// - short column: a column as above whose wetted draft is at most its diameter, piercing the
///   surface, with a free flat bottom (no end plate, no other member ending on its bottom face):
///   the floating truncated-cylinder solution by matched eigenfunctions (truncated_cylinder.hpp)
///   gives its surge/sway, heave and roll/pitch excitation (diffraction, bottom and edge
///   included) and its added mass (A(inf) from the phi = 0 limit, A(0) = A(inf) + int t K dt of
///   its own damping); strip theory and MacCamy-Fuchs over a short draft miss the flow round the
///   bottom edge (RM3 float: surge added mass x3). An inner diameter d_i (moonpool or a column
///   passing through) enters the heave problem as the solid disc of equal bottom area,
///   radius sqrt(a^2 - d_i^2/4); surge and pitch use the outer radius.
/// - shielded column: a column passing through the hole of a surface-piercing ring (a column with
///   inner_diameter of the same or another body) with a narrow gap, (d_i - D)/2 <= 0.05 D, gets no
///   horizontal wave load and no horizontal added mass over the ring's draft (the water in the gap
///   cannot flow round it; RM3 spar inside the float). Hydrostatics and end faces are unchanged.
/// - hull member (pontoons, keel tanks, inclined or rectangular buoyant members): strip
///   theory, f = rho (1 + C_a) A a_n per length (Froude-Krylov + diffraction) and added mass
///   rho C_a A, with C_a from the section: circle 1.0; rectangle from DNV-RP-C205 (2010)
///   table A-1 for flow normal to the width (vertical flow for horizontal members, see
///   rectangle_added_mass_coefficient); end faces carry the Froude-Krylov pressure.
/// - plate only: non-buoyant members contribute only their end plate (heave plates):
///   added mass rho C_a,p V_p (C_a,p from the member, default 2/pi = thin disc on both sides)
///   and the matching diffraction force rho C_a,p V_p a_axial.
///
/// Radiation: the sum of the section and end added masses is the double-body (rigid free surface)
/// value, i.e. A(0); B(omega) follows from
/// the excitation by the Haskind relation (haskind.hpp, eq. H1) on a heading grid that
/// resolves the hull (N >= k D_max + 12 headings, D_max the largest horizontal distance
/// between load points); A(omega) = A(inf) - (1/omega) int_0^T K(t) sin(omega t) dt with
/// K(t) = (2/pi) int B cos (retardation.hpp eq. 1-2, power-law tail beyond the internal grid),
/// so A and B are a Kramers-Kronig pair; A(inf) = A(0) + int_0^T t K(t) dt.
/// Hydrostatics: MorisonBody (buoyant members: volume, centre of buoyancy, waterplane), no
/// weight term; the volume and centre of buoyancy of each body also in the database's .mmx listing. Mean drift: MacCamy-Fuchs far field (eq. MF3) of each surface-piercing column,
/// surge, sway and yaw; heave, roll and pitch drift are zero (the method gives none).
/// Columns and members do not interact (no shielding, no wave trapping, no body-body
/// coupling): each body's matrices are block diagonal in the 6N system.
#include <string>
#include <vector>

#include "coral/hydro/hydro_database.hpp"
#include "coral/hydro/morison_member.hpp"

namespace coral::hydro {

enum class MemberRole { kColumn, kShortColumn, kHull, kPlateOnly, kIgnored };
std::string to_string(MemberRole r);  ///< "column" | "short_column" | "hull" | "plate" | "ignored"

struct HullBody {
  std::string name;
  Vec3 position = Vec3::Zero();       ///< reference point, inertial [m]
  std::vector<MorisonMember> members; ///< body frame (axes parallel to the inertial ones) [m]
};

struct HullOptions {
  double rho = 1025.0, g = 9.80665;
  double depth = 1000.0;              ///< [m] finite
  std::vector<double> omega;          ///< output frequencies, ascending, > 0 [rad/s]
  std::vector<double> headings_deg;   ///< output headings, ascending [deg]
  double omega_top = 0.0;             ///< [rad/s] internal grid end for the KK transform (0: max(3 w_max, 5))
};

/// Geometry problem of one member: `key` is the member key that is wrong ("end_a", ...).
struct HullIssue {
  size_t body = 0, member = 0;
  std::string key, message;
};

/// Role of a member on its own (rules above; kShortColumn needs the body: see member_roles).
MemberRole classify_member(const MorisonMember& m);
/// Roles of a body's members with short columns identified (body position `pos`, inertial).
std::vector<MemberRole> member_roles(const std::vector<MorisonMember>& members, const Vec3& pos);
/// Problems that make a hull unusable: a buoyant member entirely above the water or below the
/// seabed, a member without section, buoyant members whose solids overlap (pairs of columns
/// with intersecting circles and z ranges; otherwise an interior point of one member's axis
/// inside the other's solid). Members that only touch (a pontoon ending on a column face, a
/// truss leg hanging from a tank bottom) are accepted.
std::vector<HullIssue> check_hull(const std::vector<HullBody>& bodies, double depth);

/// DNV-RP-C205 table A-1, rectangle 2a x 2b with flow along b: C_A on A_R = pi a^2, returned
/// converted to the section area (C_A pi a^2 / (4 a b)). width = 2a (normal to the flow),
/// along = 2b. b/a outside [0, 10] is held at the end values.
double rectangle_added_mass_coefficient(double width, double along);

struct GeneratedHull {
  HydroDatabase db;
  std::vector<std::vector<MemberRole>> roles;  ///< [body][member]
  std::vector<std::string> notes;              ///< what was assumed (for README/summary)
  std::vector<double> internal_omega;          ///< [rad/s] grid of the Haskind/KK computation
  std::vector<size_t> haskind_headings;        ///< heading count used per internal frequency (max over bodies)
  double kernel_length = 0.0;                  ///< [s] longest |K| decay length (KK)
};

/// Builds the database (see the file comment). Throws std::invalid_argument on an unusable hull
/// (run check_hull first for located messages) and NumericalError on non-finite results.
GeneratedHull generate_hull(const std::vector<HullBody>& bodies, const HullOptions& options);

/// Causal A(omega) on `omega_out` and A(0) from B on the internal grid (the KK step above).
struct CausalAddedMass {
  std::vector<MatX> a;
  MatX a_zero;
  double kernel_length = 0.0;  ///< [s]
};
CausalAddedMass causal_added_mass(const std::vector<double>& omega, const std::vector<MatX>& b, const MatX& a_inf,
                                  const std::vector<double>& omega_out);

}  // namespace coral::hydro
