#pragma once
/// Second-order wave force records for one seeded realisation of a sea (env::WaveComponents),
/// with the convention of qtf_table.hpp (DESIGN.md = WAMIT):
///   F-(t) = Re sum_i sum_j A_i A_j^* Q-_ij e^{i(w_i - w_j)t}   (mean + slow drift)
///   F+(t) = Re sum_i sum_j A_i A_j   Q+_ij e^{i(w_i + w_j)t}   (sum frequency).
///
/// Record-length grid (w_n = k_n dw, dw = 2 pi / T): both double sums collapse onto harmonics
/// of dw, F(t) = Re sum_m Y_m e^{i m dw t}, with
///   Y_m = sum_{i>j, k_i-k_j=m} A_i A_j^* (Q-_ij + conj Q-_ji)  (+ sum_i |A_i|^2 Q-_ii at m = 0)
///   Z_m = sum_{i>j, k_i+k_j=m} A_i A_j (Q+_ij + Q+_ji) + sum_{2k_i=m} A_i^2 Q+_ii,
/// formed in O(N^2) and turned into the record by one complex-to-real inverse FFT of length
/// Nt = T/dt per DOF and kind (FFTW, one plan per call reused for all DOFs): O(N^2 + Nt log Nt).
/// Both triangles of the QTF enter as given, so the result equals the double sum even for data
/// that are not exactly conjugate-symmetric. The direct double sum (O(N^2 Nt)) is kept as the
/// test oracle and as the fallback for components off a record-length grid.
///
/// Headings: components along one direction use the QTF at that heading; components with
/// different headings (spread sea, single summation) use the QTF at their mean heading
/// (diagonal-heading approximation, flagged in the result).
#include <cstddef>
#include <string>
#include <vector>

#include "coral/core/types.hpp"
#include "coral/env/wave_realisation.hpp"
#include "coral/hydro/qtf_table.hpp"

namespace coral::hydro {

/// Force records of the listed DOFs, t_k = k dt, k = 0 .. nt-1 [s].
struct SecondOrderRecord {
  std::vector<double> time;      ///< [s]
  std::vector<size_t> dofs;      ///< DOF indices of the tables (0-based, 6 per body)
  std::vector<VecX> difference;  ///< [dof] mean + slow drift [N, N m] (empty when no difference table)
  std::vector<VecX> sum;         ///< [dof] sum-frequency force [N, N m] (empty when no sum table)
  std::vector<double> mean;      ///< [dof] mean of the difference part over the record [N, N m]
  bool fft = false;              ///< built by inverse FFT (false: direct double sum)
};

class QtfSynthesis {
 public:
  /// `dofs`: DOF indices into the tables; the tables must outlive this object. Either table may be
  /// null. Throws ConfigError when a component heading is outside the QTF heading grid.
  QtfSynthesis(const env::WaveComponents& waves, const QtfTable* difference, const QtfTable* sum,
               std::vector<size_t> dofs);

  /// FFT when the components lie on a record-length grid and dt divides its duration (fft_possible),
  /// otherwise the direct double sum (logged as a warning when N^2 nt > 1e9).
  SecondOrderRecord synthesise(double dt, size_t nt) const;
  /// Inverse-FFT synthesis; throws ConfigError when fft_possible() is false. nt <= duration / dt.
  SecondOrderRecord synthesise_fft(double dt, size_t nt) const;
  /// The O(N^2 nt) double sum over all (i, j), with the QTF evaluated pair by pair (qtf_value).
  SecondOrderRecord synthesise_direct(double dt, size_t nt) const;

  /// True when the FFT path applies; otherwise `why` says why not.
  bool fft_possible(double dt, size_t nt, std::string* why = nullptr) const;
  /// Some pair of components with different headings used the diagonal-heading approximation.
  bool diagonal_heading() const { return diagonal_heading_; }
  /// Fraction of the component variance sum a_n^2 / 2 at frequencies outside the QTF grids.
  double out_of_range_fraction() const { return out_of_range_; }
  /// Harmonic coefficients Y_m, m = 0 .. kmax - kmin (difference) and Z_m, m = 2 kmin .. 2 kmax
  /// (sum, stored from index 0) of DOF slot `slot` (record-length grid only; empty otherwise).
  const CVecX& difference_coefficients(size_t slot) const { return y_[slot]; }
  const CVecX& sum_coefficients(size_t slot) const { return z_[slot]; }

 private:
  void build_coefficients();
  env::WaveComponents waves_;
  const QtfTable* diff_;
  const QtfTable* sum_;
  std::vector<size_t> dofs_;
  std::vector<double> heading_deg_;
  bool diagonal_heading_ = false;
  double out_of_range_ = 0.0;
  long kmin_ = 0, kmax_ = 0;
  std::vector<CVecX> y_, z_;
};

}  // namespace coral::hydro
