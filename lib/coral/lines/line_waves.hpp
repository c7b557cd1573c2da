#pragma once
/// Wave kinematics seen by FE lines: an interface evaluated at points along the line
/// (Gauss points) and time, and a linear (Airy, finite depth) superposition of components.
///
/// AiryWaveField: η = Σ a_n cos θ_n, θ_n = ω_n t − k_n (x cos β_n + y sin β_n) + φ_n (the
/// convention of env/airy.hpp and env/wave_realisation.hpp), finite depth h:
///   u_h = Σ a_n ω_n C_n(z) cos θ_n (cos β_n, sin β_n),  w = −Σ a_n ω_n S_n(z) sin θ_n,
///   u̇_h = −Σ a_n ω_n² C_n(z) sin θ_n (cos β_n, sin β_n),  ẇ = −Σ a_n ω_n² S_n(z) cos θ_n,
///   C_n = cosh k_n(z+h)/sinh k_n h,  S_n = sinh k_n(z+h)/sinh k_n h (deep water: both e^{k z}),
/// evaluated in exponential form (no overflow). Linear theory at the fixed z: zero above the
/// mean water level (z > 0) and below the seabed (no stretching). O(components) per point,
/// no allocation.
#include <vector>

#include "coral/core/types.hpp"
#include "coral/env/wave_realisation.hpp"

namespace coral::lines {

/// Water particle kinematics of the waves (not the current) [m/s, m/s²].
class WaveField {
 public:
  virtual ~WaveField() = default;
  /// Velocity u and acceleration ∂u/∂t at point p [m] and time t [s] (zero where dry).
  virtual void kinematics(const Vec3& p, double t, Vec3& u, Vec3& dudt) const = 0;
};

class AiryWaveField final : public WaveField {
 public:
  /// Components of a realisation (amplitude, ω, heading, phase, k already for `depth`);
  /// depth ≤ 0 or inf: infinite.
  AiryWaveField(const env::WaveComponents& components, double depth);
  /// One regular wave of height H = 2a [m], period [s], heading [rad], phase [rad] in depth h [m].
  static AiryWaveField regular(double height, double period, double heading, double depth, double phase = 0.0,
                               double g = kStandardGravity);
  void kinematics(const Vec3& p, double t, Vec3& u, Vec3& dudt) const override;
  size_t size() const { return comp_.size(); }

 private:
  struct Component {
    double a, omega, k, cb, sb, phase, e2kh;  ///< e2kh = e^{−2kh} (0 in deep water)
  };
  std::vector<Component> comp_;
  double depth_ = 0.0;
  bool deep_ = true;
};

}  // namespace coral::lines
