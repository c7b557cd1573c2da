#!/usr/bin/env bash
# coral-static on the MoorDyn chain template: exit 0, both result files, fairlead and
# anchor tensions within 1 % of MoorDyn's reference (2065.4 kN, 1402.2 kN); a line that
# is too short fails with exit code 1 naming the line and leaves no result file.
source "$(dirname "$0")/../support/cli_lib.sh"
tool="$bin/coral-static"
[ -x "$tool" ] || { echo "FAIL: $tool is not built"; exit 1; }

"$tool" "$src/templates/moordyn_chain_static.yaml" -o "$tmp/ok" -q > "$tmp/ok.log" 2>&1
rc=$?
check "template: exit code $rc (expected 0)" test $rc -eq 0
check "equilibrium.json exists" test -s "$tmp/ok/equilibrium.json"
check "line_shapes.csv header" grep -qx 'line,s_m,x_m,y_m,z_m,tension_N,wall_tension_N' <(head -1 "$tmp/ok/line_shapes.csv")
# tension_N values in order of appearance: end_a, end_b (then tension_at entries)
mapfile -t t < <(grep -o '"tension_N": *[-0-9.e+]*' "$tmp/ok/equilibrium.json" | awk -F: '{print $2}')
check "anchor tension ${t[0]:-?} N within 1 % of 1402.2 kN" within "${t[0]:-0}" 1402200
check "fairlead tension ${t[1]:-?} N within 1 % of 2065.4 kN" within "${t[1]:-0}" 2065400

"$tool" "$src/templates/moordyn_chain_static.yaml" --set 'lines[0].segments[0].length=600' -o "$tmp/short" -q \
  > "$tmp/short.log" 2>&1
rc=$?
check "too short line: exit code $rc (expected 1)" test $rc -eq 1
check "too short line: message names the line" grep -q "line 'chain1' is too short" "$tmp/short.log"
check "too short line: no result file" bash -c "! ls '$tmp/short'/equilibrium.json > /dev/null 2>&1"
[ $fail -eq 0 ] && echo "coral_static: all passed"
exit $fail
