#include "coral/lines/line_band.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

namespace coral::lines {

namespace {

/// Substitutions for kl = ku = K with fixed-size dot products on the full-width rows; the first
/// and last K rows take the general loops. a: row storage (width w), inv: reciprocal pivots.
/// The neighbour term (j = i ∓ 1) is kept out of the dot product: the dot product of row i then
/// does not wait for the previous row's result, and the dependency chain from row to row is a single
/// multiply-subtract (the substitutions are latency-bound otherwise).
///
/// Forward substitution of row i (unit lower factor) on the column x.
template <int K>
inline void forward_row(const double* row, int i, double* x) {
  using Seg = Eigen::Map<const Eigen::Matrix<double, K - 1, 1>>;
  double s = x[i];
  if (i >= K) {
    s -= Seg(row).dot(Seg(x + i - K));
    s -= row[K - 1] * x[i - 1];
  } else {
    for (int j = 0; j < i; ++j) s -= row[j - i + K] * x[j];
  }
  x[i] = s;
}

/// Back substitution of row i (upper factor, reciprocal pivot inv_i) on the column x.
template <int K>
inline void backward_row(const double* row, int i, int n, double inv_i, double* x) {
  using Seg = Eigen::Map<const Eigen::Matrix<double, K - 1, 1>>;
  double s = x[i];
  if (i + K < n) {
    s -= Seg(row + K + 2).dot(Seg(x + i + 2));
    s -= row[K + 1] * x[i + 1];
  } else {
    for (int j = i + 1; j < n; ++j) s -= row[j - i + K] * x[j];
  }
  x[i] = s * inv_i;
}

template <int K>
void solve_fixed(const double* a, size_t w, int n, const double* inv, double* b) {
  for (int i = 0; i < n; ++i) forward_row<K>(a + static_cast<size_t>(i) * w, i, b);  // row[j − i + K] = A(i, j)
  for (int i = n - 1; i >= 0; --i) backward_row<K>(a + static_cast<size_t>(i) * w, i, n, inv[i], b);
}

/// solve_fixed for nrhs columns b + r ld, row by row (the same operations per column).
template <int K>
void solve_fixed_many(const double* a, size_t w, int n, const double* inv, double* b, int nrhs, size_t ld) {
  for (int i = 0; i < n; ++i)
    for (int r = 0; r < nrhs; ++r) forward_row<K>(a + static_cast<size_t>(i) * w, i, b + static_cast<size_t>(r) * ld);
  for (int i = n - 1; i >= 0; --i)
    for (int r = 0; r < nrhs; ++r)
      backward_row<K>(a + static_cast<size_t>(i) * w, i, n, inv[i], b + static_cast<size_t>(r) * ld);
}

}  // namespace

BandMatrix::BandMatrix(int n, int kl, int ku)
    : n_(n), kl_(kl), ku_(ku), w_(static_cast<size_t>(kl + ku + 1)), a_(static_cast<size_t>(n) * w_, 0.0),
      inv_(static_cast<size_t>(n), 0.0) {}

void BandMatrix::set_zero() {
  std::fill(a_.begin(), a_.end(), 0.0);
  inv_ok_ = false;
}

void BandMatrix::assign(const BandMatrix& other) {
  std::copy(other.a_.begin(), other.a_.end(), a_.begin());
  inv_ok_ = false;
}

void BandMatrix::refresh_inverse() const {
  for (int i = 0; i < n_; ++i) inv_[static_cast<size_t>(i)] = 1.0 / a_[static_cast<size_t>(i) * w_ + static_cast<size_t>(kl_)];
  inv_ok_ = true;
}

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
  refresh_inverse();
  return -1;
}

void BandMatrix::solve(double* b) const {
  if (!inv_ok_) refresh_inverse();
  if (kl_ == 14 && ku_ == 14) {  // the FE line tangent (line_dynamics.cpp)
    solve_fixed<14>(a_.data(), w_, n_, inv_.data(), b);
    return;
  }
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

void BandMatrix::solve_many(double* b, int nrhs, size_t ld) const {
  if (!inv_ok_) refresh_inverse();
  if (kl_ == 14 && ku_ == 14) {
    solve_fixed_many<14>(a_.data(), w_, n_, inv_.data(), b, nrhs, ld);
    return;
  }
  for (int r = 0; r < nrhs; ++r) solve(b + static_cast<size_t>(r) * ld);
}

void BandMatrix::multiply(const double* x, double* y) const {
  for (int i = 0; i < n_; ++i) {
    double s = 0.0;
    for (int j = std::max(0, i - kl_); j <= std::min(n_ - 1, i + ku_); ++j) s += (*this)(i, j) * x[j];
    y[i] = s;
  }
}

}  // namespace coral::lines
