#include "coral/lines/line_model.hpp"

#include <algorithm>
#include <cmath>

#include "coral/core/text.hpp"

namespace coral::lines {

Vec3 Seabed::normal() const {
  const double t = std::tan(slope_rad);
  return Vec3(-t * std::cos(slope_heading_rad), -t * std::sin(slope_heading_rad), 1.0).normalized();
}

double Seabed::penetration(const Vec3& p) const {
  // Plane through (0, 0, -depth) with normal n: penetration = -(p - p0) . n.
  return -(p - Vec3(0.0, 0.0, -depth)).dot(normal());
}

Vec3 Current::velocity(double z, Vec3* dvdz) const {
  const Vec3 e(std::cos(heading_rad), std::sin(heading_rad), 0.0);
  double slope = 0.0;
  const double u = speed_at(z, &slope);
  if (dvdz) *dvdz = slope * e;
  return u * e;
}

double Current::speed_at(double z, double* slope) const {
  if (slope) *slope = 0.0;
  if (depth.empty()) return 0.0;
  const double d = -z;  // depth below the mean water level; above it (d < 0) the surface value
  if (d <= depth.front()) return speed.front();
  if (d >= depth.back()) return speed.back();
  const auto it = std::upper_bound(depth.begin(), depth.end(), d);
  const size_t j = static_cast<size_t>(it - depth.begin());
  const double d0 = depth[j - 1], d1 = depth[j];
  const double dudd = (speed[j] - speed[j - 1]) / (d1 - d0);  // dU/dd
  if (slope) *slope = -dudd;                                   // d/dz = −d/dd
  return speed[j - 1] + dudd * (d - d0);
}

double Attachment::vertical_force(double rho, double g, double z) const {
  if (net_force) return *net_force;
  return -mass * g + (z < 0.0 ? rho * g * volume : 0.0);
}

namespace {
[[noreturn]] void fail(const LineModel& m, const std::string& msg) {
  throw InputError(m.where, "line '" + m.name + "': " + msg);
}
}  // namespace

void LineModel::build() {
  if (segments.empty()) fail(*this, "has no segments");
  if (types.empty()) fail(*this, "has no line types");
  for (const LineType& t : types) {
    if (!(t.ea > 0.0)) fail(*this, "line type '" + t.name + "': EA must be > 0 (got " + format_number(t.ea) + " N)");
    if (t.ei < 0.0) fail(*this, "line type '" + t.name + "': EI must be >= 0");
    if (!(t.diameter > 0.0)) fail(*this, "line type '" + t.name + "': diameter must be > 0");
    if (t.internal_diameter < 0.0 || t.internal_diameter >= t.diameter)
      fail(*this, "line type '" + t.name + "': internal diameter must be >= 0 and smaller than the diameter");
  }
  elements_.clear();
  double s = 0.0;
  for (size_t k = 0; k < segments.size(); ++k) {
    const LineSegment& g = segments[k];
    if (g.type < 0 || g.type >= static_cast<int>(types.size())) fail(*this, "segment " + std::to_string(k) + " has no type");
    if (!(g.length > 0.0)) fail(*this, "segment " + std::to_string(k) + ": length must be > 0");
    if (g.elements < 1) fail(*this, "segment " + std::to_string(k) + ": elements must be >= 1");
    const double le = g.length / g.elements;
    for (int e = 0; e < g.elements; ++e) {
      elements_.push_back({g.type, s, le});
      s += le;
    }
  }
  total_length_ = s;
  if (end_a.kind == LineEnd::Kind::kFree && end_b.kind == LineEnd::Kind::kFree)
    fail(*this, "both ends are free (the line has no support)");
  for (LineEnd* end : {&end_a, &end_b}) {
    if (end->kind == LineEnd::Kind::kClamped) {
      if (!(end->direction.norm() > 0.0)) fail(*this, end->label + " end: clamped direction must be non-zero");
      end->direction.normalize();
    }
    if (!(end->flex_stiffness >= 0.0) || !std::isfinite(end->flex_stiffness))
      fail(*this, end->label + " end: flex-joint stiffness must be finite and >= 0 N m/rad");
    if (end->flex_stiffness > 0.0) {
      if (end->kind != LineEnd::Kind::kPinned) fail(*this, end->label + " end: a flex joint needs a pinned end");
      if (!(end->direction.norm() > 0.0)) fail(*this, end->label + " end: flex-joint direction must be non-zero");
      end->direction.normalize();
    }
  }
  for (const Attachment& a : attachments)
    if (a.s < 0.0 || a.s > total_length_ * (1.0 + 1e-12))
      fail(*this, "attachment at s = " + format_number(a.s) + " m is outside the line (length " +
                      format_number(total_length_) + " m)");
  if (seabed.enabled) {
    if (seabed.stiffness < 0.0) fail(*this, "seabed stiffness must be >= 0");
    const double tol = 1e-6 * std::max(1.0, seabed.depth);
    for (const LineEnd* end : {&end_a, &end_b})
      if (end->kind != LineEnd::Kind::kFree && seabed.penetration(end->position) > tol)
        fail(*this, end->label + " end at z = " + format_number(end->position.z()) + " m is " +
                        format_number(seabed.penetration(end->position)) + " m below the seabed");
  }
}

double LineModel::node_s(int i) const {
  if (i >= element_count()) return total_length_;
  return elements_[static_cast<size_t>(i)].s0;
}

int LineModel::locate(double s, double* xi) const {
  int e = 0;
  const int n = element_count();
  // Binary search on s0.
  int lo = 0, hi = n - 1;
  while (lo < hi) {
    const int mid = (lo + hi + 1) / 2;
    if (elements_[static_cast<size_t>(mid)].s0 <= s) lo = mid; else hi = mid - 1;
  }
  e = lo;
  const LineElement& el = elements_[static_cast<size_t>(e)];
  *xi = std::clamp((s - el.s0) / el.length, 0.0, 1.0);
  return e;
}

}  // namespace coral::lines
