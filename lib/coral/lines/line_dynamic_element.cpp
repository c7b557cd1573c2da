#include "coral/lines/line_dynamic_element.hpp"

#include <algorithm>
#include <cmath>

namespace coral::lines {

namespace {

/// The element rule of line_element.cpp (5-point Gauss–Legendre on [0, 1]); the static part must
/// use the same points so that a static solution is a fixed point of the integrator.
constexpr double kGx[kGaussPoints] = {0.04691007703066800, 0.23076534494715845, 0.5, 0.76923465505284155,
                                      0.95308992296933200};
constexpr double kGw[kGaussPoints] = {0.11846344252809454, 0.23931433524968324, 0.28444444444444444,
                                      0.23931433524968324, 0.11846344252809454};

/// Submerged fraction, smooth over one diameter around z = 0, and its derivative in z.
inline void submerged(double z, double diameter, double& sub, double& dsub) {
  const double xs = std::clamp((z + 0.5 * diameter) / diameter, 0.0, 1.0);
  sub = 1.0 - xs * xs * (3.0 - 2.0 * xs);
  dsub = (xs > 0.0 && xs < 1.0) ? -6.0 * xs * (1.0 - xs) / diameter : 0.0;
}

/// out = Σ_k c[k] u_k over the element's four position groups (r1, r1', r2, r2').
inline void interpolate(const double* c, const double* y, Vec3& out) {
  for (int k = 0; k < 3; ++k) out[k] = c[0] * y[k] + c[1] * y[3 + k] + c[2] * y[8 + k] + c[3] * y[11 + k];
}

}  // namespace

/// Point masses and forces of the element (both paths).
void add_point_attachments(const DynamicEvalContext& ctx, const DynamicElementData& d, const double* ye,
                           const double* ae, Vec15& Re, Mat15* K);

DynamicElementData make_dynamic_element_data(const LineModel& model, int e, double ei_floor, double zeta) {
  DynamicElementData d;
  const LineElement& el = model.elements()[static_cast<size_t>(e)];
  const LineType& t = model.types[static_cast<size_t>(el.type)];
  const double rho = model.environment.water_density, L = el.length;
  for (int g = 0; g < kGaussPoints; ++g) {
    d.sh[g] = ElementShape::at(kGx[g], L);
    d.W[g] = kGw[g] * L;
  }
  d.type = el.type;
  d.ml = t.mass_per_length + t.internal_fluid_density * t.internal_area();
  d.ei = std::max(t.ei, ei_floor);
  d.inv_ea = 1.0 / t.ea;
  d.ba_ea = zeta * L * std::sqrt(t.ea * d.ml) / t.ea;
  d.cn0 = 0.5 * rho * t.cd * t.diameter;
  d.ct0 = 0.5 * rho * t.cd_axial * kPi * t.diameter;
  d.bw = rho * model.environment.gravity * t.displaced_area;
  d.dry_weight = t.dry_weight(model.environment.gravity);
  d.add_n = rho * t.displaced_area * t.ca;
  d.add_t = rho * t.displaced_area * t.ca_axial;
  d.fk_n = rho * t.displaced_area * (1.0 + t.ca);
  d.diameter = t.diameter;
  d.kb.setZero();
  d.mc.setZero();
  d.wz.setZero();
  d.gl.setZero();
  for (int g = 0; g < kGaussPoints; ++g) {
    const ElementShape& sh = d.sh[g];
    const Eigen::Vector4d c0(sh.c0[0], sh.c0[1], sh.c0[2], sh.c0[3]), c1(sh.c1[0], sh.c1[1], sh.c1[2], sh.c1[3]),
        c2(sh.c2[0], sh.c2[1], sh.c2[2], sh.c2[3]);
    const Vec3 p(sh.p[0], sh.p[1], sh.p[2]);
    d.n0.col(g) = c0;
    d.n1.col(g) = c1;
    d.pw.col(g) = d.W[g] * p;
    d.kb += (d.W[g] * d.ei) * c2 * c2.transpose();
    d.mc += (d.W[g] * d.ml) * c0 * c0.transpose();
    d.wz += (d.W[g] * d.dry_weight) * c0;
    d.gl += (d.W[g] * d.inv_ea) * p * p.transpose();
  }
  for (const Attachment& at : model.attachments) {
    if (at.s < el.s0 || at.s > el.s0 + L) continue;
    double xi = 0.0;
    if (model.locate(at.s, &xi) != e) continue;  // a shared node belongs to one element
    d.points.push_back({ElementShape::at(xi, L), &at});
  }
  return d;
}

void DynamicEvalContext::cache_seabed() {
  const Seabed& sb = model->seabed;
  seabed = sb.enabled;
  seabed_normal = sb.enabled ? sb.normal() : Vec3::UnitZ();
  seabed_offset = sb.enabled ? sb.penetration(Vec3::Zero()) : 0.0;  // penetration(p) = offset − p·n
  seabed_k = sb.stiffness;
  seabed_mu = sb.friction;
  seabed_l2 = sb.friction_length * sb.friction_length;
  current_dir = Vec3(std::cos(model->current.heading_rad), std::sin(model->current.heading_rad), 0.0);
}

Vec3 morison_load(const LineModel& model, const LineType& t, const Vec3& r, const Vec3& a, const Vec3& rd,
                  const Vec3& u_wave, const Vec3& du_wave) {
  const double rho = model.environment.water_density;
  double sub = 0.0, dsub = 0.0;
  submerged(r.z(), t.diameter, sub, dsub);
  if (!(sub > 0.0)) return Vec3::Zero();
  const double l = a.norm();
  const Vec3 tt = a / l;
  const Vec3 U = (model.current.defined() ? model.current.velocity(r.z()) : Vec3::Zero()) + u_wave;
  const Vec3 V = U - rd;
  const double vt = V.dot(tt);
  const Vec3 vn = V - vt * tt;
  const Vec3 dun = du_wave - du_wave.dot(tt) * tt;
  const double cn0 = 0.5 * rho * t.cd * t.diameter, ct0 = 0.5 * rho * t.cd_axial * kPi * t.diameter;
  return sub * l * (cn0 * vn.norm() * vn + ct0 * std::abs(vt) * vt * tt + rho * t.displaced_area * (1.0 + t.ca) * dun);
}

void dynamic_element(const DynamicEvalContext& ctx, const DynamicElementData& d, const double* ye, const double* ve,
                     const double* ae, const double* yref, const Vec3* u_wave, const Vec3* du_wave, Vec15& Re,
                     Mat15* K) {
  if (!K) {
    dynamic_element_residual(ctx, d, ye, ve, ae, yref, u_wave, du_wave, Re);
    return;
  }
  const LineModel& model = *ctx.model;
  const Mat3 I = Mat3::Identity();
  const bool seabed_damping = ctx.seabed && model.seabed.damping > 0.0;
  const Vec3& nb = ctx.seabed_normal;
  const bool garrett = ctx.stretch == StretchLaw::kGarrett;
  const bool drag = d.cn0 > 0.0 || d.ct0 > 0.0;
  const double cm = ctx.cm, cc = ctx.cc;
  Re.setZero();
  if (K) K->setZero();
  for (int g = 0; g < kGaussPoints; ++g) {
    const ElementShape& sh = d.sh[g];
    const double W = d.W[g];
    Vec3 r, a, b, rd, rdd;
    interpolate(sh.c0, ye, r);
    interpolate(sh.c1, ye, a);
    interpolate(sh.c2, ye, b);
    interpolate(sh.c0, ve, rd);
    interpolate(sh.c0, ae, rdd);
    const double lam = sh.p[0] * ye[6] + sh.p[1] * ye[7] + sh.p[2] * ye[14];
    const double l = a.norm();
    const Vec3 tt = a / l;
    // Stretch measure c(r'), ∇c.
    const double c = garrett ? 0.5 * (a.squaredNorm() - 1.0) : l - 1.0;
    const Vec3 grad = garrett ? a : tt;
    // Static loads (weight, buoyancy, seabed penalty and friction; no current): the terms of
    // static_line_load with the seabed plane cached in the context.
    Vec3 qs(0.0, 0.0, -(d.dry_weight - (r.z() < 0.0 ? d.bw : 0.0)));
    Mat3 dqs_dr = Mat3::Zero();
    double pen = -1.0;
    if (ctx.seabed) {
      pen = ctx.seabed_offset - r.dot(nb);
      if (pen > 0.0 && ctx.seabed_k > 0.0) {
        const double N = ctx.seabed_k * pen;
        qs += N * nb;
        if (K) dqs_dr -= ctx.seabed_k * nb * nb.transpose();
        if (ctx.seabed_mu > 0.0) {
          Vec3 rr = r;
          if (yref) interpolate(sh.c0, yref, rr);
          const Mat3 P = I - nb * nb.transpose();
          const Vec3 ut = P * (r - rr);
          const double rh = std::sqrt(ut.squaredNorm() + ctx.seabed_l2);
          qs -= ctx.seabed_mu * N * ut / rh;
          if (K) {
            dqs_dr += ctx.seabed_mu * ctx.seabed_k * (ut / rh) * nb.transpose();
            dqs_dr -= ctx.seabed_mu * N * (I - ut * ut.transpose() / (rh * rh)) * P / rh;
          }
        }
      }
    }

    double sub = 0.0, dsub = 0.0;
    submerged(r.z(), d.diameter, sub, dsub);
    const bool wet = sub > 0.0;
    // Inertia minus the dynamic loads: m̃ r̈ + sub l [C_n (r̈ − t (t·r̈)) + C_t t (t·r̈)] ρ A_e.
    const double tr = tt.dot(rdd);
    Vec3 f = d.ml * rdd;
    if (wet) f += (sub * l) * (d.add_n * (rdd - tr * tt) + d.add_t * tr * tt);
    f.z() -= d.bw * (sub - (r.z() < 0.0 ? 1.0 : 0.0));
    Mat3 dq_dv = Mat3::Zero(), dq_da = Mat3::Zero(), dq_dr = Mat3::Zero();
    Mat3 ttT, Mg;
    if (K) {
      ttT = tt * tt.transpose();
      Mg = d.ml * I;
      if (wet) Mg += (sub * l) * (d.add_n * (I - ttT) + d.add_t * ttT);
      dq_dr(2, 2) = d.bw * dsub;
    }
    if (K && wet) {
      // Direction and stretch dependence of the added-mass force sub l [C_n (I − t tᵀ) + C_t t tᵀ] r̈.
      const Vec3 gm = d.add_n * rdd + (d.add_t - d.add_n) * tt.dot(rdd) * tt;
      const Mat3 dt_da = (I - ttT) / l;
      dq_da -= sub * (gm * tt.transpose() + l * (d.add_t - d.add_n) * (tt.dot(rdd) * I + tt * rdd.transpose()) * dt_da);
      dq_dr -= dsub * l * gm * Eigen::RowVector3d(0.0, 0.0, 1.0);
    }
    if (wet && u_wave) {
      // Froude–Krylov + added-mass inertia of the normal wave acceleration (kinematics frozen per step).
      const Vec3& du = du_wave[g];
      const Vec3 dun = du - du.dot(tt) * tt;
      f -= (sub * l * d.fk_n) * dun;
      if (K) {
        const Mat3 dt_da = (I - ttT) / l;
        dq_da += sub * d.fk_n * (dun * tt.transpose() - l * (du.dot(tt) * I + tt * du.transpose()) * dt_da);
        dq_dr += dsub * l * d.fk_n * dun * Eigen::RowVector3d(0.0, 0.0, 1.0);
      }
    }
    if (wet && drag) {
      Vec3 dUdz = Vec3::Zero();
      Vec3 U = model.current.defined() ? model.current.velocity(r.z(), K ? &dUdz : nullptr) : Vec3::Zero();
      if (u_wave) U += u_wave[g];
      const Vec3 V = U - rd;
      const double vt = V.dot(tt);
      const Vec3 vn = V - vt * tt;
      const double vnn = vn.norm();
      const Vec3 qd = d.cn0 * l * vnn * vn + d.ct0 * l * std::abs(vt) * vt * tt;
      f -= sub * qd;
      if (K) {
        const Mat3 dt_da = (I - ttT) / l;
        // d(|v|v)/dv = |v| I + v vᵀ/|v|
        const Mat3 dnn = vnn > 0.0 ? Mat3(vnn * I + vn * vn.transpose() / vnn) : Mat3::Zero();
        const Mat3 dq_dV = d.cn0 * l * dnn * (I - ttT) + d.ct0 * l * 2.0 * std::abs(vt) * ttT;
        const Mat3 dvn_da = -(vt * I + tt * V.transpose()) * dt_da;
        const Eigen::RowVector3d dvt_da = V.transpose() * dt_da;
        dq_da += sub * d.cn0 * (vnn * vn * tt.transpose() + l * dnn * dvn_da);
        dq_da += sub * d.ct0 *
                 (std::abs(vt) * vt * ttT + l * 2.0 * std::abs(vt) * tt * dvt_da + l * std::abs(vt) * vt * dt_da);
        dq_dv -= sub * dq_dV;
        dq_dr += sub * dq_dV * dUdz * Eigen::RowVector3d(0.0, 0.0, 1.0);
        dq_dr += dsub * qd * Eigen::RowVector3d(0.0, 0.0, 1.0);
      }
    }
    if (seabed_damping) {
      if (pen > 0.0) {
        // Normal damping, faded in over the first quarter diameter of penetration (continuous residual).
        const double delta = 0.25 * d.diameter;
        const double fade = std::min(pen / delta, 1.0), dfade = pen < delta ? 1.0 / delta : 0.0;
        const double cb = model.seabed.damping;
        f += fade * cb * nb.dot(rd) * nb;
        if (K) {
          dq_dv -= fade * cb * nb * nb.transpose();
          dq_dr += dfade * cb * nb.dot(rd) * nb * nb.transpose();
        }
      }
    }
    // Position rows: ∫ EI N'' r'' + N' λ ∇c − N q_s + N f.
    const Vec3 fr = W * (f - qs);
    const Vec3 fa = (W * lam) * grad;
    const Vec3 fb = (W * d.ei) * b;
    for (int i = 0; i < 4; ++i) Re.segment<3>(kGroupOffset[i]) += sh.c0[i] * fr + sh.c1[i] * fa + sh.c2[i] * fb;
    // λ rows: ∫ P_m (c + (BA/EA) ċ − λ/EA).
    double cdot = 0.0;
    Vec3 ad = Vec3::Zero();
    if (d.ba_ea > 0.0) {
      interpolate(sh.c1, ve, ad);
      cdot = grad.dot(ad);
    }
    const double gl = W * (c + d.ba_ea * cdot - lam * d.inv_ea);
    for (int m = 0; m < 3; ++m) Re[kLambdaOffset[m]] += sh.p[m] * gl;
    if (!K) continue;
    // J blocks (i, j): W [EI c2i c2j I + c1i c1j A11 + c0i c0j A00 + c0i c1j A01].
    const Mat3 hess = garrett ? I : Mat3((I - ttT) / l);
    const Mat3 A00 = W * (cm * Mg - cc * dq_dv - dq_dr - dqs_dr);
    const Mat3 A01 = -W * dq_da;
    const Mat3 A11 = (W * lam) * hess;
    const double wei = W * d.ei;
    for (int i = 0; i < 4; ++i) {
      const int oi = kGroupOffset[i];
      for (int j = 0; j < 4; ++j) {
        const int oj = kGroupOffset[j];
        Mat3 blk = (sh.c0[i] * sh.c0[j]) * A00 + (sh.c0[i] * sh.c1[j]) * A01 + (sh.c1[i] * sh.c1[j]) * A11;
        blk.diagonal().array() += wei * sh.c2[i] * sh.c2[j];
        K->block<3, 3>(oi, oj) += blk;
      }
      for (int m = 0; m < 3; ++m) {
        const Vec3 col = (W * sh.c1[i] * sh.p[m]) * grad;
        K->block<3, 1>(oi, kLambdaOffset[m]) += col;
        K->block<1, 3>(kLambdaOffset[m], oi) += col.transpose();
      }
    }
    for (int m = 0; m < 3; ++m)
      for (int n = 0; n < 3; ++n) (*K)(kLambdaOffset[m], kLambdaOffset[n]) -= W * sh.p[m] * sh.p[n] * d.inv_ea;
    if (d.ba_ea > 0.0) {
      // ∂ċ/∂r' (per unit c1): cc ∇cᵀ + ṙ'ᵀ ∇²c.
      const Eigen::RowVector3d dcdot = cc * grad.transpose() + ad.transpose() * hess;
      for (int m = 0; m < 3; ++m)
        for (int j = 0; j < 4; ++j)
          K->block<1, 3>(kLambdaOffset[m], kGroupOffset[j]) += (W * sh.p[m] * d.ba_ea * sh.c1[j]) * dcdot;
    }
  }
  add_point_attachments(ctx, d, ye, ae, Re, K);
}

void add_point_attachments(const DynamicEvalContext& ctx, const DynamicElementData& d, const double* ye,
                           const double* ae, Vec15& Re, Mat15* K) {
  // Point attachments: static vertical force and structural point mass.
  const LineModel& model = *ctx.model;
  const double cm = ctx.cm;
  const double rho = model.environment.water_density, gravity = model.environment.gravity;
  for (const DynamicElementData::Point& p : d.points) {
    Vec3 r = Vec3::Zero(), rdd = Vec3::Zero();
    for (int k = 0; k < 4; ++k) {
      r += p.sh.c0[k] * Eigen::Map<const Vec3>(ye + kGroupOffset[k]);
      rdd += p.sh.c0[k] * Eigen::Map<const Vec3>(ae + kGroupOffset[k]);
    }
    const double fz = p.at->vertical_force(rho, gravity, r.z());
    const double mass = p.at->mass > 0.0 ? p.at->mass : 0.0;
    for (int i = 0; i < 4; ++i) {
      Re.segment<3>(kGroupOffset[i]) += p.sh.c0[i] * mass * rdd;
      Re[kGroupOffset[i] + 2] -= p.sh.c0[i] * fz;
      if (K && mass > 0.0)
        for (int j = 0; j < 4; ++j)
          K->block<3, 3>(kGroupOffset[i], kGroupOffset[j]).diagonal().array() += cm * mass * p.sh.c0[i] * p.sh.c0[j];
    }
  }
}

}  // namespace coral::lines

