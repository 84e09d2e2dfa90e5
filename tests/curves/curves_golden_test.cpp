// The course's square C0, C1, C2 as golden CSV and SVG files
// (examples/curves/course-square-c*.{csv,svg}), checked two ways: against a
// construction from first principles on an integer lattice, and byte for
// byte against what glint writes now.

#include <gtest/gtest.h>

#include <cmath>

#include <glint/core/file.h>
#include <glint/curves/curve_io.h>
#include <glint/curves/generator_curve.h>

#include "support/image_compare.h"

namespace glint::curves {
namespace {

using Lattice = std::vector<std::pair<long, long>>;

// The square-bump rule written directly: a side of length 3^k along (dx, dy)
// becomes five sides of 3^(k-1): ahead, turn right (out of a counter-clockwise
// square), ahead, turn left, ahead, turn left, ahead, turn right, ahead.
void bump_side(long x, long y, long dx, long dy, int level, Lattice& out) {
  if (level == 0) {
    out.emplace_back(x + dx, y + dy);
    return;
  }
  const long ax = dx / 3, ay = dy / 3;  // a third, ahead
  const long rx = ay, ry = -ax;         // a third, to the right
  const long steps[5][2] = {{ax, ay}, {rx, ry}, {ax, ay}, {-rx, -ry}, {ax, ay}};
  for (const auto& step : steps) {
    bump_side(x, y, step[0], step[1], level - 1, out);
    x += step[0];
    y += step[1];
  }
}

std::vector<glm::dvec2> course_square(int generation) {
  long side = 1;
  for (int i = 0; i < generation; ++i) side *= 3;
  Lattice lattice{{0, 0}};
  const long sides[4][2] = {{side, 0}, {0, side}, {-side, 0}, {0, -side}};
  long x = 0, y = 0;
  for (const auto& s : sides) {
    bump_side(x, y, s[0], s[1], generation, lattice);
    x += s[0];
    y += s[1];
  }
  std::vector<glm::dvec2> points;
  for (const auto& [px, py] : lattice) points.emplace_back(double(px) / double(side), double(py) / double(side));
  return points;
}

std::string golden_path(int generation, const std::string& extension) {
  return test::source_dir() + "/examples/curves/course-square-c" + std::to_string(generation) + "." + extension;
}

void expect_same_points(const Curve& curve, const std::vector<glm::dvec2>& expected) {
  ASSERT_EQ(curve.polylines.size(), 1u);
  const auto& points = curve.polylines.front().points;
  ASSERT_EQ(points.size(), expected.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_NEAR(points[i].x, expected[i].x, 1e-9) << "point " << i;
    EXPECT_NEAR(points[i].y, expected[i].y, 1e-9) << "point " << i;
  }
}

class CourseSquare : public ::testing::TestWithParam<int> {};

TEST_P(CourseSquare, GoldenFilesHoldTheFirstPrinciplesCurve) {
  const int generation = GetParam();
  const std::vector<glm::dvec2> expected = course_square(generation);
  ASSERT_EQ(expected.size(), 4 * std::size_t(std::pow(5, generation)) + 1);
  for (const std::string extension : {"csv", "svg"}) {
    auto golden = read_curve_file(golden_path(generation, extension));
    ASSERT_TRUE(golden) << golden.error().message();
    expect_same_points(*golden, expected);
  }
}

TEST_P(CourseSquare, GlintWritesTheGoldenFilesByteForByte) {
  const int generation = GetParam();
  auto curve = generator_curve(*parse_initiator("square"), *parse_generator("square-bump"), generation);
  ASSERT_TRUE(curve);
  expect_same_points(curve->curve, course_square(generation));
  PlotStyle style;
  style.size = 400;
  auto csv = read_file(golden_path(generation, "csv"));
  auto svg = read_file(golden_path(generation, "svg"));
  ASSERT_TRUE(csv && svg);
  EXPECT_EQ(curve_to_csv(curve->curve), *csv);
  EXPECT_EQ(curve_to_svg(curve->curve, style), *svg);
}

INSTANTIATE_TEST_SUITE_P(Generations, CourseSquare, ::testing::Values(0, 1, 2));

}  // namespace
}  // namespace glint::curves
