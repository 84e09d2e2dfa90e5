#pragma once
// SGI's libnurbs (Mesa's libGLU) triangulation of one trimmed piece that is
// not a rectangle, against the piece's own grid: its slicer's sampleMonoPoly
// (nurbtess/sampleMonoPoly.cc and sampleComp*.cc). The piece is monotone in v;
// libnurbs walks its left and right chains down the grid, keeps the grid
// points inside as blocks of whole cells, and joins the chains to the blocks'
// ends with monotone triangulations (reflex chains) one grid step at a time,
// in float as libnurbs computes it. Reproduced here from the algorithm, so
// that a piece gives libnurbs' triangles; the paths this does not cover
// (sampleMonoPoly's for a grid of two lines, and the partition of a
// polygon with several interior cusps in u) report nothing, and the caller
// keeps its own triangulation.

#include <optional>
#include <span>
#include <vector>

#include <glm/vec2.hpp>

namespace glint::glu {

struct MonoPieceTriangulation {
  // The triangle fans in libnurbs' order (evalStream), each its vertices in (u, v).
  std::vector<std::vector<glm::vec2>> fans;
  // The whole cells as evalRBArray reports them: per row of cells, top row first, the index of
  // the lower grid line (the row lies between it and the next line up) and the first and last
  // grid point along u.
  struct Row {
    int lower_line, first_point, last_point;
  };
  std::vector<Row> rows;
};

// One line of libnurbs' polygon: the points of a straight arc kept whole
// (arcToMultDLines keeps an arc whose ends and second point are collinear as
// one line), else two points.
using MonoLine = std::vector<glm::vec2>;

// The piece (its lines counter-clockwise, each ending where the next starts)
// on the grid whose lines are us and vs (ascending, the outer ones on the
// piece's bounding box), on a surface of order 2 along u (u_linear) or v or
// neither, or nothing where the case is not covered. As libnurbs' slice_new
// chooses, a grid of two lines along u is one monotone triangulation of the
// whole piece (monoTriangulationFunBackend) on a surface not linear either
// way, or of two lines either way on one linear in u.
std::optional<MonoPieceTriangulation> sample_mono_poly(std::span<const MonoLine> piece, std::span<const float> us,
                                                       std::span<const float> vs, bool u_linear, bool v_linear);

}  // namespace glint::glu
