#!/bin/sh
# bench/run.sh: the speed figures of `make bench`, each a ratio of two timings taken in
# the same run on the same machine, printed with its target and kept in bench/results/
# with a description of the machine.
#   (a) render-only frame time (deferred + SSAO, nothing written) / the floor pass
#       (one trivial full-screen pass into the same G-buffer targets, same size)
#   (b) frame time writing PNG files / render-only (wall time of 20 frames each, median of 3)
#   (c) 1024 lights / 1 light (bench/lights.txt, --light-cutoff 0.004)
#   (d) resident memory after 1000 frames / after 10
#   (e) the AO's cost (the frame's time over its time with --ssao off, --timings-sync)
#       of --ao gtao / of the
#       16-sample --ao hemisphere, on the demo, at full resolution; and
#       (e2) gtao at --ssao-resolution half / the 16-sample hemisphere at full (issue 13's
#       cost target), (e3) hemisphere half / hemisphere full (issue 12)
#   (f) PNG encode time and size of the default filter (sub) / libpng's adaptive one and
#       / no filter (issue "Faster than every peer", item 4)
#   (h) one image per process: wall time of `emerald render MODEL -o x.png` / of
#       `xvfb-run f3d MODEL -q --output x.png` (f3d's SSAO on), median of 3 each
#   (i) seconds per frame of a sequence: Blender EEVEE (1 sample, GTAO, via
#       ../shared/peers/bl_anim.py: the median of the frame times it logs, frame 1 and its
#       shader compilation left out) / emerald (--orbit, the -v loop time over N = 24
#       frames, which includes writing the last frame's file after the loop), on a model
#       orbit and a Sponza turntable
#   (j) peak resident memory rendering ../shared/models/sponza: emerald's turntable of it
#       (--orbit 5, PNG files), the work of Blender's Sponza turntable (4 frames), whose
#       peak is printed beside it; and bench/sponza.txt (5 frames) for reference
#   (g) the lighting pass (--timings-sync) of --lighting fragment / tiled on the demo, and
#       of auto / tiled on bench/lights.txt with 1024 lights (issue 12, item 1; over 128
#       lights in view auto takes the tiled pass too, so this one shows that auto costs
#       nothing, within the noise)
# at 1280x720 on the demo, bench/spider.txt and bench/sponza.txt (../shared/models) and,
# for (h) and (i), ../shared/models/lantern (the textured model with normal maps closest
# to the nanosuit class). Targets (issue 12, item 6): (a) <= 14 on the demo, <= 10 on
# bench/sponza.txt (the multi-model scene; the spider's is printed for reference),
# (b) <= 1.15, (c) <= 3, (d) <= 1.05, (e) <= 1, (e2) <= 1, (g) demo < 1, lights <= 1, (h) <= 0.6, (i) >= 15 (model) and >= 12
# (Sponza), (j) <= 450 MB. (h) and (i) are skipped with a message where f3d, xvfb-run or
# blender is missing.
# BENCH_ONLY="a b h" runs only those lines (letters a-j; default all). BENCH_MEMORY_SIZE
# (default 1280x720) and BENCH_MEMORY_FRAMES (default 1000) size (d).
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
# for the targets that are a lower bound (how many times faster than a peer)
verdict_at_least() {
    awk -v r="$1" -v t="$2" 'BEGIN { print (r >= t) ? "meets" : "misses" }'
}
# is line $1 (a letter) among BENCH_ONLY (default every line)?
want() {
    case " ${BENCH_ONLY:-a b c d e f g h i j} " in
    *" $1 "*) return 0 ;;
    esac
    return 1
}
have() {
    command -v "$1" >/dev/null 2>&1
}
median_of() {
    printf '%s\n' "$@" | sort -g |
        awk '{ v[n++] = $1 } END { print (n % 2) ? v[int(n / 2)] : (v[n / 2 - 1] + v[n / 2]) / 2 }'
}
# wall seconds of a command (output to the log $1); a failure is reported, not fatal
wall_seconds() {
    log=$1
    shift
    t0=$(date +%s.%N)
    "$@" >"$log" 2>&1 || { echo "bench: $1 failed (exit $?): $(tail -n 1 "$log")" >&2; }
    t1=$(date +%s.%N)
    awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", b - a }'
}
# runs a command and writes its peak resident memory (kB) to $1: /usr/bin/time where the
# package is installed, else the last VmHWM read while it runs
run_peak() {
    out=$1
    shift
    if [ -x /usr/bin/time ]; then
        /usr/bin/time -o "$out.time" -f %M "$@" || return $?
        tail -n 1 "$out.time" >"$out"
        return 0
    fi
    "$@" &
    pid=$!
    peak=0
    while kill -0 "$pid" 2>/dev/null; do
        v=$(awk '/^VmHWM/ { print $2 }' "/proc/$pid/status" 2>/dev/null || true)
        [ -n "$v" ] && peak=$v
        sleep 0.1
    done
    status=0
    wait "$pid" || status=$?
    echo "$peak" >"$out"
    return $status
}
megabytes() {
    awk -v k="$1" 'BEGIN { printf "%.0f", k * 1.024 / 1000 }'
}

