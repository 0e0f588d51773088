#!/bin/sh
# render-slurm.sh: a Slurm job array over the shards of one frame sequence. Each array
# task renders shard SLURM_ARRAY_TASK_ID of SLURM_ARRAY_TASK_COUNT (emerald's --shard
# K/N: list positions K-1, K-1+N, ...), so the tasks never write the same file.
#
#   sbatch --array=1-16 scripts/render-slurm.sh scenes/demo.txt -f 0-2399 -o out/f_####.png
#
# A task that fails can be re-run alone; with --skip-existing only its missing frames
# are rendered.
#SBATCH --job-name=emerald
#SBATCH --cpus-per-task=2
#SBATCH --output=emerald-%A_%a.log
set -eu
: "${SLURM_ARRAY_TASK_ID:?run this with sbatch --array=1-N}"
count=${SLURM_ARRAY_TASK_COUNT:-}
if [ -z "$count" ]; then
    echo "render-slurm.sh: SLURM_ARRAY_TASK_COUNT is not set (Slurm 18+ sets it)" >&2
    exit 2
fi
exec "${EMERALD:-emerald}" render "$@" -q --shard "$SLURM_ARRAY_TASK_ID/$count"
