#!/usr/bin/env bash
# errors.t: every failure of `emerald render` / `emerald info` has its documented exit
# status (2 usage, 3 bad input, 4 output, 5 no GL context) and a message that says what
# is wrong, and leaves no output file behind. Runs with Mesa llvmpipe; no GPU needed.
source "$(dirname "$0")/tap.sh"

write_quad_scene "$tmp/quad"
SCENE="$tmp/quad/scene.txt"

# ------------------------------------------------------------------ usage errors: exit 2
# usage_error DESCRIPTION REGEX -- ARGS...: exit 2, one "emerald: error:" line that
# matches REGEX, nothing on stdout.
usage_error() {
    local description=$1 regex=$2
    shift 2
    [ "$1" = "--" ] && shift
    is_exit 2 "$description" -- "$@"
    like "$ERR" "^emerald: error: .*$regex" "$description: message"
    empty "$OUT" "$description: nothing on stdout"
}

U="$tmp/usage"   # no usage error may create anything under here

is_exit 2 "no command" -- "$EMERALD"
like "$ERR" '^Usage: emerald COMMAND' "no command: the usage on stderr"
empty "$OUT" "no command: nothing on stdout"

usage_error "unknown command" 'unknown command "bogus"' -- "$EMERALD" bogus
like "$ERR" '^Usage: emerald COMMAND' "unknown command: the usage follows"

usage_error "render without a scene" 'no scene file given' -- "$EMERALD" render -o "$U/a.png"
like "$ERR" "see 'emerald render --help'" "render without a scene: points to --help"
usage_error "unknown long option" 'unknown option --bogus' \
    -- "$EMERALD" render "$SCENE" --bogus -o "$U/a.png"
usage_error "unknown short option" 'unknown option -x' \
    -- "$EMERALD" render "$SCENE" -x -o "$U/a.png"
usage_error "long option missing its value" 'option --size needs a value' \
    -- "$EMERALD" render "$SCENE" -o "$U/a.png" --size
usage_error "short option missing its value" 'option -o needs a value' \
    -- "$EMERALD" render "$SCENE" -o

usage_error "--size 0x0" '--size: expected each side from 1 to 16384, found "0x0"' \
    -- "$EMERALD" render "$SCENE" -s 0x0 -o "$U/a.png"
usage_error "--size 100000x100000" '--size: expected each side from 1 to 16384, found "100000x100000"' \
    -- "$EMERALD" render "$SCENE" -s 100000x100000 -o "$U/a.png"
usage_error "--size abc" '--size: expected WIDTHxHEIGHT.*found "abc"' \
    -- "$EMERALD" render "$SCENE" -s abc -o "$U/a.png"
usage_error "--size 12x" '--size: expected WIDTHxHEIGHT.*found "12x"' \
    -- "$EMERALD" render "$SCENE" --size 12x -o "$U/a.png"

usage_error "--frames abc" '--frames abc: expected a frame number' \
    -- "$EMERALD" render "$SCENE" -f abc -o "$U/a_#.png"
usage_error "--frames 5-1" '--frames 5-1: range "5-1" ends before it starts' \
    -- "$EMERALD" render "$SCENE" -f 5-1 -o "$U/a_#.png"
usage_error "--frames 0-9:0" '--frames 0-9:0: expected a step of 1 or more' \
    -- "$EMERALD" render "$SCENE" -f 0-9:0 -o "$U/a_#.png"
usage_error "--frames 1,,2" '--frames 1,,2: expected a frame number' \
    -- "$EMERALD" render "$SCENE" --frames 1,,2 -o "$U/a_#.png"

usage_error "--ssao maybe" '--ssao: expected on or off, found "maybe"' \
    -- "$EMERALD" render "$SCENE" --ssao maybe -o "$U/a.png"
usage_error "--ssao-samples 0" '--ssao-samples: expected a whole number from 1 to 256, found "0"' \
    -- "$EMERALD" render "$SCENE" --ssao-samples 0 -o "$U/a.png"
