#include "coral/lines/line_waves.hpp"

#include <cmath>

#include "coral/env/airy.hpp"

namespace coral::lines {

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
