#!/usr/bin/env bash
# lighting.t: the two deferred lighting passes (issue 12, item 1): --lighting fragment
# (full screen, every light in view at every pixel) and tiled (a compute pass culls the
# lights per tile, a full-screen pass shades with each tile's) give the same bytes; auto
# takes the fragment pass for few lights in view and the tiled one for many, as -v says;
# the fragment pass has the lights unrolled from a run's second frame with the same count
# in view (at most 64 lights, 4 counts a run; its tone mapping, transfer and emission as
# constants), with the same bytes; bad values are errors with their exit status.
source "$(dirname "$0")/tap.sh"

DEMO="$REPO_ROOT/scenes/demo.txt"
MANY="$REPO_ROOT/bench/lights.txt" # 1024 lights, attached to moving markers
render() { "$EMERALD" render "$@" -q -s 160x90; }
# the -v line that counts the frames each pass lit
passes() { "$EMERALD" render "$@" -v --no-write -s 64x36 -o "$tmp/v_#.png" 2>&1 |
    sed -n 's/^emerald: lighting pass: //p'; }

is_exit 2 "--lighting bogus" -- "$EMERALD" render "$DEMO" --lighting bogus -o "$tmp/u.png"
like "$ERR" '^emerald: error: --lighting: expected one of auto, fragment, tiled, found "bogus"' \
    "--lighting bogus: message"
printf '[render]\nlighting fancy\n[models]\n%s 0 0 0 | 0 0 0 | 1 | -1 0 | 0\n' \
    "$REPO_ROOT/scenes/demo/crate.obj" >"$tmp/bad.txt"
is_exit 3 "[render] lighting fancy" -- "$EMERALD" render "$tmp/bad.txt" -o "$tmp/u.png"
like "$ERR" "^emerald: error: $tmp/bad.txt:2:10: lighting: expected one of auto, fragment, tiled, found \"fancy\"" \
    "[render] lighting fancy: FILE:LINE:COL message"
[ ! -e "$tmp/u.png" ]
ok $? "no output file after the errors"

# Same bytes: PNG files byte for byte (same scene path, so the same metadata), and the
# HDR image (32-bit float EXR) value for value.
# both_paths_alike SIZE SCENE ARGS...: the frames ARGS name rendered at SIZE with
# --lighting fragment and with tiled; true where each pair of PNG files is the same bytes
both_paths_alike() {
    local size=$1
    shift
    rm -rf "$tmp/fs" "$tmp/ts"
    "$EMERALD" render "$@" -q -s "$size" --lighting fragment -o "$tmp/fs/x_###.png" &&
        "$EMERALD" render "$@" -q -s "$size" --lighting tiled -o "$tmp/ts/x_###.png" &&
        [ -n "$(ls "$tmp/fs")" ] && diff -r "$tmp/fs" "$tmp/ts" >/dev/null
}
for frame in 0 7; do
    both_paths_alike 160x90 "$DEMO" -f $frame
    ok $? "demo frame $frame: fragment and tiled give the same bytes"
done
# the AO term at half size, upsampled by each pass's own variant
both_paths_alike 160x90 "$DEMO" -f 0 --ssao-resolution half
ok $? "demo, --ssao-resolution half: fragment and tiled give the same bytes"
render "$DEMO" -f 3 --lighting fragment --exr-float -o "$tmp/f.exr" &&
    render "$DEMO" -f 3 --lighting tiled --exr-float -o "$tmp/t.exr" &&
    "$EMERALD" compare "$tmp/f.exr" "$tmp/t.exr" --fail 0 >"$tmp/cmp.txt"
ok $? "demo HDR (EXR float): fragment and tiled give the same values"
like "$tmp/cmp.txt" '^max abs error[[:space:]]+0[[:space:]]*$' "demo HDR: max abs error 0"
for args in "--lights 48" "--lights 48 --transparent" "--lights 200 --no-cull"; do
    both_paths_alike 160x90 "$MANY" -f 2 $args
    ok $? "attached lights ($args): fragment and tiled give the same bytes"
done
# small spheres, where the tiles cull (each tile keeps a few of the 400); at 636x358 the
# right and bottom tiles are partial: a light missing from a tile it reaches changes bytes
for frame in 0 9; do
    both_paths_alike 636x358 "$MANY" -f $frame --lights 400 --light-cutoff 0.004
    ok $? "400 small lights, frame $frame: fragment and tiled give the same bytes"
