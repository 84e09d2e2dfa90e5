#pragma once
// SGI's libnurbs (Mesa's libGLU) tessellation of a Bézier patch trimmed by
// one axis-aligned rectangle: the grid libnurbs' path-length sampling puts
// inside the rectangle, triangle fans joining each side of the rectangle to
// the nearest grid line, and the grid between as quad strips, in the order and
// vertex order the GLU_NURBS_TESSELLATOR callbacks report them.

#include <optional>
#include <span>

#include <glint/geometry/mesh.h>
#include <glint/geometry/nurbs.h>

namespace glint::glu {

// The patch as libnurbs tessellates it, or nothing where the case is not
// this one (several knot spans, other loops, other sampling methods, a grid
// of fewer than one interior line each way): those keep glint's own trimming.
std::optional<geometry::Mesh> tessellate_rectangle_trim(const geometry::NurbsSurface& surface,
                                                        const geometry::Sampling& sampling,
                                                        std::span<const geometry::TrimLoop> loops);

}  // namespace glint::glu
