#!/usr/bin/env bash
# The Debian package on a clean Debian 12, as a new user would meet it:
#   sudo scripts/check-deb.sh [ROOT]          (ROOT: default /var/tmp/glint-deb-root)
# Builds the .deb as the README says (Release, prefix /usr, cpack -G DEB) in
# build/deb, makes a clean bookworm root with debootstrap (minbase) unless
# ROOT already holds one, installs the package there with
# `apt-get install ./glint_*.deb`, and inside it, with nothing of glint's
# trees in reach: `glint --version`, renders examples/showcase.json, builds
# a GLUT C program with `cc prog.c $(pkg-config --cflags --libs glint-gl)`
# and runs it (bitmap and stroke text, so GLUT's fonts are found), and
# renders through `import glint` in Debian's python3. Needs root and the
# network (deb.debian.org); about 10 minutes, so it is not part of the test
# suite. KEEP_ROOT=1 keeps ROOT afterwards (it is removed otherwise, when
# this script made it). MIRROR overrides the Debian mirror.
set -euo pipefail
root_dir=$(cd "$(dirname "$0")/.." && pwd)
target=${1:-/var/tmp/glint-deb-root}
mirror=${MIRROR:-http://deb.debian.org/debian}
build="$root_dir/build/deb"

say() { echo "check-deb: $*"; }
fail() {
  echo "check-deb: FAILED: $*" >&2
  exit 1
}
[[ $(id -u) == 0 ]] || fail "run as root (debootstrap and chroot need it)"
for tool in debootstrap cpack; do
  command -v "$tool" >/dev/null || fail "$tool is missing (apt-get install debootstrap cmake)"
done

say "building the package in $build"
cmake -S "$root_dir" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=/usr \
  -DGLINT_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" --parallel "${JOBS:-2}" >/dev/null
rm -f "$build"/glint_*.deb
(cd "$build" && cpack -G DEB >/dev/null)
deb=$(ls "$build"/glint_*.deb)
say "built $(basename "$deb"); it declares:"
dpkg-deb --field "$deb" Depends Recommends | sed 's/^/  /'

made_root=0
if [[ ! -x $target/usr/bin/apt-get ]]; then
  say "making a clean bookworm root in $target (debootstrap --variant=minbase)"
  nice -n 10 debootstrap --variant=minbase bookworm "$target" "$mirror" >"$target.debootstrap.log" 2>&1 ||
    fail "debootstrap failed; see $target.debootstrap.log"
  rm -f "$target.debootstrap.log"
  made_root=1
fi
cleanup() {
  umount "$target/proc" 2>/dev/null || true
  if [[ $made_root == 1 && ${KEEP_ROOT:-0} != 1 ]]; then rm -rf "$target"; fi
}
trap cleanup EXIT
mount -t proc proc "$target/proc"
cp /etc/resolv.conf "$target/etc/resolv.conf"
work=/root/check
rm -rf "${target:?}$work"
mkdir -p "$target$work"
cp "$deb" "$root_dir/examples/showcase.json" "$target$work/"

# A GLUT program that uses nothing but the installed package: a lit teapot,
# a bitmap and a stroke string (GLUT's fonts, read at run time).
cat >"$target$work/prog.c" <<'EOF'
#include <GL/glut.h>

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glPushMatrix();
  glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
  glutSolidTeapot(0.5);
  glPopMatrix();
  glDisable(GL_LIGHTING);
  glColor3f(1.0f, 1.0f, 0.0f);
  glRasterPos2f(-0.9f, 0.8f);
  for (const char* c = "glint"; *c; ++c) glutBitmapCharacter(GLUT_BITMAP_HELVETICA_12, *c);
  glPushMatrix();
  glTranslatef(-0.9f, -0.9f, 0.0f);
  glScalef(0.001f, 0.001f, 0.001f);
  for (const char* c = "deb"; *c; ++c) glutStrokeCharacter(GLUT_STROKE_ROMAN, *c);
  glPopMatrix();
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(160, 120);
  glutCreateWindow("check-deb");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
EOF

cat >"$target$work/inside.sh" <<'EOF'
set -euo pipefail
cd /root/check
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
echo "-- apt-get install ./glint_*.deb"
apt-get install -y -qq ./glint_*.deb >apt.log 2>&1 || { tail -30 apt.log; exit 1; }
grep -E '^(Setting up|Unpacking) glint ' apt.log || true
echo "-- glint --version"
glint --version
echo "-- glint render showcase.json"
glint render showcase.json -o showcase.png
echo "-- cc prog.c \$(pkg-config --cflags --libs glint-gl)"
pkg-config --cflags --libs glint-gl
cc prog.c -o prog $(pkg-config --cflags --libs glint-gl)
./prog
echo "-- python3 -c 'import glint'"
python3 - <<'PY'
import glint
image = glint.render("showcase.json", size=(64, 36))
counts = glint.mandelbrot(size=(32, 32), iterations=50)
print("glint from", glint.__file__, "->", image.shape, image.dtype, counts.shape, counts.dtype)
PY
for expected in showcase.png:960x540 frame-0000.png:160x120; do
  png=${expected%%:*}
  [[ $(od -An -tx1 -N8 "$png" | tr -d ' \n') == 89504e470d0a1a0a ]] || { echo "$png is not a PNG"; exit 1; }
  size=$(od -An -tu4 --endian=big -j16 -N4 "$png" | tr -d ' ')x$(od -An -tu4 --endian=big -j20 -N4 "$png" | tr -d ' ')
  [[ $size == "${expected#*:}" ]] || { echo "$png is $size, expected ${expected#*:}"; exit 1; }
  echo "$png: $size"
done
EOF
say "installing and using the package inside $target"
chroot "$target" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root bash "$work/inside.sh" ||
  fail "inside the clean root (see above)"
cp "$target$work/showcase.png" "$target$work/frame-0000.png" "${TMPDIR:-/tmp}/" 2>/dev/null || true
say "OK: installed on a clean Debian 12; glint, its pkg-config GLUT build and the Python module work" \
  "(pictures copied to ${TMPDIR:-/tmp}/showcase.png and frame-0000.png)"
