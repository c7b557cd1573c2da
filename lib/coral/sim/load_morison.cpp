#include "coral/sim/load_morison.hpp"

#include <algorithm>
#include <cmath>

#include "coral/env/airy.hpp"
#include "coral/sim/load_common.hpp"

namespace coral::sim {

double CurrentProfile::speed_at(double d) const {
  if (depth.empty()) return 0.0;
  if (d <= depth.front()) return speed.front();
  if (d >= depth.back()) return speed.back();
  const auto it = std::upper_bound(depth.begin(), depth.end(), d);
  const size_t i = static_cast<size_t>(it - depth.begin());
  const double w = (d - depth[i - 1]) / (depth[i] - depth[i - 1]);
  return (1.0 - w) * speed[i - 1] + w * speed[i];
}

MorisonLoad::MorisonLoad(std::string name, int body, const hydro::MorisonBody& mb, const Vec3& x0, const Mat3& r0,
                         const env::WaveComponents& waves, CurrentProfile current, const MorisonOptions& options)
    : name_(std::move(name)), body_(body), current_(std::move(current)), opt_(options) {
  (void)x0;
  const Mat3 rt = r0.transpose();
  for (const auto& s : mb.strips()) {
    const auto& m = mb.members()[static_cast<size_t>(s.member)];
    Strip q;
    q.r = rt * s.r;
    q.t = rt * s.t;
    q.e1 = rt * s.e1;
    q.e2 = rt * s.e2;
    q.dl = s.dl;
    q.am_n = s.added_mass_normal;
    q.am_t = s.added_mass_axial;
    q.in_n = s.inertia_normal;
    q.cd1 = s.drag_e1;
    q.cd2 = s.drag_e2;
    q.cdt = s.drag_axial;
    q.full = s.full;
    q.buoyant = m.buoyancy;
    q.area_b = m.displaced_area();
    const double d = m.diameter, di = m.inner_diameter;
    q.iwp = d > 0 ? kPi * (std::pow(d, 4) - std::pow(di, 4)) / 64.0 : 0.0;
    strips_.push_back(q);
    size_ = std::max(size_, s.r.norm());
  }
  for (const auto& p : mb.points()) {
    Point q;
    q.r = rt * p.r;
    q.t = rt * p.t;
    q.normal = rt * p.normal;
    q.am = p.added_mass;
    q.cd = p.drag;
    q.pa = mb.members()[static_cast<size_t>(p.member)].buoyancy ? p.pressure_area : 0.0;
    q.full = p.full;
    points_.push_back(q);
  }
  for (size_t n = 0; n < waves.size(); ++n) {
    om_.push_back(waves.omega[n]);
    k_.push_back(waves.wave_number[n]);
    cb_.push_back(std::cos(waves.heading[n]));
    sb_.push_back(std::sin(waves.heading[n]));
    amp_.push_back(waves.complex_amplitude(n));
    const double e3 = env::is_infinite_depth(opt_.depth) ? 0.0 : std::exp(-2.0 * waves.wave_number[n] * opt_.depth);
    e2h_.push_back(e3);
    inv_m_.push_back(1.0 / (1.0 - e3));
    inv_p_.push_back(1.0 / (1.0 + e3));
  }
  ph_.assign(om_.size(), Complex(0.0, 0.0));
}

void MorisonLoad::phasors(double t) const {
  if (t == ph_time_) return;
  const double r = load_ramp(t, opt_.ramp);
  for (size_t n = 0; n < om_.size(); ++n) ph_[n] = r * amp_[n] * Complex(std::cos(om_[n] * t), std::sin(om_[n] * t));
  ph_time_ = t;
}

bool MorisonLoad::kinematics(const Vec3& p, double t, Vec3& u, Vec3& a, double& pressure) const {
  u.setZero();
  a.setZero();
  pressure = 0.0;
  const double h = opt_.depth;
  const bool deep = env::is_infinite_depth(h);
  if (!deep && p.z() < -h) return false;
  double z = p.z();
  phasors(t);
  if (opt_.wheeler && !om_.empty()) {
    double eta = 0.0;
    for (size_t n = 0; n < om_.size(); ++n) {
      const double arg = -k_[n] * (p.x() * cb_[n] + p.y() * sb_[n]);
      eta += (ph_[n] * Complex(std::cos(arg), std::sin(arg))).real();
    }
    if (z > eta) return false;
    z = deep ? z - eta : (z - eta) * h / (h + eta);
  } else if (z > 0.0) {
    return false;
  }
  for (size_t n = 0; n < om_.size(); ++n) {
    const double k = k_[n], w = om_[n];
    const double arg = -k * (p.x() * cb_[n] + p.y() * sb_[n]);
    const Complex c = ph_[n] * Complex(std::cos(arg), std::sin(arg));  // η-phasor at the point
    double fc, fs, fp;
    if (deep) {
      fc = fs = fp = std::exp(k * z);
    } else {
      // e^{-k(z+2h)} = e^{-2kh} / e^{kz}: one exponential per component and point
      const double e1 = std::exp(k * z), e3 = e2h_[n], e2 = e3 / e1;
      fc = (e1 + e2) * inv_m_[n];
      fs = (e1 - e2) * inv_m_[n];
      fp = (e1 + e2) * inv_p_[n];
    }
    const double uh = w * fc * c.real();                       // Re{ω fc c}
    const double uw = -w * fs * c.imag();                      // Re{i ω fs c}
    const double ah = -w * w * fc * c.imag();                  // Re{i ω · ω fc c}
    const double aw = -w * w * fs * c.real();                  // Re{i ω · i ω fs c}
    u.x() += uh * cb_[n];
    u.y() += uh * sb_[n];
    u.z() += uw;
    a.x() += ah * cb_[n];
    a.y() += ah * sb_[n];
    a.z() += aw;
    pressure += opt_.rho * opt_.g * fp * c.real();
  }
  if (current_.defined()) {
    const double sp = load_ramp(t, opt_.ramp) * current_.speed_at(-p.z());
    u.x() += sp * std::cos(current_.heading);
    u.y() += sp * std::sin(current_.heading);
  }
  return true;
}

Vec6 MorisonLoad::body_force(const BodyState& s, double time, Mat6* mass, Mat6* damping) const {
  Vec6 out = Vec6::Zero();
  const Vec3& w = s.angular_velocity;
  const double rho_g = opt_.rho * opt_.g;
  for (const Strip& q : strips_) {
    const Vec3 r = s.rotation * q.r;
    const Vec3 p = s.position + r;
    const Vec3 t = s.rotation * q.t;
    if (opt_.exact_buoyancy && q.buoyant) {
      // wetted part of the strip below z = 0 (linear in the strip coordinate)
      const double za = p.z() - 0.5 * q.dl * t.z(), zb = p.z() + 0.5 * q.dl * t.z();
      double frac, sc;  // wetted fraction, centroid coordinate in [-1/2, 1/2] of dl along t
      if (za <= 0 && zb <= 0) {
        frac = 1.0;
        sc = 0.0;
      } else if (za > 0 && zb > 0) {
        frac = 0.0;
        sc = 0.0;
      } else {
        const double s0 = -za / (zb - za);  // where z = 0, from end a (0..1)
        if (za <= 0) {
          frac = s0;
          sc = 0.5 * s0 - 0.5;
        } else {
          frac = 1.0 - s0;
          sc = 0.5 * (s0 + 1.0) - 0.5;
        }
        if (q.iwp > 0 && std::abs(t.z()) > 1e-6) {
          const Vec3 m = rho_g * q.iwp * t.cross(Vec3::UnitZ()) / t.z();
          out.tail<3>() += m;
        }
      }
      if (frac > 0) {
        const Vec3 f(0.0, 0.0, rho_g * q.area_b * q.dl * frac);
        const Vec3 rc = r + sc * q.dl * t;
        out.head<3>() += f;
        out.tail<3>() += rc.cross(f);
      }
    }
    Vec3 u, a;
    double pr;
    if (!kinematics(p, time, u, a, pr)) continue;
    const Vec3 wr = w.cross(r);
    const Vec3 pd = s.velocity + wr;
    const Vec3 pdd = s.acceleration + s.angular_acceleration.cross(r) + w.cross(wr);
    const Mat3 tt = t * t.transpose();
    const Mat3 pn = Mat3::Identity() - tt;
    Vec3 f = Vec3::Zero();
    Mat3 mp = Mat3::Zero(), dp = Mat3::Zero();
    if (q.full) {
      f += q.dl * (q.in_n * (pn * a) - q.am_n * (pn * pdd) + q.am_t * (tt * (a - pdd)));
      mp = q.dl * (q.am_n * pn + q.am_t * tt);
    }
    if (opt_.drag) {
      const Vec3 ur = u - pd;
      const Vec3 urn = pn * ur;
      const double an = urn.norm();
      const Vec3 e1 = s.rotation * q.e1, e2 = s.rotation * q.e2;
      const Mat3 e = q.cd1 * e1 * e1.transpose() + q.cd2 * e2 * e2.transpose();
      const Vec3 eu = e * ur;
      const double ut = t.dot(ur);
      f += q.dl * (an * eu + q.cdt * std::abs(ut) * ut * t);
      if (damping) {
        dp = q.dl * (an * e + 2.0 * q.cdt * std::abs(ut) * tt);
        if (an > 1e-12) dp += q.dl * eu * urn.transpose() / an;
      }
    }
    out.head<3>() += f;
    out.tail<3>() += r.cross(f);
    if (mass && q.full) *mass += hydro::point_matrix_to_body(mp, r);
    if (damping) {
      *damping += hydro::point_matrix_to_body(dp, r);
      if (q.full) {
        // centripetal part of p̈: −∂f/∂ω = M_p ((ω·r) I + ω rᵀ − 2 r ωᵀ)
        const Mat3 g = mp * (w.dot(r) * Mat3::Identity() + w * r.transpose() - 2.0 * r * w.transpose());
        damping->block<3, 3>(0, 3) += g;
        damping->block<3, 3>(3, 3) += skew(r) * g;
      }
    }
  }
  for (const Point& q : points_) {
    const Vec3 r = s.rotation * q.r;
    const Vec3 p = s.position + r;
    Vec3 u, a;
    double pr;
    if (!kinematics(p, time, u, a, pr)) continue;
    const Vec3 t = s.rotation * q.t;
    const Mat3 tt = t * t.transpose();
    const Vec3 wr = w.cross(r);
    const Vec3 pd = s.velocity + wr;
    const Vec3 pdd = s.acceleration + s.angular_acceleration.cross(r) + w.cross(wr);
    Vec3 f = Vec3::Zero();
    Mat3 mp = Mat3::Zero(), dp = Mat3::Zero();
    if (q.full) {
      f += q.am * (tt * (a - pdd));
      mp = q.am * tt;
      if (q.pa > 0) f -= pr * q.pa * (s.rotation * q.normal);
    }
    if (opt_.drag && q.cd > 0) {
      const double ut = t.dot(u - pd);
      f += q.cd * std::abs(ut) * ut * t;
      dp = 2.0 * q.cd * std::abs(ut) * tt;
    }
    out.head<3>() += f;
    out.tail<3>() += r.cross(f);
    if (mass && q.full) *mass += hydro::point_matrix_to_body(mp, r);
    if (damping) {
      *damping += hydro::point_matrix_to_body(dp, r);
      if (q.full) {
        const Mat3 g = mp * (w.dot(r) * Mat3::Identity() + w * r.transpose() - 2.0 * r * w.transpose());
        damping->block<3, 3>(0, 3) += g;
        damping->block<3, 3>(3, 3) += skew(r) * g;
      }
    }
  }
  return out;
}

void MorisonLoad::add(const SystemState& state, Eigen::Ref<VecX> force, LoadJacobian* jac) const {
  const BodyState& s = state.bodies[static_cast<size_t>(body_)];
  const int o = 6 * body_;
  if (!jac) {
    force.segment<6>(o) += body_force(s, state.time, nullptr, nullptr);
    return;
  }
  Mat6 m = Mat6::Zero(), d = Mat6::Zero();
  force.segment<6>(o) += body_force(s, state.time, &m, &d);
  jac->mass.block<6, 6>(o, o) += m;
  jac->damping.block<6, 6>(o, o) += d;
  add_fd_stiffness(s, body_, size_, [&](const BodyState& p) { return body_force(p, state.time, nullptr, nullptr); }, *jac);
}

}  // namespace coral::sim
