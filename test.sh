#!/usr/bin/env bash
# The tests: build, then run every test (CPU, headless GL, window smoke test); non-zero on any failure.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")" && pwd)"
source "$ROOT/scripts/bootstrap.sh"
ctest --test-dir "$BUILD" --output-on-failure -j "$(nproc)" "$@"
