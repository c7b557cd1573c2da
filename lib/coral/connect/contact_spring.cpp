#include "coral/connect/contact_spring.hpp"

#include <algorithm>
#include <cmath>

namespace coral::connect {

Mat3 frame_from_axis(const Vec3& n_in) {
  const Vec3 n = n_in.normalized();
  const Vec3 helper = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 e1 = (helper - helper.dot(n) * n).normalized();
  const Vec3 e2 = n.cross(e1);
  Mat3 r;
  r.col(0) = e1;
  r.col(1) = e2;
  r.col(2) = n;
  return r;
}

double ContactLaw::curve(double delta, double* slope) const {
  if (deflection.empty()) {
    *slope = stiffness;
    return stiffness * delta;
  }
  const size_t n = deflection.size();
  size_t i = 0;
  while (i + 2 < n && delta > deflection[i + 1]) ++i;
  const double k = (force[i + 1] - force[i]) / (deflection[i + 1] - deflection[i]);
  *slope = k;
  return force[i] + k * (delta - deflection[i]);
}

ContactSpring::ContactSpring(std::string name, ContactLaw law, const Vec3& normal)
    : name_(std::move(name)), law_(std::move(law)) {
  frame_.Rs = frame_from_axis(normal);
}

double ContactSpring::local(const RelativeState& s, Vec6& g, Mat6& K, Mat6& C) const {
  g.setZero();
  K.setZero();
  C.setZero();
  const double delta = -s.u.z() - law_.gap;
  if (delta <= 0.0) return 0.0;
  double kF;
  const double F = law_.curve(delta, &kF);
  const double N = F - law_.damping * s.udot.z();
  if (N <= 0.0) return 0.0;
  g[2] = N;
  K(2, 2) = kF;  // ∂N/∂u_z = −kF
  C(2, 2) = law_.damping;
  if (law_.friction > 0.0) {
    const Eigen::Vector2d vt = s.udot.head<2>();
    const double e = law_.friction_width;
    const double q = std::sqrt(vt.squaredNorm() + e * e);
    const Eigen::Vector2d sv = vt / q;
    const double mu = law_.friction;
    g.head<2>() = -mu * N * sv;
    // ∂f_t/∂u_z = −μ sv ∂N/∂u_z = μ sv kF;  ∂f_t/∂u̇_z = μ sv c.
    K.block<2, 1>(0, 2) = -mu * kF * sv;
    C.block<2, 1>(0, 2) = -mu * law_.damping * sv;
    C.block<2, 2>(0, 0) = mu * N * (Eigen::Matrix2d::Identity() / q - vt * vt.transpose() / (q * q * q));
  }
  return N;
}

void ContactSpring::evaluate(double /*t*/, const NodeState& a, const NodeState& b, ConnectorLoad& load) const {
  frame_.evaluate(a, b, load, [this](const RelativeState& s, Vec6& g, Mat6& K, Mat6& C) { local(s, g, K, C); });
}

bool ContactSpring::commit(double /*t*/, const NodeState& a, const NodeState& b) {
  const RelativeState s = frame_.state(a, b);
  Vec6 g;
  Mat6 K, C;
  const double N = local(s, g, K, C);
  last_[0] = -s.u.z() - law_.gap;
  last_[1] = N;
  last_[2] = g.head<2>().norm();
  last_[3] = N > 0.0 ? 1.0 : 0.0;
  return false;
}

std::vector<ConnectorChannel> ContactSpring::channels() const {
  return {{name_ + ".deflection", "m"}, {name_ + ".normal_force", "N"}, {name_ + ".friction_force", "N"},
          {name_ + ".contact", "-"}};
}

void ContactSpring::channel_values(double* out) const { std::copy(last_, last_ + 4, out); }

}  // namespace coral::connect
