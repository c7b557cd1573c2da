#!/usr/bin/env bash
# coral-decay:
#  1. --from-csv on an exactly sampled linear decay (Tn = 20 s, zeta = 0.04, equilibrium 0.5):
#     period and damping within 0.1 %;
#  2. a dry mass-spring-damper body (no hydrodynamics: linear stiffness and damping only, CoG at the
#     reference point) in all six DOFs: periods 2 pi sqrt(m/k) and damping c / (2 sqrt(k m)) within
#     0.5 % (trapezoidal rule at 200 steps per period: period error ~ (w dt)^2/12 = 8e-5), and the
#     coral-rao natural periods reported alongside within 0.5 %;
#  3. bad input: a rotation given as displacement, an unknown body: exit 1 naming the key, no results.
source "$(dirname "$0")/../support/cli_lib.sh"
tool="$bin/coral-decay"
near() {  # near <actual> <expected> <relative tolerance>
  awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = (a - b) / b; if (d < 0) d = -d; exit !(d <= t) }'
}
col() {  # col <csv> <row-key (2nd column)> <column name>: value
  awk -F, -v k="$2" -v c="$3" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == c) n = i; next } $2 == k { print $n; exit }' "$1"
}
[ -x "$tool" ] || { echo "FAIL: $tool is not built"; exit 1; }

"$tool" --help > "$tmp/help.txt" 2>&1
check "--help exit 0 and mentions natural_periods.csv" grep -q natural_periods.csv "$tmp/help.txt"

# 1. recorded time series
awk 'BEGIN { pi = 3.14159265358979; wn = 2 * pi / 20; z = 0.04; wd = wn * sqrt(1 - z * z);
             print "time,x";
             for (j = 0; j <= 3000; j++) { t = j * 0.1;
               printf "%.6f,%.12g\n", t, 0.5 + 1.5 * exp(-z * wn * t) * (cos(wd * t) + z * wn / wd * sin(wd * t)) } }' \
  > "$tmp/decay.csv"
"$tool" --from-csv "$tmp/decay.csv" -o "$tmp/csv" -q --no-plots > "$tmp/csv.log" 2>&1
rc=$?
check "from-csv: exit code $rc (expected 0)" test $rc -eq 0
check "from-csv: natural_periods.csv header" grep -q '^body,dof,period_s,damping_ratio,cycles,' "$tmp/csv/natural_periods.csv"
p=$(col "$tmp/csv/natural_periods.csv" x undamped_period_s)
z=$(col "$tmp/csv/natural_periods.csv" x damping_ratio)
check "from-csv: Tn $p s within 0.1 % of 20 s" near "${p:-0}" 20 0.001
check "from-csv: zeta $z within 0.1 % of 0.04" near "${z:-0}" 0.04 0.001
check "from-csv: cycles table" test -s "$tmp/csv/cycles_x.csv"
check "from-csv: series with envelope" grep -q '^time_s,x,envelope_upper,envelope_lower' "$tmp/csv/decay_x.csv"

# 2. dry mass-spring-damper body: m = 1e6 kg, I = m (5, 6, 7)^2, k = (4e5, 5e5, 6e5, 2e7, 3e7, 4e7)
cat > "$tmp/msd.yaml" <<'YAML'
coral: 1
name: mass-spring
environment: {water_depth: 100}
bodies:
  - name: box
    mass: 1.0e6
    centre_of_gravity: [0, 0, 0]
    radii_of_gyration: [5, 6, 7]
    linear_stiffness: [[4e5,0,0,0,0,0],[0,5e5,0,0,0,0],[0,0,6e5,0,0,0],[0,0,0,2e7,0,0],[0,0,0,0,3e7,0],[0,0,0,0,0,4e7]]
    linear_damping: [[2.53e4,0,0,0,0,0],[0,2.83e4,0,0,0,0],[0,0,3.10e4,0,0,0],[0,0,0,4.47e5,0,0],[0,0,0,0,6.57e5,0],[0,0,0,0,0,8.85e5]]
analysis:
  frequency: {omega: {min: 0.05, max: 2.0, n: 50}, headings_deg: [0]}
  decay: {displacement: 0.5, rotation_deg: 1.0, drag: false, radiation: none}
