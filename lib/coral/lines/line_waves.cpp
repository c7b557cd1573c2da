#include "coral/lines/line_waves.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "coral/env/airy.hpp"

namespace coral::lines {

void WaveField::kinematics_batch(std::span<const Vec3> p, double t, std::span<Vec3> u, std::span<Vec3> dudt,
                                 WaveCache* cache) const {
  (void)cache;
  for (size_t i = 0; i < p.size(); ++i) kinematics(p[i], t, u[i], dudt[i]);
}

namespace {

/// Per-point cell factors and per-call time phasors of AiryWaveField::kinematics_batch.
struct AiryWaveCache final : WaveCache {
  AiryWaveCache(size_t points, size_t components)
      : nc(components),
        tr(components),
        ti(components),
        key_h(points, std::numeric_limits<double>::quiet_NaN()),
        key_e(points, 0.0),
        key_z(points, std::numeric_limits<double>::quiet_NaN()),
        qr(points * components),
        qi(points * components),
        ep(points * components),
        em(points * components),
        su(components),
        sa(components),
        sw(components),
        sz(components) {}
  size_t nc;
  double t = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> tr, ti;              ///< cos, sin (ω_n t + φ_n)
  std::vector<double> key_h, key_e, key_z; ///< cell indices of each point (ξ, η, z)
  std::vector<double> qr, qi, ep, em;      ///< per point × component: e^{−i k·p_ref}, depth factors at z_ref
  std::vector<double> su, sa, sw, sz;      ///< scratch per component
};

/// Taylor coefficients of cosh (1/(2m)!) and sinh/x (1/(2m+1)!), m = 0 … 6.
constexpr double kEven[7] = {1.0, 1.0 / 2, 1.0 / 24, 1.0 / 720, 1.0 / 40320, 1.0 / 3628800, 1.0 / 479001600};
constexpr double kOdd[7] = {1.0, 1.0 / 6, 1.0 / 120, 1.0 / 5040, 1.0 / 362880, 1.0 / 39916800, 1.0 / 6227020800};

/// Σ_{m ≤ M} u^m c[m] by Horner.
template <int M>
[[gnu::always_inline]] inline double horner(const double* c, double u) {
  double s = c[M];
  for (int m = M - 1; m >= 0; --m) s = s * u + c[m];
  return s;
}

/// Per-component terms of the batch sums at one point (offset dz, dxi, deta from its cell reference)
/// for the components n0 ≤ n < n1: su = aω C cos θ, sa = −aω² C sin θ, sw = −aω S sin θ,
/// sz = −aω² S cos θ (see AiryWaveField). e^{±k δz} = cosh ± sinh and e^{i y}, y = −k·δ, by their
/// Taylor series to degree 2M + 1 (cos y = cosh-series at −y², sin y likewise).
template <int M>
[[gnu::always_inline]] inline void terms(size_t n0, size_t n1, double dz, double dxi, double deta,
                                         const double* __restrict kk, const double* __restrict kx,
                                         const double* __restrict ke, const double* __restrict aw,
                                         const double* __restrict aw2, const double* __restrict qr,
                                         const double* __restrict qi, const double* __restrict ep,
                                         const double* __restrict em, const double* __restrict tr,
                                         const double* __restrict ti, double* __restrict su, double* __restrict sa,
                                         double* __restrict sw, double* __restrict sz) {
  for (size_t n = n0; n < n1; ++n) {
    const double x = kk[n] * dz, x2 = x * x;
    const double ch = horner<M>(kEven, x2), sh = x * horner<M>(kOdd, x2);
    const double y = -(kx[n] * dxi + ke[n] * deta), u = -(y * y);
    const double cy = horner<M>(kEven, u), sy = y * horner<M>(kOdd, u);
    const double P = ep[n] * (ch + sh), Q = em[n] * (ch - sh);
    const double C = P + Q, S = P - Q;  // cosh k(z+h)/sinh kh, sinh k(z+h)/sinh kh
    const double sr = qr[n] * cy - qi[n] * sy, si = qr[n] * sy + qi[n] * cy;  // e^{−i k·p}
    const double cs = sr * tr[n] - si * ti[n], sn = sr * ti[n] + si * tr[n];  // cos θ, sin θ
    su[n] = aw[n] * C * cs;
    sa[n] = -aw2[n] * C * sn;
    sw[n] = -aw[n] * S * sn;
    sz[n] = -aw2[n] * S * cs;
  }
}

/// All components, sorted by their bound ρ (AiryWaveField): [0, n1) with |x|, |y| ≤ 1/64 to degree 7
/// (first omitted term < 9e-20), [n1, n2) with ≤ 1/16 to degree 9 (< 3e-19), the rest (≤ 1/4) to
/// degree 13 (< 5e-20). x86-64 with GCC: an AVX2 clone besides the baseline one, chosen at load
/// time (the same IEEE multiplies and adds — AVX2 without FMA — so both clones give the same bits).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
__attribute__((target_clones("avx2", "default")))
#endif
void batch_terms(size_t n1, size_t n2, size_t nc, double dz, double dxi, double deta, const double* __restrict kk,
                 const double* __restrict kx, const double* __restrict ke, const double* __restrict aw,
                 const double* __restrict aw2, const double* __restrict qr, const double* __restrict qi,
                 const double* __restrict ep, const double* __restrict em, const double* __restrict tr,
                 const double* __restrict ti, double* __restrict su, double* __restrict sa, double* __restrict sw,
                 double* __restrict sz) {
  terms<3>(0, n1, dz, dxi, deta, kk, kx, ke, aw, aw2, qr, qi, ep, em, tr, ti, su, sa, sw, sz);
  terms<4>(n1, n2, dz, dxi, deta, kk, kx, ke, aw, aw2, qr, qi, ep, em, tr, ti, su, sa, sw, sz);
  terms<6>(n2, nc, dz, dxi, deta, kk, kx, ke, aw, aw2, qr, qi, ep, em, tr, ti, su, sa, sw, sz);
}

}  // namespace

AiryWaveField::AiryWaveField(const env::WaveComponents& c, double depth)
    : depth_(depth), deep_(env::is_infinite_depth(depth)) {
  comp_.reserve(c.size());
  for (size_t n = 0; n < c.size(); ++n) {
    Component k;
    k.a = c.amplitude[n];
    k.omega = c.omega[n];
    k.k = c.wave_number[n];
    k.cb = std::cos(c.heading[n]);
    k.sb = std::sin(c.heading[n]);
    k.phase = c.phase[n];
    k.e2kh = deep_ ? 0.0 : std::exp(-2.0 * k.k * depth);
    comp_.push_back(k);
  }
  // Batch evaluation data: ξ along the first component's heading, η across it.
  const size_t nc = comp_.size();
  if (nc > 0) {
    cb0_ = comp_[0].cb;
    sb0_ = comp_[0].sb;
  }
  double kxi_max = 0.0, keta_max = 0.0, k_max = 0.0;
  for (const Component& c : comp_) {
    const double cd = c.cb * cb0_ + c.sb * sb0_, sd = c.sb * cb0_ - c.cb * sb0_;  // cos, sin (β − β₀)
    k_.push_back(c.k);
    kxi_.push_back(c.k * cd);
    keta_.push_back(c.k * sd);
    aw_.push_back(c.a * c.omega);
    aw2_.push_back(c.a * c.omega * c.omega);
    cbv_.push_back(c.cb);
    sbv_.push_back(c.sb);
    om_.push_back(c.omega);
    ph_.push_back(c.phase);
    dinv_.push_back(deep_ ? 1.0 : 1.0 / (1.0 - c.e2kh));
    kxi_max = std::max(kxi_max, std::abs(kxi_.back()));
    keta_max = std::max(keta_max, std::abs(keta_.back()));
    k_max = std::max(k_max, std::abs(c.k));
  }
  // Cells: |k_n (ξ − ξ_ref) cos(β_n − β₀) + k_n (η − η_ref) sin(β_n − β₀)| ≤ 1/4, |k_n (z − z_ref)| ≤ 1/4.
  constexpr double kHuge = 1e30;
  const bool collinear = keta_max <= 1e-12 * kxi_max;
  const double budget = collinear ? 0.25 : 0.125;
  cell_xi_ = kxi_max > 0.0 ? 2.0 * budget / kxi_max : kHuge;
  cell_eta_ = collinear ? 0.0 : 2.0 * budget / keta_max;
  cell_z_ = k_max > 0.0 ? 0.5 / k_max : kHuge;
  // Bound of the Taylor arguments per component, max(|k δz|, |k·δ|) ≤ ρ/4 with ρ ≤ 1: the components
  // are ordered by ρ (sums in that order) so that the small-wave-number majority takes shorter series.
  std::vector<double> rho(nc);
  for (size_t n = 0; n < nc; ++n) {
    const double xb = std::abs(k_[n]) * 0.5 * cell_z_;
    const double yb = std::abs(kxi_[n]) * 0.5 * cell_xi_ + std::abs(keta_[n]) * 0.5 * cell_eta_;
    rho[n] = 4.0 * std::max(xb, yb);
  }
  std::vector<size_t> order(nc);
  for (size_t n = 0; n < nc; ++n) order[n] = n;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return rho[a] < rho[b]; });
  for (std::vector<double>* v : {&k_, &kxi_, &keta_, &aw_, &aw2_, &cbv_, &sbv_, &om_, &ph_, &dinv_}) {
    std::vector<double> w(nc);
    for (size_t n = 0; n < nc; ++n) w[n] = (*v)[order[n]];
    *v = std::move(w);
  }
  n1_ = n2_ = 0;
  for (size_t n = 0; n < nc; ++n) {
    const double r = rho[order[n]];
    if (r <= 1.0 / 16.0) n1_ = n + 1;
    if (r <= 1.0 / 4.0) n2_ = n + 1;
  }
}

