#!/usr/bin/env bash
# A clean stop on SIGTERM, SIGINT and SIGHUP in the middle of a render with --timings and
# --trace: the frame in flight is finished, every written frame has its timing row and
# its trace events, the trace is valid JSON, no temporary file is left, and the exit
# status is 128 + the signal's number. A signal ignored at start (nohup) stays ignored.
source "$(dirname "$0")/tap.sh"

DEMO="$REPO_ROOT/scenes/demo.txt"
FRAMES=0-499 # far more than are rendered before the signal

# count_files FOLDER: how many frame files it holds
count_files() {
    ls "$1" 2>/dev/null | grep -c '\.png$'
}

# wait_for_frames FOLDER N: until N frames are written (at most 60 s)
wait_for_frames() {
    local polls=0
    while [ "$(count_files "$1")" -lt "$2" ] && [ $polls -lt 600 ]; do
        sleep 0.1
        polls=$((polls + 1))
    done
}

# trace_events FILE: the number of the frames' trace events (not the start-up stages'),
# or "invalid" when FILE is not JSON
trace_events() {
    perl -MJSON::PP -e 'local $/; my $j = eval { decode_json(<STDIN>) };
        print $j ? scalar grep({ $_->{cat} ne "startup" } @{$j->{traceEvents}}) : "invalid"' \
        <"$1" 2>/dev/null
}

for signal in TERM INT HUP; do
    number=$(kill -l "$signal")
    out="$tmp/$signal"
    # a background job of a script ignores SIGINT unless told otherwise
    env --default-signal=INT,TERM,HUP "$EMERALD" render "$DEMO" -q -s 160x90 -f $FRAMES \
        --timings "$out/t.csv" --trace "$out/t.json" -o "$out/frames/f_###.png" \
        </dev/null 2>"$tmp/$signal.err" &
    pid=$!
    wait_for_frames "$out/frames" 3
    kill -s "$signal" "$pid"
    wait "$pid"
    status=$?
    is "$status" "$((128 + number))" "SIG$signal: exit status 128 + $number"
    frames=$(count_files "$out/frames")
    rows=$(($(wc -l <"$out/t.csv" 2>/dev/null || echo 1) - 1))
    ok $([ "$frames" -ge 3 ] && [ "$frames" -lt 500 ] && echo 0 || echo 1) \
        "SIG$signal: the render stopped early ($frames frames written)"
    is "$rows" "$frames" "SIG$signal: one timing row for every written frame"
    is "$(trace_events "$out/t.json")" "$((frames * 9))" \
        "SIG$signal: the trace is valid JSON with 9 events for every written frame"
    is "$(find "$out" -name '*.tmp*' | wc -l | tr -d ' ')" "0" "SIG$signal: no temporary file is left"
    like "$tmp/$signal.err" "^emerald: SIG$signal: stopped after $frames frames" "SIG$signal: the message says so"
done

# nohup: SIGHUP ignored at the start stays ignored and the render runs to its end
out="$tmp/nohup"
(
    trap '' HUP
    exec "$EMERALD" render "$DEMO" -q -s 64x36 -f 0-399 -o "$out/f_###.png" </dev/null 2>/dev/null
) &
pid=$!
wait_for_frames "$out" 1
kill -s HUP "$pid" 2>/dev/null
ok $? "SIGHUP sent while the nohup render runs"
wait "$pid"
is "$?" "0" "SIGHUP ignored at the start (nohup): the render goes on (exit 0)"
is "$(count_files "$out")" "400" "SIGHUP ignored at the start: all 400 frames are written"

done_testing
