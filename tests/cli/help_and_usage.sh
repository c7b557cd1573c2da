#!/usr/bin/env bash
# coral-rao usage: --help (exit 0, lists -o and --set), missing case file,
# unknown option, nonexistent case file, unknown --set path (all exit 1).
# Environment (set by CTest): CORAL_BIN, CORAL_SOURCE_DIR.
source "$(dirname "$0")/../support/cli_lib.sh"

rao="$bin/coral-rao"
[ -x "$rao" ] || { echo "FAIL: $rao is not built"; exit 1; }

failures=0
# check <description> <expected rc> <fragment or ""> <stream: stdout|stderr> -- command...
check() {
  local what="$1" want_rc="$2" fragment="$3" stream="$4"
  shift 5
  "$@" >"$tmp/stdout" 2>"$tmp/stderr"
  local rc=$?
  local ok=1
  [ "$rc" -eq "$want_rc" ] || ok=0
  if [ -n "$fragment" ] && ! grep -qF -- "$fragment" "$tmp/$stream"; then ok=0; fi
  if [ "$ok" -eq 0 ]; then
    echo "FAIL: $what"
    echo "    expected: exit $want_rc, $stream containing '$fragment'"
    echo "    actual:   exit $rc"
    echo "    stdout:"; sed 's/^/      /' "$tmp/stdout"
    echo "    stderr:"; sed 's/^/      /' "$tmp/stderr"
    failures=$((failures + 1))
  else
    echo "ok: $what"
  fi
}

check "--help exits 0" 0 "Usage: coral-rao" stdout -- "$rao" --help
check "--help lists -o" 0 "-o [ --output ]" stdout -- "$rao" --help
check "--help lists --set" 0 "--set" stdout -- "$rao" --help
check "--help lists exit codes" 0 "Exit codes" stdout -- "$rao" --help
check "-h is --help" 0 "Usage: coral-rao" stdout -- "$rao" -h
check "no case file -> 1" 1 "missing case file" stderr -- "$rao"
check "unknown option -> 1" 1 "--frobnicate" stderr -- "$rao" --frobnicate "$src/tests/data/cases/ok_buoy.yaml"
check "two case files -> 1" 1 "" stderr -- "$rao" "$src/tests/data/cases/ok_buoy.yaml" "$src/tests/data/cases/ok_buoy.yaml"
check "option without its value -> 1" 1 "" stderr -- "$rao" "$src/tests/data/cases/ok_buoy.yaml" --set
check "nonexistent case file -> 1 naming it" 1 "no_such_case_4711.yaml" stderr -- \
  "$rao" "$tmp/no_such_case_4711.yaml" -o "$tmp/out1"
check "case file that is a folder -> 1" 1 "is a folder" stderr -- "$rao" "$tmp" -o "$tmp/out2"
check "--set with a bad path -> 1 naming --set" 1 "--set" stderr -- \
  "$rao" "$src/tests/data/cases/ok_buoy.yaml" -o "$tmp/out3" --no-plots --set "bodies[3].mass=1"
check "--set with a bad value -> 1 naming --set and the key" 1 "--set: environment.water_depth:" stderr -- \
  "$rao" "$src/tests/data/cases/ok_buoy.yaml" -o "$tmp/out4" --no-plots --set "environment.water_depth=-5"
check "--duration must be > 0 -> 1" 1 "--duration" stderr -- \
  "$rao" "$src/tests/data/cases/ok_buoy.yaml" -o "$tmp/out5" --no-plots --duration -1
: >"$tmp/blocker"
check "output folder that cannot be created -> 1" 1 "cannot create output folder" stderr -- \
  "$rao" "$src/tests/data/cases/ok_buoy.yaml" -o "$tmp/blocker/sub" --no-plots -q
for d in out1 out2 out3 out4 out5; do
  if [ -e "$tmp/$d/rao.csv" ] || [ -e "$tmp/$d/summary.json" ]; then
    echo "FAIL: failed run left a result in $tmp/$d"
    failures=$((failures + 1))
  fi
done

echo "help_and_usage: $failures failure(s)"
[ "$failures" -eq 0 ]