describe_machine() {
    echo "date: $stamp"
    echo "cpu: $(grep -m1 'model name' /proc/cpuinfo 2>/dev/null | cut -d: -f2 | sed 's/^ //') x $(nproc)"
    echo "memory: $(awk '/MemTotal/ { printf "%.1f GiB", $2 / 1048576 }' /proc/meminfo)"
    echo "load: $(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null) (other jobs share the machine where this is high)"
    "$EMERALD" render scenes/demo.txt -s 16x16 --no-write -v -o "$work/probe.png" 2>&1 | sed -n 1p |
        sed 's/^emerald: /gl: /'
    echo "emerald: $("$EMERALD" --version)"
    if have f3d; then echo "f3d: $(f3d --version 2>&1 | sed -n 1p)"; fi
    if have blender; then echo "blender: $(blender --version 2>/dev/null | sed -n 1p)"; fi
}

# (a): render-only / floor pass, against target $3 (none: printed for reference)
line_a() {
    scene=$1
    name=$2
    "$EMERALD" sweep "$scene" -s $SIZE -f 0-4 --repeat 2 --set mode=deferred,floor \
        --csv "$work/$name-floor.csv" -q
    a=$(ratio "$(sweep_median "$work/$name-floor.csv" deferred)" "$(sweep_median "$work/$name-floor.csv" floor)")
    if [ -n "${3:-}" ]; then
        echo "$name (a) render-only / floor pass:   $a ($(verdict "$a" "$3") <= $3)"
    else
        echo "$name (a) render-only / floor pass:   $a (for reference; no target for this scene)"
    fi
}
line_b() {
    scene=$1
    name=$2
    # wall time of the whole frame loop (-v), the writer thread's last frame included; the
    # median of 3 rounds, each taken in turn (one 20-frame loop read 1.10 to 1.20 on the
    # demo in three runs in a row)
    render_only_runs= with_png_runs=
    for round in 1 2 3; do
        render_only_runs="$render_only_runs $(loop_seconds "$scene" --no-write -o "$work/$name/f_##.png")"
        with_png_runs="$with_png_runs $(loop_seconds "$scene" -o "$work/$name/f_##.png")"
    done
    render_only=$(median_of $render_only_runs)
    with_png=$(median_of $with_png_runs)
    b=$(ratio "$with_png" "$render_only")
    echo "$name (b) with PNG files / render-only: $b ($with_png s / $render_only s, median of 3; $(verdict "$b" 1.15) <= 1.15)"
}
line_d() {
    scene=$1
    name=$2
    "$EMERALD" render "$scene" -q -s "$MEMORY_SIZE" -f "0-$((MEMORY_FRAMES - 1))" --no-write \
        -o "$work/$name/m_#.png" --timings "$work/$name-memory.csv"
    early=$(awk -F, 'NR == 11 { print $NF }' "$work/$name-memory.csv")
    late=$(awk -F, 'END { print $NF }' "$work/$name-memory.csv")
    d=$(ratio "$late" "$early")
    echo "$name (d) memory after $MEMORY_FRAMES / after 10 frames ($MEMORY_SIZE): $d ($early kB -> $late kB; $(verdict "$d" 1.05) <= 1.05)"
}

# Pools the CSV rows of the rounds, $1-1.csv to $1-9.csv, into $1.csv (one header).
pool_rounds() {
    awk 'FNR > 1 || NR == 1' "$1"-[1-9].csv >"$1.csv"
}

# The AO configurations of (e), (e2), (e3) and --ssao off, each "method:resolution".
AO_CONFIGS="off:full hemisphere:full gtao:full gtao:half hemisphere:half"

