#include "coral/freq/response_channels.hpp"

#include "coral/core/rotation.hpp"

namespace coral::freq {

Complex ResponseChannel::value(const CVecX& x, double omega) const {
  Complex v = row.cast<Complex>() * x;
  if (omega_power == 2) v *= -omega * omega;
  return scale * v;
}

std::vector<ResponseChannel> make_channels(const FrequencySystem& sys, const std::vector<OutputPoint>& points) {
  const Eigen::Index n = static_cast<Eigen::Index>(sys.ndof());
  std::vector<ResponseChannel> out;
  for (size_t b = 0; b < sys.nbody(); ++b) {
    for (int d = 0; d < 6; ++d) {
      ResponseChannel c;
      c.body = sys.bodies()[b].name;
      c.quantity = dof_name(d);
      const bool rot = is_rotation(d);
      c.unit = rot ? "deg" : "m";
      c.rao_unit = rot ? "deg/m" : "m/m";
      c.scale = rot ? kRadToDeg : 1.0;
      c.row = Eigen::RowVectorXd::Zero(n);
      c.row(static_cast<Eigen::Index>(6 * b + d)) = 1.0;
      out.push_back(std::move(c));
    }
  }
  static const char* axes[3] = {"x", "y", "z"};
  for (const auto& p : points) {
    const BodyModel& body = sys.bodies()[static_cast<size_t>(p.body)];
    const Eigen::Matrix<double, 3, 6> j = point_jacobian(body.rotation * p.point);
    for (int kind = 0; kind < 2; ++kind)
      for (int a = 0; a < 3; ++a) {
        ResponseChannel c;
        c.body = body.name;
        c.quantity = p.name + (kind == 0 ? "." : ".acc_") + axes[a];
        c.unit = kind == 0 ? "m" : "m/s^2";
        c.rao_unit = kind == 0 ? "m/m" : "(m/s^2)/m";
        c.omega_power = kind == 0 ? 0 : 2;
        c.row = Eigen::RowVectorXd::Zero(n);
        c.row.segment<6>(static_cast<Eigen::Index>(6 * p.body)) = j.row(a);
        out.push_back(std::move(c));
      }
  }
  return out;
}

}  // namespace coral::freq
