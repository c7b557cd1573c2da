#include "coral/post/decay_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace coral::post {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTwoPi = 6.283185307179586476925286766559;

/// Crossing time (in samples from 0) of y between samples j and j+1 (y_j, y_{j+1} of opposite
/// sign or y_{j+1} = 0): root of the cubic through j-1 .. j+2, Newton from the linear guess.
double crossing(std::span<const double> y, size_t j) {
  const double a = y[j], b = y[j + 1];
  double s = a / (a - b);  // linear guess in [0, 1]
  if (j == 0 || j + 2 >= y.size()) return static_cast<double>(j) + s;
  const double ym = y[j - 1], yp = y[j + 2];
  // Lagrange cubic on nodes -1, 0, 1, 2 in the local coordinate s.
  auto p = [&](double t, double& dp) {
    const double l0 = -t * (t - 1) * (t - 2) / 6.0, l1 = (t + 1) * (t - 1) * (t - 2) / 2.0;
    const double l2 = -(t + 1) * t * (t - 2) / 2.0, l3 = (t + 1) * t * (t - 1) / 6.0;
    const double d0 = -(3 * t * t - 6 * t + 2) / 6.0, d1 = (3 * t * t - 4 * t - 1) / 2.0;
    const double d2 = -(3 * t * t - 2 * t - 2) / 2.0, d3 = (3 * t * t - 1) / 6.0;
    dp = ym * d0 + a * d1 + b * d2 + yp * d3;
    return ym * l0 + a * l1 + b * l2 + yp * l3;
  };
  const double lin = s;
  for (int it = 0; it < 8; ++it) {
    double dp;
    const double v = p(s, dp);
    if (!(std::abs(dp) > 0.0)) break;
    const double step = v / dp;
    s -= step;
    if (std::abs(step) < 1e-14) break;
  }
  if (!(s >= 0.0 && s <= 1.0)) s = lin;
  return static_cast<double>(j) + s;
}

/// Extreme of y (largest |y|) in samples [lo, hi], parabola-refined: time in samples and value.
void extreme(std::span<const double> y, size_t lo, size_t hi, double& at, double& value) {
  size_t best = lo;
  for (size_t i = lo; i <= hi; ++i)
    if (std::abs(y[i]) > std::abs(y[best])) best = i;
  at = static_cast<double>(best);
  value = y[best];
  if (best == 0 || best + 1 >= y.size()) return;
  const double a = y[best - 1], b = y[best], c = y[best + 1];
  const double den = a - 2.0 * b + c;
  if (den != 0.0) {
    const double d = 0.5 * (a - c) / den;
    if (std::abs(d) <= 0.5) {
      at += d;
      value = b - 0.25 * (a - c) * d;
    }
  }
}

struct Extracted {
  std::vector<double> crossings;  // in samples
  std::vector<double> times, values;
};

/// Crossings of y and the extremes between them, stopped at the first extreme below `floor`.
Extracted extract(std::span<const double> y, double min_ratio) {
  Extracted e;
  std::vector<size_t> idx;  // sign change between idx and idx+1
  for (size_t j = 0; j + 1 < y.size(); ++j)
    if ((y[j] > 0.0 && y[j + 1] <= 0.0) || (y[j] < 0.0 && y[j + 1] >= 0.0)) {
      if (y[j + 1] == 0.0 && j + 2 < y.size() && (y[j + 2] > 0.0) == (y[j] > 0.0)) continue;  // touch
      idx.push_back(j);
    }
  // Extremes: before the first crossing, between crossings, after the last (if interior).
  size_t lo = 0;
  double largest = 0.0;
  for (size_t k = 0; k <= idx.size(); ++k) {
    const size_t hi = k < idx.size() ? idx[k] : y.size() - 1;
    if (hi < lo) break;
    double at, value;
    extreme(y, lo, hi, at, value);
    if (k == idx.size() && at >= static_cast<double>(y.size() - 1)) break;  // still falling at the end
    largest = std::max(largest, std::abs(value));
    if (std::abs(value) < min_ratio * largest) break;
    e.times.push_back(at);
    e.values.push_back(value);
    if (k < idx.size()) e.crossings.push_back(crossing(y, idx[k]));
    lo = k < idx.size() ? idx[k] + 1 : y.size();
  }
  return e;
}

