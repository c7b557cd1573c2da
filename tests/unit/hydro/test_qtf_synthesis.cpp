// QTF force synthesis: FFT vs the direct double sum (random case), the bichromatic factors that pin
// the convention, Newman forms, and the frequency-domain formulas on a hand-made table.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "coral/hydro/qtf_spectra.hpp"
#include "coral/hydro/qtf_synthesis.hpp"
#include "coral/hydro/qtf_table.hpp"

using namespace coral;
using namespace coral::hydro;

namespace {

/// Random QTF on a coarse grid, deliberately NOT conjugate-symmetric (both triangles "given").
QtfTable random_table(QtfKind kind, std::vector<double> heads, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  QtfTable t;
  t.kind = kind;
  t.source = "random";
  for (int i = 0; i < 12; ++i) t.omega.push_back(0.3 + 0.11 * i + 0.02 * std::sin(i));
  t.headings_deg = heads;
  t.present = io::MaskVecX::Constant(6, true);
  for (size_t h = 0; h < heads.size(); ++h) {
    std::vector<CMatX> m;
    for (int d = 0; d < 6; ++d) {
      CMatX q(12, 12);
      for (int i = 0; i < 12; ++i)
        for (int j = 0; j < 12; ++j) q(i, j) = Complex(g(rng), g(rng)) * 1e4;
      m.push_back(q);
    }
    t.q.push_back(m);
  }
  return t;
}

env::WaveComponents random_waves(double duration, long k0, long k1, std::vector<double> heads_deg, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  env::WaveComponents w;
  w.record_length = true;
  w.duration = duration;
  w.grid_step = kTwoPi / duration;
  for (long k = k0; k <= k1; ++k) {
    w.index.push_back(k);
    w.omega.push_back(static_cast<double>(k) * w.grid_step);
    w.d_omega.push_back(w.grid_step);
    w.amplitude.push_back(0.2 + u(rng));
    w.phase.push_back(kTwoPi * u(rng));
    w.heading.push_back(heads_deg[static_cast<size_t>(k) % heads_deg.size()] * kDegToRad);
    w.wave_number.push_back(w.omega.back() * w.omega.back() / 9.81);
  }
  return w;
}

double max_rel(const VecX& a, const VecX& b) { return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff(); }

}  // namespace

TEST(QtfSynthesis, FftEqualsDirectDoubleSumRandomCase) {
  const QtfTable qd = random_table(QtfKind::kDifference, {0.0}, 1), qs = random_table(QtfKind::kSum, {0.0}, 2);
  // components from 0.25 to 1.6 rad/s (partly outside the QTF grid: ends held) on T = 200 s
  const env::WaveComponents w = random_waves(200.0, 8, 51, {0.0}, 3);
  const QtfSynthesis syn(w, &qd, &qs, {0, 2, 4});
  ASSERT_TRUE(syn.fft_possible(0.5, 400));
  const SecondOrderRecord f = syn.synthesise_fft(0.5, 400), d = syn.synthesise_direct(0.5, 400);
  ASSERT_TRUE(f.fft);
  for (size_t s = 0; s < 3; ++s) {
    const double ed = max_rel(f.difference[s], d.difference[s]), es = max_rel(f.sum[s], d.sum[s]);
    EXPECT_LE(ed, 1e-9) << "difference, slot " << s;
    EXPECT_LE(es, 1e-9) << "sum, slot " << s;
    EXPECT_NEAR(f.mean[s], d.mean[s], 1e-9 * std::abs(d.mean[s])) << "mean, slot " << s;
    std::printf("slot %zu: FFT vs direct max rel diff %.2e (difference), %.2e (sum)\n", s, ed, es);
  }
  EXPECT_FALSE(syn.diagonal_heading());
}