usage_error "--ssao-samples 300" '--ssao-samples: expected a whole number from 1 to 256, found "300"' \
    -- "$EMERALD" render "$SCENE" --ssao-samples=300 -o "$U/a.png"
usage_error "negative --time-step" '--time-step: expected a number from .*found "-1"' \
    -- "$EMERALD" render "$SCENE" --time-step -1 -o "$U/a.png"

usage_error "--output not ending in .png" '--output .*a\.jpg: the name must end in \.png or \.exr' \
    -- "$EMERALD" render "$SCENE" -o "$U/a.jpg"
usage_error "--output .exr is accepted, .tiff is not" '--output .*a\.tiff: the name must end in \.png or \.exr' \
    -- "$EMERALD" render "$SCENE" -o "$U/a.tiff"
usage_error "--mode bogus" '--mode: expected one of deferred, forward, position, normal, albedo, specular, ssao, floor, found "bogus"' \
    -- "$EMERALD" render "$SCENE" --mode bogus -o "$U/a.png"
usage_error "--aov with an unknown AOV" '--aov: unknown AOV "colour"' \
    -- "$EMERALD" render "$SCENE" --aov normal,colour -o "$U/a.png"
usage_error "--bit-depth 12" '--bit-depth: expected one of 8, 16, found "12"' \
    -- "$EMERALD" render "$SCENE" --bit-depth 12 -o "$U/a.png"
usage_error "--transfer gamma" '--transfer: expected one of srgb, linear, found "gamma"' \
    -- "$EMERALD" render "$SCENE" --transfer gamma -o "$U/a.png"
usage_error "--tonemap filmic" '--tonemap: expected one of none, reinhard, aces, found "filmic"' \
    -- "$EMERALD" render "$SCENE" --tonemap filmic -o "$U/a.png"
usage_error "--exposure abc" '--exposure: expected a number from -64 to 64, found "abc"' \
    -- "$EMERALD" render "$SCENE" --exposure abc -o "$U/a.png"
usage_error "--exr-compression lzma" '--exr-compression: expected one of zip, piz, none, dwaa, dwab, found "lzma"' \
    -- "$EMERALD" render "$SCENE" --exr-compression lzma -o "$U/a.exr"
usage_error "--exr-float with --exr-half" '--exr-float and --exr-half exclude each other' \
    -- "$EMERALD" render "$SCENE" --exr-float --exr-half -o "$U/a.exr"
usage_error "--depth-range 5,1" '--depth-range: expected NEAR,FAR with 0 <= NEAR < FAR, found "5,1"' \
    -- "$EMERALD" render "$SCENE" --depth-range 5,1 -o "$U/a.png"
usage_error "--contact-sheet not a .png" '--contact-sheet .*s\.jpg: the name must end in \.png' \
    -- "$EMERALD" render "$SCENE" --contact-sheet "$U/s.jpg" -o "$U/a.png"
usage_error "path without --dump" '--dump FILE.csv is required' -- "$EMERALD" path "$SCENE"
usage_error "path does not take render-only options" 'unknown option --aov' \
    -- "$EMERALD" path "$SCENE" --aov normal --dump "$U/p.csv"
usage_error "--orbit 0" '--orbit: expected a whole number from 1 to 1000000, found "0"' \
    -- "$EMERALD" render "$SCENE" --orbit 0 -o "$U/a_#.png"
usage_error "--light with five numbers" '--light: expected X,Y,Z,R,G,B' \
    -- "$EMERALD" render "$SCENE" --light 1,2,3,4,5 -o "$U/a.png"
usage_error "--camera-position with two numbers" '--camera-position: expected X,Y,Z' \
    -- "$EMERALD" render "$SCENE" --camera-position 1,2 -o "$U/a.png"
