// Similarity dimensions: the course's examples and unequal scales, to 1e-9.

#include <gtest/gtest.h>

#include <cmath>

#include <glint/curves/dimension.h>
#include <glint/curves/generator_curve.h>

namespace glint::curves {
namespace {

TEST(SimilarityDimension, TheCoursesExamples) {
  for (int n = 2; n <= 5; ++n) {
    EXPECT_NEAR(similarity_dimension(n, 1.0 / n), 1.0, 1e-12);          // a line: n pieces of 1/n
    EXPECT_NEAR(similarity_dimension(n * n, 1.0 / n), 2.0, 1e-12);      // a square
    EXPECT_NEAR(similarity_dimension(n * n * n, 1.0 / n), 3.0, 1e-12);  // a cube
  }
  EXPECT_NEAR(similarity_dimension(5, 1.0 / 3), 1.4649735207179269, 1e-9);  // the course's square-bump
  EXPECT_NEAR(similarity_dimension(4, 1.0 / 3), 1.2618595071429148, 1e-9);  // Koch
}

TEST(SimilarityDimension, BuiltInCurvesReportTheirDimension) {
  struct Case {
    const char* generator;
    double dimension;
    const char* formula;
  };
  const Case cases[] = {{"square-bump", std::log(5.0) / std::log(3.0), "log 5 / log 3"},
                        {"koch", std::log(4.0) / std::log(3.0), "log 4 / log 3"},
                        {"quadratic-koch", 1.5, "log 8 / log 4"},
                        {"levy", 2.0, "log 2 / log 1.41421"},
                        {"dragon", 2.0, "log 2 / log 1.41421"}};
  for (const Case& c : cases) {
    auto plan = plan_generator_curve(*parse_initiator("segment"), *parse_generator(c.generator), 1);
    ASSERT_TRUE(plan);
    ASSERT_TRUE(plan->dimension);
    EXPECT_NEAR(plan->dimension->value, c.dimension, 1e-9) << c.generator;
    EXPECT_EQ(plan->dimension->formula, c.formula);
  }
}

TEST(SimilarityDimension, UnequalScalesSolveMoransEquation) {
  // 1/2, 1/4, 1/4: x = 2^-D solves x + 2x^2 = 1, so x = 1/2 and D = 1.
  const double halves[] = {0.5, 0.25, 0.25};
  EXPECT_NEAR(*similarity_dimension(halves), 1.0, 1e-12);
  // 1/4, 1/2, 1/2: 2x + x^2 = 1, x = sqrt 2 - 1.
  const double mixed[] = {0.25, 0.5, 0.5};
  EXPECT_NEAR(*similarity_dimension(mixed), -std::log2(std::sqrt(2.0) - 1), 1e-12);
  // s and s^2: s^D is the golden ratio's reciprocal.
  const double s = 0.6;
  const double golden[] = {s, s * s};
  EXPECT_NEAR(*similarity_dimension(golden), std::log((std::sqrt(5.0) - 1) / 2) / std::log(s), 1e-12);
  const double one_piece[] = {0.5};
  EXPECT_NEAR(*similarity_dimension(one_piece), 0.0, 1e-12);
  const double bad[] = {0.5, 1.0};
  EXPECT_FALSE(similarity_dimension(bad));
}

TEST(SimilarityDimension, GeneratorsWithUnequalPieces) {
  // A right angle on legs 0.6 and 0.8: 0.6^D + 0.8^D = 1 at D = 2 (the 3-4-5 triangle).
  auto right_angle = plan_generator_curve(*parse_initiator("segment"), *parse_generator("0,0 0.36,0.48 1,0"), 2);
  ASSERT_TRUE(right_angle);
  EXPECT_NEAR(right_angle->dimension->value, 2.0, 1e-9);
  EXPECT_NE(right_angle->dimension->formula.find("unequal"), std::string::npos);
  EXPECT_NEAR(right_angle->exact_length, 1.4 * 1.4, 1e-12);
  // Four pieces of 1/4 and one of 1/2: 4x^2 + x = 1 with x = 2^-D.
  auto stepped =
      plan_generator_curve(*parse_initiator("segment"), *parse_generator("0,0 0.25,0 0.25,0.25 0.5,0.25 0.5,0 1,0"), 1);
  ASSERT_TRUE(stepped);
  EXPECT_NEAR(stepped->dimension->value, -std::log2((std::sqrt(17.0) - 1) / 8), 1e-9);
}

}  // namespace
}  // namespace glint::curves
