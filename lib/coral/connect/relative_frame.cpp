#include "coral/connect/relative_frame.hpp"

#include <cmath>

namespace coral::connect {

Vec3 rotation_log(const Mat3& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.angle() * aa.axis();
}

Mat3 rotation_exp(const Vec3& phi) {
  const double a = phi.norm();
  if (a < 1e-300) return Mat3::Identity();
  return Eigen::AngleAxisd(a, phi / a).toRotationMatrix();
}

Mat3 inverse_left_jacobian(const Vec3& phi) {
  const double t = phi.norm();
  const Mat3 P = skew(phi);
  double c;
  if (t < 1e-4) {
    c = 1.0 / 12.0 + t * t / 720.0;  // series of 1/t² − (1+cos t)/(2 t sin t)
  } else {
    c = 1.0 / (t * t) - (1.0 + std::cos(t)) / (2.0 * t * std::sin(t));
  }
  return Mat3::Identity() - 0.5 * P + c * P * P;
}

void RelativeFrame::set_rest(const NodeState& a, const NodeState& b) {
  const Mat3 S = a.rotation * Rs;
  u0 = S.transpose() * (b.position - a.position);
  C0 = a.rotation.transpose() * b.rotation;
}

RelativeState RelativeFrame::state(const NodeState& a, const NodeState& b) const {
  RelativeState s;
  s.S = a.rotation * Rs;
  s.d = b.position - a.position;
  s.w = b.velocity - a.velocity - a.angular_velocity.cross(s.d);
  s.u = s.S.transpose() * s.d - u0;
  s.udot = s.S.transpose() * s.w;
  s.omega_a = a.angular_velocity;
  s.omega_b = b.angular_velocity;
  s.rotations = rotations;
  if (rotations) {
    const Mat3 E = Rs.transpose() * a.rotation.transpose() * b.rotation * C0.transpose() * Rs;
    s.phi = rotation_log(E);
    s.Jinv = inverse_left_jacobian(s.phi);
    s.omega_r = s.S.transpose() * (b.angular_velocity - a.angular_velocity);
  }
  return s;
}

void RelativeFrame::assemble(const RelativeState& s, const Vec6& g, const Mat6& Kl, const Mat6& Cl,
                             ConnectorLoad& load) const {
  using M6x12 = Eigen::Matrix<double, 6, 12>;
  using M12x6 = Eigen::Matrix<double, 12, 6>;
  const Mat3 St = s.S.transpose();
  const Vec3 FB = s.S * g.head<3>();
  const Vec3 MB = s.S * g.tail<3>();
  const Mat3 sd = skew(s.d);

  // Loads on A and B.
  load.force.segment<3>(0) = -FB;
  load.force.segment<3>(3) = -MB - s.d.cross(FB);
  load.force.segment<3>(6) = FB;
  load.force.segment<3>(9) = MB;

  // δq = G δx (positions), δq̇ = H δx + D δv.
  M6x12 G = M6x12::Zero(), H = M6x12::Zero(), D = M6x12::Zero();
  G.block<3, 3>(0, 0) = -St;
  G.block<3, 3>(0, 3) = St * sd;
  G.block<3, 3>(0, 6) = St;
  D.topRows<3>() = G.topRows<3>();
  // ∂(−ω_A × d)/∂ω_A = skew(d): already in D through the copy of G's translation rows.
  const Mat3 swa = St * skew(s.omega_a);
  H.block<3, 3>(0, 0) = swa;
  H.block<3, 3>(0, 3) = St * skew(s.w);
  H.block<3, 3>(0, 6) = -swa;
  if (s.rotations) {
    G.block<3, 3>(3, 3) = -s.Jinv * St;
    G.block<3, 3>(3, 9) = s.Jinv * St;
    D.block<3, 3>(3, 3) = -St;
    D.block<3, 3>(3, 9) = St;
    H.block<3, 3>(3, 3) = St * skew(s.omega_b - s.omega_a);
  }

  M12x6 T = M12x6::Zero();
  T.block<3, 3>(0, 0) = -Mat3::Identity();
  T.block<3, 3>(3, 0) = -sd;
  T.block<3, 3>(3, 3) = -Mat3::Identity();
  T.block<3, 3>(6, 0) = Mat3::Identity();
  T.block<3, 3>(9, 3) = Mat3::Identity();

  Mat6 Sig = Mat6::Zero();
  Sig.topLeftCorner<3, 3>() = s.S;
  Sig.bottomRightCorner<3, 3>() = s.S;

  M6x12 R = M6x12::Zero();  // ∂(Σ g)/∂x from the rotation of S with node A
  R.block<3, 3>(0, 3) = -skew(FB);
  R.block<3, 3>(3, 3) = -skew(MB);

  // fixed small sizes: coefficient-based products (Eigen otherwise picks its blocked GEMM kernel
  // for these, whose packing cost ~1 % of a coupled spar run)
  const M12x6 TS = T.lazyProduct(Sig);
  const M6x12 KG = Kl.lazyProduct(G) + Cl.lazyProduct(H);
  load.stiffness.noalias() = TS.lazyProduct(KG);
  load.stiffness.noalias() -= T.lazyProduct(R);
  const Mat3 sF = skew(FB);
  load.stiffness.block<3, 3>(3, 0) += sF;
  load.stiffness.block<3, 3>(3, 6) -= sF;
  const M6x12 CD = Cl.lazyProduct(D);
  load.damping.noalias() = TS.lazyProduct(CD);
}

}  // namespace coral::connect
