#pragma once
// The Utah teapot: Martin Newell's 32 bicubic Bézier patches (public-domain
// data, with the bottom freeglut adds), sized and placed as freeglut 3's
// glutSolidTeapot / glutWireTeapot draw it, and evaluated with glint's own
// Bézier code (bezier.h).

#include <array>
#include <span>
#include <vector>

#include <glint/geometry/bezier.h>
#include <glint/geometry/glut_shapes.h>
#include <glint/geometry/mesh.h>

namespace glint::geometry {

// The 32 patches in freeglut's order and placement for glutSolidTeapot(size):
// each (x, y, z) of Newell's data becomes (x, z − 1.575, −y) · size / 2, so the
// teapot stands upright along +y with its spout towards +x.
std::vector<BezierPatch<3>> teapot_patches(double size = 1.0);

// glutSolidTeapot (8 × 8 samples per patch, GL_TRIANGLES, with texture
// coordinates) or glutWireTeapot (10 × 10 samples, GL_LINE_STRIPs).
Mesh glut_teapot(double size, GlutStyle style);

// freeglut's teaset in general (fg_teapot.c's fghTeaset): bicubic patches
// of 16 indices into `points` (x, y, z with z up), each point placed as
// (x, z − z_offset, −y) · scale / 2; with `turn_and_mirror` the first six
// patches are repeated in the four quadrants and the others mirrored across
// z = 0, as the teapot's and teacup's are.
std::vector<BezierPatch<3>> teaset_patches(std::span<const std::array<float, 3>> points,
                                           std::span<const std::array<int, 16>> patch_indices, bool turn_and_mirror,
                                           float z_offset, float scale);
// The patches sampled as glut_teapot samples them; `pole_signs[p]`, where
// not 0, replaces the normals of patch p's u = 0 row with (0, ±1, 0).
Mesh glut_teaset_mesh(const std::vector<BezierPatch<3>>& patches, GlutStyle style, std::span<const int> pole_signs = {});

}  // namespace glint::geometry
