// Second-order force verification on real WAMIT data (../shared/data/wamit):
//  - realised slow-drift spectrum (16 seeds, UMaine .12d) vs S_F(mu) = 8 int S S |Q-|^2 (pins the
//    off-diagonal factor), realised mean vs 2 int S Q(w,w);
//  - Newman approximation from the diagonal of the UMaine .12d vs the full QTF (reported);
//  - the three hemisphere drift methods (.7/.8/.9) in an irregular sea agree within their spread.
#include <gtest/gtest.h>
#include <fftw3.h>

#include <cmath>

#include "coral/core/interpolation.hpp"
#include "coral/env/wave_realisation.hpp"
#include "coral/hydro/qtf_spectra.hpp"
#include "coral/hydro/qtf_synthesis.hpp"

using namespace coral;
using namespace coral::hydro;

namespace {
const std::string kData = std::string(CORAL_SHARED_DATA) + "/wamit/";

const HydroDatabase& umaine() {
  static const HydroDatabase db =
      HydroDatabase::read_wamit(kData + "umaine_semi_qtf/IEA-15-240-RWT-UMaineSemi", {1025.0, 9.80665, 1.0});
  return db;
}
}  // namespace

TEST(QtfVerification, RealisedSlowDriftSpectrumMatchesFormula) {
  const QtfTable qd = qtf_table(umaine().qtf(QtfKind::kDifference));
  const env::JonswapSpectrum s(6.0, 10.0, 2.0);
  const double wmin = 0.25, wmax = 2.5, T = 1000.0, dt = 0.5;
  const DirectionalSea sea = make_directional_sea(s, env::DirectionalSpreading::none(0.0), 1, wmin, wmax, 400);
  const std::vector<size_t> dofs{0, 2, 4};  // surge, heave, pitch
  const SecondOrderSpectra ref = second_order_spectra(sea, &qd, nullptr, dofs);
  const int nt = static_cast<int>(T / dt), nseeds = 16;
  const double dw = kTwoPi / T;
  std::vector<double> x(static_cast<size_t>(nt));
  std::vector<fftw_complex> spec(static_cast<size_t>(nt / 2 + 1));
  fftw_plan plan = fftw_plan_dft_r2c_1d(nt, x.data(), spec.data(), FFTW_ESTIMATE);
  const std::vector<std::pair<double, double>> bands{{0.02, 0.1}, {0.1, 0.25}, {0.25, 0.5}, {0.5, 1.0}};
  std::vector<std::vector<double>> est(dofs.size(), std::vector<double>(bands.size(), 0.0));
  std::vector<double> var(dofs.size(), 0.0), mean(dofs.size(), 0.0);
  for (int seed = 1; seed <= nseeds; ++seed) {
    env::WaveGridOptions o;
    o.omega_min = wmin;
    o.omega_max = wmax;
    o.duration = T;
    o.seed = static_cast<std::uint64_t>(seed);
    const env::WaveComponents w = env::make_wave_components(s, env::DirectionalSpreading::none(0.0), o, 200.0);
    const QtfSynthesis syn(w, &qd, nullptr, dofs);
    const SecondOrderRecord r = syn.synthesise(dt, static_cast<size_t>(nt));
    ASSERT_TRUE(r.fft);
    for (size_t d = 0; d < dofs.size(); ++d) {
      const double m = r.difference[d].mean();
      mean[d] += m / nseeds;
      for (int k = 0; k < nt; ++k) x[static_cast<size_t>(k)] = r.difference[d][k] - m;
      var[d] += (r.difference[d].array() - m).square().mean() / nseeds;
      fftw_execute(plan);
      for (size_t b = 0; b < bands.size(); ++b) {
        double acc = 0;
        int lines = 0;
        for (int k = 1; k < nt / 2; ++k) {
          const double mu = k * dw;
          if (mu < bands[b].first || mu >= bands[b].second) continue;
          const double p = spec[static_cast<size_t>(k)][0] * spec[static_cast<size_t>(k)][0] +
                           spec[static_cast<size_t>(k)][1] * spec[static_cast<size_t>(k)][1];
          acc += 2.0 * p / (double(nt) * nt * dw);  // one-sided periodogram [N^2 s/rad]
          ++lines;
        }
        est[d][b] += acc / lines / nseeds;
      }
    }
  }
  fftw_destroy_plan(plan);
  for (size_t d = 0; d < dofs.size(); ++d) {
    for (size_t b = 0; b < bands.size(); ++b) {
      // band average of the formula (trapezoid on the fine mu grid)
      std::vector<double> mu, sf;
      for (size_t k = 0; k < ref.mu.size(); ++k)
        if (ref.mu[k] >= bands[b].first && ref.mu[k] <= bands[b].second) mu.push_back(ref.mu[k]), sf.push_back(ref.slow[d][k]);
      const double expect = trapezoid(mu, sf) / (mu.back() - mu.front());
      std::printf("dof %zu band %.2f-%.2f rad/s: realised %.4e, formula %.4e (ratio %.3f)\n", dofs[d] + 1,
                  bands[b].first, bands[b].second, est[d][b], expect, est[d][b] / expect);
      EXPECT_NEAR(est[d][b], expect, 0.2 * expect) << "dof " << dofs[d] + 1 << " band " << b;
    }
    std::printf("dof %zu: realised mean %.5e vs 2 int S Q %.5e; slow-drift std %.5e vs %.5e\n", dofs[d] + 1, mean[d],
                ref.mean[d], std::sqrt(var[d]), ref.slow_std[d]);
    EXPECT_NEAR(mean[d], ref.mean[d], 0.01 * std::abs(ref.mean[d])) << "mean drift, dof " << dofs[d] + 1;
    EXPECT_NEAR(std::sqrt(var[d]), ref.slow_std[d], 0.06 * ref.slow_std[d]) << "slow-drift std, dof " << dofs[d] + 1;
  }
}

