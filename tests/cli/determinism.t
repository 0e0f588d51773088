#!/usr/bin/env bash
# determinism.t: the same command twice writes byte-identical files (DESIGN.md, output
# contract): PNG frames of the demo scene and of a model on a path, 16-bit PNG, forward
# mode, PNG AOVs, and EXR files with AOV layers; each part that needs a render option the
# binary lacks skips with a message. Then `emerald compare` agrees (exit 0, max error 0).
source "$(dirname "$0")/tap.sh"

DEMO="$REPO_ROOT/scenes/demo.txt"
PATH_SCENE="$REPO_ROOT/golden/scenes/crate-path.txt"
"$EMERALD" render --help >"$tmp/render-help.txt"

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

# has_option OPTION: render --help lists it.
has_option() {
    grep -E -q -e "^ +(-[a-z], )?$1( |$)" "$tmp/render-help.txt"
}

twice demo png "$DEMO" -f 0,60,150 -s 160x90
twice path png "$PATH_SCENE" -f 0-20:10 -s 160x90
twice ssao-raw png "$DEMO" -f 60 -s 160x90 --ssao-samples 64 --ssao-blur off

compare_same() {
    is_exit 0 "compare agrees: $1" -- "$EMERALD" compare "$tmp/one/$1" "$tmp/two/$1" ${2:+--channels "$2"}
    like "$OUT" '^max abs error +0$' "compare: max abs error 0 for $1"
}
compare_same demo/f_0060.png

if has_option --bit-depth; then
    twice deep png "$DEMO" -f 60 -s 160x90 --bit-depth 16
    compare_same deep/f_0060.png
else
    skip "render has no --bit-depth yet" 6
fi
if has_option --mode && "$EMERALD" render --mode forward -s 4x4 "$DEMO" -q -o "$tmp/probe.png" 2>/dev/null; then
    twice forward png "$DEMO" -f 60 -s 160x90 --mode forward
else
    skip "render has no --mode forward yet" 4
fi
if has_option --aov; then
    twice aov png "$DEMO" -f 60 -s 160x90 --aov position,normal,albedo,specular,shininess,depth,ssao,ssao-raw
    is "$(cd "$tmp/one/aov" && echo *)" \
        "f_0060.albedo.png f_0060.depth.png f_0060.normal.png f_0060.png f_0060.position.png f_0060.shininess.png f_0060.specular.png f_0060.ssao-raw.png f_0060.ssao.png" \
        "aov: one PNG per AOV beside the frame"
else
    skip "render has no --aov yet" 5
fi

# EXR: only once the binary accepts an .exr output name.
if "$EMERALD" render "$DEMO" -s 8x8 -q -o "$tmp/probe.exr" 2>"$tmp/probe.err"; then
    twice exr exr "$DEMO" -f 0,60 -s 160x90
    compare_same exr/f_0060.exr
    if has_option --aov; then
        twice exr-aov exr "$DEMO" -f 60 -s 160x90 --aov all
        compare_same exr-aov/f_0060.exr N
    else
        skip "render has no --aov yet" 6
    fi
else
    skip "render does not write .exr yet: $(head -n 1 "$tmp/probe.err")" 12
fi

done_testing
