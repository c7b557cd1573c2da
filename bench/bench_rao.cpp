// RAO benchmark: the two-body RM3 point absorber (/work/shared/data/wamit/rm3, WEC-Sim, rho 1000,
// g 9.81, infinite depth), both bodies in one WamitGroup (12 x 12 coupled system), 500 frequencies
// x 8 headings.
//
// The RM3 run has heading 0 only. Both bodies are axisymmetric about the z axis, so the excitation at
// heading beta is the heading-0 vector rotated, X(beta) = T(beta) X(0) per body (T = diag(R_z, R_z));
// the benchmark builds an 8-heading table (0..315 deg, step 45) that way. Masses from rm3.mmx; the
// .mmx has no inertia, so the WEC-Sim RM3 values are used (float 2.09e7 / 2.13e7 / 3.71e7 kg m^2,
// spar 9.44e7 / 9.44e7 / 2.85e7 kg m^2), CoG at the WAMIT body origins.
//
// Timed: BM_RaoSetupAndSolve = ResponseSolver construction (A, B interpolation, impedance, excitation
// for all headings) + solve; BM_RaoSolve = solve only (one LU per frequency, 8 right-hand sides).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <memory>

#include "coral/core/types.hpp"
#include "coral/freq/frequency_system.hpp"
#include "coral/freq/response_solver.hpp"
#include "coral/hydro/hydro_database.hpp"


using namespace coral;

namespace {

constexpr int kFrequencies = 500, kHeadings = 8;

/// The shared data folder: $CORAL_SHARED_DATA, else ../shared/data beside the project root.
std::string shared_data() {
  if (const char* env = std::getenv("CORAL_SHARED_DATA")) return env;
  return (std::filesystem::path(__FILE__).parent_path() / ".." / ".." / "shared" / "data").lexically_normal().string();
}

std::shared_ptr<const hydro::HydroDatabase> rm3_database() {
  hydro::HydroDatabase db = hydro::HydroDatabase::read_wamit(shared_data() + "/wamit/rm3/rm3",
                                                             hydro::WamitOptions{1000.0, 9.81, 1.0});
  const hydro::HeadingTable& x0 = db.excitation_table();
  hydro::HeadingTable x;
  x.omega = x0.omega;
  x.present = x0.present;
  for (int h = 0; h < kHeadings; ++h) {
    const double beta = 45.0 * h;
    const Mat3 r = Eigen::AngleAxisd(beta * kDegToRad, Vec3::UnitZ()).toRotationMatrix();
    x.headings_deg.push_back(beta);
    std::vector<CVecX> v;
    for (const CVecX& f : x0.values[0]) {
      CVecX g = f;
      for (Eigen::Index b = 0; b < f.size() / 6; ++b) {
        g.segment<3>(6 * b) = r.cast<Complex>() * f.segment<3>(6 * b);
        g.segment<3>(6 * b + 3) = r.cast<Complex>() * f.segment<3>(6 * b + 3);
      }
      v.push_back(g);
    }
    x.values.push_back(std::move(v));
  }
  db.set_excitation(std::move(x));
  return std::make_shared<const hydro::HydroDatabase>(std::move(db));
}

struct Rm3 {
  std::shared_ptr<const hydro::HydroDatabase> db = rm3_database();
  std::unique_ptr<freq::FrequencySystem> sys;
  std::vector<double> omega, beta;
  Rm3() {
    const double inertia[2][3] = {{20907301.0, 21306090.66, 37085481.11}, {94419614.57, 94407091.24, 28542224.82}};
    std::vector<freq::BodyModel> bodies;
    for (int b = 0; b < 2; ++b) {
      freq::BodyModel m;
      m.name = b == 0 ? "float" : "spar";
      const double mass = db->mass()(6 * b, 6 * b);
      m.mass = Vec6(mass, mass, mass, inertia[b][0], inertia[b][1], inertia[b][2]).asDiagonal();
      bodies.push_back(m);
    }
    freq::WamitGroup g;
    g.db = db;
    g.bodies = {0, 1};
    g.db_bodies = {0, 1};
    sys = std::make_unique<freq::FrequencySystem>(bodies, std::vector<freq::WamitGroup>{g},
                                                  hydro::Water{1000.0, 9.81, std::numeric_limits<double>::infinity()});
    for (int k = 0; k < kFrequencies; ++k) omega.push_back(0.1 + (3.0 - 0.1) * k / (kFrequencies - 1));
    for (int h = 0; h < kHeadings; ++h) beta.push_back(45.0 * h * kDegToRad);
  }
};

const Rm3& rm3() {
  static const Rm3 r;
  return r;
}

void BM_RaoSetupAndSolve(benchmark::State& state) {
  const Rm3& m = rm3();
  std::vector<CMatX> x;
  for (auto _ : state) {
    freq::ResponseSolver solver(*m.sys, m.omega, m.beta);
    solver.solve(nullptr, x);
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["rao_per_s"] =
      benchmark::Counter(static_cast<double>(kFrequencies * kHeadings), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_RaoSetupAndSolve)->Unit(benchmark::kMillisecond);

void BM_RaoSolve(benchmark::State& state) {
  const Rm3& m = rm3();
  const freq::ResponseSolver solver(*m.sys, m.omega, m.beta);
  std::vector<CMatX> x;
  for (auto _ : state) {
    solver.solve(nullptr, x);
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["rao_per_s"] =
      benchmark::Counter(static_cast<double>(kFrequencies * kHeadings), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_RaoSolve)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
