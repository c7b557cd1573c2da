#!/usr/bin/env bash
# coral-static --moored on the moored-buoy template: exit 0, stiffness.csv (6x6 with header),
# the consistent-tangent check against finite differences below 0.1 %, the load-balance residual
# below 1 N, an offset curve with 7 points whose offset grows with the force, and a damaged run
# with one line removed (2 lines left, condition named); options that need --moored fail with exit 1.
source "$(dirname "$0")/../support/cli_lib.sh"
tool="$bin/coral-static"
case_file="$src/templates/moored_buoy.yaml"
[ -x "$tool" ] || { echo "FAIL: $tool is not built"; exit 1; }

"$tool" "$case_file" --moored --offset-direction 0 --max-force 6e4 --steps 6 -o "$tmp/int" -q > "$tmp/int.log" 2>&1
rc=$?
check "intact: exit code $rc (expected 0)" test $rc -eq 0
[ $rc -eq 0 ] || cat "$tmp/int.log"
for f in equilibrium.json line_shapes.csv stiffness.csv offset_curve.csv offset_curve.png offset_curve.svg; do
  check "intact: $f exists" test -s "$tmp/int/$f"
done
check "stiffness.csv header" grep -qx 'dof,buoy.surge,buoy.sway,buoy.heave,buoy.roll,buoy.pitch,buoy.yaw' <(head -1 "$tmp/int/stiffness.csv")
rows=$(($(wc -l < "$tmp/int/stiffness.csv") - 1))
check "stiffness.csv: 6 rows (got $rows)" test $rows -eq 6
dev=$(grep -o '"max_relative_deviation": *[-0-9.e+]*' "$tmp/int/equilibrium.json" | awk -F: '{print $2}')
check "stiffness vs finite differences ${dev:-?} < 1e-3" awk -v d="${dev:-1}" 'BEGIN { exit !(d < 1e-3) }'
# residual force components (the block after "residual")
res=$(sed -n '/"residual"/,/"moment_Nm"/p' "$tmp/int/equilibrium.json" | tr -d ' \n' | grep -o '\[[^]]*\]' | head -1)
check "load-balance residual force $res below 1 N" awk -v r="$res" 'BEGIN { gsub(/[][]/, "", r); n = split(r, a, ","); m = 0;
  for (i = 1; i <= n; ++i) { v = a[i] < 0 ? -a[i] : a[i]; if (v > m) m = v }; exit !(n == 3 && m < 1.0) }'
check "safety factors written" grep -q '"safety_factor": *[0-9]' "$tmp/int/equilibrium.json"
pts=$(($(wc -l < "$tmp/int/offset_curve.csv") - 1))
check "offset curve: 7 points (got $pts)" test $pts -eq 7
check "offset curve: offset grows with the force" awk -F, 'NR > 2 && $2 <= prev { bad = 1 } NR > 1 { prev = $2 } END { exit bad }' \
  "$tmp/int/offset_curve.csv"

"$tool" "$case_file" --moored --remove-line chain1 -o "$tmp/dam" -q > "$tmp/dam.log" 2>&1
rc=$?
check "damaged: exit code $rc (expected 0)" test $rc -eq 0
check "damaged: condition named" grep -q "damaged: line 'chain1' removed" "$tmp/dam/equilibrium.json"
n=$(grep -c '"laid_length_m"' "$tmp/dam/equilibrium.json")
check "damaged: 2 lines (got $n)" test "$n" -eq 2

"$tool" "$case_file" --remove-line chain1 -o "$tmp/bad" -q > "$tmp/bad.log" 2>&1
rc=$?
check "--remove-line without --moored: exit code $rc (expected 1)" test $rc -eq 1
"$tool" "$case_file" --moored --remove-line nosuch -o "$tmp/bad2" -q > "$tmp/bad2.log" 2>&1
rc=$?
check "--remove-line nosuch: exit code $rc (expected 1)" test $rc -eq 1
check "--remove-line nosuch: no result" bash -c "! ls '$tmp/bad2'/equilibrium.json > /dev/null 2>&1"
[ $fail -eq 0 ] && echo "coral_static_body: all passed"
exit $fail
