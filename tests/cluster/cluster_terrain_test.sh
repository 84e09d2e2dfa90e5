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
rm -rf "$out"
mkdir -p "$out"
failures=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}
one_process() {
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 "$glint" "$@"
}
run_mpi() {
  local ranks=$1
  shift
  timeout 300 "$mpirun" --allow-run-as-root --oversubscribe -n "$ranks" "$@"
}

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

# Killed and resumed: 12 larger tiles, one thread per rank, so that they appear one by one.
kill_grid=(terrain --size 129 --tiles 4x3 --seed 9 --threads 1)
one_process "${kill_grid[@]}" -o "$out/whole" >/dev/null || fail "uninterrupted run: exit $?"
setsid "$mpirun" --allow-run-as-root --oversubscribe -n 2 "$glint" "${kill_grid[@]}" -o "$out/killed" \
  >"$out/killed.log" 2>&1 &
leader=$!
# The tiles are counted without starting a process, so that a loaded machine
# looks as often as an idle one.
shopt -s nullglob
for ((waited = 0; waited < 30000; ++waited)); do
  made=("$out"/killed/mesh-*.mtl)
  ((${#made[@]} >= 2)) && break
  kill -0 "$leader" 2>/dev/null || break
  sleep 0.01
done
kill -STOP -- "-$leader" 2>/dev/null
kill -KILL -- "-$leader" 2>/dev/null
wait "$leader" 2>/dev/null
sleep 1  # ranks orphaned by the kill, if any, end with their group
existing=$(ls "$out/killed" | grep -c '^mesh-.*\.mtl$')
if [[ -e $out/killed/tiles.json ]]; then
  fail "the run finished before it was killed: nothing to resume (make the tiles larger)"
elif ((existing < 2)); then
  fail "the run was killed before 2 tiles existed ($existing)"
fi
declare -A inode_before
for file in "$out"/killed/mesh-*.mtl; do
  [[ -e $file ]] && inode_before[$file]=$(stat -c %i "$file")
done
run_mpi 3 "$glint" "${kill_grid[@]}" --resume -o "$out/killed" >/dev/null 2>"$out/resume.err" || fail "resume: exit $?"
grep -q "terrain: $((12 - existing)) tiles made, $existing already written" "$out/resume.err" ||
  fail "resume: expected '$((12 - existing)) tiles made, $existing already written', got: $(cat "$out/resume.err")"
for file in "${!inode_before[@]}"; do
  [[ $(stat -c %i "$file") == "${inode_before[$file]}" ]] || fail "resume wrote $(basename "$file") again"
done
for file in "$out"/whole/*; do
  cmp -s "$file" "$out/killed/$(basename "$file")" || fail "resumed $(basename "$file") differs from an uninterrupted run's"
done
[[ $(ls "$out/killed" | wc -l) == $(ls "$out/whole" | wc -l) ]] || fail "resume left files an uninterrupted run has not"

echo "cluster_terrain: $failures failures ($existing of 12 tiles existed when the run was killed)"
((failures == 0))
