#!/usr/bin/env bash
# Timing logs and culling statistics: --timings CSV and JSON Lines rows, --trace JSON,
# --no-write, --no-cull renders byte-identical frames, counts in -v; the counts of a row are
# the scene's (emerald info, or a generated scene with one mesh beyond each frustum plane).
source "$(dirname "$0")/tap.sh"

DEMO="$REPO_ROOT/scenes/demo.txt"
PASSES='geometry_ms,ssao_ms,blur_ms,lighting_ms,flat_ms,resolve_ms,readback_ms,encode_ms,write_ms'

is_exit 0 "--timings FILE.csv" \
    -- "$EMERALD" render "$DEMO" -q -s 64x36 -f 0-5 -o "$tmp/a/f_#.png" --timings "$tmp/log/t.csv"
like "$tmp/log/t.csv" "^frame,time,clock,$PASSES,total_ms,meshes_drawn,meshes_culled,triangles_drawn,lights_shaded,resident_kb\$" \
    "the CSV header names every pass and count"
is "$(grep -c '^[0-9]' "$tmp/log/t.csv")" "6" "one row per frame, including the last 3 read back late"
like "$tmp/log/t.csv" '^5,0\.5,gpu,' "rows say the frame, its time and the clock"
# The demo's frame 5 sees every mesh and light: the counts are the scene's, as
# `emerald info` reads them from the scene and its models (not copied from a timing row).
"$EMERALD" info "$DEMO" >"$tmp/info.txt" 2>/dev/null
info_count() { sed -n "s/^$1: \([0-9][0-9]*\) .*/\1/p" "$tmp/info.txt"; }
meshes=$(info_count meshes) triangles=$(info_count triangles) lights=$(info_count lights)
ok $([ -n "$meshes" ] && [ -n "$triangles" ] && [ -n "$lights" ] && echo 0 || echo 1) \
    "emerald info gives the demo's meshes ($meshes), triangles ($triangles) and lights ($lights)"
like "$tmp/log/t.csv" "^5,.*,$meshes,0,$triangles,$lights,[1-9][0-9]*\$" \
    "frame 5: every mesh drawn, none culled, every triangle and light of the scene"

# The resolve pass runs only where the HDR image is kept: PNG frames are tone-mapped by
# the lighting pass itself (man emerald(1), RENDERING, Resolve), EXR and --ssaa frames
# by the resolve pass. A slot in which nothing drew is 0 exactly, not the time between
# two timestamps (which a loaded machine can stretch past any threshold).
drew_column() { # CSV NAME: "ran" or "0" for NAME_ms of each frame row, one line
    awk -F, -v name="$2_ms" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) c = i }
             NR > 1 { printf "%s ", ($c + 0 > 0) ? "ran" : "0" }' "$1"
}
"$EMERALD" render "$DEMO" -q -s 64x36 -f 0-2 -o "$tmp/r/f_#.png" --timings "$tmp/r-png.csv" &&
    "$EMERALD" render "$DEMO" -q -s 64x36 -f 0-2 -o "$tmp/r/f_#.exr" --timings "$tmp/r-exr.csv" &&
    "$EMERALD" render "$DEMO" -q -s 64x36 -f 0-2 --ssaa 2 -o "$tmp/r/s_#.png" \
        --timings "$tmp/r-ssaa.csv"
ok $? "PNG, EXR and --ssaa frames with --timings"
is "$(drew_column "$tmp/r-png.csv" resolve)" "0 0 0 " "PNG frames: resolve_ms 0 (the lighting pass resolves)"
is "$(drew_column "$tmp/r-exr.csv" resolve)" "ran ran ran " "EXR frames: the resolve pass runs"
is "$(drew_column "$tmp/r-ssaa.csv" resolve)" "ran ran ran " "--ssaa frames: the resolve pass runs"
# ... and the other passes with nothing to draw: the markers of a scene without any (on
# either clock), the denoise at half size with --ssao-blur off
write_quad_scene "$tmp/quad"
"$EMERALD" render "$tmp/quad/scene.txt" -q -s 64x36 -f 0-2 -o "$tmp/r/q_#.png" \
        --timings "$tmp/r-quad.csv" &&
    "$EMERALD" render "$tmp/quad/scene.txt" -q -s 64x36 -f 0-2 -o "$tmp/r/q_#.png" \
        --timings-sync --timings "$tmp/r-quad-sync.csv" &&
    "$EMERALD" render "$DEMO" -q -s 64x36 -f 0-2 --ssao-resolution half -o "$tmp/r/h_#.png" \
        --timings "$tmp/r-half.csv" &&
    "$EMERALD" render "$DEMO" -q -s 64x36 -f 0-2 --ssao-resolution half --ssao-blur off \
        -o "$tmp/r/h_#.png" --timings "$tmp/r-half-raw.csv"
