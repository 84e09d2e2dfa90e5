# Shared by the mpi tests' scripts (sourced): the set-up every one needs and
# the tiled outputs' kill-and-resume check. The sourcing script sets glint,
# out and mpirun, and may set mpi_timeout (seconds a run under mpirun may
# take; 300 unless set).
rm -rf "$out"
mkdir -p "$out"
failures=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}
# ctest turns leak checks off for Open MPI's sake (CMakeLists.txt); on for glint alone.
one_process() {
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 "$glint" "$@"
}
run_mpi() {
  local ranks=$1
  shift
  timeout "${mpi_timeout:-300}" "$mpirun" --allow-run-as-root --oversubscribe -n "$ranks" "$@"
}

# run_and_kill PATTERN ARGS...
# Runs `glint ARGS` on 2 ranks in a process group of its own and, once 2
# files under $out/killed match the glob PATTERN, stops and kills the whole
# group. The files are counted without starting a process, so that a
# loaded machine looks as often as an idle one.
run_and_kill() {
  local pattern=$1
  shift
  setsid "$mpirun" --allow-run-as-root --oversubscribe -n 2 "$glint" "$@" >"$out/killed.log" 2>&1 &
  local leader=$! waited made restore_nullglob
  restore_nullglob=$(shopt -p nullglob)
  shopt -s nullglob
  for ((waited = 0; waited < 60000; ++waited)); do
    # shellcheck disable=SC2206 # the pattern is meant to glob
    made=("$out/killed/"$pattern)
    ((${#made[@]} >= 2)) && break
    kill -0 "$leader" 2>/dev/null || break
    sleep 0.01
  done
  eval "$restore_nullglob"
  kill -STOP -- "-$leader" 2>/dev/null
  kill -KILL -- "-$leader" 2>/dev/null
  wait "$leader" 2>/dev/null
  sleep 1  # ranks orphaned by the kill, if any, end with their group
}

# check_kill_and_resume COMMAND TILE_PREFIX MANIFEST TILES AT_LEAST REFERENCE -- ARGS...
# Runs `glint ARGS -o $out/killed` on 2 ranks, kills the whole run once 2
# of its TILE_PREFIX*.mtl files exist, fails unless AT_LEAST of them were
# there, resumes it with --resume on 3 ranks, and checks that the tiles found were not written again (same
# inode), that COMMAND says how many it made and skipped, and that the
# folder then holds REFERENCE's files, byte for byte. Sets `existing`.
check_kill_and_resume() {
  local command=$1 prefix=$2 manifest=$3 tiles=$4 at_least=$5 reference=$6
  shift 7
  run_and_kill "$prefix*.mtl" "$@" -o "$out/killed"
  existing=$(ls "$out/killed" | grep -c "^$prefix.*\.mtl$")
  if [[ -e $out/killed/$manifest ]]; then
    fail "the run finished before it was killed: nothing to resume (make the tiles larger)"
  elif ((existing < at_least)); then
    fail "the run was killed before $at_least tiles existed ($existing)"
  fi
  local -A inode_before
  local file
  for file in "$out/killed/$prefix"*.mtl; do
    [[ -e $file ]] && inode_before[$file]=$(stat -c %i "$file")
  done
  run_mpi 3 "$glint" "$@" --resume -o "$out/killed" >/dev/null 2>"$out/resume.err" || fail "resume: exit $?"
  grep -q "$command: $((tiles - existing)) tiles made, $existing already written" "$out/resume.err" ||
    fail "resume: expected '$((tiles - existing)) tiles made, $existing already written', got: $(cat "$out/resume.err")"
  for file in "${!inode_before[@]}"; do
    [[ $(stat -c %i "$file") == "${inode_before[$file]}" ]] || fail "resume wrote $(basename "$file") again"
  done
  for file in "$reference"/*; do
    cmp -s "$file" "$out/killed/$(basename "$file")" ||
      fail "resumed $(basename "$file") differs from an uninterrupted run's"
  done
  [[ $(ls "$out/killed" | wc -l) == $(ls "$reference" | wc -l) ]] ||
    fail "resume left files an uninterrupted run has not"
}