YAML
"$tool" "$tmp/msd.yaml" -o "$tmp/msd" -q --no-plots > "$tmp/msd.log" 2>&1
rc=$?
check "mass-spring: exit code $rc (expected 0)" test $rc -eq 0
if [ $rc -ne 0 ]; then cat "$tmp/msd.log"; fi
i=0
for d in surge sway heave roll pitch yaw; do
  k=(4e5 5e5 6e5 2e7 3e7 4e7); c=(2.53e4 2.83e4 3.10e4 4.47e5 6.57e5 8.85e5); r=(1 1 1 5 6 7)
  exp_t=$(awk -v k="${k[$i]}" -v r="${r[$i]}" 'BEGIN { print 2 * 3.14159265358979 * sqrt(1e6 * r * r / k) }')
  exp_z=$(awk -v k="${k[$i]}" -v c="${c[$i]}" -v r="${r[$i]}" 'BEGIN { print c / (2 * sqrt(k * 1e6 * r * r)) }')
  t=$(col "$tmp/msd/natural_periods.csv" "$d" undamped_period_s)
  z=$(col "$tmp/msd/natural_periods.csv" "$d" damping_ratio)
  tr=$(col "$tmp/msd/natural_periods.csv" "$d" rao_period_s)
  check "mass-spring $d: Tn ${t:-?} s within 0.5 % of $exp_t s" near "${t:-0}" "$exp_t" 0.005
  check "mass-spring $d: zeta ${z:-?} within 0.5 % of $exp_z" near "${z:-0}" "$exp_z" 0.005
  check "mass-spring $d: coral-rao Tn ${tr:-?} s within 0.5 % of $exp_t s" near "${tr:-0}" "$exp_t" 0.005
  i=$((i + 1))
done
check "mass-spring: summary.json" grep -q '"tool": "coral-decay"' "$tmp/msd/summary.json"
check "mass-spring: a series and a cycle table per test" test "$(ls "$tmp/msd"/decay_*.csv "$tmp/msd"/cycles_*.csv | wc -l)" -eq 12
# released static force along heave (3e5 N on k = 6e5 N/m: 0.5 m) and a plot
"$tool" "$tmp/msd.yaml" --set 'analysis.decay.tests=[{body: box, dof: heave, force: "300 kN", name: heave_force}]' \
  -o "$tmp/force" -q > "$tmp/force.log" 2>&1
rc=$?
check "force release: exit code $rc (expected 0)" test $rc -eq 0
t=$(col "$tmp/force/natural_periods.csv" heave undamped_period_s)
a=$(col "$tmp/force/natural_periods.csv" heave amplitude_max)
check "force release: Tn ${t:-?} s within 0.5 % of 8.11156 s" near "${t:-0}" 8.11156 0.005
check "force release: first cycle amplitude ${a:-?} m close to 0.5 m (<= 0.5, >= 0.45)" \
  awk -v a="${a:-0}" 'BEGIN { exit !(a <= 0.5 && a >= 0.45) }'
check "force release: plot" test -s "$tmp/force/decay_heave_force.png"
check "force release: excitation in summary" grep -q '"excitation": "force"' "$tmp/force/summary.json"
check "mass-spring: no temporary files" bash -c "! ls -a '$tmp/msd' | grep -q '\.tmp'"

# 3. bad input
"$tool" "$tmp/msd.yaml" --set 'analysis.decay.tests=[{body: box, dof: roll, displacement: 1.0}]' -o "$tmp/bad1" -q \
  > "$tmp/bad1.log" 2>&1
rc=$?
check "rotation as displacement: exit code $rc (expected 1)" test $rc -eq 1
check "rotation as displacement: message names the key" grep -q "displacement.*displacement_deg" "$tmp/bad1.log"
check "rotation as displacement: no results" test ! -e "$tmp/bad1/natural_periods.csv"
"$tool" "$tmp/msd.yaml" --set 'analysis.decay.tests=[{body: bx, dof: heave}]' -o "$tmp/bad2" -q > "$tmp/bad2.log" 2>&1
rc=$?
check "unknown body: exit code $rc (expected 1)" test $rc -eq 1
check "unknown body: suggestion" grep -q "did you mean 'box'" "$tmp/bad2.log"
[ $fail -eq 0 ] && echo "coral_decay: all passed"
exit $fail
