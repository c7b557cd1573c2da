// Unit tests of env/wave_synthesis: FFT records against a plain cosine sum (oracle), kinematics
// against Airy transfer functions, Wheeler stretching against a per-sample direct sum.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "coral/env/airy.hpp"
#include "coral/env/wave_synthesis.hpp"

using namespace coral;
using namespace coral::env;

namespace {
const JonswapSpectrum kSea(12.19, 14.0, 2.4);
constexpr double kDepth = 914.4;

WaveComponents sea(WaveGridMethod m, double duration, size_t n = 0, double spread_s = -1.0) {
  WaveGridOptions o;
  o.method = m;
  o.duration = duration;
  o.n = n;
  o.seed = 3;
  const auto sp = spread_s < 0 ? DirectionalSpreading::none(0.4) : DirectionalSpreading::cos2s(0.4, spread_s);
  return make_wave_components(kSea, sp, o, kDepth);
}

/// Oracle: eta(t) = sum a cos(omega t - k (x cos b + y sin b) + phi), one std::cos per term.
double eta_direct(const WaveComponents& c, double t, double x, double y) {
  double s = 0.0;
  for (size_t k = 0; k < c.size(); ++k)
    s += c.amplitude[k] *
         std::cos(c.omega[k] * t - c.wave_number[k] * (x * std::cos(c.heading[k]) + y * std::sin(c.heading[k])) + c.phase[k]);
  return s;
}
}  // namespace

TEST(WaveSynthesis, FftElevationMatchesTheCosineSum) {
  const auto c = sea(WaveGridMethod::record_length, 1200.0, 0, 10.0);
  WaveSynthesis syn(c, 0.5);
  ASSERT_TRUE(syn.uses_fft());
  ASSERT_EQ(syn.samples(), 2400u);
  const double x = 35.0, y = -12.0;
  const auto eta = syn.elevation(x, y);
  double worst = 0.0;
  for (size_t j = 0; j < eta.size(); ++j) worst = std::max(worst, std::abs(eta[j] - eta_direct(c, 0.5 * j, x, y)));
  EXPECT_LT(worst, 1e-9) << "max |FFT - direct| [m] over " << eta.size() << " samples";
  // periodic: the sample after the last equals the first (record does not repeat inside T)
  EXPECT_NEAR(eta_direct(c, 1200.0, x, y), eta[0], 1e-9);
}

TEST(WaveSynthesis, StartTimeShiftsTheRecord) {
  const auto c = sea(WaveGridMethod::record_length, 600.0);
  WaveSynthesis a(c, 0.25, 0, 0.0), b(c, 0.25, 0, 100.0);
  const auto ea = a.elevation(), eb = b.elevation();
  for (size_t j = 0; j + 400 < ea.size(); j += 37) EXPECT_NEAR(eb[j], ea[j + 400], 1e-9) << "t0 = 100 s is 400 samples";
}

TEST(WaveSynthesis, RecordVarianceEqualsComponentVariance) {
  // on the record-length grid the components are orthogonal over T: mean square = sum a^2/2 exactly
  const auto c = sea(WaveGridMethod::record_length, 1800.0);
  WaveSynthesis syn(c, 0.2);
  const auto eta = syn.elevation();
  double ms = 0.0, mean = 0.0;
  for (double v : eta) {
    ms += v * v;
    mean += v;
  }
  ms /= eta.size();
  EXPECT_NEAR(ms, c.variance(), 1e-12 * c.variance());
  EXPECT_NEAR(mean / eta.size(), 0.0, 1e-12);
}

TEST(WaveSynthesis, DirectSumForOtherGridsMatchesTheOracle) {
  const auto c = sea(WaveGridMethod::equal_energy, 1000.0, 120, 10.0);
  WaveSynthesis syn(c, 0.3, 3000);
  EXPECT_FALSE(syn.uses_fft());
  const auto eta = syn.elevation(5.0, 7.0);
  double worst = 0.0;
  for (size_t j = 0; j < eta.size(); ++j) worst = std::max(worst, std::abs(eta[j] - eta_direct(c, 0.3 * j, 5.0, 7.0)));
  EXPECT_LT(worst, 1e-9) << "rotation recurrence vs cosines [m]";
}

