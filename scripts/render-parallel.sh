#!/bin/sh
# render-parallel.sh: spreads one frame sequence over processes with GNU parallel, one
# `emerald render --shard K/N` each. Every shard writes its own frames (list positions
# K-1, K-1+N, ...), so the shards never touch the same file, and a frame is the same
# bytes whichever process renders it.
#
#   scripts/render-parallel.sh N SCENE -f 0-239 -o out/frame_####.png [render options]
#       N shards on this machine, N at a time.
#   SSHLOGIN=4/host1,4/host2 scripts/render-parallel.sh 8 SCENE -f 0-239 -o /shared/out/f_####.png
#       the same over hosts (GNU parallel's --sshlogin: "jobs/host" entries); every host
#       needs emerald on its PATH and the scene and output folder at the same paths.
#
# Re-running with --skip-existing after an interruption renders only the missing frames.
set -eu
if [ $# -lt 2 ]; then
    echo "usage: $0 SHARDS SCENE [emerald render options]" >&2
    exit 2
fi
shards=$1
shift
emerald=${EMERALD:-emerald}
if [ -n "${SSHLOGIN:-}" ]; then
    set -- --sshlogin "$SSHLOGIN" "$emerald" render "$@" -q --shard {}/"$shards"
else
    set -- --jobs "$shards" "$emerald" render "$@" -q --shard {}/"$shards"
fi
seq 1 "$shards" | parallel --halt now,fail=1 "$@"
