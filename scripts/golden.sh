#!/bin/sh
# golden.sh: the golden-image suite of golden/cases.txt (see golden/README.md).
#
#   sh scripts/golden.sh check [NAME...]   render every case (or the ones named) into
#       $GOLDEN_OUT/actual/NAME/, compare each image with its approved image using the
#       case's thresholds (emerald compare); on any failure write $GOLDEN_OUT/report.html
#       (expected, actual and difference heat map side by side for each failing image),
#       say where it is, and exit 1
#   sh scripts/golden.sh update [NAME...]  re-render the approved images of every case (or
#       the ones named), on purpose: look at each new image before committing it
#   sh scripts/golden.sh list              print the case names
#
# Environment: EMERALD, the binary (default ./emerald in the repository root); GOLDEN_OUT,
# the work folder (default build/golden); GOLDEN_IMAGES, the approved images (default
# golden/images). Relative paths are taken from the folder the script is started in.
# Exit status: 0 every image passes (or was updated), 1 an image failed or a render
# failed, 2 usage error or a bad line in the manifest.
set -eu

usage() {
    echo "usage: sh scripts/golden.sh check|update|list [NAME...]" >&2
    exit 2
}
[ $# -ge 1 ] || usage
mode=$1
shift
case $mode in check | update | list) ;; *) usage ;; esac

caller=$PWD
absolute() {
    case $1 in /*) echo "$1" ;; *) echo "$caller/$1" ;; esac
}
cd "$(dirname "$0")/.."
root=$PWD
EMERALD=$(absolute "${EMERALD:-$root/emerald}")
out=$(absolute "${GOLDEN_OUT:-$root/build/golden}")
images=$(absolute "${GOLDEN_IMAGES:-$root/golden/images}")
manifest=$root/golden/cases.txt
tab=$(printf '\t')

# The manifest as NAME<tab>RENDER<tab>COMPARE lines; exits 2 on a malformed line.
read_cases() {
    awk -F'|' '
        /^[ \t]*(#|$)/ { next }
        {
            for (i = 1; i <= NF; i++) gsub(/^[ \t]+|[ \t]+$/, "", $i)
            if (NF != 3 || $2 == "") {
                printf "golden: %s:%d: expected NAME | RENDER ARGUMENTS | COMPARE OPTIONS\n", FILENAME, NR > "/dev/stderr"
                bad = 1; next
            }
            if ($1 !~ /^[A-Za-z0-9-]+$/ || seen[$1]++) {
                printf "golden: %s:%d: case name \"%s\" is not letters, digits and - or is used twice\n", FILENAME, NR, $1 > "/dev/stderr"
                bad = 1; next
            }
            print $1 "\t" $2 "\t" $3
        }
        END { exit bad ? 2 : 0 }' "$manifest"
}

mkdir -p "$out"
read_cases >"$out/cases.tsv" || exit 2

# selected NAME: true when no names were given or NAME is one of them.
selected() {
    [ -z "$wanted" ] && return 0
    case " $wanted " in *" $1 "*) return 0 ;; esac
    return 1
}
wanted="$*"
for name in $wanted; do
    cut -f1 "$out/cases.tsv" | grep -qx -- "$name" || {
        echo "golden: no case \"$name\" in golden/cases.txt" >&2
        exit 2
    }
done

if [ "$mode" = list ]; then
    cut -f1 "$out/cases.tsv"
    exit 0
fi
[ -x "$EMERALD" ] || {
    echo "golden: EMERALD=$EMERALD is not an executable file (build with make first)" >&2
    exit 2
}

# render_case NAME ARGUMENTS DIR: renders into DIR (emptied first); stderr in DIR.log.
render_case() {
    rm -rf "$3"
    mkdir -p "$3"
    set -f # the arguments are split on blanks but never globbed
    # shellcheck disable=SC2086
    "$EMERALD" render $2 -q -o "$3/$1_####.png" </dev/null 2>"$3.log" || {
        set +f
        return 1
    }
    set +f
}

# ------------------------------------------------------------------ update
update_case() {
    name=$1
    if ! render_case "$name" "$2" "$out/update/$name"; then
        echo "golden: $name: render failed:" >&2
        sed 's/^/    /' "$out/update/$name.log" >&2
        return 1
    fi
    mkdir -p "$images"
    rm -f "$images/${name}_"*.png
    for file in "$out/update/$name/"*.png; do
        cp "$file" "$images/"
        echo "updated ${images#"$root"/}/${file##*/}"
    done
}

if [ "$mode" = update ]; then
    status=0
    while IFS=$tab read -r name render compare; do
        selected "$name" || continue
        update_case "$name" "$render" || status=1
    done <"$out/cases.tsv"
    [ $status -eq 0 ] && echo "golden: look at every updated image before committing it"
    exit $status
