#include "coral/post/extremes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace coral::post {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Parabolic refinement of a sampled maximum at j (neighbours j-1, j+1): returns the vertex value
/// and the offset in samples (|offset| <= 1/2 for a true local maximum).
void refine_peak(std::span<const double> x, size_t j, double& value, double& offset) {
  value = x[j];
  offset = 0.0;
  if (j == 0 || j + 1 >= x.size()) return;
  const double a = x[j - 1], b = x[j], c = x[j + 1];
  const double den = a - 2.0 * b + c;
  if (den < 0.0) {
    const double d = 0.5 * (a - c) / den;
    if (std::abs(d) <= 0.5) {
      offset = d;
      value = b - 0.25 * (a - c) * d;
    }
  }
}

/// Simple linear regression v = a u + b over the pairs; returns R^2.
double regress(std::span<const double> u, std::span<const double> v, double& a, double& b) {
  const double n = static_cast<double>(u.size());
  double su = 0, sv = 0;
  for (size_t i = 0; i < u.size(); ++i) {
    su += u[i];
    sv += v[i];
  }
  const double mu = su / n, mv = sv / n;
  double suu = 0, suv = 0, svv = 0;
  for (size_t i = 0; i < u.size(); ++i) {
    const double du = u[i] - mu, dv = v[i] - mv;
    suu += du * du;
    suv += du * dv;
    svv += dv * dv;
  }
  if (suu <= 0.0 || svv <= 0.0) {
    a = b = kNaN;
    return kNaN;
  }
  a = suv / suu;
  b = mv - a * mu;
  return suv * suv / (suu * svv);
}

/// Sorted sample and index of the first fitted point (upper tail_fraction of it).
std::vector<double> sorted_sample(std::span<const double> y, double tail_fraction, size_t& first) {
  if (!(tail_fraction > 0.0 && tail_fraction <= 1.0))
    throw std::invalid_argument("extremes: tail_fraction must be in (0, 1] (got " + std::to_string(tail_fraction) + ")");
  std::vector<double> s(y.begin(), y.end());
  std::sort(s.begin(), s.end());
  const size_t n = s.size();
  const auto keep = static_cast<size_t>(std::ceil(tail_fraction * static_cast<double>(n) - 1e-9));
  first = n - std::min(n, keep);
  return s;
}

struct WeibullPlot {
  std::vector<double> u, v;  // work buffers
};

/// Fits k, c for a fixed location x0 on points s[first..n); returns R^2 (NaN when impossible).
double weibull_fixed(const std::vector<double>& s, size_t first, double x0, WeibullPlot& w, double& k, double& c) {
  const size_t n = s.size(), m = n - first;
  w.u.resize(m);
  w.v.resize(m);
  for (size_t i = first; i < n; ++i) {
    const double d = s[i] - x0;
    if (!(d > 0.0)) return kNaN;
    const double f = static_cast<double>(i + 1) / static_cast<double>(n + 1);
    w.u[i - first] = std::log(d);
    w.v[i - first] = std::log(-std::log1p(-f));
  }
  double a, b;
  const double r2 = regress(w.u, w.v, a, b);
  if (!std::isfinite(r2) || !(a > 0.0)) return kNaN;
  k = a;
  c = std::exp(-b / a);
  return r2;
}

double ks_distance(const std::vector<double>& s, size_t first, auto cdf) {
  const double n = static_cast<double>(s.size());
  double d = 0.0;
  for (size_t i = first; i < s.size(); ++i) {
    const double f = cdf(s[i]);
    d = std::max({d, std::abs(f - static_cast<double>(i + 1) / n), std::abs(f - static_cast<double>(i) / n)});
  }
  return d;
}

}  // namespace

std::string to_string(PeakDefinition d) {
  return d == PeakDefinition::CrossingMaxima ? "crossing-maxima" : "local-maxima";
}

PeakDefinition parse_peak_definition(const std::string& s) {
  if (s == "crossing-maxima") return PeakDefinition::CrossingMaxima;
  if (s == "local-maxima") return PeakDefinition::LocalMaxima;
  throw std::invalid_argument("unknown peak definition '" + s + "' (valid: crossing-maxima, local-maxima)");
}