done

# Sequences, where the fragment pass has the lights unrolled from the second frame
both_paths_alike 160x90 "$DEMO" -f 0-3
ok $? "demo frames 0-3 (18 lights unrolled from frame 1): fragment and tiled give the same bytes"
both_paths_alike 160x90 "$DEMO" -f 0-2 --ssao-resolution half
ok $? "demo frames 0-2, --ssao-resolution half: fragment and tiled give the same bytes"
# the unrolled program is built with the tone mapping, transfer and emission as constants
# (programs.c), where the tiled pass reads uniforms
for args in "--tonemap aces --exposure 1" "--tonemap reinhard" "--transfer linear"; do
    both_paths_alike 160x90 "$DEMO" -f 0-2 $args
    ok $? "demo frames 0-2 ($args): fragment and tiled give the same bytes"
done
both_paths_alike 160x90 "$REPO_ROOT/../shared/models/lantern/Lantern.gltf" --orbit 3
ok $? "Lantern's orbit (an emissive map), 3 frames: fragment and tiled give the same bytes"
# 64 lights (the most unrolled) whose spheres leave the view one by one over frames 54-79:
# unrolled where a count holds for two frames, while the run has programs for at most 4
VARYING="--lights 64 --light-cutoff 0.02 -f 50-79"
both_paths_alike 96x54 "$MANY" $VARYING
ok $? "64 to 53 lights in view, frames 50-79: fragment and tiled give the same bytes"
"$EMERALD" render "$MANY" $VARYING --lighting fragment -s 64x36 --no-write -v \
    --timings "$tmp/varying.csv" -o "$tmp/v_#.png" 2>"$tmp/varying.txt"
# the frames the rule above unrolls, from the counts in view (lights_shaded)
unrolled=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "lights_shaded") c = i; prev = -1 }
    NR > 1 { n = $c
             if (n == prev && n <= 64 && (n in built || built_count < 4)) {
                 if (!(n in built)) { built[n] = 1; built_count++ }
                 unrolled++
             }
             prev = n }
    END { print unrolled + 0 }' "$tmp/varying.csv")
[ "$unrolled" -gt 0 ] && [ "$unrolled" -lt 29 ]
ok $? "frames 50-79: some frames unrolled, not all ($unrolled)"
like "$tmp/varying.txt" "^emerald: lighting pass: fragment in 30 frames \($unrolled with the lights unrolled\), tiled in 0\$" \
    "frames 50-79: -v counts the frames with the lights unrolled"

# More lights than one of the culling pass's chunks (4096 lights) and summary words
# (1024): culled tiles against --no-cull, which keeps every light in every tile, and
# against the fragment pass, which reads all 5000 from the same buffer texture. 5000 dim
# lights on a grid just in front of a quad, all in view, each reaching about 0.3 units
# with this falloff (about 50 at a pixel, none saturating it).
write_quad_scene "$tmp/quad"
{ printf '[render]\nattenuation 1 0 20\n[camera]\nposition 0 0 4\nlook_at 0 0 0\n'
  printf '[models]\nquad.obj 0 0 0 | 0 0 0 | 1 | -1 0 | 0\n[lights]\n'
  awk 'BEGIN { for (i = 0; i < 5000; i++)
      printf "%.3f %.3f 0.1 | %.3f 0.01 %.3f\n", -3.5 + (i % 100) * 0.07,
          -1.75 + int(i / 100) * 0.07, (i % 7) * 0.002, (i % 3) * 0.005 }'
} >"$tmp/quad/lights.txt"
for res in full half; do
    render "$tmp/quad/lights.txt" --light-cutoff 0.004 --ssao-resolution $res \
        -o "$tmp/t/quad-$res.png" &&
        render "$tmp/quad/lights.txt" --light-cutoff 0.004 --ssao-resolution $res --no-cull \
            -o "$tmp/t/quad-all.png" &&
        cmp -s "$tmp/t/quad-$res.png" "$tmp/t/quad-all.png"
    ok $? "5000 small lights, AO at $res size: culled tiles and --no-cull give the same bytes"
done
render "$tmp/quad/lights.txt" --light-cutoff 0.004 --lighting fragment -o "$tmp/f/quad.png" &&
    cmp -s "$tmp/t/quad-full.png" "$tmp/f/quad.png"
