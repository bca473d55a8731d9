#!/usr/bin/env bash
# Compiles every target once more with clang and -Werror, in a build folder of its own (build-clang/,
# or $ABINITIO_CLANG_BUILD_DIR), through ccache when it is installed: code that gcc accepts but clang
# warns about fails here. Nothing is run; ./test.sh runs the tests on the gcc build.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
source "$ROOT/scripts/install-missing.sh"
install_missing clang
# ccache keys on paths relative to the checkout, so a fresh clone (as CI makes) reuses the objects.
source "$ROOT/scripts/ccache.sh"
use_ccache "$ROOT"
BUILD="${ABINITIO_CLANG_BUILD_DIR:-$ROOT/build-clang}"

if [ ! -f "$BUILD/CMakeCache.txt" ]; then
  # Build type None: no optimisation or debug information, since only the warnings matter here.
  cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_CXX_FLAGS=-Werror "${launcher[@]}" >&2
fi
cmake --build "$BUILD" -j "$(nproc)"
