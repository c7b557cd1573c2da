#include "coral/env/wave_synthesis.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "coral/env/airy.hpp"

namespace coral::env {

std::string to_string(Stretching s) { return s == Stretching::wheeler ? "wheeler" : "none"; }

Stretching parse_stretching(std::string_view text) {
  if (text == "none") return Stretching::none;
  if (text == "wheeler") return Stretching::wheeler;
  throw std::invalid_argument("unknown stretching '" + std::string(text) + "' (none, wheeler)");
}

/// FFTW c2r plan of length N with its buffers.
struct WaveSynthesis::Fft {
  explicit Fft(size_t n) : n(n) {
    in = fftw_alloc_complex(n / 2 + 1);
    out = fftw_alloc_real(n);
    if (!in || !out) throw std::bad_alloc();
    plan = fftw_plan_dft_c2r_1d(static_cast<int>(n), in, out, FFTW_ESTIMATE);
    if (!plan) throw std::runtime_error("FFTW: cannot plan a c2r transform of length " + std::to_string(n));
  }
  ~Fft() {
    fftw_destroy_plan(plan);
    fftw_free(in);
    fftw_free(out);
  }
  size_t n;
  fftw_complex* in = nullptr;
  double* out = nullptr;
  fftw_plan plan = nullptr;
};

WaveSynthesis::WaveSynthesis(WaveComponents components, double dt, size_t samples, double t0)
    : c_(std::move(components)), dt_(dt), t0_(t0), n_(samples) {
  if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("wave synthesis: dt must be > 0 s");
  const double ratio = c_.duration / dt;
  const bool divides = c_.duration > 0.0 && std::abs(ratio - std::round(ratio)) <= 1e-9 * ratio;
  if (n_ == 0) {
    if (!divides)
      throw std::invalid_argument("wave synthesis: the time step dt = " + std::to_string(dt) +
                                  " s does not divide the record length " + std::to_string(c_.duration) + " s");
    n_ = static_cast<size_t>(std::llround(ratio));
  }
  if (n_ < 2) throw std::invalid_argument("wave synthesis: fewer than 2 samples");
  fft_ = c_.record_length && divides && static_cast<size_t>(std::llround(ratio)) == n_;
  if (fft_) {
    for (long m : c_.index)
      if (m < 1 || static_cast<size_t>(2 * m) >= n_)
        throw std::invalid_argument("wave synthesis: omega = " + std::to_string(static_cast<double>(m) * c_.grid_step) +
                                    " rad/s is not below the Nyquist frequency pi/dt = " + std::to_string(kPi / dt) +
                                    " rad/s");
    plan_ = std::make_unique<Fft>(n_);
  }
}

WaveSynthesis::~WaveSynthesis() = default;

std::vector<double> WaveSynthesis::time() const {
  std::vector<double> t(n_);
  for (size_t j = 0; j < n_; ++j) t[j] = t0_ + static_cast<double>(j) * dt_;
  return t;
}

void WaveSynthesis::synthesise(std::span<const Complex> coef, std::span<double> out) {
  if (coef.size() != c_.size() || out.size() != n_) throw std::invalid_argument("wave synthesis: size mismatch");
  if (fft_) {
    Fft& f = *plan_;
    std::fill(f.in[0], f.in[0] + 2 * (n_ / 2 + 1), 0.0);
    for (size_t k = 0; k < coef.size(); ++k) {
      const Complex x = 0.5 * coef[k] * std::polar(1.0, c_.omega[k] * t0_);
      const auto m = static_cast<size_t>(c_.index[k]);
      f.in[m][0] += x.real();
      f.in[m][1] += x.imag();
    }
    fftw_execute(f.plan);  // out[j] = sum_m X[m] e^{2 pi i m j / N} + c.c. (unnormalised backward)
    std::copy(f.out, f.out + n_, out.begin());
    return;
  }
  std::fill(out.begin(), out.end(), 0.0);
  constexpr size_t kReseed = 512;  // exact restart of the rotation recurrence against drift
  for (size_t k = 0; k < coef.size(); ++k) {
    const double w = c_.omega[k];
    const double sr = std::cos(w * dt_), si = std::sin(w * dt_);
    for (size_t j0 = 0; j0 < n_; j0 += kReseed) {
      const Complex z0 = coef[k] * std::polar(1.0, w * (t0_ + static_cast<double>(j0) * dt_));
      double zr = z0.real(), zi = z0.imag();
      const size_t j1 = std::min(n_, j0 + kReseed);
      for (size_t j = j0; j < j1; ++j) {  // z <- z e^{i w dt} in real arithmetic (no __muldc3)
        out[j] += zr;
        const double t = zr * sr - zi * si;
        zi = zr * si + zi * sr;
        zr = t;
      }
    }
  }
}

std::vector<double> WaveSynthesis::elevation(double x, double y) {
  std::vector<Complex> coef(c_.size());
  for (size_t k = 0; k < c_.size(); ++k)
    coef[k] = c_.complex_amplitude(k) *
              std::polar(1.0, -c_.wave_number[k] * (x * std::cos(c_.heading[k]) + y * std::sin(c_.heading[k])));
  std::vector<double> eta(n_);
  synthesise(coef, eta);
  return eta;
}

namespace {

/// Transfer functions of all components at p (7 channels: u, v, w, ax, ay, az, p).
std::array<std::vector<Complex>, 7> transfers(const WaveComponents& c, const Vec3& p, const KinematicsOptions& o) {
  std::array<std::vector<Complex>, 7> t;
  for (auto& v : t) v.resize(c.size());
  for (size_t k = 0; k < c.size(); ++k) {
    if (!(c.omega[k] > 0.0)) continue;
    const AiryKinematics q = AiryWave(c.omega[k], c.heading[k], o.depth, o.g, o.rho).at(p);
    const Complex a = c.complex_amplitude(k);
    for (int i = 0; i < 3; ++i) {
      t[static_cast<size_t>(i)][k] = a * q.velocity(i);
      t[static_cast<size_t>(3 + i)][k] = a * q.acceleration(i);
    }
    t[6][k] = a * q.pressure;
  }
  return t;
}

std::vector<double>& channel(KinematicsRecord& r, size_t i) {
  return i < 3 ? r.velocity[i] : (i < 6 ? r.acceleration[i - 3] : r.pressure);
}

}  // namespace

KinematicsRecord WaveSynthesis::kinematics(const Vec3& p, const KinematicsOptions& o) {
  KinematicsRecord r;
  r.eta = elevation(p.x(), p.y());
  for (size_t i = 0; i < 7; ++i) channel(r, i).assign(n_, 0.0);
  r.wet.assign(n_, 0);
  const bool deep = is_infinite_depth(o.depth);
  const double z = p.z();
  if (o.stretching == Stretching::none) {
    if (z > 0.0 || (!deep && z < -o.depth)) return r;
    const auto t = transfers(c_, p, o);
    for (size_t i = 0; i < 7; ++i) synthesise(t[i], channel(r, i));
    r.wet.assign(n_, 1);
    return r;
  }
  // Wheeler: stretched coordinate per sample
  std::vector<double> zs(n_);
  double lo = 0.0, hi = -1e300;
  bool any_wet = false;
  for (size_t j = 0; j < n_; ++j) {
    const double eta = r.eta[j];
    if (z > eta || (!deep && z < -o.depth)) continue;
    zs[j] = deep ? z - eta : (z - eta) * o.depth / (o.depth + eta);
    if (!any_wet) lo = hi = zs[j];
    lo = std::min(lo, zs[j]);
    hi = std::max(hi, zs[j]);
    r.wet[j] = 1;
    any_wet = true;
  }
  if (!any_wet) return r;
  if (!fft_) {  // direct sum per sample at its own z_s
    for (size_t j = 0; j < n_; ++j) {
      if (!r.wet[j]) continue;
      const double t = t0_ + static_cast<double>(j) * dt_;
      for (size_t k = 0; k < c_.size(); ++k) {
        const AiryKinematics q = AiryWave(c_.omega[k], c_.heading[k], o.depth, o.g, o.rho).at({p.x(), p.y(), zs[j]});
        const Complex a = c_.complex_amplitude(k) * std::polar(1.0, c_.omega[k] * t);
        for (size_t i = 0; i < 3; ++i) {
          r.velocity[i][j] += (a * q.velocity(static_cast<Eigen::Index>(i))).real();
          r.acceleration[i][j] += (a * q.acceleration(static_cast<Eigen::Index>(i))).real();
        }
        r.pressure[j] += (a * q.pressure).real();
      }
    }
    return r;
  }
  constexpr size_t kLevels = 16;
  if (hi - lo < 1e-9) hi = lo + 1e-9;
  std::array<double, kLevels> node{}, weight{};
  for (size_t l = 0; l < kLevels; ++l) {  // Chebyshev points of the first kind on [lo, hi]
    const double th = kPi * (2.0 * static_cast<double>(l) + 1.0) / (2.0 * kLevels);
    node[l] = std::min(0.0, 0.5 * (lo + hi) + 0.5 * (hi - lo) * std::cos(th));
    weight[l] = ((l % 2) ? -1.0 : 1.0) * std::sin(th);  // barycentric weights of the first kind
  }
  std::vector<std::array<std::vector<double>, 7>> level(kLevels);
  for (size_t l = 0; l < kLevels; ++l) {
    const auto t = transfers(c_, {p.x(), p.y(), node[l]}, o);
    for (size_t i = 0; i < 7; ++i) {
      level[l][i].resize(n_);
      synthesise(t[i], level[l][i]);
    }
  }
  for (size_t j = 0; j < n_; ++j) {
    if (!r.wet[j]) continue;
    std::array<double, kLevels> b{};
    size_t exact = kLevels;
    double sum = 0.0;
    for (size_t l = 0; l < kLevels; ++l) {
      const double d = zs[j] - node[l];
      if (d == 0.0) { exact = l; break; }
      b[l] = weight[l] / d;
      sum += b[l];
    }
    for (size_t i = 0; i < 7; ++i) {
      double v = 0.0;
      if (exact < kLevels) v = level[exact][i][j];
      else {
        for (size_t l = 0; l < kLevels; ++l) v += b[l] * level[l][i][j];
        v /= sum;
      }
      channel(r, i)[j] = v;
    }
  }
  return r;
}

}  // namespace coral::env
