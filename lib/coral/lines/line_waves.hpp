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
///
/// Batch evaluation with a cache (kinematics_batch, doc/drafts/sim-speed.md §Theory): the same sums
/// at many points (a line's Gauss points, once per step) without a trig or exp call per component
/// and point. The point is split p = p_ref + δ with p_ref on a fixed grid of cells (size Δ_h along
/// and across the mean heading, Δ_z in depth, chosen so that |k_n δ·e_n| ≤ 1/4 and |k_n δz| ≤ 1/4
/// for every component); per point the cache keeps e^{−i k_n ξ_ref} and the depth factors at z_ref
/// (recomputed only when the point enters another cell), and the factors of δ are Taylor
/// polynomials of cos/sin and cosh/sinh (degree 7, 9 or 13 by the component's k relative to the
/// largest; truncation < 3e-19 relative), times the component's time
/// phasor e^{i(ω_n t + φ_n)} (one sincos per component and call). The result is a pure function of
/// (p, t) — the cell of a point does not depend on its history — so restarts stay bit-exact; it
/// equals kinematics() to round-off.
#include <memory>
#include <span>
#include <vector>

#include "coral/core/types.hpp"
#include "coral/env/wave_realisation.hpp"

namespace coral::lines {

/// Scratch of batch evaluations (per-point factors kept between calls); opaque, one per caller.
class WaveCache {
 public:
  virtual ~WaveCache() = default;
};

/// Water particle kinematics of the waves (not the current) [m/s, m/s²].
class WaveField {
 public:
  virtual ~WaveField() = default;
  /// Velocity u and acceleration ∂u/∂t at point p [m] and time t [s] (zero where dry).
  virtual void kinematics(const Vec3& p, double t, Vec3& u, Vec3& dudt) const = 0;
  /// A cache for kinematics_batch over `points` points (nullptr: the field keeps none).
  virtual std::shared_ptr<WaveCache> make_cache(size_t points) const {
    (void)points;
    return nullptr;
  }
  /// kinematics() at p[i], i < p.size() (point i of the cache), into u[i], dudt[i]; the cache is one
  /// of make_cache (or nullptr). Default: the loop over kinematics().
  virtual void kinematics_batch(std::span<const Vec3> p, double t, std::span<Vec3> u, std::span<Vec3> dudt,
                                WaveCache* cache) const;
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
  std::shared_ptr<WaveCache> make_cache(size_t points) const override;
  void kinematics_batch(std::span<const Vec3> p, double t, std::span<Vec3> u, std::span<Vec3> dudt,
                        WaveCache* cache) const override;
  size_t size() const { return comp_.size(); }

 private:
  struct Component {
    double a, omega, k, cb, sb, phase, e2kh;  ///< e2kh = e^{−2kh} (0 in deep water)
  };
  std::vector<Component> comp_;
  double depth_ = 0.0;
  bool deep_ = true;
  // Batch evaluation (structure of arrays over the components).
  double cb0_ = 1.0, sb0_ = 0.0;              ///< mean heading direction (ξ axis)
  double cell_xi_ = 0.0, cell_eta_ = 0.0, cell_z_ = 0.0;  ///< [m] cell sizes (cell_eta_ 0: collinear sea)
  /// Per component, ordered by the Taylor bound ρ (line_waves.cpp); dinv = 1/(1 − e^{−2kh}).
  std::vector<double> k_, kxi_, keta_, aw_, aw2_, cbv_, sbv_, om_, ph_, dinv_;
  size_t n1_ = 0, n2_ = 0;  ///< components [0, n1_) with ρ ≤ 1/16, [0, n2_) with ρ ≤ 1/4
};

}  // namespace coral::lines