TEST(WaveSynthesis, KinematicsMatchAiryTransferFunctions) {
  const auto c = sea(WaveGridMethod::record_length, 600.0, 0, 10.0);
  WaveSynthesis syn(c, 0.5);
  const Vec3 p(10.0, 5.0, -20.0);
  KinematicsOptions o;
  o.depth = kDepth;
  const auto r = syn.kinematics(p, o);
  for (size_t j : {0u, 17u, 400u, 1199u}) {
    const double t = 0.5 * j;
    Complex u{0.0}, w{0.0}, az{0.0}, pr{0.0};
    for (size_t k = 0; k < c.size(); ++k) {
      const auto q = AiryWave(c.omega[k], c.heading[k], kDepth).at(p);
      const Complex a = c.complex_amplitude(k) * std::polar(1.0, c.omega[k] * t);
      u += a * q.velocity(0);
      w += a * q.velocity(2);
      az += a * q.acceleration(2);
      pr += a * q.pressure;
    }
    EXPECT_NEAR(r.velocity[0][j], u.real(), 1e-9) << "t = " << t;
    EXPECT_NEAR(r.velocity[2][j], w.real(), 1e-9);
    EXPECT_NEAR(r.acceleration[2][j], az.real(), 1e-9);
    EXPECT_NEAR(r.pressure[j], pr.real(), 1e-5) << "[Pa]";
    EXPECT_EQ(r.wet[j], 1);
  }
  // above the mean level linear theory gives nothing without stretching
  const auto dry = syn.kinematics({0, 0, 1.0}, o);
  EXPECT_EQ(*std::max_element(dry.velocity[0].begin(), dry.velocity[0].end()), 0.0);
}

TEST(WaveSynthesis, WheelerStretchingFftMatchesDirectEvaluation) {
  auto c = sea(WaveGridMethod::record_length, 400.0, 0, 10.0);
  KinematicsOptions o;
  o.depth = kDepth;
  o.stretching = Stretching::wheeler;
  const Vec3 p(0.0, 0.0, -3.0);  // inside the wave zone: dry under deep troughs
  WaveSynthesis fft(c, 0.5);
  ASSERT_TRUE(fft.uses_fft());
  const auto r = fft.kinematics(p, o);
  // the same components marked off-grid force the per-sample direct sum at z_s(t)
  WaveComponents off = c;
  off.record_length = false;
  WaveSynthesis direct(off, 0.5, fft.samples());
  ASSERT_FALSE(direct.uses_fft());
  const auto d = direct.kinematics(p, o);
  size_t dry = 0;
  double worst = 0.0, scale = 0.0;
  for (size_t j = 0; j < r.eta.size(); ++j) {
    ASSERT_EQ(r.wet[j], d.wet[j]) << j;
    dry += r.wet[j] == 0;
    for (int i = 0; i < 3; ++i) {
      worst = std::max(worst, std::abs(r.velocity[i][j] - d.velocity[i][j]));
      scale = std::max(scale, std::abs(d.velocity[i][j]));
    }
    // wet exactly where the point is below the surface
    EXPECT_EQ(r.wet[j], p.z() <= r.eta[j] ? 1 : 0);
  }
  EXPECT_GT(dry, 0u) << "the test point should fall dry in some troughs";
  EXPECT_LT(worst, 1e-8 * scale) << "Chebyshev-level interpolation vs direct, max |u| " << scale << " m/s";
  // at the mean level with a flat-ish surface Wheeler reduces crest kinematics vs linear extrapolation
  WaveSynthesis lin(c, 0.5);
  KinematicsOptions ol = o;
  ol.stretching = Stretching::none;
  const auto l = lin.kinematics({0, 0, -3.0}, ol);
  double max_w = 0.0, max_l = 0.0;
  for (size_t j = 0; j < r.eta.size(); ++j) {
    max_w = std::max(max_w, std::abs(r.velocity[0][j]));
    max_l = std::max(max_l, std::abs(l.velocity[0][j]));
  }
  EXPECT_LT(max_w, max_l) << "stretched crest velocity below the unstretched one at z = -3 m";
}

TEST(WaveSynthesis, TimeStepMustDivideTheRecord) {
  const auto c = sea(WaveGridMethod::record_length, 600.0);
  EXPECT_THROW(WaveSynthesis(c, 0.7), std::invalid_argument);
  EXPECT_THROW(WaveSynthesis(c, 0.0), std::invalid_argument);
  EXPECT_THROW(WaveSynthesis(c, 2.0), std::invalid_argument) << "omega_max 2.5 rad/s above Nyquist pi/2";
  EXPECT_EQ(parse_stretching(to_string(Stretching::wheeler)), Stretching::wheeler);
  EXPECT_THROW(parse_stretching("delta"), std::invalid_argument);
}
