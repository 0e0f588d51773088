#!/usr/bin/env bash
# compare.t: `emerald compare` on small synthetic PNGs (written here by perl, so that each
# difference is known): the figures, --fail/--fail-percent/--hard-fail/--warn semantics,
# exit codes 0/1/2/3, --diff, --json, -q, 16-bit and RGBA input, and an EXR pair when
# `render` can write EXR.
source "$(dirname "$0")/tap.sh"

# mkpng FILE W H BITS COLOR_TYPE EXPR: a PNG whose sample at ($x, $y) in channel $c is
# the perl expression EXPR; COLOR_TYPE 0 grey, 2 RGB, 6 RGBA.
mkpng() {
    perl -MCompress::Zlib -e '
        my ($file, $w, $h, $bits, $type, $expr) = @ARGV;
        my $n = {0 => 1, 2 => 3, 4 => 2, 6 => 4}->{$type};
        my $sample = eval "sub { my (\$x, \$y, \$c) = \@_; $expr }" or die $@;
        my $raw = "";
        for my $y (0 .. $h - 1) {
            $raw .= "\0";
            for my $x (0 .. $w - 1) {
                $raw .= pack($bits == 16 ? "n" : "C", $sample->($x, $y, $_)) for 0 .. $n - 1;
            }
        }
        sub chunk { pack("N", length $_[1]) . $_[0] . $_[1] . pack("N", crc32($_[0] . $_[1])) }
        open my $out, ">:raw", $file or die "$file: $!";
        print $out "\x89PNG\r\n\x1a\n", chunk("IHDR", pack("NNCCCCC", $w, $h, $bits, $type, 0, 0, 0)),
            chunk("IDAT", compress($raw)), chunk("IEND", "");
        close $out or die;
    ' "$@"
}

# 20x10 RGB images: a gradient, and the same with one pixel (3, 4) off by 10/255 in G.
BASE='($x * 12 + $y * 20 + $c * 40) % 256'
mkpng a.png 20 10 8 2 "$BASE"
mkpng b.png 20 10 8 2 "my \$v = $BASE; (\$x == 3 && \$y == 4 && \$c == 1) ? \$v + 10 : \$v"
mkpng small.png 10 10 8 2 "$BASE"
mkpng grey.png 20 10 8 0 '$x * 10'
printf 'not an image\n' >text.png

compare() { is_exit "$1" "$2" -- "$EMERALD" compare "${@:3}"; }

# ------------------------------------------------------------------ help
compare 0 "compare --help" --help
like "$OUT" '^Usage: emerald compare A B' "--help: the usage on stdout"
for option in --fail --fail-percent --hard-fail --warn --warn-percent --channels --diff --json \
    --quiet --help; do
    like "$OUT" "^ +(-[a-z], )?$option( |$)" "compare --help lists $option"
done
like "$OUT" 'Gaussian 11x11 window, sigma 1\.5' "--help says which SSIM"
like "$OUT" 'white at the max error' "--help says how the heat map is scaled"
empty "$ERR" "--help: nothing on stderr"
is_exit 0 "emerald --help" -- "$EMERALD" --help
like "$OUT" '^  compare A B' "emerald --help lists compare"

# ------------------------------------------------------------------ identical
compare 0 "identical images pass" a.png a.png
like "$OUT" '^channels +R,G,B of 20x10$' "identical: R,G,B of 20x10 compared"
like "$OUT" '^mean abs error +0$' "identical: mean abs error 0"
like "$OUT" '^max abs error +0$' "identical: max abs error 0"
like "$OUT" '^RMSE +0$' "identical: RMSE 0"
like "$OUT" '^PSNR +inf$' "identical: PSNR inf"
like "$OUT" '^SSIM +1\.000000$' "identical: SSIM 1"
like "$OUT" '^pixels over T +0 of 200 ' "identical: no pixel over T"
is "$(tail -n 1 "$OUT")" "PASS" "identical: the last line is PASS"
empty "$ERR" "identical: nothing on stderr"

# ------------------------------------------------------------------ one pixel off by 10/255
compare 1 "one pixel off by 10/255 fails with the default --fail 1e-6" a.png b.png
like "$OUT" '^max abs error +0\.0392157 at x 3, y 4, channel G$' "the max and where it is"
like "$OUT" '^mean abs error +6\.53595e-05$' "mean abs error 10/255/600"
like "$OUT" '^pixels over T +1 of 200 \(0\.5%\), over 1e-06$' "1 pixel (0.5%) over T"
like "$OUT" '^PSNR +[0-9.]+ dB$' "PSNR in dB"
like "$OUT" '^FAILURE: 0\.5% of the pixels differ by more than 1e-06' "the last line says FAILURE"
compare 0 "--fail 0.05: under T passes" a.png b.png --fail 0.05
is "$(tail -n 1 "$OUT")" "PASS" "--fail 0.05: PASS"
compare 1 "--fail 0.039: just under the difference fails" a.png b.png --fail 0.039
compare 0 "--fail-percent 0.5: exactly 0.5% over is allowed (more than P fails)" \
    a.png b.png --fail-percent 0.5
