#!/usr/bin/env bash
# compare_f3d.sh: the whole `abinitio view FILE --out x.png --size 512x512` command beside f3d's
# `f3d --output x.png --resolution 512,512 FILE` (Debian f3d, installed with apt when missing), on a
# 1 M-triangle binary STL and a ~200 MB OBJ made by gen_view_meshes into a temporary folder.
# Each of four commands (abinitio; abinitio without its huge-page malloc restart; f3d; f3d given huge
# pages too) runs N times as a fresh process, in turn, so that load on a shared machine falls on all
# alike; prints the medians and the ratios, the first beside the goal (abinitio <= 0.5x f3d).
# f3d needs an X display: it runs on one Xvfb started here for all runs, so Xvfb's own start-up
# (which `xvfb-run -a f3d ...` would add to every run) is not counted against f3d.
# usage: bench/compare_f3d.sh [N=5] [BUILD_DIR=build] [MESHES="torus.stl torus.obj"]
set -euo pipefail
unset GLIBC_TUNABLES  # every command below starts from glibc's defaults and says what it changes
runs=${1:-5}
build=${2:-build}
meshes=${3:-torus.stl torus.obj}
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

# Debian packages only: f3d, Xvfb for its display, and time.
missing=()
command -v f3d >/dev/null || missing+=(f3d)
command -v Xvfb >/dev/null || missing+=(xvfb)
[[ -x /usr/bin/time ]] || missing+=(time)
if ((${#missing[@]})); then
    echo "installing ${missing[*]} with apt" >&2
    sudo=""
    [[ $(id -u) == 0 ]] || sudo=sudo
    $sudo apt-get install -y --no-install-recommends "${missing[@]}" >&2
fi
cmake --build "$build" --target abinitio gen_view_meshes >&2

work=$(mktemp -d /tmp/compare_f3d.XXXXXX)
xvfb_pid=""
cleanup() {
    [[ -n $xvfb_pid ]] && kill "$xvfb_pid" 2>/dev/null
    rm -rf "$work"
}
trap cleanup EXIT
echo "generating the meshes in $work" >&2
"$build/bench/gen_view_meshes" "$work"

# One X server for every f3d run, on the first free display number from 90.
display=90
while [[ -e /tmp/.X$display-lock ]]; do display=$((display + 1)); done
Xvfb ":$display" -noreset -screen 0 1024x768x24 >/dev/null 2>&1 &
xvfb_pid=$!
for _ in $(seq 50); do [[ -e /tmp/.X11-unix/X$display ]] && break; sleep 0.1; done

# "WALL CPU": the seconds that the command given takes, by the clock and in CPU time (user + system, all
# its threads); its output goes to $work/last.log.
seconds() {
    if ! /usr/bin/time -f "%e %U %S" -o "$work/time.txt" "$@" >"$work/last.log" 2>&1; then
        echo "failed: $*" >&2
        cat "$work/last.log" >&2
        exit 1
    fi
    awk '{printf "%s %.2f\n", $1, $2 + $3}' "$work/time.txt"
}

# The median of the numbers given.
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
# "MEDIAN MIN MAX" of the ratios a_i / b_i of two equally long lists given as "a1 a2 ... -- b1 b2 ...".
ratios() {
    printf '%s\n' "$@" | awk '$1 == "--" {split_at = NR; next} {v[NR] = $1}
        END {for (i = 1; i < split_at; i++) print v[i] / v[split_at + i]}' | sort -g |
        awk '{r[NR] = $1} END {m = (NR % 2) ? r[(NR + 1) / 2] : (r[NR / 2] + r[NR / 2 + 1]) / 2;
                               printf "%.2f %.2f %.2f\n", m, r[1], r[NR]}'
}

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs); $(date -u +%F)"
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "runs: $runs of each, in turn; medians in seconds, by the clock and in CPU time (user + system);"
echo "ratios: the median of the runs' ratios (abinitio / the f3d run beside it), and their range"
# Each round runs four commands: abinitio as shipped (it restarts itself with huge pages for malloc,
# lib/app/abinitio/HugePages.h), abinitio without that restart, f3d, and f3d given the same huge pages,
# so the table can say how much of the ratio is the allocator.
kinds=(ours ours_small f3d f3d_huge)
run_kind() {
    case $1 in
    ours) seconds "$build/abinitio" view "$work/$mesh" --out "$work/ours.png" --size 512x512 ;;
    ours_small) seconds env GLIBC_TUNABLES=glibc.malloc.hugetlb=0 "$build/abinitio" view "$work/$mesh" \
        --out "$work/ours.png" --size 512x512 ;;
    f3d) seconds env DISPLAY=":$display" f3d --output "$work/f3d.png" --resolution 512,512 "$work/$mesh" ;;
    f3d_huge) seconds env DISPLAY=":$display" GLIBC_TUNABLES=glibc.malloc.hugetlb=1 f3d --output "$work/f3d.png" \
        --resolution 512,512 "$work/$mesh" ;;
    esac
}
# prints "MESH LABEL wall ... ratio ..." for kind $1 over kind $2, labelled $3, with note $4
compare() {
    local -n a=wall_$1 b=wall_$2 ac=cpu_$1 bc=cpu_$2
    read -r rw rwlo rwhi < <(ratios "${a[@]}" -- "${b[@]}")
    read -r rc rclo rchi < <(ratios "${ac[@]}" -- "${bc[@]}")
    printf '%-10s %-32s wall %5.2f s / %5.2f s, ratio %.2fx (%.2f-%.2f)   cpu %5.2f s / %5.2f s, ratio %.2fx (%.2f-%.2f)%s\n' \
        "$mesh" "$3" "$(median "${a[@]}")" "$(median "${b[@]}")" "$rw" "$rwlo" "$rwhi" \
        "$(median "${ac[@]}")" "$(median "${bc[@]}")" "$rc" "$rclo" "$rchi" "${4:-}"
}
for mesh in $meshes; do
    for k in "${kinds[@]}"; do declare -a "wall_$k=()" "cpu_$k=()"; done
    for _ in $(seq "$runs"); do
        for k in "${kinds[@]}"; do
            read -r wall cpu < <(run_kind "$k")
            [[ -n $wall ]] || exit 1
            declare -n w=wall_$k c=cpu_$k
            w+=("$wall") c+=("$cpu")
            unset -n w c
        done
    done
    compare ours f3d "abinitio / f3d" "   (goal <= 0.5x)"
    compare ours f3d_huge "abinitio / f3d given huge pages"
    compare ours_small f3d "abinitio without them / f3d"
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
