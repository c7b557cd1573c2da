#include "coral/sim/rigid_body.hpp"

#include <cmath>

#include "coral/core/error.hpp"
#include "coral/core/rotation.hpp"

namespace coral::sim {

RigidBody RigidBody::from_radii(std::string name, double mass, const Vec3& cog, const Vec3& radii) {
  RigidBody b;
  b.name = std::move(name);
  b.mass = mass;
  b.cog = cog;
  b.inertia_cog = (mass * radii.cwiseProduct(radii)).asDiagonal();
  return b;
}

RigidBody RigidBody::from_mass_matrix(std::string name, const Mat6& m) {
  RigidBody b;
  b.name = std::move(name);
  b.mass = m(0, 0);
  if (!(b.mass > 0.0)) throw ConfigError("body '" + b.name + "': mass matrix M11 must be > 0");
  // M_tr = −m [b_g×]: entries (1,5) = m z… read as in io/case_bodies.cpp
  b.cog = Vec3(m(1, 5), m(2, 3), m(0, 4)) / b.mass;
  const Mat3 irr = 0.5 * (m.bottomRightCorner<3, 3>() + m.bottomRightCorner<3, 3>().transpose());
  b.inertia_cog = irr - b.mass * (b.cog.squaredNorm() * Mat3::Identity() - b.cog * b.cog.transpose());
  const Mat3 mtt = m.topLeftCorner<3, 3>();
  if ((mtt - b.mass * Mat3::Identity()).norm() > 1e-9 * b.mass)
    throw ConfigError("body '" + b.name +
                      "': mass_matrix translational block is not m·1; a rigid body has isotropic mass "
                      "(put added mass in the hydrodynamic data)");
  return b;
}

Mat6 RigidBody::mass_matrix() const {
  Mat6 m = Mat6::Zero();
  m.topLeftCorner<3, 3>() = mass * Mat3::Identity();
  m.topRightCorner<3, 3>() = -mass * skew(cog);
  m.bottomLeftCorner<3, 3>() = mass * skew(cog);
  m.bottomRightCorner<3, 3>() = inertia_cog + mass * (cog.squaredNorm() * Mat3::Identity() - cog * cog.transpose());
  return m;
}

void RigidBody::check() const {
  if (!(mass > 0.0) || !std::isfinite(mass)) throw ConfigError("body '" + name + "': mass must be > 0");
  const Mat3 s = 0.5 * (inertia_cog + inertia_cog.transpose());
  Eigen::SelfAdjointEigenSolver<Mat3> es(s);
  if (!(es.eigenvalues().minCoeff() > 0.0))
    throw ConfigError("body '" + name + "': inertia about the CoG must be positive definite (smallest eigenvalue " +
                      std::to_string(es.eigenvalues().minCoeff()) + " kg m^2)");
}

Mat3 so3_exp(const Vec3& t) {
  const double a2 = t.squaredNorm();
  const Mat3 k = skew(t);
  double s, c;  // sin(a)/a, (1 − cos a)/a²
  if (a2 < 1e-8) {
    s = 1.0 - a2 / 6.0 + a2 * a2 / 120.0;
    c = 0.5 - a2 / 24.0 + a2 * a2 / 720.0;
  } else {
    const double a = std::sqrt(a2);
    s = std::sin(a) / a;
    c = (1.0 - std::cos(a)) / a2;
  }
  return Mat3::Identity() + s * k + c * k * k;
}

Vec3 so3_log(const Mat3& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.angle() * aa.axis();
}

Mat3 so3_left_jacobian(const Vec3& t) {
  const double a2 = t.squaredNorm();
  const Mat3 k = skew(t);
  double c, d;  // (1 − cos a)/a², (a − sin a)/a³
  if (a2 < 1e-8) {
    c = 0.5 - a2 / 24.0 + a2 * a2 / 720.0;
    d = 1.0 / 6.0 - a2 / 120.0 + a2 * a2 / 5040.0;
  } else {
    const double a = std::sqrt(a2);
    c = (1.0 - std::cos(a)) / a2;
    d = (a - std::sin(a)) / (a2 * a);
  }
  return Mat3::Identity() + c * k + d * k * k;
}

}  // namespace coral::sim
