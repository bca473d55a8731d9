#!/usr/bin/env bash
# The main job: build, then open the demo window — or, with no display, render the gallery.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")" && pwd)"
source "$ROOT/scripts/bootstrap.sh"
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  exec "$BUILD/abinitio" run "$@"
fi
echo "abinitio: no display; rendering the gallery headless" >&2
"$BUILD/abinitio" gallery --out "$BUILD/gallery" "$@"
