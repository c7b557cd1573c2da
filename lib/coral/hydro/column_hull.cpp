#include "coral/hydro/column_hull.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "coral/core/error.hpp"
#include "coral/env/airy.hpp"
#include "coral/hydro/haskind.hpp"
#include "coral/hydro/maccamy_fuchs.hpp"

namespace coral::hydro {

std::string to_string(MemberRole r) {
  switch (r) {
    case MemberRole::kColumn: return "column";
    case MemberRole::kHull: return "hull";
    case MemberRole::kPlateOnly: return "plate";
    case MemberRole::kIgnored: return "ignored";
  }
  return "ignored";
}

namespace {

constexpr double kColumnBottomCa = 1.0 / kPi;  ///< one-sided disc (4/3) rho a^3 on V_p = (4/3) pi a^3
constexpr double kPlateCa = 2.0 / kPi;         ///< thin disc, both sides (8/3) rho a^3

bool is_vertical(const MorisonMember& m) {
  const Vec3 t = (m.end_b - m.end_a).normalized();
  return std::abs(t.z()) > 1.0 - 1e-9;
}

double top_z(const MorisonMember& m) { return std::max(m.end_a.z(), m.end_b.z()); }
double bottom_z(const MorisonMember& m) { return std::min(m.end_a.z(), m.end_b.z()); }

/// Half-size used to test whether a point lies inside a member's solid.
bool inside(const MorisonMember& m, const Vec3& p, double tol) {
  const Vec3 d = m.end_b - m.end_a;
  const double len = d.norm();
  const Vec3 t = d / len;
  const double s = (p - m.end_a).dot(t);
  if (s <= tol || s >= len - tol) return false;
  const Vec3 r = p - m.end_a - s * t;
  if (m.diameter > 0) return r.norm() < 0.5 * m.diameter - tol;
  const Vec3 e1 = (std::abs(t.x()) < 0.99 ? Vec3::UnitX() : Vec3::UnitY());
  const Vec3 n1 = (e1 - e1.dot(t) * t).normalized(), n2 = t.cross(n1);
  return std::abs(r.dot(n1)) < 0.5 * m.width - tol && std::abs(r.dot(n2)) < 0.5 * m.height - tol;
}

bool buoyant(const MorisonMember& m) { return m.buoyancy && m.loads == MemberLoads::kFull; }

/// Section added-mass coefficient on the section area.
double section_ca(const MorisonMember& m) {
  if (m.diameter > 0) return 1.0;
  const Vec3 t = (m.end_b - m.end_a).normalized();
  if (std::abs(t.z()) < 0.7) return rectangle_added_mass_coefficient(m.width, m.height);  // vertical flow on a horizontal member
  return rectangle_added_mass_coefficient(std::sqrt(m.width * m.height), std::sqrt(m.width * m.height));
}

}  // namespace

double rectangle_added_mass_coefficient(double width, double along) {
  if (!(width > 0) || !(along > 0)) throw std::invalid_argument("rectangle added mass: sides must be > 0");
  // DNV-RP-C205 table A-1: b/a and C_A (reference area pi a^2, flow along b)
  static constexpr std::array<double, 8> ba{0.0, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0};
  static constexpr std::array<double, 8> ca{1.0, 1.14, 1.21, 1.36, 1.51, 1.70, 1.98, 2.23};
  const double a = 0.5 * width, b = 0.5 * along, x = std::clamp(b / a, 0.0, 10.0);
  size_t k = 1;
  while (k + 1 < ba.size() && ba[k] < x) ++k;
  const double w = (x - ba[k - 1]) / (ba[k] - ba[k - 1]);
  const double c = (1 - w) * ca[k - 1] + w * ca[k];
  return c * kPi * a * a / (width * along);
}

MemberRole classify_member(const MorisonMember& m) {
  if (buoyant(m)) return (m.diameter > 0 && is_vertical(m)) ? MemberRole::kColumn : MemberRole::kHull;
  if (m.plate_area > 0) return MemberRole::kPlateOnly;
  return MemberRole::kIgnored;
}

std::vector<HullIssue> check_hull(const std::vector<HullBody>& bodies, double depth) {
  std::vector<HullIssue> out;
  for (size_t b = 0; b < bodies.size(); ++b) {
    const auto& ms = bodies[b].members;
    const Vec3& pos = bodies[b].position;
    for (size_t i = 0; i < ms.size(); ++i) {
      const auto& m = ms[i];
      if (!(m.diameter > 0) && !(m.width > 0 && m.height > 0))
        out.push_back({b, i, "diameter", "member '" + m.name + "' has no section (diameter or width/height must be > 0)"});
      if (!buoyant(m)) continue;
      if (bottom_z(m) + pos.z() >= 0)
        out.push_back({b, i, "end_b", "buoyant member '" + m.name + "' lies entirely above the water (lowest end at z = " +
                                          std::to_string(bottom_z(m) + pos.z()) + " m)"});
      if (bottom_z(m) + pos.z() < -depth)
        out.push_back({b, i, "end_b", "member '" + m.name + "' reaches below the seabed (z = " +
                                          std::to_string(bottom_z(m) + pos.z()) + " m, depth " + std::to_string(depth) + " m)"});
    }
    for (size_t i = 0; i < ms.size(); ++i) {
      if (!buoyant(ms[i])) continue;
      for (size_t j = i + 1; j < ms.size(); ++j) {
        if (!buoyant(ms[j])) continue;
        const auto &p = ms[i], &q = ms[j];
        const double tol = 1e-6 * (1.0 + std::max((p.end_b - p.end_a).norm(), (q.end_b - q.end_a).norm()));
        bool overlap = false;
        if (classify_member(p) == MemberRole::kColumn && classify_member(q) == MemberRole::kColumn) {
          const double dxy = (p.end_a - q.end_a).head<2>().norm();
          const double zo = std::min(top_z(p), top_z(q)) - std::max(bottom_z(p), bottom_z(q));
          overlap = dxy < 0.5 * (p.diameter + q.diameter) - tol && zo > tol;
        } else {
          for (int s = 1; s < 40 && !overlap; ++s) {
            const double f = s / 40.0;
            overlap = inside(q, p.end_a + f * (p.end_b - p.end_a), tol) || inside(p, q.end_a + f * (q.end_b - q.end_a), tol);
          }
        }
        if (overlap)
          out.push_back({b, j, "end_a", "member '" + q.name + "' overlaps member '" + p.name +
                                            "' (their solids intersect; let members meet at faces)"});
      }
    }
  }
  return out;
}

namespace {

/// One body prepared for the generator: the strip model of everything except the column
/// MacCamy-Fuchs loads, and the columns.
struct PreparedBody {
  std::vector<VerticalColumn> columns;
  MorisonBody strips;   ///< excitation (column strips reduced to one: they carry no normal inertia)
  MorisonBody mass;     ///< added mass (full strip resolution)
  MorisonBody statics;
  std::vector<Vec3> load_points;  ///< horizontal extent (for the heading count)
  double span = 0.0;              ///< largest horizontal distance between load points [m]
};

PreparedBody prepare(const HullBody& hb, const HullOptions& o, std::vector<MemberRole>& roles) {
  std::vector<MorisonMember> strip_members, mass_members, static_members;
  std::vector<VerticalColumn> columns;
  std::vector<Vec3> pts;
  for (const auto& m0 : hb.members) {
    const MemberRole role = classify_member(m0);
    roles.push_back(role);
    if (role == MemberRole::kIgnored) continue;
    MorisonMember m = m0;
    m.cd = m.axial_cd = m.plate_cd = 0.0;  // drag stays with the Morison model of the analysis case
    m.elements = std::clamp(static_cast<int>(std::ceil((m0.end_b - m0.end_a).norm() / 1.5)), std::max(m0.elements, 20), 400);
    if (role == MemberRole::kColumn) {
      static_members.push_back(m0);
      const Vec3 top = m.end_a.z() > m.end_b.z() ? m.end_a : m.end_b;
      const Vec3 bot = m.end_a.z() > m.end_b.z() ? m.end_b : m.end_a;
      const Vec3 c = hb.position + bot;
      columns.push_back({c.x(), c.y(), 0.5 * m.diameter, c.z(), hb.position.z() + top.z()});
      pts.push_back(c);
      const bool plate_at_bottom = m0.plate_area > 0 && m0.end_b.z() < m0.end_a.z();
      m.end_a = top;
      m.end_b = bot;
      m.ca = 1.0;
      m.cm = 0.0;  // horizontal excitation from MacCamy-Fuchs instead of the strips
      m.axial_ca = 0.0;
      if (!plate_at_bottom) {  // the bottom disc (an end plate of the member replaces it)
        const double di = m0.inner_diameter;
        m.plate_area = 0.25 * kPi * (m0.diameter * m0.diameter - di * di);
        m.plate_ca = kColumnBottomCa;
      }
      if (m0.plate_area > 0 && !plate_at_bottom) {  // the member's own plate sits on its upper end
        MorisonMember p;
        p.name = m0.name + "_plate";
        p.end_a = top + Vec3(0, 0, 1e-3);
        p.end_b = top;
        p.diameter = m0.diameter;
        p.plate_area = m0.plate_area;
        p.plate_ca = m0.plate_ca > 0 ? m0.plate_ca : kPlateCa;
        p.elements = 1;
        strip_members.push_back(p);
        mass_members.push_back(p);
      } else if (plate_at_bottom && !(m.plate_ca > 0)) {
        m.plate_ca = kPlateCa;
      }
      mass_members.push_back(m);
      m.elements = 1;
      strip_members.push_back(m);
      continue;
    } else if (role == MemberRole::kHull) {
      static_members.push_back(m0);
      m.ca = section_ca(m0);
      m.cm = 1.0 + m.ca;
      m.axial_ca = 0.0;
      if (m.plate_area > 0 && !(m.plate_ca > 0)) m.plate_ca = kPlateCa;
      strip_members.push_back(m);
      mass_members.push_back(m);
      pts.push_back(hb.position + m.end_a);
      pts.push_back(hb.position + m.end_b);
    } else {  // plate only
      m.ca = m.cm = 0.0;
      m.axial_ca = 0.0;
      m.buoyancy = false;
      if (!(m.plate_ca > 0)) m.plate_ca = kPlateCa;
      m.elements = 1;
      strip_members.push_back(m);
      mass_members.push_back(m);
      pts.push_back(hb.position + m.end_b);
    }
  }
  Water w{o.rho, o.g, o.depth};
  PreparedBody p{columns, MorisonBody(strip_members, w, hb.position, Mat3::Identity()),
                 MorisonBody(mass_members, w, hb.position, Mat3::Identity()), MorisonBody(static_members, w, hb.position, Mat3::Identity()), pts, 0.0};
  for (const auto& a : pts)
    for (const auto& b : pts) p.span = std::max(p.span, (a - b).head<2>().norm());
  for (const auto& c : columns) p.span = std::max(p.span, 2.0 * c.radius);
  return p;
}

std::vector<ColumnWave> column_waves(const PreparedBody& p, const Vec3& ref, double omega, const HullOptions& o) {
  std::vector<ColumnWave> w;
  for (const auto& c : p.columns) w.push_back(column_wave(c, ref.z(), omega, o.depth, o.rho, o.g));
  return w;
}

CVec6 body_excitation(const PreparedBody& p, const std::vector<ColumnWave>& cw, const Vec3& ref, double omega,
                      double beta) {
  CVec6 x = p.strips.inertia_excitation(omega, beta);
  for (size_t c = 0; c < p.columns.size(); ++c) x += maccamy_fuchs_excitation(p.columns[c], cw[c], ref, beta);
  return x;
}

void check_finite(const MatX& m, const char* what, double omega) {
  if (!m.allFinite()) throw NumericalError(std::string("coral-hydro: non-finite ") + what + " at omega = " + std::to_string(omega));
}

}  // namespace

GeneratedHull generate_hull(const std::vector<HullBody>& bodies, const HullOptions& o) {
  if (bodies.empty()) throw std::invalid_argument("generate_hull: no bodies");
  if (o.omega.size() < 2) throw std::invalid_argument("generate_hull: need at least 2 output frequencies");
  for (size_t k = 0; k < o.omega.size(); ++k)
    if (!(o.omega[k] > 0) || (k > 0 && !(o.omega[k] > o.omega[k - 1])))
      throw std::invalid_argument("generate_hull: output frequencies must be > 0 and ascending");
  if (o.headings_deg.empty()) throw std::invalid_argument("generate_hull: no output headings");
  const auto issues = check_hull(bodies, o.depth);
  if (!issues.empty()) throw std::invalid_argument(issues.front().message);

  GeneratedHull g;
  const size_t nb = bodies.size(), nd = 6 * nb;
  std::vector<PreparedBody> prep;
  g.roles.resize(nb);
  for (size_t b = 0; b < nb; ++b) prep.push_back(prepare(bodies[b], o, g.roles[b]));

  // internal grid: the output grid plus an extension to omega_top with the output's mean step
  const double w_top = o.omega_top > 0 ? o.omega_top : std::max(3.0 * o.omega.back(), 5.0);
  std::vector<double>& wi = g.internal_omega;
  wi = o.omega;
  const double step = std::max((o.omega.back() - o.omega.front()) / (o.omega.size() - 1), 0.05);
  for (double w = o.omega.back() + step; w <= w_top + 1e-12; w += step) wi.push_back(w);
  // the database holds the whole internal grid, so that A and B are a Kramers-Kronig pair on its own data
  const std::vector<double>& wo = wi;

  MatX a_inf = MatX::Zero(nd, nd), c = MatX::Zero(nd, nd);
  for (size_t b = 0; b < nb; ++b) {
    a_inf.block<6, 6>(6 * b, 6 * b) = prep[b].mass.added_mass();
    c.block<6, 6>(6 * b, 6 * b) = prep[b].statics.hydrostatics().stiffness;
  }

  // damping by Haskind on a resolving heading grid, per body
  std::vector<MatX> b_int(wi.size(), MatX::Zero(nd, nd));
  g.haskind_headings.assign(wi.size(), 0);
  for (size_t k = 0; k < wi.size(); ++k) {
    const double kw = env::wave_number(wi[k], o.depth, o.g);
    for (size_t b = 0; b < nb; ++b) {
      const size_t nh = 4 * static_cast<size_t>(std::ceil((kw * prep[b].span + 12.0) / 4.0));
      g.haskind_headings[k] = std::max(g.haskind_headings[k], nh);
      HeadingSamples s;
      const auto cw = column_waves(prep[b], bodies[b].position, wi[k], o);
      for (size_t h = 0; h < nh; ++h) {
        const double beta = 360.0 * h / nh;
        s.headings_deg.push_back(beta);
        s.x.push_back(body_excitation(prep[b], cw, bodies[b].position, wi[k], beta * kPi / 180.0));
      }
      b_int[k].block<6, 6>(6 * b, 6 * b) = haskind_factor(wi[k], o.depth, o.rho, o.g) * heading_integral(s);
    }
    check_finite(b_int[k], "damping", wi[k]);
  }
  // values below 1e-10 of a pair's scale (exponentially small heave damping of deep hulls) are set to
  // zero: they carry no physics and would make a power-law tail fit of B overflow
  {
    VecX peak = VecX::Zero(nd);
    for (const auto& m : b_int) peak = peak.cwiseMax(m.diagonal().cwiseAbs());
    for (auto& m : b_int)
      for (Eigen::Index i = 0; i < m.rows(); ++i)
        for (Eigen::Index j = 0; j < m.cols(); ++j)
          if (std::abs(m(i, j)) < 1e-10 * std::sqrt(peak(i) * peak(j))) m(i, j) = 0.0;
  }
  // the strip and plate coefficients are double-body (rigid free surface) values, i.e. the omega -> 0
  // limit: they anchor A(0), and A(inf) = A(0) - [A(0) - A(inf)]_KK
  const MatX a_strip = a_inf;
  {
    const CausalAddedMass shift = causal_added_mass(wi, b_int, MatX::Zero(nd, nd), {wi.front()});
    a_inf = a_strip - shift.a_zero;
  }
  const CausalAddedMass am = causal_added_mass(wi, b_int, a_inf, wo);
  g.kernel_length = am.kernel_length;
  const std::vector<MatX>& b_out = b_int;

  // excitation and mean drift on the output grid
  HeadingTable x;
  x.omega = wo;
  x.headings_deg = o.headings_deg;
  x.present = io::MaskVecX::Constant(nd, true);
  MeanDrift d;
  d.method = DriftMethod::kPressure;
  d.omega = wo;
  d.present = io::MaskVecX::Constant(nd, true);
  d.present_alt = io::MaskVecX::Constant(nd, false);
  std::vector<std::vector<std::vector<ColumnWave>>> cws(wo.size());  // [omega][body][column]
  for (size_t k = 0; k < wo.size(); ++k)
    for (size_t b = 0; b < nb; ++b) cws[k].push_back(column_waves(prep[b], bodies[b].position, wo[k], o));
  for (double beta : o.headings_deg) {
    std::vector<CVecX> row, drow;
    const double br = beta * kPi / 180.0;
    for (size_t k = 0; k < wo.size(); ++k) {
      const double w = wo[k];
      CVecX v = CVecX::Zero(nd), f = CVecX::Zero(nd);
      for (size_t b = 0; b < nb; ++b) {
        v.segment<6>(6 * b) = body_excitation(prep[b], cws[k][b], bodies[b].position, w, br);
        Vec6 fd = Vec6::Zero();
        for (size_t c = 0; c < prep[b].columns.size(); ++c)
          fd += maccamy_fuchs_mean_drift(prep[b].columns[c], cws[k][b][c], bodies[b].position, br);
        f.segment<6>(6 * b) = fd.cast<Complex>();
      }
      if (!v.allFinite() || !f.allFinite()) throw NumericalError("coral-hydro: non-finite excitation at omega = " + std::to_string(w));
      row.push_back(v);
      drow.push_back(f);
    }
    x.values.push_back(row);
    d.headings_deg.push_back({beta, beta});
    d.force.push_back(drow);
    d.alt.push_back(std::vector<CVecX>(wo.size(), CVecX::Zero(nd)));
  }

  g.db.set_source("coral-hydro");
  g.db.set_radiation(wo, am.a, b_out);
  g.db.set_a_zero(a_strip);
  g.db.set_a_infinite(a_inf);
  g.db.set_excitation(std::move(x));
  g.db.set_hydrostatics(c);
  g.db.set_mean_drift(std::move(d));

  g.notes.push_back("no hydrodynamic interaction between members or bodies (no shielding, trapping or coupling)");
  g.notes.push_back("heave, roll and pitch mean drift are zero: the MacCamy-Fuchs far-field result gives none");
  g.notes.push_back("hydrostatics without the weight term (buoyancy and waterplane only)");
  g.notes.push_back("internal grid for Haskind/Kramers-Kronig up to " + std::to_string(w_top) + " rad/s");
  return g;
}

}  // namespace coral::hydro
