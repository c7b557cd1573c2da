/// Parsing of the `bodies` section: mass properties, WAMIT link, extra matrices,
/// Morison members and wind areas.
#include <cmath>
#include <filesystem>
#include <string>

#include "coral/io/case_model.hpp"
#include "coral/io/case_sections.hpp"
#include "coral/io/yaml_node.hpp"

namespace coral::io {

namespace {

/// Dimension of entry (i, j) of a 6x6 DOF matrix mapping motion_j^p / s^q to force_i:
/// force (translational i) or moment (rotational i) per (m or rad)^p per s^-q.
Dimension dof_entry_dimension(int i, int j, int motion_power, int time_power) {
  const int ri = is_rotation(i) ? 1 : 0, rj = is_rotation(j) ? 1 : 0;
  return Dimension{1, 1 + ri - (1 - rj) * motion_power, -2 + time_power, 0};
}

Mat6 dof_matrix(const CaseNode& n, int motion_power, int time_power) {
  if (!n.is_sequence() || n.size() != 6) n.fail("expected a 6x6 matrix as a list of 6 rows");
  Mat6 m;
  for (int i = 0; i < 6; ++i) {
    CaseNode row = n.at(static_cast<size_t>(i));
    if (!row.is_sequence() || row.size() != 6) row.fail("expected a row of 6 values");
    for (int j = 0; j < 6; ++j)
      m(i, j) = row.at(static_cast<size_t>(j)).quantity(dof_entry_dimension(i, j, motion_power, time_power));
  }
  return m;
}

Mat3 parse_inertia(const CaseNode& n) {
  n.allow_keys({"ixx", "iyy", "izz", "ixy", "ixz", "iyz"});
  auto get = [&](const char* k, bool req) {
    CaseNode c = n[k];
    if (!c.defined()) {
      if (req) n.required(k);
      return 0.0;
    }
    return c.quantity(dim::inertia);
  };
  Mat3 i;
  i << get("ixx", true), get("ixy", false), get("ixz", false), get("ixy", false), get("iyy", true), get("iyz", false),
      get("ixz", false), get("iyz", false), get("izz", true);
  for (int k = 0; k < 3; ++k)
    if (!(i(k, k) > 0)) n.fail("diagonal moments of inertia must be > 0");
  Eigen::SelfAdjointEigenSolver<Mat3> es(i);
  if (es.eigenvalues().minCoeff() <= 0) n.fail("inertia matrix is not positive definite");
  return i;
}

/// The WAMIT output files a prefix may have (hydro::HydroDatabase::read_wamit reads those present).
constexpr const char* kWamitExtensions[] = {"1", "2", "3", "4", "hst", "7", "8", "9", "12d", "12s", "mmx"};

/// Validates a WAMIT prefix at parse time, so that a wrong path is reported at its key and line.
void check_wamit_prefix(const CaseNode& n, const std::filesystem::path& prefix) {
  std::error_code ec;
  const std::filesystem::path folder = prefix.has_parent_path() ? prefix.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(folder, ec))
    n.fail("folder '" + folder.string() + "' of the WAMIT prefix does not exist (paths are relative to the case file)");
  for (const char* e : kWamitExtensions)
    if (std::filesystem::exists(prefix.string() + "." + e, ec)) return;
  std::string looked;
  for (const char* e : kWamitExtensions) looked += std::string(looked.empty() ? "" : ", .") + e;
  n.fail("no WAMIT file found for prefix '" + prefix.string() + "' (looked for ." + looked + ")");
}

WamitSpec parse_wamit(const CaseNode& n) {
  WamitSpec w;
  w.where = n.where();
  n.allow_keys({"path", "ulen", "body_index", "hst_includes_weight", "state_space_omega_max"});
  w.prefix = n.required("path").file_path();
  check_wamit_prefix(n["path"], w.prefix);
  w.ulen = n["ulen"].defined() ? n["ulen"].positive(n["ulen"].quantity(dim::length), "m") : 1.0;
  w.body_index = static_cast<int>(n.integer_or("body_index", 1));
  if (w.body_index < 1) n["body_index"].fail("must be >= 1 (1-based body of the WAMIT run)");
  if (const CaseNode f = n["state_space_omega_max"]; f.defined() && !(f.is_scalar() && f.str() == "auto"))
    w.state_space_omega_max = f.in_range(f.quantity(dim::angular_frequency), 1e-3, 1e3, "rad/s");
  CaseNode h = n["hst_includes_weight"];
  if (h.defined()) {
    if (h.is_map()) {
      h.allow_keys({"mass", "cog"});
      w.weight = WamitSpec::Weight::kOtherMass;
      w.weight_mass = h.required("mass").positive(h.required("mass").quantity(dim::mass), "kg");
      w.weight_cog = h.required("cog").vec3(dim::length);
    } else {
      w.weight = h.boolean() ? WamitSpec::Weight::kIncluded : WamitSpec::Weight::kNotIncluded;
    }
  }
  return w;
}

MorisonMemberSpec parse_member(const CaseNode& n, size_t index) {
  MorisonMemberSpec m;
  m.where = n.where();
  n.allow_keys({"name", "end_a", "end_b", "diameter", "width", "height", "inner_diameter", "loads", "cd", "ca", "cm",
                "axial_cd", "axial_ca", "end_plate", "buoyancy", "elements"});
  m.name = n.str_or("name", "member" + std::to_string(index + 1));
  m.end_a = n.required("end_a").vec3(dim::length);
  m.end_b = n.required("end_b").vec3(dim::length);
  if ((m.end_b - m.end_a).norm() < 1e-9) n["end_b"].fail("member has zero length (end_a == end_b)");
  if (n["diameter"].defined()) {
    if (n["width"].defined() || n["height"].defined()) n["width"].fail("give either diameter or width/height");
    m.diameter = n["diameter"].positive(n["diameter"].quantity(dim::length), "m");
  } else if (n["width"].defined() || n["height"].defined()) {
    m.width = n.required("width").positive(n.required("width").quantity(dim::length), "m");
    m.height = n.required("height").positive(n.required("height").quantity(dim::length), "m");
  } else {
    n.required("diameter");
  }
  if (n["inner_diameter"].defined()) {
    m.inner_diameter = n["inner_diameter"].non_negative(n["inner_diameter"].quantity(dim::length), "m");
    double outer = m.diameter > 0 ? m.diameter : std::min(m.width, m.height);
    if (m.inner_diameter >= outer) n["inner_diameter"].fail("must be smaller than the outer dimension");
  }
  if (n["loads"].defined()) {
    m.loads = n["loads"].str();
    if (m.loads != "full" && m.loads != "drag") n["loads"].fail("must be 'full' or 'drag' (got '" + m.loads + "')");
  }
  m.cd = n["cd"].defined() ? n["cd"].non_negative(n["cd"].number()) : 0.0;
  m.ca = n["ca"].defined() ? n["ca"].non_negative(n["ca"].number()) : 0.0;
  if (n["cm"].defined() && !n["cm"].yaml().IsNull()) m.cm = n["cm"].non_negative(n["cm"].number());
  m.axial_cd = n["axial_cd"].defined() ? n["axial_cd"].non_negative(n["axial_cd"].number()) : 0.0;
  m.axial_ca = n["axial_ca"].defined() ? n["axial_ca"].non_negative(n["axial_ca"].number()) : 0.0;
  CaseNode ep = n["end_plate"];
  if (ep.defined()) {
    ep.allow_keys({"area", "ca", "cd"});
    m.end_plate_area = ep["area"].defined() ? ep["area"].non_negative(ep["area"].quantity(dim::area), "m^2") : 0.0;
    m.end_plate_ca = ep["ca"].defined() ? ep["ca"].non_negative(ep["ca"].number()) : 0.0;
    m.end_plate_cd = ep["cd"].defined() ? ep["cd"].non_negative(ep["cd"].number()) : 0.0;
  }
  if (n["buoyancy"].defined()) m.buoyancy = n["buoyancy"].boolean();
  m.elements = static_cast<int>(n.integer_or("elements", 10));
  if (m.elements < 1 || m.elements > 10000) n["elements"].fail("must be in [1, 10000]");
  return m;
}

WindAreaSpec parse_wind_area(const CaseNode& n) {
  WindAreaSpec w;
  w.where = n.where();
  n.allow_keys({"area", "coefficient", "centre", "cs", "ch"});
  if (n["coefficient"].defined()) {
    if (n["area"].defined()) n["area"].fail("give either area (with cs, ch) or coefficient");
    w.coefficient = n["coefficient"].non_negative(n["coefficient"].quantity(dim::mass_per_length), "N/(m/s)^2");
  } else {
    w.area = n.required("area").non_negative(n.required("area").quantity(dim::area), "m^2");
  }
  w.cs = n.number_or("cs", 1.0);
  w.ch = n.number_or("ch", 1.0);
  w.centre = n.required("centre").vec3(dim::length);
  return w;
}

}  // namespace