TEST(QtfVerification, NewmanVersusFullQtfUMaine) {
  const QtfTable full = qtf_table(umaine().qtf(QtfKind::kDifference));
  const QtfTable na = newman_table_from_diagonal(umaine().qtf(QtfKind::kDifference), NewmanForm::kArithmetic);
  const QtfTable ng = newman_table_from_diagonal(umaine().qtf(QtfKind::kDifference), NewmanForm::kGeometric);
  const std::vector<size_t> dofs{0, 2, 4};
  const char* names[] = {"surge", "heave", "pitch"};
  for (auto [hs, tp] : {std::pair{6.0, 10.0}, std::pair{10.0, 13.0}}) {
    const env::JonswapSpectrum s(hs, tp, 2.0);
    const DirectionalSea sea = make_directional_sea(s, env::DirectionalSpreading::none(0.0), 1, 0.25, 2.5, 300);
    const auto rf = second_order_spectra(sea, &full, nullptr, dofs);
    const auto ra = second_order_spectra(sea, &na, nullptr, dofs);
    const auto rg = second_order_spectra(sea, &ng, nullptr, dofs);
    for (size_t d = 0; d < dofs.size(); ++d) {
      // S_F over mu < 0.1 rad/s (the surge/sway/yaw resonance band of a moored semi)
      auto low = [&](const SecondOrderSpectra& r) {
        double a = 0;
        for (size_t k = 0; k + 1 < r.mu.size() && r.mu[k + 1] <= 0.1; ++k)
          a += 0.5 * (r.slow[d][k] + r.slow[d][k + 1]) * (r.mu[k + 1] - r.mu[k]);
        return std::sqrt(a);
      };
      std::printf("Hs %.0f Tp %.0f %s: mean %.4e (full) %.4e (Newman); slow std full %.4e, Newman arith %.4e (%.2f), "
                  "geom %.4e (%.2f); std for mu<0.1: full %.4e, arith %.4e (%.2f); S_F(0) full %.4e arith %.4e\n",
                  hs, tp, names[d], rf.mean[d], ra.mean[d], rf.slow_std[d], ra.slow_std[d], ra.slow_std[d] / rf.slow_std[d],
                  rg.slow_std[d], rg.slow_std[d] / rf.slow_std[d], low(rf), low(ra), low(ra) / low(rf), rf.slow[d][0],
                  ra.slow[d][0]);
      EXPECT_NEAR(ra.mean[d], rf.mean[d], 1e-9 * std::abs(rf.mean[d])) << "same diagonal, same mean drift";
      EXPECT_NEAR(ra.slow[d][0], rf.slow[d][0], 0.05 * rf.slow[d][0]) << "Newman is exact as mu -> 0";
    }
  }
}

