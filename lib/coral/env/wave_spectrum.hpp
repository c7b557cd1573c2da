#pragma once
/// Wave spectra (one-sided, S(omega) in [m^2 s/rad]): JONSWAP, Pierson–Moskowitz, tabulated,
/// regular wave, none. All SI; omega in [rad/s].
///
/// JONSWAP (Hasselmann et al. 1973), written in omega with x = omega / omega_p:
///   S(omega) = C x^-5 exp(-1.25 x^-4) gamma^r,  r = exp(-(x - 1)^2 / (2 sigma^2)),
///   sigma = sigma_a (x <= 1), sigma_b (x > 1),
/// with C chosen so that m0 = Hs^2 / 16 exactly: C = Hs^2 / (16 omega_p G0), where
/// G0 = int_0^inf x^-5 exp(-1.25 x^-4) gamma^r dx = 1/5 + int x^-5 exp(-1.25 x^-4)(gamma^r - 1) dx;
/// the correction integral (non-zero only within ~10 sigma of the peak) is evaluated by
/// composite Gauss–Legendre quadrature to ~1e-15. Pierson–Moskowitz is gamma = 1 (G0 = 1/5,
/// S = 5/16 Hs^2 omega_p^4 omega^-5 exp(-1.25 (omega_p/omega)^4)).
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "coral/core/error.hpp"

namespace coral::env {

/// Kind of wave input; spellings shared by CLI, YAML and logs.
enum class WaveSpectrumType { jonswap, pierson_moskowitz, table, regular, none };

/// "jonswap", "pierson-moskowitz", "table", "regular", "none".
std::string to_string(WaveSpectrumType type);
/// Inverse of to_string (exact spelling); nullopt for an unknown word.
std::optional<WaveSpectrumType> parse_wave_spectrum_type(std::string_view text);

/// Plain parameters of a wave spectrum, as read from a case (`environment.sea_states[].waves`).
/// Only the fields of the chosen type are used.
struct WaveSpectrumSpec {
  WaveSpectrumType type = WaveSpectrumType::none;
  double hs = 0.0;        ///< significant wave height [m], > 0 (jonswap, pierson-moskowitz)
  double tp = 0.0;        ///< peak period [s], > 0 (jonswap, pierson-moskowitz)
  double gamma = 3.3;     ///< JONSWAP peak enhancement [-], >= 1 (forced to 1 for pierson-moskowitz)
  double sigma_a = 0.07;  ///< JONSWAP peak width below the peak [-], > 0
  double sigma_b = 0.09;  ///< JONSWAP peak width above the peak [-], > 0
  std::vector<double> table_omega;  ///< table: omega [rad/s], strictly ascending, >= 0
  std::vector<double> table_s;      ///< table: S [m^2 s/rad], >= 0, same length (>= 2)
  double height = 0.0;    ///< regular: wave height H (crest to trough) [m], > 0
  double period = 0.0;    ///< regular: period T [s], > 0
  SourceLocation where;   ///< where the spec came from (used in InputError messages)
};

/// One harmonic line of a discrete sea: eta = a cos(omega t + phase).
struct WaveComponent {
  double omega = 0.0;      ///< [rad/s]
  double amplitude = 0.0;  ///< [m]
};

/// Common interface of all wave spectra.
class WaveSpectrum {
 public:
  virtual ~WaveSpectrum() = default;
  virtual WaveSpectrumType type() const = 0;
  /// One-sided spectral density S(omega) [m^2 s/rad]; 0 for omega <= 0, for regular and none.
  virtual double density(double omega) const = 0;
  /// Spectral moment m_n = int_0^inf omega^n S d omega [m^2 (rad/s)^n]. Analytic spectra:
  /// exact to ~1e-14 (infinite for n >= 4: the omega^-5 tail); table: trapezoid of omega^n S on
  /// the table grid; regular: omega^n a^2 / 2; none: 0.
  virtual double moment(int n) const = 0;
  /// Energy below omega: int_0^omega S [m^2] (regular: step of a^2/2 at its omega).
  virtual double cumulative(double omega) const = 0;
  /// Significant wave height 4 sqrt(m0) [m]; regular: its height H; none: 0.
  virtual double hs() const = 0;
  /// Peak period [s]; table: 2 pi / omega at the largest tabulated S; regular: T; none: 0.
  virtual double tp() const = 0;
  /// One-line human description with values and units, e.g. "jonswap Hs=12.19 m Tp=14 s gamma=2.4".
  virtual std::string describe() const = 0;
  /// Discrete harmonic lines (the regular wave: {omega, H/2}); empty for continuous spectra.
  virtual std::vector<WaveComponent> lines() const { return {}; }
  bool is_regular() const { return type() == WaveSpectrumType::regular; }
  bool is_none() const { return type() == WaveSpectrumType::none; }
  /// Peak frequency 2 pi / tp() [rad/s] (0 for none).
  double omega_peak() const;
};

/// JONSWAP / Pierson–Moskowitz spectrum (equations in the file comment).
class JonswapSpectrum final : public WaveSpectrum {
 public:
  /// hs [m] > 0, tp [s] > 0, gamma >= 1, sigma_a, sigma_b > 0 (std::invalid_argument otherwise;
  /// use make_wave_spectrum for InputError with the case location).
  JonswapSpectrum(double hs, double tp, double gamma = 3.3, double sigma_a = 0.07, double sigma_b = 0.09);
  WaveSpectrumType type() const override;
  double density(double omega) const override;
  double moment(int n) const override;
  double cumulative(double omega) const override;
  double hs() const override { return hs_; }
  double tp() const override { return tp_; }
  std::string describe() const override;
  double gamma() const { return gamma_; }
  /// Normalisation integral G0 of the shape in x = omega/omega_p (0.2 for gamma = 1) [-].
  double shape_integral() const { return g0_; }

