#include "coral/env/wind_spectrum.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "coral/env/gauss_legendre.hpp"
#include "coral/env/wind_profile.hpp"

namespace coral::env {

namespace {
constexpr double kTwoPiW = 6.283185307179586476925;
constexpr double kNpdN = 0.468;
}  // namespace

std::string to_string(WindSpectrumType t) {
  switch (t) {
    case WindSpectrumType::api: return "api";
    case WindSpectrumType::npd: return "npd";
    case WindSpectrumType::constant: return "constant";
    case WindSpectrumType::none: return "none";
  }
  return "?";
}

WindSpectrumType parse_wind_spectrum_type(std::string_view text) {
  if (text == "api") return WindSpectrumType::api;
  if (text == "npd") return WindSpectrumType::npd;
  if (text == "constant") return WindSpectrumType::constant;
  if (text == "none") return WindSpectrumType::none;
  throw std::invalid_argument("unknown wind spectrum '" + std::string(text) + "' (api, npd, constant, none)");
}

double api_turbulence_intensity(double z) {
  if (!(z > 0.0)) throw std::invalid_argument("api_turbulence_intensity: z must be > 0 m");
  return z <= 20.0 ? 0.15 * std::pow(z / 20.0, -0.125) : 0.15 * std::pow(z / 20.0, -0.275);
}

double npd_turbulence_intensity(double u0, double z) {
  if (!(z > 0.0)) throw std::invalid_argument("npd_turbulence_intensity: z must be > 0 m");
  return 0.06 * (1.0 + 0.043 * u0) * std::pow(z / 10.0, -0.22);
}

double WindSpectrum::density(double omega) const { return density_hz(omega / kTwoPiW) / kTwoPiW; }

double WindSpectrum::inverse_cumulative_hz(double target, double lo, double hi) const {
  double a = lo, b = hi;
  for (int it = 0; it < 200 && (b - a) > 1e-14 * b; ++it) {
    const double m = 0.5 * (a + b);
    (cumulative_hz(m) >= target ? b : a) = m;
  }
  return 0.5 * (a + b);
}

ApiWindSpectrum::ApiWindSpectrum(double v, double z, double sigma, double c) : WindSpectrum(v, z), sigma_(sigma), c_(c) {
  if (!(v > 0.0) || !(z > 0.0) || !(sigma >= 0.0)) throw std::invalid_argument("API wind spectrum: need V > 0, z > 0, sigma >= 0");
  if (!(c >= 0.01 && c <= 0.1)) throw std::invalid_argument("API wind spectrum: peak coefficient c must be in [0.01, 0.1]");
  fp_ = c * v / z;
}

double ApiWindSpectrum::density_hz(double f) const {
  if (!(f >= 0.0)) return 0.0;
  return sigma_ * sigma_ / (fp_ * std::pow(1.0 + 1.5 * f / fp_, 5.0 / 3.0));
}

double ApiWindSpectrum::cumulative_hz(double f) const {
  if (!(f > 0.0)) return 0.0;
  return sigma_ * sigma_ * (1.0 - std::pow(1.0 + 1.5 * f / fp_, -2.0 / 3.0));
}

double ApiWindSpectrum::inverse_cumulative_hz(double target, double, double) const {
  // cumulative = sigma^2 (1 - (1 + 1.5 f/f_p)^{-2/3})  =>  f = f_p/1.5 ((1 - target/sigma^2)^{-3/2} - 1)  (eq. 3.20)
  const double q = 1.0 - target / (sigma_ * sigma_);
  return fp_ / 1.5 * (std::pow(q, -1.5) - 1.0);
}

std::string ApiWindSpectrum::describe() const {
  std::ostringstream s;
  s << "API RP 2A V(z)=" << v_ << " m/s z=" << z_ << " m sigma=" << sigma_ << " m/s c=" << c_ << " (f_p=" << fp_ << " Hz)";
  return s.str();
}

NpdWindSpectrum::NpdWindSpectrum(double u0, double z) : WindSpectrum(WindProfile::npd(u0, 10.0).speed(z), z), u0_(u0) {
  if (!(u0 > 0.0) || !(z > 0.0)) throw std::invalid_argument("NPD wind spectrum: need U0 > 0 and z > 0");
  scale_ = 320.0 * std::pow(u0 / 10.0, 2.0) * std::pow(z / 10.0, 0.45);
  ftilde_ = 172.0 * std::pow(z / 10.0, 2.0 / 3.0) * std::pow(u0 / 10.0, -0.75);
  variance_ = cumulative_hz(1e6 / ftilde_);  // tail beyond f~ = 1e6 holds ~ 1e-4 of sigma^2
  // tail beyond x = f~ f: S ~ scale x^{-5/3}: int = scale / ftilde * 1.5 x^{-2/3}
  variance_ += scale_ / ftilde_ * 1.5 * std::pow(1e6, -2.0 / 3.0);
}

double NpdWindSpectrum::density_hz(double f) const {
  if (!(f >= 0.0)) return 0.0;
  const double x = ftilde_ * f;
  return scale_ / std::pow(1.0 + std::pow(x, kNpdN), 5.0 / (3.0 * kNpdN));
}

double NpdWindSpectrum::cumulative_hz(double f) const {
  if (!(f > 0.0)) return 0.0;
  // int_0^f S df: below x = 1e-8 S is constant (= scale); above, in u = ln x on panels of width 0.5
  static const detail::GaussLegendre20 gl;
  const double x_hi = ftilde_ * f, x0 = 1e-8;
  if (x_hi <= x0) return scale_ * f;
  double sum = scale_ * x0 / ftilde_;
  const double u0 = std::log(x0), u1 = std::log(x_hi);
  const int panels = std::max(1, static_cast<int>(std::ceil((u1 - u0) / 0.5)));
  const double h = (u1 - u0) / panels;
  for (int p = 0; p < panels; ++p) {
    const double a = u0 + p * h;
    for (int i = 0; i < detail::GaussLegendre20::kN; ++i) {
      const double u = a + 0.5 * h * (gl.x[static_cast<size_t>(i)] + 1.0);
      const double x = std::exp(u);
      sum += 0.5 * h * gl.w[static_cast<size_t>(i)] * density_hz(x / ftilde_) * x / ftilde_;
    }
  }
  return sum;
}

double NpdWindSpectrum::peak_frequency_hz() const {
  // f S(f) peaks where d/dx [x (1 + x^n)^{-5/(3n)}] = 0  =>  x^n = 3/2  (x = (1.5)^{1/n})
  return std::pow(1.5, 1.0 / kNpdN) / ftilde_;
}

std::string NpdWindSpectrum::describe() const {
  std::ostringstream s;
  s << "NPD U0=" << u0_ << " m/s z=" << z_ << " m (U(z)=" << v_ << " m/s, sigma=" << std::sqrt(variance_) << " m/s)";
  return s.str();
}

}  // namespace coral::env