compare 1 "--fail-percent 0.4: 0.5% over fails" a.png b.png --fail-percent 0.4
compare 0 "--failpercent (idiff's spelling) works too" a.png b.png --failpercent 1
compare 1 "--hard-fail 0.03 fails even when --fail-percent allows the pixel" \
    a.png b.png --fail-percent 100 --hard-fail 0.03
like "$OUT" '^FAILURE: 1 pixels differ by more than the hard limit 0\.03' "--hard-fail: the reason"
like "$OUT" '^pixels over H +1 of 200' "--hard-fail: its count is shown"
compare 0 "--hard-fail 0.05 with the pixel allowed passes" a.png b.png --fail-percent 1 --hard-fail 0.05

# ------------------------------------------------------------------ warnings
compare 0 "--warn 0.01: a warning still exits 0" a.png b.png --fail 0.05 --warn 0.01
is "$(tail -n 1 "$OUT" | cut -d: -f1)" "WARNING" "--warn: the last line is WARNING"
like "$OUT" '^pixels over W +1 of 200' "--warn: its count is shown"
compare 0 "--warn 0.01 --warn-percent 1: under the share, PASS" \
    a.png b.png --fail 0.05 --warn 0.01 --warn-percent 1
is "$(tail -n 1 "$OUT")" "PASS" "--warn-percent 1: PASS"
compare 0 "--warn-percent 0 alone warns at the --fail threshold" \
    a.png b.png --fail-percent 1 --warn-percent 0
is "$(tail -n 1 "$OUT" | cut -d: -f1)" "WARNING" "--warn-percent alone: WARNING"
compare 1 "a failure wins over a warning" a.png b.png --warn 0.01
is "$(tail -n 1 "$OUT" | cut -d: -f1)" "FAILURE" "fail and warn: FAILURE"

# ------------------------------------------------------------------ -q, --json, --diff
compare 1 "-q: the exit status alone" a.png b.png -q
empty "$OUT" "-q: nothing on stdout"
empty "$ERR" "-q: nothing on stderr"
compare 1 "--json" a.png b.png --json --warn 0.5
is "$(wc -l <"$OUT" | tr -d ' ')" "1" "--json: one line"
if command -v python3 >/dev/null 2>&1 && python3 -c 'import json' 2>/dev/null; then
    python3 -m json.tool "$OUT" >/dev/null
    ok $? "--json: valid JSON (python3 -m json.tool)"
    got=$(python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); print(d["result"], d["max_x"], d["max_y"], d["max_channel"], d["pixels_over_fail"], d["pixels_over_warn"], d["hard_fail"])' "$OUT")
    is "$got" "FAILURE 3 4 G 1 0 None" "--json: result, max place, counts, unused limits null"
else
    grep -E -q '^\{.*"result": "FAILURE"\}$' "$OUT"
    ok $? "--json: one object ending in the result (no python3 to parse it)"
    skip "python3 is not installed"
fi
compare 0 "--json on identical images" a.png a.png --json
like "$OUT" '"psnr": "inf"' "--json: PSNR of identical images is the string \"inf\""
like "$OUT" '"ssim": 1,' "--json: SSIM 1"
compare 1 "--diff writes a heat map" a.png b.png --diff "$tmp/heat/diff.png"
is_png "$tmp/heat/diff.png" 20x10 "--diff: a 20x10 RGB PNG, in a folder it made"
compare 0 "the heat map compares as a PNG with itself" "$tmp/heat/diff.png" "$tmp/heat/diff.png" --channels R
compare 0 "--diff with a passing comparison writes it too" a.png a.png --diff same.png
is_png same.png 20x10 "--diff on identical images: written"
# A folder under a plain file cannot be made, not even by root.
compare 4 "--diff into a folder that cannot be made" a.png b.png --diff "$tmp/a.png/d.png" --fail 1
like "$ERR" "^emerald: error: $tmp/a\\.png" "--diff that cannot be written: message names the place"

# ------------------------------------------------------------------ usage errors: exit 2
compare 2 "no image" 
compare 2 "one image" a.png
like "$ERR" 'two image files are needed' "one image: message"
compare 2 "three images" a.png a.png a.png
compare 2 "an unknown option" a.png a.png --frobnicate
compare 2 "--fail without a value" a.png a.png --fail
compare 2 "--fail -1" a.png a.png --fail -1
like "$ERR" '^emerald: error: --fail: expected a number from 0' "--fail -1: message names the option"
compare 2 "--fail abc" a.png a.png --fail abc
compare 2 "--fail-percent 101" a.png a.png --fail-percent 101
compare 2 "--channels with an empty item" a.png a.png --channels 'R,,G'
compare 2 "--diff that is not a .png" a.png a.png --diff out.tif
compare 2 "usage errors come before reading the files" missing.png missing.png --fail x

