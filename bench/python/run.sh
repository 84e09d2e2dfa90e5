#!/usr/bin/env bash
# The Python module against the C++ API (bench_python.py), in a Release
# build tree configured with -DGLINT_BUILD_BENCH=ON:
#   cmake -S . -B build/bench -G Ninja -DCMAKE_BUILD_TYPE=Release -DGLINT_BUILD_BENCH=ON -DGLINT_BUILD_TESTS=OFF
#   bench/python/run.sh build/bench [--rounds N] [--scene PATH] [--size WxH] [--threads N]
# Builds the module and the C++ peer, then prints the machine, the load
# average, the medians and the ratios; exits 1 if a ratio is over 1.05 or
# the counts were copied. Run it on an idle machine for a figure to report.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:?usage: bench/python/run.sh BUILD_DIR [bench_python.py options]}
shift
cache="$build/CMakeCache.txt"
[[ -f $cache ]] || { echo "run.sh: $build is not a configured build tree" >&2; exit 2; }
type=$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$cache")
grep -q '^GLINT_BUILD_BENCH:BOOL=ON' "$cache" || { echo "run.sh: configure $build with -DGLINT_BUILD_BENCH=ON" >&2; exit 2; }
[[ $type == Release ]] || { echo "run.sh: $build is a $type build; timings need -DCMAKE_BUILD_TYPE=Release" >&2; exit 2; }
! grep -q '^GLINT_SANITIZE:BOOL=ON' "$cache" || { echo "run.sh: $build is built with sanitizers" >&2; exit 2; }
python=$(sed -n 's/^Python3_EXECUTABLE:[A-Z]*=//p' "$cache")
cmake --build "$build" --target glint_python glint_bench_python_peer >&2
echo "build: $build, $type, $(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$cache") $(
  "$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$cache")" -dumpfullversion), commit $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)"
PYTHONPATH="$build/python" exec "$python" "$root/bench/python/bench_python.py" \
  --peer "$build/bench/python/glint_bench_python_peer" "$@"
