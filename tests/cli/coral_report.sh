#!/usr/bin/env bash
# coral-report end to end on templates/studies/spar_screening.yaml: three coral-rao variants of the
# seed spar (base, stiffer heave spring, heavier hull; 80 frequencies, one heading, no tool plots):
#  - the bundle exists, report.html embeds every figure of summary.json, figures/ has PNG+SVG;
#  - every number of every HTML table and tables/*.csv equals summary.json;
#  - a second run re-runs nothing (study.log), a changed variant alone is re-run;
#  - after a rebuild of the tool, --collect keeps the finished variants (flagged as made by an earlier
#    build) and a run repeats them;
#  - --list-variants / --variant K / --collect in another folder gives the same tables, and so does
#    templates/slurm_study_array.sh run against a stand-in sbatch;
#  - a variant whose tool does not exist fails, the report says which and exits 2;
#  - an interrupted study (SIGINT) keeps its finished variants and a second run does only the rest;
#  - tests/support/report_check.py on both bundles: figures titled, axes labelled with units; with
#    chromium installed, headless render of the cluster bundle, every <img> loaded (data-broken-images="0"),
#    screenshot written. Without chromium this part prints SKIP (install: apt-get install chromium).
source "$(dirname "$0")/../support/cli_lib.sh"
tool="$bin/coral-report"
[ -x "$tool" ] || { echo "FAIL: $tool is not built"; exit 1; }
[ -x "$bin/coral-rao" ] || { echo "FAIL: $bin/coral-rao is not built"; exit 1; }

# the shipped study template, with its base case made absolute (the study is copied to $tmp)
sed "s#^base_case: ../seed_spar.yaml#base_case: $src/templates/seed_spar.yaml#" \
  "$src/templates/studies/spar_screening.yaml" > "$tmp/study.yaml"
grep -q "^base_case: $src/templates/seed_spar.yaml" "$tmp/study.yaml" || { echo "FAIL: base_case not found in the template"; exit 1; }

# --- 1. full run
"$tool" "$tmp/study.yaml" -o "$tmp/a" -j 2 > "$tmp/run1.log" 2>&1
rc=$?
check "first run: exit code $rc (expected 0); log: $(tail -3 "$tmp/run1.log")" test $rc -eq 0
for f in report.html report.md summary.json study.yaml tables/periods.csv tables/response.csv \
         figures/heave_rao.png figures/heave_rao.svg figures/periods_bar.png figures/periods_bar.svg; do
  check "bundle file $f" test -s "$tmp/a/$f"
done
for v in base stiff heavy; do
  for f in case.yaml command.txt variant.json out/summary.json; do check "variant $v: $f" test -s "$tmp/a/variants/$v/$f"; done
done
check "stiff case.yaml has the override" grep -q "9000000\|9.0e6\|9e+06" "$tmp/a/variants/stiff/case.yaml"
check "heavy command has the override" grep -q "bodies\[0\].mass=45000 t" "$tmp/a/variants/heavy/command.txt"

# html/csv/summary.json agreement, figures, labels: tests/support/report_check.py (30 numbers: 3 variants x 10)
report_check "$tmp/a" --study "$tmp/study.yaml" --allow-missing-values --numbers 30
check "complete report" grep -q '"complete": true' "$tmp/a/summary.json"
check "stiffer heave spring gives a shorter heave period" python3 -c "
import json,sys; s=json.load(open('$tmp/a/summary.json')); q={v['name']:v['quantities'] for v in s['variants']}
sys.exit(0 if q['stiff']['tn_heave'] < q['base']['tn_heave'] < q['heavy']['tn_heave'] else 1)"

# --- 2. second run re-runs nothing
"$tool" "$tmp/study.yaml" -o "$tmp/a" -j 2 > "$tmp/run2.log" 2>&1
rc=$?
check "second run: exit code $rc" test $rc -eq 0
check "second run: 0 to run, 3 unchanged" grep -q "0 to run, 3 unchanged" "$tmp/a/study.log"
runs=$(grep -c ": running " "$tmp/a/study.log")
check "second run started no tool ($runs runs logged, expected 3)" test "$runs" -eq 3
# a changed variant (and only it) runs again
sed -i 's/"45000 t"/"46000 t"/' "$tmp/study.yaml"
"$tool" "$tmp/study.yaml" -o "$tmp/a" -j 2 > "$tmp/run3.log" 2>&1
check "changed study: exactly heavy re-run" grep -q "1 to run, 2 unchanged" "$tmp/a/study.log"
check "changed study: heavy ran again" test "$(grep -c "variant heavy: running" "$tmp/a/study.log")" -eq 2
sed -i 's/"46000 t"/"45000 t"/' "$tmp/study.yaml"
"$tool" "$tmp/study.yaml" -o "$tmp/a" -j 2 > "$tmp/run4.log" 2>&1