 private:
  double shape(double x) const;                ///< x^-5 exp(-1.25 x^-4) gamma^r
  double correction(int n, double x_hi) const;  ///< int_0^x_hi x^(n-5) e^(-1.25x^-4) (gamma^r - 1) dx
  double hs_, tp_, gamma_, sigma_a_, sigma_b_, wp_, ln_gamma_, g0_, scale_;
};

/// Tabulated spectrum: linear interpolation between points, zero outside the table.
class TableSpectrum final : public WaveSpectrum {
 public:
  /// omega strictly ascending, >= 0; s >= 0 and finite; equal sizes >= 2 (std::invalid_argument).
  TableSpectrum(std::vector<double> omega, std::vector<double> s);
  WaveSpectrumType type() const override { return WaveSpectrumType::table; }
  double density(double omega) const override;
  double moment(int n) const override;
  double cumulative(double omega) const override;
  double hs() const override;
  double tp() const override;
  std::string describe() const override;
  const std::vector<double>& omega() const { return omega_; }
  const std::vector<double>& values() const { return s_; }

 private:
  std::vector<double> omega_, s_;
};

/// Regular (monochromatic) wave of height H and period T: one line, amplitude H/2, omega = 2 pi/T.
class RegularWave final : public WaveSpectrum {
 public:
  RegularWave(double height, double period);
  WaveSpectrumType type() const override { return WaveSpectrumType::regular; }
  double density(double) const override { return 0.0; }
  double moment(int n) const override;
  double cumulative(double omega) const override;
  double hs() const override { return height_; }
  double tp() const override { return period_; }
  std::string describe() const override;
  std::vector<WaveComponent> lines() const override { return {{omega(), amplitude()}}; }
  double height() const { return height_; }
  double period() const { return period_; }
  double omega() const;                           ///< [rad/s]
  double amplitude() const { return 0.5 * height_; }  ///< [m]

 private:
  double height_, period_;
};

/// Calm sea (no waves).
class NoWaves final : public WaveSpectrum {
 public:
  WaveSpectrumType type() const override { return WaveSpectrumType::none; }
  double density(double) const override { return 0.0; }
  double moment(int) const override { return 0.0; }
  double cumulative(double) const override { return 0.0; }
  double hs() const override { return 0.0; }
  double tp() const override { return 0.0; }
  std::string describe() const override { return "none"; }
};

/// Validates the spec (InputError at spec.where naming the key, e.g. "waves.hs: must be > 0 (got -1 m)")
/// and builds the spectrum.
std::unique_ptr<WaveSpectrum> make_wave_spectrum(const WaveSpectrumSpec& spec);

/// Frequency interval [rad/s] holding all but `excluded_fraction` of the energy m0, split equally
/// between the two tails (cumulative(omega_min) = f/2 m0, cumulative(omega_max) = (1 - f/2) m0).
struct FrequencyRange {
  double omega_min = 0.0;
  double omega_max = 0.0;
};
/// Regular: [omega, omega]; none: {0, 0}; table: inside the table. excluded_fraction in (0, 1).
FrequencyRange energy_range(const WaveSpectrum& spectrum, double excluded_fraction = 1e-4);

/// n >= 2 evenly spaced frequencies [rad/s] over energy_range (regular: the single line omega;
/// none: empty), for spectral integration of responses.
std::vector<double> spectral_grid(const WaveSpectrum& spectrum, size_t n, double excluded_fraction = 1e-4);

}  // namespace coral::env