ok $? "5000 small lights: the fragment pass gives the tiled pass's bytes"
"$EMERALD" render "$tmp/quad/lights.txt" --light-cutoff 0.004 -q -s 160x90 --no-write \
    --timings "$tmp/quad.csv" -o "$tmp/q.png" &&
    [ "$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "lights_shaded") c = i }
                 NR == 2 { print $c }' "$tmp/quad.csv")" = 5000 ]
ok $? "5000 small lights: all in view (lights_shaded)"
is "$(passes "$tmp/quad/lights.txt" --light-cutoff 0.004)" "fragment in 0 frames, tiled in 1" \
    "5000 small lights: the tiled pass"

# Which pass ran, as -v says.
is "$(passes "$DEMO" -f 0-2)" "fragment in 3 frames (2 with the lights unrolled), tiled in 0" \
    "auto: the demo's 18 lights, fragment, unrolled from the second frame"
is "$(passes "$DEMO" -f 0)" "fragment in 1 frames, tiled in 0" "one frame: the lights not unrolled"
is "$(passes "$MANY" -f 0-1 --lights 64 --lighting fragment)" \
    "fragment in 2 frames (1 with the lights unrolled), tiled in 0" "64 lights: unrolled"
is "$(passes "$MANY" -f 0-1 --lights 65 --lighting fragment)" "fragment in 2 frames, tiled in 0" \
    "65 lights: not unrolled"
is "$(passes "$MANY" -f 0-1)" "fragment in 0 frames, tiled in 2" "auto: 1024 lights in view, tiled"
is "$(passes "$MANY" -f 0 --lights 8)" "fragment in 1 frames, tiled in 0" "auto: 8 of them, fragment"
# frames 0-1 of bench/lights.txt see each of its first 64 lights
# with --light-cutoff 0.004 their spheres are small: the count decides
SMALL="--light-cutoff 0.004"
is "$(passes "$MANY" -f 0-1 --lights 8 $SMALL)" "fragment in 2 frames (1 with the lights unrolled), tiled in 0" \
    "auto: 8 small lights in view, fragment"
is "$(passes "$MANY" -f 0-1 --lights 9 $SMALL)" "fragment in 0 frames, tiled in 2" "auto: 9 small lights in view, tiled"
is "$(passes "$MANY" -f 0-1 --lights 64 $SMALL)" "fragment in 0 frames, tiled in 2" \
    "auto: 64 small lights (a third of the view each), tiled"
is "$(passes "$MANY" -f 0-1 --lights 64 --light-cutoff 0.001)" "fragment in 0 frames, tiled in 2" \
    "auto: 64 lights reaching 0.87 of the view each, tiled"
# at the default cut-off they reach the whole view, where the tiles cannot cull
is "$(passes "$MANY" -f 0-1 --lights 128)" "fragment in 2 frames, tiled in 0" \
    "auto: 128 lights that cover the view, fragment"
is "$(passes "$MANY" -f 0-1 --lights 129)" "fragment in 0 frames, tiled in 2" \
    "auto: 129 lights that cover the view, tiled (the tiles' loop is cheaper)"
is "$(passes "$DEMO" -f 0 --lighting tiled)" "fragment in 0 frames, tiled in 1" "--lighting tiled"
is "$(passes "$MANY" -f 0 --lights 8 --lighting fragment)" "fragment in 1 frames, tiled in 0" \
    "--lighting fragment"
is "$(passes "$MANY" -f 0 --lighting fragment)" "fragment in 1 frames, tiled in 0" \
    "--lighting fragment: all 1024 lights, fragment"
# the demo with "lighting tiled" in its [render] section; its models are found by --asset-root
sed 's/^\[render\]$/[render]\nlighting tiled/' "$DEMO" >scene-tiled.txt
ROOT="--asset-root $REPO_ROOT/scenes"
is "$(passes scene-tiled.txt $ROOT -f 0)" "fragment in 0 frames, tiled in 1" "[render] lighting tiled"
is "$(passes scene-tiled.txt $ROOT -f 0 --lighting auto)" "fragment in 1 frames, tiled in 0" \
    "--lighting auto over [render] lighting tiled"
is "$(passes "$DEMO" -f 0 --mode forward)" "" "--mode forward: no lighting pass, no line"

done_testing
