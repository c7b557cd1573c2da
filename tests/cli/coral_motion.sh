#!/usr/bin/env bash
# coral-motion on the MoorDyn chain template: (1) fairlead held still (zero harmonic amplitude) keeps the
# static tension; (2) MoorDyn's ZZP1_A1 heave record: exit 0, all outputs, top-tension peak-to-peak over
# t in [0, 20] s within 15 % of the reference history's (476.6 kN); (3) bad --motion: exit 1, no outputs.
source "$(dirname "$0")/../support/cli_lib.sh"
data="${CORAL_SHARED_DATA:?}"
tool="$bin/coral-motion"
[ -x "$tool" ] || { echo "FAIL: $tool is not built"; exit 1; }
case="$src/templates/moordyn_chain_static.yaml"
num() { grep -o "\"$1\": *[-0-9.e+]*" "$2" | head -1 | awk -F: '{print $2}'; }

"$tool" "$case" -o "$tmp/still" --motion harmonic:0,0,10 --duration 60 --dt 0.5 -q > "$tmp/still.log" 2>&1
rc=$?
check "held still: exit code $rc (expected 0)" test $rc -eq 0
p2p=$(num peak_to_peak_N "$tmp/still/summary.json")
st=$(num static_N "$tmp/still/summary.json")
check "held still: top peak-to-peak ${p2p:-?} N below 1e-6 of static ${st:-?} N" \
  awk -v a="${p2p:-1e30}" -v b="${st:-1}" 'BEGIN { exit !(a < 1e-6 * b) }'

"$tool" "$case" -o "$tmp/zz" --motion-file "$data/mooring/moordyn_chain/QuasiStatic/ZZP1_A1.txt" \
  --axial-damping 1 -q > "$tmp/zz.log" 2>&1
rc=$?
check "ZZP1_A1: exit code $rc (expected 0)" test $rc -eq 0
for f in tensions.csv summary.json tensions.png tensions.svg; do check "ZZP1_A1: $f exists" test -s "$tmp/zz/$f"; done
check "tensions.csv header" grep -qx 'time_s,chain1_top_N,chain1_bottom_N' <(head -1 "$tmp/zz/tensions.csv")
p2p=$(num peak_to_peak_N "$tmp/zz/summary.json")
check "ZZP1_A1: top peak-to-peak ${p2p:-?} N within 15 % of 476.6 kN" within "${p2p:-0}" 476600 0.15

"$tool" "$case" -o "$tmp/bad" --motion sinus:1,2 -q > "$tmp/bad.log" 2>&1
rc=$?
check "bad --motion: exit code $rc (expected 1)" test $rc -eq 1
check "bad --motion: no result file" bash -c "! ls '$tmp/bad'/summary.json > /dev/null 2>&1"
[ $fail -eq 0 ] && echo "coral_motion: all passed"
exit $fail
