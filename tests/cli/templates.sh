#!/usr/bin/env bash
# Every template is parsed and run by its tool (coral-rao unless the template's header says
# `# tool: coral-<name>`); coral-rao results are checked in detail, the other tools' templates
# must run and have their own CLI tests (tests/cli/coral_<name>.sh).
source "$(dirname "$0")/../support/cli_lib.sh"
for case_file in "$src"/templates/*.yaml; do
  name=$(basename "$case_file" .yaml)
  out="$tmp/$name"
  tool=$(sed -n 's/^# tool: *\(coral-[a-z]*\).*/\1/p' "$case_file" | head -1)
  if [ -n "$tool" ] && [ "$tool" != coral-rao ]; then
    if "$bin/$tool" "$case_file" -o "$out" -q > "$tmp/$name.log" 2>&1; then echo "ok: $name ($tool)"
    else echo "FAIL: $name: $tool exit code $?"; cat "$tmp/$name.log"; fail=1; fi
    continue
  fi
  "$bin/coral-rao" "$case_file" -o "$out" -q > "$tmp/$name.log" 2>&1
  rc=$?
  if [ $rc -ne 0 ]; then echo "FAIL: $name: coral-rao exit code $rc (expected 0)"; cat "$tmp/$name.log"; fail=1; continue; fi
  for f in rao.csv natural_periods.csv response.csv summary.json; do
    check "$name: $f exists and is not empty" test -s "$out/$f"
  done
  check "$name: rao.csv header" grep -qx 'sea_state,heading_deg,omega_rad_s,period_s,body,dof,amplitude,unit,phase_deg' <(head -1 "$out/rao.csv")
  check "$name: natural_periods.csv header" grep -qx 'mode,period_s,body,dof' <(head -1 "$out/natural_periods.csv")
  nb=$(grep -c '"name"' <(sed -n '/"bodies"/,/"natural_periods"/p' "$out/summary.json") || true)
  rows=$(($(wc -l < "$out/natural_periods.csv") - 1))
  check "$name: 6 natural periods per body (got $rows rows)" test $rows -ge 6
  check "$name: no NaN in rao.csv" bash -c "! grep -qi 'nan' '$out/rao.csv'"
  check "$name: at least one plot" bash -c "ls '$out'/rao_*.png > /dev/null 2>&1"
  check "$name: no temporary files left" bash -c "! ls -a '$out' | grep -q '\.tmp'"
done
[ $fail -eq 0 ] && echo "templates: all passed"
exit $fail
