#!/bin/sh
# bench/run.sh: the speed figures of `make bench`, each a ratio of two timings taken in
# the same run on the same machine, printed and kept in bench/results/ with a
# description of the machine.
#   (a) render-only frame time (deferred + SSAO, nothing written) / the floor pass
#       (one trivial full-screen pass into the same G-buffer targets, same size)
#   (b) frame time writing PNG files / render-only (wall time of 20 frames each)
#   (c) 1024 lights / 1 light (bench/lights.txt, --light-cutoff 0.004)
#   (d) resident memory after 1000 frames / after 10
#   (e) the AO passes (AO + blur or denoise, --timings-sync) of --ao gtao / of the
#       16-sample --ao hemisphere, on the demo, at full resolution; and
#       (e2) gtao at --ssao-resolution half / the 16-sample hemisphere at full (issue 13's
#       cost target), (e3) hemisphere half / hemisphere full (issue 12)
#   (f) PNG encode time and size of the default filter (sub) / libpng's adaptive one and
#       / no filter (issue "Faster than every peer", item 4)
#   (g) the lighting pass (--timings-sync) of --lighting fragment / tiled on the demo, and
#       of auto / tiled on bench/lights.txt with 1024 lights (issue 12, item 1)
# at 1280x720 on the demo and on bench/spider.txt (../shared/models). Targets:
# (a) <= 4, (b) <= 1.25, (c) <= 3, (d) <= 1.05, (e) <= 1, (e2) <= 1, (g) demo < 1,
# lights <= 1.
# BENCH_MEMORY_SIZE (default 1280x720) and BENCH_MEMORY_FRAMES (default 1000) size (d).
set -eu
cd "$(dirname "$0")/.."
EMERALD=${EMERALD:-./emerald}
SIZE=1280x720
MEMORY_SIZE=${BENCH_MEMORY_SIZE:-$SIZE}
MEMORY_FRAMES=${BENCH_MEMORY_FRAMES:-1000}
work=$(mktemp -d "${TMPDIR:-/tmp}/emerald-bench.XXXXXX")
trap 'rm -rf "$work"' EXIT
stamp=$(date -u +%Y%m%dT%H%M%SZ)
result="bench/results/$stamp-$(hostname 2>/dev/null || echo host).txt"

# median of one CSV column (by header name) of a timings file
median() {
    awk -F, -v name="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) c = i; next }
        { print $c }' "$1" | sort -g |
        awk '{ v[n++] = $1 } END { print (n % 2) ? v[int(n / 2)] : (v[n / 2 - 1] + v[n / 2]) / 2 }'
}
# the median_ms of the row whose first cell is $2 in a sweep table
sweep_median() {
    awk -F, -v key="$2" 'NR > 1 && $1 == key { print $3 }' "$1"
}
# seconds of the frame loop of 20 frames, as `render -v` reports it
loop_seconds() {
    scene=$1
    shift
    "$EMERALD" render "$scene" -v -s $SIZE -f 0-19 "$@" 2>&1 |
        sed -n 's/^emerald: 20 frames in \([0-9.]*\) s.*/\1/p'
}
ratio() {
    awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", (b > 0) ? a / b : 0 }'
}
verdict() {
    awk -v r="$1" -v t="$2" 'BEGIN { print (r <= t) ? "meets" : "misses" }'
}

describe_machine() {
    echo "date: $stamp"
    echo "cpu: $(grep -m1 'model name' /proc/cpuinfo 2>/dev/null | cut -d: -f2 | sed 's/^ //') x $(nproc)"
    echo "memory: $(awk '/MemTotal/ { printf "%.1f GiB", $2 / 1048576 }' /proc/meminfo)"
    "$EMERALD" render scenes/demo.txt -s 16x16 --no-write -v -o "$work/probe.png" 2>&1 | sed -n 1p |
        sed 's/^emerald: /gl: /'
    echo "emerald: $("$EMERALD" --version)"
}

bench_scene() {
    scene=$1
    name=$2
    "$EMERALD" sweep "$scene" -s $SIZE -f 0-4 --repeat 2 --set mode=deferred,floor \
        --csv "$work/$name-floor.csv" -q
    a=$(ratio "$(sweep_median "$work/$name-floor.csv" deferred)" "$(sweep_median "$work/$name-floor.csv" floor)")
    # wall time of the whole frame loop (-v), the writer thread's last frame included
    render_only=$(loop_seconds "$scene" --no-write -o "$work/$name/f_##.png")
    with_png=$(loop_seconds "$scene" -o "$work/$name/f_##.png")
    b=$(ratio "$with_png" "$render_only")
    "$EMERALD" render "$scene" -q -s "$MEMORY_SIZE" -f "0-$((MEMORY_FRAMES - 1))" --no-write \
        -o "$work/$name/m_#.png" --timings "$work/$name-memory.csv"
    early=$(awk -F, 'NR == 11 { print $NF }' "$work/$name-memory.csv")
    late=$(awk -F, 'END { print $NF }' "$work/$name-memory.csv")
    d=$(ratio "$late" "$early")
    echo "$name (a) render-only / floor pass:   $a ($(verdict "$a" 4) <= 4)"
    echo "$name (b) with PNG files / render-only: $b ($(verdict "$b" 1.25) <= 1.25)"
    echo "$name (d) memory after $MEMORY_FRAMES / after 10 frames ($MEMORY_SIZE): $d ($early kB -> $late kB; $(verdict "$d" 1.05) <= 1.05)"
}

