#!/bin/sh
# Installs the Debian packages emerald needs to build, render and test, when they are
# missing. Run as root (or through sudo); does nothing when everything is present.
#   --fuzz      also what `make fuzz` needs: clang and its libFuzzer/sanitizer runtime
#               (nothing else in the build or in `make check` uses clang)
#   --valgrind  also valgrind, for `make valgrind`
set -eu

FUZZ_PACKAGES="clang libclang-rt-14-dev"
VALGRIND_PACKAGES="valgrind"
EXTRA_PACKAGES=""
for arg in "$@"; do
    case "$arg" in
        --fuzz) EXTRA_PACKAGES="$EXTRA_PACKAGES $FUZZ_PACKAGES" ;;
        --valgrind) EXTRA_PACKAGES="$EXTRA_PACKAGES $VALGRIND_PACKAGES" ;;
        *) echo "usage: install-deps.sh [--fuzz] [--valgrind]" >&2; exit 2 ;;
    esac
done

PACKAGES="build-essential pkg-config perl libegl-dev libegl-mesa0 libgl1-mesa-dri \
libepoxy-dev libassimp-dev libcglm-dev libpng-dev libstb-dev libopenexr-dev openexr \
libmurmurhash-dev \
parallel bsdutils"

missing=""
for p in $PACKAGES $EXTRA_PACKAGES; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
        missing="$missing $p"
    fi
done
[ -z "$missing" ] && exit 0

if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null 2>&1; then
        SUDO=sudo
    else
        echo "install-deps: missing packages:$missing; run this script as root" >&2
        exit 1
    fi
else
    SUDO=""
fi
echo "install-deps: installing$missing" >&2
$SUDO apt-get update -qq
# shellcheck disable=SC2086
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends $missing >/dev/null
