// Frequency-domain solver (lib/coral/freq) against closed-form single-DOF RAOs.
//
// A body with uncoupled DOFs and a synthetic hydrodynamic database whose A(omega), B(omega)
// and X(omega) are linear in omega, so that the database's piecewise-linear interpolation is
// exact at every frequency (not only at grid points). Each excited DOF j then obeys
//   X_j = F_j / (k_j - omega^2 (m_j + a_j(omega)) + i omega (b_j(omega) + b_lin,j)),
// which the test evaluates independently and compares to 1e-10 relative, including at the
// undamped resonance k = omega^2 (m + a(omega)) (found by bisection).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "coral/freq/frequency_system.hpp"
#include "coral/freq/response_channels.hpp"
#include "coral/freq/response_solver.hpp"

using namespace coral;

namespace {

// heave (j = 2) and pitch (j = 4) are excited; the others have mass and stiffness only
constexpr double kM3 = 2.0e6, kK3 = 3.0e6, kBlin3 = 4.0e4;      // [kg, N/m, N s/m]
constexpr double kA3_0 = 1.0e6, kA3_1 = -2.0e5;                 // a3 = a0 + a1 omega [kg]
constexpr double kB3_0 = 1.0e4, kB3_1 = 6.0e4;                  // b3 = b0 + b1 omega [N s/m]
const Complex kF3_0{3.0e6, 0.0}, kF3_1{-1.0e6, 4.0e5};          // F3 = f0 + f1 omega [N/m]
constexpr double kM5 = 5.0e8, kK5 = 2.0e9, kBlin5 = 0.0;        // [kg m^2, N m/rad, N m s/rad]
constexpr double kA5_0 = 2.0e8, kA5_1 = 5.0e7;
constexpr double kB5_0 = 0.0, kB5_1 = 1.0e8;
const Complex kF5_0{0.0, 1.0e7}, kF5_1{2.0e7, -3.0e6};

constexpr double kWmin = 0.05, kWmax = 3.0;

double a_of(int j, double w) { return j == 2 ? kA3_0 + kA3_1 * w : kA5_0 + kA5_1 * w; }
double b_of(int j, double w) { return j == 2 ? kB3_0 + kB3_1 * w : kB5_0 + kB5_1 * w; }
Complex f_of(int j, double w) { return j == 2 ? kF3_0 + kF3_1 * w : kF5_0 + kF5_1 * w; }

/// Closed form X_j(omega) per unit wave amplitude.
Complex closed_form(int j, double w) {
  const double m = j == 2 ? kM3 : kM5, k = j == 2 ? kK3 : kK5, bl = j == 2 ? kBlin3 : kBlin5;
  return f_of(j, w) / Complex(k - w * w * (m + a_of(j, w)), w * (b_of(j, w) + bl));
}

/// Undamped resonance of DOF j: k = omega^2 (m + a(omega)), by bisection on [wmin, wmax].
double resonance(int j) {
  const double m = j == 2 ? kM3 : kM5, k = j == 2 ? kK3 : kK5;
  auto g = [&](double w) { return k - w * w * (m + a_of(j, w)); };
  double lo = kWmin, hi = kWmax;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (g(lo) * g(mid) <= 0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

std::shared_ptr<hydro::HydroDatabase> synthetic_db() {
  auto db = std::make_shared<hydro::HydroDatabase>();
  std::vector<double> grid;
  std::vector<MatX> a, b;
  hydro::HeadingTable x;
  x.headings_deg = {0.0};
  x.values.resize(1);
  for (int i = 0; i <= 12; ++i) {
    const double w = kWmin + (kWmax - kWmin) * i / 12.0;
    grid.push_back(w);
    MatX ai = MatX::Zero(6, 6), bi = MatX::Zero(6, 6);
    CVecX fi = CVecX::Zero(6);
    for (int j : {2, 4}) {
      ai(j, j) = a_of(j, w);
      bi(j, j) = b_of(j, w);
      fi(j) = f_of(j, w);
    }
    a.push_back(ai);
    b.push_back(bi);
    x.values[0].push_back(fi);
  }
  x.omega = grid;
  x.present = io::MaskVecX::Constant(6, true);
  db->set_radiation(grid, a, b);
  db->set_excitation(x);
  db->set_source("synthetic single-DOF database");
  return db;
}

freq::FrequencySystem make_system() {
  freq::BodyModel body;
  body.name = "box";
  const Vec6 mass(1.0e6, 1.0e6, kM3, 4.0e8, kM5, 3.0e8);
  const Vec6 stiff(1.0e4, 1.0e4, kK3, 1.5e9, kK5, 2.0e7);
  body.mass = mass.asDiagonal();
  body.stiffness = stiff.asDiagonal();
  body.damping = Mat6::Zero();
  body.damping(2, 2) = kBlin3;
  body.damping(4, 4) = kBlin5;
  freq::WamitGroup grp;
  grp.db = synthetic_db();
  grp.bodies = {0};
  grp.db_bodies = {0};
  return freq::FrequencySystem({body}, {grp}, hydro::Water{1025.0, 9.81, 200.0});
}

}  // namespace

TEST(FreqSingleDof, HeaveAndPitchMatchClosedFormIncludingResonance) {
  const freq::FrequencySystem sys = make_system();
  const double w3 = resonance(2), w5 = resonance(4);
  std::vector<double> omega = {0.07, 0.3, 0.61, 0.9, 1.37, 2.2, 2.95, w3, w5};
  freq::ResponseSolver solver(sys, omega, {0.0});
  std::vector<CMatX> x;
  solver.solve(nullptr, x);
  const auto channels = freq::make_channels(sys, {});
  double worst = 0.0;
  std::printf("single DOF closed form (tolerance 1e-10 relative):\n");
  for (size_t k = 0; k < omega.size(); ++k) {
    for (int j : {2, 4}) {
      const Complex expected = closed_form(j, omega[k]);
      const Complex actual = x[0](j, static_cast<Eigen::Index>(k));
      const double rel = std::abs(actual - expected) / std::abs(expected);
      worst = std::max(worst, rel);
      std::printf("  %-5s omega %.6f: |X| expected %.12e actual %.12e, phase expected %+.9f actual %+.9f deg, rel %.2e\n",
                  dof_name(j), omega[k], std::abs(expected), std::abs(actual), std::arg(expected) * kRadToDeg,
                  std::arg(actual) * kRadToDeg, rel);
      EXPECT_LE(rel, 1e-10) << dof_name(j) << " at omega " << omega[k] << ": expected " << expected << ", actual "
                            << actual;
      // the DOF channel reports rotations in degrees
      const Complex ch = channels[static_cast<size_t>(j)].value(x[0].col(static_cast<Eigen::Index>(k)), omega[k]);
      const double scale = is_rotation(j) ? kRadToDeg : 1.0;
      EXPECT_LE(std::abs(ch - scale * expected), 1e-10 * scale * std::abs(expected)) << "channel " << j;
    }
    // the unexcited DOFs stay at rest
    for (int j : {0, 1, 3, 5})
      EXPECT_EQ(std::abs(x[0](j, static_cast<Eigen::Index>(k))), 0.0) << dof_name(j) << " at omega " << omega[k];
  }
  std::printf("  worst relative error %.3e; resonances heave %.9f rad/s, pitch %.9f rad/s\n", worst, w3, w5);
  // at the undamped resonance the response is purely damping-controlled: X = F / (i omega b_total)
  const Complex at_res = x[0](2, 7);
  const Complex damped = f_of(2, w3) / Complex(0.0, w3 * (b_of(2, w3) + kBlin3));
  EXPECT_LE(std::abs(at_res - damped) / std::abs(damped), 1e-8)
      << "heave at resonance: expected " << damped << ", actual " << at_res;
}
