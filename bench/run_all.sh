#!/usr/bin/env bash
# run_all.sh: every issue-#8 benchmark in one go, for the README's "Benchmarks" table: the mesh readers
# beside fast_obj, rapidobj, tinyobjloader and malloc+fread (fresh processes, alternating), `abinitio
# view` beside f3d, and text beside the book's way. Builds what it needs, writes the mesh files once into
# BUILD_DIR/bench_meshes, and prints the load average before and after (the ratios mean most on a quiet
# machine). N=1 took 3.3 minutes on the loaded 2-core machine; N=5 about four times that.
# usage: bench/run_all.sh [N=5] [BUILD_DIR=build]
set -euo pipefail
runs=${1:-5}
build=${2:-build}
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
start=$(date +%s)
echo "== $(date -u '+%F %H:%M UTC'); $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
echo "== load average: $(cut -d' ' -f1-3 /proc/loadavg)"
cmake --build "$build" --target bench_cpu bench_gl abinitio gen_view_meshes >/dev/null
python3 bench/make_meshes.py "$build/bench_meshes"
echo "== mesh readers (bench/compare_mesh_readers.py --rounds $runs)"
python3 bench/compare_mesh_readers.py --bench "$build/bench/bench_cpu" --rounds "$runs"
echo "== the OBJ grid's numbers alone on 1 and 2 threads (what a chunked parse could gain; 3 runs)"
for _ in 1 2 3; do
    "$build/bench/bench_cpu" --benchmark_filter=BM_ObjGridNumbers 2>/dev/null |
        sed -E 's/\x1b\[[0-9;]*m//g; s/ +/ /g' | grep -aE '^BM_'
done
echo "== view beside f3d (bench/compare_f3d.sh $runs)"
bench/compare_f3d.sh "$runs" "$build"
echo "== text beside the book's way (bench_gl TextFrame; ours_x = the book's time / ours, median of pairs)"
"$build/bench/bench_gl" --benchmark_filter=TextFrame 2>/dev/null | sed -E 's/\x1b\[[0-9;]*m//g; s/ +/ /g' |
    grep -E '^TextFrame'
echo "== load average: $(cut -d' ' -f1-3 /proc/loadavg); took $(($(date +%s) - start)) s"
