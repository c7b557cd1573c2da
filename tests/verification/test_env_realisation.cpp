// Verification of the wave and wind realisations (issue 3, "spectral checks"): Welch spectra of
// realised records inside their 90 % chi-square band, Gaussian skewness/kurtosis, Tz and Tp,
// Rayleigh-amplitude Hs scatter over 20 seeds, API/NPD wind spectra up to the cut-off, and the
// equal-area vs uniform-period comparison at high frequency.
#include <gtest/gtest.h>

#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>
#include <numeric>

#include "coral/env/wave_realisation.hpp"
#include "coral/env/wave_synthesis.hpp"
#include "coral/env/wind_realisation.hpp"
#include "coral/env/wind_spectrum.hpp"
#include "coral/post/time_statistics.hpp"
#include "coral/post/welch.hpp"

using namespace coral;
using namespace coral::env;

namespace {
const JonswapSpectrum kSea(12.19, 14.0, 2.4);  // seed spar 100-year sea state

WaveComponents sea(double duration, std::uint64_t seed, bool rayleigh = false) {
  WaveGridOptions o;
  o.duration = duration;
  o.seed = seed;
  o.rayleigh_amplitudes = rayleigh;
  return make_wave_components(kSea, DirectionalSpreading::none(0.0), o, 914.4);
}
}  // namespace

TEST(EnvRealisation, WelchSpectrumInsideTheNinetyPercentBand) {
  const double duration = 10800.0, dt = 0.5;
  WaveSynthesis syn(sea(duration, 11), dt);
  const auto eta = syn.elevation();
  post::WelchOptions wo;
  wo.segment_length = 1024;  // 512 s, d omega = 0.0123 rad/s, K = 41 segments
  const auto w = post::welch(eta, dt, wo);
  const auto [lo, hi] = post::chi_square_band(w.dof, 0.9);
  double peak = 0.0;
  for (double om : w.omega) peak = std::max(peak, kSea.density(om));
  size_t inside = 0, bins = 0;
  for (size_t k = 1; k + 1 < w.omega.size(); ++k) {
    const double s = (w.omega[k] >= 0.2 && w.omega[k] <= 2.5) ? kSea.density(w.omega[k]) : 0.0;
    if (s < 0.01 * peak) continue;  // bins where the target holds >= 1 % of its peak
    ++bins;
    inside += w.density[k] >= lo * s && w.density[k] <= hi * s;
  }
  const double frac = static_cast<double>(inside) / bins;
  std::printf("Welch: K = %zu, nu = %.1f, band [%.3f, %.3f] x S, %zu of %zu bins inside (%.1f %%)\n", w.segments, w.dof,
              lo, hi, inside, bins, 100 * frac);
  EXPECT_GE(frac, 0.9) << inside << " of " << bins << " bins inside the 90 % band";
  EXPECT_GT(bins, 50u);
}

