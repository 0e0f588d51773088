#!/usr/bin/env bash
# Nothing lost: frames appear complete or not at all, even under kill -9; --skip-existing
# resumes; a full or read-only disk is exit 4 with earlier frames intact; outputs never
# replace inputs; --shard splits the frames and GNU parallel over two shards writes the
# same bytes as one serial run.
source "$(dirname "$0")/tap.sh"

DEMO="$REPO_ROOT/scenes/demo.txt"
SIZE=320x180

# decodable PNG: emerald compare reads it (exit 3 when it cannot)
decodes() {
    "$EMERALD" compare "$1" "$1" -q >/dev/null 2>&1
}

# every *.png under a folder decodes; prints how many there are
all_decode() {
    local folder=$1 count=0 broken=0 f
    for f in "$folder"/*.png; do
        [ -e "$f" ] || continue
        count=$((count + 1))
        decodes "$f" || broken=$((broken + 1))
    done
    echo "$count $broken"
}

# ------------------------------------------------------------------ kill -9
for delay in 0.6 1.3 2.1; do
    out="$tmp/killed-$delay"
    "$EMERALD" render "$DEMO" -q -s $SIZE -f 0-99 -o "$out/f_###.png" &
    pid=$!
    sleep "$delay"
    kill -9 "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
    read -r count broken < <(all_decode "$out")
    ok $([ "$broken" -eq 0 ] && echo 0 || echo 1) \
        "kill -9 after ${delay}s: all $count frame files left decode ($broken broken)"
    unlike <(ls "$out" 2>/dev/null) '\.png$.+' "kill -9 after ${delay}s: no partial file under a frame's name"
done

# The kills above may come before the first frame is written (then they check nothing);
# this one waits for the first frame file, so some frames are always there to check.
out="$tmp/killed-after-first"
"$EMERALD" render "$DEMO" -q -s $SIZE -f 0-99 -o "$out/f_###.png" &
pid=$!
for i in $(seq 600); do
    ls "$out"/f_*.png >/dev/null 2>&1 && break
    sleep 0.1
done
kill -9 "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
read -r count broken < <(all_decode "$out")
ok $([ "$count" -gt 0 ] && [ "$broken" -eq 0 ] && echo 0 || echo 1) \
    "kill -9 once a frame is written: $count frame files left, all decode ($broken broken)"

# ------------------------------------------------------------------ --skip-existing resumes
serial="$tmp/serial"
is_exit 0 "a serial run of 100 frames" -- "$EMERALD" render "$DEMO" -q -s $SIZE -f 0-99 -o "$serial/f_###.png"
# the run killed once its first frame was written: a fixed delay could let all 100 frames
# be written first on a fast machine, leaving nothing to resume
resumed="$tmp/killed-after-first"
before=$(ls "$resumed"/*.png 2>/dev/null | wc -l)
ok $([ "$before" -gt 0 ] && [ "$before" -lt 100 ] && echo 0 || echo 1) \
    "the killed run left some frames and not all ($before of 100)"
is_exit 0 "--skip-existing after a kill" \
    -- "$EMERALD" render "$DEMO" -v -s $SIZE -f 0-99 --skip-existing -o "$resumed/f_###.png"
like "$ERR" "emerald: $((100 - before)) frames in" "--skip-existing renders only the $((100 - before)) missing frames"
diff -r --exclude='*.tmp*' "$serial" "$resumed" >/dev/null
ok $? "the resumed sequence is byte-identical to the serial run"

# ------------------------------------------------------------------ shards and GNU parallel
is_exit 0 "--shard 2/3 renders list positions 1, 4, 7, ..." \
    -- "$EMERALD" render "$DEMO" -q -s 32x18 -f 10-19 --shard 2/3 -o "$tmp/shard/f_##.png"
is "$(ls "$tmp/shard" | tr '\n' ' ')" "f_11.png f_14.png f_17.png " "shard 2/3 of 10-19"
# GNU parallel is a dependency (scripts/install-deps.sh): missing, this fails
EMERALD="$EMERALD" "$REPO_ROOT/scripts/render-parallel.sh" 2 "$DEMO" -s $SIZE -f 0-19 \
    -o "$tmp/parallel/f_###.png" >/dev/null 2>&1
ok $? "GNU parallel renders two shards"
same=0
for f in "$serial"/f_0[01]?.png; do
    cmp -s "$f" "$tmp/parallel/$(basename "$f")" || same=1
done
is "$(ls "$tmp/parallel" | wc -l | tr -d ' ')" "20" "the two shards wrote all 20 frames"
ok $same "frames of the two parallel shards are byte-identical to the serial run"

# ------------------------------------------------------------------ inputs are never replaced
cp -r "$REPO_ROOT/scenes" "$tmp/scenes-copy"
texture="$tmp/scenes-copy/demo/floor_diffuse.png"
cp "$texture" "$tmp/texture-before.png"
is_exit 4 "an output named like a texture of the scene is refused" \
    -- "$EMERALD" render "$tmp/scenes-copy/demo.txt" -q -s 32x18 -o "$texture"
like "$ERR" 'is an input of this render' "the message says why"
cmp -s "$texture" "$tmp/texture-before.png"
ok $? "the texture is unchanged"

# ------------------------------------------------------------------ full and read-only disks
small="$tmp/small"
mkdir -p "$small"
if [ "$(id -u)" -eq 0 ] && mount -t tmpfs -o size=300k tmpfs "$small" 2>/dev/null; then
    is_exit 4 "a full disk is exit 4" \
        -- "$EMERALD" render "$DEMO" -q -s 320x180 -f 0-99 -o "$small/f_###.png"
    like "$ERR" 'f_[0-9]{3}\.png: cannot (write|rename)' "the message names the frame"
    read -r count broken < <(all_decode "$small")
    ok $([ "$count" -gt 0 ] && [ "$broken" -eq 0 ] && echo 0 || echo 1) \
        "the $count frames written before the disk filled are intact"
    is "$(ls -a "$small" | grep -c '\.tmp')" "0" "no temporary file is left on the full disk"
    rm -f "$small"/*
    mount -o remount,ro "$small" 2>/dev/null
    is_exit 4 "a read-only file system is exit 4" \
        -- "$EMERALD" render "$DEMO" -q -s 32x18 -o "$small/f.png"
    like "$ERR" 'f\.png: cannot write: Read-only file system' "the message says read-only"
    umount "$small"
else
    skip "mounting a small tmpfs needs root and mount(8) rights" 6
fi

done_testing
