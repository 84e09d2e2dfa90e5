// glint's NURBS tessellator against Mesa's libGLU (SGI's libnurbs) for
// trimmed patches: nurbs/nurbs_driver.c is built against each and run case
// by case. Where glint reproduces libnurbs' tessellation the two callback
// streams must agree primitive for primitive: the same types in the same
// order, the same vertices in the same order, positions to within the
// printed precision (1e-5, plus float rounding) and normals to 2e-4.

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <GL/gl.h>
#include <GL/glu.h>
#include <gtest/gtest.h>

#include "support/shell.h"

namespace {

using DriverRun = glint::test::ShellRun;

DriverRun run_driver(const std::string& binary, const std::string& driver_case) {
  return glint::test::run_shell(binary + " " + driver_case);
}

struct Line {
  std::string kind;  // begin, t, c, n, v, end, error
  std::vector<double> values;
};

std::vector<Line> parse(const std::string& text) {
  std::vector<Line> out;
  std::istringstream in(text);
  for (std::string text_line; std::getline(in, text_line);) {
    std::istringstream words(text_line);
    Line line;
    words >> line.kind;
    for (double value; words >> value;) line.values.push_back(value);
    out.push_back(line);
  }
  return out;
}

int primitive_count(const std::vector<Line>& stream) {
  int count = 0;
  for (const Line& line : stream) count += line.kind == "begin" ? 1 : 0;
  return count;
}

// The two callback streams agree primitive for primitive, vertex for vertex.
void expect_same_stream(const std::vector<Line>& ours, const std::vector<Line>& theirs) {
  EXPECT_EQ(primitive_count(ours), primitive_count(theirs));
  ASSERT_EQ(ours.size(), theirs.size()) << "callback counts differ";
  for (std::size_t i = 0; i < ours.size(); ++i) {
    const Line &a = ours[i], &b = theirs[i];
    ASSERT_EQ(a.kind, b.kind) << "line " << i + 1;
    ASSERT_EQ(a.values.size(), b.values.size()) << "line " << i + 1;
    const double tolerance = a.kind == "v" || a.kind == "t" || a.kind == "c" ? 2e-5 : a.kind == "n" ? 2e-4 : 0;
    for (std::size_t k = 0; k < a.values.size(); ++k)
      ASSERT_LE(std::fabs(a.values[k] - b.values[k]), tolerance)
          << "line " << i + 1 << " (" << a.kind << "), value " << k << ": glint " << a.values[k] << ", mesa "
          << b.values[k];
  }
}

class NurbsCompare : public testing::TestWithParam<const char*> {};

TEST_P(NurbsCompare, CallbackStreamMatchesMesa) {
  const DriverRun glint = run_driver(GLINT_NURBS_DRIVER_GLINT, GetParam());
  const DriverRun mesa = run_driver(GLINT_NURBS_DRIVER_MESA, GetParam());
  ASSERT_EQ(glint.status, 0);
  ASSERT_EQ(mesa.status, 0);
  const std::vector<Line> ours = parse(glint.output), theirs = parse(mesa.output);
  ASSERT_GT(primitive_count(theirs), 10) << "the Mesa driver printed too little to compare";
  expect_same_stream(ours, theirs);
}

// GLU_OUTLINE_PATCH: libnurbs draws the trim curves (of an untrimmed surface,
// the border loop it trims it with), a line strip for each piece its
// monotonizer cuts them into; the streams must be Mesa's.
class NurbsOutlinePatch : public testing::TestWithParam<const char*> {};

TEST_P(NurbsOutlinePatch, CallbackStreamMatchesMesa) {
  const std::string driver_case = std::string(GetParam()) + " outline";
  const DriverRun glint = run_driver(GLINT_NURBS_DRIVER_GLINT, driver_case);
  const DriverRun mesa = run_driver(GLINT_NURBS_DRIVER_MESA, driver_case);
  ASSERT_EQ(glint.status, 0);
  ASSERT_EQ(mesa.status, 0);
  const std::vector<Line> ours = parse(glint.output), theirs = parse(mesa.output);
  ASSERT_GE(primitive_count(theirs), 4) << "the Mesa driver printed too little to compare";
  for (const Line& line : theirs) {
    if (line.kind != "begin") continue;
    ASSERT_EQ(GLenum(line.values.at(0)), GLenum(GL_LINE_STRIP));
  }
  expect_same_stream(ours, theirs);
}

INSTANTIATE_TEST_SUITE_P(PwlLoops, NurbsOutlinePatch,
                         testing::Values("outer", "inner_rectangle", "hole", "triangle_hole", "two_squares", "one_row",
                                         "shared_cut", "cut_through"));
// A gluNurbsCurve trim curve (GLU_MAP1_TRIM_2, or GLU_MAP1_TRIM_3's rational one) is sampled as
// libnurbs' arc tessellator samples it, so the outlines of loops with a NURBS curve are Mesa's too.
INSTANTIATE_TEST_SUITE_P(CurveLoops, NurbsOutlinePatch, testing::Values("curve_hole", "rational_curve_hole", "trim"));
// An untrimmed surface: libnurbs outlines the border loop it trims the domain with, split at the
// knots, each Bézier patch's four sides at that patch's side steps, under each sampling method, on a
// single patch and on surfaces of several spans (three each way, three in u or in v only, and two
// uneven ones in u by six in v, where the side each patch's outline starts from alternates).
INSTANTIATE_TEST_SUITE_P(Untrimmed, NurbsOutlinePatch,
                         testing::Values("untrimmed", "untrimmed_parametric_error", "untrimmed_domain_distance",
                                         "spans", "spans_parametric_error", "spans_u", "spans_v", "spans_uneven"));

// The (u, v) area the primitives cover: trim.c's hill spans x = 6 u - 3 and
// y = 6 v - 3, so the triangles' areas in (x, y) over 36. Strips, fans and
// quad strips are split into their triangles as GL splits them.
double covered_area(const std::vector<Line>& stream) {
  double area = 0;
  std::vector<std::array<double, 2>> points;
  GLenum type = 0;
  auto triangle = [&](std::size_t a, std::size_t b, std::size_t c) {
    const auto &p = points[a], &q = points[b], &r = points[c];
    area += std::fabs((q[0] - p[0]) * (r[1] - p[1]) - (r[0] - p[0]) * (q[1] - p[1])) / 2 / 36;
  };
  for (const Line& line : stream) {
    if (line.kind == "begin") {
      type = GLenum(line.values.at(0));
      points.clear();
    } else if (line.kind == "v") {
      points.push_back({line.values.at(0), line.values.at(1)});
    } else if (line.kind == "end") {
      const std::size_t n = points.size();
      if (type == GL_TRIANGLES)
        for (std::size_t k = 0; k + 2 < n; k += 3) triangle(k, k + 1, k + 2);
      if (type == GL_TRIANGLE_STRIP)
        for (std::size_t k = 0; k + 2 < n; ++k) triangle(k, k + 1, k + 2);
      if (type == GL_TRIANGLE_FAN)
        for (std::size_t k = 1; k + 1 < n; ++k) triangle(0, k, k + 1);
      if (type == GL_QUAD_STRIP)
        for (std::size_t k = 0; k + 3 < n; k += 2) {
          triangle(k, k + 1, k + 3);
          triangle(k, k + 3, k + 2);
        }
    }
  }
  return area;
}

// Holes: glint cuts the domain and grids the pieces as libnurbs does but
// triangulates the pieces that are not rectangles its own way (libnurbs'
// slicer is not reproduced), so the streams differ; the region kept must be
// Mesa's.
class NurbsHoles : public testing::TestWithParam<std::pair<const char*, double>> {};

TEST_P(NurbsHoles, KeepTheRegionMesaKeeps) {
  const auto [name, expected_area] = GetParam();
  const DriverRun glint = run_driver(GLINT_NURBS_DRIVER_GLINT, name);
  const DriverRun mesa = run_driver(GLINT_NURBS_DRIVER_MESA, name);
  ASSERT_EQ(glint.status, 0);
  ASSERT_EQ(mesa.status, 0);
  const std::vector<Line> ours = parse(glint.output), theirs = parse(mesa.output);
  ASSERT_GT(primitive_count(theirs), 10) << "the Mesa driver printed too little to compare";
  for (const Line& line : ours) EXPECT_NE(line.kind, "error");
  const double ours_area = covered_area(ours), theirs_area = covered_area(theirs);
  EXPECT_NEAR(theirs_area, expected_area, 2e-3);
  EXPECT_NEAR(ours_area, theirs_area, 1e-3);
  // The first four primitives are fans (the flat ones at the first cut, then a piece's), as in Mesa's stream.
  std::vector<GLenum> types;
  for (const Line& line : ours)
    if (line.kind == "begin") types.push_back(GLenum(line.values.at(0)));
  ASSERT_GE(types.size(), 5u);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(types[k], GLenum(GL_TRIANGLE_FAN));
}

// Expected areas: the unit square less a 0.3 square; less the triangle
// (0.3, 0.3) (0.5, 0.7) (0.7, 0.35); less the cubic Bézier arch over
// (0.25, 0.5) (0.25, 0.75) (0.75, 0.75) (0.75, 0.5), 0.5 x 0.25 x 3/5 above its
// chord, and for trim.c's loop also the triangle below the chord to (0.5, 0.25); less the
// triangle (0.3, 0.5) (0.7, 0.5) (0.5, 0.2) lying on grid lines.
INSTANTIATE_TEST_SUITE_P(Holes, NurbsHoles,
                         testing::Values(std::pair{"hole", 1 - 0.09}, std::pair{"triangle_hole", 1 - 0.075},
                                         std::pair{"curve_hole", 1 - 0.075},
                                         std::pair{"trim", 1 - 0.075 - 0.0625},
                                         std::pair{"grid_touching", 1 - 0.06}));

using Point = std::array<double, 3>;

// The triangles a stream draws, each as its three corners (strips, fans and
// quad strips split as GL splits them), flat ones included.
std::vector<std::array<Point, 3>> triangles(const std::vector<Line>& stream) {
  std::vector<std::array<Point, 3>> out;
  std::vector<Point> points;
  GLenum type = 0;
  for (const Line& line : stream) {
    if (line.kind == "begin") {
      type = GLenum(line.values.at(0));
      points.clear();
    } else if (line.kind == "v") {
      points.push_back({line.values.at(0), line.values.at(1), line.values.at(2)});
    } else if (line.kind == "end") {
      const std::size_t n = points.size();
      if (type == GL_TRIANGLES)
        for (std::size_t k = 0; k + 2 < n; k += 3) out.push_back({points[k], points[k + 1], points[k + 2]});
      if (type == GL_TRIANGLE_FAN)
        for (std::size_t k = 1; k + 1 < n; ++k) out.push_back({points[0], points[k], points[k + 1]});
      if (type == GL_QUAD_STRIP)
        for (std::size_t k = 0; k + 3 < n; k += 2) {
          out.push_back({points[k], points[k + 1], points[k + 3]});
          out.push_back({points[k], points[k + 3], points[k + 2]});
        }
    }
  }
  return out;
}

// Numbers the distinct vertices: points within the printed precision of one
// already seen take its number (a grid of cells twice the tolerance wide, so
// that the neighbouring cells hold every candidate).
class VertexIds {
 public:
  int id(const Point& p) {
    const std::array<long, 3> cell = cell_of(p);
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz) {
          const auto found = cells_.equal_range({cell[0] + dx, cell[1] + dy, cell[2] + dz});
          for (auto it = found.first; it != found.second; ++it) {
            const Point& q = points_[std::size_t(it->second)];
            if (std::fabs(p[0] - q[0]) <= tolerance && std::fabs(p[1] - q[1]) <= tolerance &&
                std::fabs(p[2] - q[2]) <= tolerance)
              return it->second;
          }
        }
    points_.push_back(p);
    cells_.insert({cell, int(points_.size() - 1)});
    return int(points_.size() - 1);
  }

