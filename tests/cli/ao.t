#!/usr/bin/env bash
# ao.t: the AO method (issue 13): --ao hemisphere|gtao|off and the scene's [render] ao.
# hemisphere is the default for scene files and gives the same bytes as before; --ao off
# is --ssao off; gtao is the default for a model file; bad values are errors with their
# exit status. How close gtao is to ray-traced AO is test_ao's (tests/unit/test_ao.c).
source "$(dirname "$0")/tap.sh"

DEMO="$REPO_ROOT/scenes/demo.txt"
MODEL="$REPO_ROOT/../shared/models/emerald/sphere/sphere.obj"
render() { "$EMERALD" render "$@" -q -f 0 -s 96x54; }
# same A B: the same pixels (files differ in their metadata: the scene path)
same() { "$EMERALD" compare "$1" "$2" >/dev/null 2>&1; }

is_exit 2 "--ao bogus" -- "$EMERALD" render "$DEMO" --ao bogus -o "$tmp/u.png"
like "$ERR" '^emerald: error: --ao: expected one of hemisphere, gtao, off, found "bogus"' \
    "--ao bogus: message"

printf '[render]\nao fancy\n[models]\n%s 0 0 0 | 0 0 0 | 1 | -1 0 | 0\n' \
    "$REPO_ROOT/scenes/demo/crate.obj" >"$tmp/bad.txt"
is_exit 3 "[render] ao fancy" -- "$EMERALD" render "$tmp/bad.txt" -o "$tmp/u.png"
like "$ERR" "^emerald: error: $tmp/bad.txt:2:4: ao: expected one of hemisphere, gtao, off, found \"fancy\"" \
    "[render] ao fancy: FILE:LINE:COL message"
[ ! -e "$tmp/u.png" ]
ok $? "no output file after the errors"

render "$DEMO" -o default.png && render "$DEMO" --ao hemisphere -o hemisphere.png &&
    same default.png hemisphere.png
ok $? "a scene's default is --ao hemisphere"
render "$DEMO" --ao gtao -o gtao.png && ! same gtao.png hemisphere.png
ok $? "--ao gtao renders another AO"
render "$DEMO" --ao off -o off.png && render "$DEMO" --ssao off -o ssao-off.png &&
    same off.png ssao-off.png && ! same off.png hemisphere.png
ok $? "--ao off is --ssao off"

# the demo with "ao gtao" in its [render] section; its models are found by --asset-root
sed 's/^\[render\]$/[render]\nao gtao/' "$DEMO" >scene-gtao.txt
grep -q '^ao gtao$' scene-gtao.txt
ok $? "a scene with [render] ao gtao"
ROOT="--asset-root $REPO_ROOT/scenes"
render scene-gtao.txt $ROOT -o scene-gtao.png
scene_status=$?
render scene-gtao.txt $ROOT --ssao on -o scene-gtao-on.png &&
    render scene-gtao.txt $ROOT --ssao off -o scene-gtao-off.png &&
    render scene-gtao.txt $ROOT --ao hemisphere -o scene-hemisphere.png
cli_status=$?
[ $scene_status -eq 0 ] && same scene-gtao.png gtao.png
ok $? "[render] ao gtao is --ao gtao"
[ $cli_status -eq 0 ] && same scene-gtao-on.png gtao.png && same scene-gtao-off.png off.png &&
    same scene-hemisphere.png hemisphere.png
ok $? "the command line overrides [render] ao (--ssao on keeps its method)"

render "$MODEL" -o model.png && render "$MODEL" --ao gtao -o model-gtao.png &&
    render "$MODEL" --ao hemisphere -o model-hemisphere.png &&
    same model.png model-gtao.png && ! same model.png model-hemisphere.png
ok $? "a model file's default is --ao gtao"

"$EMERALD" render "$DEMO" -q -s 64x36 --ao gtao --aov ssao,ssao-raw --exr-float -o aov.exr &&
    "$EMERALD" render "$DEMO" -q -s 64x36 --ao hemisphere --aov ssao,ssao-raw --exr-float \
        -o aov-h.exr && ! same aov.exr aov-h.exr
ok $? "the ssao AOVs carry the method that ran"

"$EMERALD" render --help >help.txt
like help.txt '[-]-ao hemisphere[|]gtao[|]off' "--help names --ao"

# --ssao-resolution full|half (issue 12): how close half is to full is test_ao_resolution's
is_exit 2 "--ssao-resolution quarter" -- "$EMERALD" render "$DEMO" --ssao-resolution quarter -o "$tmp/u.png"
like "$ERR" '^emerald: error: --ssao-resolution: expected one of full, half, found "quarter"' \
    "--ssao-resolution quarter: message"
printf '[render]\nssao_resolution low\n[models]\n%s 0 0 0 | 0 0 0 | 1 | -1 0 | 0\n' \
    "$REPO_ROOT/scenes/demo/crate.obj" >"$tmp/bad-resolution.txt"
is_exit 3 "[render] ssao_resolution low" -- "$EMERALD" render "$tmp/bad-resolution.txt" -o "$tmp/u.png"
like "$ERR" "^emerald: error: $tmp/bad-resolution.txt:2:17: ssao_resolution: expected one of full, half, found \"low\"" \
    "[render] ssao_resolution low: FILE:LINE:COL message"
render "$DEMO" --ssao-resolution full -o full.png && same default.png full.png &&
    render "$DEMO" --ssao-resolution half -o half.png && ! same half.png full.png
ok $? "a scene's default is --ssao-resolution full; half renders another AO"
sed 's/^\[render\]$/[render]\nssao_resolution half/' "$DEMO" >scene-half.txt
render scene-half.txt $ROOT -o scene-half.png && same scene-half.png half.png &&
    render scene-half.txt $ROOT --ssao-resolution full -o scene-full.png && same scene-full.png full.png
ok $? "[render] ssao_resolution half is --ssao-resolution half, and the command line overrides it"
render "$MODEL" --ssao-resolution half -o model-half.png && same model.png model-half.png &&
    render "$MODEL" --ssao-resolution full -o model-full.png && ! same model.png model-full.png
ok $? "a model file's default is --ssao-resolution half"
"$EMERALD" render "$DEMO" -q -s 63x35 --ssao-resolution half --ao hemisphere --aov ssao,ssao-raw \
    --exr-float -o odd.exr && "$EMERALD" render "$DEMO" -q -s 63x35 --ssao-resolution half --ao gtao \
    --ssao-blur off --aov ssao-raw -o odd.png
ok $? "half resolution renders an odd size (ceil(w/2) x ceil(h/2)), AOVs and blur off included"
# A frame's AO is its own: a target the frame does not clear would keep the frame
# before's where the background now is
for size in full half; do
    "$EMERALD" render "$DEMO" -q -s 320x180 -f 0-60:20 --ao gtao --ssao-resolution $size \
        -o "seq-$size-##.png" &&
        "$EMERALD" render "$DEMO" -q -s 320x180 -f 60 --ao gtao --ssao-resolution $size \
            -o "one-$size-##.png" && same "seq-$size-60.png" "one-$size-60.png"
    ok $? "--ao gtao --ssao-resolution $size: frame 60 after frames 0-40 is frame 60 alone"
done
like help.txt '[-]-ssao-resolution full[|]half' "--help names --ssao-resolution"

done_testing