TEST(QtfSynthesis, FftEqualsDirectWithSpreadHeadings) {
  const QtfTable qd = random_table(QtfKind::kDifference, {-30.0, 0.0, 30.0, 60.0}, 4);
  const QtfTable qs = random_table(QtfKind::kSum, {-30.0, 0.0, 30.0, 60.0}, 5);
  const env::WaveComponents w = random_waves(100.0, 5, 25, {-20.0, 0.0, 15.0, 45.0, 7.0}, 6);
  const QtfSynthesis syn(w, &qd, &qs, {0, 5});
  EXPECT_TRUE(syn.diagonal_heading());
  const SecondOrderRecord f = syn.synthesise_fft(0.25, 400), d = syn.synthesise_direct(0.25, 400);
  for (size_t s = 0; s < 2; ++s) {
    EXPECT_LE(max_rel(f.difference[s], d.difference[s]), 1e-9) << "slot " << s;
    EXPECT_LE(max_rel(f.sum[s], d.sum[s]), 1e-9) << "slot " << s;
  }
}

TEST(QtfSynthesis, PartialRecordAndFallbackChecks) {
  const QtfTable qd = random_table(QtfKind::kDifference, {0.0}, 7);
  const env::WaveComponents w = random_waves(100.0, 5, 20, {0.0}, 8);
  const QtfSynthesis syn(w, &qd, nullptr, {0});
  std::string why;
  EXPECT_FALSE(syn.fft_possible(0.3, 10, &why)) << "0.3 s does not divide 100 s";
  EXPECT_NE(why.find("does not divide"), std::string::npos) << why;
  EXPECT_FALSE(syn.fft_possible(5.0, 20, &why)) << "dt 5 s: Nyquist 0.63 rad/s below the difference band";
  const SecondOrderRecord f = syn.synthesise_fft(0.5, 50), d = syn.synthesise_direct(0.5, 50);
  EXPECT_LE(max_rel(f.difference[0], d.difference[0]), 1e-9) << "first 50 samples of a 200-sample period";
  const SecondOrderRecord g = syn.synthesise(0.3, 20);
  EXPECT_FALSE(g.fft) << "non-dividing dt falls back to the direct sum";
}

// Two components: mean a1^2 Q11 + a2^2 Q22, slow force 2 a1 a2 |Q12| cos(mu t + phase): the factor
// convention of DESIGN.md / WAMIT (no 1/2 on the off-diagonal terms).
TEST(QtfSynthesis, BichromaticPinsTheFactors) {
  const double T = 100.0, dw = kTwoPi / T;
  const double w1 = 20 * dw, w2 = 24 * dw;
  QtfTable t;
  t.kind = QtfKind::kDifference;
  t.omega = {w1, w2};
  t.headings_deg = {0.0};
  t.present = io::MaskVecX::Constant(6, true);
  const Complex q12(3.0e4, -4.0e4);
  CMatX m(2, 2);
  m << Complex(1.0e5, 0), q12, std::conj(q12), Complex(2.0e5, 0);
  t.q = {std::vector<CMatX>(6, m)};
  env::WaveComponents w;
  w.record_length = true;
  w.grid_step = dw;
  w.duration = T;
  w.index = {20, 24};
  w.omega = {w1, w2};
  w.d_omega = {dw, dw};
  w.amplitude = {1.5, 0.8};
  w.phase = {0.3, -1.1};
  w.heading = {0.0, 0.0};
  w.wave_number = {0.1, 0.1};
  const QtfSynthesis syn(w, &t, nullptr, {0});
  const SecondOrderRecord r = syn.synthesise_fft(0.5, 200);
  const double mean = 1.5 * 1.5 * 1.0e5 + 0.8 * 0.8 * 2.0e5;
  const double amp = 2 * 1.5 * 0.8 * std::abs(q12);
  EXPECT_NEAR(r.mean[0], mean, 1e-9 * mean);
  const VecX& f = r.difference[0];
  EXPECT_NEAR(f.mean(), mean, 1e-9 * mean) << "record mean over one period";
  EXPECT_NEAR(f.maxCoeff() - mean, amp, 2e-3 * amp) << "slow amplitude 2 a1 a2 |Q12| (sampled max)";
  const double var = (f.array() - mean).square().mean();
  EXPECT_NEAR(var, amp * amp / 2, 1e-9 * amp * amp) << "variance (2 a1 a2 |Q12|)^2 / 2";
}

