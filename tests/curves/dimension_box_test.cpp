// Box counting against the similarity dimension, and its reported fit.

#include <gtest/gtest.h>

#include <cmath>

#include <glint/curves/dimension.h>
#include <glint/curves/generator_curve.h>
#include <glint/curves/lsystem.h>
#include <glint/curves/space_filling.h>

namespace glint::curves {
namespace {

DimensionFit box_fit(const BuiltCurve& curve) {
  auto fit = box_counting_dimension(curve.curve);
  EXPECT_TRUE(fit) << (fit ? "" : fit.error().message());
  return fit ? *fit : DimensionFit{};
}

BuiltCurve koch_family(const char* initiator, const char* generator, int depth) {
  return *generator_curve(*parse_initiator(initiator), *parse_generator(generator), depth);
}

TEST(BoxCounting, KochFamilyWithinThreeHundredthsOfTheSimilarityDimension) {
  struct Case {
    const char* initiator;
    const char* generator;
    int depth;
  };
  // Depths where box counting over 10 scales settles (it converges slowly; see docs/fractal-curves.md).
  const Case cases[] = {{"segment", "koch", 8},
                        {"triangle", "koch", 7},
                        {"segment", "square-bump", 6},
                        {"square", "quadratic-koch", 4},
                        {"segment", "quadratic-koch", 5}};
  for (const Case& c : cases) {
    const BuiltCurve curve = koch_family(c.initiator, c.generator, c.depth);
    const DimensionFit fit = box_fit(curve);
    SCOPED_TRACE(std::string(c.initiator) + "/" + c.generator);
    EXPECT_NEAR(fit.dimension, curve.dimension->value, 0.03);
    EXPECT_GT(fit.r_squared, 0.995);
    EXPECT_EQ(fit.scales.size(), 10u);
  }
}

TEST(BoxCounting, SpaceFillingCurvesReadTwo) {
  const DimensionFit hilbert = box_fit(*hilbert_curve(7));
  EXPECT_NEAR(hilbert.dimension, 2.0, 0.03);
  const DimensionFit peano = box_fit(*peano_curve(4));
  EXPECT_NEAR(peano.dimension, 2.0, 0.03);
  const DimensionFit arrowhead = box_fit(*builtin_lsystem_curve("arrowhead", 8));
  EXPECT_NEAR(arrowhead.dimension, std::log(3.0) / std::log(2.0), 0.03);
}

TEST(BoxCounting, TheCoursesSquareConvergesSlowly) {
  // Measured (docs/fractal-curves.md): the closed square-bump curve reads about
  // 1.40 at depth 6 against log 5 / log 3 = 1.465; the same generator on a
  // segment reads 1.454. The test keeps the documentation honest.
  const DimensionFit square = box_fit(koch_family("square", "square-bump", 6));
  EXPECT_NEAR(square.dimension, 1.40, 0.03);
}

TEST(BoxCounting, ReportsScalesCountsAndFit) {
  // A straight line: N(s) = ceil(1/s) boxes exactly on the unshifted grid.
  const std::vector<glm::dvec2> line{{0, 0}, {1, 0}};
  BoxCountingOptions options;
  options.min_scale = 0.01;
  options.max_scale = 0.25;
  options.scale_count = 6;
  auto fit = box_counting_dimension(line, PointConnection::polyline, options);
  ASSERT_TRUE(fit);
  EXPECT_EQ(fit->method, "box counting");
  ASSERT_EQ(fit->scales.size(), 6u);
  EXPECT_NEAR(fit->scales.front(), 0.01, 1e-6);
  EXPECT_NEAR(fit->scales.back(), 0.25, 1e-6);
  for (std::size_t i = 0; i < fit->scales.size(); ++i) EXPECT_NEAR(fit->values[i], std::round(1 / fit->scales[i]), 0.5);
  EXPECT_NEAR(fit->dimension, 1.0, 1e-6);
  EXPECT_NEAR(fit->r_squared, 1.0, 1e-9);
}

TEST(BoxCounting, PointSetsAndBadInput) {
  // A 200 x 200 grid of points fills the square: D = 2.
  std::vector<glm::dvec2> grid;
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 200; ++x) grid.emplace_back(x / 199.0, y / 199.0);
  auto filled = box_counting_dimension(grid, PointConnection::separate_points);
  ASSERT_TRUE(filled) << filled.error().message();
  EXPECT_NEAR(filled->dimension, 2.0, 0.02);
  const std::vector<glm::dvec2> one_point{{1, 1}, {1, 1}};
  EXPECT_FALSE(box_counting_dimension(one_point, PointConnection::polyline));
  const std::vector<glm::dvec2> infinite{{0, 0}, {INFINITY, 0}};
  EXPECT_FALSE(box_counting_dimension(infinite, PointConnection::polyline));
  BoxCountingOptions tiny;
  tiny.min_scale = 1e-12;
  tiny.max_scale = 0.5;
  const std::vector<glm::dvec2> line{{0, 0}, {1, 1}};
  auto too_fine = box_counting_dimension(line, PointConnection::polyline, tiny);
  ASSERT_FALSE(too_fine);
  EXPECT_NE(too_fine.error().what.find("limit"), std::string::npos);
}

}  // namespace
}  // namespace glint::curves
