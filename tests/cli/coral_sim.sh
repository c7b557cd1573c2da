#!/usr/bin/env bash
# coral-sim: the template runs and writes every output; a restart from a checkpoint reproduces an
# uninterrupted run bit for bit; a divergence stops with exit code 2 and keeps the partial series.
source "$(dirname "$0")/../support/cli_lib.sh"

# 1. template with lines
out="$tmp/buoy"
"$bin/coral-sim" "$src/templates/sim_moored_buoy.yaml" -o "$out" -q --set analysis.time.duration=30 > "$tmp/buoy.log" 2>&1
rc=$?
check "template exit code 0 (got $rc)" test $rc -eq 0
[ $rc -ne 0 ] && cat "$tmp/buoy.log"
for f in timeseries.csv statistics.csv summary.json checkpoint.bin motions_buoy.png; do
  check "template: $f written" test -s "$out/$f"
done
check "template: no incomplete file left" test ! -e "$out/timeseries.incomplete.csv"
check "statistics.csv header" grep -qx 'channel,unit,mean,std,min,max,mpm_3h' <(head -1 "$out/statistics.csv")
hdr=$(head -1 "$out/timeseries.csv")
for c in time buoy.surge buoy.heave buoy.pitch buoy.cog.z fairlead1.vx chain1.tension_b chain1.tension_at_0.5 wave.elevation; do
  check "timeseries.csv has column $c" bash -c "tr ',' '\n' <<< '$hdr' | grep -qx '$c'"
done
rows=$(($(wc -l < "$out/timeseries.csv") - 1))
check "timeseries.csv: 151 rows for 30 s at 0.2 s (got $rows)" test $rows -eq 151
check "no NaN in timeseries.csv" bash -c "! grep -qi nan '$out/timeseries.csv'"

# 2. restart = uninterrupted run (body without lines: every state is in the checkpoint)
cat > "$tmp/free.yaml" <<'EOF'
coral: 1
name: restart-check
environment:
  water_depth: 50
  sea_states:
    - name: sea
      waves: {spectrum: jonswap, hs: 2.0, tp: 8.0, heading_deg: 30}
bodies:
  - name: buoy
    mass: 2.9e5
    centre_of_gravity: [0, 0, -6]
    radii_of_gyration: [4, 4, 3]
    linear_stiffness:
      - [1.0e4, 0, 0, 0, 0, 0]
      - [0, 1.0e4, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 1.0e5]
    morison_members:
      - {name: hull, end_a: [0, 0, 3], end_b: [0, 0, -10], diameter: 6.0, cd: 0.8, ca: 1.0, buoyancy: true, elements: 13}
analysis:
  time: {sea_state: sea, duration: 30, dt: 0.1, ramp: 5, seed: 3,
         wave_grid: {omega_min: 0.3, omega_max: 2.5, method: equal-energy, n: 40}}
  simulation: {initial: rest, checkpoint_interval: 10}
EOF
"$bin/coral-sim" "$tmp/free.yaml" -o "$tmp/full" -q --no-plots > "$tmp/full.log" 2>&1
check "uninterrupted run" test $? -eq 0
"$bin/coral-sim" "$tmp/free.yaml" -o "$tmp/part" -q --no-plots --set analysis.time.duration=12 > "$tmp/part.log" 2>&1
check "first half" test $? -eq 0
"$bin/coral-sim" "$tmp/free.yaml" -o "$tmp/part" -q --no-plots --restart "$tmp/part/checkpoint.bin" > "$tmp/rest.log" 2>&1
rc=$?
check "restart exit code 0 (got $rc)" test $rc -eq 0
[ $rc -ne 0 ] && cat "$tmp/rest.log"
check "restarted time series identical to the uninterrupted one" cmp -s "$tmp/full/timeseries.csv" "$tmp/part/timeseries.csv"
check "restarted statistics identical" cmp -s "$tmp/full/statistics.csv" "$tmp/part/statistics.csv"

# 3. divergence guard: exit code 2, message names the body and DOF, partial series kept
"$bin/coral-sim" "$tmp/free.yaml" -o "$tmp/div" -q --no-plots --set analysis.simulation.max_displacement=0.05 \
  > "$tmp/div.log" 2>&1
rc=$?
check "divergence: exit code 2 (got $rc)" test $rc -eq 2
check "divergence: message names the body" grep -q "body 'buoy'" "$tmp/div.log"
check "divergence: partial series kept as timeseries.incomplete.csv" test -s "$tmp/div/timeseries.incomplete.csv"
check "divergence: no complete-looking timeseries.csv" test ! -e "$tmp/div/timeseries.csv"

[ $fail -eq 0 ] && echo "coral_sim: all passed"
exit $fail
