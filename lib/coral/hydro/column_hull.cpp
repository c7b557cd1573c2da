#include "coral/hydro/column_hull.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "coral/core/error.hpp"
#include "coral/env/airy.hpp"
#include "coral/hydro/haskind.hpp"
#include "coral/hydro/maccamy_fuchs.hpp"
#include "coral/hydro/truncated_cylinder.hpp"

namespace coral::hydro {

std::string to_string(MemberRole r) {
  switch (r) {
    case MemberRole::kColumn: return "column";
    case MemberRole::kShortColumn: return "short_column";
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

std::vector<MemberRole> member_roles(const std::vector<MorisonMember>& ms, const Vec3& pos) {
  std::vector<MemberRole> roles;
  for (const auto& m : ms) roles.push_back(classify_member(m));
  for (size_t i = 0; i < ms.size(); ++i) {
    const auto& m = ms[i];
    if (roles[i] != MemberRole::kColumn || m.plate_area > 0) continue;
    const double zb = bottom_z(m) + pos.z(), zt = top_z(m) + pos.z();
    if (!(zt >= 0.0) || !(-zb <= m.diameter)) continue;
    const Vec3 bot = m.end_a.z() < m.end_b.z() ? m.end_a : m.end_b;
    const double tol = 1e-6 * (1.0 + m.diameter + (m.end_b - m.end_a).norm());
    bool attached = false;
    for (size_t j = 0; j < ms.size() && !attached; ++j) {
      if (j == i || roles[j] == MemberRole::kIgnored) continue;
      for (const Vec3& e : {ms[j].end_a, ms[j].end_b})
        attached = attached || (std::abs(e.z() - bot.z()) < tol + 0.5 * std::max(ms[j].height, 0.0) &&
                                (e - bot).head<2>().norm() < 0.5 * m.diameter + tol);
    }
    if (!attached) roles[i] = MemberRole::kShortColumn;
  }
  return roles;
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
struct ShortColumn {
  double x = 0.0, y = 0.0;  ///< axis, inertial [m]
  TruncatedCylinder cyl;
};

struct PreparedBody {
  std::vector<VerticalColumn> columns;
  std::vector<ShortColumn> short_columns;
  MorisonBody strips;   ///< excitation (column strips reduced to one: they carry no normal inertia)
  MorisonBody mass;     ///< added mass (full strip resolution)
  MorisonBody statics;
  std::vector<Vec3> load_points;  ///< horizontal extent (for the heading count)
  double span = 0.0;              ///< largest horizontal distance between load points [m]
};

/// Shielding by an enclosing ring: a column that passes through the hole (inner diameter) of a
/// surface-piercing column of any body with a narrow gap ((d_i - D)/2 <= 0.05 D) carries no
/// horizontal wave load or added mass over the ring's draft: the thin annulus of water between
/// them cannot flow round the column, so its pressure is uniform round the circumference. Returns
/// per body and member the z (inertial) above which the member is shielded (+inf: not shielded).
std::vector<std::vector<double>> shield_levels(const std::vector<HullBody>& bodies, std::vector<std::string>& notes) {
  constexpr double kFree = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> out;
  for (const auto& hb : bodies) out.emplace_back(hb.members.size(), kFree);
  for (size_t b = 0; b < bodies.size(); ++b)
    for (size_t i = 0; i < bodies[b].members.size(); ++i) {
      const auto& m = bodies[b].members[i];
      if (classify_member(m) != MemberRole::kColumn) continue;
      const Vec3 pm = bodies[b].position + m.end_a;
      const double zb = bottom_z(m) + bodies[b].position.z();
      for (size_t rb = 0; rb < bodies.size(); ++rb)
        for (size_t j = 0; j < bodies[rb].members.size(); ++j) {
          const auto& r = bodies[rb].members[j];
          if ((rb == b && j == i) || classify_member(r) != MemberRole::kColumn || !(r.inner_diameter > 0)) continue;
          const Vec3 pr = bodies[rb].position + r.end_a;
          const double off = (pm - pr).head<2>().norm();
          const double gap = 0.5 * (r.inner_diameter - m.diameter) - off;
          const double rz_top = top_z(r) + bodies[rb].position.z(), rz_bot = bottom_z(r) + bodies[rb].position.z();
          if (gap < -1e-9 || gap > 0.05 * m.diameter || rz_top < 0.0 || !(rz_bot > zb)) continue;
          if (rz_bot < out[b][i]) {
            out[b][i] = rz_bot;
            notes.push_back("column '" + m.name + "' of body '" + bodies[b].name + "' passes through '" + r.name + "' of body '" +
                            bodies[rb].name + "' (gap " + std::to_string(gap) + " m): no horizontal wave load or added mass above z = " +
                            std::to_string(rz_bot) + " m (shielded)");
          }
        }
    }
  return out;
}

PreparedBody prepare(const HullBody& hb, const HullOptions& o, std::vector<MemberRole>& roles, const std::vector<double>& shield) {
  std::vector<MorisonMember> strip_members, mass_members, static_members;
  std::vector<VerticalColumn> columns;
  std::vector<ShortColumn> shorts;
  std::vector<Vec3> pts;
  const std::vector<MemberRole> body_roles = member_roles(hb.members, hb.position);
  for (size_t mi = 0; mi < hb.members.size(); ++mi) {
    const MorisonMember& m0 = hb.members[mi];
    const MemberRole role = body_roles[mi];
    roles.push_back(role);
    if (role == MemberRole::kIgnored) continue;
    if (role == MemberRole::kShortColumn) {
      static_members.push_back(m0);
      const Vec3 c = hb.position + (m0.end_a.z() < m0.end_b.z() ? m0.end_a : m0.end_b);
      ShortColumn sc;
      sc.x = c.x();
      sc.y = c.y();
      sc.cyl.radius = 0.5 * m0.diameter;
      sc.cyl.draft = -c.z();
      if (m0.inner_diameter > 0) sc.cyl.heave_radius = std::sqrt(0.25 * (m0.diameter * m0.diameter - m0.inner_diameter * m0.inner_diameter));
      shorts.push_back(sc);
      pts.push_back(c);
      continue;
    }
    MorisonMember m = m0;
    m.cd = m.axial_cd = m.plate_cd = 0.0;  // drag stays with the Morison model of the analysis case
    m.elements = std::clamp(static_cast<int>(std::ceil((m0.end_b - m0.end_a).norm() / 1.5)), std::max(m0.elements, 20), 400);
    if (role == MemberRole::kColumn) {
      static_members.push_back(m0);
      const Vec3 top = m.end_a.z() > m.end_b.z() ? m.end_a : m.end_b;
      const Vec3 bot = m.end_a.z() > m.end_b.z() ? m.end_b : m.end_a;
      const Vec3 c = hb.position + bot;
      const double z_exposed = std::min(hb.position.z() + top.z(), shield[mi]);  // shielded above (shield_levels)
      columns.push_back({c.x(), c.y(), 0.5 * m.diameter, c.z(), z_exposed});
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
      MorisonMember mm = m;  // horizontal added mass over the exposed length only
      if (z_exposed < hb.position.z() + top.z()) mm.end_a.z() = z_exposed - hb.position.z();
      mass_members.push_back(mm);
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
  PreparedBody p{columns, shorts, MorisonBody(strip_members, w, hb.position, Mat3::Identity()),
                 MorisonBody(mass_members, w, hb.position, Mat3::Identity()), MorisonBody(static_members, w, hb.position, Mat3::Identity()), pts, 0.0};
  for (const auto& a : pts)
    for (const auto& b : pts) p.span = std::max(p.span, (a - b).head<2>().norm());
  for (const auto& c : columns) p.span = std::max(p.span, 2.0 * c.radius);
  for (const auto& c : shorts) p.span = std::max(p.span, 2.0 * c.cyl.radius);
  return p;
}

/// Rigid transfer of a 6x6 added-mass/damping matrix given about point c to point p: H^T A H with
/// u_c = u_p + theta x (c - p).
Mat6 transfer(const Mat6& a, const Vec3& c_minus_p) {
  Mat6 hm = Mat6::Identity();
  const Vec3& d = c_minus_p;
  Mat3 s;
  s << 0, -d.z(), d.y(), d.z(), 0, -d.x(), -d.y(), d.x(), 0;
  hm.block<3, 3>(0, 3) = -s;
  return hm.transpose() * a * hm;
}

/// 6x6 matrices of a short column about its axis point at the reference z (local symmetric form).
Mat6 short_column_matrix(double m11, double m15, double m55, double m33) {
  Mat6 a = Mat6::Zero();
  a(0, 0) = a(1, 1) = m11;
  a(2, 2) = m33;
  a(3, 3) = a(4, 4) = m55;
  a(0, 4) = a(4, 0) = m15;
  a(1, 3) = a(3, 1) = -m15;
  return a;
}

/// The heading-independent column solutions of one body at one frequency.
struct BodyWaves {
  std::vector<ColumnWave> cw;                     ///< MacCamy-Fuchs columns
  std::vector<TruncatedCylinderCoefficients> sc;  ///< short columns
  double k = 0.0;                                 ///< wave number [rad/m]
};

BodyWaves column_waves(const PreparedBody& p, const Vec3& ref, double omega, const HullOptions& o) {
  BodyWaves w;
  w.k = env::wave_number(omega, o.depth, o.g);
  for (const auto& c : p.columns) w.cw.push_back(column_wave(c, ref.z(), omega, o.depth, o.rho, o.g));
  for (const auto& c : p.short_columns) w.sc.push_back(solve_truncated_cylinder(c.cyl, omega, o.depth, o.rho, o.g, ref.z()));
  return w;
}

CVec6 body_excitation(const PreparedBody& p, const BodyWaves& w, const Vec3& ref, double omega, double beta) {
  CVec6 x = p.strips.inertia_excitation(omega, beta);
  for (size_t c = 0; c < p.columns.size(); ++c) x += maccamy_fuchs_excitation(p.columns[c], w.cw[c], ref, beta);
  const double cb = std::cos(beta), sb = std::sin(beta);
  for (size_t c = 0; c < p.short_columns.size(); ++c) {
    const auto& sc = p.short_columns[c];
    const auto& r = w.sc[c];
    const Complex ph = std::exp(Complex(0.0, -w.k * (sc.x * cb + sc.y * sb)));
    Eigen::Vector3cd f(r.x1 * cb, r.x1 * sb, r.x3), mom(-r.x5 * sb, r.x5 * cb, Complex(0, 0));
    const Vec3 d(sc.x - ref.x(), sc.y - ref.y(), 0.0);
    mom += d.cast<Complex>().cross(f);
    x.head<3>() += ph * f;
    x.tail<3>() += ph * mom;
  }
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
  const auto shields = shield_levels(bodies, g.notes);
  for (size_t b = 0; b < nb; ++b) prep.push_back(prepare(bodies[b], o, g.roles[b], shields[b]));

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

  // column solutions per frequency and body (MacCamy-Fuchs, short columns)
  std::vector<std::vector<BodyWaves>> waves(wi.size());  // [omega][body]
  bool any_short = false;
  for (size_t k = 0; k < wi.size(); ++k)
    for (size_t b = 0; b < nb; ++b) {
      waves[k].push_back(column_waves(prep[b], bodies[b].position, wi[k], o));
      any_short = any_short || !prep[b].short_columns.empty();
    }
  // short columns: their own radiation damping (for the A(0) anchor below) and A(inf) from phi = 0
  std::vector<MatX> b_short(wi.size(), MatX::Zero(nd, nd));
  MatX a_short_inf = MatX::Zero(nd, nd);
  for (size_t b = 0; b < nb; ++b)
    for (size_t c = 0; c < prep[b].short_columns.size(); ++c) {
      const auto& sc = prep[b].short_columns[c];
      const Vec3& ref = bodies[b].position;
      const Vec3 arm(sc.x - ref.x(), sc.y - ref.y(), 0.0);
      const auto ai = truncated_cylinder_infinite_frequency(sc.cyl, o.depth, o.rho, ref.z());
      a_short_inf.block<6, 6>(6 * b, 6 * b) += transfer(short_column_matrix(ai.a11, ai.a15, ai.a55, ai.a33), arm);
      for (size_t k = 0; k < wi.size(); ++k) {
        const auto& r = waves[k][b].sc[c];
        b_short[k].block<6, 6>(6 * b, 6 * b) += transfer(short_column_matrix(r.b11, r.b15, r.b55, r.b33), arm);
      }
      g.notes.push_back("body '" + bodies[b].name + "': short column (draft " + std::to_string(sc.cyl.draft) +
                        " m <= diameter) by the truncated-cylinder eigenfunction solution, " + std::to_string(ai.modes) +
                        "+ modes; its mean drift is not computed (zero)");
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
      const BodyWaves& cw = waves[k][b];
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
  // limit: they anchor A(0), and A(inf) = A(0) - [A(0) - A(inf)]_KK. A short column's exact limit is
  // A(inf) (phi = 0); its A(0) anchor is A(inf) + [A(0) - A(inf)]_KK of its own damping.
  if (any_short) {
    const CausalAddedMass own = causal_added_mass(wi, b_short, MatX::Zero(nd, nd), {wi.front()});
    a_inf += a_short_inf + own.a_zero;
  }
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
  const std::vector<std::vector<BodyWaves>>& cws = waves;  // the output grid is the internal grid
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
          fd += maccamy_fuchs_mean_drift(prep[b].columns[c], cws[k][b].cw[c], bodies[b].position, br);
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
  // displaced volume and centre of buoyancy per body, as a WAMIT .mmx carries them (VOLX = VOLY = VOLZ [m^3],
  // centre relative to the body reference point [m]; ULEN 1): readers take the buoyancy at rest from there
  io::WamitMmx mmx;
  mmx.gravity = o.g;
  mmx.length_scale = 1.0;
  mmx.nbody = nb;
  mmx.bodies.resize(nb);
  for (size_t b = 0; b < nb; ++b) {
    const MemberHydrostatics& h = prep[b].statics.hydrostatics();
    mmx.bodies[b].volumes = Vec3::Constant(h.volume);
    mmx.bodies[b].cob = h.centre_of_buoyancy;
  }
  g.db.set_mmx(std::move(mmx));

  g.notes.push_back("no hydrodynamic interaction between members or bodies (no shielding, trapping or coupling)");
  g.notes.push_back("heave, roll and pitch mean drift are zero: the MacCamy-Fuchs far-field result gives none");
  g.notes.push_back("hydrostatics without the weight term (buoyancy and waterplane only); displaced volume and centre of "
                    "buoyancy in the .mmx");
  g.notes.push_back("internal grid for Haskind/Kramers-Kronig up to " + std::to_string(w_top) + " rad/s");
  return g;
}

}  // namespace coral::hydro