 private:
  static constexpr double tolerance = 2e-5;
  static std::array<long, 3> cell_of(const Point& p) {
    return {std::lround(p[0] / (2 * tolerance)), std::lround(p[1] / (2 * tolerance)),
            std::lround(p[2] / (2 * tolerance))};
  }
  std::vector<Point> points_;
  std::multimap<std::array<long, 3>, int> cells_;
};

// Mesa's and glint's triangles as multisets of vertex numbers (order and
// winding left out): how many each stream has, and how many of Mesa's are
// glint's too.
struct SharedTriangles {
  int mesa = 0, glint = 0, shared = 0;
};

SharedTriangles shared_triangles(const std::vector<Line>& ours, const std::vector<Line>& theirs, VertexIds& ids) {
  auto counts = [&](const std::vector<Line>& stream) {
    std::map<std::array<int, 3>, int> count;
    for (const auto& t : triangles(stream)) {
      std::array<int, 3> key{ids.id(t[0]), ids.id(t[1]), ids.id(t[2])};
      std::sort(key.begin(), key.end());
      ++count[key];
    }
    return count;
  };
  const auto mesa_triangles = counts(theirs), glint_triangles = counts(ours);
  SharedTriangles result;
  for (const auto& [key, count] : mesa_triangles) {
    result.mesa += count;
    const auto found = glint_triangles.find(key);
    result.shared += std::min(count, found == glint_triangles.end() ? 0 : found->second);
  }
  for (const auto& [key, count] : glint_triangles) result.glint += count;
  return result;
}

