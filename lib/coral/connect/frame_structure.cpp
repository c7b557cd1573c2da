#include "coral/connect/frame_structure.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "coral/connect/relative_frame.hpp"
#include "coral/core/error.hpp"

namespace coral::connect {

int FrameStructure::add_node(const Vec3& position) {
  positions_.push_back(position);
  fixed_.push_back({false, false, false, false, false, false});
  masses_.push_back(0.0);
  return nodes() - 1;
}

int FrameStructure::add_member(int a, int b, const FrameSection& s, double roll, int elements) {
  if (elements < 1) throw ConfigError("frame member needs at least one element");
  const int member = static_cast<int>(member_nodes_.size());
  const Vec3 xa = positions_.at(a), xb = positions_.at(b);
  const Mat3 lam = frame_axes(xa, xb, roll);
  const double L = (xb - xa).norm() / elements;
  std::vector<int> chain{a};
  for (int i = 1; i < elements; ++i) chain.push_back(add_node(xa + (xb - xa) * (static_cast<double>(i) / elements)));
  chain.push_back(b);
  for (int i = 0; i < elements; ++i) elements_.push_back({chain[i], chain[i + 1], member, s, L, lam});
  member_nodes_.push_back(chain);
  return member;
}

void FrameStructure::fix(int node, std::array<bool, 6> dofs) {
  for (int k = 0; k < 6; ++k) fixed_.at(node)[k] = fixed_.at(node)[k] || dofs[k];
}

void FrameStructure::add_mass(int node, double mass) { masses_.at(node) += mass; }

MatX FrameStructure::stiffness() const {
  MatX K = MatX::Zero(dofs(), dofs());
  for (const auto& e : elements_) {
    const Mat12 T = frame_transform(e.axes);
    const Mat12 Ke = T.transpose() * frame_local_stiffness(e.section, e.length) * T;
    const int base[2] = {6 * e.n1, 6 * e.n2};
    for (int p = 0; p < 2; ++p)
      for (int q = 0; q < 2; ++q) K.block<6, 6>(base[p], base[q]) += Ke.block<6, 6>(6 * p, 6 * q);
  }
  return K;
}

MatX FrameStructure::mass() const {
  MatX M = MatX::Zero(dofs(), dofs());
  for (const auto& e : elements_) {
    const Mat12 T = frame_transform(e.axes);
    const Mat12 Me = T.transpose() * frame_local_mass(e.section, e.length) * T;
    const int base[2] = {6 * e.n1, 6 * e.n2};
    for (int p = 0; p < 2; ++p)
      for (int q = 0; q < 2; ++q) M.block<6, 6>(base[p], base[q]) += Me.block<6, 6>(6 * p, 6 * q);
  }
  for (int n = 0; n < nodes(); ++n)
    for (int k = 0; k < 3; ++k) M(6 * n + k, 6 * n + k) += masses_[n];
  return M;
}

std::vector<int> FrameStructure::free_dofs() const {
  std::vector<int> f;
  for (int n = 0; n < nodes(); ++n)
    for (int k = 0; k < 6; ++k)
      if (!fixed_[n][k]) f.push_back(6 * n + k);
  return f;
}

std::vector<double> FrameStructure::natural_frequencies(int n, MatX* modes) const {
  const std::vector<int> f = free_dofs();
  const MatX K = stiffness(), M = mass();
  const int m = static_cast<int>(f.size());
  MatX Kf(m, m), Mf(m, m);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      Kf(i, j) = K(f[i], f[j]);
      Mf(i, j) = M(f[i], f[j]);
    }
  Eigen::GeneralizedSelfAdjointEigenSolver<MatX> es(Kf, Mf);
  if (es.info() != Eigen::Success)
    throw NumericalError("frame structure: eigen solution failed (mass matrix not positive definite: massless DOFs?)");
  std::vector<double> w;
  for (int i = 0; i < std::min(n, m); ++i) w.push_back(std::sqrt(std::max(0.0, es.eigenvalues()[i])));
  if (modes) {
    modes->setZero(dofs(), std::min(n, m));
    for (int i = 0; i < std::min(n, m); ++i)
      for (int j = 0; j < m; ++j) (*modes)(f[j], i) = es.eigenvectors()(j, i);
  }
  return w;
}

VecX FrameStructure::solve_static(const VecX& loads) const {
  const std::vector<int> f = free_dofs();
  const MatX K = stiffness();
  const int m = static_cast<int>(f.size());
  MatX Kf(m, m);
  VecX Ff(m);
  for (int i = 0; i < m; ++i) {
    Ff[i] = loads[f[i]];
    for (int j = 0; j < m; ++j) Kf(i, j) = K(f[i], f[j]);
  }
  Eigen::LDLT<MatX> ldlt(Kf);
  if (ldlt.info() != Eigen::Success) throw NumericalError("frame structure: singular stiffness (mechanism?)");
  const VecX uf = ldlt.solve(Ff);
  VecX u = VecX::Zero(dofs());
  for (int i = 0; i < m; ++i) u[f[i]] = uf[i];
  return u;
}

