#!/usr/bin/env bash
# use_ccache ROOT: when ccache is installed, keys it on paths relative to ROOT (unless the caller has
# set CCACHE_BASEDIR) so that a clone in another folder reuses the objects, and sets the array
# `launcher` to the CMake option that compiles through it; `launcher` is empty without ccache.
# Sourced by bootstrap.sh, clang-build.sh, sanitize.sh and fuzz/run.sh.
use_ccache() {
  launcher=()
  command -v ccache >/dev/null || return 0
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$1}" CCACHE_NOHASHDIR=1
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
}