# 9 demo frames with each AO configuration, rendered in turn three times (one
# configuration's runs are not all in one stretch of the shared machine's load, as for
# (g)); each configuration's frames pooled into $work/ao-METHOD-RESOLUTION.csv
ao_render() {
    for round in 1 2 3; do
        for config in $AO_CONFIGS; do
            "$EMERALD" render scenes/demo.txt -q -s $SIZE -f 0-8 --no-write --timings-sync \
                --ao "${config%:*}" --ssao-resolution "${config#*:}" --ssao-samples 16 \
                --timings "$work/ao-${config%:*}-${config#*:}-$round.csv" -o "$work/ao/f_#.png"
        done
    done
    for config in $AO_CONFIGS; do
        pool_rounds "$work/ao-${config%:*}-${config#*:}"
    done
}

# ms of the AO with --ao $1 --ssao-resolution $2 (after ao_render): the median frame over
# the median frame with --ssao off (the AO passes, and at half size the upsample the
# lighting pass does as it reads the term; the lighting pass alone was not a fair
# baseline: it reads the AO target, and took 14 ms more with AO on at full size though
# its program was the same)
ao_ms() {
    awk -v a="$(median "$work/ao-$1-$2.csv" total_ms)" \
        -v b="$(median "$work/ao-off-full.csv" total_ms)" 'BEGIN { printf "%.1f", a - b }'
}

# (g): the median lighting_ms of a scene's frames for each of two --lighting paths, the
# two rendered in turn four times, A B, B A, B A, A B (one path's runs are not all in one
# stretch of the shared machine's load, and each goes first as often); prints "MS_A MS_B".
# Each run's -v lines are kept in $work/lighting-PATH-ROUND.log.
lighting_pair() {
    scene=$1 frames=$2 a=$3 b=$4
    shift 4
    for round in 1 2 3 4; do
        order="$a $b"
        case $round in 2 | 3) order="$b $a" ;; esac
        for path in $order; do
            "$EMERALD" render "$scene" -v -s $SIZE -f "$frames" --no-write --timings-sync \
                --lighting "$path" "$@" --timings "$work/lighting-$path-$round.csv" \
                -o "$work/lighting/f_#.png" 2>"$work/lighting-$path-$round.log" ||
                { cat "$work/lighting-$path-$round.log" >&2; exit 1; }
        done
    done
    for path in "$a" "$b"; do
        pool_rounds "$work/lighting-$path"
        printf '%s ' "$(median "$work/lighting-$path.csv" lighting_ms)"
    done
}
lighting_ratios() {
    set -- $(lighting_pair scenes/demo.txt 0-8 fragment tiled)
    g=$(ratio "$1" "$2")
    echo "demo (g) lighting fragment / tiled:     $g ($1 ms / $2 ms; $(verdict "$g" 0.99) < 1)"
    set -- $(lighting_pair bench/lights.txt 0-2 auto tiled --light-cutoff 0.004)
    g=$(ratio "$1" "$2")
    # which pass auto chose (its first run's -v): where it is the tiled one in every frame,
    # the two figures time the same pass and differ by the machine's noise
    chose=$(sed -n 's/^emerald: lighting pass: //p' "$work/lighting-auto-1.log")
    echo "lights (g) 1024 lights auto / tiled:    $g ($1 ms / $2 ms; $(verdict "$g" 1) <= 1; auto's pass: $chose)"
}

# (e), (e2), (e3): the AO lines (BENCH_ONLY=e runs only these)
ao_lines() {
    ao_render
    hemisphere=$(ao_ms hemisphere full)
    gtao=$(ao_ms gtao full)
    gtao_half=$(ao_ms gtao half)
    hemisphere_half=$(ao_ms hemisphere half)
    e=$(ratio "$gtao" "$hemisphere")
    e2=$(ratio "$gtao_half" "$hemisphere")
    e3=$(ratio "$hemisphere_half" "$hemisphere")
    echo "demo (e) AO passes gtao / hemisphere-16: $e ($gtao ms / $hemisphere ms; $(verdict "$e" 1) <= 1)"
    echo "demo (e2) AO passes gtao half / hemisphere-16 full: $e2 ($gtao_half ms / $hemisphere ms; $(verdict "$e2" 1) <= 1)"
    echo "demo (e3) AO passes hemisphere-16 half / full: $e3 ($hemisphere_half ms / $hemisphere ms)"
}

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

# The peers' model: no model in ../shared/models has the nanosuit's 20-40k triangles;
# Lantern (5.4k, 3 meshes, base colour, normal, metallic-roughness and emissive maps) is
# the one of its kind (textured, normal-mapped, several meshes, glTF, which all three
# programs read).
PEER_MODEL=$(pwd)/../shared/models/lantern/Lantern.gltf
SPONZA=$(pwd)/../shared/models/sponza/Sponza.gltf
XVFB_SCREEN="-screen 0 1920x1080x24"

