#!/usr/bin/env bash
# glint terrain --tiles under mpirun (ctest label mpi):
#   cluster_terrain_test.sh GLINT OUTPUT_FOLDER MPIRUN
# - the tiles (heightmaps, meshes, index) of -n 2 and 3 ranks are the bytes
#   of one process without mpirun, and a tile's heightmap is the bytes of
#   `glint terrain --tile X,Y --heightmap`;
# - neighbouring tiles share their edges: the OBJ vertices of one tile's last
#   column (row) are, as text, those of the next tile's first;
# - a run killed after some tiles exist, resumed with --resume on another
#   rank count, ends with the same files, and the tiles it found were not
#   written again (same inode) and are the ones it says it skipped.
set -uo pipefail
glint=$1
out=$2
mpirun=$3
# shellcheck source=cluster_checks.sh
source "$(dirname "$0")/cluster_checks.sh"

size=17
grid=(terrain --size "$size" --tiles 3x2 --seed 5 --dimension 2.3)
one_process "${grid[@]}" --threads 2 -o "$out/one" >"$out/one.out" || fail "one process: exit $?"
# 6 tiles: a heightmap, a mesh and its material each, and the index.
[[ $(ls "$out/one" | wc -l) == 19 ]] || fail "one process: expected 19 files, found $(ls "$out/one" | wc -l)"
for ranks in 2 3; do
  run_mpi "$ranks" "$glint" "${grid[@]}" --threads 1 -o "$out/n$ranks" >"$out/n$ranks.out" || fail "-n $ranks: exit $?"
  for file in "$out"/one/*; do
    name=$(basename "$file")
    cmp -s "$file" "$out/n$ranks/$name" || fail "-n $ranks: $name differs from one process's"
  done
  [[ $(ls "$out/n$ranks" | wc -l) == 19 ]] || fail "-n $ranks: expected 19 files, found $(ls "$out/n$ranks" | wc -l)"
  [[ $(grep -c '^terrain:' "$out/n$ranks.out") == 1 ]] || fail "-n $ranks: expected one summary, got: $(cat "$out/n$ranks.out")"
done
one_process terrain --size "$size" --tile 2,1 --seed 5 --dimension 2.3 --heightmap "$out/tile-2-1.png" >/dev/null ||
  fail "--tile 2,1: exit $?"
cmp -s "$out/tile-2-1.png" "$out/one/height-2-1.png" || fail "tile (2, 1) differs from --tile 2,1's heightmap"

# The vertex lines of a tile's column (x = 0 .. size-1) or row, in order.
column() { grep '^v ' "$1" | awk -v n="$size" -v c="$2" '(NR - 1) % n == c'; }
row() { grep '^v ' "$1" | awk -v n="$size" -v r="$2" 'int((NR - 1) / n) == r'; }
[[ $(grep -c '^v ' "$out/one/mesh-0-0.obj") == $((size * size)) ]] || fail "mesh-0-0.obj: expected $((size * size)) vertices"
for y in 0 1; do
  for x in 0 1; do
    [[ $(column "$out/one/mesh-$x-$y.obj" $((size - 1))) == "$(column "$out/one/mesh-$((x + 1))-$y.obj" 0)" ]] ||
      fail "tiles ($x, $y) and ($((x + 1)), $y) do not share their edge"
  done
done
for x in 0 1 2; do
  [[ $(row "$out/one/mesh-$x-0.obj" $((size - 1))) == "$(row "$out/one/mesh-$x-1.obj" 0)" ]] ||
    fail "tiles ($x, 0) and ($x, 1) do not share their edge"
done
# A tile's inner columns differ from its neighbour's (the edge check can fail).
[[ $(column "$out/one/mesh-0-0.obj" 1) != "$(column "$out/one/mesh-1-0.obj" 1)" ]] || fail "tiles (0, 0) and (1, 0) are alike"

# Killed and resumed: 12 larger tiles, one thread per rank, so that they appear one by one
# (at 129 a fast moment of the machine once wrote all 12 before the kill).
kill_grid=(terrain --size 257 --tiles 4x3 --seed 9 --threads 1)
one_process "${kill_grid[@]}" -o "$out/whole" >/dev/null || fail "uninterrupted run: exit $?"
check_kill_and_resume terrain mesh- tiles.json 12 2 "$out/whole" -- "${kill_grid[@]}"

echo "cluster_terrain: $failures failures ($existing of 12 tiles existed when the run was killed)"
((failures == 0))
