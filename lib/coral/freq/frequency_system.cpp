#include "coral/freq/frequency_system.hpp"

#include <cmath>

#include "coral/env/airy.hpp"

namespace coral::freq {

namespace {
Mat6 yaw_transform(double yaw) {
  Mat3 r = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  Mat6 t = Mat6::Zero();
  t.topLeftCorner<3, 3>() = r;
  t.bottomRightCorner<3, 3>() = r;
  return t;
}
}  // namespace

FrequencySystem::FrequencySystem(std::vector<BodyModel> bodies, std::vector<WamitGroup> groups,
                                 const hydro::Water& water)
    : bodies_(std::move(bodies)), groups_(std::move(groups)), water_(water) {
  const Eigen::Index n = static_cast<Eigen::Index>(ndof());
  mass_ = MatX::Zero(n, n);
  stiffness_ = MatX::Zero(n, n);
  damping_ = MatX::Zero(n, n);
  member_added_mass_ = MatX::Zero(n, n);
  for (size_t i = 0; i < bodies_.size(); ++i) {
    const Eigen::Index o = static_cast<Eigen::Index>(6 * i);
    mass_.block<6, 6>(o, o) = bodies_[i].mass;
    stiffness_.block<6, 6>(o, o) = bodies_[i].stiffness;
    damping_.block<6, 6>(o, o) = bodies_[i].damping;
    if (bodies_[i].members) member_added_mass_.block<6, 6>(o, o) = bodies_[i].members->added_mass();
  }
  for (const auto& g : groups_) {
    const Mat6 t = yaw_transform(g.yaw);
    group_transform_.push_back(t);
    if (!g.db->has_hydrostatics()) continue;
    const MatX& c = g.db->hydrostatics();
    for (size_t a = 0; a < g.bodies.size(); ++a)
      for (size_t b = 0; b < g.bodies.size(); ++b) {
        const Eigen::Index ra = 6 * g.db_bodies[a], rb = 6 * g.db_bodies[b];
        stiffness_.block<6, 6>(6 * g.bodies[a], 6 * g.bodies[b]) += t * c.block<6, 6>(ra, rb) * t.transpose();
      }
  }
}

void FrequencySystem::radiation(double omega, MatX& a, MatX& b) const {
  a = member_added_mass_;
  b.setZero(a.rows(), a.cols());
  for (size_t k = 0; k < groups_.size(); ++k) {
    const auto& g = groups_[k];
    const Mat6& t = group_transform_[k];
    const MatX ag = g.db->added_mass(omega);
    const MatX bg = g.db->damping(omega);
    for (size_t i = 0; i < g.bodies.size(); ++i)
      for (size_t j = 0; j < g.bodies.size(); ++j) {
        const Eigen::Index ri = 6 * g.db_bodies[i], rj = 6 * g.db_bodies[j];
        const Eigen::Index si = 6 * g.bodies[i], sj = 6 * g.bodies[j];
        a.block<6, 6>(si, sj) += t * ag.block<6, 6>(ri, rj) * t.transpose();
        b.block<6, 6>(si, sj) += t * bg.block<6, 6>(ri, rj) * t.transpose();
      }
  }
}

void FrequencySystem::excitation(double omega, double beta, CVecX& f) const {
  f.setZero(static_cast<Eigen::Index>(ndof()));
  const double k = env::wave_number(omega, water_.depth, water_.g);
  for (size_t gi = 0; gi < groups_.size(); ++gi) {
    const auto& g = groups_[gi];
    if (!g.db->has_excitation()) continue;
    const Mat6& t = group_transform_[gi];
    const double beta_wamit_deg = (beta - g.yaw) * kRadToDeg;
    const CVecX x = g.db->excitation(omega, beta_wamit_deg);
    // the WAMIT phases refer to its own origin; move them to the inertial origin
    const Complex shift = std::exp(Complex(0.0, -k * (g.origin.x() * std::cos(beta) + g.origin.y() * std::sin(beta))));
    for (size_t i = 0; i < g.bodies.size(); ++i) {
      const CVec6 xb = x.segment<6>(6 * g.db_bodies[i]);
      f.segment<6>(6 * g.bodies[i]) += shift * (t.cast<Complex>() * xb);
    }
  }
  for (size_t i = 0; i < bodies_.size(); ++i)
    if (bodies_[i].members) f.segment<6>(static_cast<Eigen::Index>(6 * i)) += bodies_[i].members->inertia_excitation(omega, beta);
}

std::pair<double, double> FrequencySystem::wamit_range() const {
  double lo = 0.0, hi = std::numeric_limits<double>::infinity();
  for (const auto& g : groups_) {
    const auto& w = g.db->omega();
    if (w.empty()) continue;
    lo = std::max(lo, w.front());
    hi = std::min(hi, w.back());
  }
  return {lo, hi};
}

bool FrequencySystem::has_drag() const {
  for (const auto& b : bodies_) {
    if (b.quadratic_damping.cwiseAbs().maxCoeff() > 0) return true;
    if (b.members && b.members->has_drag()) return true;
  }
  return false;
}

Mat6 weight_stiffness(double mass, const Vec3& cog, double g) {
  Mat6 c = Mat6::Zero();
  c(3, 3) = c(4, 4) = -mass * g * cog.z();
  c(3, 5) = mass * g * cog.x();
  c(4, 5) = mass * g * cog.y();
  return c;
}

}  // namespace coral::freq
