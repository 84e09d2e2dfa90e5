#!/usr/bin/env bash
# The tessellator's benchmark driver: each shape and size, RUNS runs
# alternating glint and Mesa's libGLU, each the best of 3 tessellations;
# prints the medians and their ratio as markdown table rows (docs/opengl.md).
#   bench/glu/compare.sh BUILD_DIR [RUNS]
set -euo pipefail
dir=${1:?build dir}/bench/glu
runs=${2:-3}
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
field() { sed -n "s/.* $1=\([^ ]*\).*/\1/p"; }
echo "# $(lscpu | sed -n 's/^Model name: *//p'); load at start: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "| shape | vertices | glint ms | Mesa libGLU ms | Mesa / glint |"
echo "|---|---|---|---|---|"
for case in "circle 1000" "circle 100000" "star 1000" "star 10000" "star 40000" "holes 10000" "tangle 300"; do
  set -- $case
  g=(); m=()
  for ((r = 0; r < runs; ++r)); do
    g+=("$("$dir/tess_bench_glint" "$1" "$2" 3)")
    m+=("$("$dir/tess_bench_mesa" "$1" "$2" 3)")
  done
  gs=$(printf '%s\n' "${g[@]}" | field seconds | median)
  ms=$(printf '%s\n' "${m[@]}" | field seconds | median)
  printf '| %s | %s | %.2f | %.2f | %.2f |\n' "$1" "$2" "$(echo "$gs * 1000" | bc -l)" "$(echo "$ms * 1000" | bc -l)" \
    "$(echo "$ms / $gs" | bc -l)"
done
echo "# load at end: $(cut -d' ' -f1-3 /proc/loadavg)"
