#!/usr/bin/env bash
# coral-report on the reduced ETLP tendon-loss study (templates/studies/tendon_loss_demo.yaml: one
# hurricane, 30 s storms, intact / tendon2 broken (transient and not) / tendon8 unlatched with the
# down-stroke model, decay intact and one tendon missing, two-step offset curves, a calm-water
# unlatch recoil on 24 elements at 4 ms):
#  - the bundle exists and is complete; every figure the study names is in figures/ (PNG + SVG) and
#    in summary.json, and report.html embeds each of them;
#  - every number of every HTML table and tables/*.csv equals summary.json;
#  - physics the study exists for: the tuned intact heave / pitch periods are 4.01 / 4.32 s (table
#    5.6) within 3 %, one tendon missing lengthens the pitch period; offset and set-down grow with the
#    load (set-down near the rigid-tendon geometry); after the break of tendon2 its top tension is zero
#    and the neighbour tendon1 carries more than in the intact storm; the unlatch of tendon8 is logged,
#    the recoil puts its top in compression and its top tension at the end is far below the pretension;
#  - with chromium installed: headless render, every <img> loaded, screenshot written.
# CPU and wall time of the study are printed (the study runs with -j 2).
source "$(dirname "$0")/../support/cli_lib.sh"
tool="$bin/coral-report"
for t in coral-report coral-sim coral-decay; do
  [ -x "$bin/$t" ] || { echo "FAIL: $bin/$t is not built"; exit 1; }
done
sed "s#^base_case: ../etlp_tendon_loss.yaml#base_case: $src/templates/etlp_tendon_loss.yaml#" \
  "$src/templates/studies/tendon_loss_demo.yaml" > "$tmp/study.yaml"
grep -q "^base_case: $src/templates/etlp_tendon_loss.yaml" "$tmp/study.yaml" || { echo "FAIL: base_case not found"; exit 1; }

start=$(date +%s.%N)
TIMEFORMAT="%U %S"
{ time { "$tool" "$tmp/study.yaml" -o "$tmp/r" -j 2 > "$tmp/run.log" 2>&1; echo $? > "$tmp/rc.txt"; }; } 2> "$tmp/time.txt"
rc=$(cat "$tmp/rc.txt")
wall=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
echo "study wall time: $wall s, CPU (user + sys, all tools): $(awk '{ printf "%.1f", $1 + $2 }' "$tmp/time.txt") s"
check "coral-report exit code $rc (expected 0); log: $(tail -5 "$tmp/run.log")" test $rc -eq 0
check "complete report" grep -q '"complete": true' "$tmp/r/summary.json"
for f in report.html report.md summary.json tables/decay.csv tables/neighbour_tension.csv tables/unlatched_tendon.csv; do
  check "bundle file $f" test -s "$tmp/r/$f"
done

python3 - "$tmp/r" "$tmp/study.yaml" > "$tmp/verify.log" 2>&1 <<'PY'
import csv, html.parser, json, os, re, sys
d, study = sys.argv[1], sys.argv[2]
s = json.load(open(os.path.join(d, "summary.json")))
page = open(os.path.join(d, "report.html"), encoding="utf-8").read()
bad = []
# every figure named in the study file
named = []
in_fig = False
for ln in open(study):
    if ln.startswith("figures:"): in_fig = True; continue
    if in_fig and re.match(r"^\S", ln): in_fig = False
    m = re.match(r"^  - \{name: ([\w.-]+),", ln)
    if in_fig and m: named.append(m.group(1))
got = [f["name"] for f in s["figures"]]
if sorted(named) != sorted(got): bad.append("study figures %s vs summary.json %s" % (named, got))
for n in named:
    for ext in ("png", "svg"):
        p = os.path.join(d, "figures", n + "." + ext)
        if not os.path.exists(p) or os.path.getsize(p) == 0: bad.append("missing figure " + p)
class P(html.parser.HTMLParser):
    def __init__(self):
        super().__init__(); self.tables = {}; self.cur = None; self.row = None; self.cell = None; self.imgs = []
    def handle_starttag(self, tag, a):
        a = dict(a)
        if tag == "table" and "data-table" in a: self.cur = a["data-table"]; self.tables[self.cur] = []
        elif tag == "tr" and self.cur is not None: self.row = []
        elif tag == "td" and self.row is not None: self.cell = ""
        elif tag == "img" and a.get("src", "").startswith("data:image/png;base64,"): self.imgs.append(a.get("data-figure"))
    def handle_endtag(self, tag):
        if tag == "td" and self.cell is not None: self.row.append(self.cell.strip()); self.cell = None
        elif tag == "tr" and self.row is not None:
            if self.row: self.tables[self.cur].append(self.row)
            self.row = None
        elif tag == "table": self.cur = None
    def handle_data(self, data):
        if self.cell is not None: self.cell += data
p = P(); p.feed(page)
if sorted(x for x in p.imgs if x) != sorted(named): bad.append("embedded images %s vs %s" % (p.imgs, named))
n = 0
for t in s["tables"]:
    rows = p.tables.get(t["name"])
    if rows is None or len(rows) != len(t["rows"]): bad.append("table %s: html rows %s" % (t["name"], rows)); continue
    with open(os.path.join(d, t["csv"]), newline="") as fh: crow = list(csv.reader(fh))[1:]
    off = 2 if t["reference"] else 1
    for hr, cr, jr in zip(rows, crow, t["rows"]):
        if hr[0] != jr["variant"] or cr[0] != jr["variant"]: bad.append("row %s/%s/%s" % (hr[0], cr[0], jr["variant"]))
        for k, v in enumerate(jr["values"]):
            h, c = hr[off + k], cr[off + k]
            if v is None:
                if c != "" or h not in ("—", "n/a"): bad.append("%s/%s col %d: html %r csv %r json null" % (t["name"], jr["variant"], k, h, c))
                continue
            n += 1
            if float(h) != v or float(c) != v: bad.append("%s/%s col %d: html %s csv %s json %r" % (t["name"], jr["variant"], k, h, c, v))
