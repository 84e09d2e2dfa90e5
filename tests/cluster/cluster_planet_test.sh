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
setsid "$mpirun" --allow-run-as-root --oversubscribe -n 2 "$glint" "${kill_planet[@]}" -o "$out/killed" \
  >"$out/killed.log" 2>&1 &
leader=$!
# The tiles are counted without starting a process, so that a loaded machine
# looks as often as an idle one.
shopt -s nullglob
for ((waited = 0; waited < 30000; ++waited)); do
  made=("$out"/killed/tile-*.mtl)
  ((${#made[@]} >= 2)) && break
  kill -0 "$leader" 2>/dev/null || break
  sleep 0.01
done
kill -STOP -- "-$leader" 2>/dev/null
kill -KILL -- "-$leader" 2>/dev/null
wait "$leader" 2>/dev/null
sleep 1  # ranks orphaned by the kill, if any, end with their group
existing=$(ls "$out/killed" | grep -c '^tile-.*\.mtl$')
if [[ -e $out/killed/planet.json ]]; then
  fail "the run finished before it was killed: nothing to resume (make the planet larger)"
elif ((existing < 1)); then
  fail "the run was killed before a tile existed"
fi
declare -A inode_before
for file in "$out"/killed/tile-*.mtl; do
  [[ -e $file ]] && inode_before[$file]=$(stat -c %i "$file")
done
run_mpi 3 "$glint" "${kill_planet[@]}" --resume -o "$out/killed" >/dev/null 2>"$out/resume.err" || fail "resume: exit $?"
grep -q "planet: $((80 - existing)) tiles made, $existing already written" "$out/resume.err" ||
  fail "resume: expected '$((80 - existing)) tiles made, $existing already written', got: $(cat "$out/resume.err")"
for file in "${!inode_before[@]}"; do
  [[ $(stat -c %i "$file") == "${inode_before[$file]}" ]] || fail "resume wrote $(basename "$file") again"
done
for file in "$out"/uninterrupted/*; do
  cmp -s "$file" "$out/killed/$(basename "$file")" ||
    fail "resumed $(basename "$file") differs from an uninterrupted run's"
done
[[ $(ls "$out/killed" | wc -l) == $(ls "$out/uninterrupted" | wc -l) ]] ||
  fail "resume left files an uninterrupted run has not"

echo "cluster_planet: $failures failures ($existing of 80 tiles existed when the run was killed)"
((failures == 0))
