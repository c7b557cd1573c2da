#!/usr/bin/env bash
# coral-irf on the barge template: exit code, output files, irf.csv header and numbers, summary
# keys, state-space export readable; bad options exit 1 and leave no complete-looking result.
source "$(dirname "$0")/../support/cli_lib.sh"
irf="$bin/coral-irf"
[ -x "$irf" ] || { echo "FAIL: $irf is not built"; exit 1; }
"$irf" --help > "$tmp/help" 2>&1
check "--help exits 0 and lists --tail" grep -q -- "--tail" "$tmp/help"
out="$tmp/barge"
"$irf" "$src/templates/barge_irf.yaml" -o "$out" -q --state-space auto --no-plots > "$tmp/log" 2>&1
rc=$?
if [ $rc -ne 0 ]; then echo "FAIL: coral-irf exit code $rc (expected 0)"; cat "$tmp/log"; exit 1; fi
for f in irf.csv a_inf.csv summary.json state_space.ss; do check "$f exists" test -s "$out/$f"; done
check "irf.csv header starts with time_s,K_barge.surge_barge.surge" grep -q '^time_s,K_barge.surge_barge.surge,' <(head -1 "$out/irf.csv")
check "irf.csv has the heave column" grep -q 'K_barge.heave_barge.heave' <(head -1 "$out/irf.csv")
check "irf.csv has no sway-heave column (not in the data)" bash -c "! head -1 '$out/irf.csv' | grep -q 'K_barge.sway_barge.heave'"
rows=$(($(wc -l < "$out/irf.csv") - 1))
check "irf.csv has > 100 time rows (got $rows)" test "$rows" -gt 100
check "no NaN in irf.csv" bash -c "! grep -qi nan '$out/irf.csv'"
check "summary has kernel_length_s and kk_error" bash -c "grep -q kernel_length_s '$out/summary.json' && grep -q kk_error '$out/summary.json'"
check "state_space.ss has the SS_Fitting layout" bash -c "sed -n 2p '$out/state_space.ss' | grep -q 'Enabled DoFs'"
# heave A(inf): Ogilvie within 2 % of the PER = 0 row
mm=$(awk -F, '$1=="barge.heave" && $2=="barge.heave" {print $5}' "$out/a_inf.csv")
check "heave A(inf) mismatch < 0.02 (got $mm)" awk -v m="$mm" 'BEGIN{exit !(m != "" && m < 0.02)}'
# bad options: exit 1, no result files
"$irf" "$src/templates/barge_irf.yaml" -o "$tmp/bad" --tail wiggly > "$tmp/log" 2>&1
check "bad --tail exits 1 (got $?)" test $? -eq 1
"$irf" "$src/templates/barge_irf.yaml" -o "$tmp/bad" --dt -1 > "$tmp/log" 2>&1
check "bad --dt exits 1" test $? -eq 1
check "no irf.csv after a failed run" test ! -e "$tmp/bad/irf.csv"
[ $fail -eq 0 ] && echo "coral_irf: all passed"
exit $fail
