#include "coral/env/airy.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace coral::env {

bool is_infinite_depth(double depth) {
  if (std::isnan(depth)) throw std::invalid_argument("is_infinite_depth: depth is NaN");
  return depth <= 0.0 || std::isinf(depth);
}

double wave_number(double omega, double depth, double g) {
  if (!(omega >= 0.0) || !std::isfinite(omega))
    throw std::invalid_argument("wave_number: omega must be finite and >= 0");
  if (!(g > 0.0)) throw std::invalid_argument("wave_number: g must be > 0");
  const double k0 = omega * omega / g;
  if (is_infinite_depth(depth) || omega == 0.0) return k0;
  const double y = k0 * depth;
  double x = y / std::pow(-std::expm1(-std::pow(y, 1.25)), 0.4);  // Guo (2002) start
  for (int it = 0; it < 50; ++it) {
    const double t = std::tanh(x);
    const double f = x * t - y, fp = t + x * (1.0 - t * t);
    const double dx = f / fp;
    x -= dx;
    if (std::abs(dx) <= 1e-15 * x) break;
  }
  return x / depth;
}

double group_velocity(double omega, double depth, double g) {
  if (!(omega > 0.0)) throw std::invalid_argument("group_velocity: omega must be > 0");
  const double k = wave_number(omega, depth, g);
  if (is_infinite_depth(depth)) return 0.5 * omega / k;
  const double kh2 = 2.0 * k * depth;
  const double ratio = kh2 > 700.0 ? 0.0 : kh2 / std::sinh(kh2);
  return 0.5 * (omega / k) * (1.0 + ratio);
}

AiryWave::AiryWave(double omega, double heading, double depth, double g, double rho)
    : omega_(omega), heading_(heading), depth_(depth), g_(g), rho_(rho) {
  if (!(omega > 0.0) || !std::isfinite(omega)) throw std::invalid_argument("AiryWave: omega must be > 0");
  deep_ = is_infinite_depth(depth);
  k_ = env::wave_number(omega, depth, g);
}

Complex AiryWave::elevation(double x, double y) const {
  const double phase = -k_ * (x * std::cos(heading_) + y * std::sin(heading_));
  return {std::cos(phase), std::sin(phase)};
}

AiryKinematics AiryWave::at(const Vec3& p) const {
  AiryKinematics q;
  q.eta = elevation(p.x(), p.y());
  const double z = p.z();
  if (z > 0.0 || (!deep_ && z < -depth_)) return q;
  q.wet = true;
  // Depth ratios cosh k(z+h)/cosh kh, sinh k(z+h)/sinh kh, cosh k(z+h)/sinh kh in overflow-free form.
  double cc, ss, cs;
  const double e1 = std::exp(k_ * z);
  if (deep_) {
    cc = ss = cs = e1;
  } else {
    const double e2 = std::exp(-k_ * (z + 2.0 * depth_));
    const double den_s = -std::expm1(-2.0 * k_ * depth_);  // 1 - e^{-2kh}
    cc = (e1 + e2) / (1.0 + std::exp(-2.0 * k_ * depth_));
    ss = e1 * -std::expm1(-2.0 * k_ * (z + depth_)) / den_s;
    cs = (e1 + e2) / den_s;
  }
  const double cb = std::cos(heading_), sb = std::sin(heading_);
  q.potential = kI * (g_ / omega_) * cc * q.eta;
  q.velocity = Eigen::Vector3cd(omega_ * cs * cb * q.eta, omega_ * cs * sb * q.eta, kI * omega_ * ss * q.eta);
  q.acceleration = kI * omega_ * q.velocity;
  q.pressure = rho_ * g_ * cc * q.eta;
  return q;
}

}  // namespace coral::env
