#include "coral/core/rotation.hpp"

#include <algorithm>
#include <cmath>

namespace coral {

Mat3 rotation_from_euler(const Vec3& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
      .toRotationMatrix();
}

Vec3 euler_from_rotation(const Mat3& r) {
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  const double roll = std::atan2(r(2, 1), r(2, 2));
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  return {roll, pitch, yaw};
}

Eigen::Matrix<double, 3, 6> point_jacobian(const Vec3& p) {
  Eigen::Matrix<double, 3, 6> j;
  j.leftCols<3>().setIdentity();
  j.rightCols<3>() = -skew(p);
  return j;
}

Mat6 rigid_transfer(const Vec3& p) {
  Mat6 t = Mat6::Identity();
  t.topRightCorner<3, 3>() = -skew(p);
  return t;
}

}  // namespace coral
