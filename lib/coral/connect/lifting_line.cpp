#include "coral/connect/lifting_line.hpp"

#include <algorithm>
#include <cmath>

#include "coral/core/interpolation.hpp"

namespace coral::connect {

LiftingLine::LiftingLine(std::string name, double ea, std::vector<double> times, std::vector<double> lengths,
                         double damping)
    : name_(std::move(name)), ea_(ea), c_(damping), times_(std::move(times)), lengths_(std::move(lengths)) {}

double LiftingLine::paid_out(double t) const {
  if (lengths_.size() == 1) return lengths_.front();
  return interp_linear(times_, lengths_, t);
}

double LiftingLine::local(double t, const RelativeState& s, Vec6& g, Mat6& K, Mat6& C) const {
  g.setZero();
  K.setZero();
  C.setZero();
  const double L = paid_out(t);
  const double l = s.u.norm();
  if (!(l > L) || l <= 0.0) return 0.0;
  const Vec3 e = s.u / l;
  const double ldot = e.dot(s.udot);
  const double T = ea_ * (l - L) / L + c_ * ldot;
  if (T <= 0.0) return 0.0;
  const Mat3 P = Mat3::Identity() - e * e.transpose();
  g.head<3>() = -T * e;
  K.topLeftCorner<3, 3>() = (ea_ / L) * e * e.transpose() + (T / l) * P + (c_ / l) * e * (P * s.udot).transpose();
  C.topLeftCorner<3, 3>() = c_ * e * e.transpose();
  return T;
}

void LiftingLine::evaluate(double t, const NodeState& a, const NodeState& b, ConnectorLoad& load) const {
  frame_.evaluate(a, b, load, [this, t](const RelativeState& s, Vec6& g, Mat6& K, Mat6& C) { local(t, s, g, K, C); });
}

bool LiftingLine::commit(double t, const NodeState& a, const NodeState& b) {
  const RelativeState s = frame_.state(a, b);
  Vec6 g;
  Mat6 K, C;
  last_[0] = local(t, s, g, K, C);
  last_[1] = s.u.norm();
  last_[2] = paid_out(t);
  last_[3] = last_[0] > 0.0 ? 0.0 : 1.0;
  return false;
}

std::vector<ConnectorChannel> LiftingLine::channels() const {
  return {{name_ + ".tension", "N"}, {name_ + ".distance", "m"}, {name_ + ".paid_out", "m"}, {name_ + ".slack", "-"}};
}

void LiftingLine::channel_values(double* out) const { std::copy(last_, last_ + 4, out); }

}  // namespace coral::connect
