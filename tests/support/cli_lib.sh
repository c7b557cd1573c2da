# Shared preamble of the CLI tests (tests/cli/*.sh), sourced, never run by CTest itself.
#   source "$(dirname "$0")/../support/cli_lib.sh"
# sets: bin (CORAL_BIN, the built tools), src (CORAL_SOURCE_DIR, the project root), tmp (a fresh
# folder removed on exit; a test that starts background jobs lists their pids in cli_pids so they
# are killed first) and fail=0; defines check and within. A test ends with `exit $fail`.
set -u
bin="${CORAL_BIN:?CORAL_BIN must name the folder of the built tools}"
src="${CORAL_SOURCE_DIR:?CORAL_SOURCE_DIR must name the project root}"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/coral_$(basename "$0" .sh).XXXXXX")
cli_pids=()
trap 'for p in "${cli_pids[@]}"; do kill -9 "$p" 2>/dev/null; done; rm -rf "$tmp"' EXIT
fail=0

# check <description> <command...>: runs the command; prints "FAIL: <description>" and sets
# fail=1 when it returns non-zero, "ok: <description>" otherwise.
check() {
  local what=$1; shift
  if ! "$@"; then echo "FAIL: $what"; fail=1; else echo "ok: $what"; fi
}

# within <actual> <expected> [relative tolerance, default 0.01]: true when |a - e| / |e| < tol.
within() {
  awk -v a="$1" -v b="$2" -v r="${3:-0.01}" \
    'BEGIN { d = (a - b) / b; if (d < 0) d = -d; exit !(d < r) }'
}

# report_check <bundle> [options]: tests/support/report_check.py on a coral-report bundle (options and
# checks: see that file); prints its ok/FAIL/SKIP lines and sets fail=1 when one fails.
report_check() {
  local log
  log=$(mktemp "$tmp/report_check.XXXXXX")
  python3 "$src/tests/support/report_check.py" "$@" > "$log" 2>&1
  local rc=$?
  cat "$log"
  if [ $rc -ne 0 ]; then echo "FAIL: report_check $1: $(grep -c '^FAIL' "$log") check(s) failed (exit code $rc)"; fail=1; fi
  return $rc
}

# kill_after_checkpoint <output folder> <log> <command...>: starts the command in the background and
# kills it (SIGKILL) as soon as <output folder>/checkpoint.bin exists, or when it ends by itself
# (waits at most 120 s): a run interrupted after its first checkpoint, for the restart tests.
kill_after_checkpoint() {
  local out=$1 log=$2; shift 2
  "$@" > "$log" 2>&1 &
  local pid=$!; cli_pids+=("$pid")
  for _ in $(seq 1 6000); do
    [ -e "$out/checkpoint.bin" ] && break
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.02
  done
  kill -9 "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  return 0
}
