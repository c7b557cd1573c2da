#!/usr/bin/env bash
# coral-rao with the mooring stiffness from the FE lines (templates/moored_buoy_rao.yaml,
# analysis.frequency.mooring: lines): summary.json names the mode and gives the stiffness diagonal;
# the surge natural period equals (1e-6 relative) the one of a run with mooring: matrix and the
# stiffness.csv of coral-static --moored given as linear_stiffness; --mooring none (free floating)
# has no finite surge period; a bad --mooring value is exit 1; an unknown case value is exit 1.
source "$(dirname "$0")/../support/cli_lib.sh"
case_file="$src/templates/moored_buoy_rao.yaml"
for t in coral-rao coral-static; do [ -x "$bin/$t" ] || { echo "FAIL: $bin/$t is not built"; exit 1; }; done

"$bin/coral-rao" "$case_file" --no-plots -o "$tmp/lines" -q > "$tmp/lines.log" 2>&1
rc=$?
check "lines: exit code $rc (expected 0)" test $rc -eq 0
[ $rc -eq 0 ] || cat "$tmp/lines.log"
check "summary.json: mooring mode lines" grep -q '"mode": *"lines"' "$tmp/lines/summary.json"
check "summary.json: stiffness diagonal" grep -q '"stiffness_diagonal"' "$tmp/lines/summary.json"

"$bin/coral-static" "$case_file" --moored -o "$tmp/static" -q > "$tmp/static.log" 2>&1
rc=$?
check "coral-static: exit code $rc (expected 0)" test $rc -eq 0
# stiffness.csv rows -> a YAML matrix for --set
matrix=$(awk -F, 'NR > 1 { row = "["; for (i = 2; i <= NF; ++i) row = row (i > 2 ? "," : "") sprintf("%.17g", $i); rows = rows (NR > 2 ? "," : "") row "]" }
  END { print "[" rows "]" }' "$tmp/static/stiffness.csv")
"$bin/coral-rao" "$case_file" --no-plots --set analysis.frequency.mooring=matrix --set "bodies[0].linear_stiffness=$matrix" \
  -o "$tmp/matrix" -q > "$tmp/matrix.log" 2>&1
rc=$?
check "matrix: exit code $rc (expected 0)" test $rc -eq 0
[ $rc -eq 0 ] || cat "$tmp/matrix.log"
surge() { awk -F, '$4 == "surge" { print $2; exit }' "$1"; }
t_lines=$(surge "$tmp/lines/natural_periods.csv")
t_matrix=$(surge "$tmp/matrix/natural_periods.csv")
echo "surge natural period: lines ${t_lines:-?} s, stiffness.csv as linear_stiffness ${t_matrix:-?} s"
check "surge periods equal to 1e-6 (lines $t_lines s, matrix $t_matrix s)" \
  awk -v a="${t_lines:-0}" -v b="${t_matrix:-1}" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(a > 0 && d <= 1e-6 * a) }'

"$bin/coral-rao" "$case_file" --no-plots --mooring none -o "$tmp/none" -q > "$tmp/none.log" 2>&1
rc=$?
check "none: exit code $rc (expected 0)" test $rc -eq 0
check "none: mode none" grep -q '"mode": *"none"' "$tmp/none/summary.json"
t_none=$(surge "$tmp/none/natural_periods.csv")
check "none: surge period infinite or longer than with lines (${t_none:-?} s vs $t_lines s)" \
  awk -v a="${t_none:-0}" -v b="${t_lines:-0}" 'BEGIN { exit !(a == "inf" || a + 0 > 10 * b) }'

"$bin/coral-rao" "$case_file" --mooring springs -o "$tmp/bad" -q > "$tmp/bad.log" 2>&1
rc=$?
check "--mooring springs: exit code $rc (expected 1)" test $rc -eq 1
"$bin/coral-rao" "$case_file" --set analysis.frequency.mooring=springs -o "$tmp/bad2" -q > "$tmp/bad2.log" 2>&1
rc=$?
check "analysis.frequency.mooring: springs: exit code $rc (expected 1)" test $rc -eq 1
check "bad key value named" grep -q "mooring" "$tmp/bad2.log"
[ $fail -eq 0 ] && echo "coral_rao_mooring: all passed"
exit $fail