usage_error "--path-param bezier" '--path-param: expected one of uniform, centripetal, chordal' \
    -- "$EMERALD" render "$SCENE" --path-param bezier -o "$U/a.png"
usage_error "--up x" '--up: expected one of y, z' -- "$EMERALD" render "$SCENE" --up x -o "$U/a.png"
usage_error "several frames, no # in --output" "has no '#' for the frame number, but 4 frames" \
    -- "$EMERALD" render "$SCENE" -f 0-3 -o "$U/a.png"
usage_error "unexpected extra argument" 'unexpected argument "extra"' \
    -- "$EMERALD" render "$SCENE" extra -o "$U/a.png"
usage_error "EMERALD_GPU=abc" 'EMERALD_GPU: expected a whole number from 0 to 15, found "abc"' \
    -- env EMERALD_GPU=abc "$EMERALD" render "$SCENE" -o "$U/a.png"

usage_error "info without a scene" 'no scene file given' -- "$EMERALD" info
usage_error "info: unknown option" 'unknown option --bogus' -- "$EMERALD" info --bogus "$SCENE"
usage_error "info: unexpected extra argument" 'unexpected argument "extra"' \
    -- "$EMERALD" info "$SCENE" extra
usage_error "info: --asset-root missing its value" 'option --asset-root needs a value' \
    -- "$EMERALD" info "$SCENE" --asset-root

[ ! -e "$U" ]
ok $? "usage errors leave no output file or folder behind"

# ------------------------------------------------------------------ scene errors: exit 3
S="$tmp/scenes"
mkdir -p "$S"
cp "$tmp/quad/quad.obj" "$tmp/quad/quad.mtl" "$S/"
SO="$tmp/scene-out"   # no scene error may create anything under here

# scene_error NAME CONTENT LINE:COL REGEX: the error, at FILE:LINE:COL, for render and info.
scene_error() {
    local name=$1 content=$2 where=$3 regex=$4
    printf '%b' "$content" >"$S/$name.txt"
    local command
    for command in render info; do
        if [ "$command" = render ]; then
            is_exit 3 "$command: $name" -- "$EMERALD" render "$S/$name.txt" -s 32x24 -o "$SO/$name.png"
        else
            is_exit 3 "$command: $name" -- "$EMERALD" info "$S/$name.txt"
        fi
        like "$ERR" "^emerald: error: $S/$name\\.txt:$where: $regex" \
            "$command: $name: message at $name.txt:$where"
    done
}

scene_error bad-number '[lights]\n0 0 abc | 1 1 1\n' 2:5 'expected a number, found "abc"'
scene_error too-few-fields '[lights]\n0 0 0 | 1 1\n' 2:1 'expected 6 fields .*found 5'
scene_error unknown-section '# header\n\n[bogus]\n' 3:1 'unknown section \[bogus\]'
scene_error terrain '[lights]\n0 5 0 | 1 1 1\n[terrain]\nheight.png\n' 3:1 \
    'unsupported section \[terrain\]'
scene_error rel '[models]\nquad.obj rel 0 0 0 | 0 0 0 | 1 | -1 0 | 0\n' 2:10 'unsupported: rel'
scene_error data-before-section '0 0 0 | 1 1 1\n[lights]\n' 1:1 'data line before any section'
scene_error three-point-path '[animations]\n0 0 0 | 1 0 0 | 0 1 0 | 10\n' 2:1 \
    'a path needs at least 4 points.*found 3'
scene_error unknown-animation-id \
    '[animations]\n0 0 0 | 1 0 0 | 1 1 0 | 0 1 0 | 10\n[models]\nquad.obj 0 0 0 | 0 0 0 | 1 | 3 0 | 0\n' \
    4:30 'animation id 3 does not exist'
scene_error missing-attached-lights \
    '[models]\nquad.obj 0 0 0 | 0 0 0 | 1 | -1 0 | 2\n0 0 1 | 1 1 1\n' 2:37 \
    'model announces 2 attached light lines.*only 1'