# --- 2b. a rebuilt tool: --collect keeps the finished variants (flagged), a run repeats them.
# A private copy of coral-report and coral-rao, so that touching "the tool" affects nothing else.
mkdir -p "$tmp/tools" && cp "$tool" "$bin/coral-rao" "$tmp/tools/"
"$tmp/tools/coral-report" "$tmp/study.yaml" -o "$tmp/r" -j 2 --no-plots > "$tmp/rb1.log" 2>&1
rc=$?
check "private tools: first run exit code $rc (log: $(tail -2 "$tmp/rb1.log"))" grep -q "3/3 variants done" "$tmp/r/study.log"
sleep 1 && touch "$tmp/tools/coral-rao"   # a rebuild: new time stamp
"$tmp/tools/coral-report" "$tmp/study.yaml" -o "$tmp/r" --collect --no-plots > "$tmp/rb2.log" 2>&1
rc=$?
check "collect after a rebuild: exit code $rc (expected 0; log: $(tail -2 "$tmp/rb2.log"))" test $rc -eq 0
check "collect after a rebuild: report with 3/3 done" test "$(grep -c "3/3 variants done" "$tmp/r/study.log")" -eq 2
check "collect after a rebuild: the report says the variants came from an earlier build" \
  grep -q "produced by an earlier build of coral-rao" "$tmp/r/report.html"
check "list after a rebuild: the variants show as changed" \
  test "$("$tmp/tools/coral-report" "$tmp/study.yaml" -o "$tmp/r" --list-variants | grep -c changed)" -eq 3
"$tmp/tools/coral-report" "$tmp/study.yaml" -o "$tmp/r" -j 2 --no-plots > "$tmp/rb3.log" 2>&1
check "run after a rebuild: all three repeated" grep -q "3 to run, 0 unchanged" "$tmp/r/study.log"
check "run after a rebuild: no earlier-build note left" bash -c "! grep -q 'earlier build' '$tmp/r/report.html'"

# --- 3. cluster path: list, one variant per task, collect
"$tool" "$tmp/study.yaml" -o "$tmp/b" --list-variants > "$tmp/list.txt" 2>&1
check "--list-variants: 3 lines" test "$(wc -l < "$tmp/list.txt")" -eq 3
check "--list-variants: second is stiff, missing" grep -qP '^2\tstiff\tcoral-rao\tmissing$' "$tmp/list.txt"
for k in 1 2 3; do
  "$tool" "$tmp/study.yaml" -o "$tmp/b" --variant $k -q > "$tmp/v$k.log" 2>&1 || { echo "FAIL: --variant $k: $(cat "$tmp/v$k.log")"; fail=1; }
done
"$tool" "$tmp/study.yaml" -o "$tmp/b" --collect > "$tmp/collect.log" 2>&1
check "--collect: exit 0" test $? -eq 0
check "--list-variants after the runs: all done" test "$("$tool" "$tmp/study.yaml" -o "$tmp/b" --list-variants | grep -c 'done$')" -eq 3
check "cluster path gives the same tables" python3 -c "
import json,sys; a=json.load(open('$tmp/a/summary.json')); b=json.load(open('$tmp/b/summary.json'))
sys.exit(0 if a['tables']==b['tables'] and len(a['figures'])==len(b['figures']) else 1)"
# the cluster bundle, also rendered in headless chromium (every image loaded, screenshot; SKIP without chromium)
report_check "$tmp/b" --study "$tmp/study.yaml" --allow-missing-values --numbers 30 --chromium --window 1200x2400

