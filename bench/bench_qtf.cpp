// QTF force synthesis benchmark: a 3-hour slow-drift (difference-frequency) force record at dt = 0.1 s
// on the record-length grid over 0.2-2.5 rad/s (~3,950 components) with the full UMaine .12d QTF
// (surge, heave, pitch), by coefficients + inverse FFT; and the ratio against the direct double sum
// on a shorter record (600 s) of the same case. Run: build/<dir>/bench/bench_qtf
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "coral/env/wave_realisation.hpp"
#include "coral/hydro/qtf_synthesis.hpp"

using namespace coral;

namespace {

/// Shared data folder: $CORAL_SHARED_DATA, else the folder configured at build time.
std::string shared_data() {
  const char* e = std::getenv("CORAL_SHARED_DATA");
  return e ? std::string(e) : std::string(CORAL_SHARED_DATA);
}

const hydro::QtfTable& table() {
  static const hydro::HydroDatabase db = hydro::HydroDatabase::read_wamit(
      shared_data() + "/wamit/umaine_semi_qtf/IEA-15-240-RWT-UMaineSemi", {1025.0, 9.80665, 1.0});
  static const hydro::QtfTable t = hydro::qtf_table(db.qtf(hydro::QtfKind::kDifference));
  return t;
}

env::WaveComponents waves(double duration) {
  const env::JonswapSpectrum s(6.0, 10.0, 2.0);
  env::WaveGridOptions o;
  o.omega_min = 0.2;
  o.omega_max = 2.5;
  o.duration = duration;
  o.seed = 1;
  return env::make_wave_components(s, env::DirectionalSpreading::none(0.0), o, 200.0);
}

void BM_SlowDrift3h(benchmark::State& state) {
  const auto w = waves(10800.0);
  const size_t nt = 108000;
  for (auto _ : state) {
    const hydro::QtfSynthesis syn(w, &table(), nullptr, {0, 2, 4});
    auto r = syn.synthesise_fft(0.1, nt);
    benchmark::DoNotOptimize(r.difference[0].data());
  }
  state.counters["components"] = static_cast<double>(w.omega.size());
  state.counters["samples"] = static_cast<double>(nt);
}
BENCHMARK(BM_SlowDrift3h)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_Ratio600s(benchmark::State& state) {
  const auto w = waves(600.0);
  const size_t nt = 6000;
  double fft = 0, direct = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const hydro::QtfSynthesis syn(w, &table(), nullptr, {0, 2, 4});
    auto a = syn.synthesise_fft(0.1, nt);
    const auto t1 = std::chrono::steady_clock::now();
    auto b = syn.synthesise_direct(0.1, nt);
    const auto t2 = std::chrono::steady_clock::now();
    fft = std::chrono::duration<double>(t1 - t0).count();
    direct = std::chrono::duration<double>(t2 - t1).count();
    benchmark::DoNotOptimize(a.difference[0].data());
    benchmark::DoNotOptimize(b.difference[0].data());
  }
  state.counters["components"] = static_cast<double>(w.omega.size());
  state.counters["fft_s"] = fft;
  state.counters["direct_s"] = direct;
  state.counters["ratio"] = direct / fft;
}
BENCHMARK(BM_Ratio600s)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
