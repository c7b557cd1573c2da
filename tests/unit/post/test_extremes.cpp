// Unit tests of post/extremes and post/channel_table: peaks, Weibull/Gumbel fits, MPM, statistics.csv.
#include <fftw3.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>

#include "coral/post/channel_table.hpp"
#include "coral/post/extremes.hpp"

using namespace coral::post;

namespace {
constexpr double kPi = 3.14159265358979323846;

/// Zero-mean Gaussian record of n samples at dt (one period of a record-length sea, FFTW c2r):
/// Gaussian-shaped one-sided spectrum centred at omega0 [rad/s] with standard width bw [rad/s],
/// scaled to variance sigma^2; Rayleigh amplitudes and uniform phases from seed.
std::vector<double> gaussian_record(size_t n, double dt, double omega0, double bw, double sigma, unsigned seed) {
  const double dw = 2.0 * kPi / (static_cast<double>(n) * dt);
  std::mt19937_64 e(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  fftw_complex* spec = fftw_alloc_complex(n / 2 + 1);
  double* out = fftw_alloc_real(n);
  fftw_plan plan = fftw_plan_dft_c2r_1d(static_cast<int>(n), spec, out, FFTW_ESTIMATE);
  for (size_t k = 0; k <= n / 2; ++k) {
    const double w = static_cast<double>(k) * dw;
    const double s = std::exp(-0.5 * std::pow((w - omega0) / bw, 2));
    // complex Gaussian coefficient with E|c|^2 proportional to S dw
    const double a = std::sqrt(0.5 * s * dw);
    spec[k][0] = (k == 0 || k == n / 2) ? 0.0 : a * g(e);
    spec[k][1] = (k == 0 || k == n / 2) ? 0.0 : a * g(e);
  }
  fftw_execute(plan);
  std::vector<double> x(out, out + n);
  fftw_destroy_plan(plan);
  fftw_free(spec);
  fftw_free(out);
  double var = 0.0;
  for (double v : x) var += v * v;
  const double f = sigma / std::sqrt(var / static_cast<double>(n));
  for (auto& v : x) v *= f;
  return x;
}
}  // namespace


TEST(Extremes, PeaksOfASine) {
  // x = 2 sin(2 pi t / 10) + 1, dt = 0.37 s: one crossing maximum per cycle, value 3 within the
  // parabola error (A (omega dt)^4 / 8 ~ 0.007 here... the refined value is far better than the sample).
  const double dt = 0.37, period = 10.0;
  std::vector<double> x(2000);
  for (size_t j = 0; j < x.size(); ++j) x[j] = 1.0 + 2.0 * std::sin(2.0 * kPi * j * dt / period);
  const Peaks p = extract_peaks(x, dt);
  const double cycles = x.size() * dt / period;  // 74 cycles
  EXPECT_NEAR(static_cast<double>(p.upcrossings), std::floor(cycles), 1.0);
  EXPECT_EQ(p.values.size() + 1, p.upcrossings) << "one peak between successive up-crossings";
  for (size_t i = 0; i < p.values.size(); ++i) {
    EXPECT_NEAR(p.values[i], 3.0, 2e-3) << "peak " << i;
    const double phase = std::fmod(p.times[i], period);
    EXPECT_NEAR(phase, 2.5, 0.02) << "peak time " << p.times[i];
  }
  EXPECT_NEAR(p.tz, period, 0.15);
  EXPECT_NEAR(p.mean, 1.0, 1e-2);
  // Two tones: local maxima also count the small ripples below the mean.
  std::vector<double> y(4000);
  for (size_t j = 0; j < y.size(); ++j) y[j] = std::sin(0.5 * j * 0.1) + 0.3 * std::sin(4.0 * j * 0.1);
  const Peaks c = extract_peaks(y, 0.1, PeakDefinition::CrossingMaxima);
  const Peaks l = extract_peaks(y, 0.1, PeakDefinition::LocalMaxima);
  EXPECT_GT(l.values.size(), 3 * c.values.size()) << "local " << l.values.size() << " crossing " << c.values.size();
  EXPECT_THROW(extract_peaks(y, 0.0), std::invalid_argument);
}

TEST(Extremes, NamesRoundTrip) {
  for (auto m : {ExtremeMethod::Weibull2, ExtremeMethod::Weibull3, ExtremeMethod::GumbelPeaks,
                 ExtremeMethod::GumbelBlocks, ExtremeMethod::Rayleigh})
    EXPECT_EQ(parse_extreme_method(to_string(m)), m);
  EXPECT_EQ(parse_peak_definition("local-maxima"), PeakDefinition::LocalMaxima);
  EXPECT_THROW(parse_extreme_method("weibul"), std::invalid_argument);
  EXPECT_THROW(parse_peak_definition("maxima"), std::invalid_argument);
}

TEST(Extremes, FitsRecoverKnownDistributions) {
  std::mt19937_64 e(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // Weibull k = 1.5, c = 2, x0 = 0.5 (inverse CDF sampling), n = 5000.
  std::vector<double> w(5000), g(2000);
  for (auto& v : w) v = 0.5 + 2.0 * std::pow(-std::log(1.0 - u(e)), 1.0 / 1.5);
  const auto f3 = fit_weibull(w, true);
  ASSERT_TRUE(f3.ok);
  EXPECT_NEAR(f3.shape, 1.5, 0.075) << "3-parameter Weibull shape";
  EXPECT_NEAR(f3.scale, 2.0, 0.1);
  EXPECT_NEAR(f3.location, 0.5, 0.05);
  EXPECT_GT(f3.r2, 0.99);
  EXPECT_LT(f3.ks, 0.03);
  std::vector<double> w0(w.size());
  for (size_t i = 0; i < w.size(); ++i) w0[i] = w[i] - 0.5;
  const auto f2 = fit_weibull(w0, false);
  EXPECT_NEAR(f2.shape, 1.5, 0.075) << "2-parameter Weibull shape";
  EXPECT_NEAR(f2.scale, 2.0, 0.06);
  // Gumbel mu = 3, beta = 0.4.
  for (auto& v : g) v = 3.0 - 0.4 * std::log(-std::log(u(e)));
  const auto fg = fit_gumbel(g);
  ASSERT_TRUE(fg.ok);
  EXPECT_NEAR(fg.location, 3.0, 0.03);
  EXPECT_NEAR(fg.scale, 0.4, 0.02);
  EXPECT_LT(fg.ks, 0.04);
  EXPECT_THROW(fit_weibull(w, false, 0.0, 0.0), std::invalid_argument);
}

TEST(Extremes, NarrowBandGaussianIsRayleigh) {
  // 18.2 h of a narrow-band Gaussian record (omega0 = 0.6 rad/s, width 0.03 rad/s, sigma = 1.5):
  // the peaks are Rayleigh (Weibull k = 2, c = sqrt(2) sigma) and the 3-hour MPM is
  // sigma sqrt(2 ln N), N = peak rate x 10800 s.
  const double dt = 0.5, sigma = 1.5;
  for (unsigned seed : {1u, 2u, 3u}) {
    const auto x = gaussian_record(1 << 17, dt, 0.6, 0.03, sigma, seed);
    const Peaks p = extract_peaks(x, dt);
    std::vector<double> y;
    for (double v : p.values) y.push_back(v - p.mean);
    const auto f2 = fit_weibull(y, false);
    EXPECT_NEAR(f2.shape, 2.0, 0.1) << "seed " << seed;
    EXPECT_NEAR(f2.scale, std::sqrt(2.0) * sigma, 0.05 * sigma) << "seed " << seed;
    const double expected = sigma * std::sqrt(2.0 * std::log(p.rate * 10800.0));
    const auto w3 = estimate_extreme(x, dt);
    std::printf("Gaussian seed %u: k2 %.3f c2/sigma %.3f, weibull-3 MPM %.4f vs %.4f (%+.2f %%)\n", seed, f2.shape,
                f2.scale / sigma, w3.mpm, expected, 100.0 * (w3.mpm / expected - 1.0));
    EXPECT_EQ(w3.method, "weibull-3");
    EXPECT_NEAR(w3.mpm, expected, 0.025 * expected) << "seed " << seed << " k " << w3.fit.shape;
    EXPECT_NEAR(w3.gaussian_mpm, expected, 0.005 * expected);
    EXPECT_GT(w3.fit.r2, 0.995);
    ExtremeOptions o;
    o.method = ExtremeMethod::Weibull2;
    o.tail_fraction = 0.5;
    const auto w2 = estimate_extreme(x, dt, o);
    EXPECT_NEAR(w2.mpm, expected, 0.025 * expected) << "seed " << seed;
    // Minima of a symmetric process: the same MPM for -x.
    o = {};
    o.maxima = false;
    const auto lo = estimate_extreme(x, dt, o);
    EXPECT_NEAR(lo.mpm, expected, 0.03 * expected) << "seed " << seed << " (minima)";
  }
}

TEST(Extremes, QuadraticTransformFollowsTheGaussianMpm) {
  // z = x + eps x^2 is monotone in x for x > -1/(2 eps), so its peaks are the transformed Gaussian
  // peaks and its MPM is a + eps a^2 with a = sigma sqrt(2 ln N). A Rayleigh (Gaussian) estimate
  // misses it by about 25 % here; the fitted Weibull follows it.
  const double dt = 0.5, eps = 0.1;
  for (unsigned seed : {1u, 2u, 3u}) {
    const auto x = gaussian_record(1 << 17, dt, 0.6, 0.03, 1.0, seed);
    std::vector<double> z(x.size());
    for (size_t j = 0; j < x.size(); ++j) z[j] = x[j] + eps * x[j] * x[j];
    const Peaks p = extract_peaks(x, dt);
    const double a = std::sqrt(2.0 * std::log(p.rate * 10800.0));
    const double expected = a + eps * a * a;
    const auto w3 = estimate_extreme(z, dt);
    std::printf("x + 0.1 x^2 seed %u: weibull-3 MPM %.4f vs %.4f (%+.2f %%), Rayleigh %.4f (%+.1f %%)\n", seed, w3.mpm,
                expected, 100.0 * (w3.mpm / expected - 1.0), w3.gaussian_mpm, 100.0 * (w3.gaussian_mpm / expected - 1.0));
    EXPECT_NEAR(w3.mpm, expected, 0.035 * expected) << "seed " << seed << " k " << w3.fit.shape;
    EXPECT_LT(w3.fit.shape, 1.8) << "a heavier tail than Rayleigh";
    EXPECT_LT(w3.gaussian_mpm, 0.85 * expected) << "the Gaussian assumption under-predicts";
  }
}

TEST(Extremes, GumbelOnBlockMaximaOfIndependentSamples) {
  // White Gaussian noise at dt = 1 s: 10800 independent samples in 3 h, so the MPM is close to the
  // normal quantile at 1 - 1/10800 (3.74 sigma; the mode of the maximum is within ~1 % of it).
  std::mt19937_64 e(3);
  std::normal_distribution<double> g(0.0, 2.0);
  std::vector<double> x(200000);
  for (auto& v : x) v = g(e);
  ExtremeOptions o;
  o.method = ExtremeMethod::GumbelBlocks;
  o.blocks = 40;
  const auto est = estimate_extreme(x, 1.0, o);
  std::printf("white noise, gumbel-blocks: MPM %.4f vs %.4f (%+.2f %%)\n", est.mpm, 2.0 * 3.7418,
              100.0 * (est.mpm / (2.0 * 3.7418) - 1.0));
  EXPECT_EQ(est.method, "gumbel-blocks");
  EXPECT_NEAR(est.mpm, 2.0 * 3.7418, 0.04 * 2.0 * 3.7418) << "beta " << est.fit.scale << " mu " << est.fit.location;
  EXPECT_NEAR(est.cycles, 10800.0 / 5000.0, 1e-9);
  o.blocks = 3;
  EXPECT_THROW(estimate_extreme(x, 1.0, o), std::invalid_argument);
}

TEST(Extremes, ShortAndConstantRecords) {
  std::vector<double> c(100, 4.2);
  const auto e = estimate_extreme(c, 0.1);
  EXPECT_EQ(e.method, "constant");
  EXPECT_DOUBLE_EQ(e.mpm, 4.2);
  std::vector<double> s(100);
  for (size_t j = 0; j < s.size(); ++j) s[j] = std::sin(0.3 * j);
  const auto f = estimate_extreme(s, 0.1);  // 4 cycles: too few peaks
  EXPECT_EQ(f.method, "none");
  EXPECT_TRUE(std::isnan(f.mpm));
  EXPECT_FALSE(f.note.empty());
}

TEST(ChannelTable, RampExcludedAndCsvFormat) {
  // 0.2 s steps from t0 = 0; the ramp (t < 20 s) holds a spike that must not count.
  const double dt = 0.2;
  std::vector<double> t(2000), x(2000);
  for (size_t j = 0; j < x.size(); ++j) {
    t[j] = j * dt;
    x[j] = t[j] < 20.0 ? 100.0 : 5.0 + std::cos(2.0 * kPi * t[j] / 8.0);
  }
  const auto s = channel_statistics("spar.surge", "m", t, x, 20.0);
  EXPECT_EQ(s.samples, 1900u);
  EXPECT_NEAR(s.mean, 5.0, 1e-3);
  EXPECT_NEAR(s.std, std::sqrt(0.5), 1e-3);
  EXPECT_NEAR(s.max, 6.0, 1e-12);
  EXPECT_NEAR(s.min, 4.0, 1e-3);
  EXPECT_NEAR(s.mpm_3h, 6.0, 0.01) << "a pure cosine: every peak is 6, " << s.extreme.method;
  std::vector<ChannelStatistics> rows = {s, channel_statistics("line \"a\",1", "N", x, dt, 0.0, 20.0)};
  rows[1].mpm_3h = std::nan("");
  std::ostringstream out;
  write_statistics_csv(out, rows);
  const std::string text = out.str();
  EXPECT_EQ(text.substr(0, text.find('\n')), "channel,unit,mean,std,min,max,mpm_3h");
  EXPECT_NE(text.find("\nspar.surge,m,"), std::string::npos) << text;
  EXPECT_NE(text.find("\n\"line \"\"a\"\",1\",N,"), std::string::npos) << text;
  EXPECT_NE(text.find(",nan\n"), std::string::npos) << text;
  t[7] += 0.01;
  EXPECT_THROW(channel_statistics("bad", "m", t, x, 0.0), std::invalid_argument);
  EXPECT_THROW(channel_statistics("short", "m", x, dt, 0.0, 399.5), std::invalid_argument);
}
