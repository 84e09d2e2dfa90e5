#!/usr/bin/env bash
# glint mandelbrot's zoom sequences under mpirun (ctest label mpi):
#   cluster_cli_test.sh GLINT OUTPUT_FOLDER MPIRUN
# - the frames of -n 1, 2 and 3 ranks are the bytes of one process without mpirun;
# - a run killed (SIGKILL to mpirun's whole process group) after some frames
#   exist, resumed with --resume on another rank count, ends with the same
#   frames, and the frames it found were not written again (same inode: every
#   write renames a new file into place) and are the ones it says it skipped;
# - bad input under mpirun is one message, from rank 0, and a nonzero exit.
set -uo pipefail
glint=$1
out=$2
mpirun=$3
mpi_timeout=600
# shellcheck source=cluster_checks.sh
source "$(dirname "$0")/cluster_checks.sh"
re=-0.743643887037158704752191506114774
im=0.131825904205311970493132056385139
# From zoom 1e12 (pixel spacing 2e-13: perturbation, the reference orbit shared) out to the whole set.
view=(mandelbrot --re "$re" --im "$im" --zoom 1e12 --iterations 3000 --size 48x36 --smooth -q)

mkdir -p "$out/one"
one_process "${view[@]}" --frames 7 --threads 2 -o "$out/one/f.png" --counts "$out/one/f.npy" || fail "one process: exit $?"
for ranks in 1 2 3; do
  mkdir -p "$out/n$ranks"
  run_mpi "$ranks" "$glint" "${view[@]}" --frames 7 --threads 1 -o "$out/n$ranks/f.png" --counts "$out/n$ranks/f.npy" ||
    fail "-n $ranks: exit $?"
  for file in "$out"/one/*; do
    name=$(basename "$file")
    cmp -s "$file" "$out/n$ranks/$name" || fail "-n $ranks: $name differs from one process's"
  done
  [[ $(ls "$out/n$ranks" | wc -l) == 14 ]] || fail "-n $ranks: expected 14 files, found $(ls "$out/n$ranks" | wc -l)"
done

# Killed and resumed: larger frames, one thread per rank, so that frames appear
# one by one; enough of them that a fast build on a loaded machine, whose look
# below may wait for a core, cannot finish the run between two looks. The
# frames are made larger until the uninterrupted run takes 2 s of CPU (a
# Release build draws 160 x 120 ones in a tenth of the sanitizer build's
# time; CPU time, which other tests running beside this one do not stretch).
kill_frames=32
width=160 height=120
children_cpu_ticks() { awk '{print $16 + $17}' "/proc/$$/stat"; }
for _ in 1 2 3; do
  kill_view=(mandelbrot --re "$re" --im "$im" --zoom 1e12 --iterations 3000 --size "${width}x$height" --frames $kill_frames
    --threads 1)
  rm -rf "$out/whole"
  mkdir -p "$out/whole"
  ticks_before=$(children_cpu_ticks)
  one_process "${kill_view[@]}" -q -o "$out/whole/f.png" || fail "uninterrupted run: exit $?"
  (($(children_cpu_ticks) - ticks_before >= 2 * $(getconf CLK_TCK))) && break
  width=$((width * 2)) height=$((height * 2))
done
mkdir -p "$out/killed"
# Frames are handed out deepest first, and the deep ones take the longest: the
# run is stopped once the first two exist, while the next deep frames still
# render, so that a fast machine cannot finish the run between two looks.
run_and_kill 'f-[0-9]*.png' "${kill_view[@]}" -q -o "$out/killed/f.png"
existing=$(ls "$out/killed" | grep -c '^f-[0-9]*\.png$')
if ((existing == kill_frames)); then
  fail "the run finished before it was killed: nothing to resume (make the frames larger)"
elif ((existing < 2)); then
  fail "the run was killed before 2 frames existed ($existing)"
fi
declare -A inode_before
for file in "$out"/killed/f-*.png; do
  [[ $file == *.png ]] && inode_before[$file]=$(stat -c %i "$file")
done
run_mpi 3 "$glint" "${kill_view[@]}" --resume -o "$out/killed/f.png" 2>"$out/resume.err" || fail "resume: exit $?"
grep -q "mandelbrot: $((kill_frames - existing)) frames rendered, $existing already written" "$out/resume.err" ||
  fail "resume: expected '$((kill_frames - existing)) frames rendered, $existing already written', got: $(cat "$out/resume.err")"
for file in "${!inode_before[@]}"; do
  [[ $(stat -c %i "$file") == "${inode_before[$file]}" ]] || fail "resume wrote $(basename "$file") again"
done
for file in "$out"/whole/*; do
  cmp -s "$file" "$out/killed/$(basename "$file")" || fail "resumed $(basename "$file") differs from an uninterrupted run's"
done
leftovers=$(ls "$out/killed" | grep -c '\.tmp' || true)
((leftovers == 0)) || fail "resume left $leftovers temporary files"

# Posters: bands of rows over the ranks, streamed, the bytes of one process's whole image.
mkdir -p "$out/poster"
poster_views=(
  "--zoom 1e12 --size 150x100 --smooth"
  "--zoom 1e12 --size 150x100 --smooth --distance --depth 16"
  "--zoom 30 --size 150x100 --bands"
)
for k in "${!poster_views[@]}"; do
  # shellcheck disable=SC2206
  v=(mandelbrot --re "$re" --im "$im" --iterations 3000 ${poster_views[$k]} -q)
  one_process "${v[@]}" -o "$out/poster/whole$k.png" || fail "poster $k: the whole image: exit $?"
  one_process "${v[@]}" --poster --band-rows 8 -o "$out/poster/one$k.png" || fail "poster $k: one process: exit $?"
  cmp -s "$out/poster/whole$k.png" "$out/poster/one$k.png" || fail "poster $k: one process's bands differ"
  for ranks in 2 3; do
    run_mpi "$ranks" "$glint" "${v[@]}" --poster --band-rows 9 --threads 1 -o "$out/poster/n$ranks-$k.png" ||
      fail "poster $k -n $ranks: exit $?"
    cmp -s "$out/poster/whole$k.png" "$out/poster/n$ranks-$k.png" || fail "poster $k -n $ranks: differs"
  done
done
# A poster past the single-image limits (a side of at most 32768) is refused as one image and drawn as a poster.
run_mpi 2 "$glint" mandelbrot --size 4x100000 -o "$out/poster/tall.png" -q 2>"$out/poster/tall.err" &&
  fail "a 4x100000 image was not refused"
run_mpi 2 "$glint" mandelbrot --size 4x100000 --poster --bands --zoom 1e-5 --threads 1 -q -o "$out/poster/tall.png" ||
  fail "a 4x100000 poster: exit $?"
[[ $(head -c 24 "$out/poster/tall.png" | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a0000000d49484452*00000004000186a0 ]] ||
  fail "the tall poster's PNG header does not say 4 x 100000"

# Bad input: every rank refuses it, rank 0 alone says so.
run_mpi 3 "$glint" mandelbrot --size 10x0 -o "$out/bad.png" >"$out/bad.out" 2>"$out/bad.err"
status=$?
((status != 0)) || fail "bad input under mpirun exited 0"
[[ $(grep -c '^glint:' "$out/bad.err") == 1 ]] || fail "bad input: expected one message, got: $(cat "$out/bad.err")"

echo "cluster_cli: $failures failures ($existing of $kill_frames frames existed when the run was killed)"
((failures == 0))
