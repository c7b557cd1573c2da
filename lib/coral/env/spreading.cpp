#include "coral/env/spreading.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "coral/core/text.hpp"
#include "coral/env/gauss_legendre.hpp"

namespace coral::env {

std::string to_string(SpreadingType type) {
  switch (type) {
    case SpreadingType::none: return "none";
    case SpreadingType::cos2s: return "cos2s";
    case SpreadingType::mitsuyasu: return "mitsuyasu";
  }
  return "?";
}

std::optional<SpreadingType> parse_spreading_type(std::string_view text) {
  for (auto t : {SpreadingType::none, SpreadingType::cos2s, SpreadingType::mitsuyasu})
    if (text == to_string(t)) return t;
  return std::nullopt;
}

double cos2s_normalisation(double s) {
  if (!(s >= 0.0)) throw std::invalid_argument("cos2s_normalisation: s must be >= 0");
  // Gamma(s+1) / (2 sqrt(pi) Gamma(s+1/2)); int_{-pi}^{pi} cos^{2s}(u/2) du = 2 sqrt(pi) Gamma(s+1/2)/Gamma(s+1).
  return std::exp(std::lgamma(s + 1.0) - std::lgamma(s + 0.5)) / (2.0 * std::sqrt(kPi));
}

double cos2s_density(double theta, double theta0, double s) {
  const double c = std::abs(std::cos(0.5 * (theta - theta0)));  // |.| makes it 2 pi periodic
  return cos2s_normalisation(s) * std::pow(c, 2.0 * s);
}

double mitsuyasu_s(double omega, double omega_p, double s_max) {
  if (!(omega_p > 0.0)) throw std::invalid_argument("mitsuyasu_s: omega_p must be > 0");
  const double r = omega / omega_p;
  if (!(r > 0.0)) return 0.0;
  return r <= 1.0 ? s_max * std::pow(r, 5.0) : s_max * std::pow(r, -2.5);
}

double mitsuyasu_s_max(double omega_p, double wind_speed, double g) {
  if (!(omega_p > 0.0) || !(wind_speed > 0.0))
    throw std::invalid_argument("mitsuyasu_s_max: omega_p and wind_speed must be > 0");
  return 11.5 * std::pow(omega_p * wind_speed / g, -2.5);
}

DirectionalSpreading DirectionalSpreading::none(double theta0) {
  DirectionalSpreading d;
  d.theta0_ = theta0;
  return d;
}

DirectionalSpreading DirectionalSpreading::cos2s(double theta0, double s) {
  if (!(s >= 0.0) || !std::isfinite(s)) throw std::invalid_argument("DirectionalSpreading::cos2s: s must be >= 0");
  DirectionalSpreading d;
  d.type_ = SpreadingType::cos2s;
  d.theta0_ = theta0;
  d.s_ = s;
  return d;
}

DirectionalSpreading DirectionalSpreading::mitsuyasu(double theta0, double omega_p, double s_max) {
  if (!(s_max > 0.0) || !std::isfinite(s_max) || !(omega_p > 0.0))
    throw std::invalid_argument("DirectionalSpreading::mitsuyasu: s_max and omega_p must be > 0");
  DirectionalSpreading d;
  d.type_ = SpreadingType::mitsuyasu;
  d.theta0_ = theta0;
  d.s_ = s_max;
  d.omega_p_ = omega_p;
  return d;
}

double DirectionalSpreading::s(double omega) const {
  switch (type_) {
    case SpreadingType::none: return std::numeric_limits<double>::infinity();
    case SpreadingType::cos2s: return s_;
    case SpreadingType::mitsuyasu: return mitsuyasu_s(omega, omega_p_, s_);
  }
  return 0.0;
}

double DirectionalSpreading::density(double theta, double omega) const {
  if (type_ == SpreadingType::none) return 0.0;
  return cos2s_density(theta, theta0_, s(omega));
}

std::vector<DirectionBin> DirectionalSpreading::discretise(size_t n, double omega, double half_width) const {
  if (n < 1) throw std::invalid_argument("DirectionalSpreading::discretise: n must be >= 1");
  if (!(half_width > 0.0 && half_width <= kPi))
    throw std::invalid_argument("DirectionalSpreading::discretise: half_width must be in (0, pi]");
  if (type_ == SpreadingType::none) return {{theta0_, 1.0}};
  const double sv = s(omega), c = cos2s_normalisation(sv);
  const double width = 2.0 * half_width / static_cast<double>(n);
  std::vector<DirectionBin> bins(n);
  double total = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double a = theta0_ - half_width + width * static_cast<double>(i);
    bins[i].theta = a + 0.5 * width;
    bins[i].weight = detail::integrate_gl(
        [&](double t) { return c * std::pow(std::abs(std::cos(0.5 * (t - theta0_))), 2.0 * sv); }, a, a + width, 4);
    total += bins[i].weight;
  }
  if (!(total > 0.0)) throw std::invalid_argument("DirectionalSpreading::discretise: no energy in the sector");
  for (auto& b : bins) b.weight /= total;
  return bins;
}

std::string DirectionalSpreading::describe() const {
  switch (type_) {
    case SpreadingType::none: return "none (long-crested)";
    case SpreadingType::cos2s: return "cos2s s=" + format_number(s_, 6);
    case SpreadingType::mitsuyasu: return "mitsuyasu s_max=" + format_number(s_, 6);
  }
  return "?";
}

DirectionalSpreading make_spreading(const SpreadingSpec& spec, double theta0, double omega_p, double g) {
  auto fail = [&](const std::string& key, const std::string& msg) {
    SourceLocation w = spec.where;
    w.key = w.key.empty() ? key : w.key + "." + key;
    throw InputError(w, msg);
  };
  switch (spec.type) {
    case SpreadingType::none: return DirectionalSpreading::none(theta0);
    case SpreadingType::cos2s:
      if (!(spec.s >= 0.0) || !std::isfinite(spec.s)) fail("s", "must be >= 0 (got " + format_number(spec.s) + ")");
      return DirectionalSpreading::cos2s(theta0, spec.s);
    case SpreadingType::mitsuyasu: {
      if (!(omega_p > 0.0)) fail("type", "mitsuyasu spreading needs a wave spectrum with a peak period");
      double s_max = spec.s_max;
      if (spec.wind_speed) {
        if (!(*spec.wind_speed > 0.0))
          fail("wind_speed", "must be > 0 (got " + format_number(*spec.wind_speed) + " m/s)");
        s_max = mitsuyasu_s_max(omega_p, *spec.wind_speed, g);
      } else if (!(s_max > 0.0) || !std::isfinite(s_max)) {
        fail("s_max", "must be > 0 (got " + format_number(s_max) + ")");
      }
      return DirectionalSpreading::mitsuyasu(theta0, omega_p, s_max);
    }
  }
  fail("type", "unknown spreading type");
  return DirectionalSpreading::none(theta0);
}

}  // namespace coral::env
