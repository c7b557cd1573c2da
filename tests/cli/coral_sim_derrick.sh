#!/usr/bin/env bash
# coral-sim derrick tie-down (templates/tlp_derrick.yaml, analysis.derrick): the template runs (short),
# writes derrick_loads.csv and derrick.json; per dry body the total load equals minus the sum of its
# footing reactions at every output step (Newton's law of the body; the substructure entry carries
# the derrick, so its own footings carry both), the breakdown adds up, the coupled acceleration
# does not exceed the "API revised" sum, and every pretension x friction pair has a check.
source "$(dirname "$0")/../support/cli_lib.sh"
out="$tmp/derrick"
"$bin/coral-sim" "$src/templates/tlp_derrick.yaml" -o "$out" -q --set analysis.time.duration=15 > "$tmp/run.log" 2>&1
rc=$?
check "template exit code 0 (got $rc)" test $rc -eq 0
[ $rc -ne 0 ] && { cat "$tmp/run.log"; exit 1; }
for f in derrick_loads.csv derrick.json timeseries.csv; do check "$f written" test -s "$out/$f"; done
python3 - "$out" <<'PY'
import csv, json, math, sys
out = sys.argv[1]
ts = list(csv.DictReader(open(out + "/timeseries.csv")))
dl = list(csv.DictReader(open(out + "/derrick_loads.csv")))
ok = True
if len(ts) != len(dl):
    print("FAIL: derrick_loads.csv has %d rows, timeseries.csv %d" % (len(dl), len(ts))); sys.exit(1)
# Newton: total = -(sum of the footing reactions). The derrick's reactions are in the substructure axes,
# which differ from the deck frame by the rotation of the soft substructure footings (about 1e-3 rad in
# the 100-year sea): the weight projected through it gives up to ~1e-3 of the weight; tolerance 3e-3.
# The substructure's reactions are in the hull axes (exact: ~1e-9).
for body, feet, w in (("derrick", "up_foot", 249.48e3 * 9.80665), ("substructure", "sub_foot", 929.88e3 * 9.80665)):
    worst = 0.0; worst_sum = 0.0
    for a, b in zip(ts, dl):
        for q in ("x", "y", "z"):
            r = sum(float(a["%s_%s.f%s" % (feet, t, q)]) for t in ("pp", "mp", "mm", "pm"))
            tot = float(b["%s.total.f%s_N" % (body, q)])
            worst = max(worst, abs(tot + r) / w)
            parts = sum(float(b["%s.%s.f%s_N" % (body, c, q)]) for c in ("inertia", "gravity", "wind"))
            worst_sum = max(worst_sum, abs(parts - tot) / w)
    tol = 3e-3 if body == "derrick" else 1e-6
    print("%s: worst |total + sum of reactions| / weight = %.2e (tolerance %.0e); breakdown sum %.1e" % (body, worst, tol, worst_sum))
    if not (worst < tol and worst_sum < 1e-9): ok = False; print("FAIL: %s force balance" % body)
j = json.load(open(out + "/derrick.json"))
for p in j["accelerations"]:
    if p["coupled_horizontal_m_s2"] > p["revised_horizontal_m_s2"] * (1 + 1e-9):
        ok = False; print("FAIL: %s coupled %.4f > revised %.4f" % (p["point"], p["coupled_horizontal_m_s2"], p["revised_horizontal_m_s2"]))
for b in j["bodies"]:
    n = len(b["bolt_checks"])
    if n != 12: ok = False; print("FAIL: %s has %d bolt checks (expected 4 x 3)" % (b["body"], n))
print("ok: derrick.json consistent" if ok else "FAIL: derrick.json")
sys.exit(0 if ok else 1)
PY
check "derrick outputs consistent" test $? -eq 0
exit $fail
