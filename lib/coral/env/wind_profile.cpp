#include "coral/env/wind_profile.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace coral::env {

std::string to_string(WindProfileType t) { return t == WindProfileType::power_law ? "power-law" : "npd-logarithmic"; }

WindProfileType parse_wind_profile_type(std::string_view text) {
  if (text == "power-law") return WindProfileType::power_law;
  if (text == "npd-logarithmic" || text == "npd") return WindProfileType::npd_logarithmic;
  throw std::invalid_argument("unknown wind profile '" + std::string(text) + "' (power-law, npd-logarithmic)");
}

namespace {
double npd_c(double u0) { return 0.0573 * std::sqrt(1.0 + 0.15 * u0); }
}  // namespace

double npd_u0_from(double v, double z) {
  if (!(z > 0.0) || !(v >= 0.0)) throw std::invalid_argument("npd_u0_from: need v >= 0 and z > 0");
  const double l = std::log(z / 10.0);
  double u0 = v;
  for (int it = 0; it < 200; ++it) {
    const double next = v / (1.0 + npd_c(u0) * l);
    if (std::abs(next - u0) <= 1e-13 * std::max(1.0, v)) return next;
    u0 = next;
  }
  return u0;
}

WindProfile WindProfile::power_law(double v_ref, double z_ref, double alpha) {
  if (!(v_ref >= 0.0) || !(z_ref > 0.0) || !(alpha >= 0.0))
    throw std::invalid_argument("power-law wind profile: need v_ref >= 0, z_ref > 0, alpha >= 0");
  WindProfile p;
  p.type_ = WindProfileType::power_law;
  p.v_ref_ = v_ref;
  p.z_ref_ = z_ref;
  p.alpha_ = alpha;
  return p;
}

WindProfile WindProfile::npd(double v_ref, double z_ref) {
  WindProfile p;
  p.type_ = WindProfileType::npd_logarithmic;
  p.v_ref_ = v_ref;
  p.z_ref_ = z_ref;
  p.alpha_ = 0.0;
  p.u0_ = npd_u0_from(v_ref, z_ref);
  return p;
}

double WindProfile::speed(double z) const {
  if (!(z > 0.0)) throw std::invalid_argument("wind profile: height must be > 0 m above MWL");
  if (type_ == WindProfileType::power_law) return v_ref_ * std::pow(z / z_ref_, alpha_);
  return u0_ * (1.0 + npd_c(u0_) * std::log(z / 10.0));
}

std::string WindProfile::describe() const {
  std::ostringstream s;
  if (type_ == WindProfileType::power_law) s << "power law V(z) = " << v_ref_ << " m/s (z / " << z_ref_ << " m)^" << alpha_;
  else s << "NPD logarithmic, U0 = " << u0_ << " m/s at 10 m";
  return s.str();
}

}  // namespace coral::env
