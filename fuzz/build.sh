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
# The scene target's library is built by CMake with the same compiler,
# instrumented for the fuzzer (fuzzer-no-link), then linked into it. The scene module
# needs no escape-time code (whose SIMD kernels clang cannot compile under
# ASan), so its targets are all that is built.
cmake -S "$root" -B "$out/lib" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$cxx" \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer-no-link $sanitize" \
  -DGLINT_BUILD_TESTS=OFF >/dev/null
jobs=${FUZZ_JOBS:-2}
scene_modules="scene terrain render io geometry color core"
targets=""
libs=""
for module in $scene_modules; do
  targets="$targets glint_$module"
  libs="$libs $out/lib/src/$module/libglint_$module.a"
done
cmake --build "$out/lib" --parallel "$jobs" --target $targets
$cxx -std=c++20 -O1 -g -fno-omit-frame-pointer -pthread -fsanitize=fuzzer $sanitize \
  -I"$root/include" -I"$root/src/io" "$root/fuzz/obj_mtl_fuzzer.cpp" \
  "$root/src/io/obj_chunk.cpp" "$root/src/io/obj_reader.cpp" "$root/src/io/mtl_reader.cpp" \
  "$root/src/io/obj_mesh.cpp" "$root/src/io/triangulate.cpp" "$root/src/io/model.cpp" "$root"/src/core/*.cpp \
  "$root/src/geometry/mesh.cpp" "$root/src/geometry/normals.cpp" \
  $(pkg-config --cflags --libs libpng libjpeg) -lassimp -o "$out/obj_mtl_fuzzer"
models="$root/../shared/models"
if [ -d "$models" ]; then
  find "$models" -type f \( -name '*.obj' -o -name '*.mtl' \) -size -100k | while read -r f; do
    cp "$f" "$out/corpus/$(echo "$f" | sed 's|.*/models/||; s|/|_|g')"
  done
fi
echo "built $out/obj_mtl_fuzzer; corpus: $out/corpus ($(ls "$out/corpus" | wc -l) seeds)"

$cxx -std=c++20 -O1 -g -fno-omit-frame-pointer -pthread -fsanitize=fuzzer $sanitize -I"$root/include" \
  "$root/fuzz/scene_fuzzer.cpp" $libs \
  $(pkg-config --libs libpng libjpeg libhwy) -lassimp -o "$out/scene_fuzzer"
find "$root/examples" "$root/tests/golden" -name '*.json' | while read -r f; do
  cp "$f" "$out/scene-corpus/$(echo "$f" | sed "s|$root/||; s|/|_|g")"
done
mkdir -p "$out/scene-files/textures"
cp "$root/examples/models/house.obj" "$root/examples/models/house.mtl" "$root/examples/models/tiles.ppm" \
  "$out/scene-files/"
cp "$root/tests/golden/scene/textures/checker.png" "$root/tests/golden/scene/textures/checker.jpg" "$out/scene-files/textures/"
echo "built $out/scene_fuzzer; corpus: $out/scene-corpus ($(ls "$out/scene-corpus" | wc -l) seeds), files: $out/scene-files"
