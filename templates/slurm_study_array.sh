#!/usr/bin/env bash
# Fan a CORAL study out over a Slurm cluster: one array task per variant, then one job that
# builds the report once every task has ended (successfully or not).
#
#   templates/slurm_study_array.sh STUDY.yaml OUTDIR [sbatch options...]
#
# run on a login node. It counts the variants (coral-report --list-variants), submits
#   1. an array job  --array=1-N   each task: coral-report STUDY.yaml -o OUTDIR --variant $SLURM_ARRAY_TASK_ID -j 1
#   2. a collect job --dependency=afterany:<array>   coral-report STUDY.yaml -o OUTDIR --collect
# and prints both job ids. OUTDIR must be on a file system that every node sees. A task whose
# variant is already done with unchanged inputs returns at once, so re-submitting an interrupted
# or partly failed study runs only what is missing. Failed variants are named in the report
# (and the collect job exits 2).
#
# Environment:
#   CORAL_BIN      folder holding coral-report and the coral-* tools (default: the folder of
#                  coral-report on PATH). The tools must be the same build on every node: the
#                  inputs hash includes each tool binary's size and modification time.
#   CORAL_TASK_TIME, CORAL_TASK_MEM   per-variant limits (default 04:00:00 and 4G)
# Extra arguments are passed to both sbatch calls (e.g. --partition=long --account=proj).
#
# Without Slurm the same fan-out works with GNU parallel:
#   n=$(coral-report STUDY.yaml -o OUT --list-variants | wc -l)
#   seq "$n" | parallel -j 8 coral-report STUDY.yaml -o OUT --variant {} -j 1 -q
#   coral-report STUDY.yaml -o OUT --collect
set -euo pipefail

mode=${1:-}
if [ "$mode" = "--task" ] || [ "$mode" = "--collect" ]; then
  # --- inside Slurm: $2 study, $3 output folder, $4 bin folder
  study=$2 out=$3 bin=$4
  if [ "$mode" = "--task" ]; then
    exec "$bin/coral-report" "$study" -o "$out" --variant "${SLURM_ARRAY_TASK_ID:?not an array task}" -j 1
  fi
  exec "$bin/coral-report" "$study" -o "$out" --collect
fi

if [ $# -lt 2 ]; then
  sed -n '2,30p' "$0" | sed 's/^# \{0,1\}//'
  exit 1
fi
study=$(readlink -f "$1")
out=$(readlink -m "$2")
shift 2
bin=${CORAL_BIN:-$(dirname "$(readlink -f "$(command -v coral-report)")")}
[ -x "$bin/coral-report" ] || { echo "coral-report not found in $bin (set CORAL_BIN)" >&2; exit 1; }
command -v sbatch > /dev/null || { echo "sbatch not found: run this on a Slurm login node" >&2; exit 1; }

n=$("$bin/coral-report" "$study" -o "$out" --list-variants | wc -l)
[ "$n" -ge 1 ] || { echo "the study has no variants" >&2; exit 1; }
mkdir -p "$out/slurm"
self=$(readlink -f "$0")
array=$(sbatch --parsable --job-name=coral-study --array=1-"$n" \
  --time="${CORAL_TASK_TIME:-04:00:00}" --mem="${CORAL_TASK_MEM:-4G}" --cpus-per-task=1 \
  --output="$out/slurm/variant_%a.log" "$@" "$self" --task "$study" "$out" "$bin")
collect=$(sbatch --parsable --job-name=coral-report --dependency=afterany:"${array%%;*}" \
  --time=00:30:00 --mem=2G --cpus-per-task=1 --output="$out/slurm/collect.log" "$@" \
  "$self" --collect "$study" "$out" "$bin")
echo "study $(basename "$study"): $n variants; array job $array, collect job $collect"
echo "report: $out/report.html (when job $collect has finished)"