TEST(EnvRealisation, GaussianMomentsTzAndTp) {
  // skewness and kurtosis of 10 one-hour records (seeds 1..10): their means within 3 standard
  // errors / sqrt(10) of 0 and 3, and their scatter over the seeds consistent with the standard
  // error of one record (ratio inside the 99 % chi-square interval of a 10-sample SD: [0.43, 1.53])
  std::vector<double> g1, g2;
  double se1 = 0, se2 = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    WaveSynthesis s(sea(3600.0, seed), 0.5);
    const auto st = post::time_statistics(s.elevation());
    g1.push_back(st.skewness);
    g2.push_back(st.kurtosis);
    se1 += st.se_skewness / 10;
    se2 += st.se_kurtosis / 10;
  }
  auto mean_sd = [](const std::vector<double>& v) {
    const double m = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
    double q = 0;
    for (double x : v) q += (x - m) * (x - m);
    return std::pair{m, std::sqrt(q / (v.size() - 1))};
  };
  const auto [g1_mean, sd1] = mean_sd(g1);
  const auto [g2_mean, sd2] = mean_sd(g2);
  std::printf("10 x 1 h: skewness mean %.4f, SD over seeds %.4f vs se %.4f; kurtosis mean %.4f, SD %.4f vs se %.4f\n", g1_mean,
              sd1, se1, g2_mean, sd2, se2);
  EXPECT_NEAR(g1_mean, 0.0, 3.0 * se1 / std::sqrt(10.0));
  EXPECT_NEAR(g2_mean, 3.0, 3.0 * se2 / std::sqrt(10.0));
  EXPECT_GT(sd1 / se1, 0.43);
  EXPECT_LT(sd1 / se1, 1.53);
  EXPECT_GT(sd2 / se2, 0.43);
  EXPECT_LT(sd2 / se2, 1.53);

  const double duration = 10800.0, dt = 0.5;
  const auto c = sea(duration, 12);
  WaveSynthesis syn(c, dt);
  const auto eta = syn.elevation();
  const auto st = post::time_statistics(eta);
  EXPECT_NEAR(4.0 * st.std, 4.0 * std::sqrt(c.variance()), 1e-9) << "record-length grid: Hs(4 std) = Hs(4 sqrt m0) exactly";
  EXPECT_NEAR(4.0 * st.std, 12.19, 0.01 * 12.19) << "Hs realised vs target (energy outside [0.2, 2.5] rad/s is lost)";
  // Tz: zero up-crossings vs Rice 2 pi sqrt(m0/m2) of the realised band (moments of the components)
  double m0 = 0, m2 = 0;
  for (size_t k = 0; k < c.size(); ++k) {
    m0 += 0.5 * c.amplitude[k] * c.amplitude[k];
    m2 += 0.5 * c.amplitude[k] * c.amplitude[k] * c.omega[k] * c.omega[k];
  }
  const double tz_target = kTwoPi * std::sqrt(m0 / m2), tz = post::zero_upcrossing_period(eta, dt);
  std::printf("Tz up-crossing %.3f s vs Rice %.3f s; ", tz, tz_target);
  EXPECT_NEAR(tz, tz_target, 0.03 * tz_target);
  // Tp from the Welch peak (d omega = 0.0123 rad/s: 14 s is resolved to ~ 0.4 s)
  post::WelchOptions wo;
  wo.segment_length = 1024;
  const auto w = post::welch(eta, dt, wo);
  size_t kp = 1;
  for (size_t k = 1; k < w.density.size(); ++k)
    if (w.density[k] > w.density[kp]) kp = k;
  const double tp = kTwoPi / w.omega[kp];
  std::printf("Tp Welch %.3f s vs 14 s\n", tp);
  EXPECT_NEAR(tp, 14.0, 0.08 * 14.0);
}

TEST(EnvRealisation, RayleighAmplitudeHsScatterMatchesTheory) {
  // a_n^2 = 2 S_n d omega E_n with E_n ~ Exp(1): m0 = sum S_n d omega E_n, so
  // Var(m0)/m0^2 = sum S_n^2 / (sum S_n)^2 = 1 / N_eff and, to first order, CV(Hs) = 1 / (2 sqrt(N_eff)).
  const double duration = 1800.0;
  const auto ref = sea(duration, 1);
  double s1 = 0, s2 = 0;
  for (size_t k = 0; k < ref.size(); ++k) {
    const double s = kSea.density(ref.omega[k]);
    s1 += s;
    s2 += s * s;
  }
  const double n_eff = s1 * s1 / s2, cv_theory = 1.0 / (2.0 * std::sqrt(n_eff));
  std::vector<double> hs_ray, hs_det;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    WaveSynthesis syn(sea(duration, seed, true), 0.5);
    const auto st = post::time_statistics(syn.elevation());
    hs_ray.push_back(4.0 * st.std);
    WaveSynthesis det(sea(duration, seed, false), 0.5);
    hs_det.push_back(4.0 * post::time_statistics(det.elevation()).std);
  }
  auto mean_cv = [](const std::vector<double>& v) {
    const double m = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
    double q = 0;
    for (double x : v) q += (x - m) * (x - m);
    return std::pair{m, std::sqrt(q / (v.size() - 1)) / m};
  };
  const auto [m_ray, cv_ray] = mean_cv(hs_ray);
  const auto [m_det, cv_det] = mean_cv(hs_det);
  // 99 % chi-square interval of a sample CV from 20 values: (CV/CV_th)^2 19 ~ chi^2_19
  boost::math::chi_squared chi(19.0);
  const double r_lo = std::sqrt(boost::math::quantile(chi, 0.005) / 19.0), r_hi = std::sqrt(boost::math::quantile(chi, 0.995) / 19.0);
  std::printf("N_eff = %.1f, CV(Hs) theory %.4f, Rayleigh sample %.4f (ratio %.3f, 99 %% interval [%.3f, %.3f]); "
              "deterministic CV %.2e; mean Hs %.4f m (Rayleigh) %.4f m (deterministic)\n",
              n_eff, cv_theory, cv_ray, cv_ray / cv_theory, r_lo, r_hi, cv_det, m_ray, m_det);
  EXPECT_GT(cv_ray / cv_theory, r_lo);
  EXPECT_LT(cv_ray / cv_theory, r_hi);
  EXPECT_LT(cv_det, 1e-12) << "deterministic amplitudes: Hs is the same for every seed";
  // mean of Hs: E[sqrt(m0)] = sqrt(E m0)(1 - 1/(8 N_eff)); within 3 standard errors of the mean
  EXPECT_NEAR(m_ray, m_det * (1.0 - 1.0 / (8.0 * n_eff)), 3.0 * cv_theory * m_det / std::sqrt(20.0));
}