# --- 3b. templates/slurm_study_array.sh against a stand-in sbatch that runs the jobs in place
mkdir -p "$tmp/fakebin"
cat > "$tmp/fakebin/sbatch" <<'SB'
#!/usr/bin/env bash
# stand-in for sbatch: records the call, runs an --array job task by task, then prints a job id
echo "sbatch $*" >> "$FAKE_SBATCH_LOG"
array=""; args=("$@"); i=0
for a in "$@"; do case $a in --array=*) array=${a#--array=};; esac; done
while [ $i -lt ${#args[@]} ] && [[ "${args[$i]}" == --* ]]; do i=$((i + 1)); done
if [ -n "$array" ]; then
  for k in $(seq "${array%-*}" "${array#*-}"); do SLURM_ARRAY_TASK_ID=$k "${args[@]:$i}" > /dev/null 2>&1; done
  echo 101
else
  "${args[@]:$i}" > /dev/null 2>&1; echo 102
fi
SB
chmod +x "$tmp/fakebin/sbatch"
FAKE_SBATCH_LOG="$tmp/sbatch.log" CORAL_BIN="$bin" PATH="$tmp/fakebin:$PATH" \
  bash "$src/templates/slurm_study_array.sh" "$tmp/study.yaml" "$tmp/s" --partition=test > "$tmp/slurm.out" 2>&1
rc=$?
check "slurm script: exit code $rc, expected 0 ($(cat "$tmp/slurm.out"))" test $rc -eq 0
check "slurm script: array of 3 tasks" grep -q -- "--array=1-3" "$tmp/sbatch.log"
check "slurm script: collect after the array" grep -q -- "--dependency=afterany:101" "$tmp/sbatch.log"
check "slurm script: extra sbatch options passed" test "$(grep -c -- "--partition=test" "$tmp/sbatch.log")" -eq 2
check "slurm path gives the same tables" python3 -c "
import json,sys; a=json.load(open('$tmp/a/summary.json')); b=json.load(open('$tmp/s/summary.json'))
sys.exit(0 if a['tables']==b['tables'] and b['complete'] else 1)"

# --- 4. a variant whose tool is not there: reported, exit 2, the rest stays done
sed -i 's/^  - name: heavy$/  - name: future\n    tool: coral-notyet\n  - name: heavy/' "$tmp/study.yaml"
"$tool" "$tmp/study.yaml" -o "$tmp/a" > "$tmp/run5.log" 2>&1
rc=$?
check "missing tool: exit code $rc (expected 2)" test $rc -eq 2
check "missing tool: only 'future' ran" grep -q "1 to run, 3 unchanged" "$tmp/a/study.log"
check "missing tool: report says incomplete" grep -q "Incomplete report" "$tmp/a/report.html"
check "missing tool: report names the variant and the tool" grep -q "variant future is failed: coral-notyet not found" "$tmp/a/report.md"
check "missing tool: summary.json lists it" python3 -c "
import json,sys; s=json.load(open('$tmp/a/summary.json')); sys.exit(0 if s['missing_variants']==['future'] and not s['complete'] else 1)"

# --- 5. bad study key: exit 1 with file:line:key
printf 'name: x\nbase_case: a.yaml\ntool: coral-rao\nvariants:\n  - name: a\n    sett: {}\n' > "$tmp/bad.yaml"
"$tool" "$tmp/bad.yaml" -o "$tmp/c" > "$tmp/bad.log" 2>&1
rc=$?
check "bad key: exit code $rc (expected 1)" test $rc -eq 1
check "bad key: message names file:line and key" grep -q "bad.yaml:6.*sett" "$tmp/bad.log"

# --- 5b. interruption and resume, with a stand-in tool that only sleeps (--tool-dir)
mkdir -p "$tmp/tools"
cat > "$tmp/tools/coral-fake" <<'FT'
#!/usr/bin/env bash
# stand-in tool: sleeps (last argument [s] times FAKE_SCALE) and writes out/summary.json
out=""; prev=""; last=""
for a in "$@"; do [ "$prev" = "-o" ] && out=$a; prev=$a; last=$a; done
sleep "$(awk -v a="$last" -v s="${FAKE_SCALE:-1}" 'BEGIN { print a * s }')"
mkdir -p "$out" && echo "{\"slept\": $last}" > "$out/summary.json"
FT
chmod +x "$tmp/tools/coral-fake"
cat > "$tmp/slow.yaml" <<EOF
name: slow
base_case: $src/templates/seed_spar.yaml
tool: coral-fake
variants:
  - {name: "v{s}", arguments: ["{s}"], matrix: {s: [0.1, 0.2, 4, 5]}}
quantities:
  - {name: slept, unit: s, from: summary.json, path: slept}
tables:
  - {name: t, title: Slept, quantities: [slept]}
EOF
"$tool" "$tmp/slow.yaml" -o "$tmp/slow" -j 2 --tool-dir "$tmp/tools" --no-plots > "$tmp/slow1.log" 2>&1 &
pid=$!
sleep 2
kill -INT $pid
wait $pid
rc=$?
check "interrupted: exit code $rc (expected 2)" test $rc -eq 2
check "interrupted: logged" grep -q "interrupted (signal 2)" "$tmp/slow/study.log"
check "interrupted: no report written" test ! -e "$tmp/slow/report.html"
check "interrupted: the short variants are done" bash -c "grep -q '\"ok\"' '$tmp/slow/variants/v0.1/variant.json' && grep -q '\"ok\"' '$tmp/slow/variants/v0.2/variant.json'"
FAKE_SCALE=0.05 "$tool" "$tmp/slow.yaml" -o "$tmp/slow" -j 2 --tool-dir "$tmp/tools" --no-plots > "$tmp/slow2.log" 2>&1
rc=$?
check "resumed: exit code $rc (expected 0): $(tail -2 "$tmp/slow2.log")" test $rc -eq 0
check "resumed: only the interrupted variants ran" grep -q "2 to run, 2 unchanged" "$tmp/slow/study.log"
check "resumed: complete report" grep -q '"complete": true' "$tmp/slow/summary.json"

if [ $fail -eq 0 ]; then echo "coral_report: all checks passed"; fi
exit $fail
