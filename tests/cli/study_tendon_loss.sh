#!/usr/bin/env bash
# coral-report on the reduced ETLP tendon-loss study (templates/studies/tendon_loss_demo.yaml: one
# hurricane, 30 s storms, intact / tendon2 broken (transient and not) / tendon8 unlatched with the
# down-stroke model, decay intact and one tendon missing, two-step offset curves, a calm-water
# unlatch recoil on 24 elements at 4 ms):
#  - the bundle exists and is complete; tests/support/report_check.py: every figure the study names is
#    in figures/ (PNG + SVG) and in summary.json, titled and with axis labels with units, and report.html
#    embeds each of them; every number of every HTML table and tables/*.csv equals summary.json;
#  - physics the study exists for: the tuned intact heave / pitch periods are 4.01 / 4.32 s (table
#    5.6) within 3 %, one tendon missing lengthens the pitch period; offset and set-down grow with the
#    load (set-down near the rigid-tendon geometry); after the break of tendon2 its top tension is zero
#    and the neighbour tendon1 carries more than in the intact storm; the unlatch of tendon8 is logged,
#    the recoil puts its top in compression and its top tension at the end is far below the pretension;
#  - with chromium installed (report_check.py): headless render, every <img> loaded, screenshot written.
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

# figures named = drawn (PNG + SVG, titles, axis labels with units), html/csv/summary.json numbers (at least 20),
# headless chromium render and screenshot: tests/support/report_check.py
report_check "$tmp/r" --study "$tmp/study.yaml" --allow-missing-values --min-numbers 20 --chromium --window 1200x3000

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

[ $fail -eq 0 ] && echo "study_tendon_loss: all checks passed"
exit $fail
