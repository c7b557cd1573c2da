#pragma once
/// Time records of a discrete sea (WaveComponents) at one point: surface elevation and linear
/// (Airy, finite depth) kinematics under the surface, optionally with Wheeler stretching.
///
/// Samples t_j = t0 + j dt, j = 0 .. N-1. Every quantity is q(t) = Re{sum_n A_n Q_n(p) e^{i omega_n t}}
/// with A_n = a_n e^{i phi_n} and Q_n the Airy transfer function per unit amplitude (airy.hpp).
///  - Record-length components (omega_n = m_n 2 pi / T) with N dt = T: one inverse real FFT
///    (FFTW c2r, planned once) of X[m_n] = A_n Q_n e^{i omega_n t0} / 2, exact to rounding; the
///    record is periodic with period T (q(t_N) = q(t_0)). Needs m_n < N/2 (omega below the Nyquist
///    frequency pi/dt).
///  - Any other grid: the direct cosine sum, evaluated per component by a complex rotation
///    e^{i omega_n dt} (re-seeded exactly every 512 samples), O(components x samples).
/// Wheeler (1970) stretching: the kinematics at height z under the instantaneous surface eta(t)
/// are the linear ones at z_s = (z - eta) h / (h + eta) (deep water: z_s = z - eta), zero when
/// z > eta (dry). With FFT they are synthesised on 16 Chebyshev levels of z_s spanning the
/// record's range and interpolated barycentrically in z_s at every sample (the depth functions
/// are sums of exponentials in z_s, so the interpolation error is at rounding level for
/// k_max (range of z_s) up to ~ 20). Without stretching, linear theory at the fixed z: wet for
/// -h <= z <= 0 whatever eta(t) (points above the mean level get zero kinematics).
/// Not thread-safe (the FFT buffers are members); use one object per thread.
#include <array>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "coral/core/types.hpp"
#include "coral/env/wave_realisation.hpp"

namespace coral::env {

enum class Stretching { none, wheeler };
std::string to_string(Stretching s);          ///< "none", "wheeler"
Stretching parse_stretching(std::string_view text);  ///< std::invalid_argument if unknown

/// Records at one point (all of length N).
struct KinematicsRecord {
  std::vector<double> eta;                            ///< elevation above (x, y) [m]
  std::array<std::vector<double>, 3> velocity;        ///< [m/s]
  std::array<std::vector<double>, 3> acceleration;    ///< [m/s^2]
  std::vector<double> pressure;                       ///< dynamic pressure [Pa]
  std::vector<unsigned char> wet;                     ///< 1 where the point is under water (see file comment)
};

/// Water and stretching for kinematics.
struct KinematicsOptions {
  double depth = 0.0;     ///< [m] (<= 0 or inf: infinite)
  double g = kStandardGravity;
  double rho = 1025.0;    ///< [kg/m^3]
  Stretching stretching = Stretching::none;
};

class WaveSynthesis {
 public:
  /// Records of `samples` points from t0 [s] at step dt [s] > 0; samples = 0 means
  /// round(duration / dt) (then dt must divide the components' duration to 1e-9 relative:
  /// std::invalid_argument otherwise). The FFT is used when the components are on the
  /// record-length grid and samples dt = duration; otherwise the direct sum.
  WaveSynthesis(WaveComponents components, double dt, size_t samples = 0, double t0 = 0.0);
  ~WaveSynthesis();
  WaveSynthesis(const WaveSynthesis&) = delete;
  WaveSynthesis& operator=(const WaveSynthesis&) = delete;

  double dt() const { return dt_; }
  double t0() const { return t0_; }
  size_t samples() const { return n_; }
  bool uses_fft() const { return fft_; }
  const WaveComponents& components() const { return c_; }
  std::vector<double> time() const;  ///< t_j [s]

  /// eta(t_j) at (x, y) [m].
  std::vector<double> elevation(double x = 0.0, double y = 0.0);
  /// Elevation and kinematics at p = (x, y, z) [m].
  KinematicsRecord kinematics(const Vec3& p, const KinematicsOptions& options);
  /// Re sum_n coefficient[n] e^{i omega_n t_j} for arbitrary complex coefficients per component
  /// (e.g. a linear force transfer function times A_n), written into out (size N).
  void synthesise(std::span<const Complex> coefficient, std::span<double> out);

 private:
  WaveComponents c_;
  double dt_, t0_;
  size_t n_;
  bool fft_ = false;
  struct Fft;
  std::unique_ptr<Fft> plan_;
};

}  // namespace coral::env
