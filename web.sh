#!/usr/bin/env bash
# Builds the browser site (issue 12) into build-web/site: FreeType from Debian's own source package
# and the demos with Debian's emscripten (WebGL2), one page per demo, and an index of the gallery's
# pictures (rendered by the desktop tool, built into build/ when missing). Then prints how to serve it.
#   ./web.sh            (WEB_BUILD=dir to build elsewhere; DESKTOP_BUILD=dir for the desktop tool)
set -euo pipefail
ROOT="$(cd "$(dirname "$0")" && pwd)"
OUT="${WEB_BUILD:-$ROOT/build-web}"
DESKTOP="${DESKTOP_BUILD:-$ROOT/build}"
export NODE_PATH="${NODE_PATH:-/usr/share/nodejs}"
unset EM_CACHE  # Debian's emscripten cache is prebuilt and frozen: never point it elsewhere
for tool in emcc emcmake python3; do
  command -v "$tool" >/dev/null || { echo "web.sh: $tool is missing (apt install emscripten python3)" >&2; exit 1; }
done
mkdir -p "$OUT"
JOBS="${JOBS:-2}"

# --- FreeType 2 from Debian's source package (the emscripten port would download it) ---
FT="$OUT/freetype"
if [ ! -f "$FT/lib/libfreetype.a" ]; then
  T="$OUT/freetype-src"
  mkdir -p "$T/lists/partial" "$T/cache/archives/partial"
  if ! ls "$T"/freetype_*.orig.tar.xz >/dev/null 2>&1; then
    # apt's own lists and cache in $T, so the system's lists stay as they are
    echo 'deb-src [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] http://deb.debian.org/debian bookworm main' >"$T/src.list"
    O=(-o "Dir::Etc::SourceList=$T/src.list" -o Dir::Etc::SourceParts=/dev/null -o "Dir::State::Lists=$T/lists"
       -o "Dir::Cache=$T/cache")
    apt-get "${O[@]}" update -qq
    (cd "$T" && apt-get "${O[@]}" source --download-only freetype >/dev/null)
  fi
  rm -rf "$T/src" && mkdir -p "$T/src"
  tar -xf "$(ls "$T"/freetype_*.orig.tar.xz | head -1)" -C "$T/src" --strip-components=1
  emcmake cmake -S "$T/src" -B "$T/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$FT" \
    -DFT_DISABLE_ZLIB=ON -DFT_DISABLE_BZIP2=ON -DFT_DISABLE_PNG=ON -DFT_DISABLE_HARFBUZZ=ON \
    -DFT_DISABLE_BROTLI=ON >"$T/configure.log"
  nice cmake --build "$T/build" -j"$JOBS" >"$T/build.log"
  cmake --install "$T/build" >/dev/null
fi

# --- the demos in one WebAssembly program ---
emcmake cmake -S "$ROOT/web" -B "$OUT/app" -G Ninja -DCMAKE_BUILD_TYPE=Release -DFREETYPE_PREFIX="$FT" >/dev/null
nice cmake --build "$OUT/app" -j"$JOBS"

# --- the gallery's pictures, from the desktop tool ---
if [ ! -x "$DESKTOP/abinitio" ]; then
  cmake -S "$ROOT" -B "$DESKTOP" -G Ninja >/dev/null
  nice cmake --build "$DESKTOP" --target abinitio -j"$JOBS"
fi
SITE="$OUT/site"
mkdir -p "$SITE"
if [ ! -f "$SITE/gallery/.done" ] || [ "$DESKTOP/abinitio" -nt "$SITE/gallery/.done" ]; then
  rm -rf "$SITE/gallery"
  "$DESKTOP/abinitio" gallery --out "$SITE/gallery" --size 160x160 >/dev/null 2>"$OUT/gallery.log" ||
    echo "web.sh: some gallery pictures failed (see $OUT/gallery.log)" >&2
  touch "$SITE/gallery/.done"
fi

# --- the pages ---
cp "$OUT/app/abinitio.js" "$OUT/app/abinitio.wasm" "$OUT/app/abinitio.data" "$SITE/"
# The program's own list of the demos and why some cannot run here, from node (in the build folder:
# the .data file is found relative to it; node 18+ would fetch() the .wasm, which emscripten 3.1.6
# does not expect there)
(cd "$OUT/app" && { node --no-experimental-fetch abinitio.js --list 2>/dev/null || node abinitio.js --list; }) \
  >"$OUT/demos.tsv"
cp "$OUT/demos.tsv" "$SITE/demos.tsv"  # the tests read it too
python3 "$ROOT/web/make_pages.py" "$OUT/demos.tsv" "$ROOT/web/demo.html" "$ROOT/web/unsupported.html" "$SITE"
echo "web.sh: the site is in $SITE; to look at it:"
echo "  python3 -m http.server -d $SITE --bind 127.0.0.1 8000    # then open http://127.0.0.1:8000/"
