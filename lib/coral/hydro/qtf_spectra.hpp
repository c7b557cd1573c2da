#pragma once
/// Frequency-domain second-order statistics of a (directional) sea, with the convention of
/// qtf_table.hpp (DESIGN.md = WAMIT; S one-sided [m^2 s/rad], D(beta; omega) directional weights):
///   mean drift      F_mean = 2 int S(w) sum_b D_b(w) Re Q-(w, w; b) dw
///   slow drift      S_F-(mu) = 8 int S(w) S(w+mu) sum_b1 sum_b2 D_b1(w) D_b2(w+mu) |Q-(w, w+mu; b1, b2)|^2 dw
///   sum frequency   S_F+(s)  = 4 int_0^s S(w) S(s-w) sum_b1 sum_b2 D_b1 D_b2 |Q+(w, s-w; b1, b2)|^2 dw
/// (Pinkster 1980; Faltinsen 1990 ch. 5). The factors follow from the double sums over all (i, j):
/// a pair (i != j) carries 2 A_i A_j |Q_ij|, variance 2 a_i^2 a_j^2 |Q_ij|^2 = 8 S_i S_j |Q_ij|^2 dw^2.
/// Q(b1, b2) at b1 != b2 is the unidirectional QTF at the mean heading (diagonal-heading
/// approximation). Integrals: trapezoid on a uniform omega grid; mu and s on the same step.
#include <cstddef>
#include <string>
#include <vector>

#include "coral/core/types.hpp"
#include "coral/env/spreading.hpp"
#include "coral/env/wave_spectrum.hpp"
#include "coral/hydro/qtf_table.hpp"

namespace coral::hydro {

/// A sea on a uniform frequency grid with its direction bins.
struct DirectionalSea {
  std::vector<double> omega;                ///< uniform, ascending [rad/s]
  std::vector<double> density;              ///< S(omega) [m^2 s/rad]
  std::vector<double> heading_deg;          ///< direction bin centres [deg]
  std::vector<std::vector<double>> weight;  ///< [bin][omega], sums to 1 over the bins
};

/// S on n >= 2 uniform points over [omega_min, omega_max] and `directions` bins of the spreading
/// (one bin when it is none).
DirectionalSea make_directional_sea(const env::WaveSpectrum& spectrum, const env::DirectionalSpreading& spreading,
                                    size_t directions, double omega_min, double omega_max, size_t n);

struct SecondOrderSpectra {
  std::vector<size_t> dofs;
  std::vector<double> mean;                 ///< [dof] mean drift [N, N m] (0 without a difference table)
  std::vector<double> mu;                   ///< difference frequencies, 0 .. (omega_max - omega_min) [rad/s]
  std::vector<std::vector<double>> slow;    ///< [dof][mu] S_F- [N^2 s/rad, (N m)^2 s/rad]
  std::vector<double> slow_std;             ///< [dof] sqrt(int S_F- dmu) [N, N m]
  std::vector<double> sigma;                ///< sum frequencies, 2 omega_min .. 2 omega_max [rad/s]
  std::vector<std::vector<double>> sum;     ///< [dof][sigma] S_F+
  std::vector<double> sum_std;              ///< [dof]
  bool diagonal_heading = false;            ///< more than one direction bin: approximation used
};

/// Mean drift, slow-drift and sum-frequency spectra of the listed DOFs (either table may be null).
SecondOrderSpectra second_order_spectra(const DirectionalSea& sea, const QtfTable* difference, const QtfTable* sum,
                                        const std::vector<size_t>& dofs);

/// Mean drift of a regular wave of amplitude a [m] at omega, heading [deg]: a^2 Re Q-(w, w).
double regular_mean_drift(const QtfTable& difference, size_t dof, double amplitude, double omega, double heading_deg);

}  // namespace coral::hydro