# ------------------------------------------------------------------ bad input: exit 3
compare 3 "a missing file" a.png missing.png
like "$ERR" '^emerald: error: missing\.png: cannot read' "missing file: message names it"
mkdir -p folder.png
compare 3 "a folder instead of an image" a.png folder.png
like "$ERR" 'folder\.png: cannot read: Is a directory' "a folder: message"
compare 3 "a file that is not an image" a.png text.png
like "$ERR" 'text\.png: not a PNG or OpenEXR file' "not an image: message"
compare 3 "a size mismatch" a.png small.png
like "$ERR" 'size mismatch: 20x10 against 10x10' "size mismatch: message gives both sizes"
compare 3 "RGB against grey: no channel in common" a.png grey.png
compare 3 "--channels N on PNGs: no such channel group" a.png a.png --channels N
like "$ERR" 'no channel or channel group "N"' "--channels N: message"
compare 0 "--channels G,B on PNGs" a.png b.png --channels B,R
like "$OUT" '^channels +B,R of 20x10$' "--channels B,R: those channels, in that order"

# ------------------------------------------------------------------ 16-bit and RGBA PNGs
mkpng deep.png 20 10 16 2 "($BASE) * 257"
mkpng deep1.png 20 10 16 2 "my \$v = ($BASE) * 257; (\$x == 7 && \$y == 2 && \$c == 2) ? \$v + 1 : \$v"
compare 0 "16-bit v*257 equals 8-bit v (both scale to v/255)" deep.png a.png
like "$OUT" '^max abs error +0$' "16-bit against 8-bit: no difference"
compare 1 "16-bit: one sample off by 1/65535 fails the default threshold" deep.png deep1.png
like "$OUT" '^max abs error +1\.52588e-05 at x 7, y 2, channel B$' "16-bit: 1/65535 at (7, 2) in B"
compare 0 "16-bit: --fail 2e-5 passes it" deep.png deep1.png --fail 2e-5
mkpng rgba.png 20 10 8 6 '$c == 3 ? 255 : $x * 10'
mkpng rgba2.png 20 10 8 6 '$c == 3 ? ($x == 0 ? 0 : 255) : $x * 10'
compare 1 "RGBA: alpha is compared when both have it" rgba.png rgba2.png
like "$OUT" '^channels +R,G,B,A of 20x10$' "RGBA: R,G,B,A compared"
like "$OUT" 'channel A$' "RGBA: the max is in A"
compare 0 "RGBA: --channels R,G,B leaves alpha out" rgba.png rgba2.png --channels R,G,B

# ------------------------------------------------------------------ EXR
# render writes EXR and EXR AOV layers: if it no longer does, these fail (no skip)
write_quad_scene "$tmp/quad"
is_exit 0 "render writes an EXR" -- "$EMERALD" render "$tmp/quad/scene.txt" -s 16x12 -q -o "$tmp/q.exr"
cp "$tmp/q.exr" "$tmp/q2.exr"
compare 0 "EXR: a render against its copy" q.exr q2.exr
like "$OUT" '^channels +R,G,B(,A)? of 16x12$' "EXR: R,G,B(A) compared by default"
compare 3 "EXR against a PNG of another size" q.exr a.png
is_exit 0 "render writes EXR AOV layers" -- "$EMERALD" render "$tmp/quad/scene.txt" -s 16x12 -q \
    --aov normal,albedo,depth -o "$tmp/layers.exr"
compare 0 "EXR --channels N: the normal layer" layers.exr layers.exr --channels N
like "$OUT" '^channels +N\.X,N\.Y,N\.Z of 16x12$' "--channels N: N.X,N.Y,N.Z"
compare 0 "EXR --channels albedo,Z" layers.exr layers.exr --channels albedo,Z
like "$OUT" '^channels +albedo\.R,albedo\.G,albedo\.B,Z of 16x12$' \
    "--channels albedo,Z: in R,G,B order, then Z"
compare 3 "EXR --channels N against a file without normals: mismatch" layers.exr q.exr --channels N
like "$ERR" 'channel mismatch: N\.X is only in the first image' "mismatch: the missing channel is named"
is_exit 0 "render a brighter EXR" -- "$EMERALD" render "$tmp/quad/scene.txt" -s 16x12 -q \
    --aov normal,albedo,depth --ambient 0.5 -o "$tmp/brighter.exr"
compare 1 "EXR: a brighter render fails on R,G,B" layers.exr brighter.exr
compare 0 "EXR: ... but its normals are the same" layers.exr brighter.exr --channels N --json
like "$OUT" '"channels": \["N\.X", "N\.Y", "N\.Z"\]' "--json lists the compared channels"

done_testing
