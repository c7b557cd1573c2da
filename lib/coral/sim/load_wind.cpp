#include "coral/sim/load_wind.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "coral/hydro/morison_member.hpp"
#include "coral/sim/load_common.hpp"

namespace coral::sim {

WindLoad::WindLoad(std::string name, int body, std::vector<WindArea> areas, std::vector<double> speed, double dt,
                   double heading, double ramp, bool relative)
    : name_(std::move(name)), body_(body), areas_(std::move(areas)), speed_(std::move(speed)), dt_(dt), ramp_(ramp),
      dir_(std::cos(heading), std::sin(heading), 0.0), relative_(relative) {
  if (speed_.empty()) throw std::invalid_argument("WindLoad: no wind speed");
  if (speed_.size() > 1 && !(dt_ > 0)) throw std::invalid_argument("WindLoad: dt must be > 0");
  for (const auto& a : areas_) size_ = std::max(size_, a.centre.norm());
}

double WindLoad::speed(double t) const {
  if (speed_.size() == 1) return speed_.front();
  const double x = t / dt_;
  if (x <= 0) return speed_.front();
  const auto n = speed_.size();
  if (x >= static_cast<double>(n - 1)) return speed_.back();
  const auto k = static_cast<size_t>(x);
  const double w = x - static_cast<double>(k);
  return (1.0 - w) * speed_[k] + w * speed_[k + 1];
}

Vec6 WindLoad::body_force(const BodyState& s, double t, Mat6* damping) const {
  Vec6 out = Vec6::Zero();
  const Vec3 v = load_ramp(t, ramp_) * speed(t) * dir_;
  for (const auto& a : areas_) {
    const Vec3 r = s.rotation * a.centre;
    Vec3 vr = v;
    if (relative_) {
      Vec3 pd = s.velocity + s.angular_velocity.cross(r);
      pd.z() = 0.0;
      vr -= pd;
    }
    const double m = vr.norm();
    const Vec3 f = a.coefficient * m * vr;
    out.head<3>() += f;
    out.tail<3>() += r.cross(f);
    if (damping && relative_ && m > 1e-12) {
      Mat3 d = a.coefficient * (m * Mat3::Identity() + vr * vr.transpose() / m);
      d.row(2).setZero();
      d.col(2).setZero();
      *damping += hydro::point_matrix_to_body(d, r);
    }
  }
  return out;
}

void WindLoad::add(const SystemState& state, Eigen::Ref<VecX> force, LoadJacobian* jac) const {
  const BodyState& s = state.bodies[static_cast<size_t>(body_)];
  const int o = 6 * body_;
  if (!jac) {
    force.segment<6>(o) += body_force(s, state.time, nullptr);
    return;
  }
  Mat6 d = Mat6::Zero();
  force.segment<6>(o) += body_force(s, state.time, &d);
  jac->damping.block<6, 6>(o, o) += d;
  add_fd_stiffness(s, body_, size_, [&](const BodyState& p) { return body_force(p, state.time, nullptr); }, *jac);
}

}  // namespace coral::sim
