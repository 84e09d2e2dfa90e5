// glint's NURBS tessellator against Mesa's libGLU (SGI's libnurbs) for
// trimmed patches: nurbs/nurbs_driver.c is built against each and run case
// by case. Where glint reproduces libnurbs' tessellation the two callback
// streams must agree primitive for primitive: the same types in the same
// order, the same vertices in the same order, positions to within the
// printed precision (1e-5, plus float rounding) and normals to 2e-4.

#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <GL/gl.h>
#include <gtest/gtest.h>

#include "support/shell.h"

namespace {

using DriverRun = glint::test::ShellRun;

DriverRun run_driver(const std::string& binary, const std::string& driver_case) {
  return glint::test::run_shell(binary + " " + driver_case);
}

struct Line {
  std::string kind;  // begin, n, v, end, error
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

class NurbsCompare : public testing::TestWithParam<const char*> {};

TEST_P(NurbsCompare, CallbackStreamMatchesMesa) {
  const DriverRun glint = run_driver(GLINT_NURBS_DRIVER_GLINT, GetParam());
  const DriverRun mesa = run_driver(GLINT_NURBS_DRIVER_MESA, GetParam());
  ASSERT_EQ(glint.status, 0);
  ASSERT_EQ(mesa.status, 0);
  const std::vector<Line> ours = parse(glint.output), theirs = parse(mesa.output);
  ASSERT_GT(primitive_count(theirs), 10) << "the Mesa driver printed too little to compare";
  EXPECT_EQ(primitive_count(ours), primitive_count(theirs));
  ASSERT_EQ(ours.size(), theirs.size()) << "callback counts differ";
  for (std::size_t i = 0; i < ours.size(); ++i) {
    const Line &a = ours[i], &b = theirs[i];
    ASSERT_EQ(a.kind, b.kind) << "line " << i + 1;
    ASSERT_EQ(a.values.size(), b.values.size()) << "line " << i + 1;
    const double tolerance = a.kind == "v" ? 2e-5 : a.kind == "n" ? 2e-4 : 0;
    for (std::size_t k = 0; k < a.values.size(); ++k)
      ASSERT_LE(std::fabs(a.values[k] - b.values[k]), tolerance)
          << "line " << i + 1 << " (" << a.kind << "), value " << k << ": glint " << a.values[k] << ", mesa "
          << b.values[k];
  }
}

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

// Holes: glint keeps libnurbs' grid and its fans along the outer rectangle
// but cuts the cells a hole crosses its own way (libnurbs' slicer is not
// reproduced), so the streams differ; the region kept must be Mesa's.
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
  // The first four primitives are the fans along the outer rectangle's sides, as in Mesa's stream.
  std::vector<GLenum> types;
  for (const Line& line : ours)
    if (line.kind == "begin") types.push_back(GLenum(line.values.at(0)));
  ASSERT_GE(types.size(), 5u);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(types[k], GLenum(GL_TRIANGLE_FAN));
}

// Expected areas: the unit square less a 0.3 square; less the triangle
// (0.3, 0.3) (0.5, 0.7) (0.7, 0.35); less the cubic Bézier arch over
// (0.25, 0.5) (0.25, 0.75) (0.75, 0.75) (0.75, 0.5), 0.5 x 0.25 x 3/5 above its
// chord, and for trim.c's loop also the triangle below the chord to (0.5, 0.25).
INSTANTIATE_TEST_SUITE_P(Holes, NurbsHoles,
                         testing::Values(std::pair{"hole", 1 - 0.09}, std::pair{"triangle_hole", 1 - 0.075},
                                         std::pair{"curve_hole", 1 - 0.075},
                                         std::pair{"trim", 1 - 0.075 - 0.0625}));

// The rectangle path: the domain's boundary as the only loop under each sampling method and on a
// rational patch, and a smaller rectangle inside the domain.
INSTANTIATE_TEST_SUITE_P(Rectangles, NurbsCompare,
                         testing::Values("outer", "inner_rectangle", "outer_domain_distance",
                                         "outer_parametric_error", "rational_outer"));

}  // namespace