std::shared_ptr<WaveCache> AiryWaveField::make_cache(size_t points) const {
  return std::make_shared<AiryWaveCache>(points, comp_.size());
}

void AiryWaveField::kinematics_batch(std::span<const Vec3> p, double t, std::span<Vec3> u, std::span<Vec3> dudt,
                                     WaveCache* cache) const {
  auto* wc = dynamic_cast<AiryWaveCache*>(cache);
  if (!wc || wc->nc != comp_.size() || wc->key_h.size() < p.size()) {
    WaveField::kinematics_batch(p, t, u, dudt, nullptr);
    return;
  }
  AiryWaveCache& c = *wc;
  const size_t nc = comp_.size();
  if (!(c.t == t)) {  // time phasors e^{i(ω t + φ)}
    for (size_t n = 0; n < nc; ++n) {
      const double th = om_[n] * t + ph_[n];
      c.tr[n] = std::cos(th);
      c.ti[n] = std::sin(th);
    }
    c.t = t;
  }
  for (size_t i = 0; i < p.size(); ++i) {
    u[i].setZero();
    dudt[i].setZero();
    const double z = p[i].z();
    if (z > 0.0 || (!deep_ && z < -depth_)) continue;
    const double xi = p[i].x() * cb0_ + p[i].y() * sb0_, eta = -p[i].x() * sb0_ + p[i].y() * cb0_;
    const double jh = std::floor(xi / cell_xi_ + 0.5), je = cell_eta_ > 0.0 ? std::floor(eta / cell_eta_ + 0.5) : 0.0;
    const double jz = std::floor(z / cell_z_ + 0.5);
    const double xi_r = jh * cell_xi_, eta_r = je * cell_eta_, z_r = jz * cell_z_;
    const size_t o = i * nc;
    double* __restrict qr = c.qr.data() + o;
    double* __restrict qi = c.qi.data() + o;
    double* __restrict ep = c.ep.data() + o;
    double* __restrict em = c.em.data() + o;
    if (!(c.key_h[i] == jh) || c.key_e[i] != je) {  // entered another horizontal cell: e^{−i k·p_ref}
      for (size_t n = 0; n < nc; ++n) {
        const double arg = -(kxi_[n] * xi_r + keta_[n] * eta_r);
        qr[n] = std::cos(arg);
        qi[n] = std::sin(arg);
      }
      c.key_h[i] = jh;
      c.key_e[i] = je;
    }
    if (!(c.key_z[i] == jz)) {  // another depth cell: e^{k z_ref}/(1 − e^{−2kh}), e^{−k(z_ref + 2h)}/(…)
      for (size_t n = 0; n < nc; ++n) {
        ep[n] = std::exp(k_[n] * z_r) * dinv_[n];
        em[n] = deep_ ? 0.0 : std::exp(-k_[n] * (z_r + 2.0 * depth_)) * dinv_[n];
      }
      c.key_z[i] = jz;
    }
    const double dxi = xi - xi_r, deta = eta - eta_r, dz = z - z_r;
    batch_terms(n1_, n2_, nc, dz, dxi, deta, k_.data(), kxi_.data(), keta_.data(), aw_.data(), aw2_.data(), qr, qi, ep, em,
                c.tr.data(), c.ti.data(), c.su.data(), c.sa.data(), c.sw.data(), c.sz.data());
    const double* su = c.su.data();
    const double* sa = c.sa.data();
    const double* sw = c.sw.data();
    const double* sz = c.sz.data();
    using Map = Eigen::Map<const Eigen::VectorXd>;
    const auto m = static_cast<Eigen::Index>(nc);
    const Map vu(su, m), va(sa, m), cb(cbv_.data(), m), sb(sbv_.data(), m);
    u[i] = Vec3(vu.dot(cb), vu.dot(sb), Map(sw, m).sum());
    dudt[i] = Vec3(va.dot(cb), va.dot(sb), Map(sz, m).sum());
  }
}

