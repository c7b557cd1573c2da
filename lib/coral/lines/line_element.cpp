#include "coral/lines/line_element.hpp"

#include <array>
#include <cmath>

namespace coral::lines {

const char* to_string(StretchLaw law) { return law == StretchLaw::kGarrett ? "garrett" : "hookean"; }

namespace {

/// 5-point Gauss–Legendre rule mapped to [0, 1] (exact to degree 9: the λ r'·r' terms are degree 6).
constexpr std::array<double, 5> kGx = {0.04691007703066800, 0.23076534494715845, 0.5, 0.76923465505284155,
                                       0.95308992296933200};
constexpr std::array<double, 5> kGw = {0.11846344252809454, 0.23931433524968324, 0.28444444444444444,
                                       0.23931433524968324, 0.11846344252809454};

const Mat3 kI3 = Mat3::Identity();

/// Stretch measure and its first and second derivatives with respect to r' = a.
double stretch(StretchLaw law, const Vec3& a, Vec3& grad, Mat3* hess) {
  if (law == StretchLaw::kGarrett) {
    grad = a;
    if (hess) *hess = kI3;
    return 0.5 * (a.squaredNorm() - 1.0);
  }
  const double l = a.norm();
  grad = a / l;
  if (hess) *hess = (kI3 - grad * grad.transpose()) / l;
  return l - 1.0;
}

}  // namespace

ElementShape ElementShape::at(double x, double L) {
  ElementShape s;
  const double x2 = x * x, x3 = x2 * x;
  s.c0[0] = 1.0 - 3.0 * x2 + 2.0 * x3;
  s.c0[1] = L * (x - 2.0 * x2 + x3);
  s.c0[2] = 3.0 * x2 - 2.0 * x3;
  s.c0[3] = L * (x3 - x2);
  s.c1[0] = (-6.0 * x + 6.0 * x2) / L;
  s.c1[1] = 1.0 - 4.0 * x + 3.0 * x2;
  s.c1[2] = (6.0 * x - 6.0 * x2) / L;
  s.c1[3] = 3.0 * x2 - 2.0 * x;
  s.c2[0] = (-6.0 + 12.0 * x) / (L * L);
  s.c2[1] = (-4.0 + 6.0 * x) / L;
  s.c2[2] = (6.0 - 12.0 * x) / (L * L);
  s.c2[3] = (-2.0 + 6.0 * x) / L;
  s.p[0] = 1.0 - 3.0 * x + 2.0 * x2;
  s.p[1] = 4.0 * x * (1.0 - x);
  s.p[2] = x * (2.0 * x - 1.0);
  return s;
}

Vec3 static_line_load(const LineModel& m, const LineType& t, const Vec3& r, const Vec3& a, const Vec3& r_ref,
                      double load_factor, Mat3* dq_dr, Mat3* dq_da) {
  const double rho = m.environment.water_density, g = m.environment.gravity;
  const bool wet = r.z() < 0.0;
  if (dq_dr) dq_dr->setZero();
  if (dq_da) dq_da->setZero();
  // Weight of structure and contents, buoyancy of the submerged part [eq. 2.110: w̃ = w + B].
  Vec3 q(0.0, 0.0, -(t.dry_weight(g) - (wet ? rho * g * t.displaced_area : 0.0)));

  // Steady Morison drag with the relative velocity V (line at rest) [eq. 2.109], per stretched length.
  if (wet && m.current.defined() && load_factor != 0.0 && (t.cd > 0.0 || t.cd_axial > 0.0)) {
    Vec3 dvdz;
    const Vec3 V = m.current.velocity(r.z(), &dvdz);
    const double l = a.norm();
    const Vec3 tt = a / l;
    const Mat3 dt_da = (kI3 - tt * tt.transpose()) / l;
    const double vt = V.dot(tt);
    const Vec3 vn = V - vt * tt;
    const double vnn = vn.norm();
    const double cn = 0.5 * rho * t.cd * t.diameter * load_factor;
    const double ct = 0.5 * rho * t.cd_axial * kPi * t.diameter * load_factor;
    q += cn * l * vnn * vn + ct * l * std::abs(vt) * vt * tt;
    if (dq_dr || dq_da) {
      // d(|v|v)/dv = |v| I + v vᵀ/|v|
      const Mat3 dnn = vnn > 0.0 ? Mat3(vnn * kI3 + vn * vn.transpose() / vnn) : Mat3::Zero();
      const Mat3 dvn_dV = kI3 - tt * tt.transpose();
      const Mat3 dvn_da = -(vt * kI3 + tt * V.transpose()) * dt_da;
      const Eigen::RowVector3d dvt_da = V.transpose() * dt_da;
      if (dq_da) {
        *dq_da += cn * (vnn * vn * tt.transpose() + l * dnn * dvn_da);
        *dq_da += ct * (std::abs(vt) * vt * tt * tt.transpose() + l * 2.0 * std::abs(vt) * tt * dvt_da +
                        l * std::abs(vt) * vt * dt_da);
      }
      if (dq_dr) {
        const Mat3 dq_dV = cn * l * dnn * dvn_dV + ct * l * 2.0 * std::abs(vt) * tt * tt.transpose();
        *dq_dr += dq_dV * dvdz * Eigen::RowVector3d(0.0, 0.0, 1.0);
      }
    }
  }

  // Seabed: penalty normal force k p n and regularised Coulomb friction −μ N u_t / sqrt(|u_t|² + ℓ²).
  if (m.seabed.enabled && m.seabed.stiffness > 0.0) {
    const double pen = m.seabed.penetration(r);
    if (pen > 0.0) {
      const Vec3 n = m.seabed.normal();
      const double k = m.seabed.stiffness;
      const double N = k * pen;
      q += N * n;
      if (dq_dr) *dq_dr -= k * n * n.transpose();
      if (m.seabed.friction > 0.0) {
        const Mat3 P = kI3 - n * n.transpose();
        const Vec3 ut = P * (r - r_ref);
        const double l2 = m.seabed.friction_length * m.seabed.friction_length;
        const double rh = std::sqrt(ut.squaredNorm() + l2);
        const double mu = m.seabed.friction;
        q -= mu * N * ut / rh;
        if (dq_dr) {
          *dq_dr += mu * k * (ut / rh) * n.transpose();
          *dq_dr -= mu * N * (kI3 - ut * ut.transpose() / (rh * rh)) * P / rh;
        }
      }
    }
  }
  return q;
}

void element_interpolate(const LineModel& model, int e, const double* y, double xi, Vec3* r, Vec3* a, double* lambda,
                         Vec3* r2) {
  const double L = model.elements()[static_cast<size_t>(e)].length;
  const ElementShape sh = ElementShape::at(xi, L);
  if (r) r->setZero();
  if (a) a->setZero();
  if (r2) r2->setZero();
  for (int k = 0; k < 4; ++k) {
    const Eigen::Map<const Vec3> u(y + kGroupOffset[k]);
    if (r) *r += sh.c0[k] * u;
    if (a) *a += sh.c1[k] * u;
    if (r2) *r2 += sh.c2[k] * u;
  }
  if (lambda) *lambda = sh.p[0] * y[6] + sh.p[1] * y[7] + sh.p[2] * y[14];
}

double element_seabed_length(const LineModel& model, int e, const double* y) {
  const LineElement& el = model.elements()[static_cast<size_t>(e)];
  const double w = model.types[static_cast<size_t>(el.type)].wet_weight(model.environment.water_density,
                                                                        model.environment.gravity);
  if (!model.seabed.enabled || !(w > 0.0)) return 0.0;
  double sum = 0.0;
  for (size_t gp = 0; gp < kGx.size(); ++gp) {
    Vec3 r;
    element_interpolate(model, e, y, kGx[gp], &r, nullptr, nullptr);
    sum += kGw[gp] * el.length * model.seabed.stiffness * std::max(model.seabed.penetration(r), 0.0) / w;
  }
  return sum;
}

void element_statics(const LineModel& model, int e, const double* y, const double* y_ref, const StaticLoadOptions& opt,
                     Vec15& R, Mat15* K) {
  const LineElement& el = model.elements()[static_cast<size_t>(e)];
  const LineType& t = model.types[static_cast<size_t>(el.type)];
  const double L = el.length;
  const double ei = std::max(t.ei, opt.ei_floor);
  R.setZero();
  if (K) K->setZero();
  for (size_t gp = 0; gp < kGx.size(); ++gp) {
    const ElementShape sh = ElementShape::at(kGx[gp], L);
    const double W = kGw[gp] * L;
    Vec3 r = Vec3::Zero(), a = Vec3::Zero(), b = Vec3::Zero(), rr = Vec3::Zero();
    for (int k = 0; k < 4; ++k) {
      const Eigen::Map<const Vec3> u(y + kGroupOffset[k]);
      r += sh.c0[k] * u;
      a += sh.c1[k] * u;
      b += sh.c2[k] * u;
      if (y_ref) rr += sh.c0[k] * Eigen::Map<const Vec3>(y_ref + kGroupOffset[k]);
    }
    if (!y_ref) rr = r;
    const double lam = sh.p[0] * y[6] + sh.p[1] * y[7] + sh.p[2] * y[14];
    Vec3 grad;
    Mat3 hess;
    const double c = stretch(opt.stretch, a, grad, K ? &hess : nullptr);
    Mat3 dq_dr, dq_da;
    const Vec3 q = static_line_load(model, t, r, a, rr, opt.load_factor, K ? &dq_dr : nullptr, K ? &dq_da : nullptr);
    const Vec3 axial = lam * grad;
    for (int i = 0; i < 4; ++i) {
      R.segment<3>(kGroupOffset[i]) += W * (ei * sh.c2[i] * b + sh.c1[i] * axial - sh.c0[i] * q);
    }
    for (int m = 0; m < 3; ++m) R[kLambdaOffset[m]] += W * sh.p[m] * (c - lam / t.ea);
    if (!K) continue;
    const Mat3 kaa = lam * hess;
    for (int i = 0; i < 4; ++i) {
      const int oi = kGroupOffset[i];
      for (int j = 0; j < 4; ++j) {
        const int oj = kGroupOffset[j];
        Mat3 blk = (ei * sh.c2[i] * sh.c2[j]) * kI3 + (sh.c1[i] * sh.c1[j]) * kaa -
                   sh.c0[i] * (sh.c0[j] * dq_dr + sh.c1[j] * dq_da);
        K->block<3, 3>(oi, oj) += W * blk;
      }
      for (int m = 0; m < 3; ++m) {
        const Vec3 col = W * sh.c1[i] * sh.p[m] * grad;
        K->block<3, 1>(oi, kLambdaOffset[m]) += col;
        K->block<1, 3>(kLambdaOffset[m], oi) += col.transpose();
      }
    }
    for (int m = 0; m < 3; ++m)
      for (int n = 0; n < 3; ++n) (*K)(kLambdaOffset[m], kLambdaOffset[n]) -= W * sh.p[m] * sh.p[n] / t.ea;
  }
  // Point attachments inside this element (constant vertical forces, scaled by the load factor).
  for (const Attachment& at : model.attachments) {
    if (at.s < el.s0 || at.s > el.s0 + L) continue;
    double xi = 0.0;
    if (model.locate(at.s, &xi) != e) continue;  // a node shared by two elements belongs to one of them
    const ElementShape sh = ElementShape::at(xi, L);
    Vec3 r = Vec3::Zero();
    for (int k = 0; k < 4; ++k) r += sh.c0[k] * Eigen::Map<const Vec3>(y + kGroupOffset[k]);
    const double fz = opt.load_factor * at.vertical_force(model.environment.water_density, model.environment.gravity, r.z());
    for (int i = 0; i < 4; ++i) R[kGroupOffset[i] + 2] -= sh.c0[i] * fz;
  }
}

}  // namespace coral::lines
