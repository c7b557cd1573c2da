#pragma once
/// Banded matrix with LU factorisation without pivoting, for the FE line tangents.
///
/// The line unknowns are numbered node by node (line_model.hpp), so element e couples the
/// contiguous block 8e .. 8e+14 and the assembled tangent has half-bandwidths kl = ku = 14.
/// Storage is row-oriented: row i keeps the columns i − kl .. i + ku contiguously, so the
/// elimination's inner loop (row_i −= l · row_k) runs over contiguous memory. Fill-in of the
/// LU factors without pivoting stays inside the band. Everything is allocated by the
/// constructor; fill, factor and solve do not allocate.
///
/// No pivoting: the dynamic line tangent K + M/(β dt²) + C γ/(β dt) is a saddle-point matrix
/// [[H, B], [Bᵀ, −G]] with H (position rows: mass, bending, geometric stiffness, drag) positive
/// definite for any usable dt and G = ∫PPᵀ/EA positive definite: a quasi-definite matrix, which
/// has an LU (LDLᵀ when symmetric) factorisation in any symmetric ordering (Vanderbei 1995).
/// The factorisation checks every pivot and reports a zero or non-finite one.
///
/// Solve speed: the substitutions are row dot products over contiguous memory; for the line
/// tangent's half-bandwidth 14 they use fixed-size (unrolled, SIMD) dot products, and the backward
/// substitution multiplies by the reciprocal pivots (kept next to the factors; recomputed from the
/// stored diagonal after any write through operator(), e.g. a checkpoint restore).
#include <vector>

#include "coral/core/types.hpp"

namespace coral::lines {

class BandMatrix {
 public:
  BandMatrix() = default;
  BandMatrix(int n, int kl, int ku);
  int size() const { return n_; }
  int lower() const { return kl_; }
  int upper() const { return ku_; }
  /// Entry (i, j), |i − j| inside the band (not checked in release builds).
  double& operator()(int i, int j) {
    inv_ok_ = false;
    return a_[static_cast<size_t>(i) * w_ + static_cast<size_t>(j - i + kl_)];
  }
  double operator()(int i, int j) const { return a_[static_cast<size_t>(i) * w_ + static_cast<size_t>(j - i + kl_)]; }
  bool in_band(int i, int j) const { return j - i <= ku_ && i - j <= kl_ && i >= 0 && j >= 0 && i < n_ && j < n_; }
  void set_zero();
  /// Copies the values of another band matrix of the same shape.
  void assign(const BandMatrix& other);
  /// Replaces row and column k by the identity row/column (a prescribed unknown).
  void make_identity(int k);
  /// In-place LU (Doolittle, unit lower triangle). Returns the index of the first zero or
  /// non-finite pivot, or −1 on success.
  int factor();
  /// Solves (LU) x = b in place (b holds x on return); b.size() == size().
  void solve(double* b) const;
  /// solve() for nrhs right-hand sides, column r at b + r·ld (column-major, ld ≥ size()): the rows
  /// are swept once for all columns (independent dependency chains run side by side), each column
  /// by exactly the operations of solve(), so the results are the same bits.
  void solve_many(double* b, int nrhs, size_t ld) const;
  /// y = A x for the unfactored matrix (tests, diagnostics).
  void multiply(const double* x, double* y) const;

 private:
  int n_ = 0, kl_ = 0, ku_ = 0;
  size_t w_ = 0;
  std::vector<double> a_;
  mutable std::vector<double> inv_;  ///< 1 / U(i, i) of the factors (valid when inv_ok_)
  mutable bool inv_ok_ = false;
  void refresh_inverse() const;
};

}  // namespace coral::lines
