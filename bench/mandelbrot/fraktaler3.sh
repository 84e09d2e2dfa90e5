#!/bin/bash
# bench/mandelbrot/fraktaler3.sh SOURCE_TREE [BUILD_DIR]
#
# Builds Fraktaler-3's command-line renderer (the peer of glint_bench_mandelbrot
# --fraktaler3) from a fetched tree, CPU only: no GUI (no imgui, no GLES), no
# OpenCL, OpenEXR output. Its Makefile always builds the GUI, so this compiles
# the renderer's own sources directly with the flags of its native-gcc build
# (-O3 -march=native). Nothing of the peer is copied into this repository.
#
# Needs (Debian): g++ libmpfr-dev libmpfrc++-dev libglm-dev libtoml11-dev
# libsdl2-dev (main.cc asks SDL for its preferences folder) libopenexr-dev
# zlib1g-dev xxd. These are for the peer only, not glint's package list.
#
# Prints the path of the built binary on its last line.
set -euo pipefail

source_tree=$(realpath "${1:?usage: fraktaler3.sh SOURCE_TREE [BUILD_DIR]}")
build=$(realpath -m "${2:-$source_tree/build-cli}")
jobs=${JOBS:-2}
mkdir -p "$build/gen"

version=$(git -C "$source_tree" describe --always 2>/dev/null || head -n 1 "$source_tree/VERSION.txt")

# source.cc embeds the source archive for --export-source; the benchmark does
# not export it, so an empty archive stands in (no 7z needed).
printf 'const unsigned char fraktaler_3_source_7z[] = { 0 };\nconst unsigned int fraktaler_3_source_7z_len = 0;\n' \
  >"$build/gen/fraktaler-3-source.7z.h"

exr_major=$(pkg-config --modversion OpenEXR | sed 's/[.].*//')
flags=(-std=c++17 -O3 -march=native -DHAVE_EXR="$exr_major" -DHAVE_FS
  -DFRAKTALER_3_VERSION_STRING="\"$version\"" -DIMGUI_GIT_VERSION_STRING="\"none\""
  -DIMGUI_FILEBROWSER_GIT_VERSION_STRING="\"none\"" -DTOML11_GIT_VERSION_STRING="\"debian\""
  -DCLEW_GIT_VERSION_STRING="\"none\"" -I"$build/gen")
read -r -a packages <<<"$(pkg-config --cflags glm mpfr OpenEXR zlib sdl2)"
libs=$(pkg-config --libs glm mpfr OpenEXR zlib sdl2)

sources=(batch bla engine gui histogram hybrid image_raw image_rgb main opencl param render source version wisdom)
objects=()
for name in "${sources[@]}"; do
  objects+=("$build/$name.o")
  [[ "$build/$name.o" -nt "$source_tree/src/$name.cc" ]] && continue
  while (($(jobs -r | wc -l) >= jobs)); do wait -n; done
  g++ "${flags[@]}" "${packages[@]}" -c "$source_tree/src/$name.cc" -o "$build/$name.o" &
done
while (($(jobs -r | wc -l) > 0)); do wait -n; done
# shellcheck disable=SC2086 # pkg-config's words
g++ -o "$build/fraktaler-3" "${objects[@]}" $libs -lgmp -lpthread
echo "$build/fraktaler-3"