ok $? "a scene without markers, and half-size AO with and without the denoise, with --timings"
is "$(drew_column "$tmp/r-png.csv" flat)" "ran ran ran " "the demo's markers: flat_ms"
is "$(drew_column "$tmp/r-quad.csv" flat)" "0 0 0 " "no markers: flat_ms 0"
is "$(drew_column "$tmp/r-quad-sync.csv" flat)" "0 0 0 " "no markers, --timings-sync: flat_ms 0"
is "$(drew_column "$tmp/r-half.csv" blur)" "ran ran ran " "half-size AO: the denoise is blur_ms"
is "$(drew_column "$tmp/r-half-raw.csv" blur)" "0 0 0 " "half-size AO, --ssao-blur off: blur_ms 0"

is_exit 0 "--timings FILE.jsonl --timings-sync --trace" \
    -- "$EMERALD" render "$DEMO" -q -s 64x36 -f 0-2 -o "$tmp/b/f_#.png" --timings "$tmp/t.jsonl" \
    --timings-sync --trace "$tmp/trace.json"
is "$(wc -l < "$tmp/t.jsonl" | tr -d ' ')" "4" "three JSON lines of frames and the start-up record"
like "$tmp/t.jsonl" '^\{"frame": 0, "time": 0, "clock": "cpu", "geometry_ms": [0-9.]+' "--timings-sync uses the CPU clock"
if command -v python3 >/dev/null 2>&1; then
    python3 -c 'import json,sys; [json.loads(l) for l in open(sys.argv[1])]' "$tmp/t.jsonl"
    ok $? "every line is JSON"
    python3 -c 'import json,sys; e=[x for x in json.load(open(sys.argv[1]))["traceEvents"] if x["cat"]!="startup"]; assert len(e)==27 and all(x["ph"]=="X" for x in e)' "$tmp/trace.json"
    ok $? "the trace is Chrome trace-event JSON: 9 complete events per frame"
else
    # without python3, the same counts by pattern (the check does not vanish)
    is "$(grep -c '^{"frame": [0-9]*, ' "$tmp/t.jsonl")" "3" "every line is a JSON object of a frame"
    is "$(grep -v '"cat": "startup"' "$tmp/trace.json" | grep -o '"ph": "X"' | wc -l | tr -d ' ')" "27" \
        "the trace is Chrome trace-event JSON: 9 complete events per frame"
fi

# start-up stages, once per process: -v, the JSON Lines record and one trace event each
# name every stage with a number (the demo has textures to decode and writes its frames)
STAGES="context parse import decode upload shaders first_frame first_write"
is_exit 0 "-v with --timings FILE.jsonl and --trace" \
    -- "$EMERALD" render "$DEMO" -v -s 64x36 -f 0-1 -o "$tmp/st/f_#.png" --timings "$tmp/st.jsonl" \
    --trace "$tmp/st.json"
for stage in $STAGES; do
    like "$ERR" "^emerald: start-up:.* $stage [0-9]+\.[0-9]{3} s" "-v: the $stage stage in seconds"
    like "$tmp/st.jsonl" "^\\{\"startup\": \\{.*\"${stage}_ms\": [0-9]+\\.[0-9]+" \
        "JSON Lines: the start-up record's ${stage}_ms"
    like "$tmp/st.json" "\"name\": \"$stage\", \"cat\": \"startup\", \"ph\": \"X\", \"ts\": [0-9.]+, \"dur\": [0-9.]+" \
        "trace: one $stage event"
done
is "$(grep -c '"cat": "startup"' "$tmp/st.json")" "8" "trace: eight start-up events"
is "$(grep -c '"startup"' "$tmp/st.jsonl")" "1" "JSON Lines: one start-up record"
is_exit 0 "--timings FILE.csv: the start-up stages stay out of the CSV" \
    -- "$EMERALD" render "$DEMO" -q -s 64x36 -f 0-1 -o "$tmp/st2/f_#.png" --timings "$tmp/st.csv"
is "$(grep -vc '^[0-9]' "$tmp/st.csv")" "1" "the CSV: its header and frame rows only"
is_exit 0 "--no-write: nothing is written, so no first write" \
    -- "$EMERALD" render "$DEMO" -v -s 32x18 --no-write -o "$tmp/nw2/f.png" --timings "$tmp/nw2.jsonl"
like "$ERR" "^emerald: start-up:.* first_frame [0-9.]+ s, first_write -; " "-v: first_write - without a file"
like "$tmp/nw2.jsonl" '"first_write_ms": null' "JSON Lines: first_write_ms null without a file"

