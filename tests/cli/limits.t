#!/usr/bin/env bash
# A frame size that cannot work is refused at once with exit 2, before any buffer is
# allocated, naming the size asked for and the limit: the driver's largest texture (a
# proxy-texture check, under the GL limits) and the memory available (ulimit -v here,
# MemAvailable and the cgroup's memory.max elsewhere). Sizes that fit still render.
source "$(dirname "$0")/tap.sh"

write_quad_scene "$tmp/quad"
SCENE="$tmp/quad/scene.txt"

# refused FOLDER DESCRIPTION MESSAGE_REGEX MESSAGE_DESCRIPTION -- COMMAND...: exit 2, the
# message, and nothing written under FOLDER
refused() {
    local folder=$1 description=$2 regex=$3 what=$4
    shift 4
    is_exit 2 "$description" "$@"
    like "$ERR" "$regex" "$what"
    ok $([ ! -e "$folder" ] && echo 0 || echo 1) "nothing is written"
}

# ------------------------------------------------------------------ the driver's limit
refused "$tmp/big" "-s 12000x12000: over what llvmpipe takes for one RGBA32F texture" \
    '^emerald: error: --size 12000x12000: the driver refuses a 12000x12000 GL_RGBA32F .*target \([0-9.]+ GiB\); at this width it takes at most 12000x[0-9]+$' \
    "the message names the size and the largest one the driver takes" \
    -- "$EMERALD" render "$SCENE" -s 12000x12000 -o "$tmp/big/f.png"
is_exit 2 "sweep --set size=12000x12000 is refused the same way" \
    -- "$EMERALD" sweep "$SCENE" --set size=64x36,12000x12000 --repeat 1 --warmup 0
like "$ERR" '^emerald: error: --size 12000x12000: the driver refuses' "sweep: the message names the size"

# ------------------------------------------------------------------ the tiles' light masks
# one bit per light per 16x16 tile must fit one storage buffer (llvmpipe: 128 MiB), for
# every light of the scene, checked before any frame: these are far out of view, so that
# the render would be short should the refusal ever be lost
{ cat "$SCENE"; echo "[lights]"
  for i in $(seq 0 19999); do echo "$((i % 100)) 100000 $((i / 100)) | 0.1 0.1 0.1"; done
} >"$tmp/quad/many-lights.txt"
refused "$tmp/lights" \
    "-s 4096x4096 with 20001 lights (its one and 20000 more): over the storage buffer limit" \
    '^emerald: error: --size 4096x4096: 20001 lights need 169345024 bytes of tile light masks for the tiled lighting pass, over GL_MAX_SHADER_STORAGE_BLOCK_SIZE \([0-9]+\); render smaller or with fewer lights$' \
    "the message names the size, the lights, the bytes and the limit" \
    -- "$EMERALD" render "$tmp/quad/many-lights.txt" -s 4096x4096 -o "$tmp/lights/f.png"
is_exit 0 "the same lights at 64x36 render" \
    -- "$EMERALD" render "$tmp/quad/many-lights.txt" -q -s 64x36 -o "$tmp/lights-small.png"

# ------------------------------------------------------------------ memory
# 8000x8000 is within every GL limit of llvmpipe but needs about 5.3 GiB
if { bash -c 'ulimit -v 4000000 && exec "$0" --version' "$EMERALD"; } >/dev/null 2>&1; then
    refused "$tmp/mem" "-s 8000x8000 under ulimit -v 4000000: not enough memory" \
        '^emerald: error: --size 8000x8000: the render targets and frame buffers need about 5\.[0-9]+ GiB, but [0-3]\.[0-9]+ GiB of memory is available \(left under ulimit -v\)$' \
        "the message names both numbers and where the limit comes from" \
        -- bash -c 'ulimit -v 4000000 && exec "$0" render "$1" -s 8000x8000 -o "$2"' \
        "$EMERALD" "$SCENE" "$tmp/mem/f.png"
    # GTAO at full size makes five targets more (about 32 bytes a pixel): at 6000x6000
    # about 1.07 GiB more than the hemisphere's 2.98 GiB
    for ao in "hemisphere 2" "gtao 4"; do
        set -- $ao
        refused "$tmp/mem-$1" "-s 6000x6000 --ao $1 under ulimit -v 3000000: not enough memory" \
            "^emerald: error: --size 6000x6000: the render targets and frame buffers need about $2\\.[0-9]+ GiB, but" \
            "--ao $1 at full size: about $2.x GiB" \
            -- bash -c 'ulimit -v 3000000 && exec "$0" render "$1" -s 6000x6000 --ao "$2" -o "$3"' \
            "$EMERALD" "$SCENE" "$1" "$tmp/mem-$1/f.png"
    done
    is_exit 0 "a small frame under the same ulimit -v renders" \
        -- bash -c 'ulimit -v 4000000 && exec "$0" render "$1" -q -s 64x36 -o "$2"' \
        "$EMERALD" "$SCENE" "$tmp/small/f.png"
else
    skip "this build cannot start under ulimit -v (a sanitizer build reserves more)" 10
fi

# ------------------------------------------------------------------ what fits
is_exit 0 "a 16384x8 frame (the longest side) still renders" \
    -- "$EMERALD" render "$SCENE" -q -s 16384x8 -o "$tmp/wide.png"
is_png "$tmp/wide.png" 16384x8 "the wide frame is written"

done_testing