fi

# ------------------------------------------------------------------ check
html_escape() {
    sed -e 's/&/\&amp;/g' -e 's/</\&lt;/g' -e 's/>/\&gt;/g'
}

# fail_image NAME FILE REASON_FILE: records a failing image for the report.
fail_image() {
    failed=$((failed + 1))
    printf '%s\t%s\t%s\n' "$1" "$2" "$3" >>"$out/failures.tsv"
    if [ -f "$images/$2" ]; then
        mkdir -p "$out/expected"
        cp "$images/$2" "$out/expected/$2"
    fi
    echo "FAILED  $2: $(tail -n 1 "$3")"
}

# compare_image NAME FILE COMPARE_OPTIONS: one rendered image against its approved one.
compare_image() {
    name=$1 file=$2 log=$out/compare/$2.txt
    checked=$((checked + 1))
    if [ ! -f "$images/$file" ]; then
        echo "no approved image ${images#"$root"/}/$file (make golden-update, then look at it)" >"$log"
        fail_image "$name" "$file" "$log"
        return
    fi
    set -f
    # shellcheck disable=SC2086
    if "$EMERALD" compare "$images/$file" "$out/actual/$name/$file" $3 \
        --diff "$out/diff/$file" </dev/null >"$log" 2>&1; then
        set +f
        echo "ok      $file: $(tail -n 1 "$log")"
    else
        set +f
        fail_image "$name" "$file" "$log"
    fi
}

check_case() {
    name=$1
    if ! render_case "$name" "$2" "$out/actual/$name"; then
        cp "$out/actual/$name.log" "$out/compare/$name.render.txt"
        echo "render failed: emerald render $2" >>"$out/compare/$name.render.txt"
        checked=$((checked + 1))
        fail_image "$name" "$name (render)" "$out/compare/$name.render.txt"
        return
    fi
    for rendered in "$out/actual/$name/"*.png; do
        if [ -f "$rendered" ]; then compare_image "$name" "${rendered##*/}" "$3"; fi
    done
    for approved in "$images/${name}_"*.png; do
        [ -f "$approved" ] || continue
        [ -f "$out/actual/$name/${approved##*/}" ] && continue
        echo "approved image ${approved##*/} was not rendered by: emerald render $2" \
            >"$out/compare/${approved##*/}.txt"
        checked=$((checked + 1))
        fail_image "$name" "${approved##*/}" "$out/compare/${approved##*/}.txt"
    done
    return 0
}

# One section per failing image; image paths are relative to the report.
write_report() {
    {
        echo '<!DOCTYPE html><html><head><meta charset="utf-8"><title>emerald golden check</title>'
        echo '<style>body{font-family:sans-serif;background:#222;color:#ddd}img{image-rendering:pixelated;max-width:32vw}td{vertical-align:top;padding:4px}pre{background:#111;padding:6px}</style></head><body>'
        echo "<h1>emerald golden check: $failed of $checked images failed</h1>"
        echo '<p>Heat map: black equal; blue under the case'"'"'s --fail threshold; red, yellow, white over it (white at the max error).</p>'
        while IFS=$tab read -r name file log; do
            echo "<h2>$name: $file</h2><pre>"
            html_escape <"$log"
            echo '</pre><table><tr><th>expected (approved)</th><th>actual</th><th>difference</th></tr><tr>'
            for img in "expected/$file" "actual/$name/$file" "diff/$file"; do
                if [ -f "$out/$img" ]; then
                    echo "<td><a href=\"$img\"><img src=\"$img\" alt=\"$img\"></a></td>"
                else
                    echo "<td>(none)</td>"
                fi
            done
            echo '</tr></table>'
        done <"$out/failures.tsv"
        echo '</body></html>'
    } >"$out/report.html"
}

rm -rf "$out/actual" "$out/diff" "$out/expected" "$out/compare" "$out/report.html"
mkdir -p "$out/actual" "$out/diff" "$out/compare"
: >"$out/failures.tsv"
failed=0 checked=0 cases=0
started=$(date +%s)
while IFS=$tab read -r name render compare; do
    selected "$name" || continue
    cases=$((cases + 1))
    check_case "$name" "$render" "$compare"
done <"$out/cases.tsv"
seconds=$(($(date +%s) - started))

if [ $failed -eq 0 ]; then
    echo "golden: all $checked images of $cases cases pass (${seconds} s)"
    exit 0
fi
write_report
echo "golden: $failed of $checked images failed (${seconds} s); report: $out/report.html" >&2
exit 1