# the variant quantities of summary.json are the table numbers
print("compared %d table numbers, %d figures" % (n, len(named)))
for b in bad: print("FAIL: " + b)
sys.exit(1 if bad or n < 20 else 0)
PY
rc=$?
check "figures named = drawn, html/csv/summary numbers agree: $(cat "$tmp/verify.log")" test $rc -eq 0

python3 - "$tmp/r" > "$tmp/physics.log" 2>&1 <<'PY'
import csv, json, os, sys
d = sys.argv[1]
s = json.load(open(os.path.join(d, "summary.json")))
q = {v["name"]: v["quantities"] for v in s["variants"]}
bad = []
def expect(ok, what): print(("ok: " if ok else "FAIL: ") + what); bad.append(what) if not ok else None
th = q["decay-intact"]["tn_heave"]
expect(abs(th / 4.01 - 1) < 0.03, "intact heave period %.3f s vs 4.01 s (table 5.6) within 3 %%" % th)
tp, tp1 = q["decay-intact"]["tn_pitch"], q["decay-missing1"]["tn_pitch"]
expect(abs(tp / 4.32 - 1) < 0.03, "intact pitch period %.3f s vs 4.32 s (table 5.6) within 3 %%" % tp)
expect(tp1 > 1.05 * tp, "one tendon missing: pitch period %.3f s > 1.05 x intact %.3f s" % (tp1, tp))
o = q["offset-intact"]
expect(o["offset_fmax"] > o["offset_20"] > 50, "offset grows with the load (%.1f m at 20 MN, %.1f m at 40 MN)" % (o["offset_20"], o["offset_fmax"]))
expect(o["setdown_fmax"] > o["setdown_20"] > 1, "set-down grows with the load (%.2f, %.2f m)" % (o["setdown_20"], o["setdown_fmax"]))
geo = 1103.6 - (1103.6**2 - o["offset_fmax"]**2) ** 0.5
expect(abs(o["setdown_fmax"] / geo - 1) < 0.15, "set-down %.2f m vs the rigid-tendon geometry %.2f m within 15 %%" % (o["setdown_fmax"], geo))
expect(q["offset-missing1"]["offset_fmax"] > o["offset_fmax"] - 1, "one tendon missing: the offset is not smaller")
i, b = q["storm-1000yr-intact"]["t1_max"], q["storm-1000yr-break1_tr"]["t1_max"]
expect(b > i, "neighbour tendon1 max after the break %.0f kN > intact %.0f kN" % (b, i))
rows = list(csv.DictReader(open(os.path.join(d, "variants/storm-1000yr-break1_tr/out/timeseries.csv"))))
tb = q["storm-1000yr-break1_tr"]["event_time"]
after = [float(r["tendon2.tension_b"]) for r in rows if float(r["time"]) > tb + 0.5]
expect(after and max(abs(x) for x in after) == 0.0, "broken tendon2: top tension 0 after %.1f s" % tb)
ev = list(csv.DictReader(open(os.path.join(d, "variants/storm-1000yr-unlatch1_tr/out/events.csv"))))
expect(any(e["line"] == "tendon8" and e["action"] == "disconnect" for e in ev), "tendon8 disconnect logged")
rc_ = q["recoil-e24"]["recoil_min"]
expect(rc_ < -4000, "recoil: tendon8 top tension after the unlatch %.0f kN < -4,000 kN (compression; 2wL - T0 = -8,594 kN)" % rc_)
last = q["storm-1000yr-unlatch1_tr"]["t8_top_last"]
expect(last < 0.5 * 15960, "unlatched tendon8 top tension at the end %.0f kN < half the 15,960 kN pretension" % last)
sys.exit(1 if bad else 0)
PY
rc=$?
check "physics checks: $(tr '\n' ';' < "$tmp/physics.log")" test $rc -eq 0

browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then
  echo "SKIP: chromium not installed: headless render check not run (apt-get install chromium)"
else
  nfig=$(python3 -c "import json; print(len(json.load(open('$tmp/r/summary.json'))['figures']))")
  flags=(--headless --no-sandbox --disable-gpu --disable-dev-shm-usage --no-first-run --hide-scrollbars
         --virtual-time-budget=5000 --user-data-dir="$tmp/chrome")
  timeout 30 "$browser" "${flags[@]}" --dump-dom "file://$tmp/r/report.html" > "$tmp/dom.html" 2> "$tmp/chrome.log"
  check "chromium dump-dom ran" test -s "$tmp/dom.html"
  check "chromium: $nfig images, none broken ($(grep -o 'data-images="[0-9]*"\|data-broken-images="[0-9]*"' "$tmp/dom.html" | tr '\n' ' '))" \
    grep -q "data-images=\"$nfig\" data-broken-images=\"0\"" "$tmp/dom.html"
  timeout 30 "$browser" "${flags[@]}" --window-size=1200,3000 --screenshot="$tmp/shot.png" "file://$tmp/r/report.html" \
    >> "$tmp/chrome.log" 2>&1
  check "chromium screenshot written" test -s "$tmp/shot.png"
  [ -n "${CORAL_KEEP_SCREENSHOT:-}" ] && cp "$tmp/shot.png" "$CORAL_KEEP_SCREENSHOT"
fi
[ $fail -eq 0 ] && echo "study_tendon_loss: all checks passed"
exit $fail
