#!/usr/bin/env python3
"""Times the mesh readers as issue #8 measures them: each reader alone in a fresh process (so its first
touches of memory and its peak memory are its own), the readers alternating, the files warm in the
page cache; prints medians and the ratios to the peers beside the goals.

usage: bench/compare_mesh_readers.py [--bench build/bench/bench_cpu] [--rounds 5]
(run bench/make_meshes.py build/bench_meshes first)
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

# (label, benchmark, extra environment): fast_obj once more with glibc's huge pages for its arrays,
# and ours once more with transparent huge pages off, to show what the readers' huge-page hint is worth
RUNS = [
    ("abinitio", "BM_ObjGrid_abinitio", {}),
    ("abinitio, no THP", "BM_ObjGrid_abinitio", {"ABINITIO_BENCH_NO_THP": "1"}),
    ("fast_obj", "BM_ObjGrid_fast_obj", {}),
    ("fast_obj, glibc THP", "BM_ObjGrid_fast_obj", {"GLIBC_TUNABLES": "glibc.malloc.hugetlb=1"}),
    ("rapidobj", "BM_ObjGrid_rapidobj", {}),
    ("tinyobjloader", "BM_ObjGrid_tinyobjloader", {}),
    ("STL abinitio", "BM_StlGrid_abinitio", {}),
    ("STL abinitio, no THP", "BM_StlGrid_abinitio", {"ABINITIO_BENCH_NO_THP": "1"}),
    ("STL welded", "BM_StlGridWelded_abinitio", {}),
    ("STL malloc+fread", "BM_StlGrid_malloc_fread", {}),
    ("STL malloc+fread, THP", "BM_StlGrid_malloc_fread_hugepages", {}),
]

# (ours, peer, value, goal): the ratio ours / peer is to be at most goal (None: shown for reference; the
# issue's STL goals are against the plain malloc+fread, and the huge-page floor skips the page faults
# that any reader writing 4 KB pages pays)
GOALS = [
    ("abinitio", "fast_obj", "real_time", 1.0),
    ("abinitio", "fast_obj", "peak_rss_MB", 1.5),
    ("abinitio", "fast_obj, glibc THP", "real_time", 1.0),
    ("abinitio", "tinyobjloader", "real_time", 0.25),
    ("abinitio", "rapidobj", "real_time", 1.0),
    ("STL abinitio", "STL malloc+fread", "real_time", 1.1),
    ("STL welded", "STL malloc+fread", "real_time", 1.5),
    ("STL abinitio", "STL malloc+fread, THP", "real_time", None),
    ("STL welded", "STL malloc+fread, THP", "real_time", None),
]


def run_once(bench, name, env):
    """One benchmark, one iteration, in a fresh process: its real and CPU time (ms) and peak memory (MB)."""
    with tempfile.NamedTemporaryFile(suffix=".json") as out:
        subprocess.run([bench, "--benchmark_filter=^%s$" % name, "--benchmark_min_time=0.01",
                        "--benchmark_out=" + out.name, "--benchmark_out_format=json"],
                       env=dict(os.environ, **env), check=True, capture_output=True)
        b = json.load(open(out.name))["benchmarks"][0]
    if b.get("error_occurred"):
        sys.exit("%s: %s" % (name, b.get("error_message")))
    return {"real_time": b["real_time"], "cpu_time": b["cpu_time"], "peak_rss_MB": b["peak_rss_MB"]}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bench", default="build/bench/bench_cpu")
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--only", default="", help="run only labels containing this text")
    args = ap.parse_args()
    load_before = open("/proc/loadavg").read().split()[:3]
    runs = [r for r in RUNS if args.only in r[0]]
    results = {label: [] for label, _, _ in runs}
    for _ in range(args.rounds):
        for label, name, env in runs:
            results[label].append(run_once(args.bench, name, env))
    med = {label: {k: statistics.median(r[k] for r in rs) for k in rs[0]} for label, rs in results.items()}
    print("medians of %d fresh processes each, alternating (load average before: %s):"
          % (args.rounds, " ".join(load_before)))
    print("  %-24s %10s %10s %10s" % ("reader", "real ms", "cpu ms", "peak MB"))
    for label, m in med.items():
        print("  %-24s %10.0f %10.0f %10.0f" % (label, m["real_time"], m["cpu_time"], m["peak_rss_MB"]))
    print("ratios: the median of the rounds' ratios (each round runs ours beside the peer), their range,")
    print("and the same in the reading thread's CPU time (which waiting for a shared core does not inflate;")
    print("rapidobj's other threads are not in it):")
    for ours, peer, value, goal in GOALS:
        if ours in med and peer in med:
            def per_round(key):
                rs = sorted(a[key] / b[key] for a, b in zip(results[ours], results[peer]))
                return statistics.median(rs), rs[0], rs[-1]
            r, lo, hi = per_round(value)
            line = "  %-22s / %-22s %-12s %5.2f (%.2f-%.2f)" % (ours, peer, value, r, lo, hi)
            if value == "real_time" and peer != "rapidobj":  # its parsing threads are not in its CPU time
                line += "  cpu %5.2f (%.2f-%.2f)" % per_round("cpu_time")
            if goal is None:
                print(line + "  (for reference)")
            else:
                print(line + "  (goal <= %.2f: %s)" % (goal, "met" if r <= goal else "NOT met"))
    print("load average after: %s" % " ".join(open("/proc/loadavg").read().split()[:3]))


if __name__ == "__main__":
    main()
