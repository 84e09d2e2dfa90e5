#pragma once
// SGI's libnurbs (Mesa's libGLU) tessellation of a trimmed Bézier patch,
// for the loops it covers: an axis-aligned counter-clockwise rectangle,
// alone or with holes inside its grid. libnurbs samples the rectangle with
// a grid at the steps its sampling method gives, joins each side of the
// rectangle to the nearest grid line with triangle fans, and covers the grid
// between with quad strips; this reproduces those primitives in the order
// and vertex order the GLU_NURBS_TESSELLATOR callbacks report them (checked
// against Mesa's libGLU at test time, tests/gl/nurbs_compare_test.cpp).
// Holes are not libnurbs' way: its slicer splits the patch at the loops'
// turning points and triangulates the pieces as monotone polygons; here the
// grid cells a hole crosses are cut by GLU's polygon tessellator instead.

#include <optional>
#include <span>

#include <glint/geometry/mesh.h>
#include <glint/geometry/nurbs.h>

namespace glint::glu {

// The patch tessellated as above, or nothing where the case is not covered
// (several knot spans, loops of another shape, a hole reaching the fans
// along the sides, a grid of no interior line one way, a control net that
// crosses infinity): those keep glint's own trimming (geometry::tessellate).
std::optional<geometry::Mesh> tessellate_like_libnurbs(const geometry::NurbsSurface& surface,
                                                       const geometry::Sampling& sampling,
                                                       std::span<const geometry::TrimLoop> loops);

}  // namespace glint::glu