// Rectangular holes: glint cuts the domain through the holes' sides as
// libnurbs does and gives each piece its own grid and sampled cut lines, and
// a piece whose side is several arcs (a hole's edge on a cut) libnurbs'
// monotone triangulation, so the two draw the same triangles (flat ones in
// (u, v) where a cut crosses an edge included); the order of the primitives
// differs.
class NurbsRectangleHoles : public testing::TestWithParam<std::pair<const char*, double>> {};

TEST_P(NurbsRectangleHoles, DrawMesasTriangles) {
  const auto [name, expected_area] = GetParam();
  const DriverRun glint = run_driver(GLINT_NURBS_DRIVER_GLINT, name);
  const DriverRun mesa = run_driver(GLINT_NURBS_DRIVER_MESA, name);
  ASSERT_EQ(glint.status, 0);
  ASSERT_EQ(mesa.status, 0);
  const std::vector<Line> ours = parse(glint.output), theirs = parse(mesa.output);
  ASSERT_GT(primitive_count(theirs), 10) << "the Mesa driver printed too little to compare";
  for (const Line& line : ours) EXPECT_NE(line.kind, "error");
  EXPECT_NEAR(covered_area(theirs), expected_area, 2e-3);
  EXPECT_NEAR(covered_area(ours), covered_area(theirs), 1e-4);

  VertexIds ids;
  const SharedTriangles match = shared_triangles(ours, theirs, ids);
  const int total = match.mesa, unmatched = match.mesa - match.shared;
  EXPECT_EQ(match.glint, total) << "triangle counts differ";
  EXPECT_EQ(unmatched, 0) << unmatched << " of Mesa's " << total << " triangles are not glint's";
}

