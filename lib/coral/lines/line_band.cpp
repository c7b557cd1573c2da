#include "coral/lines/line_band.hpp"

#include <algorithm>
#include <cmath>

namespace coral::lines {

BandMatrix::BandMatrix(int n, int kl, int ku)
    : n_(n), kl_(kl), ku_(ku), w_(static_cast<size_t>(kl + ku + 1)), a_(static_cast<size_t>(n) * w_, 0.0) {}

void BandMatrix::set_zero() { std::fill(a_.begin(), a_.end(), 0.0); }

void BandMatrix::assign(const BandMatrix& other) { std::copy(other.a_.begin(), other.a_.end(), a_.begin()); }

void BandMatrix::make_identity(int k) {
  for (int j = std::max(0, k - kl_); j <= std::min(n_ - 1, k + ku_); ++j) (*this)(k, j) = 0.0;
  for (int i = std::max(0, k - ku_); i <= std::min(n_ - 1, k + kl_); ++i) (*this)(i, k) = 0.0;
  (*this)(k, k) = 1.0;
}

int BandMatrix::factor() {
  for (int k = 0; k < n_; ++k) {
    double* rk = a_.data() + static_cast<size_t>(k) * w_ + static_cast<size_t>(kl_);  // rk[j - k] = A(k, j)
    const double pivot = rk[0];
    if (!(std::abs(pivot) > 0.0) || !std::isfinite(pivot)) return k;
    const double inv = 1.0 / pivot;
    const int imax = std::min(n_ - 1, k + kl_), jn = std::min(n_ - 1, k + ku_) - k;
    for (int i = k + 1; i <= imax; ++i) {
      double* ri = a_.data() + static_cast<size_t>(i) * w_ + static_cast<size_t>(kl_ + k - i);  // ri[j - k] = A(i, j)
      if (ri[0] == 0.0) continue;
      const double l = ri[0] * inv;
      ri[0] = l;
      for (int j = 1; j <= jn; ++j) ri[j] -= l * rk[j];
    }
  }
  return -1;
}

void BandMatrix::solve(double* b) const {
  // Forward: L y = b (unit diagonal), L(i, j) for j in i − kl .. i − 1.
  for (int i = 0; i < n_; ++i) {
    const double* ri = a_.data() + static_cast<size_t>(i) * w_ + static_cast<size_t>(kl_ - i);  // ri[j] = A(i, j)
    double s = b[i];
    for (int j = std::max(0, i - kl_); j < i; ++j) s -= ri[j] * b[j];
    b[i] = s;
  }
  // Backward: U x = y.
  for (int i = n_ - 1; i >= 0; --i) {
    const double* ri = a_.data() + static_cast<size_t>(i) * w_ + static_cast<size_t>(kl_ - i);
    double s = b[i];
    const int jmax = std::min(n_ - 1, i + ku_);
    for (int j = i + 1; j <= jmax; ++j) s -= ri[j] * b[j];
    b[i] = s / ri[i];
  }
}

void BandMatrix::multiply(const double* x, double* y) const {
  for (int i = 0; i < n_; ++i) {
    double s = 0.0;
    for (int j = std::max(0, i - kl_); j <= std::min(n_ - 1, i + ku_); ++j) s += (*this)(i, j) * x[j];
    y[i] = s;
  }
}

}  // namespace coral::lines