is_exit 3 "render: a scene file that does not exist" -- "$EMERALD" render "$S/nothere.txt" -o "$SO/x.png"
like "$ERR" "^emerald: error: $S/nothere\\.txt: cannot read: No such file or directory" \
    "render: the missing scene file is named"

# --camera-path FILE: the file is read in the scene grammar, with the same errors.
printf '[camera]\nfov 50\n' >"$S/no-camera.txt"
is_exit 3 "render: --camera-path file without a camera" \
    -- "$EMERALD" render "$SCENE" --camera-path "$S/no-camera.txt" -o "$SO/x.png"
like "$ERR" "^emerald: error: $S/no-camera\\.txt: .*nothing to take the camera from" \
    "render: --camera-path without a camera: message"
printf '[camera_animation]\n0 0 | 0 0\n' >"$S/bad-camera.txt"
is_exit 3 "render: --camera-path file with an unknown path id" \
    -- "$EMERALD" render "$SCENE" --camera-path "$S/bad-camera.txt" -o "$SO/x.png"
like "$ERR" "^emerald: error: $S/bad-camera\\.txt:2:1: animation id 0 does not exist" \
    "render: --camera-path error at FILE:LINE:COL"

# ------------------------------------------------------------------ model files: exit 3
M="$tmp/models"
mkdir -p "$M"
printf '\n[models]\nnope/none.obj 0 0 0 | 0 0 0 | 1 | -1 0 | 0\n' >"$M/missing.txt"
for command in render info; do
    if [ "$command" = render ]; then
        is_exit 3 "$command: a missing model file" -- "$EMERALD" render "$M/missing.txt" -s 32x24 -o "$SO/m.png"
    else
        is_exit 3 "$command: a missing model file" -- "$EMERALD" info "$M/missing.txt"
    fi
    like "$ERR" "^emerald: error: $M/missing\\.txt:3(:[0-9]+)?: model file \"nope/none\\.obj\" not found" \
        "$command: missing model: names the scene line and the path"
    like "$ERR" "tried \"$M/nope/none\\.obj\" \\(scene folder\\)" \
        "$command: missing model: lists the places tried"
done

# Garbage that Assimp cannot import: a .obj of binary junk (fixed bytes, so every run
# sees the same file), an empty .ply and a .ply with a header but no mesh.
for i in $(seq 64); do printf '\000\001\002\377\376\177\200\033\000\000\336\255\276\357'; done >"$M/junk.obj"
: >"$M/empty.ply"
printf 'ply\nformat ascii 1.0\nelement vertex 0\nend_header\n' >"$M/header-only.ply"
for model in junk.obj empty.ply header-only.ply; do
    printf '[lights]\n0 0 5 | 1 1 1\n[models]\n%s 0 0 0 | 0 0 0 | 1 | -1 0 | 0\n' "$model" >"$M/$model.txt"
    for command in render info; do
        if [ "$command" = render ]; then
            is_exit 3 "$command: garbage model $model" -- "$EMERALD" render "$M/$model.txt" -s 32x24 -o "$SO/g.png"
        else
            is_exit 3 "$command: garbage model $model" -- "$EMERALD" info "$M/$model.txt"
        fi
        like "$ERR" "^emerald: error: $M/$model\\.txt:4(:[0-9]+)?: cannot import model $M/${model//./\\.}: ." \
            "$command: garbage model $model: names the scene line, the file and a reason"
    done
done

# A model with no triangles (only a polyline) is no error: it draws nothing, with a warning.
printf 'v 0 0 0\nv 1 0 0\nv 1 1 0\nl 1 2 3\n' >"$M/lines.obj"
printf '[models]\nlines.obj 0 0 0 | 0 0 0 | 1 | -1 0 | 0\n' >"$M/lines.txt"
is_exit 0 "info: a model without triangles" -- "$EMERALD" info "$M/lines.txt"
like "$ERR" '^emerald: warning: .*lines\.obj has no triangles' "info: a model without triangles: warning"