// Expected areas: the domain (or trim.c's smaller rectangle) less the holes. thin_row's and
// thin_slab's pieces between the holes are thinner than a grid step, libnurbs' triangulateRect, which
// on a bilinear patch always takes the top and bottom as the long sides.
INSTANTIATE_TEST_SUITE_P(Holes, NurbsRectangleHoles,
                         testing::Values(std::pair{"hole", 1 - 0.09}, std::pair{"two_squares", 0.72 - 0.04 - 0.09},
                                         std::pair{"one_row", 1 - 0.08}, std::pair{"shared_cut", 1 - 0.12},
                                         std::pair{"cut_through", 1 - 0.06 - 0.08},
                                         std::pair{"thin_row", 1 - 0.12 - 0.116},
                                         std::pair{"thin_slab", 1 - 0.04 - 0.042},
                                         std::pair{"bilinear_thin_row", 1 - 0.12 - 0.116},
                                         std::pair{"bilinear_thin_slab", 1 - 0.04 - 0.042}));

// Holes of other shapes: glint cuts the domain where libnurbs' subdivider
// cuts it (u = const through each turning point of a hole in v), gives each
// piece libnurbs' grid over the piece's bounding box and its cut lines
// sampled as libnurbs samples them, adds the flat triangles where a cut
// crosses an edge, samples a NURBS trim curve as libnurbs does, and
// triangulates each piece as libnurbs' sampleMonoPoly does. So every vertex
// Mesa draws must be one of glint's (grid points, cut lines, crossings and
// curve samples), and the triangles the same, as many of each; the order of
// the primitives differs (trim.c's alone is Mesa's, compared line by line in
// NurbsCompare).
class NurbsPolygonHoles : public testing::TestWithParam<const char*> {};