std::string to_string(ExtremeMethod m) {
  switch (m) {
    case ExtremeMethod::Weibull2: return "weibull-2";
    case ExtremeMethod::Weibull3: return "weibull-3";
    case ExtremeMethod::GumbelPeaks: return "gumbel-peaks";
    case ExtremeMethod::GumbelBlocks: return "gumbel-blocks";
    case ExtremeMethod::Rayleigh: return "rayleigh";
  }
  return "?";
}

ExtremeMethod parse_extreme_method(const std::string& s) {
  for (auto m : {ExtremeMethod::Weibull2, ExtremeMethod::Weibull3, ExtremeMethod::GumbelPeaks,
                 ExtremeMethod::GumbelBlocks, ExtremeMethod::Rayleigh})
    if (to_string(m) == s) return m;
  throw std::invalid_argument("unknown extreme method '" + s +
                              "' (valid: weibull-2, weibull-3, gumbel-peaks, gumbel-blocks, rayleigh)");
}

Peaks extract_peaks(std::span<const double> x, double dt, PeakDefinition definition, double t0) {
  if (!(dt > 0.0)) throw std::invalid_argument("extract_peaks: dt must be > 0");
  if (x.size() < 3) throw std::invalid_argument("extract_peaks: need at least 3 samples");
  Peaks p;
  const size_t n = x.size();
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(n);
  double var = 0.0;
  for (double v : x) var += (v - mean) * (v - mean);
  p.mean = mean;
  p.std = std::sqrt(var / static_cast<double>(n));
  p.duration = static_cast<double>(n) * dt;
  auto push = [&](size_t j) {
    double value, offset;
    refine_peak(x, j, value, offset);
    p.values.push_back(value);
    p.times.push_back(t0 + (static_cast<double>(j) + offset) * dt);
  };
  size_t last_up = n;  // index of the sample just after the previous up-crossing
  for (size_t j = 0; j + 1 < n; ++j) {
    if (x[j] - mean < 0.0 && x[j + 1] - mean >= 0.0) {
      ++p.upcrossings;
      if (definition == PeakDefinition::CrossingMaxima && last_up < n) {
        size_t best = last_up;
        for (size_t i = last_up; i <= j; ++i)
          if (x[i] > x[best]) best = i;
        push(best);
      }
      last_up = j + 1;
    }
  }
  if (definition == PeakDefinition::LocalMaxima)
    for (size_t j = 1; j + 1 < n; ++j)
      if (x[j] > x[j - 1] && x[j] >= x[j + 1]) push(j);
  p.rate = static_cast<double>(p.values.size()) / p.duration;
  p.tz = p.upcrossings > 0 ? p.duration / static_cast<double>(p.upcrossings) : kNaN;
  return p;
}