# ms of the AO passes (median AO pass + median blur pass) of 9 demo frames, --ao $1
# --ssao-resolution $2 (default full)
ao_ms() {
    csv="$work/ao-$1-${2:-full}.csv"
    "$EMERALD" render scenes/demo.txt -q -s $SIZE -f 0-8 --no-write --timings-sync \
        --ao "$1" --ssao-resolution "${2:-full}" --ssao-samples 16 --timings "$csv" \
        -o "$work/ao/f_#.png"
    awk -v a="$(median "$csv" ssao_ms)" -v b="$(median "$csv" blur_ms)" \
        'BEGIN { printf "%.1f", a + b }'
}

# (g): the median lighting_ms of a scene's frames for each of two --lighting paths, the
# two rendered in turn three times (one path's runs are not all in one stretch of the
# shared machine's load); prints "MS_A MS_B"
lighting_pair() {
    scene=$1 frames=$2 a=$3 b=$4
    shift 4
    for round in 1 2 3; do
        for path in "$a" "$b"; do
            "$EMERALD" render "$scene" -q -s $SIZE -f "$frames" --no-write --timings-sync \
                --lighting "$path" "$@" --timings "$work/lighting-$path-$round.csv" \
                -o "$work/lighting/f_#.png"
        done
    done
    for path in "$a" "$b"; do
        awk 'FNR > 1 || NR == 1' "$work"/lighting-"$path"-[123].csv >"$work/lighting-$path.csv"
        printf '%s ' "$(median "$work/lighting-$path.csv" lighting_ms)"
    done
}
lighting_ratios() {
    set -- $(lighting_pair scenes/demo.txt 0-8 fragment tiled)
    g=$(ratio "$1" "$2")
    echo "demo (g) lighting fragment / tiled:     $g ($1 ms / $2 ms; $(verdict "$g" 0.99) < 1)"
    set -- $(lighting_pair bench/lights.txt 0-2 auto tiled --light-cutoff 0.004)
    g=$(ratio "$1" "$2")
    echo "lights (g) 1024 lights auto / tiled:    $g ($1 ms / $2 ms; $(verdict "$g" 1) <= 1)"
}

# (e), (e2), (e3): the AO lines, alone with BENCH_AO_ONLY=1
ao_lines() {
    hemisphere=$(ao_ms hemisphere)
    gtao=$(ao_ms gtao)
    gtao_half=$(ao_ms gtao half)
    hemisphere_half=$(ao_ms hemisphere half)
    e=$(ratio "$gtao" "$hemisphere")
    e2=$(ratio "$gtao_half" "$hemisphere")
    e3=$(ratio "$hemisphere_half" "$hemisphere")
    echo "demo (e) AO passes gtao / hemisphere-16: $e ($gtao ms / $hemisphere ms; $(verdict "$e" 1) <= 1)"
    echo "demo (e2) AO passes gtao half / hemisphere-16 full: $e2 ($gtao_half ms / $hemisphere ms; $(verdict "$e2" 1) <= 1)"
    echo "demo (e3) AO passes hemisphere-16 half / full: $e3 ($hemisphere_half ms / $hemisphere ms)"
}

if [ "${BENCH_AO_ONLY:-0}" = 1 ]; then
    ao_lines
    exit 0
fi

# (f): encode ms (median of 10 frames) and bytes of frame 9 for each filter
png_filters() {
    for filter in sub adaptive none; do
        "$EMERALD" render scenes/demo.txt -q -s $SIZE -f 0-9 --png-filter $filter \
            -o "$work/png-$filter/f_#.png" --timings "$work/png-$filter.csv"
        eval "encode_$filter=\$(median \"\$work/png-\$filter.csv\" encode_ms)"
        eval "bytes_$filter=\$(wc -c < \"\$work/png-\$filter/f_9.png\" | tr -d ' ')"
    done
    echo "demo (f) PNG sub / adaptive: encode $(ratio "$encode_sub" "$encode_adaptive"), size $(ratio "$bytes_sub" "$bytes_adaptive"); sub / none: encode $(ratio "$encode_sub" "$encode_none"), size $(ratio "$bytes_sub" "$bytes_none")"
}

{
    describe_machine
    echo
    bench_scene scenes/demo.txt demo
    if [ -d ../shared/models ]; then
        bench_scene bench/spider.txt spider
    else
        echo "spider: skipped, ../shared/models is absent"
    fi
    "$EMERALD" sweep bench/lights.txt -s $SIZE -f 0-2 --repeat 2 --light-cutoff 0.004 \
        --set lights=1,1024 --csv "$work/lights.csv" -q
    c=$(ratio "$(sweep_median "$work/lights.csv" 1024)" "$(sweep_median "$work/lights.csv" 1)")
    echo "lights (c) 1024 lights / 1 light:       $c ($(verdict "$c" 3) <= 3)"
    ao_lines
    png_filters
    lighting_ratios
    echo
    echo "per-pass medians (ms) of the demo, render-only:"
    cat "$work/demo-floor.csv"
    echo "lights sweep:"
    cat "$work/lights.csv"
} | tee "$result"
echo "kept in $result"
