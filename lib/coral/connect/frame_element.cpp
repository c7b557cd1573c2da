#include "coral/connect/frame_element.hpp"

#include <cmath>

namespace coral::connect {

namespace {

/// Adds a 4x4 bending block at DOFs (i0, i1, i2, i3).
void put(Mat12& K, const int idx[4], const double b[4][4]) {
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) K(idx[r], idx[c]) += b[r][c];
}

}  // namespace

Mat12 frame_local_stiffness(const FrameSection& s, double L) {
  Mat12 K = Mat12::Zero();
  const double ka = s.E * s.A / L, kt = s.G * s.J / L;
  K(0, 0) = K(6, 6) = ka;
  K(0, 6) = K(6, 0) = -ka;
  K(3, 3) = K(9, 9) = kt;
  K(3, 9) = K(9, 3) = -kt;
  const double L2 = L * L;
  {  // x–y plane: v, θz (EI_z)
    const double c = s.E * s.Iz / (L2 * L);
    const double b[4][4] = {{12 * c, 6 * L * c, -12 * c, 6 * L * c},
                            {6 * L * c, 4 * L2 * c, -6 * L * c, 2 * L2 * c},
                            {-12 * c, -6 * L * c, 12 * c, -6 * L * c},
                            {6 * L * c, 2 * L2 * c, -6 * L * c, 4 * L2 * c}};
    const int idx[4] = {1, 5, 7, 11};
    put(K, idx, b);
  }
  {  // x–z plane: w, θy (EI_y); θy = −dw/dx
    const double c = s.E * s.Iy / (L2 * L);
    const double b[4][4] = {{12 * c, -6 * L * c, -12 * c, -6 * L * c},
                            {-6 * L * c, 4 * L2 * c, 6 * L * c, 2 * L2 * c},
                            {-12 * c, 6 * L * c, 12 * c, 6 * L * c},
                            {-6 * L * c, 2 * L2 * c, 6 * L * c, 4 * L2 * c}};
    const int idx[4] = {2, 4, 8, 10};
    put(K, idx, b);
  }
  return K;
}

Mat12 frame_local_mass(const FrameSection& s, double L) {
  Mat12 M = Mat12::Zero();
  const double m = s.density * s.A * L;
  const double ip = s.density * (s.Ip > 0.0 ? s.Ip : s.Iy + s.Iz) * L;
  M(0, 0) = M(6, 6) = m / 3.0;
  M(0, 6) = M(6, 0) = m / 6.0;
  M(3, 3) = M(9, 9) = ip / 3.0;
  M(3, 9) = M(9, 3) = ip / 6.0;
  const double c = m / 420.0, L2 = L * L;
  {
    const double b[4][4] = {{156 * c, 22 * L * c, 54 * c, -13 * L * c},
                            {22 * L * c, 4 * L2 * c, 13 * L * c, -3 * L2 * c},
                            {54 * c, 13 * L * c, 156 * c, -22 * L * c},
                            {-13 * L * c, -3 * L2 * c, -22 * L * c, 4 * L2 * c}};
    const int idx[4] = {1, 5, 7, 11};
    put(M, idx, b);
  }
  {
    const double b[4][4] = {{156 * c, -22 * L * c, 54 * c, 13 * L * c},
                            {-22 * L * c, 4 * L2 * c, -13 * L * c, -3 * L2 * c},
                            {54 * c, -13 * L * c, 156 * c, 22 * L * c},
                            {13 * L * c, -3 * L2 * c, 22 * L * c, 4 * L2 * c}};
    const int idx[4] = {2, 4, 8, 10};
    put(M, idx, b);
  }
  return M;
}

Mat3 frame_axes(const Vec3& x1, const Vec3& x2, double roll) {
  const Vec3 ex = (x2 - x1).normalized();
  Vec3 ref = Vec3::UnitZ();
  if ((ref - ref.dot(ex) * ex).norm() < 1e-6) ref = Vec3::UnitX();
  const Vec3 z0 = (ref - ref.dot(ex) * ex).normalized();
  const Vec3 y0 = z0.cross(ex);
  const double c = std::cos(roll), s = std::sin(roll);
  Mat3 lam;
  lam.row(0) = ex.transpose();
  lam.row(1) = (c * y0 + s * z0).transpose();
  lam.row(2) = (-s * y0 + c * z0).transpose();
  return lam;
}

Mat12 frame_transform(const Mat3& lambda) {
  Mat12 T = Mat12::Zero();
  for (int k = 0; k < 4; ++k) T.block<3, 3>(3 * k, 3 * k) = lambda;
  return T;
}

FrameEndForces frame_end_forces(const FrameSection& s, double L, const Mat3& lambda, const Vec12& u_global) {
  FrameEndForces f;
  f.local = frame_local_stiffness(s, L) * (frame_transform(lambda) * u_global);
  for (int e = 0; e < 2; ++e) {
    const double N = f.local[6 * e], My = f.local[6 * e + 4], Mz = f.local[6 * e + 5];
    double sig = std::abs(N) / s.A;
    if (s.Iy > 0.0) sig += std::abs(My) * s.fibre_z / s.Iy;
    if (s.Iz > 0.0) sig += std::abs(Mz) * s.fibre_y / s.Iz;
    f.stress[e] = sig;
  }
  return f;
}

}  // namespace coral::connect