BodySpec parse_body(const CaseNode& n) {
  BodySpec b;
  b.where = n.where();
  n.allow_keys({"name", "position", "orientation_deg", "mass", "mass_matrix", "centre_of_gravity", "radii_of_gyration",
                "inertia", "hydrodynamics", "linear_stiffness", "linear_damping", "quadratic_damping",
                "morison_members", "wind_areas", "external_force"});
  b.name = n.required("name").str();
  if (n["position"].defined()) b.position = n["position"].vec3(dim::length);
  if (n["orientation_deg"].defined()) {
    CaseNode o = n["orientation_deg"];
    if (!o.is_sequence() || o.size() != 3) o.fail("expected [roll, pitch, yaw] in degrees");
    for (int k = 0; k < 3; ++k) b.orientation_deg[k] = o.at(static_cast<size_t>(k)).degrees();
  }
  if (n["mass_matrix"].defined()) {
    for (const char* k : {"mass", "centre_of_gravity", "radii_of_gyration", "inertia"})
      if (n[k].defined()) n[k].fail("give either mass_matrix or mass/centre_of_gravity/inertia, not both");
    b.has_mass_matrix = true;
    b.mass_matrix = dof_matrix(n["mass_matrix"], 1, 2);
    Eigen::SelfAdjointEigenSolver<Mat6> es(0.5 * (b.mass_matrix + b.mass_matrix.transpose()));
    if (es.eigenvalues().minCoeff() <= 0) n["mass_matrix"].fail("mass matrix is not positive definite");
    if ((b.mass_matrix - b.mass_matrix.transpose()).norm() > 1e-9 * b.mass_matrix.norm())
      n["mass_matrix"].fail("mass matrix must be symmetric");
    b.mass = b.mass_matrix(0, 0);
    // CoG from the coupling block: M(0:3, 3:6) = -m skew(r_g)
    b.cog = Vec3(b.mass_matrix(1, 5), b.mass_matrix(2, 3), b.mass_matrix(0, 4)) / b.mass;
  } else {
    b.mass = n.required("mass").positive(n.required("mass").quantity(dim::mass), "kg");
    if (n["centre_of_gravity"].defined()) b.cog = n["centre_of_gravity"].vec3(dim::length);
    if (n["radii_of_gyration"].defined() && n["inertia"].defined())
      n["inertia"].fail("give either radii_of_gyration or inertia");
    if (n["radii_of_gyration"].defined()) {
      Vec3 r = n["radii_of_gyration"].vec3(dim::length);
      for (int k = 0; k < 3; ++k)
        if (!(r[k] > 0)) n["radii_of_gyration"].fail("radii of gyration must be > 0");
      b.inertia_cog = (b.mass * r.cwiseProduct(r)).asDiagonal();
    } else if (n["inertia"].defined()) {
      b.inertia_cog = parse_inertia(n["inertia"]);
    } else {
      n.required("radii_of_gyration");
    }
  }
  CaseNode h = n["hydrodynamics"];
  if (h.defined()) {
    h.allow_keys({"wamit"});
    if (h["wamit"].defined()) b.wamit = parse_wamit(h["wamit"]);
  }
  if (n["linear_stiffness"].defined()) b.linear_stiffness = dof_matrix(n["linear_stiffness"], 1, 0);
  if (n["linear_damping"].defined()) b.linear_damping = dof_matrix(n["linear_damping"], 1, 1);
  if (n["quadratic_damping"].defined()) {
    b.quadratic_damping = dof_matrix(n["quadratic_damping"], 2, 2);
    if ((b.quadratic_damping.array() < 0).any()) n["quadratic_damping"].fail("entries must be >= 0");
  }
  auto members = n["morison_members"].items();
  for (size_t i = 0; i < members.size(); ++i) {
    b.members.push_back(parse_member(members[i], i));
    for (size_t j = 0; j + 1 < b.members.size(); ++j)
      if (b.members[j].name == b.members.back().name)
        members[i]["name"].fail("duplicate member name '" + b.members.back().name + "'");
  }
  for (auto& w : n["wind_areas"].items()) b.wind_areas.push_back(parse_wind_area(w));
  if (n["external_force"].defined()) b.external_force = parse_external_force(n["external_force"]);
  return b;
}

}  // namespace coral::io
