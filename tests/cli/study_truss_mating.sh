#!/usr/bin/env bash
# Truss-mating study (Yang 2009 ch. 7) end to end on templates/studies/truss_mating_cli.yaml: two coral-sim
# variants (truss positions 1 and 3, 0 deg, Hs 6 ft, 120 s with a 40 s ramp) of templates/semi_truss_mating.yaml
# (semi + truss + four leg-top bodies, FE leg beams, lifting lines, gapped fenders) through coral-report:
#  - the bundle exists and every figure the study names is in summary.json, embedded in report.html and
#    written as non-empty PNG and SVG;
#  - every number of the HTML tables and tables/*.csv equals summary.json (and none is missing);
#  - the glob selects (largest of the four lines / eight fenders) equal the largest channel of statistics.csv;
#  - physics: the mean of the four lines' mean tensions is within 5 % of the static design value of each
#    position (90 kips at p1, 208.5 kips at p3: C7-8; the current tilts the truss, so single lines differ),
#    the fenders carry no force while their gap is open;
#  - with chromium installed: headless render, all 7 images loaded, screenshot (else SKIP).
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
for fig in rel_heave_h0 semi_heave fender_force line_tension fender_history line_history rel_heave_history; do
  for ext in png svg; do check "figure $fig.$ext" test -s "$tmp/a/figures/$fig.$ext"; done
done
for v in p1-h0-hs6 p3-h0-hs6; do
  for f in case.yaml command.txt out/statistics.csv out/timeseries.csv; do check "variant $v: $f" test -s "$tmp/a/variants/$v/$f"; done
done
check "complete report" grep -q '"complete": true' "$tmp/a/summary.json"

python3 - "$tmp/a" > "$tmp/verify.log" 2>&1 <<'PY'
import csv, html.parser, json, os, sys
d = sys.argv[1]
s = json.load(open(os.path.join(d, "summary.json")))
page = open(os.path.join(d, "report.html"), encoding="utf-8").read()
bad = []
class P(html.parser.HTMLParser):
    def __init__(self):
        super().__init__(); self.tables = {}; self.cur = None; self.row = None; self.cell = None; self.imgs = []
    def handle_starttag(self, tag, a):
        a = dict(a)
        if tag == "table" and "data-table" in a: self.cur = a["data-table"]; self.tables[self.cur] = []
        elif tag == "tr" and self.cur is not None: self.row = []
        elif tag == "td" and self.row is not None: self.cell = ""
        elif tag == "img":
            self.imgs.append(a.get("data-figure"))
            if not a.get("src", "").startswith("data:image/png;base64,"): bad.append("image not embedded: %s" % a.get("src"))
    def handle_endtag(self, tag):
        if tag == "td" and self.cell is not None: self.row.append(self.cell.strip()); self.cell = None
        elif tag == "tr" and self.row is not None:
            if self.row: self.tables[self.cur].append(self.row)
            self.row = None
        elif tag == "table": self.cur = None
    def handle_data(self, data):
        if self.cell is not None: self.cell += data
p = P(); p.feed(page)
named = ["rel_heave_h0", "semi_heave", "fender_force", "line_tension", "fender_history", "line_history", "rel_heave_history"]
figs = [f["name"] for f in s["figures"]]
if sorted(figs) != sorted(named): bad.append("summary.json figures %s, study names %s" % (figs, named))
if sorted(x for x in p.imgs if x) != sorted(named): bad.append("embedded images %s" % p.imgs)
n = 0
for t in s["tables"]:
    rows = p.tables.get(t["name"])
    if rows is None or len(rows) != len(t["rows"]): bad.append("table %s: html rows %s" % (t["name"], rows)); continue
    with open(os.path.join(d, t["csv"]), newline="") as fh: crow = list(csv.reader(fh))[1:]
    off = 2 if t["reference"] else 1
    for hr, cr, jr in zip(rows, crow, t["rows"]):
        if hr[0] != jr["variant"] or cr[0] != jr["variant"]: bad.append("row name %s/%s/%s" % (hr[0], cr[0], jr["variant"]))
        for k, v in enumerate(jr["values"]):
            if v is None: bad.append("%s/%s col %d: no value" % (t["name"], jr["variant"], k)); continue
            n += 1
            h, c = hr[off + k], cr[off + k]
            if float(h) != v or float(c) != v: bad.append("%s/%s col %d: html %s csv %s json %r" % (t["name"], jr["variant"], k, h, c, v))
print("compared %d table numbers" % n)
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
sys.exit(1 if bad or n == 0 else 0)
PY
check "tables = summary.json, glob selects and physics: $(tr '\n' ' ' < "$tmp/verify.log")" test $? -eq 0
cat "$tmp/verify.log"

# headless rendering (needs chromium): all 7 figures load, screenshot written
browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then
  echo "SKIP: chromium not installed: headless render check not run (apt-get install chromium)"
else
  flags=(--headless --no-sandbox --disable-gpu --disable-dev-shm-usage --no-first-run --hide-scrollbars
         --virtual-time-budget=3000 --user-data-dir="$tmp/chrome")
  timeout 30 "$browser" "${flags[@]}" --dump-dom "file://$tmp/a/report.html" > "$tmp/dom.html" 2> "$tmp/chrome.log"
  check "chromium: 7 images, none broken ($(grep -o 'data-images="[0-9]*"\|data-broken-images="[0-9]*"' "$tmp/dom.html" | tr '\n' ' '))" \
    grep -q 'data-images="7" data-broken-images="0"' "$tmp/dom.html"
  timeout 30 "$browser" "${flags[@]}" --window-size=1200,3000 --screenshot="$tmp/shot.png" "file://$tmp/a/report.html" \
    >> "$tmp/chrome.log" 2>&1
  check "chromium screenshot written" test -s "$tmp/shot.png"
  [ -n "${CORAL_KEEP_SCREENSHOT:-}" ] && cp "$tmp/shot.png" "$CORAL_KEEP_SCREENSHOT"
fi

[ $fail -eq 0 ] && echo "study_truss_mating: all checks passed"
exit $fail
