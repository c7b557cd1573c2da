/// Start shape for the static Newton iterations: the elastic catenary (Irvine 1981)
/// through the two ends with averaged weight and compliance, with the laid part on
/// the seabed when the lower end is on (or close to) it. Also the reachability check.
#include <cmath>

#include "coral/core/text.hpp"
#include "coral/lines/line_statics.hpp"

namespace coral::lines {

namespace {

struct Catenary {
  double w = 0.0, ea = 0.0, L = 0.0;   ///< [N/m], [N], [m]
  bool contact = false;                ///< lower end on the seabed
  /// Horizontal and vertical offsets of the upper end from the lower end for H, V (V: vertical
  /// force at the upper end), and the profile at arc length s from the lower end.
  void profile(double H, double V, double s, double* x, double* z, double* vs) const {
    const double laid = (contact && V < w * L) ? L - V / w : 0.0;
    if (laid > 0.0) {
      if (s <= laid) {
        *x = s * (1.0 + H / ea);
        *z = 0.0;
        *vs = 0.0;
        return;
      }
      const double sig = s - laid, v = w * sig;
      *x = laid * (1.0 + H / ea) + H / w * std::asinh(v / H) + H * sig / ea;
      *z = H / w * (std::sqrt(1.0 + (v / H) * (v / H)) - 1.0) + v * v / (2.0 * w * ea);
      *vs = v;
      return;
    }
    const double va = V - w * L, v = va + w * s;
    *x = H / w * (std::asinh(v / H) - std::asinh(va / H)) + H * s / ea;
    *z = H / w * (std::sqrt(1.0 + (v / H) * (v / H)) - std::sqrt(1.0 + (va / H) * (va / H))) +
         (v * v - va * va) / (2.0 * w * ea);
    *vs = v;
  }
  /// Solves for H, V with the upper end at (X, h). Newton on (ln H, V), finite-difference Jacobian.
  bool solve(double X, double h, double* H, double* V) const {
    const double chord = std::hypot(X, h);
    double lam0 = L > chord ? std::sqrt(std::max(3.0 * ((L * L - h * h) / (X * X) - 1.0), 1e-4)) : 0.2;
    lam0 = std::min(lam0, 50.0);
    double u = std::log(std::max(std::abs(w * X / (2.0 * lam0)), 1e-6 * ea)), v = 0.5 * w * (h / std::tanh(lam0) + L);
    auto F = [&](double uu, double vv, double* f0, double* f1) {
      double x, z, vs;
      profile(std::exp(uu), vv, L, &x, &z, &vs);
      *f0 = (x - X) / L;
      *f1 = (z - h) / L;
    };
    for (int it = 0; it < 200; ++it) {
      double f0, f1;
      F(u, v, &f0, &f1);
      if (!std::isfinite(f0) || !std::isfinite(f1)) return false;
      if (std::hypot(f0, f1) < 1e-12) {
        *H = std::exp(u);
        *V = v;
        return true;
      }
      const double du = 1e-7, dv = 1e-7 * std::max(std::abs(v), std::exp(u));
      double a0, a1, b0, b1;
      F(u + du, v, &a0, &a1);
      F(u, v + dv, &b0, &b1);
      const double j00 = (a0 - f0) / du, j10 = (a1 - f1) / du, j01 = (b0 - f0) / dv, j11 = (b1 - f1) / dv;
      const double det = j00 * j11 - j01 * j10;
      if (!(std::abs(det) > 0.0) || !std::isfinite(det)) return false;
      double su = -(j11 * f0 - j01 * f1) / det, sv = -(-j10 * f0 + j00 * f1) / det;
      const double lim = 1.0;  // at most a factor e on H per step
      if (std::abs(su) > lim) {
        sv *= lim / std::abs(su);
        su = std::copysign(lim, su);
      }
      u += su;
      v += sv;
    }
    return false;
  }
};

}  // namespace

void check_reachable(const LineModel& m) {
  if (m.end_a.kind == LineEnd::Kind::kFree || m.end_b.kind == LineEnd::Kind::kFree) return;
  const double chord = (m.end_b.position - m.end_a.position).norm();
  double tmax = 0.0;
  bool first = true;
  for (const LineSegment& g : m.segments) {
    const LineType& t = m.types[static_cast<size_t>(g.type)];
    const double tm = t.mbl > 0.0 ? t.mbl : 0.1 * t.ea;
    tmax = first ? tm : std::min(tmax, tm);
    first = false;
  }
  double stretch = 0.0;
  for (const LineSegment& g : m.segments) stretch += g.length * tmax / m.types[static_cast<size_t>(g.type)].ea;
  const double L = m.total_length();
  if (chord > L + stretch)
    throw InputError(m.where, "line '" + m.name + "' is too short to reach between its ends: chord " +
                                  format_number(chord, 6) + " m > unstretched length " + format_number(L, 6) +
                                  " m + stretch at " + format_number(tmax, 4) + " N (" + format_number(stretch, 4) +
                                  " m)");
}

VecX catenary_start(const LineModel& m, StretchLaw law, std::string* kind) {
  VecX y = VecX::Zero(m.unknown_count());
  const double g = m.environment.gravity, rho = m.environment.water_density;
  const double L = m.total_length();
  Catenary c;
  c.L = L;
  double compliance = 0.0, weight = 0.0;
  for (const LineElement& e : m.elements()) {
    const LineType& t = m.types[static_cast<size_t>(e.type)];
    compliance += e.length / t.ea;
    weight += e.length * t.wet_weight(rho, g);
  }
  c.ea = L / compliance;
  c.w = weight / L;
  // Lower end P, upper end Q.
  const bool a_low = m.end_a.position.z() <= m.end_b.position.z();
  const Vec3 P = a_low ? m.end_a.position : m.end_b.position;
  const Vec3 Q = a_low ? m.end_b.position : m.end_a.position;
  Vec3 dh = Q - P;
  dh.z() = 0.0;
  const double X = dh.norm(), h = Q.z() - P.z();
  c.contact = m.seabed.enabled && m.seabed.stiffness > 0.0 && m.seabed.penetration(P) > -0.02 * L;
  const bool free_end = m.end_a.kind == LineEnd::Kind::kFree || m.end_b.kind == LineEnd::Kind::kFree;
  if (free_end) {
    // Straight from the supported end: along its clamped direction, else hanging (w > 0) or floating up.
    const bool a_fixed = m.end_a.kind != LineEnd::Kind::kFree;
    const LineEnd& sup = a_fixed ? m.end_a : m.end_b;
    Vec3 dir = sup.kind == LineEnd::Kind::kClamped ? Vec3(sup.direction * (a_fixed ? 1.0 : -1.0))
                                                   : Vec3((c.w >= 0.0 ? -1.0 : 1.0) * Vec3::UnitZ());
    for (int i = 0; i < m.node_count(); ++i) {
      const double d = a_fixed ? m.node_s(i) : L - m.node_s(i);
      y.segment<3>(LineModel::r_index(i)) = sup.position + d * dir;
      y.segment<3>(LineModel::a_index(i)) = (a_fixed ? 1.0 : -1.0) * dir;
    }
    if (kind) *kind = "straight";
    return y;
  }
  double H = 0.0, V = 0.0;
  const bool ok = c.w > 0.0 && X > 1e-6 * L && c.solve(X, h, &H, &V);
  const Vec3 eh = X > 0.0 ? Vec3(dh / X) : Vec3::UnitX();
  for (int i = 0; i < m.node_count(); ++i) {
    const double sA = m.node_s(i);
    Vec3 r, a;
    double T;
    if (ok) {
      const double sP = a_low ? sA : L - sA;
      double x, z, vs;
      c.profile(H, V, sP, &x, &z, &vs);
      T = std::hypot(H, vs);
      r = P + x * eh + z * Vec3::UnitZ();
      // Laid part: pre-penetrate to the depth w/k where the seabed carries the weight, so that the
      // first Newton step starts with the contact active (a stiff penalty otherwise overshoots).
      if (c.contact && vs == 0.0 && x > 0.0) r.z() -= c.w / m.seabed.stiffness;
      const Vec3 dir = (H * eh + vs * Vec3::UnitZ()) / T;
      a = (a_low ? 1.0 : -1.0) * (1.0 + T / c.ea) * dir;
    } else {
      const Vec3 d = m.end_b.position - m.end_a.position;
      const double chord = d.norm();
      const Vec3 dir = chord > 0.0 ? Vec3(d / chord) : Vec3::UnitZ();
      const double stretch = std::max(chord / L, 1.0 + 1e-4);
      r = m.end_a.position + dir * chord * (sA / L);
      a = dir * stretch;
      T = c.ea * (stretch - 1.0);
    }
    const double lam = law == StretchLaw::kHookean ? T : c.ea * 0.5 * (a.squaredNorm() - 1.0);
    y.segment<3>(LineModel::r_index(i)) = r;
    y.segment<3>(LineModel::a_index(i)) = a;
    y[LineModel::lambda_index(i)] = lam;
  }
  for (int e = 0; e < m.element_count(); ++e)
    y[LineModel::mid_lambda_index(e)] = 0.5 * (y[LineModel::lambda_index(e)] + y[LineModel::lambda_index(e + 1)]);
  if (kind) *kind = ok ? (c.contact && V < c.w * L ? "catenary-touchdown" : "catenary") : "straight";
  return y;
}

}  // namespace coral::lines
