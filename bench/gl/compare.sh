#!/usr/bin/env bash
# Issue 10's benchmark driver: every scene, 1 and 2 threads, RUNS runs of
# FRAMES steady-state frames each, alternating glint and Mesa's llvmpipe;
# prints the medians as markdown table rows (docs/performance.md).
#   bench/gl/compare.sh BUILD_DIR [FRAMES] [RUNS] [SCENES...]
set -euo pipefail
dir=${1:?build dir}/bench/gl
frames=${2:-50}
runs=${3:-5}
shift $(($# < 3 ? $# : 3))
scenes=("$@")
[ ${#scenes[@]} -gt 0 ] || scenes=(sphere-immediate sphere-arrays fill phong-teapot model terrain drawpixels)
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
field() { sed -n "s/.* $1=\([^ ]*\).*/\1/p"; }
echo "# $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores; load at start: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "| scene | threads | glint fps | llvmpipe fps | ratio | glint triangles/s | glint pixels/s | glint / llvmpipe peak MiB |"
echo "|---|---|---|---|---|---|---|---|"
for scene in "${scenes[@]}"; do
  for threads in 1 2; do
    g=(); m=()
    for ((r = 0; r < runs; ++r)); do
      g+=("$("$dir/gl_bench_glint" "$scene" "$frames" "$threads")")
      m+=("$(GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=$threads "$dir/gl_bench_mesa" "$scene" "$frames" "$threads")")
    done
    gf=$(printf '%s\n' "${g[@]}" | field fps | median)
    mf=$(printf '%s\n' "${m[@]}" | field fps | median)
    gt=$(printf '%s\n' "${g[@]}" | field triangles_per_s | median)
    gp=$(printf '%s\n' "${g[@]}" | field pixels_per_s | median)
    gr=$(printf '%s\n' "${g[@]}" | field peak_rss_mib | median)
    mr=$(printf '%s\n' "${m[@]}" | field peak_rss_mib | median)
    printf '| %s | %d | %.2f | %.2f | %.2f | %s | %s | %s / %s |\n' "$scene" "$threads" "$gf" "$mf" \
      "$(echo "$gf / $mf" | bc -l)" "$gt" "$gp" "$gr" "$mr"
  done
done
echo "# load at end: $(cut -d' ' -f1-3 /proc/loadavg)"
