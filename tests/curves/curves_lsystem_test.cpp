// L-systems: rewriting, sizes computed ahead, the turtle, self-similar dimensions, limits.

#include <gtest/gtest.h>

#include <cmath>

#include <glint/curves/generator_curve.h>
#include <glint/curves/lsystem.h>

namespace glint::curves {
namespace {

TEST(LSystem, ExpandsByTheRules) {
  auto system = make_lsystem("F", {"F=F+G", "G=F-G"}, 90);
  ASSERT_TRUE(system);
  EXPECT_EQ(*expand_lsystem(*system, 0), "F");
  EXPECT_EQ(*expand_lsystem(*system, 1), "F+G");
  EXPECT_EQ(*expand_lsystem(*system, 2), "F+G+F-G");
  for (int depth = 0; depth <= 8; ++depth) {
    const std::string text = *expand_lsystem(*system, depth);
    const LSystemSize size = lsystem_size(*system, depth);
    EXPECT_EQ(size.symbols, text.size());
    EXPECT_EQ(size.segments,
              std::uint64_t(std::count(text.begin(), text.end(), 'F') + std::count(text.begin(), text.end(), 'G')));
  }
}

TEST(LSystem, TheIssuesQuadraticKochMatchesTheGeneratorCurve) {
  // F=F+F-F-F+F at 90 degrees is the square-bump generator drawn with unit steps.
  auto system = make_lsystem("F", {"F=F+F-F-F+F"}, 90);
  ASSERT_TRUE(system);
  auto drawn = lsystem_curve(*system, 4);
  ASSERT_TRUE(drawn);
  EXPECT_EQ(drawn->segments, 625u);
  EXPECT_DOUBLE_EQ(drawn->exact_length, 625.0);
  ASSERT_TRUE(drawn->dimension);
  EXPECT_NEAR(drawn->dimension->value, std::log(5.0) / std::log(3.0), 1e-9);
  EXPECT_EQ(drawn->dimension->formula, "log 5 / log 3");
  auto generated = generator_curve(*parse_initiator("segment"), *parse_generator("square-bump"), 4);
  ASSERT_TRUE(generated);
  const auto& a = drawn->curve.polylines.front().points;
  const auto& b = generated->curve.polylines.front().points;
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    // Quarter turns are exact, so the turtle lands on whole numbers.
    EXPECT_EQ(a[i].x, std::round(b[i].x * 81)) << i;
    EXPECT_EQ(a[i].y, std::round(b[i].y * 81)) << i;
  }
}

TEST(LSystem, KochCurveAtSixtyDegrees) {
  auto system = make_lsystem("F", {"F=F+F--F+F"}, 60);
  ASSERT_TRUE(system);
  auto curve = lsystem_curve(*system, 5);
  ASSERT_TRUE(curve);
  EXPECT_EQ(curve->segments, 1024u);
  EXPECT_NEAR(curve->dimension->value, std::log(4.0) / std::log(3.0), 1e-9);
  const auto& p = curve->curve.polylines.front().points;
  EXPECT_NEAR(p.back().x, 243.0, 1e-9);
  EXPECT_NEAR(p.back().y, 0.0, 1e-9);
}

TEST(LSystem, BranchesStartNewStrokes) {
  auto plant = builtin_lsystem_curve("plant", 3);
  ASSERT_TRUE(plant);
  EXPECT_GT(plant->curve.polylines.size(), 10u);
  EXPECT_EQ(segment_count(plant->curve), plant->segments);
  EXPECT_FALSE(plant->dimension);  // no simple self-similarity to read off
  // "F[+F]F": the branch starts again where it left the trunk.
  auto system = make_lsystem("F[+F]F", {}, 90);
  ASSERT_TRUE(system);
  const Curve curve = turtle_curve(*system, system->axiom);
  ASSERT_EQ(curve.polylines.size(), 2u);
  EXPECT_EQ(curve.polylines[0].points, (std::vector<glm::dvec2>{{0, 0}, {1, 0}, {1, 1}}));
  EXPECT_EQ(curve.polylines[1].points, (std::vector<glm::dvec2>{{1, 0}, {2, 0}}));
}

TEST(LSystem, MovesWithoutDrawingAndTurnsRound) {
  auto system = make_lsystem("FfF|F", {}, 90);
  ASSERT_TRUE(system);
  const Curve curve = turtle_curve(*system, system->axiom);
  ASSERT_EQ(curve.polylines.size(), 2u);
  EXPECT_EQ(curve.polylines[1].points, (std::vector<glm::dvec2>{{2, 0}, {3, 0}, {2, 0}}));
}

TEST(LSystem, BadSystemsAreClearErrors) {
  EXPECT_FALSE(make_lsystem("", {}, 90));
  auto unbalanced = make_lsystem("F[+F", {}, 90);
  ASSERT_FALSE(unbalanced);
  EXPECT_NE(unbalanced.error().what.find("'['"), std::string::npos);
  EXPECT_FALSE(make_lsystem("F", {"F=F]"}, 90));
  EXPECT_FALSE(make_lsystem("F", {"FF=F"}, 90));
  EXPECT_FALSE(make_lsystem("F", {"F=F", "F=G"}, 90));
  EXPECT_FALSE(make_lsystem("F", {"+=F"}, 90));
  EXPECT_FALSE(make_lsystem("F", {}, std::nan("")));
}

TEST(LSystem, SizeLimitsStatedBeforeExpanding) {
  auto system = make_lsystem("F", {"F=F+F-F-F+F"}, 90);
  ASSERT_TRUE(system);
  auto deep = expand_lsystem(*system, 40);
  ASSERT_FALSE(deep);
  EXPECT_NE(deep.error().what.find("30 generations"), std::string::npos);
  auto big = expand_lsystem(*system, 12);  // 5^12 segments
  ASSERT_FALSE(big);
  EXPECT_NE(big.error().what.find("244140625 segments"), std::string::npos) << big.error().what;
  EXPECT_NE(big.error().what.find("limits are"), std::string::npos);
  // Saturating counts: 2^100 symbols do not wrap round.
  auto doubling = make_lsystem("F", {"F=FF"}, 90);
  EXPECT_EQ(lsystem_size(*doubling, 100).symbols, UINT64_MAX);
}

}  // namespace
}  // namespace glint::curves