[ ! -e "$SO" ]
ok $? "scene and model errors leave no output file or folder behind"

# ------------------------------------------------------------------ output errors: exit 4
: >"$tmp/afile"
is_exit 4 "render: output folder is a regular file" \
    -- "$EMERALD" render "$SCENE" -q -s 32x24 -o "$tmp/afile/x.png"
like "$ERR" "^emerald: error: $tmp/afile/x\\.png: cannot write" "output folder is a file: message names the file"
is_exit 4 "render: output folder to create under a regular file" \
    -- "$EMERALD" render "$SCENE" -q -s 32x24 -o "$tmp/afile/sub/x.png"
like "$ERR" "^emerald: error: $tmp/afile(/sub)?: cannot create folder" "folder under a file: message names the folder"

# The output name is an existing folder: the temporary file is written, the rename fails
# and the temporary file must go.
mkdir -p "$tmp/dir-out/x.png"
is_exit 4 "render: output name is an existing folder" \
    -- "$EMERALD" render "$SCENE" -q -s 32x24 -o "$tmp/dir-out/x.png"
like "$ERR" "^emerald: error: $tmp/dir-out/x\\.png: cannot rename into place" \
    "output name is a folder: message"
leftovers=$(find "$tmp/dir-out" -mindepth 1 ! -path "$tmp/dir-out/x.png")
is "$leftovers" "" "output name is a folder: no temporary file left"

if [ "$(id -u)" -ne 0 ]; then
    mkdir -p "$tmp/read-only"
    chmod 555 "$tmp/read-only"
    is_exit 4 "render: read-only output folder" \
        -- "$EMERALD" render "$SCENE" -q -s 32x24 -o "$tmp/read-only/x.png"
    like "$ERR" "^emerald: error: $tmp/read-only/x\\.png: cannot write: Permission denied" \
        "read-only output folder: message"
    chmod 755 "$tmp/read-only"
else
    skip "running as root: folder permissions do not stop root" 2
fi

# ------------------------------------------------------------------ no GL context: exit 5
is_exit 5 "render --gpu 9 (no such EGL device)" \
    -- "$EMERALD" render "$SCENE" -q -s 32x24 --gpu 9 -o "$tmp/gpu/x.png"
like "$ERR" '^emerald: error: no usable OpenGL context: tried .*EGL device 9' \
    "--gpu 9: the message says what was tried"
is_exit 5 "render with EMERALD_GPU=9" \
    -- env EMERALD_GPU=9 "$EMERALD" render "$SCENE" -q -s 32x24 -o "$tmp/gpu/x.png"
like "$ERR" '^emerald: error: no usable OpenGL context: tried .*EGL device 9' \
    "EMERALD_GPU=9: the message says what was tried"
[ ! -e "$tmp/gpu" ]
ok $? "no GL context: no output file or folder"
# the context is made on a thread while the scene loads: a bad scene is still the error
# a user hears of first
is_exit 3 "render of a missing scene with --gpu 9: the scene's error, not the context's" \
    -- "$EMERALD" render "$tmp/no-such-scene.txt" -q -s 32x24 --gpu 9 -o "$tmp/gpu/x.png"
like "$ERR" "^emerald: error: $tmp/no-such-scene\\.txt: cannot read" \
    "missing scene with --gpu 9: the message names the scene"
unlike "$ERR" 'OpenGL context' "missing scene with --gpu 9: no word of the context"

# ------------------------------------------------------------------ bad input never crashes
# Damaged models and textures, made here: a model is refused with exit 3 naming it, or
# what is valid is rendered with a warning naming it; a bad texture is a warning and the
# material's default. Never a crash (is_exit fails on a signal), a hang or, under
# `make check SAN=1`, a sanitizer report (which would change the exit status).
B="$tmp/bad-input"
BO="$tmp/bad-out"   # only the renders that are meant to succeed write here
mkdir -p "$B"
cp "$tmp/quad/quad.obj" "$B/quad.obj"
cat >"$B/quad.mtl" <<'MTL'
newmtl grey
Kd 0.7 0.6 0.5
MTL

