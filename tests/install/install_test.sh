#!/usr/bin/env bash
# The install test (ctest label `install`): installs this build into a temporary prefix, then — with
# the source and build trees hidden where the machine allows (root: a private mount namespace) —
# checks that the installed tool finds its assets in the prefix, scaffolds projects with
# `abinitio new` (--book, --from a demo that needs a helper header and a texture, and the default),
# builds them against the install only and runs their tests, which render or screenshot them and
# probe pixels; also compiles the book program through pkg-config. Exit 77: skipped, with the reason.
# usage: install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
BUILD="$(cd "$1" && pwd)" SRC="$(cd "$2" && pwd)"
skip() { echo "SKIP: $*"; exit 77; }
for tool in cmake ctest pkg-config g++; do command -v "$tool" > /dev/null || skip "$tool is not installed"; done

TMP="$(mktemp -d /tmp/abinitio-install-test.XXXXXX)"
trap 'rm -rf "$TMP"' EXIT
cd "$TMP"
cmake --install "$BUILD" --prefix "$TMP/prefix" > install.log
"$TMP/prefix/bin/abinitio" info > info.txt 2>&1 || skip "no OpenGL here: $(tail -1 info.txt)"

# The steps below run where the repository cannot be seen, so nothing can come from it by accident.
cat > steps.sh <<'STEPS'
set -euo pipefail
P="$TMP/prefix"
export CCACHE_BASEDIR="$TMP" CCACHE_NOHASHDIR=1
LAUNCHER=""; command -v ccache > /dev/null && LAUNCHER="-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"
GENERATOR=""; command -v ninja > /dev/null && GENERATOR="-G Ninja"
echo "== the installed tool's assets"
"$P/bin/abinitio" info | grep -x "assets: $P/share/abinitio"
"$P/bin/abinitio" render textured-cube --size 64x64 --out "$TMP/installed.png"
echo "== abinitio new"
"$P/bin/abinitio" new "$TMP/book" --book
"$P/bin/abinitio" new "$TMP/cube" --from textured-cube
"$P/bin/abinitio" new "$TMP/mine"
test -f "$TMP/cube/demos/kit/Cube.h"
echo "keep me" > "$TMP/mine/notes.txt"
if "$P/bin/abinitio" new "$TMP/mine" 2> refused.txt; then echo "FAIL: a non-empty folder was written to"; exit 1; fi
grep -q "not empty" refused.txt && test "$(cat "$TMP/mine/notes.txt")" = "keep me"
for project in book cube mine; do
  echo "== $project: configure against $P only, build, test"
  cmake -S "$TMP/$project" -B "$TMP/$project/build" $GENERATOR $LAUNCHER -DCMAKE_PREFIX_PATH="$P" \
        -DCMAKE_BUILD_TYPE=Release > "$TMP/$project.log" || { cat "$TMP/$project.log"; exit 1; }
  grep -q "abinitio_DIR:PATH=$P/" "$TMP/$project/build/CMakeCache.txt"
  cmake --build "$TMP/$project/build" -j 2 >> "$TMP/$project.log" || { cat "$TMP/$project.log"; exit 1; }
  ctest --test-dir "$TMP/$project/build" --output-on-failure
done
echo "== the student's program has the tool's commands on its own demos only"
test "$("$TMP/cube/build/cube" list --ids | head -1)" = textured-cube
test "$("$TMP/mine/build/mine" list --ids)" = mine
"$TMP/cube/build/cube" render textured-cube --size 64x64 --events '0.2 key Tab' --out "$TMP/cube.png"
echo "== pkg-config"
export PKG_CONFIG_PATH="$P/lib/pkgconfig"
g++ -o "$TMP/book-pc" "$TMP/book/main.cpp" $(pkg-config --cflags --libs abinitio)
echo "install test: all passed"
STEPS
export TMP
if [ "$(id -u)" -eq 0 ] && unshare -m true 2> /dev/null; then
  echo "(hiding $SRC and $BUILD)"
  HIDE="mount -t tmpfs none '$SRC'"
  case "$BUILD/" in "$SRC"/*) ;; *) HIDE="$HIDE && mount -t tmpfs none '$BUILD'" ;; esac
  unshare -m bash -c "$HIDE && bash '$TMP/steps.sh'"
else
  echo "(cannot hide the source tree here; it stays visible)"
  bash "$TMP/steps.sh"
fi
