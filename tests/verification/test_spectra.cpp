// Verification of the JONSWAP / Pierson–Moskowitz spectra: exact normalisation m0 = Hs^2/16
// checked by independent fine quadrature, peak location, PM closed form, DNV period ratios.
#include <gtest/gtest.h>

#include <cmath>

#include "coral/core/types.hpp"
#include "coral/env/spectral_moments.hpp"
#include "coral/env/wave_spectrum.hpp"

using namespace coral;
using namespace coral::env;

namespace {
/// Independent moment: composite Simpson on [0.15 wp, 60 wp] (2e5 intervals) plus the omega^-5
/// tail beyond (int_X^inf omega^(n-5) = X^(n-4)/(4-n), scaled by S(X) X^5).
double simpson_moment(const WaveSpectrum& sp, int n) {
  const double wp = sp.omega_peak(), a = 0.15 * wp, b = 60.0 * wp;
  const int m = 200000;
  const double h = (b - a) / m;
  double s = 0.0;
  for (int i = 0; i <= m; ++i) {
    const double w = a + i * h;
    const double f = std::pow(w, n) * sp.density(w);
    s += f * ((i == 0 || i == m) ? 1.0 : (i % 2 ? 4.0 : 2.0));
  }
  return s * h / 3.0 + sp.density(b) * std::pow(b, 5) * std::pow(b, n - 4) / (4.0 - n);
}

struct Case {
  double hs, tp, gamma;
};
const Case kCases[] = {{2.0, 7.0, 1.0}, {6.0, 12.0, 2.4}, {12.19, 14.0, 2.4}, {8.0, 11.0, 3.3},
                       {4.0, 10.0, 7.0}, {14.0, 16.0, 5.0}};
}  // namespace

TEST(Jonswap, ZerothMomentIsHsSquaredOver16) {
  for (const Case& c : kCases) {
    JonswapSpectrum js(c.hs, c.tp, c.gamma);
    const double expected = c.hs * c.hs / 16.0;
    const double quad = simpson_moment(js, 0);
    EXPECT_NEAR(quad, expected, 1e-3 * expected)  // brief: 0.1 %; measured ~1e-10
        << "independent quadrature, Hs=" << c.hs << " Tp=" << c.tp << " gamma=" << c.gamma;
    EXPECT_NEAR(quad, expected, 1e-8 * expected) << "tighter: Hs=" << c.hs << " gamma=" << c.gamma;
    EXPECT_NEAR(js.moment(0), expected, 1e-13 * expected) << "analytic moment";
    EXPECT_NEAR(4.0 * std::sqrt(spectral_moments(js).m0), c.hs, 1e-13 * c.hs);
  }
}

TEST(Jonswap, HigherMomentsMatchQuadrature) {
  for (const Case& c : kCases) {
    JonswapSpectrum js(c.hs, c.tp, c.gamma);
    for (int n : {-1, 1, 2}) {
      const double quad = simpson_moment(js, n);
      EXPECT_NEAR(js.moment(n), quad, 1e-8 * quad) << "m" << n << " gamma=" << c.gamma;
    }
    EXPECT_TRUE(std::isinf(js.moment(4))) << "omega^-5 tail: m4 diverges";
  }
}

TEST(Jonswap, PeakAtTwoPiOverTp) {
  for (const Case& c : kCases) {
    JonswapSpectrum js(c.hs, c.tp, c.gamma);
    const double wp = kTwoPi / c.tp;
    double best = 0.0, w_best = 0.0;
    for (double w = 0.5 * wp; w < 2.0 * wp; w += 1e-5 * wp)
      if (js.density(w) > best) best = js.density(w), w_best = w;
    EXPECT_NEAR(w_best, wp, 1e-3 * wp) << "gamma=" << c.gamma;
    EXPECT_NEAR(w_best, wp, 2e-5 * wp) << "grid resolution, gamma=" << c.gamma;
  }
}

TEST(PiersonMoskowitz, ClosedForm) {
  // S = 5/16 Hs^2 wp^4 w^-5 exp(-5/4 (wp/w)^4); m1 = 5/16 Hs^2 wp (1/4) 1.25^-0.75 Gamma(3/4);
  // Tz / Tp = (1.25 ... ) -> 0.7104, Tm01 / Tp = 0.7718.
  const double hs = 5.0, tp = 10.0, wp = kTwoPi / tp;
  JonswapSpectrum pm(hs, tp, 1.0);
  EXPECT_EQ(pm.type(), WaveSpectrumType::pierson_moskowitz);
  EXPECT_NEAR(pm.shape_integral(), 0.2, 1e-15);
  for (double w : {0.3, 0.5, 0.628, 0.9, 1.5, 3.0}) {
    const double ref = 5.0 / 16.0 * hs * hs * std::pow(wp, 4) * std::pow(w, -5) * std::exp(-1.25 * std::pow(wp / w, 4));
    EXPECT_NEAR(pm.density(w), ref, 1e-13 * ref) << "omega = " << w;
  }
  const SpectralMoments m = spectral_moments(pm);
  EXPECT_NEAR(m.tz / tp, 0.7104, 1e-4);
  EXPECT_NEAR(m.tm01 / tp, 0.7718, 1e-4);
  EXPECT_NEAR(m.tz, kTwoPi * std::sqrt(simpson_moment(pm, 0) / simpson_moment(pm, 2)), 1e-8 * m.tz);
}

TEST(Jonswap, PeriodRatiosAgreeWithDnvFits) {
  // DNV-RP-C205 (2010) eq. 3.5.5: Tz/Tp = 0.6673 + 0.05037 g - 0.006230 g^2 + 0.0003341 g^3,
  // Tm01/Tp = 0.7303 + 0.04936 g - 0.006556 g^2 + 0.0003610 g^3 (fits, stated to ~0.2 %).
  for (double gm : {1.0, 2.4, 3.3, 5.0, 7.0}) {
    JonswapSpectrum js(6.0, 12.0, gm);
    const SpectralMoments m = spectral_moments(js);
    const double tz = 0.6673 + 0.05037 * gm - 0.006230 * gm * gm + 0.0003341 * gm * gm * gm;
    const double t1 = 0.7303 + 0.04936 * gm - 0.006556 * gm * gm + 0.0003610 * gm * gm * gm;
    EXPECT_NEAR(m.tz / 12.0, tz, 3e-3 * tz) << "gamma = " << gm;
    EXPECT_NEAR(m.tm01 / 12.0, t1, 3e-3 * t1) << "gamma = " << gm;
  }
}