std::vector<FrameEndForces> FrameStructure::end_forces(const VecX& u) const {
  std::vector<FrameEndForces> out;
  for (const auto& e : elements_) {
    Vec12 ue;
    ue << u.segment<6>(6 * e.n1), u.segment<6>(6 * e.n2);
    out.push_back(frame_end_forces(e.section, e.length, e.axes, ue));
  }
  return out;
}

// ---------------------------------------------------------------------------------------------

BeamConnector::BeamConnector(std::string name, const NodeState& rest_a, const NodeState& rest_b,
                             const FrameSection& s, double roll, int elements, double damping_ratio_stiffness)
    : name_(std::move(name)), rest_a_(rest_a), rest_b_(rest_b), section_(s), beta_(damping_ratio_stiffness) {
  FrameStructure fs;
  const int a = fs.add_node(rest_a.position), b = fs.add_node(rest_b.position);
  fs.add_member(a, b, s, roll, elements);
  length_ = (rest_b.position - rest_a.position).norm();
  axes_ = frame_axes(rest_a.position, rest_b.position, roll);
  const MatX K = fs.stiffness(), M = fs.mass();
  const int n = fs.dofs(), ni = n - 12;
  // Boundary DOFs are nodes 0 and 1 (0..11); condense the internal ones (Guyan).
  if (ni == 0) {
    Kc_ = K.topLeftCorner<12, 12>();
    Mc_ = M.topLeftCorner<12, 12>();
  } else {
    const MatX Kbb = K.topLeftCorner(12, 12), Kbi = K.topRightCorner(12, ni), Kii = K.bottomRightCorner(ni, ni);
    const MatX X = Kii.ldlt().solve(Kbi.transpose());  // internal = −X boundary
    MatX Tg(n, 12);
    Tg.topRows(12).setIdentity();
    Tg.bottomRows(ni) = -X;
    Kc_ = Kbb - Kbi * X;
    Mc_ = Tg.transpose() * M * Tg;
  }
}

Vec12 BeamConnector::displacement(const NodeState& a, const NodeState& b, Mat3* Ja, Mat3* Jb) const {
  Vec12 u;
  const Vec3 ta = rotation_log(a.rotation * rest_a_.rotation.transpose());
  const Vec3 tb = rotation_log(b.rotation * rest_b_.rotation.transpose());
  u << a.position - rest_a_.position, ta, b.position - rest_b_.position, tb;
  if (Ja) *Ja = inverse_left_jacobian(ta);
  if (Jb) *Jb = inverse_left_jacobian(tb);
  return u;
}

void BeamConnector::evaluate(double /*t*/, const NodeState& a, const NodeState& b, ConnectorLoad& load) const {
  Mat3 Ja, Jb;
  const Vec12 u = displacement(a, b, &Ja, &Jb);
  Vec12 v;
  v << a.velocity, a.angular_velocity, b.velocity, b.angular_velocity;
  load.force.noalias() = -Kc_ * u - beta_ * (Kc_ * v);
  load.stiffness = Kc_;
  load.stiffness.middleCols<3>(3) = Kc_.middleCols<3>(3) * Ja;
  load.stiffness.middleCols<3>(9) = Kc_.middleCols<3>(9) * Jb;
  load.damping = beta_ * Kc_;
}

bool BeamConnector::commit(double /*t*/, const NodeState& a, const NodeState& b) {
  const Vec12 u = displacement(a, b, nullptr, nullptr);
  // End forces of the equivalent single element (exact for end loads on a prismatic member).
  const FrameEndForces f = frame_end_forces(section_, length_, axes_, u);
  std::copy(f.local.data(), f.local.data() + 12, last_);
  last_[12] = f.stress[0];
  last_[13] = f.stress[1];
  return false;
}

std::vector<ConnectorChannel> BeamConnector::channels() const {
  std::vector<ConnectorChannel> c;
  const char* comp[6] = {"N", "Vy", "Vz", "T", "My", "Mz"};
  const char* unit[6] = {"N", "N", "N", "N m", "N m", "N m"};
  for (int e = 0; e < 2; ++e)
    for (int k = 0; k < 6; ++k) c.push_back({name_ + ".end" + std::to_string(e + 1) + "." + comp[k], unit[k]});
  c.push_back({name_ + ".stress1", "Pa"});
  c.push_back({name_ + ".stress2", "Pa"});
  return c;
}

void BeamConnector::channel_values(double* out) const { std::copy(last_, last_ + 14, out); }

}  // namespace coral::connect
