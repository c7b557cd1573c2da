#pragma once
/// Directional spreading of wave energy, S(omega, theta) = S(omega) D(theta; omega).
///
/// cos-2s (Longuet-Higgins et al. 1963; Mitsuyasu et al. 1975):
///   D(theta) = C(s) cos^{2s}((theta - theta0) / 2),  C(s) = Gamma(s + 1) / (2 sqrt(pi) Gamma(s + 1/2)),
/// so that int_{-pi}^{pi} D = 1; mean direction theta0, mean resultant length s / (s + 1).
/// Mitsuyasu frequency-dependent exponent (omega/omega_p = f/f_p):
///   s = s_max (f/f_p)^5 for f <= f_p,  s = s_max (f/f_p)^-2.5 for f > f_p,
///   s_max = 11.5 (2 pi f_p U / g)^-2.5 (wind speed U at 10 m [m/s]) or given
///   (Goda 1985/2000: 10 wind sea, 25 swell of short decay distance, 75 long-distance swell).
/// Angles [rad]; theta is the direction of propagation, counter-clockwise from +x.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "coral/core/error.hpp"
#include "coral/core/types.hpp"

namespace coral::env {

enum class SpreadingType { none, cos2s, mitsuyasu };
/// "none", "cos2s", "mitsuyasu".
std::string to_string(SpreadingType type);
std::optional<SpreadingType> parse_spreading_type(std::string_view text);

/// Case parameters (`waves.spreading: {type: cos2s, s: 10}` or `{type: mitsuyasu, s_max: 25}` or
/// `{type: mitsuyasu, wind_speed: 20}`).
struct SpreadingSpec {
  SpreadingType type = SpreadingType::none;
  double s = 10.0;                    ///< cos2s exponent [-], >= 0
  double s_max = 10.0;                ///< mitsuyasu peak exponent [-], > 0 (used when wind_speed is empty)
  std::optional<double> wind_speed;   ///< mitsuyasu: U10 [m/s] > 0; then s_max = 11.5 (omega_p U/g)^-2.5
  SourceLocation where;
};

/// C(s) of the cos-2s function [1/rad] (lgamma form, accurate for large s).
double cos2s_normalisation(double s);
/// D(theta) of cos-2s [1/rad].
double cos2s_density(double theta, double theta0, double s);
/// Mitsuyasu exponent s at omega for peak omega_p [rad/s] and s_max (formula in the file comment).
double mitsuyasu_s(double omega, double omega_p, double s_max);
/// Mitsuyasu et al. (1975) s_max = 11.5 (omega_p U / g)^-2.5 [-].
double mitsuyasu_s_max(double omega_p, double wind_speed, double g = kStandardGravity);

/// One direction of a discretised spreading function.
struct DirectionBin {
  double theta = 0.0;   ///< bin centre [rad]
  double weight = 0.0;  ///< fraction of the energy [-]; the weights of a discretisation sum to 1
};

/// A spreading function about a mean direction theta0.
class DirectionalSpreading {
 public:
  /// Long-crested (no spreading) in direction theta0 [rad].
  static DirectionalSpreading none(double theta0);
  /// cos-2s with constant s >= 0.
  static DirectionalSpreading cos2s(double theta0, double s);
  /// Mitsuyasu: cos-2s with s(omega) = mitsuyasu_s(omega, omega_p, s_max).
  static DirectionalSpreading mitsuyasu(double theta0, double omega_p, double s_max);

  SpreadingType type() const { return type_; }
  double theta0() const { return theta0_; }
  /// Exponent s at omega [rad/s] (constant for cos2s; +inf for none).
  double s(double omega) const;
  /// D(theta; omega) [1/rad] (none: 0; it is a Dirac at theta0, see discretise()).
  double density(double theta, double omega = 0.0) const;
  /// n >= 1 equal-width bins over theta0 +- half_width (0 < half_width <= pi; default the full
  /// circle), centre angles, weights = bin integrals of D (20-point Gauss–Legendre on 4 panels
  /// per bin) divided by their sum, so the weights sum to 1 exactly and energy outside the
  /// sector (if half_width < pi) is redistributed proportionally. Odd n puts a bin on theta0.
  /// none: a single bin {theta0, 1}.
  std::vector<DirectionBin> discretise(size_t n, double omega = 0.0, double half_width = kPi) const;
  std::string describe() const;

 private:
  SpreadingType type_ = SpreadingType::none;
  double theta0_ = 0.0, s_ = 0.0, omega_p_ = 0.0;
};

/// Validates the spec (InputError at spec.where) and builds it; omega_p [rad/s] of the sea state
/// (needed for mitsuyasu), theta0 [rad] its heading.
DirectionalSpreading make_spreading(const SpreadingSpec& spec, double theta0, double omega_p,
                                    double g = kStandardGravity);

}  // namespace coral::env
