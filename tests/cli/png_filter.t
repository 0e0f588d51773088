#!/usr/bin/env bash
# png_filter.t: --png-filter changes the bytes of a PNG, never its pixels: the default
# (sub) is smaller than no filter, adaptive no larger than sub by more than 10%, and a
# bad value is a usage error.
source "$(dirname "$0")/tap.sh"
DEMO="$REPO_ROOT/scenes/demo.txt"
for filter in default none adaptive; do
    args=()
    [ "$filter" = default ] || args=(--png-filter "$filter")
    is_exit 0 "render with --png-filter $filter" -- "$EMERALD" render "$DEMO" -f 60 -s 320x180 -q \
        "${args[@]}" -o "$tmp/$filter.png"
done
size() { wc -c <"$1" | tr -d ' '; }
ok $(($(size "$tmp/default.png") < $(size "$tmp/none.png") ? 0 : 1)) \
    "the default filter (sub) is smaller than none: $(size "$tmp/default.png") < $(size "$tmp/none.png")"
ok $(($(size "$tmp/default.png") * 100 <= $(size "$tmp/adaptive.png") * 110 ? 0 : 1)) \
    "sub is within 10% of adaptive: $(size "$tmp/default.png") vs $(size "$tmp/adaptive.png")"
for filter in none adaptive; do
    is_exit 0 "$filter: the same pixels as sub" -- "$EMERALD" compare "$tmp/default.png" "$tmp/$filter.png" --fail 0
done
is_exit 2 "--png-filter bogus" -- "$EMERALD" render "$DEMO" -q --png-filter bogus -o "$tmp/x.png"
like "$ERR" '--png-filter: expected one of sub, none, up, average, paeth, adaptive, found "bogus"' \
    "the message lists the filters"
done_testing
