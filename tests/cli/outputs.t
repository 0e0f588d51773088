#!/usr/bin/env bash
# Every output path creates its folders as -o does (frames, AOVs, --timings, --trace,
# --contact-sheet, path --dump, sweep --csv, compare --diff), text outputs are never
# left half-written, and the path CSV holds the shortest text of each float that reads
# back to the same float.
source "$(dirname "$0")/tap.sh"

write_quad_scene "$tmp/quad"
SCENE="$tmp/quad/scene.txt"
DEMO="$REPO_ROOT/scenes/demo.txt"

# ------------------------------------------------------------------ folders
is_exit 0 "render: every output into folders that do not exist yet" \
    -- "$EMERALD" render "$SCENE" -q -s 32x18 -f 0-1 -o "$tmp/o/a/f_#.png" --aov normal \
    --timings "$tmp/t/b/t.csv" --trace "$tmp/tr/c/t.json" --contact-sheet "$tmp/cs/d/s_#.png"
for file in o/a/f_0.png o/a/f_1.normal.png t/b/t.csv tr/c/t.json cs/d/s_1.png; do
    ok $([ -s "$tmp/$file" ] && echo 0 || echo 1) "render wrote $file"
done
is_exit 0 "path --dump into a new folder" -- "$EMERALD" path "$DEMO" -f 0-3 --dump "$tmp/p/e/cam.csv"
is "$(wc -l <"$tmp/p/e/cam.csv" | tr -d ' ')" "5" "path --dump: a header and 4 rows in p/e/cam.csv"
is_exit 0 "sweep --csv into a new folder" \
    -- "$EMERALD" sweep "$SCENE" --set size=16x8,32x18 --repeat 1 --warmup 0 --csv "$tmp/s/f/s.csv"
is "$(wc -l <"$tmp/s/f/s.csv" | tr -d ' ')" "3" "sweep --csv: a header and 2 rows in s/f/s.csv"
"$EMERALD" render "$SCENE" -q -s 32x18 -o "$tmp/a.png" && "$EMERALD" render "$SCENE" -q -s 32x18 \
    --ambient 0.5 -o "$tmp/b.png"
is_exit 1 "compare --diff into a new folder (the images differ)" \
    -- "$EMERALD" compare "$tmp/a.png" "$tmp/b.png" --diff "$tmp/d/g/diff.png"
is_png "$tmp/d/g/diff.png" 32x18 "compare wrote d/g/diff.png"

# ------------------------------------------------------------------ nothing half-written
is_exit 2 "a sweep whose second combination fails" \
    -- "$EMERALD" sweep "$SCENE" --set size=16x8,12000x12000 --repeat 1 --warmup 0 --csv "$tmp/half/s.csv"
is "$(ls -A "$tmp/half" 2>/dev/null | wc -l | tr -d ' ')" "0" "... leaves neither its CSV nor a temporary file"
mkdir -p "$tmp/ro" && chmod a-w "$tmp/ro"
if [ "$(id -u)" -ne 0 ]; then
    is_exit 4 "path --dump into a read-only folder" -- "$EMERALD" path "$DEMO" --dump "$tmp/ro/cam.csv"
else
    is_exit 4 "path --dump where a file stands in for a folder" \
        -- bash -c ': >"$0/file" && exec "$1" path "$2" --dump "$0/file/cam.csv"' "$tmp" "$EMERALD" "$DEMO"
fi
like "$ERR" '^emerald: error: .*(cannot create folder|cannot write)' "... says so"

# ------------------------------------------------------------------ shortest floats
is_exit 0 "path --dump of the demo's first 40 frames" -- "$EMERALD" path "$DEMO" -f 0-39 --dump "$tmp/cam.csv"
is "$(sed -n 3p "$tmp/cam.csv" | cut -d, -f1-2)" "1,0.1" "frame 1 is at time 0.1, not 0.100000001"
is "$(sed -n 2p "$tmp/cam.csv")" "0,0,12.73,5,8.23,0.75,1.7,-3.63" "frame 0: the scene's own numbers as written"
# every field is the shortest %.Ng (N 1..9) that reads back to the same float
bad=$(perl -e '
    sub float { unpack("f", pack("f", $_[0])) }
    sub shortest { my $f = float($_[0]);
        for my $n (1 .. 9) { my $t = sprintf("%.${n}g", $f); return $t if float($t) == $f } }
    <STDIN>;
    while (<STDIN>) { chomp; my @f = split /,/; shift @f;
        for (@f) { print "$_ (shortest ", shortest($_), ")\n" if shortest($_) ne $_ } }' <"$tmp/cam.csv")
is "$bad" "" "every number of the path CSV is its float's shortest round-trip text"

done_testing