# programs are built when a frame first needs them: a mode compiles only its own
programs_for() {
    "$EMERALD" render "$DEMO" -v -s 32x18 -f 60 --no-write -o "$tmp/p.png" "$@" 2>&1 |
        sed -n 's/^emerald: start-up: .*; \([0-9]*\) shader programs built$/\1/p'
}
# (the demo's meshes have four sets of maps: the floor a diffuse map, the walls diffuse
# and normal maps, the crates diffuse and specular maps, the columns none; a program that
# draws meshes is built once for each set)
is "$(programs_for --mode floor)" "1" "--mode floor builds one program (floor)"
is "$(programs_for --mode forward)" "6" "--mode forward builds forward (four), flat and resolve"
is "$(programs_for --ao hemisphere)" "9" \
    "deferred with hemisphere SSAO: geometry (four), ssao, blur, a lighting pass, flat, resolve"
is "$(programs_for --ao hemisphere --aov normal)" "10" "an AOV adds the buffer program"
is "$(programs_for --ao hemisphere --aov normal,depth,instance)" "12" \
    "... one for each AOV (a program draws one quantity)"
is "$(programs_for --ao gtao --ssao-resolution half)" "10" \
    "GTAO at half size: coverage, gtao and its denoise instead of ssao and blur (lighting upsamples)"
is "$(programs_for --ao gtao --ssao-resolution half --aov ssao)" "12" \
    "... and the ssao AOV adds the buffer program and the full-size upsample"
is "$(programs_for --ao gtao --ssao-resolution full)" "11" \
    "GTAO at full size: one back-face program for the four (nothing is cut out), the pack of its texels, gtao and its denoise"

# ... one for each set of maps, not for each material: generated quads whose materials
# have a diffuse map (two different images), or a diffuse and a specular map
V="$tmp/variants"
mkdir -p "$V"
TEXTURES="$REPO_ROOT/scenes/demo"
variant_quad() { # NAME MTL-LINES
    printf 'mtllib %s.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\nusemtl m\nf 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n' \
        "$1" >"$V/$1.obj"
    printf 'newmtl m\n%b\n' "$2" >"$V/$1.mtl"
}
variant_quad crate "map_Kd $TEXTURES/crate_diffuse.png"
variant_quad floor "map_Kd $TEXTURES/floor_diffuse.png"
variant_quad specular "map_Kd $TEXTURES/crate_diffuse.png\nmap_Ks $TEXTURES/crate_specular.png"
programs_of_quads() { # QUAD...
    { printf '[camera]\nposition 0 0 6\nlook_at 0 0 0\n[lights]\n0 0 4 | 1 1 1\n[models]\n'
      for quad; do printf '%s 0 0 0 | 0 0 0 | 1 | -1 0 | 0\n' "$V/$quad.obj"; done; } >"$V/scene.txt"
    "$EMERALD" render "$V/scene.txt" -v -s 32x18 --ssao off --no-write -o "$tmp/p.png" 2>&1 |
        sed -n 's/^emerald: start-up: .*; \([0-9]*\) shader programs built$/\1/p'
}
one_set=$(programs_of_quads crate)
is "$(programs_of_quads crate floor)" "$one_set" "two materials with the same maps share a program"
is "$(programs_of_quads crate specular)" "$((one_set + 1))" \
    "a material with a specular map besides gets its own"
unlike <(ls -a "$tmp") '\.tmp' "no temporary log file is left"

is_exit 0 "--no-write renders and writes nothing" \
    -- "$EMERALD" render "$DEMO" -q -s 64x36 -f 0-2 --aov all --no-write -o "$tmp/none/f_#.png" \
    --timings "$tmp/nw.csv"
ok $([ ! -e "$tmp/none" ] && echo 0 || echo 1) "--no-write: no frame, no AOV, no folder"
like "$tmp/nw.csv" '^2,' "--no-write still logs the frames"

is_exit 2 "--timings must be .csv or .jsonl" \
    -- "$EMERALD" render "$DEMO" -q -o "$tmp/x.png" --timings "$tmp/t.txt"
like "$ERR" '--timings: the name must end in \.csv or \.jsonl' "--timings: message"

# counts of a generated scene whose contents are known: three 2-triangle quads in front
# of the camera, six outside the view, one beyond each plane of the frustum (behind the
# camera, left, right, above, below, beyond the far plane), so that each plane must cull
# its own; four free lights and one attached to a quad
C="$tmp/counts"
mkdir -p "$C"
printf 'v -0.5 -0.5 0\nv 0.5 -0.5 0\nv 0.5 0.5 0\nv -0.5 0.5 0\nvn 0 0 1\nf 1//1 2//1 3//1\nf 1//1 3//1 4//1\n' \
    >"$C/quad.obj"