TEST_P(NurbsPolygonHoles, DrawMesasVerticesAndTriangles) {
  const char* name = GetParam();
  const DriverRun glint = run_driver(GLINT_NURBS_DRIVER_GLINT, name);
  const DriverRun mesa = run_driver(GLINT_NURBS_DRIVER_MESA, name);
  ASSERT_EQ(glint.status, 0);
  ASSERT_EQ(mesa.status, 0);
  const std::vector<Line> ours = parse(glint.output), theirs = parse(mesa.output);
  ASSERT_GT(primitive_count(theirs), 10) << "the Mesa driver printed too little to compare";
  for (const Line& line : ours) EXPECT_NE(line.kind, "error");
  EXPECT_NEAR(covered_area(ours), covered_area(theirs), 1e-3);

  VertexIds ids;
  int glint_vertices = 0;
  for (const Line& line : ours)
    if (line.kind == "v")
      glint_vertices = std::max(glint_vertices, ids.id({line.values[0], line.values[1], line.values[2]}) + 1);
  int checked = 0, missing = 0;
  std::string first_missing;
  for (const Line& line : theirs) {
    if (line.kind != "v") continue;
    ++checked;
    if (ids.id({line.values[0], line.values[1], line.values[2]}) < glint_vertices) continue;
    if (missing++ == 0)
      first_missing =
          std::to_string(line.values[0]) + " " + std::to_string(line.values[1]) + " " + std::to_string(line.values[2]);
  }
  EXPECT_GT(checked, 500);
  EXPECT_EQ(missing, 0) << missing << " of Mesa's " << checked << " vertices are not glint's, the first at "
                        << first_missing;

  const SharedTriangles match = shared_triangles(ours, theirs, ids);
  EXPECT_EQ(match.glint, match.mesa) << "triangle counts differ";
  EXPECT_EQ(match.shared, match.mesa) << match.shared << " of Mesa's " << match.mesa << " triangles are glint's";
}

INSTANTIATE_TEST_SUITE_P(Holes, NurbsPolygonHoles,
                         testing::Values("triangle_hole", "grid_touching", "hole_shapes", "curve_hole",
                                         "rational_curve_hole", "trim", "wide_pieces", "thin_slab_triangles"));

// trim.c's patch (its outer rectangle and a hole of a NURBS curve and a pwl curve): Mesa's stream
// line by line, the pieces and their primitives in libnurbs' order.
INSTANTIATE_TEST_SUITE_P(PolygonHoles, NurbsCompare, testing::Values("trim"));

// The rectangle path: the domain's boundary as the only loop under each sampling method and on a
// rational patch, and a smaller rectangle inside the domain.
INSTANTIATE_TEST_SUITE_P(Rectangles, NurbsCompare,
                         testing::Values("outer", "inner_rectangle", "outer_domain_distance",
                                         "outer_parametric_error", "rational_outer"));

// Untrimmed patches: libnurbs trims them to the domain itself, its sides sampled at the side steps.
INSTANTIATE_TEST_SUITE_P(Untrimmed, NurbsCompare,
                         testing::Values("untrimmed", "untrimmed_parametric_error", "untrimmed outline_polygon"));

