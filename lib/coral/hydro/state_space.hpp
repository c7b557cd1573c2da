#pragma once
/// State-space approximation of radiation kernels by frequency-domain identification.
///
/// Each kernel's transfer function K_ij(s) = B_ij(w) + i w (A_ij(w) - A_ij(inf)), s = i w (the
/// Fourier transform of K_ij(t), DESIGN.md radiation convention) is approximated by a strictly
/// proper rational function with a zero at s = 0 (K(i w) -> 0 as w -> 0, K(i w) ~ K(0)/(i w) as
/// w -> inf; Perez & Fossen 2009, "A Matlab toolbox for parametric identification of radiation-
/// force models of ships and offshore structures", Model. Identif. Control 30(1)):
///   K(s) ~ N(s)/D(s),  N(s) = sum_{k=1}^{n-1} n_k s^k,  D(s) = s^n + sum_{k=0}^{n-1} d_k s^k   (SK)
/// fitted by the Sanathanan-Koerner iteration (linear least squares on N - K D = K s^n weighted by
/// 1/|D_prev|, frequencies scaled by w_c = w_max/2). Poles that end in the right half plane are
/// reflected (Re p -> -|Re p|) and N is refitted with D fixed, so every model is stable.
/// Passivity (the fitted radiation damping Re K(i w) >= 0, and for the matrix model the Hermitian
/// part of K(i w) positive semidefinite) is checked on a dense logarithmic grid.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "coral/core/types.hpp"
#include "coral/io/ss_format.hpp"

namespace coral::hydro {

/// A fitted SISO kernel, coefficients ascending in powers of s (physical, unscaled s).
struct RationalFit {
  size_t order = 0;               ///< n = number of states
  std::vector<double> num;        ///< n coefficients n_0 (= 0) .. n_{n-1}
  std::vector<double> den;        ///< n + 1 coefficients d_0 .. d_n (= 1)
  std::vector<Complex> poles;     ///< roots of D [rad/s], all with Re < 0
  double error = 0.0;             ///< ||fit - K|| / ||K|| over the fitted frequencies
  int iterations = 0;             ///< SK iterations used
  int reflected_poles = 0;        ///< unstable poles reflected into the left half plane
  bool passive = true;            ///< Re fit(i w) >= -1e-9 max|K| on the check grid (diagonal terms)
  double min_real = 0.0;          ///< min Re fit(i w) on the check grid
  Complex eval(double omega) const;  ///< fit at s = i omega
};

/// Fits order n >= 2 to samples k at omega (> 0, ascending). Throws NumericalError when the
/// least-squares problem is degenerate (e.g. k all zero).
RationalFit fit_rational(std::span<const double> omega, std::span<const Complex> k, size_t order, int max_iterations = 40);

/// Lowest order in [2, max_order] whose error is <= tolerance (and, when `require_passive`, whose
/// Re fit >= 0 on the check grid [omega_min/10, 10 omega_max]); otherwise the best fit found.
RationalFit fit_rational_auto(std::span<const double> omega, std::span<const Complex> k, size_t max_order,
                              double tolerance, bool require_passive);

/// Passivity of one SISO fit on a log grid [lo, hi] with `points` points: sets passive/min_real.
void check_siso_passivity(RationalFit& fit, double lo, double hi, double scale, size_t points = 2000);

/// A linear radiation model dx/dt = A x + B v, y = C x, with y = int K(t - tau) v(tau) dtau
/// (the radiation force is -y), v the 6N velocities. States grouped by input DOF.
struct StateSpaceModel {
  MatX a, b, c;
  std::vector<int> states_per_dof;
  /// C (i w I - A)^-1 B, ndof x ndof.
  CMatX transfer(double omega) const;
  /// Largest real part of the eigenvalues of A (< 0: stable).
  double max_real_pole() const;
  size_t states() const { return static_cast<size_t>(a.rows()); }
  size_t ndof() const { return static_cast<size_t>(b.cols()); }
};

/// One fitted pair (i, j) of the matrix model.
struct PairFit {
  size_t i = 0, j = 0;
  RationalFit fit;
};
/// Block model of the pairs in controllable-canonical form, grouped by input DOF j (SS_Fitting layout).
StateSpaceModel assemble_state_space(size_t ndof, const std::vector<PairFit>& fits);

struct PassivityReport {
  bool passive = true;
  double min_eigenvalue = 0.0;      ///< min over the grid of the smallest eigenvalue of (K + K^H)/2
  double omega_min_eigenvalue = 0.0;///< [rad/s] where it occurs
  double tolerance = 0.0;           ///< violations are eigenvalues < -tolerance (1e-9 of the largest)
  std::vector<double> violations;   ///< [rad/s] grid frequencies that violate
};
/// Hermitian-part test of the matrix model on a log grid [lo, hi].
PassivityReport check_passivity(const StateSpaceModel& m, double lo, double hi, size_t points = 1000);

/// HydroDyn's .ss convention, found from shared/data/wamit/barge (doc/irf-draft.md, Validation):
/// the file's output is the radiation force itself, y_hd = -int K v dtau with K dimensional (SI,
/// N/(m/s) ...), so C_hd = -C. (barge.ss was fitted with rho = 1000 kg/m^3: least-squares scale of
/// its transfer functions against the barge.1 kernels per unit density is -995 in surge.)
io::SsFile to_hydrodyn(const StateSpaceModel& m, const std::string& header);
StateSpaceModel from_hydrodyn(const io::SsFile& f);

}  // namespace coral::hydro