cat >"$C/scene.txt" <<'EOF'
[camera]
position 0 0 8
look_at 0 0 0
[lights]
-2 0 2 | 1 1 1
0 1 2 | 1 1 1
2 0 2 | 1 1 1
0 -1 2 | 1 1 1
[models]
quad.obj 0 0 0 | -2 0 0 | 1 | -1 0 | 0
quad.obj 0 0 0 | 0 0 0 | 1 | -1 0 | 1
0 0 1 | 0.5 0.5 0.5
quad.obj 0 0 0 | 2 0 0 | 1 | -1 0 | 0
quad.obj 0 0 0 | 0 0 30 | 1 | -1 0 | 0
quad.obj 0 0 0 | -40 0 0 | 1 | -1 0 | 0
quad.obj 0 0 0 | 40 0 0 | 1 | -1 0 | 0
quad.obj 0 0 0 | 0 40 0 | 1 | -1 0 | 0
quad.obj 0 0 0 | 0 -40 0 | 1 | -1 0 | 0
quad.obj 0 0 0 | 0 0 -1500 | 1 | -1 0 | 0
EOF
is_exit 0 "info on the generated scene" -- "$EMERALD" info "$C/scene.txt"
like "$OUT" '^meshes: 9 ' "info: 9 meshes, one per instance"
like "$OUT" '^triangles: 18 ' "info: 18 triangles"
like "$OUT" '^lights: 5 ' "info: 5 lights"
is_exit 0 "the generated scene with --timings" \
    -- "$EMERALD" render "$C/scene.txt" -q -s 64x36 -o "$C/f.png" --timings "$C/t.csv"
like "$C/t.csv" '^0,.*,3,6,6,5,[1-9][0-9]*$' \
    "timings: 3 meshes drawn, 6 culled (one beyond each frustum plane), 6 triangles, 5 lights"

# a close-up of the wall sees a quarter of the meshes: culling changes nothing visible
CLOSEUP="$REPO_ROOT/golden/cameras/wall-closeup.txt"
is_exit 0 "frames with culling" \
    -- "$EMERALD" render "$DEMO" -s 96x54 -f 0-20:5 --camera-path "$CLOSEUP" -o "$tmp/cull/f_###.png" -v
like "$ERR" 'per frame [0-9.]+ meshes drawn, [1-9][0-9.]* culled' "-v reports meshes drawn and culled"
is_exit 0 "the same frames with --no-cull" \
    -- "$EMERALD" render "$DEMO" -q -s 96x54 -f 0-20:5 --camera-path "$CLOSEUP" -o "$tmp/nocull/f_###.png" --no-cull
diff -r "$tmp/cull" "$tmp/nocull" >/dev/null
ok $? "--no-cull renders byte-identical frames"

# tiled lighting: lights are culled per tile, and that changes no byte
MANY="$REPO_ROOT/golden/scenes/many-lights.txt"
is_exit 0 "300 lights, tiled" -- "$EMERALD" render "$MANY" -q -s 96x54 -o "$tmp/many/tiled.png"
is_exit 0 "300 lights, every light at every pixel" \
    -- "$EMERALD" render "$MANY" -q -s 96x54 --no-cull -o "$tmp/many/all.png"
cmp -s "$tmp/many/tiled.png" "$tmp/many/all.png"
ok $? "tile light culling renders byte-identical frames"
is_exit 0 "--lights 1 shades one light" \
    -- "$EMERALD" render "$MANY" -v -s 32x18 --lights 1 --no-write -o "$tmp/x.png"
like "$ERR" 'shading 1 of the scene.s 300 lights' "-v says how many lights are shaded"

# sweeps
is_exit 0 "emerald sweep over two options" \
    -- "$EMERALD" sweep "$DEMO" -s 48x27 --repeat 2 --warmup 0 --set ssao=on,off --set ssao-samples=4,8
like "$OUT" '^ssao,ssao-samples,frames,median_ms,min_ms,max_ms,geometry_median_ms,' "sweep: CSV header"
is "$(grep -c '^o' "$OUT")" "4" "sweep: one row per combination (2 x 2)"
like "$OUT" '^off,8,2,[0-9.]+,[0-9.]+,[0-9.]+,' "sweep: the values, frames timed, median, min, max"
usage_check() { is_exit 2 "$1" -- "$EMERALD" sweep "$DEMO" "${@:2}"; }
usage_check "sweep without --set"
usage_check "sweep with a bad value is refused before any render" --set ssao-samples=8,999
like "$ERR" '--ssao-samples: expected a whole number from 1 to 256, found "999"' "sweep: the bad value's message"
is_exit 0 "sweep --csv FILE" -- "$EMERALD" sweep "$DEMO" -s 32x18 --repeat 1 --set mode=deferred,floor --csv "$tmp/sweep.csv"
is "$(wc -l < "$tmp/sweep.csv" | tr -d ' ')" "3" "sweep --csv: header and two rows"

done_testing
