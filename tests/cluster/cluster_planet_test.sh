#!/usr/bin/env bash
# glint planet --tiles under mpirun (ctest label mpi):
#   cluster_planet_test.sh GLINT OUTPUT_FOLDER MPIRUN
# - the tiles (meshes, materials, manifest) of -n 2 and 3 ranks are the
#   bytes of one process without mpirun;
# - the tiles together are the single-process planet's mesh (`glint planet
#   --mesh X.obj`): the same vertex lines (position and colour, as text) up
#   to their order, and as many faces; a vertex on a tile's edge is in the
#   tiles beside it as the same text, so the union has no extra vertex;
# - the manifest's sea level is the single-process planet's (both meshes'
#   water lies at it: checked through the vertex lines above);
# - a run killed after some tiles exist, resumed with --resume on another
#   rank count, ends with the same files, and the tiles it found were not
#   written again (same inode) and are the ones it says it skipped.
set -uo pipefail
glint=$1
out=$2
mpirun=$3
# shellcheck source=cluster_checks.sh
source "$(dirname "$0")/cluster_checks.sh"

planet=(planet --seed 4 --subdivisions 4 --ocean 0.6 --dimension 2.3)
one_process "${planet[@]}" --tiles 2 --threads 2 -o "$out/one" >"$out/one.out" || fail "one process: exit $?"
# 80 tiles: a mesh and its material each, and the manifest.
[[ $(ls "$out/one" | wc -l) == 161 ]] || fail "one process: expected 161 files, found $(ls "$out/one" | wc -l)"
for ranks in 2 3; do
  run_mpi "$ranks" "$glint" "${planet[@]}" --tiles 2 --threads 1 -o "$out/n$ranks" >"$out/n$ranks.out" ||
    fail "-n $ranks: exit $?"
  for file in "$out"/one/*; do
    name=$(basename "$file")
    cmp -s "$file" "$out/n$ranks/$name" || fail "-n $ranks: $name differs from one process's"
  done
  [[ $(ls "$out/n$ranks" | wc -l) == 161 ]] || fail "-n $ranks: expected 161 files, found $(ls "$out/n$ranks" | wc -l)"
  [[ $(grep -c '^planet:' "$out/n$ranks.out") == 1 ]] || fail "-n $ranks: expected one summary, got: $(cat "$out/n$ranks.out")"
done

# The tiles against the whole planet's mesh, at two tilings.
one_process "${planet[@]}" --size 16x16 --samples 1 -o "$out/whole.png" --mesh "$out/whole.obj" ||
  fail "the whole planet: exit $?"
grep '^v ' "$out/whole.obj" | sort -u >"$out/whole.v"
[[ $(wc -l <"$out/whole.v") -gt 2562 ]] || fail "the whole planet has $(wc -l <"$out/whole.v") vertices, no shoreline"
one_process "${planet[@]}" --tiles 4 -o "$out/four" >/dev/null || fail "--tiles 4: exit $?"
for tiling in one four; do
  cat "$out/$tiling"/tile-*.obj | grep '^v ' | sort -u >"$out/$tiling.v"
  cmp -s "$out/whole.v" "$out/$tiling.v" ||
    fail "$tiling: the tiles' vertices are not the whole planet's ($(comm -3 "$out/whole.v" "$out/$tiling.v" | wc -l) differ)"
  [[ $(cat "$out/$tiling"/tile-*.obj | grep -c '^f ') == $(grep -c '^f ' "$out/whole.obj") ]] ||
    fail "$tiling: the tiles' faces are not as many as the whole planet's"
done
# Tiles share edge vertices: more vertex lines in all than distinct ones (the check above can fail).
(($(cat "$out"/four/tile-*.obj | grep -c '^v ') > $(wc -l <"$out/four.v"))) || fail "the tiles share no vertex"
one_process "${planet[@]}" --tiles 3 -o "$out/three" 2>"$out/three.err" && fail "--tiles 3 was accepted"
grep -q -- "--tiles: expected a power of two" "$out/three.err" || fail "--tiles 3: $(cat "$out/three.err")"

# Killed and resumed: 80 tiles of a larger planet, one thread per rank, so that they appear one by one.
kill_planet=(planet --seed 9 --subdivisions 8 --tiles 2 --threads 1)
one_process "${kill_planet[@]}" -o "$out/uninterrupted" >/dev/null || fail "uninterrupted run: exit $?"
check_kill_and_resume planet tile- planet.json 80 1 "$out/uninterrupted" -- "${kill_planet[@]}"

echo "cluster_planet: $failures failures ($existing of 80 tiles existed when the run was killed)"
((failures == 0))
