#!/usr/bin/env bash
# render.t: the success paths of the CLI: --help and --version, rendering a tiny scene to
# numbered PNG files, -q and -v, warnings for missing textures, `info` on the demo scene,
# and running from another folder. Tiny sizes only; Mesa llvmpipe is enough.
source "$(dirname "$0")/tap.sh"

VERSION=$(cat "$REPO_ROOT/VERSION")
DEMO="$REPO_ROOT/scenes/demo.txt"
write_quad_scene "$tmp/quad"
SCENE="$tmp/quad/scene.txt"

# ------------------------------------------------------------------ help and version
for help in --help -h help; do
    is_exit 0 "emerald $help" -- "$EMERALD" "$help"
    like "$OUT" '^Usage: emerald COMMAND' "emerald $help: the usage on stdout"
    like "$OUT" '^  render SCENE' "emerald $help: lists render"
    like "$OUT" '^  info SCENE' "emerald $help: lists info"
    empty "$ERR" "emerald $help: nothing on stderr"
done

is_exit 0 "emerald render --help" -- "$EMERALD" render --help
like "$OUT" '^Usage: emerald render SCENE' "render --help: the usage on stdout"
for option in --output --frames --size --ssao --ssao-samples --ssao-radius --ssao-bias \
    --ssao-blur --ambient --background --camera-path --fov --time-step --no-cull \
    --asset-root --gpu --quiet --verbose --help; do
    like "$OUT" "^ +(-[a-z], )?$option( |$)" "render --help lists $option"
done
empty "$ERR" "render --help: nothing on stderr"

is_exit 0 "emerald info --help" -- "$EMERALD" info -h
like "$OUT" '^Usage: emerald info SCENE' "info --help: the usage on stdout"
like "$OUT" '--asset-root DIR' "info --help lists --asset-root"

is_exit 0 "emerald --version" -- "$EMERALD" --version
is "$(cat "$OUT")" "emerald $VERSION" "--version prints 'emerald X.Y.Z' from VERSION"

# ------------------------------------------------------------------ a tiny render
is_exit 0 "render 3 frames of a quad at 32x24" \
    -- "$EMERALD" render "$SCENE" -s 32x24 -f 0-2 -o "$tmp/out/f_##.png"
empty "$ERR" "render: nothing on stderr when stderr is no terminal"
empty "$OUT" "render: nothing on stdout"
for frame in 00 01 02; do
    is_png "$tmp/out/f_$frame.png" 32x24 "f_$frame.png is a 32x24 RGB PNG"
done
is "$(cd "$tmp/out" && echo *)" "f_00.png f_01.png f_02.png" \
    "the folder it made holds f_00..f_02.png and no temporary file"
grep -a -q "Software.emerald $VERSION" "$tmp/out/f_01.png"
ok $? "PNG text chunk Software = emerald $VERSION"
grep -a -q "Source.$SCENE" "$tmp/out/f_01.png"
ok $? "PNG text chunk Source = the scene path"
grep -a -q "Frame.1" "$tmp/out/f_01.png"
ok $? "PNG text chunk Frame = 1"

# A frame number longer than its run of # is written in full.
is_exit 0 "render frame 12 with one #" -- "$EMERALD" render "$SCENE" -s 32x24 -f 12 -o "$tmp/long/f_#.png"
is "$(cd "$tmp/long" 2>/dev/null && echo *)" "f_12.png" "frame 12 of f_#.png is f_12.png"

# The same command writes the same bytes.
is_exit 0 "render frame 1 again" -- "$EMERALD" render "$SCENE" -s 32x24 -f 1 -o "$tmp/again/f_##.png"
cmp -s "$tmp/out/f_01.png" "$tmp/again/f_01.png"
ok $? "the same frame rendered twice is byte-identical"

# ------------------------------------------------------------------ warnings, -q and -v
T="$tmp/texture"
write_quad_scene "$T"
printf 'newmtl grey\nKd 0.7 0.6 0.5\nmap_Kd missing_texture.png\n' >"$T/quad.mtl"
is_exit 0 "render with a missing texture" -- "$EMERALD" render "$T/scene.txt" -s 32x24 -o "$T/out.png"
like "$ERR" '^emerald: warning: .*missing_texture\.png' "missing texture: a warning names it"
is_png "$T/out.png" 32x24 "missing texture: the frame is written anyway"
is_exit 0 "info with a missing texture" -- "$EMERALD" info "$T/scene.txt"
like "$ERR" '^emerald: warning: .*missing_texture\.png' "info: missing texture: a warning names it"

is_exit 0 "render -q with a missing texture" -- "$EMERALD" render "$T/scene.txt" -q -s 32x24 -o "$T/quiet.png"
empty "$ERR" "-q: nothing on stderr"
empty "$OUT" "-q: nothing on stdout"
is_png "$T/quiet.png" 32x24 "-q: the frame is written"

is_exit 0 "render -v" -- "$EMERALD" render "$SCENE" -v -s 32x24 -o "$tmp/verbose.png"
like "$ERR" '^emerald: EGL .*: .+, OpenGL [0-9]' "-v prints the EGL platform, GL renderer and version"
like "$ERR" '^emerald: .*1 instances, 1 lights; 1 frames at 32x24; SSAO on \(16 samples' \
    "-v prints the settings"