double median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  const size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(m), v.end());
  return v[m];
}

}  // namespace

DecayResult analyse_decay(std::span<const double> x, double dt, const DecayOptions& o) {
  if (!(dt > 0.0)) throw std::invalid_argument("analyse_decay: dt must be > 0");
  if (x.size() < 8) throw std::invalid_argument("analyse_decay: need at least 8 samples");
  if (!(o.min_amplitude_ratio >= 0.0 && o.min_amplitude_ratio < 1.0))
    throw std::invalid_argument("analyse_decay: min_amplitude_ratio must be in [0, 1)");
  DecayResult r;
  std::vector<double> y(x.size());
  double xe = o.equilibrium;
  const bool estimate = !std::isfinite(xe);
  if (estimate) {
    const size_t tail = std::max<size_t>(1, x.size() / 10);
    xe = 0.0;
    for (size_t j = x.size() - tail; j < x.size(); ++j) xe += x[j];
    xe /= static_cast<double>(tail);
  }
  Extracted e;
  for (int pass = 0; pass < (estimate ? 3 : 1); ++pass) {
    for (size_t j = 0; j < x.size(); ++j) y[j] = x[j] - xe;
    e = extract(y, o.min_amplitude_ratio);
    if (!estimate || pass == 2 || e.values.size() < 3) break;
    std::vector<double> aitken;
    double range = 0.0;
    for (double v : e.values) range = std::max(range, std::abs(v));
    for (size_t j = 0; j + 2 < e.values.size(); ++j) {
      const double e0 = e.values[j] + xe, e1 = e.values[j + 1] + xe, e2 = e.values[j + 2] + xe;
      const double den = e0 + e2 - 2.0 * e1;
      if (std::abs(den) > 0.05 * range) aitken.push_back((e0 * e2 - e1 * e1) / den);
    }
    const double m = median(aitken);
    if (std::isfinite(m)) xe = m;
  }
  if (o.drift_correction && e.crossings.size() >= 3) {
    // period in samples from the crossings of the first pass, then y <- y - MA_T(y) three times
    const double tp = 2.0 * (e.crossings.back() - e.crossings.front()) / static_cast<double>(e.crossings.size() - 1);
    const auto w = static_cast<size_t>(std::llround(tp));
    if (w >= 4 && w < x.size()) {
      for (size_t j = 0; j < x.size(); ++j) y[j] = x[j] - xe;
      std::vector<double> prefix(x.size() + 1), ma(x.size());
      for (int pass = 0; pass < 3; ++pass) {
        prefix[0] = 0.0;
        for (size_t j = 0; j < y.size(); ++j) prefix[j + 1] = prefix[j] + y[j];
        const size_t h = w / 2, n = y.size();
        for (size_t j = 0; j < n; ++j) {
          const size_t c = std::clamp(j, h, n - 1 - h);  // window held inside the record at the ends
          ma[j] = (prefix[c + h + 1] - prefix[c - h]) / static_cast<double>(2 * h + 1);
        }
        for (size_t j = 0; j < n; ++j) y[j] -= ma[j];
      }
      e = extract(y, o.min_amplitude_ratio);
    }
  }
  r.equilibrium = xe;
  for (double c : e.crossings) r.crossings.push_back(o.t0 + c * dt);
  for (size_t j = 0; j < e.values.size(); ++j) r.extrema.push_back({o.t0 + e.times[j] * dt, e.values[j]});
  r.period = r.damping_ratio = r.undamped_period = r.omega_n = kNaN;
  r.period_std = r.damping_std = kNaN;
  if (r.extrema.size() < 3) {
    r.note = "fewer than 3 extremes (" + std::to_string(r.extrema.size()) + "): no full cycle";
    return r;
  }
  // Cycles E_j -> E_{j+2}; the period needs the crossing after E_{j+2}.
  for (size_t j = 0; j + 2 < r.extrema.size() && j + 2 < r.crossings.size(); ++j) {
    DecayCycle c;
    c.polarity = r.extrema[j].value > 0.0 ? 1 : -1;
    c.t_start = r.extrema[j].time;
    c.t_end = r.extrema[j + 2].time;
    c.period = r.crossings[j + 2] - r.crossings[j];
    c.amplitude_start = std::abs(r.extrema[j].value);
    c.amplitude_end = std::abs(r.extrema[j + 2].value);
    c.amplitude = 0.5 * (c.amplitude_start + c.amplitude_end);
    c.log_decrement = std::log(c.amplitude_start / c.amplitude_end);
    c.damping_ratio = c.log_decrement / std::sqrt(kTwoPi * kTwoPi + c.log_decrement * c.log_decrement);
    r.cycles.push_back(c);
  }
  for (size_t j = o.skip_cycles; j < r.cycles.size(); ++j) {
    if (o.max_cycles > 0 && r.cycles_used >= o.max_cycles) break;
    r.cycles[j].used = true;
    ++r.cycles_used;
  }
  if (r.cycles_used == 0) {
    r.note = r.cycles.empty() ? "no full cycle with a following crossing" : "all cycles skipped";
    return r;
  }
  double st = 0, sz = 0, sa = 0;
  for (const auto& c : r.cycles)
    if (c.used) st += c.period, sz += c.damping_ratio, sa += c.amplitude;
  const double n = static_cast<double>(r.cycles_used);
  r.period = st / n;
  r.damping_ratio = sz / n;
  double vt = 0, vz = 0, saa = 0, saz = 0;
  const double ma = sa / n;
  for (const auto& c : r.cycles)
    if (c.used) {
      vt += std::pow(c.period - r.period, 2);
      vz += std::pow(c.damping_ratio - r.damping_ratio, 2);
      saa += std::pow(c.amplitude - ma, 2);
      saz += (c.amplitude - ma) * (c.damping_ratio - r.damping_ratio);
    }
  r.period_std = r.cycles_used > 1 ? std::sqrt(vt / (n - 1)) : 0.0;
  r.damping_std = r.cycles_used > 1 ? std::sqrt(vz / (n - 1)) : 0.0;
  r.undamped_period = r.period * std::sqrt(std::max(0.0, 1.0 - r.damping_ratio * r.damping_ratio));
  r.omega_n = kTwoPi / r.undamped_period;
  if (r.cycles_used >= 3 && saa > 1e-6 * ma * ma * n) {
    r.zeta2 = saz / saa;
    r.zeta1 = r.damping_ratio - r.zeta2 * ma;
    r.fit_r2 = vz > 0.0 ? saz * saz / (saa * vz) : 1.0;
    r.fit_ok = true;
  } else {
    r.zeta1 = r.damping_ratio;
    r.zeta2 = 0.0;
    r.fit_r2 = kNaN;
    r.note = "zeta(A) not fitted: fewer than 3 cycles or no amplitude spread";
  }
  r.p1 = 2.0 * r.omega_n * r.zeta1;
  r.p2 = 3.0 * kTwoPi / 8.0 * r.zeta2;  // 3 pi zeta2 / 4
  return r;
}

double decay_envelope(const DecayResult& r, double t) {
  const DecayCycle* first = nullptr;
  for (const auto& c : r.cycles)
    if (c.used) {
      first = &c;
      break;
    }
  if (!first || !std::isfinite(r.omega_n)) return kNaN;
  const double as = first->amplitude_start, tau = t - first->t_start, w = r.omega_n;
  if (!r.fit_ok) return as * std::exp(-r.damping_ratio * w * tau);
  const double z1 = r.zeta1, z2 = r.zeta2;
  if (std::abs(z1 * w * tau) < 1e-9) return as / (1.0 + z2 * as * w * tau);
  const double g = std::exp(-z1 * w * tau);
  return z1 * as * g / (z1 + z2 * as * (1.0 - g));
}

}  // namespace coral::post
