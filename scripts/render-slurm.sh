#!/bin/sh
# render-slurm.sh: a Slurm job array over the shards of one frame sequence. The array's
# tasks, numbered from any base and with any step (--array=0-15, --array=1-16,
# --array=0-30:2), become emerald's shards 1/N to N/N (--shard K/N: list positions K-1,
# K-1+N, ...), so together they render every frame once and never write the same file.
#
#   sbatch --array=0-15 scripts/render-slurm.sh scenes/demo.txt -f 0-2399 -o out/f_####.png
#
# Warnings (a missing texture, ...) go to each task's log, emerald-JOB_TASK.log. A task
# that fails or is pre-empted (SIGTERM: emerald finishes the frame in flight and exits
# 143) can be re-run alone; with --skip-existing only its missing frames are rendered.
# EMERALD names the binary (default: emerald on the PATH).
#SBATCH --job-name=emerald
#SBATCH --cpus-per-task=2
#SBATCH --output=emerald-%A_%a.log
set -eu
: "${SLURM_ARRAY_TASK_ID:?run this with sbatch --array=FIRST-LAST}"
min=${SLURM_ARRAY_TASK_MIN:-}
max=${SLURM_ARRAY_TASK_MAX:-}
step=${SLURM_ARRAY_TASK_STEP:-1}
count=${SLURM_ARRAY_TASK_COUNT:-}
if [ -z "$min" ] || { [ -z "$max" ] && [ -z "$count" ]; }; then
    echo "render-slurm.sh: SLURM_ARRAY_TASK_MIN and SLURM_ARRAY_TASK_MAX (or _COUNT) are not set (Slurm 18+ sets them)" >&2
    exit 2
fi
[ "$step" -ge 1 ] 2>/dev/null || step=1
[ -n "$count" ] || count=$(((max - min) / step + 1))
[ -n "$max" ] || max=$((min + (count - 1) * step))
offset=$((SLURM_ARRAY_TASK_ID - min))
# A list such as --array=1,4,9 has no even step: its tasks cannot be numbered 1..N.
if [ $((min + (count - 1) * step)) -ne "$max" ] || [ $((offset % step)) -ne 0 ] ||
    [ "$offset" -lt 0 ]; then
    echo "render-slurm.sh: task $SLURM_ARRAY_TASK_ID of an array of $count tasks from $min to $max" \
        "(step $step) is not an evenly spaced range; use --array=FIRST-LAST[:STEP]" >&2
    exit 2
fi
exec "${EMERALD:-emerald}" render "$@" --shard "$((offset / step + 1))/$count"