// Several knot spans (a 6 x 6 bicubic net, knots at thirds): libnurbs splits the surface at its knots
// and tessellates each Bézier patch with its own steps, untrimmed, inside the domain's boundary and
// inside a rectangle across the knot lines; untrimmed nets of three spans in u or in v only, and of
// two uneven spans in u by six in v.
INSTANTIATE_TEST_SUITE_P(Spans, NurbsCompare,
                         testing::Values("spans", "spans_parametric_error", "spans_outer", "spans_inner",
                                         "spans_inner outline_polygon", "spans_u", "spans_v", "spans_uneven"));

// GLU_OUTLINE_POLYGON: libnurbs tessellates as for GLU_FILL and in tessellator mode reports the same
// primitives (renderer mode only draws them as GL_LINE polygons), so the streams must be Mesa's.
INSTANTIATE_TEST_SUITE_P(OutlinePolygon, NurbsCompare,
                         testing::Values("outer outline_polygon", "inner_rectangle outline_polygon",
                                         "outer_parametric_error outline_polygon", "rational_outer outline_polygon"));

// Maps beside the vertex surface: texture coordinates (1 to 4 components; GL_MAP2_TEXTURE_COORD_4
// undivided), colours, colour indices and explicit normals, untrimmed, trimmed to the domain or to a
// rectangle, on the spans net, a texture map over a wider domain, two texture maps (glint keeps the
// first, as Mesa does here), and the _DATA callbacks: each vertex's texture coordinate, colour and
// normal before it, in that order, with Mesa's values.
INSTANTIATE_TEST_SUITE_P(Maps, NurbsCompare,
                         testing::Values("map_texture", "map_texture_trimmed", "map_texture_wide", "map_texture_3",
                                         "map_rational_texture", "map_color", "map_index", "map_normal",
                                         "map_spans_color", "map_texture_twice", "map_all_data"));

// A texture map with a knot inside the hill's span (u = 0.4): libnurbs splits the surface there, and
// takes the steps of the pieces from the wrong halves of its splits (halving the piece after the
// knot as far as it may), which glint does not reproduce. The streams differ, but in both every
// vertex's texture coordinate must be the map's at that vertex's (u, v), which the hill's x = 6 u - 3
// and y = 6 v - 3 give, and the primitives must cover the domain.
TEST(NurbsMapKnots, TextureCoordinatesFollowTheMapAcrossItsKnot) {
  const DriverRun glint = run_driver(GLINT_NURBS_DRIVER_GLINT, "map_texture_knots");
  const DriverRun mesa = run_driver(GLINT_NURBS_DRIVER_MESA, "map_texture_knots");
  ASSERT_EQ(glint.status, 0);
  ASSERT_EQ(mesa.status, 0);
  for (const std::vector<Line>& stream : {parse(glint.output), parse(mesa.output)}) {
    ASSERT_GE(primitive_count(stream), 1);  // glint's own tessellation: one GL_TRIANGLES
    EXPECT_NEAR(covered_area(stream), 1.0, 1e-4);
    int vertices = 0;
    for (std::size_t i = 0; i < stream.size(); ++i) {
      if (stream[i].kind != "v") continue;
      ++vertices;
      ASSERT_GE(i, 2u);
      ASSERT_EQ(stream[i - 2].kind, "t") << "line " << i - 1;
      ASSERT_EQ(stream[i - 1].kind, "n") << "line " << i;
      const double u = (stream[i].values[0] + 3) / 6, v = (stream[i].values[1] + 3) / 6;
      const double s = u <= 0.4 ? 3 * u / 0.4 : 3 - 2 * (u - 0.4) / 0.6;  // the map's s: 0, 3, 1 at u = 0, 0.4, 1
      EXPECT_NEAR(stream[i - 2].values[0], s, 1e-4) << "line " << i - 1;
      EXPECT_NEAR(stream[i - 2].values[1], v, 1e-4) << "line " << i - 1;
    }
    EXPECT_GT(vertices, 100);
  }
}

