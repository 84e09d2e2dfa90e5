// Generator curves (the Koch family): counts, exact lengths, orientation, limits.

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>

#include <glint/curves/generator_curve.h>

namespace glint::curves {
namespace {

BuiltCurve build(const std::string& initiator, const std::string& generator, int depth,
                 BumpSide side = BumpSide::outward) {
  auto i = parse_initiator(initiator);
  auto g = parse_generator(generator);
  EXPECT_TRUE(i && g);
  auto built = generator_curve(*i, *g, depth, side);
  EXPECT_TRUE(built) << (built ? "" : built.error().message());
  return std::move(*built);
}

double area(const Polyline& polyline) {
  double twice = 0;
  for (std::size_t i = 1; i < polyline.points.size(); ++i)
    twice += polyline.points[i - 1].x * polyline.points[i].y - polyline.points[i].x * polyline.points[i - 1].y;
  return 0.5 * twice;
}

struct Family {
  std::string initiator, generator;
  std::uint64_t initial_segments, pieces;
  double initial_length, length_ratio;  // length grows by length_ratio per generation
  int deepest;
};

TEST(GeneratorCurve, SegmentCountsAndExactLengthsOfEveryBuiltIn) {
  const Family families[] = {
      {"square", "square-bump", 4, 5, 4.0, 5.0 / 3, 6},  // the course: 4 (5/3)^i
      {"segment", "koch", 1, 4, 1.0, 4.0 / 3, 8},         {"triangle", "koch", 3, 4, 3.0, 4.0 / 3, 7},  // the snowflake
      {"segment", "quadratic-koch", 1, 8, 1.0, 2.0, 5},   {"square", "quadratic-koch", 4, 8, 4.0, 2.0, 4},
      {"segment", "levy", 1, 2, 1.0, std::sqrt(2.0), 16}, {"segment", "dragon", 1, 2, 1.0, std::sqrt(2.0), 16},
  };
  for (const Family& f : families) {
    std::uint64_t segments = f.initial_segments;
    for (int depth = 0; depth <= f.deepest; ++depth) {
      const BuiltCurve curve = build(f.initiator, f.generator, depth);
      const double length = f.initial_length * std::pow(f.length_ratio, depth);
      SCOPED_TRACE(f.initiator + "/" + f.generator + " depth " + std::to_string(depth));
      EXPECT_EQ(curve.segments, segments);
      EXPECT_EQ(segment_count(curve.curve), segments);
      EXPECT_NEAR(curve.exact_length, length, 1e-12 * length);
      EXPECT_NEAR(measured_length(curve.curve), length, 1e-10 * length);
      segments *= f.pieces;
    }
  }
}

TEST(GeneratorCurve, EndpointsStayAndClosedCurvesStayClosed) {
  const BuiltCurve koch = build("segment", "koch", 5);
  const auto& k = koch.curve.polylines.front().points;
  EXPECT_EQ(k.front(), glm::dvec2(0, 0));
  EXPECT_EQ(k.back(), glm::dvec2(1, 0));
  const BuiltCurve square = build("square", "square-bump", 4);
  const auto& s = square.curve.polylines.front().points;
  EXPECT_EQ(s.front(), s.back());
  // The initiator's corners are still visited, every 5^4 points.
  EXPECT_EQ(s[625], glm::dvec2(1, 0));
  EXPECT_EQ(s[1250], glm::dvec2(1, 1));
  EXPECT_EQ(s[1875], glm::dvec2(0, 1));
}

TEST(GeneratorCurve, BumpsPointOutOfTheFigureOrIn) {
  // Snowflake: each generation adds 3 4^(i-1) triangles of (1/9)^i the initial area outward.
  const double triangle = std::sqrt(3.0) / 4;
  const double out1 = area(build("triangle", "koch", 1).curve.polylines.front());
  const double in1 = area(build("triangle", "koch", 1, BumpSide::inward).curve.polylines.front());
  EXPECT_NEAR(out1, triangle * 4 / 3, 1e-12);
  EXPECT_NEAR(in1, triangle * 2 / 3, 1e-12);
  const double out2 = area(build("triangle", "koch", 2).curve.polylines.front());
  EXPECT_NEAR(out2, triangle * (1 + 1.0 / 3 + 4.0 / 27), 1e-12);
  // The course's square: C1 adds four squares of 1/9 outward.
  EXPECT_NEAR(area(build("square", "square-bump", 1).curve.polylines.front()), 1 + 4.0 / 9, 1e-12);
  EXPECT_NEAR(area(build("square", "square-bump", 1, BumpSide::inward).curve.polylines.front()), 1 - 4.0 / 9, 1e-12);
  // A clockwise square gets the same outward bumps.
  auto clockwise = parse_initiator("0,0 0,1 1,1 1,0 0,0");
  ASSERT_TRUE(clockwise);
  auto bump = parse_generator("square-bump");
  auto c1 = generator_curve(*clockwise, *bump, 1);
  ASSERT_TRUE(c1);
  EXPECT_NEAR(area(c1->curve.polylines.front()), -(1 + 4.0 / 9), 1e-12);
  // An open initiator: the bump is on the left, up for the unit segment.
  const BuiltCurve koch = build("segment", "koch", 1);
  EXPECT_NEAR(koch.curve.polylines.front().points[2].y, std::sqrt(3.0) / 6, 1e-15);
}

TEST(GeneratorCurve, TheDragonNeverRetracesAnEdge) {
  // The Heighway dragon touches itself at corners but uses every lattice edge at most once;
  // its turns follow the paper-folding sequence (right, right, left, ... for generation 3).
  const BuiltCurve dragon = build("segment", "dragon", 12);
  const auto& p = dragon.curve.polylines.front().points;
  const double unit = std::pow(2.0, 6);  // segments have length 2^-6 on the rotated lattice
  std::set<std::pair<std::pair<long, long>, std::pair<long, long>>> edges;
  for (std::size_t i = 1; i < p.size(); ++i) {
    std::pair<long, long> a{std::lround(p[i - 1].x * unit), std::lround(p[i - 1].y * unit)};
    std::pair<long, long> b{std::lround(p[i].x * unit), std::lround(p[i].y * unit)};
    if (b < a) std::swap(a, b);
    EXPECT_TRUE(edges.insert({a, b}).second) << "edge " << i << " retraced";
  }
  const BuiltCurve dragon3 = build("segment", "dragon", 3);
  const auto& d3 = dragon3.curve.polylines.front().points;
  std::string turns;
  for (std::size_t i = 1; i + 1 < d3.size(); ++i) {
    const glm::dvec2 u = d3[i] - d3[i - 1], v = d3[i + 1] - d3[i];
    turns += u.x * v.y - u.y * v.x > 0 ? 'L' : 'R';
  }
  EXPECT_EQ(turns, "RRLRRLL");
}

TEST(GeneratorCurve, UsersOwnGenerator) {
  auto generator = parse_generator("0,0 0.333,0 0.5,0.289 0.667,0 1,0");
  ASSERT_TRUE(generator) << generator.error().message();
  auto initiator = parse_initiator("segment");
  auto curve = generator_curve(*initiator, *generator, 3);
  ASSERT_TRUE(curve);
  EXPECT_EQ(curve->segments, 64u);
  double ratio_sum = 0;
  for (double r : generator_ratios(*generator)) ratio_sum += r;
  EXPECT_NEAR(curve->exact_length, std::pow(ratio_sum, 3), 1e-12);
  EXPECT_NEAR(measured_length(curve->curve), curve->exact_length, 1e-12);
}

TEST(GeneratorCurve, BadGeneratorsAreClearErrors) {
  auto not_ending = parse_generator("0,0 0.5,0.5 0.9,0");
  ASSERT_FALSE(not_ending);
  EXPECT_NE(not_ending.error().what.find("must end at (1, 0)"), std::string::npos) << not_ending.error().what;
  auto not_starting = parse_generator("0.1,0 0.5,0.5 1,0");
  ASSERT_FALSE(not_starting);
  EXPECT_NE(not_starting.error().what.find("must start at (0, 0)"), std::string::npos);
  EXPECT_FALSE(parse_generator("0,0 1,0"));              // one piece
  EXPECT_FALSE(parse_generator("0,0 0,1 1,1 1,0"));      // pieces as long as the span
  EXPECT_FALSE(parse_generator("0,0 0.5,0 0.5,0 1,0"));  // an empty piece
  EXPECT_FALSE(parse_generator("0,0 0.5,zero 1,0"));
  EXPECT_FALSE(parse_generator("no-such-generator"));
  EXPECT_FALSE(parse_initiator("circle"));
}

TEST(GeneratorCurve, DepthLimitsStatedBeforeAnyWork) {
  auto square = parse_initiator("square");
  auto bump = parse_generator("square-bump");
  auto deep = plan_generator_curve(*square, *bump, 40);
  ASSERT_FALSE(deep);
  EXPECT_NE(deep.error().what.find("4 x 5^40 = 3.638e+28 segments"), std::string::npos) << deep.error().what;
  EXPECT_NE(deep.error().what.find("30 generations"), std::string::npos) << deep.error().what;
  auto big = generator_curve(*square, *bump, 12);  // 4 x 5^12 = 9.8e8 segments
  ASSERT_FALSE(big);
  EXPECT_NE(big.error().what.find("4 x 5^12"), std::string::npos) << big.error().what;
  EXPECT_NE(big.error().what.find("4194304 segments"), std::string::npos) << big.error().what;
  auto koch = parse_generator("koch");
  auto segment = parse_initiator("segment");
  EXPECT_TRUE(plan_generator_curve(*segment, *koch, 11));  // 4^11 = 4194304: exactly the budget
  EXPECT_FALSE(plan_generator_curve(*segment, *koch, 12));
  EXPECT_FALSE(plan_generator_curve(*segment, *koch, -1));
}

}  // namespace
}  // namespace glint::curves
