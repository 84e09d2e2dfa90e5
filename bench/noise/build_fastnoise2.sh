#!/usr/bin/env bash
# Builds FastNoise2 (github Auburn/FastNoise2, MIT) from a fetched source tree,
# outside this repository, for bench/noise:
#   bench/noise/build_fastnoise2.sh FASTNOISE2_SOURCE FASTSIMD_SOURCE PREFIX
# FASTSIMD_SOURCE is a tree of github Auburn/FastSIMD at the commit that
# FastNoise2's src/CMakeLists.txt names (its CPM would otherwise download it).
# Release, its own CMake and flags (runtime dispatch up to AVX-512), installed
# into PREFIX; then configure glint with -DGLINT_FASTNOISE2_DIR=PREFIX.
set -euo pipefail
if (($# != 3)); then
  echo "usage: $0 FASTNOISE2_SOURCE FASTSIMD_SOURCE PREFIX" >&2
  exit 2
fi
source_dir=$(cd "$1" && pwd)
fastsimd_dir=$(cd "$2" && pwd)
prefix=$3
build_dir="$prefix/build"
wanted=$(sed -n 's/.*GIT_TAG \([0-9a-f]*\).*/\1/p' "$source_dir/src/CMakeLists.txt")
echo "FastNoise2 wants FastSIMD $wanted; using $fastsimd_dir"
cmake -S "$source_dir" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DFASTNOISE2_TOOLS=OFF \
  -DFASTNOISE2_TESTS=OFF -DCPM_FastSIMD_SOURCE="$fastsimd_dir" -DCPM_USE_LOCAL_PACKAGES=OFF
cmake --build "$build_dir" --parallel "${JOBS:-2}"
cmake --install "$build_dir" --prefix "$prefix"
echo "installed; configure glint with -DGLINT_FASTNOISE2_DIR=$prefix"
