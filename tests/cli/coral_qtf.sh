#!/usr/bin/env bash
# coral-qtf on the UMaine template (full .12d/.12s only), the Newman path on a prefix with only the
# hemisphere .8/.9 files, and bad inputs (dt not dividing the duration, unknown options).
source "$(dirname "$0")/../support/cli_lib.sh"
data="${CORAL_SHARED_DATA:?}"
json() {  # json <file> <python expression on j>
  python3 -c "import json,sys; j=json.load(open('$1')); sys.exit(0 if ($2) else 1)"
}
case_file="$src/templates/umaine_qtf.yaml"

# 1. full QTF, with plots
out="$tmp/full"
"$bin/coral-qtf" "$case_file" -o "$out" -q > "$tmp/full.log" 2>&1
rc=$?
check "full QTF: exit code $rc (expected 0)" test $rc -eq 0
[ $rc -ne 0 ] && cat "$tmp/full.log"
for f in drift.csv force_spectra.csv qtf_force.csv summary.json qtf_surge_semi.png drift_semi.png \
         slow_drift_operational_semi.png sum_frequency_operational_semi.svg; do
  check "full QTF: $f exists and is not empty" test -s "$out/$f"
done
check "qtf_force.csv header" grep -qx 'time_s,semi.surge,semi.sway,semi.heave,semi.roll,semi.pitch,semi.yaw' <(head -1 "$out/qtf_force.csv")
rows=$(($(wc -l < "$out/qtf_force.csv") - 1))
check "qtf_force.csv: 1200 s / 0.5 s = 2400 samples (got $rows)" test "$rows" -eq 2400
check "drift.csv header" grep -qx 'source,heading_deg,omega_rad_s,period_s,body,dof,unit,drift' <(head -1 "$out/drift.csv")
check "force_spectra.csv has slow_drift and sum_frequency rows" bash -c "grep -q ',slow_drift,' '$out/force_spectra.csv' && grep -q ',sum_frequency,' '$out/force_spectra.csv'"
s="$out/summary.json"
check "summary: surge mean drift of 'operational' in 1e5..3e5 N" json "$s" "1e5 < j['sea_states']['operational']['bodies']['semi']['surge']['mean_drift'] < 3e5"
check "summary: slow-drift std > 0 for every sea state" json "$s" "all(v['bodies']['semi']['surge']['slow_drift_std'] > 0 for v in j['sea_states'].values())"
check "summary: FFT synthesis" json "$s" "j['realisation']['synthesis'].startswith('inverse FFT')"
check "summary: realised mean within 5 % of the spectral mean" json "$s" \
  "abs(j['realisation']['bodies']['semi']['surge']['mean'] / j['sea_states']['operational']['bodies']['semi']['surge']['mean_drift'] - 1) < 0.05"
check "no NaN in the CSVs" bash -c "! grep -qi 'nan' '$out'/*.csv"
check "no temporary files left" bash -c "! ls -a '$out' | grep -q '\.tmp'"

# 2. Newman from a prefix that has only .8 and .9 (hemisphere drift)
mkdir -p "$tmp/drift"
ln -s "$data/wamit/hemisphere_drift/sphere.8" "$tmp/drift/sphere.8"
ln -s "$data/wamit/hemisphere_drift/sphere.9" "$tmp/drift/sphere.9"
out="$tmp/newman"
"$bin/coral-qtf" "$case_file" -o "$out" -q --no-plots --set "bodies[0].hydrodynamics.wamit.path=$tmp/drift/sphere" \
  --set "environment.sea_states[0].waves={spectrum: jonswap, hs: 0.2, tp: 2.5, heading_deg: 0}" \
  --set environment.water_density=1000 > "$tmp/newman.log" 2>&1
rc=$?
check "Newman (.8/.9 only): exit code $rc (expected 0)" test $rc -eq 0
[ $rc -ne 0 ] && cat "$tmp/newman.log"
s="$out/summary.json"
check "Newman: method is the pressure file (.9 preferred over .8)" json "$s" "'.9' in j['sea_states']['operational']['method']"
check "Newman: surge mean drift > 0" json "$s" "j['sea_states']['operational']['bodies']['semi']['surge']['mean_drift'] > 0"
check "Newman: no sum-frequency force" json "$s" "j['sea_states']['operational']['bodies']['semi']['surge']['sum_frequency_std'] is None"
check "Newman: drift.csv lists momentum and pressure" bash -c "grep -q '^momentum' '$out/drift.csv' && grep -q '^pressure' '$out/drift.csv'"

# 3. bad inputs
"$bin/coral-qtf" "$case_file" -o "$tmp/bad" -q --set analysis.time.dt=0.7 > "$tmp/bad.log" 2>&1
rc=$?
check "dt not dividing the duration: exit code $rc (expected 1)" test $rc -eq 1
check "dt message names the key" grep -q 'analysis.time.dt' "$tmp/bad.log"
check "failed run leaves no summary.json" test ! -e "$tmp/bad/summary.json"
"$bin/coral-qtf" "$case_file" -o "$tmp/bad2" -q --source nonsense > "$tmp/bad2.log" 2>&1
rc=$?
check "--source nonsense: exit code $rc (expected 1)" test $rc -eq 1
exit $fail
