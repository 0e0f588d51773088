#!/usr/bin/env bash
# Textures decoded on worker threads (one per core): the warnings of the ones that cannot
# be used come in the material order, once per use, as on one thread; a texture shared
# by materials is one image; the frames are the same bytes run after run.
source "$(dirname "$0")/tap.sh"

good="$REPO_ROOT/../shared/models/box-textured/CesiumLogoFlat.png"
if [ ! -f "$good" ]; then
    skip "../shared/models is not there" 6
    done_testing
    exit 0
fi
M="$tmp/m"
mkdir -p "$M"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\nmtllib m.mtl\n' >"$M/t.obj"
for material in a b c d; do
    printf 'usemtl %s\nf 1/1/1 2/2/1 3/3/1\n' "$material" >>"$M/t.obj"
done
# bad.png twice (two warnings), GOOD.PNG found by letter case, missing.jpg twice
cat >"$M/m.mtl" <<'MTL'
newmtl a
map_Kd bad.png
map_Ks missing.jpg
map_bump good.png
newmtl b
map_Kd bad.png
map_Ks GOOD.PNG
map_d alsobad.tga
newmtl c
map_Kd good.png
map_Ks missing.jpg
newmtl d
map_Kd other.png
MTL
echo garbage >"$M/bad.png"
echo junk >"$M/alsobad.tga"
cp "$good" "$M/good.png"
# another picture (stb_image reads by content, not by name): a worker handing one
# material the other's pixels would show in the frames
cp "$REPO_ROOT/../shared/models/spider/SpiderTex.jpg" "$M/other.png"

is_exit 0 "a model whose textures partly fail" -- "$EMERALD" render "$M/t.obj" -s 32x18 -o "$tmp/a.png"
cat >"$tmp/expected.txt" <<EXPECTED
emerald: warning: $M/t.obj: texture $M/bad.png cannot be decoded (unknown image type); using the default
emerald: warning: $M/t.obj: texture $M/missing.jpg cannot be read (No such file or directory); using the default
emerald: warning: $M/t.obj: texture $M/bad.png cannot be decoded (unknown image type); using the default
emerald: warning: $M/t.obj: texture $M/GOOD.PNG does not exist; using $M/good.png (the same name but for letter case)
emerald: warning: $M/t.obj: texture $M/alsobad.tga cannot be decoded (unknown image type); using the default
emerald: warning: $M/t.obj: texture $M/missing.jpg cannot be read (No such file or directory); using the default
EXPECTED
diff "$tmp/expected.txt" "$ERR" >"$tmp/diff.txt"
ok $? "the warnings in material order, one per use" || diag "$(cat "$tmp/diff.txt")"
is_exit 0 "emerald info on it" -- "$EMERALD" info "$M/t.obj"
like "$OUT" '^textures: 2 images, 3 missing$' "info: good.png (shared by three uses) and other.png are one image each, 3 missing"
for run in 1 2 3; do
    "$EMERALD" render "$M/t.obj" -q -s 32x18 -o "$tmp/r$run.png" || echo "run $run failed"
done
cmp -s "$tmp/a.png" "$tmp/r1.png" && cmp -s "$tmp/r1.png" "$tmp/r2.png" && cmp -s "$tmp/r2.png" "$tmp/r3.png"
ok $? "the same bytes run after run"
is_exit 0 "Sponza's 69 textures on the workers" -- "$EMERALD" info "$REPO_ROOT/../shared/models/sponza/Sponza.gltf"
like "$OUT" '^textures: 69 images \(4 with the same pixels as another, stored once\), 0 missing$' \
    "info: every Sponza texture decoded, the 4 repeated pictures stored once"

done_testing