like "$ERR" '^emerald: 1 frames in [0-9.]+ s' "-v prints the time taken"
empty "$OUT" "-v: nothing on stdout"

# Options that change the image but not the size are accepted.
is_exit 0 "render with every shading option" \
    -- "$EMERALD" render "$SCENE" -q -s 40x30 --ssao off --ssao-samples 8 --ssao-radius 2 \
    --ssao-bias 0.05 --ssao-blur off --ambient 0.2 --background 0.1,0.2,0.3 --fov 45 \
    --time-step 0.5 --no-cull -o "$tmp/options.png"
is_png "$tmp/options.png" 40x30 "every shading option: a 40x30 PNG"

# --gpu 0 and EMERALD_GPU pick an EGL device. Skipped only where emerald says (exit 5)
# that there is no usable context on device 0; any other failure of --gpu fails.
"$EMERALD" render "$SCENE" -q -s 32x24 --gpu 0 -o "$tmp/gpu0.png" 2>"$tmp/gpu0.err"
gpu_status=$?
if [ "$gpu_status" -eq 5 ] && grep -q 'no usable OpenGL context' "$tmp/gpu0.err"; then
    skip "no EGL device 0 here: $(head -n 1 "$tmp/gpu0.err")" 2
else
    is "$gpu_status" 0 "--gpu 0 renders (exit 0)"
    is_png "$tmp/gpu0.png" 32x24 "--gpu 0 renders on EGL device 0"
fi

# ------------------------------------------------------------------ info on the demo scene
is_exit 0 "info scenes/demo.txt" -- "$EMERALD" info "$DEMO"
like "$OUT" "^scene: $DEMO\$" "info: the scene line"
like "$OUT" '^models: [0-9]+ files, 28 instances \(11 lit, 17 flat\)' "info: models line"
like "$OUT" '^  .*demo/crate\.obj: [0-9]+ meshes, [0-9]+ triangles, [0-9]+ materials, 5 instances' \
    "info: one line per model file"
like "$OUT" '^meshes: [0-9]+' "info: meshes line"
like "$OUT" '^triangles: [1-9][0-9]*' "info: triangles line"
like "$OUT" '^lights: 18 \(1 free, 17 attached to models\)' "info: 18 lights"
like "$OUT" '^paths: 5$' "info: 5 paths"
like "$OUT" '^camera: position on path 0 from 0, looking at path 1 from 0' "info: camera line"
like "$OUT" '^bounding sphere: center \(-?[0-9.e+-]+, -?[0-9.e+-]+, -?[0-9.e+-]+\), radius [0-9.]+' \
    "info: bounding sphere line"
empty "$ERR" "info: nothing on stderr"

# ------------------------------------------------------------------ from any folder
mkdir -p "$tmp/elsewhere"
cd "$tmp/elsewhere" || exit 1
is_exit 0 "render the demo from another folder (built-in shaders)" \
    -- "$EMERALD" render "$DEMO" -q -s 160x90 -f 5 -o "frames/demo_####.png"
is_png "$tmp/elsewhere/frames/demo_0005.png" 160x90 "demo frame 5 is a 160x90 PNG"
cd "$tmp" || exit 1

# ------------------------------------------------------------------ orbit of a scene
is_exit 0 "--orbit works for scene files: frames 0 to N-1 by default" \
    -- "$EMERALD" render "$DEMO" -q -s 32x18 --orbit 3 -o "$tmp/orbit/o_#.png"
is "$(ls "$tmp/orbit" | tr '\n' ' ')" "o_0.png o_1.png o_2.png " "--orbit 3 writes 3 frames"
is_exit 0 "emerald path --dump - writes CSV to stdout" \
    -- "$EMERALD" path "$DEMO" -f 0-2 --path-param centripetal --constant-speed --dump -
like "$OUT" '^frame,time,position_x,position_y,position_z,target_x,target_y,target_z$' "path: CSV header"
is "$(grep -c '^[0-9]' "$OUT")" "3" "path: one row per frame"

# ------------------------------------------------------------------ progress on a terminal
# script(1) gives the command a pseudo-terminal, so stderr is a TTY as in a user's shell;
# it comes with bsdutils, which scripts/install-deps.sh installs: missing, it fails.
command -v script >/dev/null 2>&1
ok $? "script(1) is installed (bsdutils, scripts/install-deps.sh)"
script -qec "$EMERALD render '$DEMO' -s 32x18 -f 0-3 -o '$tmp/tty/f_#.png'" "$tmp/tty.log" \
    >/dev/null 2>&1
ok $? "render on a terminal succeeds"
like "$tmp/tty.log" '4/4 frames +[0-9.]+ frames/s +[0-9]+:[0-9]{2}:[0-9]{2} left' \
    "a terminal gets a progress bar with frame count, frames/s and time left"
script -qec "$EMERALD render '$DEMO' -q -s 32x18 -f 0-1 -o '$tmp/tty/q_#.png'" "$tmp/tty-q.log" \
    >/dev/null 2>&1
unlike "$tmp/tty-q.log" 'frames/s' "-q: no progress bar on a terminal"
is_exit 0 "render without a terminal" \
    -- "$EMERALD" render "$DEMO" -s 32x18 -f 0-1 -o "$tmp/tty/p_#.png"
unlike "$ERR" 'frames/s' "no progress bar when stderr is not a terminal"

done_testing