AiryWaveField AiryWaveField::regular(double height, double period, double heading, double depth, double phase,
                                     double g) {
  env::WaveComponents c;
  const double omega = 2.0 * kPi / period;
  c.omega = {omega};
  c.d_omega = {0.0};
  c.amplitude = {0.5 * height};
  c.phase = {phase};
  c.heading = {heading};
  c.wave_number = {env::wave_number(omega, depth, g)};
  return AiryWaveField(c, depth);
}

void AiryWaveField::kinematics(const Vec3& p, double t, Vec3& u, Vec3& dudt) const {
  u.setZero();
  dudt.setZero();
  const double z = p.z();
  if (z > 0.0 || (!deep_ && z < -depth_)) return;
  for (const Component& c : comp_) {
    // cosh k(z+h)/sinh kh = (e^{kz} + e^{−k(z+2h)}) / (1 − e^{−2kh}), sinh likewise with a minus.
    const double ekz = std::exp(c.k * z);
    double C = ekz, S = ekz;
    if (!deep_) {
      const double em = std::exp(-c.k * (z + 2.0 * depth_));
      const double den = 1.0 - c.e2kh;
      C = (ekz + em) / den;
      S = (ekz - em) / den;
    }
    const double th = c.omega * t - c.k * (p.x() * c.cb + p.y() * c.sb) + c.phase;
    const double cs = std::cos(th), sn = std::sin(th);
    const double uh = c.a * c.omega * C * cs, ah = -c.a * c.omega * c.omega * C * sn;
    u.x() += uh * c.cb;
    u.y() += uh * c.sb;
    u.z() -= c.a * c.omega * S * sn;
    dudt.x() += ah * c.cb;
    dudt.y() += ah * c.sb;
    dudt.z() -= c.a * c.omega * c.omega * S * cs;
  }
}

}  // namespace coral::lines
