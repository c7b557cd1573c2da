#pragma once
/// Mean wind-speed profiles over the sea surface (1-hour mean speeds, z [m] above MWL > 0).
///   Power law (API RP 2A-WSD 21st ed. §2.3.2): V(z) = V_ref (z / z_ref)^alpha, alpha = 1/8 default.
///   NPD / ISO 19901-1 (Frøya) logarithmic: U(z) = U0 (1 + C ln(z / 10)), C = 0.0573 sqrt(1 + 0.15 U0),
///   U0 the 1-hour mean at 10 m [m/s]; from a speed at another height U0 is found by fixed-point
///   iteration (monotone, converges to 1e-12 in < 30 steps for z_ref in [1, 500] m).
#include <string>
#include <string_view>

namespace coral::env {

enum class WindProfileType { power_law, npd_logarithmic };
std::string to_string(WindProfileType t);                ///< "power-law", "npd-logarithmic"
WindProfileType parse_wind_profile_type(std::string_view text);  ///< std::invalid_argument if unknown

/// API power-law exponent for 1-hour mean speeds [-].
inline constexpr double kApiPowerLawExponent = 0.125;

class WindProfile {
 public:
  /// V(z) = v_ref (z / z_ref)^alpha; v_ref >= 0 [m/s], z_ref > 0 [m], alpha >= 0.
  static WindProfile power_law(double v_ref, double z_ref, double alpha = kApiPowerLawExponent);
  /// NPD logarithmic profile through v_ref at z_ref.
  static WindProfile npd(double v_ref, double z_ref);
  WindProfileType type() const { return type_; }
  /// Mean speed at z > 0 [m] above MWL [m/s] (std::invalid_argument for z <= 0).
  double speed(double z) const;
  /// Speed at 10 m [m/s] (NPD: U0).
  double u10() const { return speed(10.0); }
  double exponent() const { return alpha_; }
  std::string describe() const;

 private:
  WindProfileType type_ = WindProfileType::power_law;
  double v_ref_ = 0.0, z_ref_ = 10.0, alpha_ = kApiPowerLawExponent, u0_ = 0.0;
};

/// NPD U0 (speed at 10 m) whose logarithmic profile passes through v at height z [m/s].
double npd_u0_from(double v, double z);

}  // namespace coral::env
