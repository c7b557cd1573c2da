#!/usr/bin/env bash
# coral-report on the tensioner study at 80 s storms (templates/studies/tensioner_test.yaml: the variants of
# tensioner_demo.yaml, linear vs nonlinear hydro-pneumatic tensioner on the coupled seed spar: coral-static
# heave curves, coral-decay free decays, coral-sim storms 10/100/1000-year; 20 s ramp, dt 0.25 s, 50 wave
# components, decay records of one to three cycles), run with -j 2:
#  - the test study is tensioner_demo.yaml but for the durations (variants, quantities, tables, figures);
#  - exit code 0, complete report, the bundle files, every variant's outputs;
#  - tests/support/report_check.py: every figure the study names is drawn (PNG + SVG, title, axis labels
#    with units) and embedded in the self-contained report.html; every number of every HTML table and
#    tables/*.csv equals summary.json, none missing; headless chromium renders every image and takes a
#    screenshot (SKIP without chromium);
#  - physics the study exists for (robust to the short records): the linear spring has the nonlinear
#    tensioner's small-stroke stiffness, so their heave and pitch decay periods agree within 2 %; in the
#    static heave test the hull rises under an upward force and sinks under a downward one, the nonlinear
#    tensioner holds its stroke inside the 12.5 ft (3.81 m) limits at +-50 MN while the linear spring goes
#    past the down-stroke limit; in the storms the heave std grows with the return period, both models see
#    the same sea (mean surge within 5 %), the riser top tension exceeds its 5,248.9 kN pretension by 2 % in
#    the 100- and 1000-year storms and the nonlinear stroke stays within the limits.
# Wall time of the study and of the whole test are printed.
source "$(dirname "$0")/../support/cli_lib.sh"
t0=$(date +%s.%N)
for t in coral-report coral-sim coral-decay coral-static; do
  [ -x "$bin/$t" ] || { echo "FAIL: $bin/$t is not built"; exit 1; }
done
sed "s#^base_case: ../seed_spar_coupled.yaml#base_case: $src/templates/seed_spar_coupled.yaml#" \
  "$src/templates/studies/tensioner_test.yaml" > "$tmp/study.yaml"
grep -q "^base_case: $src/templates/seed_spar_coupled.yaml" "$tmp/study.yaml" || { echo "FAIL: base_case not found"; exit 1; }

# the test study is the demo study but for the durations: same variants (decay tests aside), quantities,
# tables and figures (PyYAML; without it the comparison is skipped)
python3 - "$src/templates/studies" > "$tmp/step.log" 2>&1 <<'PY'
import os, sys
try:
    import yaml
except ImportError:
    print("SKIP: no PyYAML"); sys.exit(0)
d = sys.argv[1]
demo, test = (yaml.safe_load(open(os.path.join(d, f))) for f in ("tensioner_demo.yaml", "tensioner_test.yaml"))
for s in (demo, test):
    for v in s["variants"]: (v.get("set") or {}).pop("analysis.decay.tests", None)
bad = [k for k in ("tool", "base_case", "variants", "quantities", "tables", "figures") if demo.get(k) != test.get(k)]
print("differs from tensioner_demo.yaml in: %s" % bad if bad else "same variants, quantities, tables, figures as tensioner_demo.yaml")
sys.exit(1 if bad else 0)
PY
rc=$?
check "tensioner_test.yaml in step with tensioner_demo.yaml: $(cat "$tmp/step.log")" test $rc -eq 0

TIMEFORMAT="%U %S"
{ time { "$bin/coral-report" "$tmp/study.yaml" -o "$tmp/r" -j 2 > "$tmp/run.log" 2>&1; echo $? > "$tmp/rc.txt"; }; } 2> "$tmp/time.txt"
rc=$(cat "$tmp/rc.txt")
echo "study wall time: $(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }') s, CPU (user + sys, all tools):" \
  "$(awk '{ printf "%.1f", $1 + $2 }' "$tmp/time.txt") s"
check "coral-report exit code $rc (expected 0); log: $(tail -3 "$tmp/run.log" | tr '\n' ' ')" test "$rc" -eq 0
check "complete report" grep -q '"complete": true' "$tmp/r/summary.json"
for f in report.html report.md summary.json study.yaml tables/heave_test.csv tables/decay.csv tables/storms.csv; do
  check "bundle file $f" test -s "$tmp/r/$f"