DistributionFit fit_weibull(std::span<const double> y, bool fit_location, double location, double tail_fraction) {
  DistributionFit fit;
  size_t first = 0;
  const auto s = sorted_sample(y, tail_fraction, first);
  fit.n = s.size() - first;
  if (fit.n < 3) return fit;
  WeibullPlot w;
  double k = kNaN, c = kNaN, x0 = location, r2 = kNaN;
  if (!fit_location) {
    r2 = weibull_fixed(s, first, x0, w, k, c);
  } else {
    // Quantile-space least squares: y_i = x0 + c w_i(k), w_i = (-ln(1 - F_i))^{1/k}; linear in
    // (x0, c) for a given k, so only k is searched (coarse scan in ln k, then golden section).
    const size_t n = s.size();
    std::vector<double> e(n - first), q(n - first);
    for (size_t i = first; i < n; ++i)
      e[i - first] = -std::log1p(-static_cast<double>(i + 1) / static_cast<double>(n + 1));
    std::span<const double> ys(s.data() + first, n - first);
    auto solve = [&](double kk, double& xx, double& cc) {
      for (size_t i = 0; i < e.size(); ++i) q[i] = std::pow(e[i], 1.0 / kk);
      double slope, icpt;
      regress(q, ys, slope, icpt);
      cc = slope;
      xx = icpt;
      double ss = 0.0;
      for (size_t i = 0; i < e.size(); ++i) ss += std::pow(ys[i] - icpt - slope * q[i], 2);
      return std::isfinite(ss) && slope > 0.0 ? ss : std::numeric_limits<double>::infinity();
    };
    constexpr int kGrid = 40;
    const double la = std::log(0.3), lb = std::log(20.0);
    int best = 0;
    double best_ss = std::numeric_limits<double>::infinity(), xx, cc;
    for (int i = 0; i <= kGrid; ++i) {
      const double ss = solve(std::exp(la + (lb - la) * i / kGrid), xx, cc);
      if (ss < best_ss) best_ss = ss, best = i;
    }
    double a = la + (lb - la) * std::max(0, best - 1) / kGrid, b = la + (lb - la) * std::min(kGrid, best + 1) / kGrid;
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double t1 = b - g * (b - a), t2 = a + g * (b - a), f1 = solve(std::exp(t1), xx, cc), f2 = solve(std::exp(t2), xx, cc);
    for (int it = 0; it < 80 && (b - a) > 1e-9; ++it) {
      if (f1 < f2) {
        b = t2, t2 = t1, f2 = f1, t1 = b - g * (b - a), f1 = solve(std::exp(t1), xx, cc);
      } else {
        a = t1, t1 = t2, f1 = f2, t2 = a + g * (b - a), f2 = solve(std::exp(t2), xx, cc);
      }
    }
    k = std::exp(0.5 * (a + b));
    const double ss = solve(k, x0, c);
    if (std::isfinite(ss) && x0 < s.back()) {
      double my = 0.0, st = 0.0;
      for (double v : ys) my += v;
      my /= static_cast<double>(ys.size());
      for (double v : ys) st += (v - my) * (v - my);
      r2 = st > 0.0 ? 1.0 - ss / st : kNaN;  // R^2 of the quantile-space fit
    }
  }
  if (!std::isfinite(r2)) return fit;
  fit.shape = k;
  fit.scale = c;
  fit.location = x0;
  fit.r2 = r2;
  fit.ks = ks_distance(s, first, [&](double v) { return v > x0 ? 1.0 - std::exp(-std::pow((v - x0) / c, k)) : 0.0; });
  fit.ok = true;
  return fit;
}

DistributionFit fit_gumbel(std::span<const double> x, double tail_fraction) {
  DistributionFit fit;
  size_t first = 0;
  const auto s = sorted_sample(x, tail_fraction, first);
  const size_t n = s.size();
  fit.n = n - first;
  if (fit.n < 3) return fit;
  std::vector<double> u(fit.n), v(fit.n);
  for (size_t i = first; i < n; ++i) {
    const double f = static_cast<double>(i + 1) / static_cast<double>(n + 1);
    u[i - first] = s[i];
    v[i - first] = -std::log(-std::log(f));
  }
  double a, b;
  const double r2 = regress(u, v, a, b);
  if (!std::isfinite(r2) || !(a > 0.0)) return fit;
  fit.scale = 1.0 / a;
  fit.location = -b / a;
  fit.r2 = r2;
  const double mu = fit.location, beta = fit.scale;
  fit.ks = ks_distance(s, first, [&](double t) { return std::exp(-std::exp(-(t - mu) / beta)); });
  fit.ok = true;
  return fit;
}

double weibull_characteristic_largest(const DistributionFit& fit, double n) {
  if (!(n > 1.0) || !fit.ok) return kNaN;
  return fit.location + fit.scale * std::pow(std::log(n), 1.0 / fit.shape);
}

