#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# A parameter sweep as a Slurm job array: array task K of N runs shard K/N of
# `lp sweep` into DIR/partK.csv; `sweep.sbatch --merge` joins the parts.
#
#   sbatch --array=1-64 --cpus-per-task=4 scripts/sweep.sbatch \
#       --dir sweep --vary bobs.mass_ratio=4:40:1000 --vary rod.mu=0:1:1000
#   sbatch --dependency=afterok:JOBID scripts/sweep.sbatch --merge --dir sweep
#
# Options (before the sweep's own arguments; each has an environment variable):
#   --dir DIR    LP_SWEEP_DIR    where the parts go (default ./sweep, from the
#                                submit directory); the merge writes DIR/sweep.csv
#   --tasks N    LP_SWEEP_TASKS  the number of shards N (default: the array's
#                                highest task id, so --array=1-N). Give it when
#                                an array runs only some tasks: --array=3,7 --tasks 64
#   --lp PATH    LP              the lp executable (default: lp on PATH)
#   --merge                      merge DIR/part*.csv into DIR/sweep.csv (no array)
#   --           ends these options; everything after it, or the first
#                argument that is not one of them, goes to `lp sweep`
#                (LP_SWEEP_ARGS, split at spaces, when there are none)
#
# Requeueing is clean: every run is `lp sweep --resume`, so a task that Slurm
# requeues (node failure, preemption) or that is requeued by hand after it
# was killed (`scontrol requeue JOBID_K`) continues from its journal and
# partial output, and a task that had finished only rewrites its part. The
# log is appended to, not truncated, by a requeued run. Sent SIGUSR1 (ask for
# it before the time limit with --signal=B:USR1@SECONDS), the task stops its
# sweep and requeues itself.
#SBATCH --job-name=lp-sweep
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=lp-sweep-%A_%a.out
set -euo pipefail

dir=${LP_SWEEP_DIR:-sweep}
tasks=${LP_SWEEP_TASKS:-}
lp=${LP:-lp}
merge=0
while [ $# -gt 0 ]; do
  case $1 in
    --dir) dir=$2; shift 2 ;;
    --tasks) tasks=$2; shift 2 ;;
    --lp) lp=$2; shift 2 ;;
    --merge) merge=1; shift ;;
    --) shift; break ;;
    *) break ;;
  esac
done
if [ $# -eq 0 ] && [ -n "${LP_SWEEP_ARGS:-}" ]; then
  # shellcheck disable=SC2086 # split on purpose: the variable holds several arguments
  set -- $LP_SWEEP_ARGS
fi
cd "${SLURM_SUBMIT_DIR:-.}"
mkdir -p "$dir"

if [ $merge = 1 ]; then
  exec "$lp" sweep merge --out "$dir/sweep.csv" "$dir"/part*.csv
fi

: "${SLURM_ARRAY_TASK_ID:?sweep.sbatch runs as a job array task (sbatch --array=1-N) or with --merge}"
k=$SLURM_ARRAY_TASK_ID
n=${tasks:-${SLURM_ARRAY_TASK_MAX:-}}
count() { case $1 in '' | *[!0-9]*) return 1 ;; esac; }
if ! count "$k" || ! count "$n" || [ "$k" -lt 1 ] || [ "$k" -gt "$n" ]; then
  echo "sweep.sbatch: array task $k is not a shard of 1..$n (use --array=1-N, or --tasks N)" >&2
  exit 2
fi
[ $# -gt 0 ] || { echo "sweep.sbatch: no sweep arguments (--vary ...)" >&2; exit 2; }

echo "sweep.sbatch: job ${SLURM_JOB_ID:-?}, shard $k/$n, run $((${SLURM_RESTART_COUNT:-0} + 1)), $(date -Is)"
"$lp" sweep "$@" --threads "${SLURM_CPUS_PER_TASK:-1}" --shard "$k/$n" --resume \
  --out "$dir/part$k.csv" &
pid=$!
requeue() {
  echo "sweep.sbatch: SIGUSR1: stopping shard $k/$n and requeueing it"
  kill -TERM "$pid" 2> /dev/null || true
  wait "$pid" || true
  scontrol requeue "$SLURM_JOB_ID"
  exit 0
}
trap requeue USR1
# wait returns early when a trapped signal arrives; the trap then ends the script.
wait "$pid"
