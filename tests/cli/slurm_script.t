#!/usr/bin/env bash
# scripts/render-slurm.sh without Slurm: the array variables Slurm sets, for arrays of
# any base and step, become --shard K/N with K from 1 to N; no -q (warnings stay in the
# task's log); a list with no even step is refused. EMERALD is a stub that prints its
# arguments. (make farm-check runs the script under a real slurmctld and slurmd.)
source "$(dirname "$0")/tap.sh"

SCRIPT="$REPO_ROOT/scripts/render-slurm.sh"
printf '#!/bin/sh\necho "$@"\n' >"$tmp/stub"
chmod +x "$tmp/stub"

# task ID MIN MAX STEP COUNT: the stub's arguments for that task
task() {
    env -u SLURM_ARRAY_TASK_STEP EMERALD="$tmp/stub" SLURM_ARRAY_TASK_ID=$1 SLURM_ARRAY_TASK_MIN=$2 \
        SLURM_ARRAY_TASK_MAX=$3 ${4:+SLURM_ARRAY_TASK_STEP=$4} SLURM_ARRAY_TASK_COUNT=$5 \
        sh "$SCRIPT" scene.txt -f 0-99 -o out/f_###.png 2>"$ERR"
}

shards() { # MIN MAX STEP COUNT IDS...: the shards of those tasks
    local min=$1 max=$2 step=$3 count=$4 got="" id
    shift 4
    for id in "$@"; do
        got="$got $(task "$id" "$min" "$max" "$step" "$count" | sed 's/.*--shard //')"
    done
    echo "$got"
}

is "$(task 0 0 3 1 4)" "render scene.txt -f 0-99 -o out/f_###.png --shard 1/4" \
    "--array=0-3, task 0: shard 1/4, the arguments passed on, no -q"
is "$(shards 0 3 1 4 0 1 2 3)" " 1/4 2/4 3/4 4/4" "--array=0-3: shards 1/4 to 4/4"
is "$(shards 1 4 1 4 1 2 3 4)" " 1/4 2/4 3/4 4/4" "--array=1-4: shards 1/4 to 4/4"
is "$(shards 10 13 1 4 10 13)" " 1/4 4/4" "--array=10-13: shards 1/4 and 4/4 at the ends"
is "$(shards 0 6 2 4 0 2 4 6)" " 1/4 2/4 3/4 4/4" "--array=0-6:2: shards 1/4 to 4/4"
is "$(shards 1 4 '' '' 1 4)" " 1/4 4/4" "no SLURM_ARRAY_TASK_COUNT: N from MIN and MAX"
task 4 1 9 '' 3 >/dev/null
is "$?" "2" "--array=1,4,9 (no even step) is refused (exit 2)"
like "$ERR" 'not an evenly spaced range' "... saying why"
env -u SLURM_ARRAY_TASK_ID sh "$SCRIPT" scene.txt >/dev/null 2>"$ERR"
ok $([ $? -ne 0 ] && echo 0 || echo 1) "outside an array job it stops"
like "$ERR" 'sbatch --array' "... pointing to sbatch --array"

done_testing
