#include "coral/post/time_statistics.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace coral::post {

std::vector<double> autocorrelation(std::span<const double> x, size_t max_lag) {
  const size_t n = x.size();
  if (n < 2 || max_lag >= n) throw std::invalid_argument("autocorrelation: need max_lag < n and n >= 2");
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(n);
  size_t m = 1;
  while (m < 2 * n) m *= 2;  // zero padding: no circular wrap-around
  double* buf = fftw_alloc_real(m);
  fftw_complex* spec = fftw_alloc_complex(m / 2 + 1);
  fftw_plan fwd = fftw_plan_dft_r2c_1d(static_cast<int>(m), buf, spec, FFTW_ESTIMATE);
  fftw_plan bwd = fftw_plan_dft_c2r_1d(static_cast<int>(m), spec, buf, FFTW_ESTIMATE);
  std::fill(buf, buf + m, 0.0);
  for (size_t j = 0; j < n; ++j) buf[j] = x[j] - mean;
  fftw_execute(fwd);
  for (size_t k = 0; k <= m / 2; ++k) {
    spec[k][0] = spec[k][0] * spec[k][0] + spec[k][1] * spec[k][1];
    spec[k][1] = 0.0;
  }
  fftw_execute(bwd);
  std::vector<double> rho(max_lag + 1);
  const double c0 = buf[0];
  for (size_t k = 0; k <= max_lag; ++k) rho[k] = c0 > 0.0 ? buf[k] / c0 : (k == 0 ? 1.0 : 0.0);
  fftw_destroy_plan(fwd);
  fftw_destroy_plan(bwd);
  fftw_free(buf);
  fftw_free(spec);
  return rho;
}

TimeStatistics time_statistics(std::span<const double> x) {
  TimeStatistics s;
  s.n = x.size();
  if (s.n < 4) throw std::invalid_argument("time_statistics: need at least 4 samples");
  const double n = static_cast<double>(s.n);
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= n;
  double m2 = 0.0, m3 = 0.0, m4 = 0.0;
  s.min = s.max = x[0];
  for (double v : x) {
    const double d = v - mean, d2 = d * d;
    m2 += d2;
    m3 += d2 * d;
    m4 += d2 * d2;
    s.min = std::min(s.min, v);
    s.max = std::max(s.max, v);
  }
  m2 /= n;
  m3 /= n;
  m4 /= n;
  s.mean = mean;
  s.std = std::sqrt(m2);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.skewness = m2 > 0 ? m3 / std::pow(m2, 1.5) : nan;
  s.kurtosis = m2 > 0 ? m4 / (m2 * m2) : nan;
  const size_t lag = std::max<size_t>(1, s.n / 10);
  const auto rho = autocorrelation(x, lag);
  double r[4] = {1.0, 1.0, 1.0, 1.0};
  for (size_t k = 1; k <= lag; ++k) {
    const double f = 2.0 * (1.0 - static_cast<double>(k) / n);
    double p = 1.0;
    for (int q = 0; q < 4; ++q) {
      p *= rho[k];
      r[q] += f * p;
    }
  }
  for (int q = 0; q < 4; ++q) s.correlation_sums[q] = r[q];
  s.se_mean = s.std * std::sqrt(std::max(r[0], 0.0) / n);
  s.se_std = s.std * std::sqrt(std::max(r[1], 0.0) / (2.0 * n));
  s.se_skewness = std::sqrt(6.0 * std::max(r[2], 0.0) / n);
  s.se_kurtosis = std::sqrt(24.0 * std::max(r[3], 0.0) / n);
  return s;
}

double zero_upcrossing_period(std::span<const double> x, double dt) {
  if (x.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  double first = 0.0, last = 0.0;
  size_t count = 0;
  for (size_t j = 0; j + 1 < x.size(); ++j) {
    const double a = x[j] - mean, b = x[j + 1] - mean;
    if (a < 0.0 && b >= 0.0) {
      const double t = (static_cast<double>(j) + a / (a - b)) * dt;
      if (count == 0) first = t;
      last = t;
      ++count;
    }
  }
  return count >= 2 ? (last - first) / static_cast<double>(count - 1) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace coral::post
