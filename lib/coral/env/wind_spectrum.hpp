#pragma once
/// Spectra of the longitudinal wind-speed fluctuation at a height z above MWL, one-sided.
/// In frequency f [Hz]: S(f) [(m/s)^2 / Hz]; in omega: S(omega) = S(f) / (2 pi) [(m/s)^2 s/rad].
///
/// API RP 2A-WSD (21st ed. §2.3.2c; Yang 2009 eq. 3.16):
///   S(f) = sigma^2 / (f_p (1 + 1.5 f / f_p)^{5/3}),  f_p = c V(z) / z,  c in [0.01, 0.1] (0.025),
///   sigma = I(z) V(z), I(z) = 0.15 (z / 20)^-0.125 for z <= 20 m, 0.15 (z / 20)^-0.275 above;
///   cumulative int_{f0}^{f} S = sigma^2 [(1 + 1.5 f0/f_p)^{-2/3} - (1 + 1.5 f/f_p)^{-2/3}] (eq. 3.17-3.18),
///   whose total is sigma^2.
/// NPD / ISO 19901-1 (Frøya; Andersen & Løvseth):
///   S(f) = 320 (U0/10)^2 (z/10)^0.45 / (1 + f~^n)^{5/(3n)},  f~ = 172 f (z/10)^{2/3} (U0/10)^-0.75,
///   n = 0.468, U0 the 1-hour mean at 10 m [m/s]; its turbulence intensity formula
///   I(z) = 0.06 (1 + 0.043 U0) (z/10)^-0.22. The spectrum fixes the variance (no sigma input);
///   cumulative by Gauss–Legendre quadrature in log f (the integrand is smooth there).
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace coral::env {

enum class WindSpectrumType { api, npd, constant, none };
std::string to_string(WindSpectrumType t);                 ///< "api", "npd", "constant", "none"
WindSpectrumType parse_wind_spectrum_type(std::string_view text);  ///< std::invalid_argument if unknown

/// API RP 2A turbulence intensity I(z) [-] at z > 0 [m].
double api_turbulence_intensity(double z);
/// NPD turbulence intensity I(z) [-] for U0 [m/s] at 10 m, z > 0 [m].
double npd_turbulence_intensity(double u0, double z);

class WindSpectrum {
 public:
  virtual ~WindSpectrum() = default;
  virtual WindSpectrumType type() const = 0;
  /// S(f) [(m/s)^2/Hz], f >= 0 [Hz].
  virtual double density_hz(double f) const = 0;
  /// int_0^f S [(m/s)^2].
  virtual double cumulative_hz(double f) const = 0;
  /// Total variance sigma^2 [(m/s)^2].
  virtual double variance() const = 0;
  /// Frequency of the maximum of f S(f) [Hz] (API: f_p; NPD: (3/2)^{1/n} / f~ per Hz).
  virtual double peak_frequency_hz() const = 0;
  virtual std::string describe() const = 0;
  /// Smallest f in [lo, hi] with cumulative_hz(f) >= target (closed form for API, bisection otherwise).
  virtual double inverse_cumulative_hz(double target, double lo, double hi) const;
  /// S(omega) = S(f = omega / 2 pi) / (2 pi) [(m/s)^2 s/rad].
  double density(double omega) const;
  double height() const { return z_; }           ///< [m]
  double mean_speed() const { return v_; }       ///< V(z) [m/s]

 protected:
  WindSpectrum(double mean_speed, double z) : z_(z), v_(mean_speed) {}
  double z_, v_;
};

class ApiWindSpectrum final : public WindSpectrum {
 public:
  /// v = V(z) > 0 [m/s] at z > 0 [m]; sigma >= 0 [m/s]; c in [0.01, 0.1] (std::invalid_argument).
  ApiWindSpectrum(double v, double z, double sigma, double c = 0.025);
  WindSpectrumType type() const override { return WindSpectrumType::api; }
  double density_hz(double f) const override;
  double cumulative_hz(double f) const override;
  double variance() const override { return sigma_ * sigma_; }
  double peak_frequency_hz() const override { return fp_; }
  double inverse_cumulative_hz(double target, double lo, double hi) const override;
  std::string describe() const override;
  double sigma() const { return sigma_; }

 private:
  double sigma_, c_, fp_;
};

class NpdWindSpectrum final : public WindSpectrum {
 public:
  /// u0 > 0 [m/s] at 10 m, z > 0 [m]; v = U(z) from the NPD profile.
  NpdWindSpectrum(double u0, double z);
  WindSpectrumType type() const override { return WindSpectrumType::npd; }
  double density_hz(double f) const override;
  double cumulative_hz(double f) const override;
  double variance() const override { return variance_; }
  double peak_frequency_hz() const override;
  std::string describe() const override;
  double u0() const { return u0_; }

 private:
  double u0_, scale_, ftilde_;  ///< S = scale / (1 + (ftilde f)^n)^{5/(3n)}
  double variance_ = 0.0;
};

}  // namespace coral::env
