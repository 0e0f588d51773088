# tap.sh: a small TAP producer for the CLI tests, sourced by tests/cli/*.t.
#
#   source "$(dirname "$0")/tap.sh"     # sets EMERALD, REPO_ROOT, tmp; cds into $tmp
#   cmd; ok $? "description"            # ok/not ok from an exit status
#   is_exit 2 "description" -- cmd ...  # runs cmd; stdout/stderr in $OUT/$ERR, status in $STATUS
#   like "$ERR" 'regex' "description"   # extended regex, grep -E, any line
#   unlike "$ERR" 'regex' "description"
#   is "$got" "$expected" "description"
#   skip "reason" [count]
#   done_testing                        # prints the plan 1..N; exit status 1 if any failed
#
# Environment: EMERALD is the binary under test (default ./emerald, relative to the folder
# prove runs in; made absolute here because the tests run in their own temporary folder).

TAP_COUNT=0
TAP_FAILED=0

: "${EMERALD:=./emerald}"
case "$EMERALD" in
    /*) ;;
    *) EMERALD="$PWD/$EMERALD" ;;
esac
if [ ! -x "$EMERALD" ]; then
    echo "Bail out! EMERALD=$EMERALD is not an executable file (build with make first)"
    exit 255
fi
export EMERALD

# The repository root, from this file's own place (tests/cli/tap.sh).
REPO_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
export REPO_ROOT

# Results must not depend on the caller's environment: automatic device choice, C messages.
unset EMERALD_GPU
export LC_ALL=C

tmp=$(mktemp -d "${TMPDIR:-/tmp}/emerald-cli.XXXXXX") || {
    echo "Bail out! mktemp -d failed"
    exit 255
}
# Read-only folders made by a test must not stop the clean-up.
trap 'chmod -R u+w "$tmp" 2>/dev/null; rm -rf "$tmp"' EXIT
OUT="$tmp/.stdout"
ERR="$tmp/.stderr"
STATUS=
cd "$tmp" || exit 255

diag() {
    local line
    for line in "$@"; do
        printf '%s\n' "$line" | sed 's/^/# /'
    done
}

# ok STATUS DESCRIPTION: passes when STATUS is 0.
ok() {
    local status=$1
    shift
    TAP_COUNT=$((TAP_COUNT + 1))
    if [ "$status" -eq 0 ] 2>/dev/null; then
        echo "ok $TAP_COUNT - $*"
        return 0
    fi
    echo "not ok $TAP_COUNT - $*"
    TAP_FAILED=$((TAP_FAILED + 1))
    return 1
}

# is GOT EXPECTED DESCRIPTION
is() {
    local got=$1 expected=$2
    shift 2
    [ "$got" = "$expected" ]
    ok $? "$*" || diag "got:      '$got'" "expected: '$expected'"
}

# is_exit EXPECTED DESCRIPTION -- COMMAND...: runs COMMAND with stdin from /dev/null,
# stdout into $OUT and stderr into $ERR; passes when its exit status is EXPECTED.
# A status of 128 or more (killed by a signal: a crash) never passes.
is_exit() {
    local expected=$1 description=$2
    shift 2
    [ "$1" = "--" ] && shift
    "$@" </dev/null >"$OUT" 2>"$ERR"
    STATUS=$?
    [ "$STATUS" -eq "$expected" ] && [ "$STATUS" -lt 128 ]
    if ! ok $? "$description (exit $expected)"; then
        diag "command: $*" "exit status: $STATUS (expected $expected)"
        [ "$STATUS" -ge 128 ] && diag "killed by signal $((STATUS - 128)): a crash"
        diag "stderr:" "$(head -n 8 "$ERR")"
    fi
}

# like FILE REGEX DESCRIPTION: passes when a line of FILE matches the extended REGEX.
like() {
    local file=$1 regex=$2
    shift 2
    grep -E -q -e "$regex" "$file" 2>/dev/null
    ok $? "$*" || diag "no line matches: $regex" "in $(basename "$file"):" "$(head -n 8 "$file" 2>/dev/null)"
}

# unlike FILE REGEX DESCRIPTION: passes when no line of FILE matches.
unlike() {
    local file=$1 regex=$2
    shift 2
    ! grep -E -q -e "$regex" "$file" 2>/dev/null
    ok $? "$*" || diag "a line matches: $regex" "$(grep -E -e "$regex" "$file" | head -n 4)"
}

# empty FILE DESCRIPTION: passes when FILE exists and is empty.
empty() {
    local file=$1
    shift
    [ -f "$file" ] && [ ! -s "$file" ]
    ok $? "$*" || diag "not empty:" "$(head -n 8 "$file" 2>/dev/null)"
}

# skip REASON [COUNT]
skip() {
    local reason=$1 count=${2:-1} i
    for ((i = 0; i < count; i++)); do
        TAP_COUNT=$((TAP_COUNT + 1))
        echo "ok $TAP_COUNT # skip $reason"
    done
}

done_testing() {
    echo "1..$TAP_COUNT"
    [ "$TAP_FAILED" -eq 0 ] || diag "$TAP_FAILED of $TAP_COUNT tests failed"
    [ "$TAP_FAILED" -eq 0 ]
    exit $?
}

# ------------------------------------------------------------------ fixtures

# png_size FILE: prints WIDTHxHEIGHT from the IHDR chunk, or nothing when FILE does not
# start with the PNG signature and an IHDR chunk.
png_size() {
    local bytes
    bytes=$(od -A n -t u1 -N 24 "$1" 2>/dev/null | tr -s ' \n' ' ')
    set -- $bytes
    [ $# -eq 24 ] || return 1
    # signature 137 P N G \r \n 26 \n, then length 13 and "IHDR"
    [ "$1 $2 $3 $4 $5 $6 $7 $8" = "137 80 78 71 13 10 26 10" ] || return 1
    [ "${13} ${14} ${15} ${16}" = "73 72 68 82" ] || return 1
    shift 16
    echo "$(( ($1 << 24) | ($2 << 16) | ($3 << 8) | $4 ))x$(( ($5 << 24) | ($6 << 16) | ($7 << 8) | $8 ))"
}

# is_png FILE WxH DESCRIPTION: FILE is a PNG of that size (checked with file(1) too when
# it is installed).
is_png() {
    local file=$1 size=$2 got
    shift 2
    got=$(png_size "$file")
    if [ "$got" = "$size" ] && command -v file >/dev/null 2>&1; then
        file -b "$file" | grep -q "^PNG image data, ${size%x*} x ${size#*x}, 8-bit/color RGB" || got="file(1): $(file -b "$file")"
    fi
    is "$got" "$size" "$*"
}

# write_quad_scene DIR: a 2x2 quad facing +Z (quad.obj + quad.mtl, diffuse colour only)
# and DIR/scene.txt with one light in front of it and a fixed camera.
write_quad_scene() {
    local dir=$1
    mkdir -p "$dir"
    cat >"$dir/quad.obj" <<'EOF'
mtllib quad.mtl
v -1 -1 0
v 1 -1 0
v 1 1 0
v -1 1 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vn 0 0 1
usemtl grey
f 1/1/1 2/2/1 3/3/1 4/4/1
EOF
    printf 'newmtl grey\nKd 0.7 0.6 0.5\nNs 30\n' >"$dir/quad.mtl"
    cat >"$dir/scene.txt" <<'EOF'
# a quad lit from the front
[lights]
0 0 3 | 1 1 1
[models]
quad.obj 0 0 0 | 0 0 0 | 1 | -1 0 | 0
[camera]
position 0 0 4
look_at 0 0 0
EOF
}
