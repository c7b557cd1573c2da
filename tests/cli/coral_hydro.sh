#!/usr/bin/env bash
# coral-hydro: regenerates the committed database data/semi_truss from its template and compares every
# number of the WAMIT files with the committed ones (relative 1e-5); the generated spar database
# passes coral-irf's Kramers-Kronig check; bad geometry (column above the water, overlapping members,
# zero diameter) exits 1 with file:line: key and leaves no result.
source "$(dirname "$0")/../support/cli_lib.sh"
hydro="$bin/coral-hydro"
[ -x "$hydro" ] || { echo "FAIL: $hydro is not built"; exit 1; }
"$hydro" --help > "$tmp/help" 2>&1
check "--help exits 0 and lists --omega-top" grep -q -- "--omega-top" "$tmp/help"

# 1. regenerate data/semi_truss exactly as data/README.md says
out="$tmp/semi_truss"
"$hydro" "$src/templates/hydro_semi_truss.yaml" -o "$out" --prefix semi_truss --digits 8 --heading-step 30 -q > "$tmp/log" 2>&1
rc=$?
if [ $rc -ne 0 ]; then echo "FAIL: coral-hydro exit code $rc (expected 0)"; cat "$tmp/log"; exit 1; fi
for ext in 1 3 hst 9; do
  f="semi_truss.$ext"
  check "$f written" test -s "$out/$f"
  # numeric comparison, field by field, after the header line
  res=$(awk 'NR == FNR { if (FNR > 1) ref[FNR] = $0; next }
             FNR > 1 { n = split(ref[FNR], a, " "); m = split($0, b, " ");
                       if (n != m) { bad++; next }
                       for (i = 1; i <= n; i++) { d = a[i] - b[i]; if (d < 0) d = -d; s = (a[i] < 0 ? -a[i] : a[i]);
                         if (d > 1e-5 * s + 1e-9) bad++ } rows++ }
             END { if (FNR != length(ref) + 1) bad++; print (bad + 0) " " (rows + 0) }' "$src/data/semi_truss/$f" "$out/$f")
  check "$f equals the committed data/semi_truss/$f (mismatches rows: $res)" test "${res%% *}" -eq 0
done
check "README.md states the method and the no-interaction limit" grep -q "No interaction between columns" "$out/README.md"
check "README.md gives the regenerating command" grep -q "coral-hydro .*hydro_semi_truss.yaml" "$out/README.md"
check "no staging folder left" bash -c "! ls -a '$out' | grep -q staging"

# 2. coral-irf on the generated spar database (kernel horizon 400 s: the spar heave kernel is long):
#    Kramers-Kronig error of every non-negligible diagonal pair < 5 %
irf="$bin/coral-irf"
if [ -x "$irf" ]; then
  "$irf" "$src/templates/seed_spar_wamit.yaml" -o "$tmp/irf" -q --no-plots --pairs diagonal --duration 400 > "$tmp/log" 2>&1
  rc=$?
  check "coral-irf on data/spar exits 0 (got $rc)" test $rc -eq 0
  worst=$(grep -o '"kk_error_given_a_inf": [0-9.eE+-]*' "$tmp/irf/summary.json" | awk '{ if ($2 > m) m = $2 } END { print m + 0 }')
  check "coral-irf KK error with the PER = 0 A(inf) < 0.05 (worst $worst)" awk -v m="$worst" 'BEGIN{exit !(m < 0.05)}'
else
  echo "note: coral-irf not built, KK check skipped"
fi

# 3. bad geometry
bad() {  # bad <name> <sed expression> <expected key>
  sed "$2" "$src/templates/hydro_tlp.yaml" > "$tmp/$1.yaml"
  "$hydro" "$tmp/$1.yaml" -o "$tmp/$1" > "$tmp/$1.log" 2>&1
  local rc=$?
  check "$1: exit 1 (got $rc)" test $rc -eq 1
  check "$1: message names $1.yaml:<line>: $3" grep -q "$1.yaml:[0-9]*: $3" "$tmp/$1.log"
  check "$1: no result files" test ! -e "$tmp/$1/tlp.1"
}
bad above_water 's/end_b: \[30.48, 30.48, -24.38\]/end_b: [30.48, 30.48, 2.0]/' 'bodies\[0\].morison_members\[0\].end_b'
bad overlap 's/end_a: \[-30.48, 30.48, 20.42\], end_b: \[-30.48, 30.48, -24.38\]/end_a: [20.48, 30.48, 20.42], end_b: [20.48, 30.48, -24.38]/' 'bodies\[0\].morison_members\[1\].end_a'
bad zero_diameter 's/diameter: 16.46}/diameter: 0.0}/' 'bodies\[0\].morison_members\[0\].diameter'
[ $fail -eq 0 ] && echo "coral_hydro: all passed"
exit $fail
