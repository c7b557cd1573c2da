#include "coral/env/wave_spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "coral/core/text.hpp"
#include "coral/core/types.hpp"
#include "coral/env/gauss_legendre.hpp"

namespace coral::env {

std::string to_string(WaveSpectrumType type) {
  switch (type) {
    case WaveSpectrumType::jonswap: return "jonswap";
    case WaveSpectrumType::pierson_moskowitz: return "pierson-moskowitz";
    case WaveSpectrumType::table: return "table";
    case WaveSpectrumType::regular: return "regular";
    case WaveSpectrumType::none: return "none";
  }
  return "?";
}

std::optional<WaveSpectrumType> parse_wave_spectrum_type(std::string_view text) {
  for (auto t : {WaveSpectrumType::jonswap, WaveSpectrumType::pierson_moskowitz, WaveSpectrumType::table,
                 WaveSpectrumType::regular, WaveSpectrumType::none})
    if (text == to_string(t)) return t;
  return std::nullopt;
}

double WaveSpectrum::omega_peak() const {
  const double t = tp();
  return t > 0.0 ? kTwoPi / t : 0.0;
}

// ---------------------------------------------------------------- JONSWAP / PM
namespace {
constexpr double kBeta = 1.25;        // PM shape constant: exp(-5/4 (omega_p/omega)^4)
constexpr double kExpCutoff = 700.0;  // exp(-700) ~ 1e-304: treated as zero
constexpr double kPeakSpan = 10.0;    // peak factor gamma^r - 1 < 1e-20 beyond 10 sigma
constexpr int kPanels = 12;           // GL panels per side of the peak (panel width < sigma)

/// int_0^inf x^(n-5) exp(-1.25 x^-4) dx = 1/4 * 1.25^((n-4)/4) * Gamma(1 - n/4), n < 4.
double pm_shape_moment(int n) {
  if (n >= 4) return std::numeric_limits<double>::infinity();
  return 0.25 * std::pow(kBeta, (n - 4) / 4.0) * std::tgamma(1.0 - n / 4.0);
}
}  // namespace

JonswapSpectrum::JonswapSpectrum(double hs, double tp, double gamma, double sigma_a, double sigma_b)
    : hs_(hs), tp_(tp), gamma_(gamma), sigma_a_(sigma_a), sigma_b_(sigma_b) {
  if (!(hs > 0.0) || !std::isfinite(hs)) throw std::invalid_argument("JonswapSpectrum: hs must be > 0");
  if (!(tp > 0.0) || !std::isfinite(tp)) throw std::invalid_argument("JonswapSpectrum: tp must be > 0");
  if (!(gamma >= 1.0) || !std::isfinite(gamma)) throw std::invalid_argument("JonswapSpectrum: gamma must be >= 1");
  if (!(sigma_a > 0.0) || !(sigma_b > 0.0)) throw std::invalid_argument("JonswapSpectrum: sigma must be > 0");
  wp_ = kTwoPi / tp_;
  ln_gamma_ = std::log(gamma_);
  g0_ = pm_shape_moment(0) + correction(0, std::numeric_limits<double>::infinity());
  scale_ = hs_ * hs_ / (16.0 * wp_ * g0_);
}

WaveSpectrumType JonswapSpectrum::type() const {
  return gamma_ == 1.0 ? WaveSpectrumType::pierson_moskowitz : WaveSpectrumType::jonswap;
}

double JonswapSpectrum::shape(double x) const {
  if (!(x > 0.0)) return 0.0;
  const double x2 = x * x, t = kBeta / (x2 * x2);
  if (t > kExpCutoff) return 0.0;
  const double sig = x <= 1.0 ? sigma_a_ : sigma_b_;
  const double d = (x - 1.0) / sig;
  const double r = std::exp(-0.5 * d * d);
  return std::exp(-t + r * ln_gamma_) / (x2 * x2 * x);
}

double JonswapSpectrum::correction(int n, double x_hi) const {
  if (ln_gamma_ == 0.0) return 0.0;
  auto f = [&](double sig, double x) {
    const double x2 = x * x, t = kBeta / (x2 * x2);
    if (t > kExpCutoff) return 0.0;
    const double d = (x - 1.0) / sig;
    return std::pow(x, n - 5) * std::exp(-t) * std::expm1(std::exp(-0.5 * d * d) * ln_gamma_);
  };
  const double lo = std::max(1.0 - kPeakSpan * sigma_a_, 0.2);  // below x = 0.2: exp(-1.25 x^-4) < 1e-339
  const double hi = 1.0 + kPeakSpan * sigma_b_;
  double s = detail::integrate_gl([&](double x) { return f(sigma_a_, x); }, lo, std::min(1.0, x_hi), kPanels);
  if (x_hi > 1.0)
    s += detail::integrate_gl([&](double x) { return f(sigma_b_, x); }, 1.0, std::min(hi, x_hi), kPanels);
  return s;
}

double JonswapSpectrum::density(double omega) const { return scale_ * shape(omega / wp_); }

double JonswapSpectrum::moment(int n) const {
  if (n >= 4) return std::numeric_limits<double>::infinity();
  const double c = correction(n, std::numeric_limits<double>::infinity());
  return scale_ * std::pow(wp_, n + 1) * (pm_shape_moment(n) + c);
}

double JonswapSpectrum::cumulative(double omega) const {
  const double x = omega / wp_;
  if (!(x > 0.0)) return 0.0;
  const double t = kBeta / (x * x * x * x);
  // d/dx [exp(-1.25 x^-4) / 5] = x^-5 exp(-1.25 x^-4): the PM part in closed form.
  return scale_ * wp_ * (0.2 * std::exp(-t) + correction(0, x));
}

std::string JonswapSpectrum::describe() const {
  std::string s = to_string(type()) + " Hs=" + format_number(hs_, 6) + " m Tp=" + format_number(tp_, 6) + " s";
  if (type() == WaveSpectrumType::jonswap) s += " gamma=" + format_number(gamma_, 6);
  return s;
}

// ---------------------------------------------------------------- table
TableSpectrum::TableSpectrum(std::vector<double> omega, std::vector<double> s)
    : omega_(std::move(omega)), s_(std::move(s)) {
  if (omega_.size() != s_.size()) throw std::invalid_argument("TableSpectrum: omega and S differ in length");
  if (omega_.size() < 2) throw std::invalid_argument("TableSpectrum: needs at least 2 points");
  for (size_t i = 0; i < omega_.size(); ++i) {
    if (!(omega_[i] >= 0.0) || !std::isfinite(omega_[i]))
      throw std::invalid_argument("TableSpectrum: omega must be finite and >= 0");
    if (i > 0 && !(omega_[i] > omega_[i - 1]))
      throw std::invalid_argument("TableSpectrum: omega must be strictly ascending");
    if (!(s_[i] >= 0.0) || !std::isfinite(s_[i])) throw std::invalid_argument("TableSpectrum: S must be finite and >= 0");
  }
}

double TableSpectrum::density(double omega) const {
  if (!(omega >= omega_.front()) || omega > omega_.back()) return 0.0;
  auto it = std::upper_bound(omega_.begin(), omega_.end(), omega);
  if (it == omega_.end()) return s_.back();
  const size_t i1 = static_cast<size_t>(it - omega_.begin()), i0 = i1 - 1;
  const double w = (omega - omega_[i0]) / (omega_[i1] - omega_[i0]);
  return (1.0 - w) * s_[i0] + w * s_[i1];
}

double TableSpectrum::moment(int n) const {
  double sum = 0.0, prev = 0.0;
  for (size_t i = 0; i < omega_.size(); ++i) {
    const double v = s_[i] == 0.0 ? 0.0 : std::pow(omega_[i], n) * s_[i];
    if (i > 0) sum += 0.5 * (v + prev) * (omega_[i] - omega_[i - 1]);
    prev = v;
  }
  return sum;
}

double TableSpectrum::cumulative(double omega) const {
  double sum = 0.0;
  for (size_t i = 1; i < omega_.size(); ++i) {
    if (omega <= omega_[i - 1]) break;
    const double b = std::min(omega, omega_[i]);
    sum += 0.5 * (s_[i - 1] + density(b)) * (b - omega_[i - 1]);
  }
  return sum;
}

double TableSpectrum::hs() const { return 4.0 * std::sqrt(moment(0)); }

double TableSpectrum::tp() const {
  const size_t i = static_cast<size_t>(std::max_element(s_.begin(), s_.end()) - s_.begin());
  if (s_[i] == 0.0) return 0.0;
  return omega_[i] > 0.0 ? kTwoPi / omega_[i] : std::numeric_limits<double>::infinity();
}

std::string TableSpectrum::describe() const {
  return "table " + std::to_string(omega_.size()) + " points, omega " + format_number(omega_.front(), 6) + ".." +
         format_number(omega_.back(), 6) + " rad/s, Hs=" + format_number(hs(), 6) + " m Tp=" + format_number(tp(), 6) +
         " s";
}

// ---------------------------------------------------------------- regular
RegularWave::RegularWave(double height, double period) : height_(height), period_(period) {
  if (!(height > 0.0) || !std::isfinite(height)) throw std::invalid_argument("RegularWave: height must be > 0");
  if (!(period > 0.0) || !std::isfinite(period)) throw std::invalid_argument("RegularWave: period must be > 0");
}

double RegularWave::omega() const { return kTwoPi / period_; }

double RegularWave::moment(int n) const { return std::pow(omega(), n) * 0.5 * amplitude() * amplitude(); }

double RegularWave::cumulative(double w) const { return w >= omega() ? 0.5 * amplitude() * amplitude() : 0.0; }

std::string RegularWave::describe() const {
  return "regular H=" + format_number(height_, 6) + " m T=" + format_number(period_, 6) + " s";
}

// ---------------------------------------------------------------- factory
namespace {
[[noreturn]] void fail(const WaveSpectrumSpec& spec, const std::string& key, const std::string& msg) {
  SourceLocation w = spec.where;
  w.key = w.key.empty() ? key : w.key + "." + key;
  throw InputError(w, msg);
}
void require_positive(const WaveSpectrumSpec& spec, const char* key, double v, const char* unit) {
  if (!(v > 0.0) || !std::isfinite(v)) fail(spec, key, "must be > 0 (got " + format_number(v) + " " + unit + ")");
}
}  // namespace

std::unique_ptr<WaveSpectrum> make_wave_spectrum(const WaveSpectrumSpec& spec) {
  using T = WaveSpectrumType;
  switch (spec.type) {
    case T::jonswap:
    case T::pierson_moskowitz: {
      require_positive(spec, "hs", spec.hs, "m");
      require_positive(spec, "tp", spec.tp, "s");
      double gamma = 1.0;
      if (spec.type == T::jonswap) {
        if (!(spec.gamma >= 1.0) || !std::isfinite(spec.gamma))
          fail(spec, "gamma", "must be >= 1 (got " + format_number(spec.gamma) + ")");
        gamma = spec.gamma;
      }
      require_positive(spec, "sigma_a", spec.sigma_a, "");
      require_positive(spec, "sigma_b", spec.sigma_b, "");
      return std::make_unique<JonswapSpectrum>(spec.hs, spec.tp, gamma, spec.sigma_a, spec.sigma_b);
    }
    case T::table: {
      const auto& w = spec.table_omega;
      const auto& s = spec.table_s;
      if (w.size() != s.size())
        fail(spec, "table", "omega and S columns differ in length (" + std::to_string(w.size()) + " vs " +
                                std::to_string(s.size()) + ")");
      if (w.size() < 2) fail(spec, "table", "needs at least 2 rows (got " + std::to_string(w.size()) + ")");
      for (size_t i = 0; i < w.size(); ++i) {
        const std::string row = "row " + std::to_string(i + 1) + ": ";
        if (!(w[i] >= 0.0) || !std::isfinite(w[i]))
          fail(spec, "table", row + "omega must be >= 0 (got " + format_number(w[i]) + " rad/s)");
        if (i > 0 && !(w[i] > w[i - 1]))
          fail(spec, "table", row + "omega must be strictly ascending (" + format_number(w[i]) + " after " +
                                  format_number(w[i - 1]) + " rad/s)");
        if (!(s[i] >= 0.0) || !std::isfinite(s[i]))
          fail(spec, "table", row + "S must be >= 0 (got " + format_number(s[i]) + " m^2 s/rad)");
      }
      return std::make_unique<TableSpectrum>(w, s);
    }
    case T::regular:
      require_positive(spec, "height", spec.height, "m");
      require_positive(spec, "period", spec.period, "s");
      return std::make_unique<RegularWave>(spec.height, spec.period);
    case T::none: return std::make_unique<NoWaves>();
  }
  fail(spec, "spectrum", "unknown spectrum type");
}

// ---------------------------------------------------------------- grids
namespace {
/// Smallest omega in [lo, hi] with cumulative(omega) >= target (bisection, relative width 1e-13).
double invert_cumulative(const WaveSpectrum& sp, double target, double lo, double hi) {
  for (int it = 0; it < 200 && hi - lo > 1e-13 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (sp.cumulative(mid) >= target ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}
}  // namespace

FrequencyRange energy_range(const WaveSpectrum& sp, double f) {
  if (!(f > 0.0 && f < 1.0)) throw std::invalid_argument("energy_range: excluded_fraction must be in (0, 1)");
  if (sp.is_none()) return {};
  if (sp.is_regular()) {
    const double w = sp.lines().front().omega;
    return {w, w};
  }
  double lo = 0.0, hi = 0.0, m0 = 0.0;
  if (const auto* t = dynamic_cast<const TableSpectrum*>(&sp)) {
    lo = t->omega().front();
    hi = t->omega().back();
    m0 = sp.cumulative(hi);
  } else {
    m0 = sp.moment(0);
    hi = 2.0 * sp.omega_peak();
    while (sp.cumulative(hi) < (1.0 - 0.5 * f) * m0 && hi < 1e6) hi *= 2.0;
  }
  if (!(m0 > 0.0)) return {lo, hi};
  return {invert_cumulative(sp, 0.5 * f * m0, lo, hi), invert_cumulative(sp, (1.0 - 0.5 * f) * m0, lo, hi)};
}

std::vector<double> spectral_grid(const WaveSpectrum& sp, size_t n, double f) {
  if (sp.is_none()) return {};
  if (sp.is_regular()) return {sp.lines().front().omega};
  if (n < 2) throw std::invalid_argument("spectral_grid: n must be >= 2");
  const FrequencyRange r = energy_range(sp, f);
  std::vector<double> g(n);
  for (size_t i = 0; i < n; ++i) g[i] = r.omega_min + (r.omega_max - r.omega_min) * static_cast<double>(i) / (n - 1);
  return g;
}

}  // namespace coral::env