# (h): one image per process, emerald and f3d taking turns, median of 3 each
one_image() {
    if ! have f3d || ! have xvfb-run; then
        echo "lantern (h) one image per process: skipped, f3d or xvfb-run is missing (apt-get install f3d xvfb)"
        return 0
    fi
    mkdir -p "$work/h"
    em=
    f3=
    for i in 1 2 3; do
        em="$em $(wall_seconds "$work/h-emerald.log" "$EMERALD" render "$PEER_MODEL" -q -s $SIZE -o "$work/h/emerald.png")"
        rm -f "$work/h/f3d.png"
        f3="$f3 $(wall_seconds "$work/h-f3d.log" xvfb-run -a -s "$XVFB_SCREEN" f3d "$PEER_MODEL" -q \
            --output "$work/h/f3d.png" --resolution "$(echo $SIZE | tr x ,)")"
        if [ ! -s "$work/h/f3d.png" ]; then
            echo "lantern (h) one image per process: skipped, f3d wrote no image: $(tail -n 1 "$work/h-f3d.log")"
            return 0
        fi
    done
    xvfb=$(wall_seconds "$work/h-xvfb.log" xvfb-run -a -s "$XVFB_SCREEN" true)
    # shellcheck disable=SC2086 # the lists are words on purpose
    em=$(median_of $em)
    # shellcheck disable=SC2086
    f3=$(median_of $f3)
    h=$(ratio "$em" "$f3")
    echo "lantern (h) one image per process, emerald / f3d -q: $h ($em s / $f3 s, median of 3, f3d's including ${xvfb} s of xvfb-run alone; $(verdict "$h" 0.6) <= 0.6)"
}

# runs bl_anim.py for $2 frames of its orbit of model $1 at $SIZE (log $work/bl-$3.log,
# peak memory in kB to $work/bl-$3.rss); a run already made (same tag) is reused
blender_run() {
    log="$work/bl-$3.log"
    [ -s "$log" ] && return 0
    # shellcheck disable=SC2046 # W H
    xvfb-run -a -s "$XVFB_SCREEN" /usr/bin/time -o "$work/bl-$3.time" -f %M \
        blender -b --factory-startup --python ../shared/peers/bl_anim.py -- \
        "$1" EEVEE 1 1 $(echo $SIZE | tr x ' ') "$2" "$work/bl-$3/f_####" >"$log" 2>&1 || true
    tail -n 1 "$work/bl-$3.time" >"$work/bl-$3.rss" 2>/dev/null || true
}
# the median of the frame times Blender logs (" Time: 00:02.14 (Saving: ...)", render and
# PNG file), frame 1 left out: it compiles EEVEE's shaders, which a sequence pays once.
# (Timing N and 2N frames and taking the difference gave negative figures on the busy
# machine: the shader compilation's time varies by more than N frames take.)
blender_frame_seconds() {
    awk '/^ Time: / { n = split($2, p, ":"); s = 0; for (i = 1; i <= n; i++) s = s * 60 + p[i]
            if (++f > 1) print s }' "$1" | sort -g |
        awk '{ v[n++] = $1 } END { if (n) printf "%.3f", (n % 2) ? v[int(n / 2)] : (v[n / 2 - 1] + v[n / 2]) / 2 }'
}
blender_usable() {
    if ! have blender || ! have xvfb-run || [ ! -x /usr/bin/time ]; then
        echo "$1: skipped, blender, xvfb-run or /usr/bin/time is missing (apt-get install blender xvfb time)"
        return 1
    fi
}
# (i): Blender's seconds per frame (median of frames 2 to N of bl_anim.py's orbit) /
# emerald's (the -v loop time of an --orbit of M frames, over M); $1 model, $2 name,
# $3 N, $4 M, $5 target, $6 what
per_frame() {
    blender_usable "$2 (i) per frame vs Blender EEVEE" || return 0
    blender_run "$1" "$3" "$2-$3"
    blender=$(blender_frame_seconds "$work/bl-$2-$3.log")
    if [ -z "$blender" ] || ! grep -q '^PEERS setup_s' "$work/bl-$2-$3.log"; then
        # the Python exception's last line, e.g. "No module named 'numpy'" where Debian's
        # blender came without python3-numpy
        why=$(grep -E '^[A-Za-z.]*(Error|Exception): ' "$work/bl-$2-$3.log" | tail -n 1)
        echo "$2 (i) per frame vs Blender EEVEE: skipped, Blender did not render: ${why:-$(tail -n 1 "$work/bl-$2-$3.log")}"
        return 0
    fi
    loop=$("$EMERALD" render "$1" -v -s $SIZE --orbit "$4" -o "$work/i-$2/f_###.png" 2>&1 |
        sed -n "s/^emerald: $4 frames in \([0-9.]*\) s.*/\1/p")
    emerald=$(awk -v a="$loop" -v n="$4" 'BEGIN { printf "%.3f", a / n }')
    i=$(ratio "$blender" "$emerald")
    echo "$2 (i) per frame Blender EEVEE / emerald ($6): $i ($blender s / $emerald s; Blender's median of frames 2-$3, emerald's loop of $4 frames; $(verdict_at_least "$i" "$5") >= $5)"
}

