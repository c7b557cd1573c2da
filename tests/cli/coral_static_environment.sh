#!/usr/bin/env bash
# coral-static --moored --sea-state with steady wind and current (templates/moored_buoy_rao.yaml):
# equilibrium.json holds the applied mean loads per body (wind force = ½ ρ_air cs ch A V10² =
# 0.5 * 1.225 * 0.8 * 18 * 20² = 3528 N along +x within 1e-6), current drag on the hull > 0 along +x,
# the load balance closes (< 1 N) and the body drifts downstream (+x) further than in calm water.
source "$(dirname "$0")/../support/cli_lib.sh"
case_file="$src/templates/moored_buoy_rao.yaml"
tool="$bin/coral-static"
[ -x "$tool" ] || { echo "FAIL: $tool is not built"; exit 1; }
"$tool" "$case_file" --moored --sea-state storm -o "$tmp/storm" -q > "$tmp/storm.log" 2>&1
rc=$?
check "storm: exit code $rc (expected 0)" test $rc -eq 0
[ $rc -eq 0 ] || cat "$tmp/storm.log"
"$tool" "$case_file" --moored -o "$tmp/calm" -q > "$tmp/calm.log" 2>&1
check "calm: exit code $? (expected 0)" test -s "$tmp/calm/equilibrium.json"
first() {  # first number of the force_N array after key $2 in file $1
  tr -d ' \n' < "$1" | grep -o "\"$2\":{\"force_N\":\[[^]]*\]" | head -1 | sed 's/.*\[\([^,]*\),.*/\1/'; }
fw=$(first "$tmp/storm/equilibrium.json" wind)
fc=$(first "$tmp/storm/equilibrium.json" current_on_members)
echo "mean wind force ${fw:-?} N, current drag on the hull ${fc:-?} N"
check "wind force $fw N = 3528 N" awk -v f="${fw:-0}" 'BEGIN { d = f - 3528; if (d < 0) d = -d; exit !(d < 1e-6 * 3528) }'
check "current drag $fc N > 0" awk -v f="${fc:-0}" 'BEGIN { exit !(f > 0) }'
res=$(tr -d ' \n' < "$tmp/storm/equilibrium.json" | grep -o '"residual":{"force_N":\[[^]]*\]' | head -1 | sed 's/.*\[\(.*\)\]/\1/')
check "load balance residual $res below 1 N" awk -v r="$res" 'BEGIN { n = split(r, a, ","); m = 0;
  for (i = 1; i <= n; ++i) { v = a[i] < 0 ? -a[i] : a[i]; if (v > m) m = v }; exit !(n == 3 && m < 1.0) }'
off() { tr -d ' \n' < "$1" | grep -o '"offset_m":\[[^]]*\]' | head -1 | sed 's/.*\[\([^,]*\),.*/\1/'; }
xs=$(off "$tmp/storm/equilibrium.json"); xc=$(off "$tmp/calm/equilibrium.json")
echo "surge offset: calm ${xc:-?} m, storm ${xs:-?} m"
check "storm offset $xs m > calm offset $xc m + 0.1 m" awk -v s="${xs:-0}" -v c="${xc:-0}" 'BEGIN { exit !(s > c + 0.1) }'
[ $fail -eq 0 ] && echo "coral_static_environment: all passed"
exit $fail
