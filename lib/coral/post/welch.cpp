#include "coral/post/welch.hpp"

#include <fftw3.h>

#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>
#include <stdexcept>
#include <string>

namespace coral::post {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

double welch_dof(std::span<const double> w, size_t step, size_t k) {
  double w2 = 0.0;
  for (double v : w) w2 += v * v;
  double denom = 1.0;
  for (size_t m = 1; m < k; ++m) {
    const size_t shift = m * step;
    if (shift >= w.size()) break;
    double r = 0.0;
    for (size_t t = 0; t + shift < w.size(); ++t) r += w[t] * w[t + shift];
    r /= w2;
    denom += 2.0 * (1.0 - static_cast<double>(m) / static_cast<double>(k)) * r * r;
  }
  return 2.0 * static_cast<double>(k) / denom;
}

std::pair<double, double> chi_square_band(double dof, double p) {
  if (!(dof > 0.0) || !(p > 0.0 && p < 1.0)) throw std::invalid_argument("chi_square_band: need dof > 0, 0 < p < 1");
  boost::math::chi_squared dist(dof);
  return {boost::math::quantile(dist, 0.5 * (1.0 - p)) / dof, boost::math::quantile(dist, 0.5 * (1.0 + p)) / dof};
}

WelchSpectrum welch(std::span<const double> x, double dt, const WelchOptions& o) {
  if (!(dt > 0.0)) throw std::invalid_argument("welch: dt must be > 0");
  if (!(o.overlap >= 0.0 && o.overlap < 1.0)) throw std::invalid_argument("welch: overlap must be in [0, 1)");
  size_t len = o.segment_length;
  if (len == 0) {
    len = 8;
    while (len * 2 <= x.size() / 8) len *= 2;
  }
  if (len < 8 || len % 2 != 0) throw std::invalid_argument("welch: segment length must be even and >= 8 (got " + std::to_string(len) + ")");
  if (x.size() < len)
    throw std::invalid_argument("welch: record of " + std::to_string(x.size()) + " samples is shorter than one segment (" +
                                std::to_string(len) + ")");
  const size_t step = len - static_cast<size_t>(std::lround(o.overlap * static_cast<double>(len)));
  if (step == 0) throw std::invalid_argument("welch: overlap leaves no segment step");
  const size_t k_seg = 1 + (x.size() - len) / step;

  std::vector<double> w(len);
  double w2 = 0.0;
  for (size_t t = 0; t < len; ++t) {
    const double s = std::sin(kPi * static_cast<double>(t) / static_cast<double>(len));
    w[t] = s * s;
    w2 += w[t] * w[t];
  }
  double* buf = fftw_alloc_real(len);
  fftw_complex* spec = fftw_alloc_complex(len / 2 + 1);
  fftw_plan plan = fftw_plan_dft_r2c_1d(static_cast<int>(len), buf, spec, FFTW_ESTIMATE);
  WelchSpectrum out;
  out.segment_length = len;
  out.segments = k_seg;
  out.d_omega = 2.0 * kPi / (static_cast<double>(len) * dt);
  out.density.assign(len / 2 + 1, 0.0);
  out.omega.resize(len / 2 + 1);
  for (size_t k = 0; k <= len / 2; ++k) out.omega[k] = static_cast<double>(k) * out.d_omega;
  for (size_t s = 0; s < k_seg; ++s) {
    const double* seg = x.data() + s * step;
    double mean = 0.0;
    if (o.remove_mean) {
      for (size_t t = 0; t < len; ++t) mean += seg[t];
      mean /= static_cast<double>(len);
    }
    for (size_t t = 0; t < len; ++t) buf[t] = (seg[t] - mean) * w[t];
    fftw_execute(plan);
    for (size_t k = 0; k <= len / 2; ++k) out.density[k] += spec[k][0] * spec[k][0] + spec[k][1] * spec[k][1];
  }
  fftw_destroy_plan(plan);
  fftw_free(buf);
  fftw_free(spec);
  const double scale = dt / (2.0 * kPi * w2 * static_cast<double>(k_seg));
  for (size_t k = 0; k <= len / 2; ++k) out.density[k] *= scale * ((k == 0 || k == len / 2) ? 1.0 : 2.0);
  out.dof = welch_dof(w, step, k_seg);
  return out;
}

}  // namespace coral::post