ExtremeEstimate estimate_extreme(std::span<const double> xin, double dt, const ExtremeOptions& o) {
  if (!(o.duration > 0.0)) throw std::invalid_argument("estimate_extreme: duration must be > 0");
  if (o.method == ExtremeMethod::GumbelBlocks && o.blocks < 5)
    throw std::invalid_argument("estimate_extreme: gumbel-blocks needs blocks >= 5");
  std::vector<double> neg;
  std::span<const double> x = xin;
  if (!o.maxima) {
    neg.resize(xin.size());
    for (size_t j = 0; j < xin.size(); ++j) neg[j] = -xin[j];
    x = neg;
  }
  ExtremeEstimate e;
  e.mpm = e.gaussian_mpm = kNaN;
  e.method = "none";
  const Peaks p = extract_peaks(x, dt, o.peaks);
  e.peaks = p.values.size();
  e.peak_rate = p.rate;
  if (!(p.std > 1e-12 * std::abs(p.mean))) {  // constant up to rounding
    e.mpm = e.gaussian_mpm = *std::max_element(x.begin(), x.end());
    e.method = "constant";
    e.note = "zero variance: the MPM is the largest sample";
    return e;
  }
  e.gaussian_mpm = p.mean + rayleigh_mpm(p.std, p.tz, o.duration);
  if (o.method == ExtremeMethod::Rayleigh) {
    e.method = to_string(o.method);
    e.mpm = e.gaussian_mpm;
    e.cycles = std::isfinite(p.tz) ? o.duration / p.tz : 0.0;
    if (!std::isfinite(e.mpm)) e.note = "fewer than 2 mean up-crossings or fewer than 1 cycle in the duration";
    return e;
  }
  if (o.method == ExtremeMethod::GumbelBlocks) {
    const size_t len = x.size() / o.blocks;
    if (len < 3) {
      e.note = "record too short for " + std::to_string(o.blocks) + " blocks";
      return e;
    }
    std::vector<double> maxima(o.blocks);
    for (size_t b = 0; b < o.blocks; ++b)
      maxima[b] = *std::max_element(x.begin() + static_cast<long>(b * len), x.begin() + static_cast<long>((b + 1) * len));
    e.fit = fit_gumbel(maxima, 1.0);
    const double tb = static_cast<double>(len) * dt;
    e.cycles = o.duration / tb;
    if (!e.fit.ok) {
      e.note = "Gumbel fit of the block maxima failed";
      return e;
    }
    e.method = to_string(o.method);
    e.mpm = e.fit.location + e.fit.scale * std::log(e.cycles);
    return e;
  }
  // Peak-distribution fits on the positive excursions above the mean.
  std::vector<double> y;
  y.reserve(p.values.size());
  for (double v : p.values)
    if (v - p.mean > 0.0) y.push_back(v - p.mean);
  const double rate = static_cast<double>(y.size()) / p.duration;
  e.cycles = rate * o.duration;
  const auto fitted = static_cast<size_t>(std::ceil(o.tail_fraction * static_cast<double>(y.size()) - 1e-9));
  if (fitted < std::max<size_t>(o.min_peaks, 3)) {
    e.note = "too few peaks (" + std::to_string(fitted) + " fitted, " + std::to_string(o.min_peaks) + " needed)";
    return e;
  }
  if (!(e.cycles > 1.0)) {
    e.note = "fewer than one peak expected in the duration";
    return e;
  }
  if (o.method == ExtremeMethod::GumbelPeaks) {
    e.fit = fit_gumbel(y, o.tail_fraction);
    if (!e.fit.ok) {
      e.note = "Gumbel fit of the peaks failed";
      return e;
    }
    e.method = to_string(o.method);
    e.mpm = p.mean + e.fit.location - e.fit.scale * std::log(-std::log1p(-1.0 / e.cycles));
    return e;
  }
  ExtremeMethod used = o.method;
  if (o.method == ExtremeMethod::Weibull3) {
    e.fit = fit_weibull(y, true, 0.0, o.tail_fraction);
    if (!e.fit.ok) {
      used = ExtremeMethod::Weibull2;
      e.note = "3-parameter Weibull fit failed; 2-parameter fit used";
    }
  }
  if (used == ExtremeMethod::Weibull2) e.fit = fit_weibull(y, false, 0.0, o.tail_fraction);
  if (!e.fit.ok) {
    e.note = "Weibull fit of the peaks failed";
    return e;
  }
  e.method = to_string(used);
  e.mpm = p.mean + weibull_characteristic_largest(e.fit, e.cycles);
  return e;
}

}  // namespace coral::post