# bad_model_scene MODEL: a scene with one light and one instance of MODEL.
bad_model_scene() {
    printf '[lights]\n0 0 5 | 1 1 1\n[models]\n%s 0 0 0 | 0 0 0 | 1 | -1 0 | 0\n[camera]\nposition 0 0 4\nlook_at 0 0 0\n' \
        "$1" >"$B/$1.txt"
}

# refused MODEL REGEX: `info` exits 3 with the scene line, the model and REGEX as reason.
refused() {
    local model=$1 regex=$2
    bad_model_scene "$model"
    is_exit 3 "bad model $model is refused" -- "$EMERALD" info "$B/$model.txt"
    like "$ERR" "^emerald: error: $B/$model\\.txt:4(:[0-9]+)?: cannot import model $B/${model//./\\.}: .*$regex" \
        "bad model $model: the message names the scene line, the model and why"
}

# kept MODEL REGEX: `render` exits 0, writes the frame and warns about MODEL with REGEX.
kept() {
    local model=$1 regex=$2
    bad_model_scene "$model"
    is_exit 0 "model $model: what is valid is rendered" \
        -- "$EMERALD" render "$B/$model.txt" -s 32x24 -o "$BO/$model.png"
    is_png "$BO/$model.png" 32x24 "model $model: the frame is written"
    like "$ERR" "^emerald: warning: .*${model//./\\.}.*$regex" "model $model: a warning says what was left out"
}

: >"$B/empty.obj"
refused empty.obj 'too small|empty'
head -c 40 "$B/quad.obj" >"$B/truncated.obj"   # cut inside the vertex list, before any face
refused truncated.obj 'no faces'
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n' >"$B/index-out-of-range.obj"
refused index-out-of-range.obj 'out of range'
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -9\n' >"$B/negative-index.obj"
refused negative-index.obj 'out of range'
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\n' >"$B/no-faces.obj"
refused no-faces.obj 'no faces'
cp "$B/quad.obj" "$B/obj-named.ply"
refused obj-named.ply 'magic'
"$EMERALD" render "$SCENE" -q -s 8x8 -o "$B/picture.png" && cp "$B/picture.png" "$B/png-named.obj"
refused png-named.obj '.'
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n' >"$B/header-cut.ply"
refused header-cut.ply 'no end_header line'
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n' \
    >"$B/index-out-of-range.ply"
refused index-out-of-range.ply 'out of range'
printf 'ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\nend_header\n0\n' >"$B/count-4e9.ply"
refused count-4e9.ply 'announces 4000000000 elements'
# Assimp reads the magic from the second line where the first byte ends a line (\n, \r,
# \f, NUL): the same header there hung it or made it allocate for 4e9 vertices.
for first in '\n' '\r\n' '\rjunk\n' '\fjunk\n'; do
    printf "${first}ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\nend_header\n0\n" \
        >"$B/second-line-magic.ply"
    refused second-line-magic.ply 'announces 4000000000 elements'
done
# "end_header" then a vertical tab is no header end to Assimp, which read on for one and
# hung on this file (found by make fuzz)
printf 'ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\v\0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n' \
    >"$B/end-header-vt.ply"
