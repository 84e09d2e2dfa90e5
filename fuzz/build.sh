#!/bin/sh
# Builds the fuzz targets with clang's libFuzzer, AddressSanitizer and
# UndefinedBehaviorSanitizer, and seeds their corpora (fuzz/README.md):
#   obj_mtl_fuzzer: the OBJ and MTL readers, seeded from ../shared/models;
#   scene_fuzzer: the scene loader, prepare and draw, seeded from examples/
#   and the golden scenes, with a folder of small model and texture files.
#   fuzz/build.sh [BUILD_DIR]            (default build/fuzz)
#   BUILD_DIR/obj_mtl_fuzzer -max_total_time=600 -max_len=65536 BUILD_DIR/corpus
#   FUZZ_SCENE_DIR=BUILD_DIR/scene-files BUILD_DIR/scene_fuzzer -max_total_time=600 -max_len=65536 \
#     -jobs=1 BUILD_DIR/scene-corpus
# It is not part of the CMake build or the ctest run.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$root/build/fuzz}
mkdir -p "$out/corpus" "$out/scene-corpus" "$out/scene-files"
cxx=${CXX:-clang++-14}
sanitize="-fsanitize=address,undefined -fno-sanitize-recover=undefined"
$cxx -std=c++20 -O1 -g -fno-omit-frame-pointer -fopenmp \
  -fsanitize=fuzzer $sanitize \
  -I"$root/include" -I"$root/src/io" \
  "$root/fuzz/obj_mtl_fuzzer.cpp" \
  "$root/src/io/obj_chunk.cpp" "$root/src/io/obj_reader.cpp" "$root/src/io/mtl_reader.cpp" \
  "$root/src/io/obj_mesh.cpp" "$root/src/io/triangulate.cpp" \
  "$root/src/core/parallel.cpp" "$root/src/core/file.cpp" \
  -o "$out/obj_mtl_fuzzer"
models="$root/../shared/models"
if [ -d "$models" ]; then
  find "$models" -type f \( -name '*.obj' -o -name '*.mtl' \) -size -100k | while read -r f; do
    cp "$f" "$out/corpus/$(echo "$f" | sed 's|.*/models/||; s|/|_|g')"
  done
fi
echo "built $out/obj_mtl_fuzzer; corpus: $out/corpus ($(ls "$out/corpus" | wc -l) seeds)"

# The scene path needs most of the library: built by CMake with the same
# compiler, instrumented for the fuzzer (fuzzer-no-link), then linked here.
# clang cannot compile the Mandelbrot kernels' inline assembly under ASan
# (escape_simd.cpp), and the scene path does not use them: the scene module
# and the fractal files it needs (terrains, planets and what they call) are
# built object by object into one archive.
cmake -S "$root" -B "$out/lib" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$cxx" \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer-no-link $sanitize" \
  -DGLINT_BUILD_TESTS=OFF >/dev/null
jobs=${FUZZ_JOBS:-2}
cmake --build "$out/lib" --parallel "$jobs" --target glint_core glint_color glint_geometry glint_io glint_render
fractal="terrain terrain_mesh planet noise noise_simd fft random portable_math"
objects=$(ninja -C "$out/lib" -t targets all | sed -n 's#^\(src/scene/CMakeFiles/[^:]*\.cpp\.o\):.*#\1#p')
for name in $fractal; do objects="$objects src/fractal/CMakeFiles/glint_fractal.dir/$name.cpp.o"; done
ninja -C "$out/lib" -j "$jobs" $objects
rm -f "$out/lib/libscene_fuzz_deps.a"
(cd "$out/lib" && ar rcs libscene_fuzz_deps.a $objects)
libs="$out/lib/libscene_fuzz_deps.a"
for module in io render geometry color core; do
  libs="$libs $out/lib/src/$module/libglint_$module.a"
done
$cxx -std=c++20 -O1 -g -fno-omit-frame-pointer -fopenmp -fsanitize=fuzzer $sanitize -I"$root/include" \
  "$root/fuzz/scene_fuzzer.cpp" $libs \
  $(pkg-config --libs libpng libjpeg mpfr libhwy) -lassimp -o "$out/scene_fuzzer"
find "$root/examples" "$root/tests/golden" "$root/tests/golden-geometry" -name '*.json' | while read -r f; do
  cp "$f" "$out/scene-corpus/$(echo "$f" | sed "s|$root/||; s|/|_|g")"
done
mkdir -p "$out/scene-files/textures"
cp "$root/examples/models/house.obj" "$root/examples/models/house.mtl" "$root/examples/models/tiles.ppm" \
  "$out/scene-files/"
cp "$root/tests/golden/textures/checker.png" "$root/tests/golden/textures/checker.jpg" "$out/scene-files/textures/"
echo "built $out/scene_fuzzer; corpus: $out/scene-corpus ($(ls "$out/scene-corpus" | wc -l) seeds), files: $out/scene-files"
