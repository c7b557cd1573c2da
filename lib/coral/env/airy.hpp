#pragma once
/// Linear (Airy) wave theory in finite or infinite depth (e.g. Newman 1977 §6.2; Dean & Dalrymple 1991 ch. 3).
///
/// Convention (DESIGN.md): z up from the mean water level, heading beta = direction of propagation,
/// counter-clockwise from +x [rad]; a wave of complex amplitude A at the origin has
///   eta(x, y, t) = Re{ A exp(i(omega t - k (x cos beta + y sin beta))) },
/// and every quantity Q is Re{ Q_hat exp(i omega t) }. Per unit amplitude (A = 1) at (x, y, z),
/// with E = exp(-i k (x cos beta + y sin beta)):
///   potential   Phi = (i g / omega) cosh k(z+h) / cosh kh  E            [m^2/s per m]
///   velocity    u = omega cosh k(z+h)/sinh kh E (cos beta, sin beta),
///               w = i omega sinh k(z+h)/sinh kh E                        [m/s per m]
///   acceleration  i omega (u, v, w)                                      [m/s^2 per m]
///   dynamic pressure  p = -rho dPhi/dt = rho g cosh k(z+h)/cosh kh E    [Pa per m]
/// (infinite depth: all depth ratios become exp(k z)). The ratios are evaluated in exponential
/// form, e.g. cosh k(z+h)/cosh kh = (e^{kz} + e^{-k(z+2h)}) / (1 + e^{-2kh}), so nothing overflows
/// in deep water. Linear theory holds below the mean level: points with z > 0 (and points below
/// the seabed, z < -h) get zero kinematics and `wet = false`.
#include <Eigen/Dense>

#include "coral/core/types.hpp"

namespace coral::env {

/// True when depth means "infinite": depth <= 0 or +inf. (NaN depth: std::invalid_argument.)
bool is_infinite_depth(double depth);

/// Wave number k [rad/m] solving omega^2 = g k tanh(k h) (h = depth [m]); deep water k = omega^2/g.
/// Newton iteration on x tanh x = omega^2 h / g from Guo's (2002) explicit start
/// x0 = y (1 - exp(-y^1.25))^-0.4; converges to ~1e-15 relative in <= 4 steps.
/// omega >= 0 [rad/s] (std::invalid_argument otherwise); omega = 0 gives 0.
double wave_number(double omega, double depth, double g = kStandardGravity);

/// Group velocity c_g = (omega / k) / 2 (1 + 2kh / sinh 2kh) [m/s] (deep water: g / (2 omega)); omega > 0.
double group_velocity(double omega, double depth, double g = kStandardGravity);

/// Complex amplitudes per unit wave amplitude at one point (formulas in the file comment).
struct AiryKinematics {
  Complex eta{0.0, 0.0};        ///< surface elevation above the point's (x, y) [m/m]
  Complex potential{0.0, 0.0};  ///< velocity potential [m^2/s per m]
  Eigen::Vector3cd velocity = Eigen::Vector3cd::Zero();      ///< [m/s per m]
  Eigen::Vector3cd acceleration = Eigen::Vector3cd::Zero();  ///< [m/s^2 per m]
  Complex pressure{0.0, 0.0};   ///< dynamic pressure [Pa per m]
  bool wet = false;             ///< false above z = 0 or below the seabed (all fields except eta zero)
};

/// One linear wave component: frequency, heading and depth fixed, k solved once.
class AiryWave {
 public:
  /// omega > 0 [rad/s], heading [rad], depth [m] (<= 0 or inf: infinite), g [m/s^2], rho [kg/m^3].
  AiryWave(double omega, double heading, double depth, double g = kStandardGravity, double rho = 1025.0);
  double omega() const { return omega_; }
  double heading() const { return heading_; }
  double depth() const { return depth_; }
  double wave_number() const { return k_; }
  double wavelength() const { return kTwoPi / k_; }
  bool infinite_depth() const { return deep_; }
  /// exp(-i k (x cos beta + y sin beta)) [m/m].
  Complex elevation(double x, double y) const;
  /// Kinematics at p = (x, y, z) [m].
  AiryKinematics at(const Vec3& p) const;

 private:
  double omega_, heading_, depth_, g_, rho_, k_;
  bool deep_;
};

}  // namespace coral::env
