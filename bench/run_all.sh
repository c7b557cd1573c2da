#!/usr/bin/env bash
# Runs every Google Benchmark executable of a build and times whole cases end to end.
#
# usage: bench/run_all.sh [BUILD_DIR] [REPEATS]
#   BUILD_DIR  CMake build folder (Release) holding bench/ and bin/ (default: build/release)
#   REPEATS    runs of each whole case (default: 5); min / median / max wall time are printed
# Build first:  cmake --build BUILD_DIR -j1 --target bench_rao bench_lines_spar coral-rao
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=$(cd "${1:-$ROOT/build/release}" && pwd)
REPEATS=${2:-5}

echo "== machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(uname -sr)"
echo "== build: $BUILD"

shopt -s nullglob
for exe in "$BUILD"/bench/*; do
  [[ -x "$exe" && -f "$exe" ]] || continue
  [[ "$(basename "$exe")" == bench_lines_spar ]] && continue  # not a Google Benchmark: run once below
  echo "== $(basename "$exe")"
  "$exe" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
done

# Whole-case timings: wall time of the complete tool run (reading, solving, writing outputs).
time_case() {
  local name=$1; shift
  local out times=()
  out=$(mktemp -d)
  for ((i = 0; i < REPEATS; i++)); do
    local t0 t1
    t0=$(date +%s.%N)
    "$@" -o "$out" > /dev/null 2>&1
    t1=$(date +%s.%N)
    times+=("$(echo "$t1 - $t0" | bc -l)")
  done
  rm -rf "$out"
  printf '%s\n' "${times[@]}" | sort -g | awk -v n="$name" -v r="$REPEATS" \
    '{t[NR]=$1} END {printf "== %s: %d runs, wall time min %.3f s, median %.3f s, max %.3f s\n", n, r, t[1], t[int((NR+1)/2)], t[NR]}'
}

cd "$ROOT"
time_case "coral-rao templates/seed_spar.yaml --no-plots" "$BUILD/bin/coral-rao" templates/seed_spar.yaml --no-plots

# Line dynamics: the seed spar's 9 mooring lines, 3 h of prescribed fairlead motion (one run; prints
# wall and CPU time, real-time factor and the tension accuracy against dt/4 over 600 s).
if [[ -x "$BUILD/bench/bench_lines_spar" ]]; then
  echo "== bench_lines_spar (3 h, dt 0.2 s, outputs every 0.05 s)"
  "$BUILD/bench/bench_lines_spar" --dt 0.2 --duration 10800 --ref-window 600
fi