refused end-header-vt.ply 'no end_header line'
# no importer reads .glb data without glTF's signature, so Assimp took this for PLY by the
# "ply" in it and hung on the header without its end (found by make fuzz)
printf 'plyzgl\nformat ascii 1.0\nelement vertex 4000\n' >"$B/loose-ply-magic.glb"
refused loose-ply-magic.glb 'no end_header line'
# not glTF, so Assimp's glTF importers passed it on, and its Open Game Engine Exchange
# importer read past its buffer on the token "indexarray" (found by make fuzz)
printf 'Hvindexarrayt ' >"$B/not-gltf.gltf"
refused not-gltf.gltf 'not glTF'
cp "$B/not-gltf.gltf" "$B/not-gltf.glb"
refused not-gltf.glb 'not glTF'
printf 'OFF\n3 1000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' >"$B/faces-1e9.off"
refused faces-1e9.off 'announces 1000000000 faces'
head -c 3000 /dev/zero | tr '\0' '\377' >"$B/garbage.glb"
refused garbage.glb '.'
# Assimp 5.2 reads address 1 for an embedded image whose MIME type has no '/'.
printf '%s' '{"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],"meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1,"material":0}]}],"materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}],"textures":[{"source":0}],"images":[{"uri":"data:imagepng;base64,AAAA"}],"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","max":[1,1,0],"min":[0,0,0]},{"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}],"bufferViews":[{"buffer":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}],"buffers":[{"byteLength":42,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAABAAIA"}]}' \
    >"$B/mime-without-slash.gltf"
refused mime-without-slash.gltf 'MIME type without a .*imagepng'
sed 's|data:imagepng|data:image/png|' "$B/mime-without-slash.gltf" >"$B/mime-with-slash.gltf"
bad_model_scene mime-with-slash.gltf
is_exit 0 "the same glTF with a valid MIME type loads" -- "$EMERALD" info "$B/mime-with-slash.gltf.txt"
# Assimp leaks what it had read of this one (a facet of two vertices); under SAN=1 the
# leak is suppressed as Assimp's (cli/sanitizer_options.c) and the exit status stays 3.
printf 'solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid t\n' \
    >"$B/two-vertex-facet.stl"
refused two-vertex-facet.stl 'Invalid number of vertices'

printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv nan 0 0\nv inf 0 0\nv 0 -inf 0\nv 1e30 0 0\nf 1 2 3\nf 1 2 4\nf 1 5 3\nf 6 2 3\nf 1 2 7\n' \
    >"$B/non-finite.obj"
kept non-finite.obj '4 triangles skipped: a corner is not a finite number'
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\np 1 2 3\n' >"$B/points.obj"
kept points.obj 'has no triangles'
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2 3\n' >"$B/lines.obj"
kept lines.obj 'has no triangles'
printf 'v nan nan nan\nv inf 0 0\nv 0 -inf 0\nf 1 2 3\n' >"$B/all-nan.obj"
kept all-nan.obj 'has no triangles'

# A model given to `render` on its own goes through the same checks.
is_exit 3 "render MODEL: a damaged model on its own is refused" \
    -- "$EMERALD" render "$B/header-cut.ply" -s 32x24 -o "$B/x.png"
like "$ERR" "^emerald: error: .*header-cut\\.ply.*no end_header line" "render MODEL: the message names the model"
mkfifo "$B/fifo.obj" 2>/dev/null || mkdir -p "$B/fifo.obj"
is_exit 3 "render MODEL: a FIFO as the model is refused, not opened (no hang)" \
    -- timeout 60 "$EMERALD" render "$B/fifo.obj" -s 32x24 -o "$B/x.png"
like "$ERR" "^emerald: error: .*fifo\\.obj.*not a regular file" "render MODEL: a FIFO: the message says why"

