#!/usr/bin/env bash
# coral-report on the derrick study at 6 s storms (templates/studies/derrick_test.yaml: the storm
# variants of derrick.yaml, no decay variant), the derrick section included:
#  - the bundle exists; tests/support/report_check.py: every figure of summary.json (generic and derrick
#    section) has a non-empty PNG and SVG, a title and axis labels with units and is embedded in report.html
#    (self-contained); every number of every generic table and of every derrick-section table in
#    report.html and in tables/*.csv equals the one in summary.json, flagged cells are < 1;
#  - the section has its tables (accelerations per storm with both API-4F period choices, bands,
#    breakdown per body, safety factors per body and storm with Yang's rows) and its figures
#    (breakdown fx..my, accelerations, safety factors); flagged cells are exactly those < 1;
#  - section numbers equal derrick.json of the variant they come from (spot checks);
#  - with chromium installed (report_check.py): headless render, every image loaded (else SKIP).
source "$(dirname "$0")/../support/cli_lib.sh"
for t in coral-report coral-sim; do [ -x "$bin/$t" ] || { echo "FAIL: $bin/$t is not built"; exit 1; }; done

# the shipped test study and the reference values beside it, base case made absolute
sed "s#^base_case: ../tlp_derrick.yaml#base_case: $src/templates/tlp_derrick.yaml#" \
  "$src/templates/studies/derrick_test.yaml" > "$tmp/study.yaml"
grep -q "^base_case: $src/templates/tlp_derrick.yaml" "$tmp/study.yaml" || { echo "FAIL: base_case not found"; exit 1; }
cp "$src/templates/studies/derrick_reference.json" "$tmp/"

"$bin/coral-report" "$tmp/study.yaml" -o "$tmp/r" -j 2 > "$tmp/run.log" 2>&1
rc=$?
check "coral-report exit code $rc (expected 0); log: $(tail -3 "$tmp/run.log")" test $rc -eq 0
for f in report.html report.md summary.json tables/accelerations.csv tables/footings.csv \
         tables/derrick_acc_100yr.csv tables/derrick_bands.csv tables/derrick_breakdown_derrick.csv \
         tables/derrick_sf_substructure_1000yr.csv figures/derrick_breakdown_fx.png figures/derrick_breakdown_my.svg \
         figures/derrick_acc.png figures/derrick_sf_derrick.png figures/uplift_1000yr.png; do
  check "bundle file $f" test -s "$tmp/r/$f"
done

# generic and derrick-section tables: html = csv = summary.json (texts too; flagged cells < 1), every figure
# embedded, titled, axes labelled with units; headless chromium (every image loaded): tests/support/report_check.py
report_check "$tmp/r" --study "$tmp/study.yaml" --chromium --window 1200x3000

python3 - "$tmp/r" "$src/tests/support" <<'PY'
import json, os, sys
d = sys.argv[1]
sys.path.insert(0, sys.argv[2])
from report_check import parse_report
s = json.load(open(os.path.join(d, "summary.json")))
p = parse_report(open(os.path.join(d, "report.html"), encoding="utf-8").read())
bad = []
sec = s.get("sections", {}).get("derrick")
if not sec: bad.append("summary.json has no sections.derrick"); sec = {"tables": [], "figures": [], "problems": []}
m = sum(1 for t in sec["tables"] for r in t["rows"] for v in r if not isinstance(v, str))
# safety-factor columns: a cell is flagged (data-below-one) exactly when its SF is < 1
for t in sec["tables"]:
    if not t["name"].startswith("derrick_sf_") or t["name"] not in p.tables: continue
    hd = t["header"]
    for jr, hr in zip(t["rows"], p.tables[t["name"]]):
        for k, v in enumerate(jr):
            if "SF" in hd[k] and not isinstance(v, str) and (v < 1) != hr[k][1]:
                bad.append("%s: SF %s flag %s" % (t["name"], v, hr[k][1]))
flagged = sum(1 for t in sec["tables"] if t["name"] in p.tables for r in p.tables[t["name"]] for c in r if c[1])
print("derrick section: %d tables, %d numbers, %d flagged cells" % (len(sec["tables"]), m, flagged))
names = [t["name"] for t in sec["tables"]]
want = ["derrick_acc_10yr", "derrick_acc_100yr", "derrick_acc_1000yr", "derrick_bands", "derrick_breakdown_derrick",
        "derrick_breakdown_substructure"] + ["derrick_sf_%s_%s" % (b, x) for b in ("derrick", "substructure") for x in ("10yr", "100yr", "1000yr")]
if names != want: bad.append("section tables %s, expected %s" % (names, want))
wantf = ["derrick_breakdown_" + q for q in ("fx", "fy", "fz", "mx", "my")] + ["derrick_acc", "derrick_sf_derrick", "derrick_sf_substructure"]
if sec["figures"] != wantf: bad.append("section figures %s, expected %s" % (sec["figures"], wantf))
if sec["problems"]: bad.append("section problems: %s" % sec["problems"])
if m < 300: bad.append("only %d section numbers" % m)
# spot checks against the variant's derrick.json
dj = json.load(open(os.path.join(d, "variants", "storm-100yr", "out", "derrick.json")))
acc = {a["point"]: a for a in dj["accelerations"]}
t = {x["name"]: x for x in sec["tables"]}
row = t["derrick_acc_100yr"]["rows"]
def g(v, digits): return float("%.*g" % (digits, v))
checks = [(row[0][5], g(acc["up_cg"]["coupled_horizontal_m_s2"], 4), "coupled up-CG"),
          (row[1][3], g(acc["sub_cg"]["revised_horizontal_m_s2"], 4), "revised sub-CG"),
          (row[5][1], g(acc["sub_cg"]["api4f_wave_period"]["period_theta_s"], 4), "API-4F wave pitch period"),
          (row[7][1], g(dj["hull_motion"]["natural_period_pitch_s"], 4), "API-4F natural pitch period"),
          (row[8][5], g(acc["up_cg"]["api4f_natural_period"]["horizontal_with_surge_m_s2"], 4), "API-4F+surge natural up-CG"),
          (row[0][6], 1.201, "Yang coupled up-CG 100yr")]
sfrow = t["derrick_sf_derrick_100yr"]["rows"]
bc = [c for c in dj["bodies"][0]["bolt_checks"] if abs(c["pretension_N"] - 1000.8e3) < 1 and abs(c["friction"] - 0.1) < 1e-9][0]
checks += [(sfrow[6][6], g(bc["slip_sf"], 3), "slip SF T0 1000.8 mu 0.1"), (sfrow[7][6], 3.5, "Yang slip SF T0 1000.8 mu 0.1"),
           (sfrow[7][10], 0.6, "Yang tensile SF 1000.8 (100yr)")]
for got, want_, what in checks:
    if got != want_: bad.append("%s: section %r vs %r" % (what, got, want_))
bd = t["derrick_breakdown_substructure"]["rows"]
bm = dj["bodies"][1]["maxima_N_Nm"]["m_overturning"]
r = [x for x in bd if x[0] == "100yr" and x[1].startswith("|(Mx")][0]
if r[5] != g(bm["total"] / 1e3, 4) or r[6] != g(bm["sum_of_maxima"] / 1e3, 4): bad.append("breakdown row %s vs %s" % (r, bm))
for b in bad: print("FAIL: " + b)
sys.exit(1 if bad else 0)
PY
check "derrick section content and spot checks" test $? -eq 0

[ $fail -eq 0 ] && echo "study_derrick: all checks passed"
exit $fail
