#!/usr/bin/env bash
# coral-report on the derrick study at 6 s storms (templates/studies/derrick_test.yaml: the storm
# variants of derrick.yaml, no decay variant), the derrick section included:
#  - the bundle exists; every figure of summary.json (generic and derrick section) has a non-empty
#    PNG and SVG and is embedded in report.html (self-contained);
#  - every number of every generic table and of every derrick-section table in report.html and in
#    tables/*.csv equals the one in summary.json;
#  - the section has its tables (accelerations per storm with both API-4F period choices, bands,
#    breakdown per body, safety factors per body and storm with Yang's rows) and its figures
#    (breakdown fx..my, accelerations, safety factors); flagged cells are exactly those < 1;
#  - section numbers equal derrick.json of the variant they come from (spot checks);
#  - with chromium installed: headless render, every image loaded (else SKIP).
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

python3 - "$tmp/r" <<'PY'
import csv, html.parser, json, math, os, sys
d = sys.argv[1]
s = json.load(open(os.path.join(d, "summary.json")))
page = open(os.path.join(d, "report.html"), encoding="utf-8").read()
bad = []
class P(html.parser.HTMLParser):
    def __init__(self):
        super().__init__(); self.tables = {}; self.cur = None; self.row = None; self.cell = None; self.imgs = []; self.ext = []
        self.flag = False
    def handle_starttag(self, tag, a):
        a = dict(a)
        if tag == "table" and "data-table" in a: self.cur = a["data-table"]; self.tables[self.cur] = []
        elif tag == "tr" and self.cur is not None: self.row = []
        elif tag == "td" and self.row is not None: self.cell = ""; self.flag = a.get("data-below-one") == "1"
        elif tag == "img":
            self.imgs.append(a.get("data-figure"))
            if not a.get("src", "").startswith("data:image/png;base64,"): self.ext.append(a.get("src"))
    def handle_endtag(self, tag):
        if tag == "td" and self.cell is not None: self.row.append((self.cell.strip(), self.flag)); self.cell = None
        elif tag == "tr" and self.row is not None:
            if self.row: self.tables[self.cur].append(self.row)
            self.row = None
        elif tag == "table": self.cur = None
    def handle_data(self, data):
        if self.cell is not None: self.cell += data
p = P(); p.feed(page)
if p.ext: bad.append("report.html not self-contained: %s" % p.ext)
figs = [f["name"] for f in s["figures"]]
if sorted(figs) != sorted(x for x in p.imgs if x): bad.append("figures %s vs images %s" % (figs, p.imgs))
for f in s["figures"]:
    for k in ("png", "svg"):
        if not os.path.getsize(os.path.join(d, f[k])): bad.append("empty " + f[k])
n = 0
# generic tables (rows = variants)
for t in s["tables"]:
    rows = p.tables.get(t["name"])
    if rows is None or len(rows) != len(t["rows"]): bad.append("table %s: html rows %s" % (t["name"], rows)); continue
    crow = list(csv.reader(open(os.path.join(d, t["csv"]), newline="")))[1:]
    off = 2 if t["reference"] else 1
    for hr, cr, jr in zip(rows, crow, t["rows"]):
        for k, v in enumerate(jr["values"]):
            h, c = hr[off + k][0], cr[off + k]
            if v is None: bad.append("%s/%s col %d: no value (html %r)" % (t["name"], jr["variant"], k, h)); continue
            n += 1
            if float(h) != v or float(c) != v: bad.append("%s/%s col %d: html %s csv %s json %r" % (t["name"], jr["variant"], k, h, c, v))
print("generic tables: %d numbers compared" % n)
# derrick section tables (rows of cells: number or text)
sec = s.get("sections", {}).get("derrick")
if not sec: bad.append("summary.json has no sections.derrick"); sec = {"tables": [], "figures": [], "problems": []}
m = 0; flagged = 0
for t in sec["tables"]:
    rows = p.tables.get(t["name"])
    crow = list(csv.reader(open(os.path.join(d, t["csv"]), newline="")))
    if crow[0] != t["header"]: bad.append("%s: csv header %s vs %s" % (t["name"], crow[0], t["header"]))
    if rows is None or len(rows) != len(t["rows"]) or len(crow) - 1 != len(t["rows"]):
        bad.append("section table %s: html %s csv %d json %d rows" % (t["name"], None if rows is None else len(rows), len(crow) - 1, len(t["rows"]))); continue
    for hr, cr, jr in zip(rows, crow[1:], t["rows"]):
        if len(hr) != len(jr) or len(cr) != len(jr): bad.append("%s: row lengths %d/%d/%d" % (t["name"], len(hr), len(cr), len(jr))); continue
        for (h, fl), c, v in zip(hr, cr, jr):
            if isinstance(v, str):
                if h != v or c != v: bad.append("%s: text html %r csv %r json %r" % (t["name"], h, c, v))
                continue
            m += 1
            if float(h) != v or float(c) != v: bad.append("%s: html %s csv %s json %r" % (t["name"], h, c, v))
            if fl: flagged += 1
            if fl and not v < 1: bad.append("%s: flagged %s >= 1" % (t["name"], h))
    if t["name"].startswith("derrick_sf_"):
        hd = t["header"]
        for jr, hr in zip(t["rows"], rows):
            for k, v in enumerate(jr):
                if "SF" in hd[k] and not isinstance(v, str) and (v < 1) != hr[k][1]:
                    bad.append("%s: SF %s flag %s" % (t["name"], v, hr[k][1]))
print("derrick section: %d tables, %d numbers compared, %d flagged cells" % (len(sec["tables"]), m, flagged))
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
check "report, CSV and summary.json agree; section content" test $? -eq 0

browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then
  echo "SKIP: chromium not installed: headless render check not run"
else
  nimg=$(python3 -c "import json; print(len(json.load(open('$tmp/r/summary.json'))['figures']))")
  timeout 30 "$browser" --headless --no-sandbox --disable-gpu --disable-dev-shm-usage --no-first-run \
    --virtual-time-budget=5000 --user-data-dir="$tmp/chrome" --dump-dom "file://$tmp/r/report.html" > "$tmp/dom.html" 2> /dev/null
  check "chromium: $nimg images, none broken ($(grep -o 'data-images="[0-9]*"\|data-broken-images="[0-9]*"' "$tmp/dom.html" | tr '\n' ' '))" \
    grep -q "data-images=\"$nimg\" data-broken-images=\"0\"" "$tmp/dom.html"
fi
[ $fail -eq 0 ] && echo "study_derrick: all checks passed"
exit $fail