# Textures: a warning naming the texture, and the default; the frame is still rendered.
# png_header W H: a PNG signature and IHDR chunk claiming W x H, nothing more.
png_header() {
    printf '\211PNG\r\n\032\n\000\000\000\rIHDR'
    printf "\\$(printf %03o $(($1 >> 24 & 255)))\\$(printf %03o $(($1 >> 16 & 255)))\\$(printf %03o $(($1 >> 8 & 255)))\\$(printf %03o $(($1 & 255)))"
    printf "\\$(printf %03o $(($2 >> 24 & 255)))\\$(printf %03o $(($2 >> 16 & 255)))\\$(printf %03o $(($2 >> 8 & 255)))\\$(printf %03o $(($2 & 255)))"
    printf '\010\006\000\000\000\000\000\000\000'
}
png_header 100000 100000 >"$B/claims-100000.png"
png_header 9000 9000 >"$B/claims-9000.png"
head -c 100 "$B/picture.png" >"$B/cut.png"
printf '\377\330\377\340\000\020JFIF\000\001\001\000\000\001\000\001\000\000\377\333\000\103\000' >"$B/cut.jpg"
mkdir -p "$B/folder.png"
mkfifo "$B/fifo.png" 2>/dev/null || : >"$B/fifo.png"
# bad_texture FILE REGEX: quad.obj with FILE as its diffuse map renders, with a warning.
bad_texture() {
    local texture=$1 regex=$2 name=${1%.*}-${1##*.}
    sed "s/^usemtl grey/usemtl textured/; s/^mtllib quad.mtl/mtllib $name.mtl/" "$B/quad.obj" >"$B/$name.obj"
    printf 'newmtl textured\nmap_Kd %s\n' "$texture" >"$B/$name.mtl"
    bad_model_scene "$name.obj"
    is_exit 0 "texture $texture: the frame is rendered" \
        -- "$EMERALD" render "$B/$name.obj.txt" -s 32x24 -o "$BO/$name.png"
    like "$ERR" "^emerald: warning: .*texture $B/${texture//./\\.} $regex.*using the default" \
        "texture $texture: a warning names it and says why"
}
bad_texture missing.png 'cannot be read \(No such file or directory\)'
bad_texture claims-100000.png 'is 100000x100000, over the limit of 16384 per side and 256 MiB decoded'
bad_texture claims-9000.png 'is 9000x9000, over the limit of 16384 per side and 256 MiB decoded'
bad_texture cut.png 'cannot be decoded'
bad_texture cut.jpg 'cannot be decoded'
bad_texture folder.png 'cannot be read \(not a regular file\)'
bad_texture fifo.png 'cannot be read \(not a regular file\)'

# Absurd options beyond those above: exit 2.
usage_error "--time-step nan" '--time-step: expected a number from .*found "nan"' \
    -- "$EMERALD" render "$SCENE" --time-step nan -o "$U/a.png"
usage_error "--time-step 0" '--time-step: expected a number from .*found "0"' \
    -- "$EMERALD" render "$SCENE" --time-step 0 -o "$U/a.png"
usage_error "--size 64x0" '--size: expected each side from 1 to 16384, found "64x0"' \
    -- "$EMERALD" render "$SCENE" -s 64x0 -o "$U/a.png"
usage_error "--size -5x5" '--size: expected WIDTHxHEIGHT.*found "-5x5"' \
    -- "$EMERALD" render "$SCENE" -s -5x5 -o "$U/a.png"
usage_error "--frames ''" '--frames : the frame list is empty' \
    -- "$EMERALD" render "$SCENE" -f "" -o "$U/a_#.png"
usage_error "--frames 99999999999" '--frames 99999999999: expected a frame number \(0 to 100000000\)' \
    -- "$EMERALD" render "$SCENE" -f 99999999999 -o "$U/a_#.png"
usage_error "--frames 1-2-3" '--frames 1-2-3: unexpected "-3"' \
    -- "$EMERALD" render "$SCENE" -f 1-2-3 -o "$U/a_#.png"
usage_error "--aov ''" '--aov: unknown AOV ""' -- "$EMERALD" render "$SCENE" --aov "" -o "$U/a.png"
usage_error "--shard 0/0" '--shard: expected K/N' -- "$EMERALD" render "$SCENE" --shard 0/0 -o "$U/a.png"
[ ! -e "$U" ]
ok $? "the absurd options leave no output file or folder behind"

tmpfiles=$(find "$tmp" -name '*.tmp*')
is "$tmpfiles" "" "no temporary file left anywhere"

done_testing
