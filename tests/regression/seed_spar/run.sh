#!/usr/bin/env bash
# Regression: coral-rao on the seed spar template against the stored baseline CSVs
# (natural periods and the spectral statistics of every channel and sea state).
# Regenerate deliberately with: tests/regression/seed_spar/run.sh --update
set -u
bin="${CORAL_BIN:?}" src="${CORAL_SOURCE_DIR:?}"
here="$src/tests/regression/seed_spar"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
"$bin/coral-rao" "$src/templates/seed_spar.yaml" -o "$tmp/out" -q --no-plots || { echo "FAIL: coral-rao exit $?"; exit 1; }
if [ "${1:-}" = "--update" ]; then
  cp "$tmp/out/natural_periods.csv" "$tmp/out/response.csv" "$here/"; echo "baseline updated"; exit 0
fi
fail=0
bash "$src/tests/regression/compare_csv.sh" "$here/natural_periods.csv" "$tmp/out/natural_periods.csv" 1,3,4 1e-6 || fail=1
bash "$src/tests/regression/compare_csv.sh" "$here/response.csv" "$tmp/out/response.csv" 1,2,3,4 1e-6 || fail=1
[ $fail -eq 0 ] && echo "seed_spar regression: natural periods and responses match the baseline (rel 1e-6)"
exit $fail
