#!/usr/bin/env bash
# golden.t: the golden-image suite (golden/cases.txt) as part of `make check`: every case
# renders and passes against golden/images/; a wrong approved image fails and writes
# report.html with images that exist at the relative paths it names; update writes images
# that the next check passes exactly; the case thresholds catch a changed pass (SSAO off
# against on); and every approved image belongs to a case.
source "$(dirname "$0")/tap.sh"

GOLDEN="$REPO_ROOT/scripts/golden.sh"
IMAGES="$REPO_ROOT/golden/images"

# ------------------------------------------------------------------ the suite passes
is_exit 0 "golden.sh check: every case passes" -- env GOLDEN_OUT="$tmp/check" sh "$GOLDEN" check
like "$OUT" '^golden: all [0-9]+ images of [0-9]+ cases pass' "check: the summary line"
unlike "$OUT" '^FAILED' "check: no image failed"
[ ! -e "$tmp/check/report.html" ]
ok $? "check: no report when everything passes"
[ "$STATUS" -eq 0 ] || diag "$(grep FAILED "$OUT")"

# ------------------------------------------------------------------ a failing image
cp -r "$IMAGES" "$tmp/wrong"
cp "$IMAGES/demo-ssao-off_0060.png" "$tmp/wrong/demo_0060.png"
is_exit 1 "check against a wrong approved image fails (SSAO off approved for SSAO on)" \
    -- env GOLDEN_OUT="$tmp/fail" GOLDEN_IMAGES="$tmp/wrong" sh "$GOLDEN" check demo
like "$OUT" '^FAILED  demo_0060\.png: FAILURE' "the failing image is named with the reason"
like "$ERR" "report: $tmp/fail/report\\.html" "it says where the report is"
R="$tmp/fail/report.html"
like "$R" '<img src="expected/demo_0060\.png"' "report: the expected image"
like "$R" '<img src="actual/demo/demo_0060\.png"' "report: the actual image"
like "$R" '<img src="diff/demo_0060\.png"' "report: the heat map"
missing=0
for src in $(grep -o 'src="[^"]*"' "$R" | sed 's/^src="//; s/"$//'); do
    [ -f "$tmp/fail/$src" ] || { missing=1; diag "missing: $src"; }
done
ok $missing "report: every img path exists relative to the report"
is_png "$tmp/fail/diff/demo_0060.png" 320x180 "the heat map has the frame's size"

rm "$tmp/wrong/crate-path_0010.png"
is_exit 1 "check with an approved image missing fails" \
    -- env GOLDEN_OUT="$tmp/fail2" GOLDEN_IMAGES="$tmp/wrong" sh "$GOLDEN" check crate-path
like "$OUT" '^FAILED  crate-path_0010\.png: no approved image' "missing approved image: named"

# ------------------------------------------------------------------ update
is_exit 0 "update writes the approved images of a case" \
    -- env GOLDEN_OUT="$tmp/up" GOLDEN_IMAGES="$tmp/new" sh "$GOLDEN" update crate-path
is "$(cd "$tmp/new" && echo *)" "crate-path_0000.png crate-path_0010.png crate-path_0020.png" \
    "update: the three frames of crate-path"
is_exit 0 "check against the updated images passes" \
    -- env GOLDEN_OUT="$tmp/up2" GOLDEN_IMAGES="$tmp/new" sh "$GOLDEN" check crate-path
like "$OUT" '^golden: all 3 images of 1 cases pass' "check after update: 3 images pass"
exact=0
for f in "$tmp/up2/compare"/*.txt; do
    grep -q '^max abs error   0$' "$f" || { exact=1; diag "not exact: ${f##*/}"; }
done
ok $exact "check after update: the renders equal the updated images exactly (max error 0)"

# ------------------------------------------------------------------ the manifest
is_exit 0 "list prints the case names" -- sh "$GOLDEN" list
like "$OUT" '^demo$' "list: demo"
cases=$(tr '\n' ' ' <"$OUT")
orphans=""
for f in "$IMAGES"/*.png; do
    name=${f##*/}
    case " $cases " in *" ${name%%_*} "*) ;; *) orphans="$orphans $name" ;; esac
done
is "$orphans" "" "every approved image belongs to a case"
is_exit 2 "an unknown case name" -- sh "$GOLDEN" check no-such-case
is_exit 2 "an unknown mode" -- sh "$GOLDEN" approve

done_testing
