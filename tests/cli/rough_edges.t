#!/usr/bin/env bash
# The rough edges a new user hit: the progress bar fits the terminal, -v counts what this
# process renders (after repeats, --shard and --skip-existing), an empty shard says so,
# --up is refused for scene files, a frame listed twice is rendered once with a warning,
# sweep takes comma-valued options split at ';', and an empty scene is exit 3.
source "$(dirname "$0")/tap.sh"

DEMO="$REPO_ROOT/scenes/demo.txt"
write_quad_scene "$tmp/quad"

# ------------------------------------------------------------------ progress bar width
# script(1) gives a pseudo-terminal; stty sets its width. Every redraw of the line
# (between carriage returns) must fit in one column less than the terminal.
longest_redraw() {
    tr '\r' '\n' <"$1" | sed 's/\x1b\[K//g' | grep 'frames/s' | awk '{ if (length($0) > n) n = length($0) } END { print n + 0 }'
}
if command -v script >/dev/null 2>&1; then
    for columns in 40 60 120; do
        script -qec "stty cols $columns; $EMERALD render '$DEMO' -s 16x8 -f 0-3 -o '$tmp/tty/f_#.png'" \
            "$tmp/tty$columns.log" >/dev/null 2>&1
        longest=$(longest_redraw "$tmp/tty$columns.log")
        ok $([ "$longest" -gt 0 ] && [ "$longest" -lt "$columns" ] && echo 0 || echo 1) \
            "a $columns-column terminal: the progress line is at most $((columns - 1)) wide ($longest)"
    done
    like "$tmp/tty120.log" '\[#{30}\] 4/4 frames' "a wide terminal gets the full 30-column bar"
    like "$tmp/tty60.log" '\[#{3,29}\] 4/4 frames' "a narrower one a shorter bar"
else
    skip "script(1) is not installed" 5
fi

# ------------------------------------------------------------------ -v counts
is_exit 0 "-v with --shard 2/3 of 10 frames" \
    -- "$EMERALD" render "$DEMO" -v -s 16x8 -f 0-9 --shard 2/3 -o "$tmp/v/f_#.png"
like "$ERR" 'lights; 3 frames at 16x8' "-v: the settings line counts the shard's 3 frames"
like "$ERR" '^emerald: frames: 10 listed, 3 in shard 2/3: 3 to render$' "-v: how 10 became 3"
like "$ERR" '^emerald: 3 frames in ' "-v: 3 frames rendered"
is_exit 0 "-v --skip-existing over the same 10 frames" \
    -- "$EMERALD" render "$DEMO" -v -s 16x8 -f 0-9 --skip-existing -o "$tmp/v/f_#.png"
like "$ERR" 'lights; 7 frames at 16x8' "-v: the settings line counts the 7 missing frames"
like "$ERR" '^emerald: frames: 10 listed, 3 already written \(--skip-existing\): 7 to render$' \
    "-v: how 10 became 7"
is_exit 0 "-v --skip-existing when every frame exists" \
    -- "$EMERALD" render "$DEMO" -v -s 16x8 -f 0-9 --skip-existing -o "$tmp/v/f_#.png"
like "$ERR" '^emerald: 0 frames to render: all 10 frame files +exist' "-v: all exist"

# ------------------------------------------------------------------ an empty shard
is_exit 0 "-f 0-1 --shard 3/3: an empty shard is not an error" \
    -- "$EMERALD" render "$DEMO" -s 16x8 -f 0-1 --shard 3/3 -o "$tmp/e/f_#.png"
like "$ERR" '^emerald: warning: --shard 3/3: the list has 2 distinct frames, none of them at this shard.s positions; nothing to render$' \
    "the empty shard says why"
unlike "$ERR" 'exist' "... and does not claim that frame files exist"
ok $([ ! -e "$tmp/e" ] && echo 0 || echo 1) "nothing is written"

# ------------------------------------------------------------------ --up
is_exit 2 "--up z on a scene file is refused" -- "$EMERALD" render "$DEMO" --up z -o "$tmp/up.png"
like "$ERR" '^emerald: error: --up: only for a model file; .*demo\.txt is a scene file' "... saying why"
is_exit 2 "--up y on a scene file too" -- "$EMERALD" render "$DEMO" --up y -o "$tmp/up.png"
is_exit 0 "--up z on a model file renders" -- "$EMERALD" render "$tmp/quad/quad.obj" -q --up z -s 16x8 -o "$tmp/up.png"

