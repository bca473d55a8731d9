#!/usr/bin/env bash
# The sanitizer build CI runs after ./test.sh: ASan+UBSan (any UBSan finding fails) in its own build
# folder (build-sanitize/, ccache when installed), then
#   - every CPU test, with LeakSanitizer on;
#   - a headless GL subset (GL_SUBSET below: the tool's command lines and bad inputs, textures and
#     meshes read from files, the mesh-scene files, event delivery, the GL wrappers), leaks off,
#     since Mesa's and EGL's own allocations outlive the tests. The other GL tests (each demo's pixel
#     probes and goldens) exercise shaders more than this code's memory handling, and take most of
#     the normal run's ~10 minutes; run them too with ABINITIO_SANITIZE_ALL_GL=1;
#   - when clang++ is installed, each reader's fuzzer for 30 s (fuzz/run.sh; ABINITIO_FUZZ_SECONDS).
# Usage: scripts/sanitize.sh [cpu] [gl] [fuzz] — the parts to run, all when none is named (compiler
# from $CXX, else g++). Non-zero on any finding or failure.
set -euo pipefail
PARTS=" ${*:-cpu gl fuzz} "
for part in $PARTS; do
  [[ "$part" == cpu || "$part" == gl || "$part" == fuzz ]] || { echo "sanitize.sh: no part named $part (cpu, gl, fuzz)" >&2; exit 2; }
done
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
BUILD="${ABINITIO_SANITIZE_BUILD_DIR:-$ROOT/build-sanitize}"
source "$ROOT/scripts/ccache.sh"
use_ccache "$ROOT"
GL_SUBSET='^gl\.(Tool|TextureTest|MeshTest|EventDelivery|GLXtras|GLObjects|ShaderErrors|ShaderFile|Registry|Runner)\.'
GL_SUBSET+='|^gl\.Probe\.(ThreeMeshesInThreeColoursSideBySide|DraggingAMeshMovesOnlyThatMesh|PickingUsesTheTrianglesNotABoundingShape|DeleteRemovesThePickedMeshOnly|OpenAddsAMeshAndTCyclesTheTexture|SaveThenLoadRestoresThePicture|BadScenesAreReportedByFileAndLineAndChangeNothing|AFailedSaveSaysSoAndKeepsTheOldFile)$|mesh_scene'  # the mesh-scene demo's probes: scene files
FLAGS="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"

cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="${CXX:-g++}" \
  -DCMAKE_CXX_FLAGS="$FLAGS" -DCMAKE_EXE_LINKER_FLAGS="$FLAGS" -DABINITIO_BENCH=OFF "${launcher[@]}" >/dev/null
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# the CPU tests first (a small build), so a finding there is reported before the long GL build
if [[ "$PARTS" == *" cpu "* ]]; then
  cmake --build "$BUILD" -j "$(nproc)" --target cpu_tests >&2
  echo "sanitize.sh: CPU tests (ASan, UBSan, LeakSanitizer)" >&2
  ASAN_OPTIONS="detect_leaks=1:abort_on_error=1" ctest --test-dir "$BUILD" -L cpu -j "$(nproc)" --output-on-failure
fi
if [[ "$PARTS" == *" gl "* ]]; then
  cmake --build "$BUILD" -j "$(nproc)" --target gl_tests abinitio >&2
  if [[ "${ABINITIO_SANITIZE_ALL_GL:-0}" == 1 ]]; then
    echo "sanitize.sh: all GL tests (ASan, UBSan)" >&2
    ASAN_OPTIONS="detect_leaks=0" ctest --test-dir "$BUILD" -L gl -j "$(nproc)" --output-on-failure
  else
    echo "sanitize.sh: GL subset (ASan, UBSan): $GL_SUBSET" >&2
    ASAN_OPTIONS="detect_leaks=0" ctest --test-dir "$BUILD" -L gl -R "$GL_SUBSET" -j "$(nproc)" --output-on-failure
  fi
fi
if [[ "$PARTS" == *" fuzz "* ]]; then
  if command -v clang++ >/dev/null; then
    echo "sanitize.sh: fuzzers, ${ABINITIO_FUZZ_SECONDS:-30} s each" >&2
    "$ROOT/fuzz/run.sh" "${ABINITIO_FUZZ_SECONDS:-30}"
  else
    echo "sanitize.sh: no clang++, so no fuzzing (apt install clang)" >&2
  fi
fi
echo "sanitize.sh: clean ($PARTS)" >&2
