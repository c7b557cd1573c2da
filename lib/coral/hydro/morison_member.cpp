#include "coral/hydro/morison_member.hpp"

#include <algorithm>
#include <cmath>

#include "coral/core/rotation.hpp"
#include "coral/env/airy.hpp"

namespace coral::hydro {

std::string to_string(MemberLoads l) { return l == MemberLoads::kFull ? "full" : "drag"; }

double MorisonMember::section_area() const {
  return diameter > 0 ? 0.25 * kPi * diameter * diameter : width * height;
}
double MorisonMember::displaced_area() const {
  return section_area() - 0.25 * kPi * inner_diameter * inner_diameter;
}
double MorisonMember::perimeter() const { return diameter > 0 ? kPi * diameter : 2.0 * (width + height); }
std::pair<double, double> MorisonMember::drag_widths() const {
  // flow along e1 meets the face whose size is the extent along e2 (height), and vice versa
  return diameter > 0 ? std::pair{diameter, diameter} : std::pair{height, width};
}
double MorisonMember::plate_volume() const {
  if (plate_area <= 0) return 0.0;
  const double r = std::sqrt(plate_area / kPi);
  return 4.0 / 3.0 * kPi * r * r * r;
}

Mat6 point_matrix_to_body(const Mat3& p, const Vec3& r) {
  const Eigen::Matrix<double, 3, 6> j = point_jacobian(r);
  return j.transpose() * p * j;
}

CVec6 point_force_to_body(const CVec3& f, const Vec3& r) {
  CVec6 g;
  g.head<3>() = f;
  // r x f as skew(r) f: Eigen's cross() conjugates its result for complex vectors
  g.tail<3>() = skew(r).cast<Complex>() * f;
  return g;
}

namespace {

/// Unit normal pair for a member axis (body frame): e1 is the normal closest to the
/// body x axis (body y axis for members along x); e2 = t x e1.
std::pair<Vec3, Vec3> member_normals(const Vec3& t) {
  Vec3 ref = std::abs(t.x()) < 0.99 ? Vec3::UnitX() : Vec3::UnitY();
  Vec3 e1 = (ref - ref.dot(t) * t).normalized();
  return {e1, t.cross(e1)};
}

/// Clips segment p0->p1 to z <= 0; returns false when entirely above water.
bool clip_submerged(Vec3& p0, Vec3& p1) {
  if (p0.z() > 0 && p1.z() > 0) return false;
  if (p0.z() > 0 || p1.z() > 0) {
    const double s = p0.z() / (p0.z() - p1.z());  // where z = 0
    Vec3 c = p0 + s * (p1 - p0);
    c.z() = 0.0;
    (p0.z() > 0 ? p0 : p1) = c;
  }
  return (p1 - p0).norm() > 1e-12;
}

}  // namespace

MorisonBody::MorisonBody(std::vector<MorisonMember> members, const Water& water, const Vec3& position,
                         const Mat3& rotation)
    : members_(std::move(members)), water_(water), position_(position) {
  discretise(rotation);
  compute_hydrostatics(rotation);
}

bool MorisonBody::has_drag() const {
  for (const auto& m : members_)
    if (m.cd > 0 || m.axial_cd > 0 || (m.plate_cd > 0 && m.plate_area > 0)) return true;
  return false;
}

void MorisonBody::discretise(const Mat3& rot) {
  const double rho = water_.rho;
  for (size_t k = 0; k < members_.size(); ++k) {
    const MorisonMember& m = members_[k];
    const Vec3 tb = (m.end_b - m.end_a).normalized();
    auto [e1b, e2b] = member_normals(tb);
    const Vec3 t = rot * tb, e1 = rot * e1b, e2 = rot * e2b;
    Vec3 p0 = position_ + rot * m.end_a, p1 = position_ + rot * m.end_b;
    const double full_length = (p1 - p0).norm();
    const bool full = m.loads == MemberLoads::kFull;
    const double area = m.section_area();
    auto [w1, w2] = m.drag_widths();
    Vec3 q0 = p0, q1 = p1;
    if (clip_submerged(q0, q1)) {
      const double len = (q1 - q0).norm();
      const int n = std::max(1, static_cast<int>(std::lround(m.elements * len / full_length)));
      for (int i = 0; i < n; ++i) {
        MorisonStrip s;
        s.member = static_cast<int>(k);
        s.x = q0 + (i + 0.5) / n * (q1 - q0);
        s.r = s.x - position_;
        s.t = t;
        s.e1 = e1;
        s.e2 = e2;
        s.dl = len / n;
        s.full = full;
        s.added_mass_normal = full ? rho * m.ca * area : 0.0;
        s.added_mass_axial = full ? rho * m.axial_ca * area : 0.0;
        s.inertia_normal = full ? rho * m.cm * area : 0.0;
        s.drag_e1 = 0.5 * rho * m.cd * w1;
        s.drag_e2 = 0.5 * rho * m.cd * w2;
        s.drag_axial = 0.5 * rho * m.axial_cd * m.perimeter();
        strips_.push_back(s);
        Mat3 p = s.added_mass_normal * (Mat3::Identity() - t * t.transpose()) + s.added_mass_axial * t * t.transpose();
        added_mass_ += point_matrix_to_body(p * s.dl, s.r);
      }
    }
    // end plate at end_b
    if (m.plate_area > 0 && p1.z() < 0) {
      MorisonPoint pt;
      pt.member = static_cast<int>(k);
      pt.x = p1;
      pt.r = p1 - position_;
      pt.t = t;
      pt.full = full;
      pt.added_mass = full ? rho * m.plate_ca * m.plate_volume() : 0.0;
      pt.drag = 0.5 * rho * m.plate_cd * m.plate_area;
      points_.push_back(pt);
      added_mass_ += point_matrix_to_body(pt.added_mass * t * t.transpose(), pt.r);
    }
    // end faces of buoyant members carry the incident (Froude–Krylov) pressure
    if (m.buoyancy && full) {
      for (int end = 0; end < 2; ++end) {
        const Vec3& p = end == 0 ? p0 : p1;
        if (p.z() >= 0) continue;
        MorisonPoint pt;
        pt.member = static_cast<int>(k);
        pt.x = p;
        pt.r = p - position_;
        pt.t = t;
        pt.pressure_area = m.displaced_area();
        pt.normal = end == 0 ? Vec3(-t) : t;
        points_.push_back(pt);
      }
    }
  }
}

void MorisonBody::compute_hydrostatics(const Mat3& rot) {
  MemberHydrostatics& h = hydrostatics_;
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;  // waterplane integrals about the reference point
  Vec3 moment = Vec3::Zero();
  for (const auto& m : members_) {
    if (!m.buoyancy) continue;
    Vec3 p0 = position_ + rot * m.end_a, p1 = position_ + rot * m.end_b;
    Vec3 q0 = p0, q1 = p1;
    if (!clip_submerged(q0, q1)) continue;
    const double vol = m.displaced_area() * (q1 - q0).norm();
    h.volume += vol;
    moment += vol * (0.5 * (q0 + q1) - position_);
    const bool piercing = (p0.z() > 0) != (p1.z() > 0);
    if (!piercing) continue;
    const Vec3 t = (p1 - p0).normalized();
    const double cos_t = std::abs(t.z());
    if (cos_t < 1e-6) continue;
    const Vec3 c = (p0.z() > 0 ? q0 : q1) - position_;  // waterline crossing, relative
    const double a = m.displaced_area() / cos_t;
    // in-plane second moments of the section about its centre (body-frame normals projected)
    auto [e1b, e2b] = member_normals((m.end_b - m.end_a).normalized());
    // section axes projected onto the waterplane along the member axis: a section point a e1 + b e2
    // lies at a e1h + b e2h in the waterplane (an ellipse for an inclined circular member)
    const Vec3 e1 = rot * e1b - (rot * e1b).z() / t.z() * t, e2 = rot * e2b - (rot * e2b).z() / t.z() * t;
    double i1, i2;  // second moments along e1 and e2 [m^4]
    if (m.diameter > 0) {
      i1 = i2 = kPi / 64.0 * (std::pow(m.diameter, 4) - std::pow(m.inner_diameter, 4));
    } else {
      i1 = m.height * std::pow(m.width, 3) / 12.0 - kPi / 64.0 * std::pow(m.inner_diameter, 4);
      i2 = m.width * std::pow(m.height, 3) / 12.0 - kPi / 64.0 * std::pow(m.inner_diameter, 4);
    }
    const Mat3 ii = (i1 * e1 * e1.transpose() + i2 * e2 * e2.transpose()) / cos_t;
    h.waterplane_area += a;
    sx += a * c.x();
    sy += a * c.y();
    sxx += a * c.x() * c.x() + ii(0, 0);
    syy += a * c.y() * c.y() + ii(1, 1);
    sxy += a * c.x() * c.y() + ii(0, 1);
  }
  if (h.volume > 0) h.centre_of_buoyancy = moment / h.volume;
  const double rg = water_.rho * water_.g;
  const Vec3& b = h.centre_of_buoyancy;
  Mat6& c = h.stiffness;
  c.setZero();
  c(2, 2) = rg * h.waterplane_area;
  c(2, 3) = c(3, 2) = rg * sy;
  c(2, 4) = c(4, 2) = -rg * sx;
  c(3, 3) = rg * (syy + h.volume * b.z());
  c(4, 4) = rg * (sxx + h.volume * b.z());
  c(3, 4) = c(4, 3) = -rg * sxy;
  c(3, 5) = -rg * h.volume * b.x();
  c(4, 5) = -rg * h.volume * b.y();
}

CVec6 MorisonBody::inertia_excitation(double omega, double beta) const {
  CVec6 f = CVec6::Zero();
  const env::AiryWave wave(omega, beta, water_.depth, water_.g, water_.rho);
  for (const auto& s : strips_) {
    if (!s.full) continue;
    const env::AiryKinematics k = wave.at(s.x);
    const CVec3 a = k.acceleration;
    const CVec3 at = s.t.cast<Complex>() * s.t.cast<Complex>().dot(a);  // dot() conjugates its first argument; t is real
    const CVec3 an = a - at;
    const CVec3 force = (s.inertia_normal * an + s.added_mass_axial * at) * s.dl;
    f += point_force_to_body(force, s.r);
  }
  for (const auto& p : points_) {
    if (!p.full) continue;
    const env::AiryKinematics k = wave.at(p.x);
    CVec3 force = CVec3::Zero();
    if (p.added_mass > 0) force += p.added_mass * p.t.cast<Complex>() * p.t.cast<Complex>().dot(k.acceleration);
    if (p.pressure_area > 0) force -= k.pressure * p.pressure_area * p.normal.cast<Complex>();
    f += point_force_to_body(force, p.r);
  }
  return f;
}

void MorisonBody::strip_velocities(double omega, double beta, std::vector<CVec3>& u) const {
  u.resize(strips_.size());
  const env::AiryWave wave(omega, beta, water_.depth, water_.g, water_.rho);
  for (size_t i = 0; i < strips_.size(); ++i) u[i] = wave.at(strips_[i].x).velocity;
}

void MorisonBody::point_velocities(double omega, double beta, std::vector<CVec3>& u) const {
  u.resize(points_.size());
  const env::AiryWave wave(omega, beta, water_.depth, water_.g, water_.rho);
  for (size_t i = 0; i < points_.size(); ++i) u[i] = wave.at(points_[i].x).velocity;
}

}  // namespace coral::hydro
