#pragma once
// SGI's libnurbs (Mesa's libGLU) tessellation of a trimmed Bézier patch,
// for the loops it covers: an axis-aligned counter-clockwise rectangle,
// alone or with holes inside it. libnurbs samples the rectangle with a grid
// at the steps its sampling method gives, joins each side of the rectangle
// to the nearest grid line with triangle fans, and covers the grid between
// with quad strips; this reproduces those primitives in the order and
// vertex order the GLU_NURBS_TESSELLATOR callbacks report them (checked
// against Mesa's libGLU at test time, tests/gl/nurbs_compare_test.cpp).
// Holes (apart from each other, inside the rectangle): libnurbs first cuts
// the domain along u = const at every turn of a hole in v (a rectangular
// hole's sides), each cut through an edge adding the flat triangle libnurbs
// reports there, and each piece between the cuts gets its own grid over its
// bounding box, its cut sides sampled at the v step; a rectangle of four
// arcs is triangulated as above, any other piece as libnurbs' slicer does it
// (sampleMonoPoly, glu_nurbs_mono.h), so the triangles are libnurbs', in
// another order but for trim.c's patch. NURBS trim curves, rational ones
// too, are sampled as libnurbs samples them (trim_curve_like_libnurbs).
// Where that is not done (holes that touch, a slab libnurbs would also cut
// in v), rectangular holes keep a cutting of their own and other holes one
// grid over the rectangle, the cells the holes cross cut by GLU's polygon
// tessellator. An untrimmed patch is trimmed to its
// domain by libnurbs' own loop, and a surface of several knot spans is split
// at its knots into Bézier patches, each tessellated with its own steps.

#include <optional>
#include <span>
#include <vector>

#include <glm/vec2.hpp>

#include <glint/geometry/mesh.h>
#include <glint/geometry/nurbs.h>

namespace glint::glu {

// The patch tessellated as above, or nothing where the case is not covered
// (several knot spans, loops of another shape, a hole reaching the fans
// along the sides, rectangular holes that overlap, a piece without an
// interior grid line one way whose side runs along a hole's edge, other
// holes over a grid of no interior line one way, a control net that crosses
// infinity, a step under the minimum below which libnurbs halves the
// patch): those keep glint's own tessellation (geometry::tessellate). A
// rectangle thinner than one grid step takes libnurbs' triangulateRect. An
// untrimmed patch (no loops) is libnurbs' too: it trims it to the domain by
// a loop whose sides it samples at its side steps; not under
// GLU_DOMAIN_DISTANCE, where libnurbs meshes the whole patch instead.
std::optional<geometry::Mesh> tessellate_like_libnurbs(const geometry::NurbsSurface& surface,
                                                       const geometry::Sampling& sampling,
                                                       std::span<const geometry::TrimLoop> loops);

// A NURBS trimming curve (GLU_MAP1_TRIM_2 or _3, order 3 or more) sampled as
// libnurbs samples it on this surface: each Bézier arc of the curve at equal
// steps of its parameter, their count from the arc's extent in (u, v), its
// largest speed and the surface's smallest interior step (Quilt::findRates),
// evaluated in float; nothing for other curves, or where the surface's
// steps are not libnurbs' (the net crosses infinity, a step under the
// minimum).
std::optional<std::vector<glm::dvec2>> trim_curve_like_libnurbs(const geometry::NurbsSurface& surface,
                                                                const geometry::Sampling& sampling,
                                                                const geometry::NurbsCurve& curve);

// One trimming loop as the trim curves (gluPwlCurve, gluNurbsCurve) that
// made it, each as its points in (u, v).
using TrimCurves = std::vector<std::vector<glm::dvec2>>;

// GLU_OUTLINE_PATCH as libnurbs draws a trimmed patch: the trim curves
// only, each cut where it turns in u or in v (its monotonizer: a change of
// direction, to or from none included, starts a new piece), and every
// piece a line strip from its last point to its first, the pieces of a
// curve from its last to its first, loops and curves in the order given.
// Nothing where a loop has no curves.
std::optional<geometry::Mesh> outline_like_libnurbs(const geometry::NurbsSurface& surface,
                                                    std::span<const TrimCurves> loops);

// GLU_OUTLINE_PATCH as libnurbs draws an untrimmed surface: each Bézier
// patch's border (makeBorderTrim's loop around the domain, split at the
// knots), its four sides sampled at the patch's side steps, each a line
// strip from its last point to its first, following the loop backwards from
// the side libnurbs' last split in v left at the head of its bin (the right
// side where that split ran along the patch's top edge, else the left), the
// patches in the reverse order. Nothing where the
// steps are not libnurbs' (the net crosses infinity, a step under the
// minimum).
std::optional<geometry::Mesh> outline_untrimmed_like_libnurbs(const geometry::NurbsSurface& surface,
                                                              const geometry::Sampling& sampling);

}  // namespace glint::glu
