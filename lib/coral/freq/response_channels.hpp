#pragma once
/// Output quantities of the frequency-domain solution: the 6 DOFs of every body at its
/// reference point and the displacement / acceleration of named points (x = J_p X,
/// a = -omega^2 J_p X, J_p = [I, -skew(r_p)]), each as a linear functional of the 6N response.
#include <string>
#include <vector>

#include "coral/core/types.hpp"
#include "coral/freq/frequency_system.hpp"

namespace coral::freq {

/// A point on a body whose motion is reported.
struct OutputPoint {
  std::string name;
  int body = 0;
  Vec3 point = Vec3::Zero();  ///< body frame [m]
};

struct ResponseChannel {
  std::string body;      ///< body name
  std::string quantity;  ///< "surge" ... "yaw", or "<point>.x", "<point>.acc_z" ...
  std::string unit;      ///< unit of the response amplitude: m, deg, m/s^2
  std::string rao_unit;  ///< per unit wave amplitude: m/m, deg/m, (m/s^2)/m
  Eigen::RowVectorXd row;  ///< functional on the 6N vector (SI: rad for rotations)
  int omega_power = 0;   ///< 0 displacement, 2 acceleration ((i omega)^p)
  double scale = 1.0;    ///< SI -> output unit (rad -> deg)

  /// Complex amplitude per unit wave amplitude for response x at omega.
  Complex value(const CVecX& x, double omega) const;
};

/// The six DOF channels of every body followed by the point channels.
std::vector<ResponseChannel> make_channels(const FrequencySystem& sys, const std::vector<OutputPoint>& points);

}  // namespace coral::freq