# ------------------------------------------------------------------ a frame listed twice
is_exit 0 "-f 1,1,1 --timings" \
    -- "$EMERALD" render "$DEMO" -v -s 16x8 -f 1,1,1 --timings "$tmp/twice/t.csv" -o "$tmp/twice/f_#.png"
like "$ERR" '^emerald: warning: --frames 1,1,1: frame 1 is listed more than once; each frame is rendered once$' \
    "a warning names the frame"
like "$ERR" '^emerald: 1 frames in ' "frame 1 is rendered once"
is "$(($(wc -l <"$tmp/twice/t.csv") - 1))" "1" "one timing row"
is_exit 0 "-f 0-5,2-3 --shard 2/2: the repeats are rendered by no shard" \
    -- "$EMERALD" render "$DEMO" -q -s 16x8 -f 0-5,2-3 --shard 2/2 -o "$tmp/twice2/f_#.png"
"$EMERALD" render "$DEMO" -q -s 16x8 -f 0-5,2-3 --shard 1/2 -o "$tmp/twice2/f_#.png"
is "$(ls "$tmp/twice2" | tr '\n' ' ')" "f_0.png f_1.png f_2.png f_3.png f_4.png f_5.png " \
    "the two shards wrote frames 0 to 5 once each"
is_exit 0 "-f 0-3,5 lists no frame twice" -- "$EMERALD" render "$DEMO" -s 16x8 -f 0-3,5 -o "$tmp/once/f_#.png"
unlike "$ERR" 'listed more than once' "no warning"

# ------------------------------------------------------------------ sweep of comma values
is_exit 0 "sweep --set 'background=0,0,0;1,1,1'" \
    -- "$EMERALD" sweep "$tmp/quad/scene.txt" --set 'background=0,0,0;1,1,1' --set size=16x8 \
    --repeat 1 --warmup 0
is "$(cut -d, -f1 "$OUT" | head -n 1)" "background" "the CSV header"
like "$OUT" '^"0,0,0",16x8,1,' "the first row: background 0,0,0 as one quoted cell"
like "$OUT" '^"1,1,1",16x8,1,' "the second row: background 1,1,1"
is "$(wc -l <"$OUT" | tr -d ' ')" "3" "two combinations"
is_exit 2 "a bad value between the ';' is refused" \
    -- "$EMERALD" sweep "$tmp/quad/scene.txt" --set 'background=0,0,0;1,1' --repeat 1
like "$ERR" 'background' "... naming the option"

# ------------------------------------------------------------------ an empty scene
printf '# lights and a camera, nothing to draw\n[lights]\n0 0 3 | 1 1 1\n[camera]\nposition 0 0 4\nlook_at 0 0 0\n' >"$tmp/empty.txt"
is_exit 3 "a scene with no [models] and no [flat] instance" -- "$EMERALD" render "$tmp/empty.txt" -o "$tmp/empty/f.png"
like "$ERR" '^emerald: error: .*empty\.txt: the scene has no \[models\] and no \[flat\] instance: nothing to render$' \
    "... says so"
ok $([ ! -e "$tmp/empty" ] && echo 0 || echo 1) "nothing is written"
: >"$tmp/blank.txt"
is_exit 3 "an empty file" -- "$EMERALD" render "$tmp/blank.txt" -o "$tmp/empty/f.png"
is_exit 0 "path still follows the camera of an empty scene" -- "$EMERALD" path "$tmp/empty.txt" --dump -

# a frame listed twice is one frame: a name without '#' is enough for it
is_exit 0 "-f 1,1 with a name without #" -- "$EMERALD" render "$DEMO" -f 1,1 -s 32x18 -q -o "$tmp/still.png"
ok $([ -f "$tmp/still.png" ]; echo $?) "-f 1,1: the one frame is written"
is_exit 2 "-f 1,2 with a name without # is still refused" -- "$EMERALD" render "$DEMO" -f 1,2 -s 32x18 -q -o "$tmp/still2.png"

done_testing
