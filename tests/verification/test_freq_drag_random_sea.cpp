// Stochastic drag linearisation (freq::linearise_drag + freq::spectral_response) against the
// brute-force time-domain 1-DOF simulator (tests/support/random_sea_1dof.hpp) with quadratic damping.
//
// System: surge of a Morison-free body, m = 1 kg, k = 0.25 N/m (omega_n = 0.5 rad/s), linear damping
// 5 % of critical, quadratic damping B2 |x'| x' (BodyModel.quadratic_damping(0, 0)); excitation per unit
// wave amplitude 0.25 exp(-omega^2 d / g), d = 10 m, taken from a synthetic database (the simulator
// is driven by the very same interpolated transfer function). JONSWAP Hs = 6 m, Tp = 12 s, gamma 3.3.
// The frequency solver integrates on the simulator's record-length grid omega_n = n 2 pi / 3 h, with
// weights d omega, so both see the same discrete spectrum.
// Brute force: 10 seeds x 3 h (after 600 s of transient), random (Rayleigh) amplitudes so that the
// seeds scatter like real records; the mean sigma_x must agree with the linearised one within 5 %,
// and the 95 % confidence interval of the 10-seed mean (Student t, 9 degrees of freedom) is printed.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "coral/env/wave_spectrum.hpp"
#include "coral/freq/drag_linearisation.hpp"
#include "coral/freq/frequency_system.hpp"
#include "coral/freq/response_channels.hpp"
#include "coral/freq/spectral_response.hpp"
#include "random_sea_1dof.hpp"

using namespace coral;

namespace {

constexpr double kMass = 1.0, kK = 0.25, kB1 = 2.0 * 0.05 * 0.5, kB2 = 0.06;
constexpr double kHs = 6.0, kTp = 12.0, kGamma = 3.3;

coral::test::RandomSeaSettings settings(std::uint64_t seed) {
  coral::test::RandomSeaSettings s;
  s.duration = 10800.0;
  s.transient = 600.0;
  s.dt = 0.2;
  s.omega_min = 0.2;
  s.omega_max = 1.6;
  s.seed = seed;
  s.random_amplitudes = true;
  return s;
}

std::shared_ptr<hydro::HydroDatabase> surge_database() {
  auto db = std::make_shared<hydro::HydroDatabase>();
  std::vector<double> grid;
  std::vector<MatX> zero;
  hydro::HeadingTable x;
  x.headings_deg = {0.0};
  x.values.resize(1);
  for (int i = 0; i <= 400; ++i) {
    const double w = 0.1 + 1.6 * i / 400.0;
    grid.push_back(w);
    zero.push_back(MatX::Zero(6, 6));
    CVecX f = CVecX::Zero(6);
    f(0) = 0.25 * std::exp(-w * w * 10.0 / 9.81);
    x.values[0].push_back(f);
  }
  x.omega = grid;
  x.present = io::MaskVecX::Constant(6, true);
  db->set_radiation(grid, zero, zero);
  db->set_excitation(x);
  return db;
}

}  // namespace

TEST(FreqDragRandomSea, LinearisedSigmaMatchesBruteForceTenSeeds) {
  const auto t0 = std::chrono::steady_clock::now();
  const env::JonswapSpectrum js(kHs, kTp, kGamma);
  const auto db = surge_database();
  freq::BodyModel b;
  b.name = "oscillator";
  b.mass = Mat6::Identity() * kMass;
  b.stiffness = Mat6::Identity() * kK;
  b.damping = Mat6::Identity() * kB1;
  b.quadratic_damping(0, 0) = kB2;
  freq::WamitGroup g;
  g.db = db;
  g.bodies = {0};
  g.db_bodies = {0};
  const freq::FrequencySystem sys({b}, {g}, hydro::Water{1025.0, 9.81, 1000.0});

  const auto s0 = settings(1);
  freq::SeaInput sea;
  sea.name = "jonswap";
  sea.omega = coral::test::record_length_grid(s0);
  const double dw = kTwoPi / s0.duration;
  sea.weight.assign(sea.omega.size(), dw);
  for (double w : sea.omega) sea.density.push_back(js.density(w));
  sea.beta = {0.0};
  sea.beta_weight = {std::vector<double>(sea.omega.size(), 1.0)};

  const freq::DragLinearisation lin = freq::linearise_drag(sys, sea, 1e-8, 200);
  const auto channels = freq::make_channels(sys, {});
  const auto resp = freq::spectral_response(sys, sea, &lin, channels);
  const auto resp_lin = freq::spectral_response(sys, sea, nullptr, channels);
  // spectral_response integrates by trapezoid; the discrete-sum variance differs by half the end
  // ordinates, negligible here (S at 0.2 and 1.6 rad/s is < 1e-6 of the peak contribution)
  const double sx_fd = resp[0].stats.sigma;
  const double b_eq = lin.damping(0, 0);
  std::printf("linearisation: %d iterations, converged %d, B_eq = %.6f N s/m vs linear b1 = %.4f (ratio %.3f); "
              "sigma_x linearised %.6f m, without drag %.6f m\n",
              lin.iterations, lin.converged, b_eq, kB1, b_eq / kB1, sx_fd, resp_lin[0].stats.sigma);
  EXPECT_TRUE(lin.converged);
  EXPECT_GT(b_eq, kB1) << "parameters chosen so that drag dominates the linear damping";

  const coral::test::Oscillator1Dof osc{kMass, kB1, kB2, kK};
  auto force = [&](double w) { return db->excitation(w, 0.0)(0); };
  constexpr int kSeeds = 10;
  std::vector<double> sx(kSeeds);
  double mean = 0.0;
  for (int i = 0; i < kSeeds; ++i) {
    sx[static_cast<size_t>(i)] =
        coral::test::simulate_random_sea_1dof(osc, force, js, settings(static_cast<std::uint64_t>(i + 1))).sigma_x;
    mean += sx[static_cast<size_t>(i)] / kSeeds;
  }
  double var = 0.0;
  for (double v : sx) var += (v - mean) * (v - mean) / (kSeeds - 1);
  const double t975 = 2.262157;  // Student t quantile 0.975, 9 degrees of freedom
  const double half = t975 * std::sqrt(var / kSeeds);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("brute force, %d seeds x 3 h: sigma_x per seed", kSeeds);
  for (double v : sx) std::printf(" %.4f", v);
  std::printf("\n  mean %.6f m, seed std %.4f m, 95 %% CI of the mean [%.6f, %.6f] m (+- %.2f %%)\n", mean,
              std::sqrt(var), mean - half, mean + half, 100.0 * half / mean);
  std::printf("  linearised / brute-force mean = %.5f (tolerance 5 %%); %.1f s in all\n", sx_fd / mean, elapsed);
  EXPECT_NEAR(sx_fd / mean, 1.0, 0.05) << "linearised sigma_x " << sx_fd << " m vs brute-force mean " << mean << " m";
}
