#!/usr/bin/env bash
# Issue 23's rasterizer benchmark: glint against TinyGL (github C-Chads/tinygl,
# not in Debian) on the lit 131,072-triangle sphere at 1024 x 1024, drawn in
# immediate mode and from a display list. TinyGL rasterises on one thread;
# glint runs with 1 and with 2. RUNS alternating runs of FRAMES frames each;
# prints the medians and the ratios as markdown table rows.
#   bench/gl/tinygl.sh TINYGL_TREE BUILD_DIR [FRAMES] [RUNS]
# TINYGL_TREE is a TinyGL source tree fetched outside the repository (its
# code never enters glint); this script builds its library with TinyGL's own
# Makefile and flags, then configures BUILD_DIR (a Release tree with
# -DGLINT_BUILD_BENCH=ON) with -DGLINT_TINYGL_DIR and builds gl_bench_tinygl.
set -euo pipefail
tree=$(cd "${1:?usage: bench/gl/tinygl.sh TINYGL_TREE BUILD_DIR [FRAMES] [RUNS]}" && pwd)
build=${2:?usage: bench/gl/tinygl.sh TINYGL_TREE BUILD_DIR [FRAMES] [RUNS]}
frames=${3:-50}
runs=${4:-5}
root=$(cd "$(dirname "$0")/../.." && pwd)
[[ -f $tree/src/zgl.h ]] || { echo "tinygl.sh: $tree is not a TinyGL tree (no src/zgl.h)" >&2; exit 2; }
grep -q '^CMAKE_BUILD_TYPE:STRING=Release' "$build/CMakeCache.txt" 2>/dev/null ||
  { echo "tinygl.sh: $build is not a configured Release build tree" >&2; exit 2; }
make -C "$tree/src" -j"$(nproc)" >&2
cmake -S "$root" -B "$build" -DGLINT_BUILD_BENCH=ON -DGLINT_TINYGL_DIR="$tree" >&2
cmake --build "$build" --target gl_bench_glint gl_bench_tinygl >&2
dir=$build/bench/gl
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
field() { sed -n "s/.* $1=\([^ ]*\).*/\1/p"; }
echo "# $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores; TinyGL $(git -C "$tree" rev-parse --short HEAD 2>/dev/null || echo "(tree without git)"); load at start: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "| scene | glint 1 thread fps | glint 2 threads fps | TinyGL fps | 1 thread / TinyGL | 2 threads / TinyGL |"
echo "|---|---|---|---|---|---|"
for scene in sphere-immediate sphere-list; do
  one=(); two=(); tiny=()
  for ((r = 0; r < runs; ++r)); do
    one+=("$("$dir/gl_bench_glint" "$scene" "$frames" 1)")
    tiny+=("$("$dir/gl_bench_tinygl" "$scene" "$frames" 1)")
    two+=("$("$dir/gl_bench_glint" "$scene" "$frames" 2)")
  done
  g1=$(printf '%s\n' "${one[@]}" | field fps | median)
  g2=$(printf '%s\n' "${two[@]}" | field fps | median)
  t=$(printf '%s\n' "${tiny[@]}" | field fps | median)
  printf '| %s | %.2f | %.2f | %.2f | %.2f | %.2f |\n' "$scene" "$g1" "$g2" "$t" \
    "$(echo "$g1 / $t" | bc -l)" "$(echo "$g2 / $t" | bc -l)"
done
echo "# load at end: $(cut -d' ' -f1-3 /proc/loadavg)"
