#include "coral/hydro/retardation.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "coral/core/error.hpp"
#include "coral/core/text.hpp"
#include "coral/hydro/hydro_database.hpp"

namespace coral::hydro {

std::string to_string(TailModel t) { return t == TailModel::kNone ? "none" : "fit"; }
std::optional<TailModel> parse_tail_model(std::string_view s) {
  if (s == "none") return TailModel::kNone;
  if (s == "fit" || s == "power") return TailModel::kPowerLaw;
  return std::nullopt;
}
std::string to_string(PairSelection p) { return p == PairSelection::kAll ? "all" : "diagonal"; }
std::optional<PairSelection> parse_pair_selection(std::string_view s) {
  if (s == "all") return PairSelection::kAll;
  if (s == "diagonal") return PairSelection::kDiagonal;
  return std::nullopt;
}

namespace {

/// sinc(u) = sin u / u and j1(u) = (sin u - u cos u) / u^2, with series below |u| = 1e-3.
inline void sinc_j1(double u, double& sinc, double& j1) {
  if (std::abs(u) < 1e-3) {
    const double u2 = u * u;
    sinc = 1.0 - u2 / 6.0;
    j1 = u / 3.0 - u * u2 / 30.0;
  } else {
    const double s = std::sin(u), c = std::cos(u);
    sinc = s / u;
    j1 = (s - u * c) / (u * u);
  }
}

/// The node grid of the tail: omega0 * ratio^k up to kTailExtent * omega0.
std::vector<double> tail_nodes(double omega0) {
  std::vector<double> x{omega0};
  while (x.back() < kTailExtent * omega0 * (1 - 1e-12)) x.push_back(std::min(x.back() * kTailRatio, kTailExtent * omega0));
  return x;
}

void check_finite(const MatX& m, const char* what, double omega) {
  if (!m.allFinite())
    throw NumericalError("retardation: non-finite " + std::string(what) + " at omega = " + format_number(omega, 6) + " rad/s");
}

/// K for several curves on one grid: vd is (nodes incl. omega = 0) x curves, tails per curve.
MatX kernels(const std::vector<double>& nodes, const MatX& vd, const std::vector<PowerTail>& tails,
             std::span<const double> time) {
  const Eigen::Index nt = static_cast<Eigen::Index>(time.size()), nc = vd.cols();
  const Eigen::Index nd = static_cast<Eigen::Index>(nodes.size());
  MatX wd(nt, nd);
  std::vector<double> w(nodes.size());
  for (Eigen::Index n = 0; n < nt; ++n) {
    linear_fourier_weights(nodes, time[static_cast<size_t>(n)], w, {});
    for (Eigen::Index k = 0; k < nd; ++k) wd(n, k) = w[static_cast<size_t>(k)];
  }
  MatX k = wd * vd;
  bool any_tail = false;
  for (const auto& t : tails) any_tail = any_tail || t.active;
  if (any_tail) {
    const std::vector<double> tn = tail_nodes(nodes.back());
    const Eigen::Index ntn = static_cast<Eigen::Index>(tn.size());
    MatX vt = MatX::Zero(ntn, nc);
    for (Eigen::Index c = 0; c < nc; ++c)
      if (tails[static_cast<size_t>(c)].active)
        for (Eigen::Index q = 0; q < ntn; ++q) vt(q, c) = tails[static_cast<size_t>(c)].value(tn[static_cast<size_t>(q)]);
    MatX wt(nt, ntn);
    std::vector<double> ww(tn.size());
    for (Eigen::Index n = 0; n < nt; ++n) {
      linear_fourier_weights(tn, time[static_cast<size_t>(n)], ww, {});
      for (Eigen::Index q = 0; q < ntn; ++q) wt(n, q) = ww[static_cast<size_t>(q)];
    }
    k += wt * vt;
    for (Eigen::Index c = 0; c < nc; ++c) {
      const PowerTail& t = tails[static_cast<size_t>(c)];
      if (!t.active) continue;
      for (Eigen::Index n = 0; n < nt; ++n) k(n, c) += power_tail_remainder(t.c, t.p, tn.back(), time[static_cast<size_t>(n)]);
    }
  }
  return k * (2.0 / kPi);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

void linear_fourier_weights(std::span<const double> x, double t, std::span<double> wc, std::span<double> ws) {
  std::fill(wc.begin(), wc.end(), 0.0);
  std::fill(ws.begin(), ws.end(), 0.0);
  for (size_t k = 0; k + 1 < x.size(); ++k) {
    const double h = x[k + 1] - x[k], m = 0.5 * (x[k] + x[k + 1]);
    double sinc, j1;
    sinc_j1(0.5 * h * t, sinc, j1);
    const double cm = std::cos(m * t), sm = std::sin(m * t), hh = 0.5 * h;
    if (!wc.empty()) {
      wc[k] += hh * (sinc * cm + j1 * sm);
      wc[k + 1] += hh * (sinc * cm - j1 * sm);
    }
    if (!ws.empty()) {
      ws[k] += hh * (sinc * sm - j1 * cm);
      ws[k + 1] += hh * (sinc * sm + j1 * cm);
    }
  }
}

double power_tail_remainder(double c, double p, double w, double t) {
  const double f = c * std::pow(w, -p);
  if (w * t < 4.0) return f * w / (p - 1.0);
  // int_W^inf f cos = -f(W) sin(Wt)/t - f'(W) cos(Wt)/t^2 + O(f''/t^3), f' = -p f / W
  return -f * std::sin(w * t) / t + p * f / w * std::cos(w * t) / (t * t);
}

PowerTail fit_power_tail(std::span<const double> omega, std::span<const double> b, size_t points) {
  PowerTail tail;
  const size_t n = omega.size();
  if (n < 2 || points < 2) {
    tail.note = "fewer than 2 points for the tail fit";
    return tail;
  }
  const size_t m = std::min(points, n);
  const double sign = b[n - 1] >= 0 ? 1.0 : -1.0;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (size_t k = n - m; k < n; ++k) {
    if (!(sign * b[k] > 0)) {
      tail.note = "the last " + std::to_string(m) + " values change sign or vanish";
      return tail;
    }
    const double x = std::log(omega[k]), y = std::log(sign * b[k]);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  const double den = m * sxx - sx * sx;
  const double slope = (m * sxy - sx * sy) / den;
  tail.p = -slope;
  tail.omega0 = omega[n - 1];
  if (!(tail.p > kMinTailExponent)) {
    tail.note = "fitted decay exponent p = " + format_number(tail.p, 4) + " is not > " + format_number(kMinTailExponent, 3);
    return tail;
  }
  tail.c = b[n - 1] * std::pow(tail.omega0, tail.p);
  tail.active = true;
  return tail;
}

std::vector<double> retardation_kernel(std::span<const double> omega, std::span<const double> b,
                                       std::span<const double> time, const PowerTail& tail) {
  std::vector<double> nodes{0.0};
  MatX vd(static_cast<Eigen::Index>(omega.size() + 1), 1);
  vd(0, 0) = 0.0;
  for (size_t k = 0; k < omega.size(); ++k) {
    nodes.push_back(omega[k]);
    vd(static_cast<Eigen::Index>(k + 1), 0) = b[k];
  }
  const MatX k = kernels(nodes, vd, {tail}, time);
  return std::vector<double>(k.data(), k.data() + k.size());
}

std::vector<double> kernel_sine_transform(std::span<const double> time, std::span<const double> k,
                                          std::span<const double> omega) {
  std::vector<double> out(omega.size()), ws(time.size());
  for (size_t q = 0; q < omega.size(); ++q) {
    linear_fourier_weights(time, omega[q], {}, ws);
    double s = 0;
    for (size_t n = 0; n < time.size(); ++n) s += ws[n] * k[n];
    out[q] = s;
  }
  return out;
}

KernelLength kernel_length(std::span<const double> time, std::span<const double> k, double decay_fraction,
                           double energy_fraction) {
  KernelLength r;
  const size_t n = k.size();
  double kmax = 0;
  for (double v : k) kmax = std::max(kmax, std::abs(v));
  if (n < 2 || kmax == 0) return r;
  size_t last = 0;
  for (size_t q = 0; q < n; ++q)
    if (std::abs(k[q]) >= decay_fraction * kmax) last = q;
  r.amplitude = time[std::min(last + 1, n - 1)];
  r.decayed = last + 1 < n && r.amplitude <= 0.9 * time.back();
  // energy: smallest T with int_T^end K^2 dt <= energy_fraction * total (trapezoid)
  std::vector<double> tailsum(n, 0.0);
  for (size_t q = n - 1; q-- > 0;)
    tailsum[q] = tailsum[q + 1] + 0.5 * (k[q] * k[q] + k[q + 1] * k[q + 1]) * (time[q + 1] - time[q]);
  const double total = tailsum[0];
  size_t qe = 0;
  while (qe + 1 < n && tailsum[qe] > energy_fraction * total) ++qe;
  r.energy = time[qe];
  return r;
}

long RetardationResult::pair_index(size_t i, size_t j) const {
  for (size_t p = 0; p < pairs.size(); ++p)
    if (pairs[p].i == i && pairs[p].j == j) return static_cast<long>(p);
  return -1;
}

size_t RetardationResult::samples_to_length() const {
  if (time.empty()) return 0;
  const size_t n = static_cast<size_t>(std::ceil(kernel_length / dt - 1e-9)) + 1;
  return std::min(std::max<size_t>(n, 2), time.size());
}

RetardationResult compute_retardation(const std::vector<double>& omega, const std::vector<MatX>& a,
                                      const std::vector<MatX>& b, const MatX* a_inf_given,
                                      const RetardationOptions& opt) {
  const size_t nw = omega.size();
  if (nw < 2 || a.size() != nw || b.size() != nw)
    throw ConfigError("retardation: need >= 2 frequencies with added mass and damping");
  if (!(omega.front() > 0)) throw ConfigError("retardation: frequencies must be > 0 (the zero-frequency row is separate)");
  for (size_t q = 0; q < nw; ++q) {
    check_finite(a[q], "added mass", omega[q]);
    check_finite(b[q], "damping", omega[q]);
    if (q > 0 && !(omega[q] > omega[q - 1])) throw ConfigError("retardation: frequencies must ascend");
  }
  RetardationResult r;
  const size_t nd = static_cast<size_t>(b[0].rows());
  r.ndof = nd;
  r.omega = omega;
  double dw_max = 0;
  for (size_t q = 1; q < nw; ++q) dw_max = std::max(dw_max, omega[q] - omega[q - 1]);
  r.dt = opt.dt > 0 ? opt.dt : kPi / (20.0 * omega.back());
  r.horizon = opt.duration > 0 ? opt.duration : kPi / dw_max;
  const size_t nt = static_cast<size_t>(std::floor(r.horizon / r.dt + 1e-9)) + 1;
  r.check_omega_max = opt.check_omega_max > 0 ? std::min(opt.check_omega_max, omega.back()) : omega.back();
  std::vector<char> inband(nw);
  size_t nband = 0;
  for (size_t q = 0; q < nw; ++q) nband += (inband[q] = omega[q] <= r.check_omega_max * (1 + 1e-12));
  if (nband < 2) throw ConfigError("retardation: fewer than 2 frequencies below the check band limit " + format_number(r.check_omega_max, 4) + " rad/s");
  r.time.resize(nt);
  for (size_t n = 0; n < nt; ++n) r.time[n] = static_cast<double>(n) * r.dt;

  // every pair is computed (cheap); the selection only decides what is reported
  const size_t np = nd * nd;
  std::vector<double> nodes{0.0};
  nodes.insert(nodes.end(), omega.begin(), omega.end());
  MatX vd = MatX::Zero(static_cast<Eigen::Index>(nw + 1), static_cast<Eigen::Index>(np));
  std::vector<PowerTail> tails(np);
  std::vector<double> bmax(np, 0.0), col(nw);
  for (size_t i = 0; i < nd; ++i)
    for (size_t j = 0; j < nd; ++j) {
      const size_t p = i * nd + j;
      for (size_t q = 0; q < nw; ++q) {
        col[q] = b[q](static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
        vd(static_cast<Eigen::Index>(q + 1), static_cast<Eigen::Index>(p)) = col[q];
        bmax[p] = std::max(bmax[p], std::abs(col[q]));
      }
      if (opt.tail == TailModel::kPowerLaw && bmax[p] > 0) tails[p] = fit_power_tail(omega, col, opt.tail_points);
      else tails[p].note = opt.tail == TailModel::kNone ? "tail disabled" : "zero damping";
    }
  const MatX k = kernels(nodes, vd, tails, r.time);

  // Ogilvie (2): S(omega) = int K sin(omega t) dt for all pairs at once
  MatX ws(static_cast<Eigen::Index>(nw), static_cast<Eigen::Index>(nt));
  std::vector<double> w(nt);
  for (size_t q = 0; q < nw; ++q) {
    linear_fourier_weights(r.time, omega[q], {}, w);
    for (size_t n = 0; n < nt; ++n) ws(static_cast<Eigen::Index>(q), static_cast<Eigen::Index>(n)) = w[n];
  }
  const MatX s = ws * k;  // nw x np
  r.a_inf = MatX::Zero(static_cast<Eigen::Index>(nd), static_cast<Eigen::Index>(nd));
  std::vector<long> selected;
  for (size_t i = 0; i < nd; ++i)
    for (size_t j = 0; j < nd; ++j) {
      const size_t p = i * nd + j;
      const Eigen::Index ii = static_cast<Eigen::Index>(i), jj = static_cast<Eigen::Index>(j);
      PairKernel pk;
      pk.i = i;
      pk.j = j;
      pk.tail = tails[p];
      const double scale = std::sqrt(bmax[i * nd + i] * bmax[j * nd + j]);
      pk.negligible = bmax[p] == 0 || bmax[p] < opt.negligible * scale;
      std::vector<double> kp(nt);
      for (size_t n = 0; n < nt; ++n) kp[n] = k(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(p));
      pk.k0 = kp[0];
      for (double v : kp) pk.k_max = std::max(pk.k_max, std::abs(v));
      const KernelLength len = kernel_length(r.time, kp, opt.decay_fraction, opt.energy_fraction);
      pk.length_amplitude = len.amplitude;
      pk.length_energy = len.energy;
      pk.length = std::max(len.amplitude, len.energy);
      pk.decayed = len.decayed;
      pk.a_inf_per_omega.resize(nw);
      for (size_t q = 0; q < nw; ++q)
        pk.a_inf_per_omega[q] = a[q](ii, jj) + s(static_cast<Eigen::Index>(q), static_cast<Eigen::Index>(p)) / omega[q];
      std::vector<double> band;
      for (size_t q = 0; q < nw; ++q)
        if (inband[q]) band.push_back(pk.a_inf_per_omega[q]);
      pk.a_inf = median(band);
      pk.a_inf_min = *std::min_element(band.begin(), band.end());
      pk.a_inf_max = *std::max_element(band.begin(), band.end());
      r.a_inf(ii, jj) = pk.a_inf;
      // Kramers-Kronig reconstruction (2) and its error relative to the variation of A
      pk.a_kk.resize(nw);
      double num = 0, den = 0, num_g = 0, den_g = 0;
      const bool given = a_inf_given != nullptr;
      if (given) pk.a_inf_given = (*a_inf_given)(ii, jj);
      for (size_t q = 0; q < nw; ++q) {
        const double sq = s(static_cast<Eigen::Index>(q), static_cast<Eigen::Index>(p)) / omega[q];
        const double aq = a[q](ii, jj);
        pk.a_kk[q] = pk.a_inf - sq;
        if (!inband[q]) continue;
        num += std::pow(pk.a_kk[q] - aq, 2);
        den += std::pow(aq - pk.a_inf, 2);
        if (given) {
          num_g += std::pow(*pk.a_inf_given - sq - aq, 2);
          den_g += std::pow(aq - *pk.a_inf_given, 2);
        }
      }
      pk.kk_error = den > 0 ? std::sqrt(num / den) : (num > 0 ? INFINITY : 0.0);
      if (given) {
        pk.kk_error_given = den_g > 0 ? std::sqrt(num_g / den_g) : (num_g > 0 ? INFINITY : 0.0);
        const double norm = std::sqrt(std::abs((*a_inf_given)(ii, ii) * (*a_inf_given)(jj, jj)));
        pk.a_inf_mismatch = norm > 0 ? std::abs(pk.a_inf - *pk.a_inf_given) / norm : 0.0;
      }
      const bool want = opt.pairs == PairSelection::kAll || i == j;
      if (want) r.pairs.push_back(std::move(pk));
    }
  for (const auto& pk : r.pairs)
    if (!pk.negligible) r.kernel_length = std::max(r.kernel_length, pk.length);
  // K columns of the reported pairs only
  r.k.resize(static_cast<Eigen::Index>(nt), static_cast<Eigen::Index>(r.pairs.size()));
  for (size_t c = 0; c < r.pairs.size(); ++c)
    r.k.col(static_cast<Eigen::Index>(c)) = k.col(static_cast<Eigen::Index>(r.pairs[c].i * nd + r.pairs[c].j));
  return r;
}

RetardationResult compute_retardation(const HydroDatabase& db, const RetardationOptions& options) {
  if (!db.has_radiation()) throw ConfigError(db.source() + ": no radiation data (.1) for the retardation functions");
  return compute_retardation(db.omega(), db.added_mass_table(), db.damping_table(),
                             db.has_a_infinite() ? &db.a_infinite() : nullptr, options);
}

}  // namespace coral::hydro
