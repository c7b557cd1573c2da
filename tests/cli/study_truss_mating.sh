#!/usr/bin/env bash
# Truss-mating study (Yang 2009 ch. 7) end to end on templates/studies/truss_mating_cli.yaml: two coral-sim
# variants (truss positions 1 and 3, 0 deg, Hs 6 ft, 120 s with a 40 s ramp) of templates/semi_truss_mating.yaml
# (semi + truss + four leg-top bodies, FE leg beams, lifting lines, gapped fenders) through coral-report:
#  - the bundle exists; tests/support/report_check.py: every figure the study names is in summary.json,
#    embedded in report.html and written as non-empty PNG and SVG, titled, axes labelled with units;
#    every number of the HTML tables and tables/*.csv equals summary.json (and none is missing);
#  - the glob selects (largest of the four lines / eight fenders) equal the largest channel of statistics.csv;
#  - physics: the mean of the four lines' mean tensions is within 5 % of the static design value of each
#    position (90 kips at p1, 208.5 kips at p3: C7-8; the current tilts the truss, so single lines differ),
#    the fenders carry no force while their gap is open;
#  - with chromium installed (report_check.py): headless render, all 7 images loaded, screenshot (else SKIP).
source "$(dirname "$0")/../support/cli_lib.sh"
tool="$bin/coral-report"
[ -x "$tool" ] || { echo "FAIL: $tool is not built"; exit 1; }
[ -x "$bin/coral-sim" ] || { echo "FAIL: $bin/coral-sim is not built"; exit 1; }

# the shipped study, its base case made absolute (the study is copied to $tmp); the data paths in the
# --set overrides are relative to the base case's folder (templates/) and stay as they are
sed "s#^base_case: ../semi_truss_mating.yaml#base_case: $src/templates/semi_truss_mating.yaml#" \
  "$src/templates/studies/truss_mating_cli.yaml" > "$tmp/study.yaml"
grep -q "^base_case: $src/templates/semi_truss_mating.yaml" "$tmp/study.yaml" || { echo "FAIL: base_case not found"; exit 1; }

start=$(date +%s)
"$tool" "$tmp/study.yaml" -o "$tmp/a" -j 2 > "$tmp/run.log" 2>&1
rc=$?
check "coral-report exit code $rc (expected 0); log: $(tail -3 "$tmp/run.log" | tr '\n' ' ')" test $rc -eq 0
echo "study wall time: $(( $(date +%s) - start )) s"
for f in report.html report.md summary.json tables/motions.csv tables/loads.csv; do
  check "bundle file $f" test -s "$tmp/a/$f"
done
for v in p1-h0-hs6 p3-h0-hs6; do
  for f in case.yaml command.txt out/statistics.csv out/timeseries.csv; do check "variant $v: $f" test -s "$tmp/a/variants/$v/$f"; done
done
check "complete report" grep -q '"complete": true' "$tmp/a/summary.json"

# figures named = drawn (titles, axis labels with units), html/csv/summary.json numbers, headless chromium
# render of all 7 images and screenshot: tests/support/report_check.py
report_check "$tmp/a" --study "$tmp/study.yaml" --chromium --window 1200x3000

python3 - "$tmp/a" > "$tmp/verify.log" 2>&1 <<'PY'
import csv, json, os, sys
d = sys.argv[1]
s = json.load(open(os.path.join(d, "summary.json")))
bad = []
# glob selects against statistics.csv, and the physics checks
q = {v["name"]: v["quantities"] for v in s["variants"]}
kips = 2.248089e-4
for name, design in (("p1-h0-hs6", 90.0), ("p3-h0-hs6", 208.54)):
    rows = list(csv.DictReader(open(os.path.join(d, "variants", name, "out", "statistics.csv"))))
    st = {r["channel"]: r for r in rows}
    tmax = max(float(st["lift%d.tension" % i]["max"]) for i in range(1, 5)) * kips
    fmax = max(float(r["max"]) for r in rows if r["channel"].startswith("fender") and r["channel"].endswith(".normal_force")) * kips
    for qn, exp in (("line_t_max", tmax), ("fender_max", fmax)):
        if abs(q[name][qn] - exp) > 1e-3 * max(1.0, abs(exp)): bad.append("%s %s: summary %r, statistics.csv %r" % (name, qn, q[name][qn], exp))
    tm = sum(float(st["lift%d.tension" % i]["mean"]) for i in range(1, 5)) / 4 * kips
    if abs(tm - design) > 0.05 * design: bad.append("%s: mean line tension %.1f kips, design %.1f kips (5 %%)" % (name, tm, design))
    slack = max(float(st["lift%d.slack" % i]["mean"]) for i in range(1, 5))
    print("%s: mean line tension %.2f kips (design %.2f), Tmax %.2f kips, Fmax %.2f kips, largest slack fraction %.3f"
          % (name, tm, design, tmax, fmax, slack))
    ts = list(csv.DictReader(open(os.path.join(d, "variants", name, "out", "timeseries.csv"))))
    for r in ts:
        for f in ("fender1x", "fender2x"):
            if float(r[f + ".deflection"]) < 0 and float(r[f + ".normal_force"]) != 0:
                bad.append("%s t=%s: %s force %s with the gap open" % (name, r["time"], f, r[f + ".normal_force"])); break
for b in bad: print("FAIL: " + b)
sys.exit(1 if bad else 0)
PY
rc=$?
check "glob selects and physics: $(tr '\n' ' ' < "$tmp/verify.log")" test $rc -eq 0
cat "$tmp/verify.log"

[ $fail -eq 0 ] && echo "study_truss_mating: all checks passed"
exit $fail
