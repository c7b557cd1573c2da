#pragma once
/// Basic numeric types of CORAL (SI units throughout the library).
#include <Eigen/Dense>
#include <complex>
#include <vector>

namespace coral {

using Complex = std::complex<double>;
using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using CVec6 = Eigen::Matrix<Complex, 6, 1>;
using CMat6 = Eigen::Matrix<Complex, 6, 6>;
using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;
using CVecX = Eigen::VectorXcd;
using CMatX = Eigen::MatrixXcd;

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kRadToDeg = 180.0 / kPi;
constexpr double kStandardGravity = 9.80665;  ///< [m/s^2]
constexpr Complex kI{0.0, 1.0};

/// Names of the six rigid-body degrees of freedom, 0-based index.
inline const char* dof_name(int dof) {
  static const char* names[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  return (dof >= 0 && dof < 6) ? names[dof] : "?";
}
/// True for rotational DOFs (roll, pitch, yaw; 0-based index 3..5).
inline bool is_rotation(int dof) { return dof % 6 >= 3; }

}  // namespace coral
