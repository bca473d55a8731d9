#!/usr/bin/env bash
# Builds the readers' libFuzzer harnesses (clang, ASan+UBSan) into build-fuzz/ and runs each for
# SECONDS (default 60), one after another: fuzz/run.sh [SECONDS] [obj stl scene bpt image events].
# Seeds: tests/data and assets/ (by file extension), and any folders named in $ABINITIO_FUZZ_SEEDS
# (colon-separated, e.g. a bad-file corpus). Each reader's corpus grows in build-fuzz/corpus/NAME
# between runs; a crashing input is left in build-fuzz/crashes/ and the script exits non-zero.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
BUILD="${ABINITIO_FUZZ_BUILD_DIR:-$ROOT/build-fuzz}"
source "$ROOT/scripts/ccache.sh"
use_ccache "$ROOT"
EACH="${1:-60}"
shift || true
NAMES=("$@")
((${#NAMES[@]})) || NAMES=(obj stl scene bpt image events)

command -v clang++ >/dev/null || { echo "fuzz/run.sh: needs clang++ (apt install clang)" >&2; exit 1; }
cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DABINITIO_FUZZ=ON -DABINITIO_TESTS=OFF -DABINITIO_BENCH=OFF "${launcher[@]}" >/dev/null
cmake --build "$BUILD" --target fuzzers >&2

# The file name patterns that seed each reader.
declare -A PATTERNS=([obj]="*.obj" [stl]="*.stl" [scene]="*.scene" [bpt]="*.bpt"
                     [image]="*.png *.jpg *.jpeg *.bmp *.tga" [events]="*.events")
IFS=: read -r -a extra <<<"${ABINITIO_FUZZ_SEEDS:-}"
mkdir -p "$BUILD/crashes"
failed=()
for name in "${NAMES[@]}"; do
  [[ -n "${PATTERNS[$name]:-}" ]] || { echo "fuzz/run.sh: no harness named $name" >&2; exit 2; }
  seeds="$BUILD/seeds/$name" corpus="$BUILD/corpus/$name"
  rm -rf "$seeds" && mkdir -p "$seeds" "$corpus"
  for pattern in ${PATTERNS[$name]}; do
    find "$ROOT/tests/data" "$ROOT/assets" "${extra[@]}" -type f -name "$pattern" -size -1000k \
      -exec cp -t "$seeds" --backup=numbered {} + 2>/dev/null || true
  done
  log="$BUILD/fuzz_$name.log"
  echo "fuzz/run.sh: $name for $EACH s ($(ls "$seeds" | wc -l) seeds), log in $log" >&2
  # -timeout: an input taking 10 s is a hang; -rss_limit_mb: a reader's memory must stay bounded
  if "$BUILD/fuzz/fuzz_$name" "$corpus" "$seeds" -max_total_time="$EACH" -max_len=65536 -timeout=10 \
       -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$BUILD/crashes/$name-" >"$log" 2>&1; then
    echo "fuzz/run.sh: $name clean: $(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$') runs" >&2
  else
    echo "fuzz/run.sh: $name FOUND A CRASH (input in $BUILD/crashes/, see $log):" >&2
    grep -m3 -E "ERROR|runtime error|abinitio fuzz" "$log" >&2 || tail -5 "$log" >&2
    failed+=("$name")
  fi
done
((${#failed[@]} == 0)) || { echo "fuzz/run.sh: crashes in: ${failed[*]}" >&2; exit 1; }