TEST(QtfVerification, HemisphereDriftMethodsInIrregularSea) {
  const HydroDatabase db = HydroDatabase::read_wamit(kData + "hemisphere_drift/sphere", {1000.0, 9.80665, 1.0});
  const DriftMethod methods[] = {DriftMethod::kControlSurface, DriftMethod::kMomentum, DriftMethod::kPressure};
  // Known spread of the regular-wave coefficients (test_wamit_second_order.cpp): .7 vs .8 within 2 %
  // at PER 1.96-2.3 s; .9 within 12 % for PER >= 2.06 s but 16 % low at 2.0 s and ~50 % at 1.5 s.
  // Tp = 2.2 s puts much energy at PER < 2 s (.9 spread large); Tp = 3 s mostly at PER > 2 s.
  // The irregular-sea means are spectral averages of the coefficients, so .9 must differ from .8 by
  // no more than the spectrally weighted spread 2 int S |Q9 - Q8| dw of the regular-wave coefficients.
  for (double tp : {2.2, 3.0}) {
    const env::JonswapSpectrum s(0.2, tp, 3.3);
    const DirectionalSea sea = make_directional_sea(s, env::DirectionalSpreading::none(0.0), 1, 1.2, 6.0, 300);
    double mean[3], sd[3];
    for (int k = 0; k < 3; ++k) {
      const QtfTable t = newman_table(db.mean_drift(methods[k]), NewmanForm::kArithmetic);
      const auto r = second_order_spectra(sea, &t, nullptr, {0});
      mean[k] = r.mean[0];
      sd[k] = r.slow_std[0];
      std::printf("hemisphere surge, Hs 0.2 m Tp %.1f s, %s: mean drift %.5f N, slow-drift std %.5f N\n", tp,
                  to_string(methods[k]).c_str(), mean[k], sd[k]);
    }
    EXPECT_NEAR(mean[0], mean[1], 0.03 * mean[1]) << "control surface vs momentum, Tp " << tp;
    EXPECT_NEAR(sd[0], sd[1], 0.03 * sd[1]) << "Tp " << tp;
    const double rg = 1000.0 * 9.80665;
    double spread = 0;
    for (size_t k = 0; k + 1 < sea.omega.size(); ++k)
      for (size_t e : {k, k + 1}) {
        const double w = sea.omega[e];
        const double d9 = db.mean_drift(DriftMethod::kPressure).at(w, 0.0)(0).real();
        const double d8 = db.mean_drift(DriftMethod::kMomentum).at(w, 0.0)(0).real();
        spread += sea.density[e] * std::abs(d9 - d8) * (sea.omega[k + 1] - sea.omega[k]);  // 2 * trapezoid / 2
      }
    std::printf("  pressure vs momentum: %.1f %% (weighted coefficient spread %.1f %%; %.4f N per rho g)\n",
                100 * (mean[2] / mean[1] - 1), 100 * spread / mean[1], spread / rg);
    EXPECT_LE(std::abs(mean[2] - mean[1]), spread * (1 + 1e-6)) << "pressure vs momentum, Tp " << tp;
  }
}
