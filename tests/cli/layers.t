#!/usr/bin/env bash
# layers.t: the architecture holds (README, "Architecture"): cli/ reaches the engine only
# through renderer/emerald.h (and the plain-data error.h and scene.h), no GL in cli/ or
# in emerald.h, every long option of render/path/sweep is spelled once in cli/ (the option
# table), every option --help lists is in the man page, and no number shared with GLSL is
# defined in a shader.
source "$(dirname "$0")/tap.sh"
cd "$REPO_ROOT" || exit 1

engine_headers=$(cd renderer && find . -name '*.h' | sed 's|.*/||' | sort)
allowed="emerald.h error.h scene.h"
bad=""
for header in $engine_headers; do
    case " $allowed " in *" $header "*) continue ;; esac
    if grep -l "#include \"$header\"" cli/*.c cli/*.h >/dev/null 2>&1; then
        bad="$bad $header"
    fi
done
is "$bad" "" "cli/ includes no engine header but emerald.h, error.h and scene.h"
unlike "$(grep -E '#include [<"](epoxy|EGL|GL)/' cli/*.c cli/*.h renderer/emerald.h)" '.' \
    "no GL or EGL header in cli/ or emerald.h"
unlike "$(grep -E '\bGL(uint|int|enum|sizei)\b|\bgl[A-Z][a-zA-Z]+\(' cli/*.c cli/*.h renderer/emerald.h)" '.' \
    "no GL type or call in cli/ or emerald.h"

"$EMERALD" render --help >"$tmp/render.txt"
"$EMERALD" path --help >"$tmp/path.txt"
"$EMERALD" sweep --help >"$tmp/sweep.txt"
options=$(cat "$tmp/render.txt" "$tmp/path.txt" "$tmp/sweep.txt" |
    grep -oE '^ +(-[a-z], )?--[a-z0-9-]+' | grep -oE -- '--[a-z0-9-]+' | sort -u)
count=$(echo "$options" | wc -w)
ok $((count < 50)) "--help lists the table's options ($count)"
twice=""
missing=""
for option in $options; do
    name=${option#--}
    # compare has an option table of its own; choice lists (..., NULL}) hold values
    spelled=$(cat $(ls cli/*.c | grep -v -e compare.c -e main.c) | grep -v 'NULL};' | grep -o "\"$name\"" | wc -l)
    [ "$spelled" -eq 1 ] || twice="$twice $option($spelled)"
    grep -qF -e "\\-\\-$(echo "$name" | sed 's/-/\\-/g')" man/emerald.1 || missing="$missing $option"
done
is "$twice" "" "each long option is spelled once in cli/"
is "$missing" "" "every option of --help is in man/emerald.1"

shared=$(grep -oE '^#define EM_[A-Z0-9_]+' renderer/gpu/shader_shared.h | awk '{print $2}')
redefined=""
for name in $shared; do
    grep -q "#define $name\b" shaders/*.glsl $(ls renderer/*/*.h renderer/*.h | grep -v shader_shared.h) &&
        redefined="$redefined $name"
done
is "$redefined" "" "no constant of shader_shared.h is defined again in C or GLSL"
done_testing
