#!/usr/bin/env bash
# coral-sim on the coupled seed spar in the 1000-year hurricane with the eight nonlinear tensioners,
# 600 s (100 s ramp, 100 wave components): the storm where the riser tops reach the 1e9 N/m stroke
# stop. At 450.75 s (dt 0.125 s) and 482.5 s (dt 0.25 s) the line Newton of riser ttr4 diverges from
# its kinematic predictor (the trapezoidal rule keeps an undamped step-to-step oscillation of the top
# node on the stop); LineDynamics::trial then starts the step again from the committed shape.
# Checks: both runs complete (exit code 0, statistics.csv, no timeseries.incomplete.csv), and dt 0.25 s
# agrees with dt 0.125 s within 2 % on the heave std, ttr1 stroke std and ttr1 riser tension max
# (measured 0.2 %, 0.3 %, 0.2 %). Before the restart both runs stopped with exit code 2.
source "$(dirname "$0")/../support/cli_lib.sh"
[ -x "$bin/coral-sim" ] || { echo "FAIL: $bin/coral-sim is not built"; exit 1; }
args=(--set analysis.time.duration=600 --set analysis.time.ramp=100 --set analysis.time.seed=1
      --set analysis.time.wave_grid.n=100 --set analysis.time.sea_state=1000yr --no-plots)
for dt in 0.125 0.25; do
  "$bin/coral-sim" "$src/templates/seed_spar_coupled.yaml" "${args[@]}" --set analysis.time.dt=$dt \
    -o "$tmp/dt$dt" > "$tmp/dt$dt.log" 2>&1
  rc=$?
  check "dt $dt: exit code 0 (got $rc: $(tail -c 300 "$tmp/dt$dt.log"))" [ $rc -eq 0 ]
  check "dt $dt: statistics.csv written" [ -s "$tmp/dt$dt/statistics.csv" ]
  check "dt $dt: no incomplete time series" [ ! -e "$tmp/dt$dt/timeseries.incomplete.csv" ]
done
stat() {  # stat <dir> <channel> <column>
  awk -F, -v c="$2" -v k="$3" 'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
    $1 == c { print $(col[k]) }' "$1/statistics.csv"
}
for q in "spar.heave std" "ttr1_tensioner.stroke std" "ttr1_tensioner.riser_tension max"; do
  set -- $q
  a=$(stat "$tmp/dt0.25" "$1" "$2")
  e=$(stat "$tmp/dt0.125" "$1" "$2")
  check "$1 $2: dt 0.25 s $a vs dt 0.125 s $e within 2 %" within "${a:-nan}" "${e:-1}" 0.02
done
exit $fail