TEST(QtfTable, NewmanForms) {
  MeanDrift d;
  d.method = DriftMethod::kPressure;
  d.omega = {0.5, 1.0, 1.5};
  d.headings_deg = {{0.0, 0.0}};
  d.present = io::MaskVecX::Constant(6, true);
  d.present_alt = io::MaskVecX::Constant(6, false);
  for (double v : {1.0e3, 4.0e3, -9.0e3}) d.force.resize(1), d.force[0].push_back(CVecX::Constant(6, Complex(v, 0)));
  const QtfTable a = newman_table(d, NewmanForm::kArithmetic), g = newman_table(d, NewmanForm::kGeometric);
  EXPECT_TRUE(a.newman);
  EXPECT_NEAR(qtf_value(a, 0, 0.5, 1.0, 0, 0).real(), 2.5e3, 1e-9);
  EXPECT_NEAR(qtf_value(g, 0, 0.5, 1.0, 0, 0).real(), 2.0e3, 1e-9);
  EXPECT_NEAR(qtf_value(a, 1, 0.75, 1.25, 0, 0).real(), 0.5 * (2.5e3 + -2.5e3), 1e-9) << "arithmetic exact under bilinear";
  EXPECT_NEAR(qtf_value(g, 0, 1.0, 1.5, 0, 0).real(), -6.0e3, 1e-9) << "sign of Qii + Qjj";
  EXPECT_NEAR(qtf_value(a, 0, 1.0, 1.0, 0, 0).imag(), 0.0, 0.0);
  EXPECT_NEAR(mean_heading_deg(350.0, 10.0), 360.0, 1e-12);
  EXPECT_NEAR(mean_heading_deg(-30.0, 30.0), 0.0, 1e-12);
}

// Frequency-domain formulas on a constant real QTF (Q = q everywhere): mean 2 q m0, slow-drift
// variance 8 q^2 int int_{w2>w1} S S = 4 q^2 m0^2 (half of the pairs), sum-frequency variance 4 q^2 m0^2.
TEST(QtfSpectra, ConstantQtfClosedForms) {
  const double q = 2.0e4;
  QtfTable t;
  t.kind = QtfKind::kDifference;
  t.omega = {0.1, 3.0};
  t.headings_deg = {0.0};
  t.present = io::MaskVecX::Constant(6, true);
  t.q = {std::vector<CMatX>(6, CMatX::Constant(2, 2, Complex(q, 0)))};
  QtfTable ts = t;
  ts.kind = QtfKind::kSum;
  const env::JonswapSpectrum s(4.0, 10.0, 3.3);
  const DirectionalSea sea = make_directional_sea(s, env::DirectionalSpreading::none(0.0), 1, 0.2, 2.5, 800);
  double m0 = 0;
  for (size_t k = 0; k + 1 < sea.omega.size(); ++k)
    m0 += 0.5 * (sea.density[k] + sea.density[k + 1]) * (sea.omega[k + 1] - sea.omega[k]);
  const SecondOrderSpectra r = second_order_spectra(sea, &t, &ts, {0});
  EXPECT_NEAR(r.mean[0], 2 * q * m0, 1e-9 * 2 * q * m0);
  const double sd = 2 * q * m0;
  EXPECT_NEAR(r.slow_std[0], sd, 0.01 * sd) << "sqrt(4 q^2 m0^2)";
  EXPECT_NEAR(r.sum_std[0], sd, 0.01 * sd);
  EXPECT_FALSE(r.diagonal_heading);
}