namespace {
/// Welch estimate of a wind record with the target; returns (omega, realised, target) in rad/s units.
struct WindCheck {
  std::vector<double> omega, realised, target;
};
WindCheck wind_check(const WindSpectrum& sp, WindDiscretisation m, size_t n, double duration, double dt, double f_min,
                     double f_max, size_t segment) {
  WindGridOptions o;
  o.method = m;
  o.n = n;
  o.f_min = f_min;
  o.f_max = f_max;
  o.seed = 9;
  const auto c = make_wind_components(sp, sp.mean_speed(), o);
  const auto v = wind_speed_record(c, dt, static_cast<size_t>(duration / dt));
  post::WelchOptions wo;
  wo.segment_length = segment;
  const auto w = post::welch(v, dt, wo);
  WindCheck r;
  for (size_t k = 1; k + 1 < w.omega.size(); ++k) {
    r.omega.push_back(w.omega[k]);
    r.realised.push_back(w.density[k]);
    r.target.push_back(sp.density(w.omega[k]));
  }
  return r;
}
/// Octave-band averages of realised / target over [f_lo, f_hi] Hz, worst |ratio - 1|.
double worst_octave_error(const WindCheck& c, double f_lo, double f_hi) {
  double worst = 0.0;
  for (double f = f_lo; f * 2 <= f_hi * 1.0001; f *= 2) {
    double a = 0, b = 0;
    for (size_t k = 0; k < c.omega.size(); ++k) {
      const double fk = c.omega[k] / kTwoPi;
      if (fk >= f && fk < 2 * f) {
        a += c.realised[k];
        b += c.target[k];
      }
    }
    if (b > 0) worst = std::max(worst, std::abs(a / b - 1.0));
  }
  return worst;
}
}  // namespace

TEST(EnvRealisation, ApiAndNpdWindSpectraFollowTheTargetToTheCutOff) {
  const double duration = 3600.0, dt = 0.25, f_max = 1.0;
  const ApiWindSpectrum api(41.82, 10.0, api_turbulence_intensity(10.0) * 41.82, 0.025);
  const NpdWindSpectrum npd(41.82, 10.0);
  for (const WindSpectrum* sp : {static_cast<const WindSpectrum*>(&api), static_cast<const WindSpectrum*>(&npd)}) {
    const auto c = wind_check(*sp, WindDiscretisation::equal_area, 1000, duration, dt, 1.0 / duration, f_max, 1024);
    const double err = worst_octave_error(c, 1.0 / 64.0, f_max);  // octaves from 0.0156 Hz to the cut-off
    std::printf("%s: worst octave-band |realised/target - 1| = %.3f over [1/64, 1] Hz\n", sp->describe().c_str(), err);
    EXPECT_LT(err, 0.2) << sp->describe();
  }
}

TEST(EnvRealisation, EqualAreaBeatsUniformPeriodAtHighFrequency) {
  // Same number of components (200), spectrum, band [1/3600, 1] Hz and seed; the error measure is
  // the worst relative error of the realised (Welch) energy in the octaves [1/8, 1/4], [1/4, 1/2],
  // [1/2, 1] Hz. Uniform periods (dT = 18 s) leave one component for all of [0.053, 1] Hz.
  const double duration = 3600.0, dt = 0.25, f_max = 1.0;
  const ApiWindSpectrum api(41.82, 10.0, api_turbulence_intensity(10.0) * 41.82, 0.025);
  auto high_error = [&](WindDiscretisation m) {
    return worst_octave_error(wind_check(api, m, 200, duration, dt, 1.0 / duration, f_max, 1024), 0.125, f_max);
  };
  const double ea = high_error(WindDiscretisation::equal_area), up = high_error(WindDiscretisation::uniform_period);
  std::printf("worst octave-band |E_real/E_target - 1| in [0.125, 1] Hz, N = 200: equal-area %.3f, uniform-period %.3f\n",
              ea, up);
  EXPECT_LT(ea, 0.5 * up);
  EXPECT_LT(ea, 0.15);
}