# (j): peak memory of emerald on a Sponza turntable and Blender's on its own, the same
# work; bench/sponza.txt (Sponza and 12 Lanterns) for reference
peak_memory() {
    mkdir -p "$work/j"
    run_peak "$work/j.rss" "$EMERALD" render "$SPONZA" -q -s $SIZE --orbit 5 -o "$work/j/f_#.png"
    run_peak "$work/j2.rss" "$EMERALD" render bench/sponza.txt -q -s $SIZE -f 0-4 -o "$work/j/s_#.png"
    kb=$(cat "$work/j.rss")
    mb=$(megabytes "$kb")
    scene_mb=$(megabytes "$(cat "$work/j2.rss")")
    peer="Blender not measured (blender, xvfb-run or /usr/bin/time missing)"
    if blender_usable "Blender's peak memory" >/dev/null; then
        blender_run "$SPONZA" 4 sponza-4
        if [ -s "$work/bl-sponza-4.rss" ]; then
            peer="Blender EEVEE, Sponza turntable of 4 frames at $SIZE: $(megabytes "$(cat "$work/bl-sponza-4.rss")") MB"
        fi
    fi
    echo "sponza (j) peak memory, Sponza turntable 5 frames at $SIZE with PNG files: $mb MB ($kb kB; $(verdict "$mb" 450) <= 450); $peer; bench/sponza.txt 5 frames: $scene_mb MB (reference)"
}

{
    describe_machine
    echo "lines: ${BENCH_ONLY:-a b c d e f g h i j}"
    echo
    have_models=yes
    [ -d ../shared/models ] || have_models=
    for name in demo spider sponza; do
        case $name in
        demo) scene=scenes/demo.txt target=14 ;;
        spider) scene=bench/spider.txt target= ;;
        sponza) scene=bench/sponza.txt target=10 ;;
        esac
        if [ "$name" != demo ] && [ -z "$have_models" ]; then
            echo "$name: skipped, ../shared/models is absent"
            continue
        fi
        if want a; then line_a "$scene" "$name" "$target"; fi
        # Sponza's frames are slow: (b) and (d) stay on the demo and the spider
        [ "$name" = sponza ] && continue
        if want b; then line_b "$scene" "$name"; fi
        if want d; then line_d "$scene" "$name"; fi
    done
    if want c; then
        "$EMERALD" sweep bench/lights.txt -s $SIZE -f 0-2 --repeat 2 --light-cutoff 0.004 \
            --set lights=1,1024 --csv "$work/lights.csv" -q
        c=$(ratio "$(sweep_median "$work/lights.csv" 1024)" "$(sweep_median "$work/lights.csv" 1)")
        echo "lights (c) 1024 lights / 1 light:       $c ($(verdict "$c" 3) <= 3)"
    fi
    if want e; then ao_lines; fi
    if want f; then png_filters; fi
    if want g; then lighting_ratios; fi
    if [ -n "$have_models" ]; then
        if want h; then one_image; fi
        if want i; then
            per_frame "$PEER_MODEL" lantern 6 24 15 "model orbit"
            per_frame "$SPONZA" sponza 4 24 12 "Sponza turntable"
        fi
        if want j; then peak_memory; fi
    elif want h || want i || want j; then
        echo "(h), (i), (j): skipped, ../shared/models is absent"
    fi
    for name in demo spider sponza; do
        if [ -s "$work/$name-floor.csv" ]; then
            echo
            echo "per-pass medians (ms) of $name, render-only:"
            cat "$work/$name-floor.csv"
        fi
    done
    if [ -s "$work/lights.csv" ]; then
        echo "lights sweep:"
        cat "$work/lights.csv"
    fi
} | tee "$result"
echo "kept in $result"
