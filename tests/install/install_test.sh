#!/usr/bin/env bash
# install_test.sh BUILD_DIR SOURCE_DIR GENERATOR CXX_COMPILER C_COMPILER [EXTRA_FLAGS]
# Installs BUILD_DIR into a fresh prefix outside both trees, then uses only
# that prefix: a CMake project (a copy of consumer/) finds glint with
# find_package and links glint::gl and glint::glint; a C GLUT program builds
# with pkg-config glint-gl and runs under the installed `glint run`.
# EXTRA_FLAGS (the sanitizers, for a sanitizer build) go to every compile and link.
set -euo pipefail
build=$(cd "$1" && pwd)
source=$(cd "$2" && pwd)
generator=$3
cxx=$4
cc=$5
extra_flags=${6:-}

work=$(mktemp -d "${TMPDIR:-/tmp}/glint-install-test.XXXXXX")
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix

fail() {
  echo "install_test: $*" >&2
  exit 1
}

# WIDTHxHEIGHT of a PNG file, from its IHDR chunk; fails unless it is a PNG.
png_size() {
  [[ $(od -An -tx1 -N8 "$1" | tr -d ' \n') == 89504e470d0a1a0a ]] || fail "$1: not a PNG file"
  local width height
  width=$(od -An -tu4 --endian=big -j16 -N4 "$1" | tr -d ' ')
  height=$(od -An -tu4 --endian=big -j20 -N4 "$1" | tr -d ' ')
  echo "${width}x${height}"
}

expect_png() {
  [[ -f $1 ]] || fail "$1 was not written"
  local size
  size=$(png_size "$1")
  [[ $size == "$2" ]] || fail "$1 is $size, expected $2"
}

# Nothing below may reach the build or source tree through the environment.
unset CMAKE_PREFIX_PATH PKG_CONFIG_PATH CPATH LIBRARY_PATH LD_LIBRARY_PATH GLINT_DATA_DIR
path=""
IFS=: read -ra entries <<<"$PATH"
for entry in "${entries[@]}"; do
  [[ $entry == "$build"* || $entry == "$source"* ]] || path+=${path:+:}$entry
done
export PATH=$path

cmake --install "$build" --prefix "$prefix" >/dev/null

[[ -x $prefix/bin/glint ]] || fail "bin/glint is not installed"
for header in include/glint/core/result.h include/glint/glut/headless.h include/glint/gl/GL/gl.h \
              include/glint/gl/GL/glu.h include/glint/gl/GL/glut.h; do
  [[ -f $prefix/$header ]] || fail "$header is not installed"
done
[[ ! -e $prefix/include/GL ]] || fail "include/GL is installed, where it would shadow the system's OpenGL headers"

# The Python package, when the build has it, inside the prefix (component python).
if grep -q '^GLINT_BUILD_PYTHON:BOOL=ON' "$build/CMakeCache.txt"; then
  python_dir=$(sed -n 's/^GLINT_PYTHON_INSTALL_DIR:[A-Z]*=//p' "$build/CMakeCache.txt")
  [[ $python_dir == /* ]] || python_dir=$prefix/$python_dir
  [[ -f $python_dir/glint/__init__.py ]] && ls "$python_dir"/glint/_glint*.so >/dev/null 2>&1 ||
    fail "the Python package is not installed in $python_dir/glint"
fi

gl_pc=$(find "$prefix" -name glint-gl.pc -print -quit)
config=$(find "$prefix" -name glintConfig.cmake -print -quit)
[[ -n $gl_pc && -n $config ]] || fail "glint-gl.pc or glintConfig.cmake is not installed"
pkgconfig_dir=$(dirname "$gl_pc")
cmake_dir=$(dirname "$config")
[[ -f $pkgconfig_dir/glint.pc ]] || fail "glint.pc is not installed"
[[ -f $cmake_dir/glintConfigVersion.cmake && -f $cmake_dir/glintTargets.cmake ]] ||
  fail "the CMake package is incomplete in $cmake_dir"
for file in "$pkgconfig_dir"/glint*.pc "$cmake_dir"/*.cmake; do
  for tree in "$build" "$source"; do
    ! grep -qF "$tree" "$file" || fail "$file names $tree: $(grep -F "$tree" "$file" | head -1)"
  done
done

# The CMake package, from a copy of the consumer outside the source tree.
cp -r "$source/tests/install/consumer" "$work/consumer"
cmake -S "$work/consumer" -B "$work/consumer-build" -G "$generator" -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF \
  -DCMAKE_CXX_FLAGS="$extra_flags" -DCMAKE_EXE_LINKER_FLAGS="$extra_flags" >"$work/configure.log" ||
  { cat "$work/configure.log"; fail "the consumer does not configure"; }
found=$(sed -n 's/^glint_DIR:PATH=//p' "$work/consumer-build/CMakeCache.txt")
[[ $found == "$cmake_dir" ]] || fail "find_package found glint in $found, not in $cmake_dir"
cmake --build "$work/consumer-build" -j2 >"$work/build.log" || { cat "$work/build.log"; fail "the consumer does not build"; }
mkdir "$work/consumer-out"
(cd "$work" && "$work/consumer-build/consumer" "$work/consumer-out") || fail "the consumer failed"
expect_png "$work/consumer-out/scene.png" 80x60
expect_png "$work/consumer-out/frame-0000.png" 64x48

# pkg-config glint-gl against the prefix only, and the installed `glint run`.
export PKG_CONFIG_PATH=$pkgconfig_dir
gl_flags=$(pkg-config --cflags --libs glint-gl) || fail "pkg-config cannot read glint-gl.pc"
[[ $gl_flags != *"$build"* && $gl_flags != *"$source"* ]] || fail "pkg-config glint-gl names a build path: $gl_flags"
cd "$work/consumer"
# shellcheck disable=SC2086  # the flags are words
"$cc" $extra_flags spin.c -o spin $gl_flags || fail "spin.c does not build with pkg-config glint-gl"
"$prefix/bin/glint" run ./spin --frames 3 -o "$work/spin-out" >/dev/null || fail "glint run ./spin failed"
for frame in 0000 0001 0002; do
  expect_png "$work/spin-out/frame-$frame.png" 40x30
done
cmp -s "$work/spin-out/frame-0000.png" "$work/spin-out/frame-0001.png" && fail "spin's frames do not change"

# GLUT's fonts are installed with the prefix, and the installed `glint run`
# tells the programs it runs to look there (GLINT_DATA_DIR), wherever the
# prefix is: spin's bitmap text above came from them.
ls "$prefix"/share/glint/fonts/*.pcf.gz >/dev/null 2>&1 || fail "GLUT's fonts are not installed in share/glint/fonts"
"$prefix/bin/glint" run /bin/sh -o "$work/env-out" -- -c 'printf %s "$GLINT_DATA_DIR" >"$0"' "$work/data-dir" \
  >/dev/null 2>&1 || true
[[ $(cat "$work/data-dir" 2>/dev/null) == "$prefix/share/glint" ]] ||
  fail "glint run hands its programs GLINT_DATA_DIR='$(cat "$work/data-dir" 2>/dev/null)', not $prefix/share/glint"
echo "install_test: installed into $prefix; the CMake consumer and the pkg-config GLUT program ran"
