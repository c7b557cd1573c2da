#!/usr/bin/env bash
# Malformed-input suite: coral-rao must reject every case in tests/data/cases/bad/
# with exit code 1, a message naming the file, the line and the key path, and no
# result file in the output folder. Each bad file states what it expects in its
# header comments:
#   # expect: bad_unit.yaml:8: environment.water_depth     (fragments that must all
#   # expect: dimension kg                                   appear in stderr)
#   # needs: shared                                          (uses ../shared/data)
# The first expect line must hold "<file>:<line>:" (the case or the WAMIT file).
# A valid case (tests/data/cases/ok_buoy.yaml) is run first as a positive control.
# Environment (set by CTest): CORAL_BIN, CORAL_SOURCE_DIR, CORAL_SHARED_DATA.
source "$(dirname "$0")/../support/cli_lib.sh"

rao="$bin/coral-rao"
cases="$src/tests/data/cases"

[ -x "$rao" ] || { echo "FAIL: $rao is not built"; exit 1; }

failures=0
checked=0
skipped=0
fail() {
  echo "FAIL: $1"
  failures=$((failures + 1))
}

# Result files coral-rao writes on success; none may appear after a failed run.
result_files() {
  find "$1" -type f \( -name 'rao.csv' -o -name 'summary.json' -o -name 'response.csv' \
    -o -name 'natural_periods.csv' -o -name '*.png' -o -name '*.svg' -o -name '.*tmp*' \) 2>/dev/null
}

# --- positive control: the template of the bad cases runs
out="$tmp/ok"
"$rao" "$cases/ok_buoy.yaml" -o "$out" --no-plots -q >"$tmp/ok.stdout" 2>"$tmp/ok.stderr"
rc=$?
if [ "$rc" -ne 0 ]; then
  fail "ok_buoy.yaml: expected exit 0, actual $rc; stderr:"
  sed 's/^/    /' "$tmp/ok.stderr"
elif [ ! -s "$out/rao.csv" ] || [ ! -s "$out/summary.json" ]; then
  fail "ok_buoy.yaml: exit 0 but rao.csv/summary.json missing in $out"
fi

# --- the malformed cases
shared_hemi="$cases/bad/../../../../../shared/data/wamit/hemisphere/sphere.1"
for f in "$cases"/bad/*.yaml; do
  name="$(basename "$f")"
  expects=()
  while IFS= read -r line; do
    expects+=("$line")
  done < <(sed -n 's/^# expect: //p' "$f")
  if [ "${#expects[@]}" -eq 0 ]; then
    fail "$name: no '# expect:' header"
    continue
  fi
  if grep -q '^# needs: shared' "$f" && [ ! -f "$shared_hemi" ]; then
    echo "SKIP: $name (needs the shared data beside the repository: $shared_hemi)"
    skipped=$((skipped + 1))
    continue
  fi
  checked=$((checked + 1))
  out="$tmp/out_${name%.yaml}"
  "$rao" "$f" -o "$out" --no-plots >"$tmp/stdout" 2>"$tmp/stderr"
  rc=$?
  err="$(cat "$tmp/stderr")"
  ok=1
  if [ "$rc" -ne 1 ]; then
    fail "$name: expected exit code 1, actual $rc"
    ok=0
  fi
  # the first fragment must carry file and line ("<name>:<n>:")
  if ! printf '%s\n' "${expects[0]}" | grep -Eq '^[^ :]+:[0-9]+:'; then
    fail "$name: first expect line '${expects[0]}' does not hold <file>:<line>:"
    ok=0
  fi
  for e in "${expects[@]}"; do
    case "$err" in
      *"$e"*) ;;
      *)
        fail "$name: stderr lacks expected fragment"
        echo "    expected: $e"
        ok=0
        ;;
    esac
  done
  if ! printf '%s\n' "$err" | grep -Eq ':[0-9]+:'; then
    fail "$name: stderr has no line number (:<n>:)"
    ok=0
  fi
  left="$(result_files "$out")"
  if [ -n "$left" ]; then
    fail "$name: the failed run left result files:"
    printf '    %s\n' $left
    ok=0
  fi
  if [ "$ok" -eq 0 ]; then
    echo "    actual exit code: $rc"
    echo "    actual stderr:"
    sed 's/^/      /' "$tmp/stderr"
  fi
done

echo "bad_inputs: $checked malformed cases checked, $skipped skipped, $failures failure(s)"
[ "$checked" -ge 15 ] || fail "expected at least 15 malformed cases, found $checked"
[ "$failures" -eq 0 ]