// A map of a type libnurbs does not know: GLU_NURBS_ERROR35, and nothing of the surface or curve drawn.
TEST(NurbsMapErrors, UnknownTypeReportsError35AndDrawsNothing) {
  for (const char* driver_case : {"map_unknown_type", "map_curve_unknown_type"}) {
    const DriverRun glint = run_driver(GLINT_NURBS_DRIVER_GLINT, driver_case);
    const DriverRun mesa = run_driver(GLINT_NURBS_DRIVER_MESA, driver_case);
    ASSERT_EQ(glint.status, 0);
    ASSERT_EQ(mesa.status, 0);
    const std::vector<Line> theirs = parse(mesa.output);
    ASSERT_EQ(theirs.size(), 1u) << driver_case;
    ASSERT_EQ(theirs[0].kind, "error");
    ASSERT_EQ(GLenum(theirs[0].values.at(0)), GLenum(GLU_NURBS_ERROR35));
    expect_same_stream(parse(glint.output), theirs);
  }
}

// A curve with colour, texture and normal maps. glint samples curves at other parameters than
// libnurbs (its own curve steps), so the streams differ in length; each vertex must still carry
// libnurbs' callbacks in its order (texture coordinate, colour, normal, vertex), the ends must be
// Mesa's, and every vertex's values the maps' at its parameter, which the linear colour map gives.
TEST(NurbsCurveMaps, EachVertexCarriesTheMapsValues) {
  const DriverRun glint = run_driver(GLINT_NURBS_DRIVER_GLINT, "map_curve");
  const DriverRun mesa = run_driver(GLINT_NURBS_DRIVER_MESA, "map_curve");
  ASSERT_EQ(glint.status, 0);
  ASSERT_EQ(mesa.status, 0);
  const std::vector<Line> ours = parse(glint.output), theirs = parse(mesa.output);
  ASSERT_GE(theirs.size(), 4u * 10 + 2) << "the Mesa driver printed too little to compare";
  ASSERT_EQ(ours.front().kind, "begin");
  ASSERT_EQ(ours.back().kind, "end");
  ASSERT_EQ((ours.size() - 2) % 4, 0u);
  const std::vector<Line> first(theirs.begin(), theirs.begin() + 5), last(theirs.end() - 5, theirs.end());
  expect_same_stream(std::vector<Line>(ours.begin(), ours.begin() + 5), first);
  expect_same_stream(std::vector<Line>(ours.end() - 5, ours.end()), last);
  const std::array<const char*, 4> order{"t", "c", "n", "v"};
  for (std::size_t i = 1; i + 1 < ours.size(); i += 4) {
    for (std::size_t k = 0; k < 4; ++k) ASSERT_EQ(ours[i + k].kind, order[k]) << "line " << i + k + 1;
    const double t = 1 - ours[i + 1].values[0];  // the colour map runs from red (t = 0) to (0, 0.5, 1, 0.25)
    const double s = 1 - t;
    const std::array<double, 2> texcoord{2 * s * t * 4 + t * t * 1, 2 * s * t * 1 + t * t * 3};
    const std::array<double, 4> color{s, 0.5 * t, t, s + 0.25 * t};
    const std::array<double, 3> normal{t, 0, s};
    const std::array<double, 3> vertex{-3 * s * s * s - 3 * s * s * t + 3 * s * t * t + 3 * t * t * t,
                                       -3 * s * s * s + 9 * s * s * t - 9 * s * t * t + 3 * t * t * t,
                                       6 * s * s * t - 6 * s * t * t};
    for (std::size_t k = 0; k < 2; ++k) EXPECT_NEAR(ours[i].values[k], texcoord[k], 3e-5) << "line " << i + 1;
    for (std::size_t k = 0; k < 4; ++k) EXPECT_NEAR(ours[i + 1].values[k], color[k], 3e-5) << "line " << i + 2;
    for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(ours[i + 2].values[k], normal[k], 2e-4) << "line " << i + 3;
    for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(ours[i + 3].values[k], vertex[k], 1e-4) << "line " << i + 4;
  }
}

}  // namespace
