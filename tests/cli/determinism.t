#!/usr/bin/env bash
# determinism.t: the same command twice writes byte-identical files (DESIGN.md, output
# contract): PNG frames of the demo scene and of a model on a path, 16-bit PNG, forward
# mode, PNG AOVs, and EXR files with AOV layers; a render option the binary lacks fails
# (it is not skipped). Then `emerald compare` agrees (exit 0, max error 0).
source "$(dirname "$0")/tap.sh"

DEMO="$REPO_ROOT/scenes/demo.txt"
PATH_SCENE="$REPO_ROOT/golden/scenes/crate-path.txt"

# twice NAME EXT ARGS...: renders ARGS into $tmp/one/NAME_####.EXT and $tmp/two/...,
# then checks that both runs wrote the same set of files with the same bytes.
twice() {
    local name=$1 ext=$2 f differ=0
    shift 2
    is_exit 0 "$name: first run" -- "$EMERALD" render "$@" -q -o "$tmp/one/$name/f_####.$ext"
    is_exit 0 "$name: second run" -- "$EMERALD" render "$@" -q -o "$tmp/two/$name/f_####.$ext"
    is "$(cd "$tmp/one/$name" && echo *)" "$(cd "$tmp/two/$name" && echo *)" \
        "$name: both runs wrote the same files"
    for f in "$tmp/one/$name"/*; do
        cmp -s "$f" "$tmp/two/$name/${f##*/}" || { differ=1; diag "differs: ${f##*/}"; }
    done
    ok $differ "$name: byte-identical ($(cd "$tmp/one/$name" && echo * | wc -w) files)"
}

twice demo png "$DEMO" -f 0,60,150 -s 160x90
twice path png "$PATH_SCENE" -f 0-20:10 -s 160x90
twice ssao-raw png "$DEMO" -f 60 -s 160x90 --ssao-samples 64 --ssao-blur off

compare_same() {
    is_exit 0 "compare agrees: $1" -- "$EMERALD" compare "$tmp/one/$1" "$tmp/two/$1" ${2:+--channels "$2"}
    like "$OUT" '^max abs error +0$' "compare: max abs error 0 for $1"
}
compare_same demo/f_0060.png

twice deep png "$DEMO" -f 60 -s 160x90 --bit-depth 16
compare_same deep/f_0060.png
twice forward png "$DEMO" -f 60 -s 160x90 --mode forward
twice aov png "$DEMO" -f 60 -s 160x90 --aov position,normal,albedo,specular,shininess,depth,ssao,ssao-raw
is "$(cd "$tmp/one/aov" && echo *)" \
    "f_0060.albedo.png f_0060.depth.png f_0060.normal.png f_0060.png f_0060.position.png f_0060.shininess.png f_0060.specular.png f_0060.ssao-raw.png f_0060.ssao.png" \
    "aov: one PNG per AOV beside the frame"
twice exr exr "$DEMO" -f 0,60 -s 160x90
is "$(cd "$tmp/one/exr" && echo *)" "f_0000.exr f_0060.exr" "exr: one EXR per frame"
compare_same exr/f_0060.exr
twice exr-aov exr "$DEMO" -f 60 -s 160x90 --aov all
compare_same exr-aov/f_0060.exr N

done_testing
