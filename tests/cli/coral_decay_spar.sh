#!/usr/bin/env bash
# coral-decay on the seed spar decay template (templates/seed_spar_decay.yaml, calm water, Morison hull,
# drag on): six natural periods and damping ratios, consistent with coral-rao's undamped natural periods.
# Tolerances (decay T_n = T_d sqrt(1 - zeta^2) against coral-rao):
#   heave, yaw: 0.5 % (uncoupled DOFs; measured +0.02 %, 0.00 %);
#   surge, sway, roll, pitch: 2.5 % (measured -1.4 %: the time-domain Morison model of the hull carries
#     about 2.8 % less added inertia in the coupled surge-pitch modes than coral-rao's; with the hard-tank
#     and keel-tank added mass switched off the difference drops to -0.3 % / -0.6 %; the mass-spring
#     check of coral_decay.sh agrees to 0.01 %, so the decay analysis itself is not the cause);
# damping ratios: positive and below 5 % (drag only; measured 0.3 % yaw ... 1.9 % surge), surge = sway
# and roll = pitch (the hull is symmetric) to 1e-6.
source "$(dirname "$0")/../support/cli_lib.sh"
tool="$bin/coral-decay"
near() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = (a - b) / b; if (d < 0) d = -d; exit !(d <= t) }'; }
col() { awk -F, -v k="$2" -v c="$3" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == c) n = i; next } $2 == k { print $n; exit }' "$1"; }
[ -x "$tool" ] || { echo "FAIL: $tool is not built"; exit 1; }

"$tool" "$src/templates/seed_spar_decay.yaml" -o "$tmp/out" -q --no-plots > "$tmp/log" 2>&1
rc=$?
check "template: exit code $rc (expected 0)" test $rc -eq 0
[ $rc -eq 0 ] || cat "$tmp/log"
np="$tmp/out/natural_periods.csv"
rows=$(($(wc -l < "$np") - 1))
check "six natural periods (got $rows)" test "$rows" -eq 6
for d in surge sway heave roll pitch yaw; do
  t=$(col "$np" "$d" undamped_period_s); r=$(col "$np" "$d" rao_period_s); z=$(col "$np" "$d" damping_ratio)
  n=$(col "$np" "$d" cycles)
  tol=0.025; case $d in heave|yaw) tol=0.005 ;; esac
  echo "$d: decay Tn ${t:-?} s, coral-rao ${r:-?} s, zeta ${z:-?}, ${n:-?} cycles"
  check "$d: Tn ${t:-?} s within $tol of coral-rao ${r:-?} s" near "${t:-0}" "${r:-1}" $tol
  check "$d: damping ratio ${z:-?} in (0, 0.05)" awk -v z="${z:-0}" 'BEGIN { exit !(z > 0 && z < 0.05) }'
  check "$d: at least 5 cycles (${n:-?})" test "${n:-0}" -ge 5
done
for pair in "surge sway" "roll pitch"; do
  set -- $pair
  check "$1 = $2 (symmetric hull)" near "$(col "$np" "$1" undamped_period_s)" "$(col "$np" "$2" undamped_period_s)" 1e-6
  check "$1 = $2 damping" near "$(col "$np" "$1" damping_ratio)" "$(col "$np" "$2" damping_ratio)" 1e-6
done
check "heave damping grows with amplitude (zeta2 > 0: quadratic drag)" \
  awk -v z="$(col "$np" heave zeta2)" 'BEGIN { exit !(z > 0) }'
[ $fail -eq 0 ] && echo "coral_decay_spar: all passed"
exit $fail
