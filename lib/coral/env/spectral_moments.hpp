#pragma once
/// Spectral moments and the wave periods derived from them.
///   m_n = int_0^inf omega^n S(omega) d omega        [m^2 (rad/s)^n]
///   Hs = 4 sqrt(m0), Tz = 2 pi sqrt(m0/m2), Tm01 = 2 pi m0/m1, Tp = 2 pi / omega_peak.
/// (e.g. DNV-RP-C205 §3.5.5; Tucker & Pitt 2001, ch. 3.)
#include <span>

#include "coral/env/wave_spectrum.hpp"

namespace coral::env {

struct SpectralMoments {
  double m0 = 0.0, m1 = 0.0, m2 = 0.0, m4 = 0.0;  ///< [u^2 (rad/s)^n] (u = unit of the process)
  double hs = 0.0;    ///< 4 sqrt(m0) [u]
  double tz = 0.0;    ///< mean zero-up-crossing period 2 pi sqrt(m0/m2) [s]; NaN when m0 or m2 is 0
  double tm01 = 0.0;  ///< mean period 2 pi m0/m1 [s]; NaN when m0 or m1 is 0
  double tp = 0.0;    ///< peak period [s] (spectrum: its tp(); samples: 2 pi / omega at the largest S; NaN if all 0)
};

/// Moments of a spectrum from its own (exact or table) moment(); m4 is infinite for JONSWAP/PM.
SpectralMoments spectral_moments(const WaveSpectrum& spectrum);

/// Trapezoid moment int omega^n S d omega of samples on an ascending grid (sizes equal, >= 2).
double sampled_moment(std::span<const double> omega, std::span<const double> s, int n);

/// Moments of a sampled (e.g. response) spectrum by the trapezoid rule on its grid;
/// std::invalid_argument for size mismatch, fewer than 2 points or a descending grid.
SpectralMoments spectral_moments(std::span<const double> omega, std::span<const double> s);

}  // namespace coral::env