namespace coral::lines {

void dynamic_element_residual(const DynamicEvalContext& ctx, const DynamicElementData& d, const double* ye,
                              const double* ve, const double* ae, const double* yref, const Vec3* u_wave,
                              const Vec3* du_wave, Vec15& Re) {
  using M34 = Eigen::Matrix<double, 3, 4>;
  using M3G = Eigen::Matrix<double, 3, kGaussPoints>;
  const LineModel& model = *ctx.model;
  const bool garrett = ctx.stretch == StretchLaw::kGarrett;
  const bool drag = d.cn0 > 0.0 || d.ct0 > 0.0;
  const bool seabed_damping = ctx.seabed && model.seabed.damping > 0.0;
  const bool current = model.current.defined();
  const Vec3& nb = ctx.seabed_normal;
  // The element's position groups (r1, r1', r2, r2') as columns; Gauss-point values by one product.
  M34 Y, Yv, Ya;
  for (int k = 0; k < 4; ++k) {
    Y.col(k) = Eigen::Map<const Vec3>(ye + kGroupOffset[k]);
    Yv.col(k) = Eigen::Map<const Vec3>(ve + kGroupOffset[k]);
    Ya.col(k) = Eigen::Map<const Vec3>(ae + kGroupOffset[k]);
  }
  const M3G R = Y * d.n0, A = Y * d.n1, RD = Yv * d.n0, RDD = Ya * d.n0;
  const Vec3 lam_nodes(ye[6], ye[7], ye[14]);
  M3G FR, FA;                                 // W (f − q_s) without the linear terms; W λ ∇c
  Eigen::Matrix<double, kGaussPoints, 1> GC;  // c + (BA/EA) ċ
  for (int g = 0; g < kGaussPoints; ++g) {
    const double W = d.W[g];
    const Vec3 r = R.col(g), a = A.col(g);
    const double l = a.norm();
    const Vec3 tt = a / l;
    const double c = garrett ? 0.5 * (a.squaredNorm() - 1.0) : l - 1.0;
    const Vec3 grad = garrett ? a : tt;
    double sub = 0.0, dsub = 0.0;
    submerged(r.z(), d.diameter, sub, dsub);
    // f_nl − q_s,nl: added mass, wave inertia, drag, seabed damping minus seabed penalty and friction;
    // net buoyancy −ρ g A_e sub (the step of the static buoyancy and its smoothing combined).
    Vec3 f(0.0, 0.0, -d.bw * sub);
    if (ctx.seabed) {
      const double pen = ctx.seabed_offset - r.dot(nb);
      if (pen > 0.0) {
        if (ctx.seabed_k > 0.0) {
          const double N = ctx.seabed_k * pen;
          f -= N * nb;
          if (ctx.seabed_mu > 0.0) {
            Vec3 rr = r;
            if (yref) interpolate(d.sh[g].c0, yref, rr);
            const Vec3 dr = r - rr;
            const Vec3 ut = dr - nb.dot(dr) * nb;
            const double rh = std::sqrt(ut.squaredNorm() + ctx.seabed_l2);
            f += (ctx.seabed_mu * N / rh) * ut;
          }
        }
        if (seabed_damping) {
          const double delta = 0.25 * d.diameter;
          const double fade = std::min(pen / delta, 1.0);
          f += (fade * model.seabed.damping * nb.dot(RD.col(g))) * nb;
        }
      }
    }
    if (sub > 0.0) {
      const Vec3 rdd = RDD.col(g);
      const double tr = tt.dot(rdd);
      f += (sub * l) * (d.add_n * (rdd - tr * tt) + d.add_t * tr * tt);
      if (u_wave) {
        const Vec3& du = du_wave[g];
        f -= (sub * l * d.fk_n) * (du - du.dot(tt) * tt);
      }
      if (drag) {
        Vec3 V = -RD.col(g);
        if (current) V += model.current.speed_at(r.z()) * ctx.current_dir;
        if (u_wave) V += u_wave[g];
        const double vt = V.dot(tt);
        const Vec3 vn = V - vt * tt;
        f -= (sub * l) * (d.cn0 * vn.norm() * vn + d.ct0 * std::abs(vt) * vt * tt);
      }
    }
    FR.col(g) = W * f;
    const double* p = d.sh[g].p;
    FA.col(g) = (W * (p[0] * lam_nodes[0] + p[1] * lam_nodes[1] + p[2] * lam_nodes[2])) * grad;
    double cdot = 0.0;
    if (d.ba_ea > 0.0) cdot = grad.dot(Yv * d.n1.col(g));
    GC[g] = c + d.ba_ea * cdot;
  }
  // Position rows of the groups: Σ_g (N fr + N' fa) + bending + structural inertia + dry weight.
  M34 G = FR * d.n0.transpose() + FA * d.n1.transpose() + Y * d.kb + Ya * d.mc;
  G.row(2) += d.wz.transpose();
  for (int k = 0; k < 4; ++k) Re.segment<3>(kGroupOffset[k]) = G.col(k);
  // λ rows: Σ_g W P (c + (BA/EA) ċ) − Σ_g W P Pᵀ λ / EA.
  const Vec3 gl = d.pw * GC - d.gl * lam_nodes;
  for (int m = 0; m < 3; ++m) Re[kLambdaOffset[m]] = gl[m];
  add_point_attachments(ctx, d, ye, ae, Re, nullptr);
}

}  // namespace coral::lines