done
for m in linear nonlinear; do
  check "heave-$m: heave_curve.csv" test -s "$tmp/r/variants/heave-$m/out/heave_curve.csv"
  check "decay-$m: natural_periods.csv" test -s "$tmp/r/variants/decay-$m/out/natural_periods.csv"
  for h in 10yr 100yr 1000yr; do
    for f in statistics.csv timeseries.csv spectra.csv; do check "storm-$m-$h: $f" test -s "$tmp/r/variants/storm-$m-$h/out/$f"; done
  done
done

# figures named = drawn (titles, axis labels with units), tables = csv = summary.json (3 tables of 2 + 2 + 6
# variants x 4 + 5 + 12 quantities, each value and its difference to the reference: 180 numbers), headless
# chromium render and screenshot
report_check "$tmp/r" --study "$tmp/study.yaml" --numbers 180 --chromium --window 1200x3000

python3 - "$tmp/r" > "$tmp/physics.log" 2>&1 <<'PY'
import json, os, sys
d = sys.argv[1]
s = json.load(open(os.path.join(d, "summary.json")))
q = {v["name"]: v["quantities"] for v in s["variants"]}
bad = []
def expect(ok, what):
    print(("ok: " if ok else "FAIL: ") + what)
    if not ok: bad.append(what)
limit = 3.81  # [m] 12.5 ft stroke limits (table 4.3)
for dof in ("heave", "pitch"):
    a, b = q["decay-linear"]["tn_" + dof], q["decay-nonlinear"]["tn_" + dof]
    expect(abs(b / a - 1) < 0.02, "decay %s period linear %.3f s vs nonlinear %.3f s within 2 %% (same small-stroke stiffness)" % (dof, a, b))
for m in ("linear", "nonlinear"):
    h = q["heave-" + m]
    expect(h["heave_m20"] < 0 < h["heave_p20"], "heave-%s: heave %.3f m at -20 MN, %.3f m at +20 MN" % (m, h["heave_m20"], h["heave_p20"]))
n, l = q["heave-nonlinear"], q["heave-linear"]
expect(max(abs(n["stroke_m50"]), abs(n["stroke_p50"])) <= limit + 0.05,
       "nonlinear stroke at -/+50 MN %.3f / %.3f m within the %.2f m limits (stopper)" % (n["stroke_m50"], n["stroke_p50"], limit))
expect(abs(l["stroke_m50"]) > limit, "linear stroke at -50 MN %.3f m past the %.2f m limit (no stopper)" % (l["stroke_m50"], limit))
for m in ("linear", "nonlinear"):
    sd = [q["storm-%s-%s" % (m, h)]["heave_std"] for h in ("10yr", "100yr", "1000yr")]
    expect(sd[0] < sd[1] < sd[2], "storm-%s: heave std %.3f < %.3f < %.3f m (10/100/1000 yr)" % ((m,) + tuple(sd)))
for h in ("10yr", "100yr", "1000yr"):
    a, b = q["storm-linear-" + h], q["storm-nonlinear-" + h]
    expect(abs(b["surge_mean"] / a["surge_mean"] - 1) < 0.05,
           "%s: mean surge linear %.2f m vs nonlinear %.2f m within 5 %% (same sea)" % (h, a["surge_mean"], b["surge_mean"]))
    for m, v in (("linear", a), ("nonlinear", b)):
        if h != "10yr":  # the 10-year sea barely moves the stroke: its maximum is the pretension itself
            expect(v["riser_tension_max"] > 1.02 * 5248.9,
                   "storm-%s-%s: riser top tension max %.0f kN > 1.02 x 5,248.9 kN pretension" % (m, h, v["riser_tension_max"]))
    expect(b["stroke_max"] <= limit + 0.05 and b["stroke_min"] >= -limit - 0.05,
           "storm-nonlinear-%s: stroke %.3f .. %.3f m within the limits" % (h, b["stroke_min"], b["stroke_max"]))
sys.exit(1 if bad else 0)
PY
rc=$?
check "physics checks: $(tr '\n' ';' < "$tmp/physics.log")" test $rc -eq 0
echo "test wall time: $(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }') s"
[ $fail -eq 0 ] && echo "study_tensioner: all checks passed"
exit $fail
