#!/usr/bin/env bash
# coral-sim restart WITH LINES (issue 5: "a run killed half-way can continue and gives the same
# result"): templates/sim_moored_buoy.yaml (buoy + three FE chains, irregular sea, static start).
#  1. stopped half-way (duration 24 s, past the 20 s ramp; final checkpoint) and continued with --restart to 40 s;
#  2. killed (SIGKILL) after its first interval checkpoint and continued with --restart;
# both must give timeseries.csv and statistics.csv byte-identical to the uninterrupted 40 s run.
source "$(dirname "$0")/../support/cli_lib.sh"
case="$src/templates/sim_moored_buoy.yaml"
common=(--no-plots --set analysis.simulation.checkpoint_interval=2)

# uninterrupted
"$bin/coral-sim" "$case" -o "$tmp/full" -q "${common[@]}" --set analysis.time.duration=40 > "$tmp/full.log" 2>&1
rc=$?
check "uninterrupted run exit code 0 (got $rc)" test $rc -eq 0
[ $rc -ne 0 ] && cat "$tmp/full.log"

# 1. stopped half-way, then continued
"$bin/coral-sim" "$case" -o "$tmp/stop" -q "${common[@]}" --set analysis.time.duration=24 > "$tmp/stop.log" 2>&1
check "first part (24 s)" test $? -eq 0
"$bin/coral-sim" "$case" -o "$tmp/stop" -q "${common[@]}" --set analysis.time.duration=40 \
  --restart "$tmp/stop/checkpoint.bin" > "$tmp/stop2.log" 2>&1
rc=$?
check "restart after the stop: exit code 0 (got $rc)" test $rc -eq 0
[ $rc -ne 0 ] && cat "$tmp/stop2.log"
check "stopped + restarted timeseries.csv identical to the uninterrupted one" \
  cmp -s "$tmp/full/timeseries.csv" "$tmp/stop/timeseries.csv"
check "stopped + restarted statistics.csv identical" cmp -s "$tmp/full/statistics.csv" "$tmp/stop/statistics.csv"

# 2. killed after its first checkpoint (a long run, so that it is still running), then continued to 40 s
kill_after_checkpoint "$tmp/kill" "$tmp/kill.log" \
  "$bin/coral-sim" "$case" -o "$tmp/kill" -q "${common[@]}" --set analysis.time.duration=3600

check "killed run left a checkpoint" test -s "$tmp/kill/checkpoint.bin"
check "killed run left no complete-looking timeseries.csv" test ! -e "$tmp/kill/timeseries.csv"
"$bin/coral-sim" "$case" -o "$tmp/kill" "${common[@]}" --set analysis.time.duration=40 \
  --restart "$tmp/kill/checkpoint.bin" > "$tmp/kill2.log" 2>&1
rc=$?
check "restart after the kill: exit code 0 (got $rc)" test $rc -eq 0
[ $rc -ne 0 ] && cat "$tmp/kill2.log"
grep -o "restarted from .* s" "$tmp/kill2.log" | sed 's/^/  /'
check "killed + restarted timeseries.csv identical to the uninterrupted one" \
  cmp -s "$tmp/full/timeseries.csv" "$tmp/kill/timeseries.csv"
check "killed + restarted statistics.csv identical" cmp -s "$tmp/full/statistics.csv" "$tmp/kill/statistics.csv"

[ $fail -eq 0 ] && echo "coral_sim_restart_lines: all passed"
exit $fail
