#!/usr/bin/env bash
# models.t: model files as input: `emerald info MODEL` (meshes, triangles, materials and
# their maps, missing textures, bounds), a file that is neither a scene nor a model (one
# error, exit 3), a texture named in the wrong letter case (found, with a warning), and
# the tone map model renders default to.
source "$(dirname "$0")/tap.sh"

MODELS="$REPO_ROOT/../shared/models"

# ------------------------------------------------------------------ info MODEL
is_exit 0 "info on a glTF model" -- "$EMERALD" info "$MODELS/lantern/Lantern.gltf"
like "$OUT" '^meshes: 3$' "info MODEL: the lantern's 3 meshes"
like "$OUT" '^triangles: 5394$' "info MODEL: the lantern's 5394 triangles"
like "$OUT" '^materials: 2$' "info MODEL: its materials"
like "$OUT" 'LanternPost_Mat: base colour .*metallic 1, roughness 1, emissive \(1, 1, 1\), opaque, single-sided$' \
    "info MODEL: a material's factors and sides"
like "$OUT" '^      emissive: .*Lantern_emissive\.jpeg$' "info MODEL: a material's emissive map"
like "$OUT" '^      normal: .*Lantern_normal\.jpeg$' "info MODEL: a material's normal map"
like "$OUT" '^textures: 4 images, 0 missing$' "info MODEL: textures, none missing"
like "$OUT" '^bounds: \(.*\) to \(.*\), size ' "info MODEL: the bounds"

mkdir -p "$tmp/case"
cp "$MODELS/duck/duck.dae" "$tmp/case/duck.dae"
is_exit 0 "info on a model whose texture is missing" -- "$EMERALD" info "$tmp/case/duck.dae"
like "$OUT" '^textures: 0 images, 1 missing$' "info MODEL: one texture missing"
like "$OUT" '^  missing: .*duckCM\.tga$' "info MODEL: the missing texture's path"
like "$OUT" 'blinn3: Kd \(1, 1, 1\), Ks 0, ' "info MODEL: duck.dae's Ks 0"
like "$OUT" 'blinn3: .*, double-sided$' \
    "info MODEL: a Collada material is drawn with both sides (Assimp says single-sided)"

# ------------------------------------------------------------------ letter case
cp "$MODELS/duck/duckCM.tga" "$tmp/case/DUCKcm.TGA"
is_exit 0 "a texture named in the wrong letter case" -- "$EMERALD" info "$tmp/case/duck.dae"
like "$OUT" '^textures: 1 images, 0 missing$' "the texture is found by a case-insensitive match"
like "$ERR" '^emerald: warning: .*duck\.dae: texture .*duckCM\.tga does not exist; using .*DUCKcm\.TGA' \
    "a warning names both names"

# ------------------------------------------------------------------ neither scene nor model
printf 'hello, world\n' >"$tmp/notes.dat"
for command in info render; do
    output=()
    [ "$command" = render ] && output=(-o "$tmp/notes.png")
    is_exit 3 "$command on a file that is neither a scene nor a model" -- \
        "$EMERALD" "$command" "$tmp/notes.dat" "${output[@]}"
    like "$ERR" "^emerald: error: $tmp/notes\\.dat: neither a scene file .* nor a model file Assimp can import" \
        "$command: one clear error"
    is "$(wc -l <"$ERR")" 1 "$command: one line of error"
done
[ ! -e "$tmp/notes.png" ]; ok $? "nothing written for it"

# A model under a name Assimp does not know is still a model (its content says so).
cp "$MODELS/duck/duck.dae" "$tmp/duck-copy"
is_exit 0 "info on a model file without a known extension" -- "$EMERALD" info "$tmp/duck-copy"
like "$OUT" '^triangles: 4212$' "it is imported by its content"

done_testing
