#!/usr/bin/env bash
# coral-sim restart WITH CONNECTORS ON LINES (issue 6, item 4 of the connector robustness work):
# templates/seed_spar_coupled.yaml (spar, 9 FE mooring lines, 8 FE risers on hydro-pneumatic
# tensioners, 8 stick-slip keel guides), 1000-year sea, short run (ramp 4 s, 16 s in total).
# A run killed after its first checkpoint and continued with --restart must give timeseries.csv
# and statistics.csv byte-identical to the uninterrupted 16 s run: the checkpoint
# holds the friction regimes and anchors of the keel guides, the tensioners' lagged friction sign,
# the connectors' channel values, the riser nodes held by connectors and the lines' full state.
# The run must also switch at least one keel guide between stick and slip, so that the regime
# state is exercised.
source "$(dirname "$0")/../support/cli_lib.sh"
case="$src/templates/seed_spar_coupled.yaml"
common=(--no-plots -q --set analysis.time.sea_state=1000yr --set analysis.time.ramp=4
        --set analysis.simulation.checkpoint_interval=4)

"$bin/coral-sim" "$case" -o "$tmp/full" "${common[@]}" --set analysis.time.duration=16 > "$tmp/full.log" 2>&1
rc=$?
check "uninterrupted run exit code 0 (got $rc)" test $rc -eq 0
[ $rc -ne 0 ] && cat "$tmp/full.log"

# killed after its first checkpoint (t = 4 s) and continued with --restart, the SAME duration: the
# storm's load records (wind, second-order forces) are synthesised over the run's duration, so a run
# stopped by a shorter duration has different last-step loads and cannot be compared bit for bit
kill_after_checkpoint "$tmp/kill" "$tmp/kill.log" \
  "$bin/coral-sim" "$case" -o "$tmp/kill" "${common[@]}" --set analysis.time.duration=16
check "killed run left a checkpoint" test -s "$tmp/kill/checkpoint.bin"
"$bin/coral-sim" "$case" -o "$tmp/kill" "${common[@]}" --set analysis.time.duration=16 \
  --restart "$tmp/kill/checkpoint.bin" > "$tmp/kill2.log" 2>&1
rc=$?
check "restart: exit code 0 (got $rc)" test $rc -eq 0
[ $rc -ne 0 ] && cat "$tmp/kill2.log"
grep -o "restarted from .* s" "$tmp/kill2.log" | sed 's/.*at t/  restarted at t/'
check "restart log has no warning about connector states" bash -c "! grep -q 'connector internal states' '$tmp/kill2.log'"
check "killed + restarted timeseries.csv identical to the uninterrupted one" \
  cmp -s "$tmp/full/timeseries.csv" "$tmp/kill/timeseries.csv"
check "killed + restarted statistics.csv identical" cmp -s "$tmp/full/statistics.csv" "$tmp/kill/statistics.csv"

# regime switches happened: some *_keel.stuck column holds both 0 and 1
switches=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i ~ /_keel\.stuck/) col[i] = 1; next }
  { for (i in col) seen[i, $i] = 1 }
  END { n = 0; for (i in col) if (seen[i, 0] && seen[i, 1]) ++n; print n }' "$tmp/full/timeseries.csv")
echo "  keel guides that switched between stick and slip: $switches of 8"
check "at least one keel guide switched between stick and slip" test "${switches:-0}" -ge 1

[ $fail -eq 0 ] && echo "coral_sim_restart_connectors: all passed"
exit $fail
