#!/usr/bin/env bash
# Installs the Debian packages abinitio needs (only those missing, saying which), then configures
# and builds into build/ (incrementally on later runs). Sourced by run.sh and test.sh.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/scripts/install-missing.sh"
BUILD="${ABINITIO_BUILD_DIR:-$ROOT/build}"

PACKAGES=(
  cmake ninja-build g++ pkg-config             # toolchain
  libglfw3-dev libepoxy-dev libegl-dev libgl-dev # window, GL loader, EGL
  libegl-mesa0 libgl1-mesa-dri                  # Mesa's software OpenGL for headless rendering
  libfreetype-dev libstb-dev                    # text, images
  libjpeg-dev libpng-dev                        # JPEG and PNG reading, hardened for hostile files
  libgtest-dev libbenchmark-dev libglm-dev      # tests, benchmarks, the math oracle
  libtinyobjloader-dev                          # OBJ reader benchmark peer and test oracle
  xvfb libx11-dev                               # the window tests (they read the windows' pixels)
)

install_missing "${PACKAGES[@]}"

source "$ROOT/scripts/ccache.sh"
use_ccache "$ROOT"
if [ ! -f "$BUILD/CMakeCache.txt" ]; then
  cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "${launcher[@]}" >&2
fi
cmake --build "$BUILD" -j "$(nproc)" >&2
