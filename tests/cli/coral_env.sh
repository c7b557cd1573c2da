#!/usr/bin/env bash
# coral-env on templates/env_storm.yaml: output files, headers, summary numbers, reproducibility,
# and the errors for a case without analysis.time and a time step that does not divide the duration.
source "$(dirname "$0")/../support/cli_lib.sh"
case_file="$src/templates/env_storm.yaml"
"$bin/coral-env" "$case_file" -o "$tmp/a" -q > "$tmp/a.log" 2>&1
rc=$?
if [ $rc -ne 0 ]; then echo "FAIL: coral-env exit code $rc (expected 0)"; cat "$tmp/a.log"; exit 1; fi
for f in waves.csv wind.csv wave_spectra.csv wind_spectra.csv summary.json waves_100yr.png wind_100yr.svg; do
  check "$f exists and is not empty" test -s "$tmp/a/$f"
done
check "waves.csv header" grep -qx 'time_s,eta_100yr,eta_100yr_npd' <(head -1 "$tmp/a/waves.csv")
check "wind.csv header" grep -qx 'time_s,wind_100yr,wind_100yr_npd' <(head -1 "$tmp/a/wind.csv")
check "wave_spectra.csv header" grep -qx 'sea_state,omega_rad_s,target,realised,lower90,upper90' <(head -1 "$tmp/a/wave_spectra.csv")
rows=$(($(wc -l < "$tmp/a/waves.csv") - 1))
check "waves.csv has duration/dt = 7200 rows (got $rows)" test "$rows" -eq 7200
check "no NaN in the records" bash -c "! grep -qi nan '$tmp/a/waves.csv' '$tmp/a/wind.csv'"
check "no temporary files left" bash -c "! ls -a '$tmp/a' | grep -q '\.tmp'"
# summary numbers: Hs realised (4 std) vs target in band within 1e-6 (record-length grid), the
# band check >= 90 %, mean wind within 2 % and the API turbulence intensity in band within 10 %
python3 - "$tmp/a/summary.json" <<'PY' || fail=1
import json, sys
j = json.load(open(sys.argv[1]))
s = {x["name"]: x for x in j["sea_states"]}
w = s["100yr"]["waves"]
errors = []
def expect(cond, msg):
    if not cond: errors.append(msg)
expect(abs(w["hs_realised_4std_m"] - w["hs_components_m"]) < 1e-6, f"Hs 4 std {w['hs_realised_4std_m']} vs components {w['hs_components_m']}")
expect(abs(w["hs_realised_4std_m"] - w["hs_target_in_band_m"]) < 0.01 * w["hs_target_in_band_m"], f"Hs {w['hs_realised_4std_m']} vs in-band target {w['hs_target_in_band_m']}")
expect(w["spectrum_check"]["fraction_inside_90"] >= 0.9, f"wave band fraction {w['spectrum_check']['fraction_inside_90']}")
expect(abs(w["tz_realised_upcrossing_s"] - w["tz_target_in_band_s"]) < 0.08 * w["tz_target_in_band_s"], f"Tz {w['tz_realised_upcrossing_s']} vs {w['tz_target_in_band_s']}")
expect(w["components"] == 659, f"components {w['components']} (expected 659 = 0.2..2.5 rad/s in steps of 2 pi / 1800 s)")
for name in ("100yr", "100yr_npd"):
    d = s[name]["wind"]
    expect(abs(d["mean_realised_m_s"] - d["mean_target_m_s"]) < 0.02 * d["mean_target_m_s"], f"{name}: mean wind {d['mean_realised_m_s']} vs {d['mean_target_m_s']}")
    ti, tb = d["turbulence_intensity_realised"], d["turbulence_intensity_target_in_band"]
    expect(abs(ti - tb) < 0.1 * tb, f"{name}: TI {ti} vs in-band target {tb}")
    expect(d["spectrum_check"]["fraction_inside_90"] >= 0.9, f"{name}: wind band fraction {d['spectrum_check']['fraction_inside_90']}")
for e in errors: print("FAIL: summary:", e)
sys.exit(1 if errors else 0)
PY
# reproducible: same seed -> identical records; another seed -> different ones
"$bin/coral-env" "$case_file" -o "$tmp/b" -q --no-plots > /dev/null 2>&1
check "same seed gives identical waves.csv" cmp -s "$tmp/a/waves.csv" "$tmp/b/waves.csv"
check "same seed gives identical wind.csv" cmp -s "$tmp/a/wind.csv" "$tmp/b/wind.csv"
"$bin/coral-env" "$case_file" -o "$tmp/c" -q --no-plots --set analysis.time.seed=2 > /dev/null 2>&1
check "another seed gives other waves" bash -c "! cmp -s '$tmp/a/waves.csv' '$tmp/c/waves.csv'"
# errors: no analysis.time (exit 1, names the key, no result files); dt not dividing the duration
sed '/^  time:/,$d' "$case_file" > "$tmp/no_time.yaml"
"$bin/coral-env" "$tmp/no_time.yaml" -o "$tmp/d" > "$tmp/d.log" 2>&1
rc=$?
check "no analysis.time: exit code 1 (got $rc)" test $rc -eq 1
check "no analysis.time: message names the key" grep -q 'analysis.time' "$tmp/d.log"
check "no analysis.time: no summary.json" test ! -e "$tmp/d/summary.json"
"$bin/coral-env" "$case_file" -o "$tmp/e" --set analysis.time.dt=0.7 > "$tmp/e.log" 2>&1
rc=$?
check "dt 0.7 s: exit code 1 (got $rc)" test $rc -eq 1
check "dt 0.7 s: message names analysis.time.dt" grep -q 'analysis.time.dt' "$tmp/e.log"
[ $fail -eq 0 ] && echo "coral_env: all passed"
exit $fail
