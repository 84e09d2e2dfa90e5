// NURBS: GLU's knot validation, Cox–de Boor evaluation, knot insertion,
// Bézier conversion, tolerance-driven tessellation and trimming.
#include <glint/geometry/nurbs.h>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace glint::geometry {
namespace {

// The unit circle as a rational quadratic NURBS: nine points, weights 1 and √2/2.
NurbsCurve unit_circle() {
  const double w = std::sqrt(0.5);
  NurbsCurve c;
  c.order = 3;
  c.knots = {0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1};
  const glm::dvec2 corners[9] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}, {1, 0}};
  for (int i = 0; i < 9; ++i) {
    const double weight = i % 2 == 1 ? w : 1.0;
    c.points.push_back({corners[i].x * weight, corners[i].y * weight, 0, weight});
  }
  return c;
}

NurbsCurve random_cubic(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coordinate(-1, 1);
  NurbsCurve c;
  c.order = 4;
  c.knots = {0, 0, 0, 0, 0.2, 0.5, 0.5, 0.9, 1, 1, 1, 1};
  for (int i = 0; i < 8; ++i) c.points.push_back({coordinate(rng), coordinate(rng), coordinate(rng), 1});
  return c;
}

TEST(Nurbs, ValidatesKnotsAsGluDoes) {
  const std::vector<double> good = {0, 0, 0, 1, 1, 1};
  EXPECT_TRUE(validate_knots(3, good, 3));
  auto message = [](const Status& s) { return s ? std::string() : s.error().what; };
  EXPECT_NE(message(validate_knots(0, good, 6)).find("order 0 is not supported"), std::string::npos);
  EXPECT_NE(message(validate_knots(25, std::vector<double>(60, 0), 35)).find("not supported"), std::string::npos);
  EXPECT_NE(message(validate_knots(3, std::vector<double>{0, 0, 1, 1}, 1)).find("too few knots"), std::string::npos);
  EXPECT_NE(
      message(validate_knots(3, std::vector<double>{0, 0, 0, 1, 0.5, 1}, 3)).find("decreasing knot sequence: knot 4"),
      std::string::npos);
  EXPECT_NE(message(validate_knots(2, std::vector<double>{0, 0, 0, 1, 1}, 3)).find("multiplicity 3"),
            std::string::npos);
  EXPECT_NE(message(validate_knots(2, std::vector<double>{0, 0, 1, 1, 1, 2}, 4)).find("multiplicity"),
            std::string::npos);
  EXPECT_NE(message(validate_knots(2, std::vector<double>{0, 1, 1, 1}, 2)).find("is empty"), std::string::npos);
  EXPECT_NE(message(validate_knots(3, good, 4)).find("needs points + order"), std::string::npos);
}

TEST(Nurbs, BasisFunctionsArePositiveAndSumToOne) {
  const NurbsCurve c = random_cubic(1);
  for (int s = 0; s <= 100; ++s) {
    const double t = s / 100.0;
    const int span = find_span(c.order, c.knots, c.points.size(), t);
    double n[4], d[4];
    basis_functions(span, c.order, c.knots, t, n);
    basis_derivatives(span, c.order, c.knots, t, d);
    EXPECT_NEAR(n[0] + n[1] + n[2] + n[3], 1.0, 1e-14);
    EXPECT_NEAR(d[0] + d[1] + d[2] + d[3], 0.0, 1e-11);
    for (double x : n) EXPECT_GE(x, 0.0);
  }
}

TEST(Nurbs, RationalQuadraticCircleIsACircle) {
  const NurbsCurve circle = unit_circle();
  ASSERT_TRUE(validate(circle));
  double worst = 0;
  for (int s = 0; s <= 10000; ++s) worst = std::max(worst, std::abs(glm::length(evaluate(circle, s / 10000.0)) - 1));
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(glm::distance(evaluate(circle, 0.25), glm::dvec3(0, 1, 0)), 1e-15);
  EXPECT_LT(glm::distance(evaluate(circle, 1.0), glm::dvec3(1, 0, 0)), 1e-15);
  // Tangents are perpendicular to the radius.
  for (double t : {0.1, 0.3, 0.6, 0.95}) EXPECT_NEAR(glm::dot(evaluate(circle, t), derivative(circle, t)), 0, 1e-12);
}

TEST(Nurbs, DerivativeMatchesFiniteDifferences) {
  const NurbsCurve c = random_cubic(2);
  const double h = 1e-6;
  for (double t : {0.1, 0.3, 0.6, 0.95})
    EXPECT_LT(glm::length(derivative(c, t) - (evaluate(c, t + h) - evaluate(c, t - h)) / (2 * h)), 1e-6);
}

TEST(Nurbs, KnotInsertionDoesNotMoveTheCurve) {
  for (const NurbsCurve& original : {unit_circle(), random_cubic(3)}) {
    NurbsCurve c = original;
    for (double t : {0.1, 0.5, 0.77, 0.33, 0.1}) {
      c = insert_knot(c, t);
      ASSERT_TRUE(validate(c));
    }
    EXPECT_EQ(c.points.size(), original.points.size() + 5);
    for (int s = 0; s <= 500; ++s) {
      const double t = s / 500.0;
      EXPECT_LT(glm::distance(evaluate(c, t), evaluate(original, t)), 1e-13);
    }
  }
}

TEST(Nurbs, BezierPiecesAreTheCurve) {
  const NurbsCurve c = random_cubic(4);
  std::vector<glm::dvec2> intervals;
  const auto pieces = to_bezier(c, &intervals);
  ASSERT_EQ(pieces.size(), 4u);  // the knot intervals [0, .2], [.2, .5], [.5, .9], [.9, 1]
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    EXPECT_EQ(pieces[k].order(), 4);
    for (int s = 0; s <= 10; ++s) {
      const double local = s / 10.0;
      const double t = intervals[k].x + (intervals[k].y - intervals[k].x) * local;
      const glm::dvec4 p = pieces[k].evaluate(local);
      EXPECT_LT(glm::distance(glm::dvec3(p) / p.w, evaluate(c, t)), 1e-13);
    }
  }
  // The circle splits into its four rational quarter arcs.
  EXPECT_EQ(to_bezier(unit_circle()).size(), 4u);
}

TEST(Nurbs, TessellationHonoursTheParametricTolerance) {
  const NurbsCurve circle = unit_circle();
  for (double tolerance : {0.1, 0.01, 0.001}) {
    Sampling sampling;
    sampling.tolerance = tolerance;
    auto parameters = sample_parameters(circle, sampling);
    ASSERT_TRUE(parameters);
    // The chord between samples stays within the tolerance of the circle.
    double worst = 0;
    for (std::size_t k = 0; k + 1 < parameters->size(); ++k) {
      const glm::dvec3 a = evaluate(circle, (*parameters)[k]), b = evaluate(circle, (*parameters)[k + 1]);
      worst = std::max(worst, 1 - glm::length((a + b) / 2.0));
    }
    EXPECT_LE(worst, tolerance);
    EXPECT_GT(worst, tolerance / 20) << "far finer than asked: " << parameters->size() << " samples";
  }
  Sampling path;
  path.method = SamplingMethod::path_length;
  path.tolerance = 0.05;
  auto edges = tessellate(circle, path);
  ASSERT_TRUE(edges);
  for (std::size_t k = 0; k + 1 < edges->positions.size(); ++k)
    EXPECT_LE(glm::distance(edges->positions[k], edges->positions[k + 1]), 0.05f);
  Sampling domain;
  domain.method = SamplingMethod::domain_distance;
  domain.u_step = 40;
  auto even = sample_parameters(circle, domain);
  ASSERT_TRUE(even);
  EXPECT_EQ(even->size(), 41u);  // 10 steps in each quarter of the domain [0, 1]
  Sampling hostile;
  hostile.tolerance = 1e-300;
  EXPECT_FALSE(sample_parameters(circle, hostile));
}

NurbsSurface bilinear_square() {
  // The unit square in z = 0 as an order-2 surface over [0, 1]².
  NurbsSurface s;
  s.order_u = s.order_v = 2;
  s.count_u = s.count_v = 2;
  s.knots_u = s.knots_v = {0, 0, 1, 1};
  s.points = {{0, 0, 0, 1}, {0, 1, 0, 1}, {1, 0, 0, 1}, {1, 1, 0, 1}};
  return s;
}

double triangle_area(const Mesh& mesh) {
  double area = 0;
  for (std::size_t k = 0; k + 2 < mesh.indices.size(); k += 3) {
    const glm::dvec3 a(mesh.positions[mesh.indices[k]]), b(mesh.positions[mesh.indices[k + 1]]),
        c(mesh.positions[mesh.indices[k + 2]]);
    area += glm::length(glm::cross(b - a, c - a)) / 2;
  }
  return area;
}

TEST(NurbsSurface, EvaluatesAndTessellatesWithNormals) {
  // A quarter cylinder: the circle's first arc swept along z.
  const double w = std::sqrt(0.5);
  NurbsSurface s;
  s.order_u = 3;
  s.order_v = 2;
  s.count_u = 3;
  s.count_v = 2;
  s.knots_u = {0, 0, 0, 1, 1, 1};
  s.knots_v = {0, 0, 1, 1};
  for (const glm::dvec4& p : {glm::dvec4(1, 0, 0, 1), glm::dvec4(w, w, 0, w), glm::dvec4(0, 1, 0, 1)})
    for (double z : {0.0, 2.0}) s.points.push_back({p.x, p.y, z * p.w, p.w});
  ASSERT_TRUE(validate(s));
  Sampling sampling;
  sampling.tolerance = 0.001;
  auto mesh = tessellate(s, sampling);
  ASSERT_TRUE(mesh);
  for (std::size_t i = 0; i < mesh->positions.size(); ++i) {
    const glm::dvec3 p(mesh->positions[i]);
    EXPECT_NEAR(glm::length(glm::dvec2(p)), 1.0, 1e-6);
    EXPECT_NEAR(mesh->normals[i].x, p.x, 1e-6);  // outward radial normal
    EXPECT_NEAR(mesh->normals[i].y, p.y, 1e-6);
  }
  // The tessellated area approaches the quarter cylinder's π/2 · 2 from below.
  EXPECT_NEAR(triangle_area(*mesh), std::acos(-1.0), 0.01);
}

TEST(NurbsSurface, TrimmingKeepsTheRegionInsideOuterLoopsAndOutsideHoles) {
  const NurbsSurface square = bilinear_square();
  Sampling fine;
  fine.method = SamplingMethod::domain_distance;
  fine.u_step = fine.v_step = 64;
  const TrimLoop outer{{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}}};
  // A diamond hole |u − 0.5| + |v − 0.5| < 0.25, clockwise: area 0.125.
  const TrimLoop hole{{{0.5, 0.25}, {0.25, 0.5}, {0.5, 0.75}, {0.75, 0.5}, {0.5, 0.25}}};
  EXPECT_GT(signed_area(outer), 0);
  EXPECT_LT(signed_area(hole), 0);
  const std::vector<TrimLoop> loops = {outer, hole};
  ASSERT_TRUE(validate_trim(loops));
  EXPECT_TRUE(inside_trim(loops, {0.1, 0.1}));
  EXPECT_FALSE(inside_trim(loops, {0.5, 0.5}));
  auto trimmed = tessellate(square, fine, loops);
  ASSERT_TRUE(trimmed);
  // Edge crossings follow the diamond exactly where it cuts grid edges.
  EXPECT_NEAR(triangle_area(*trimmed), 1 - 0.125, 1e-9);
  // A hole that cuts grid edges at arbitrary places: a 40-gon of radius 0.3, clockwise.
  TrimLoop round;
  for (int k = 0; k <= 40; ++k) {
    const double a = -2 * std::acos(-1.0) * (k % 40) / 40 + 0.1;
    round.points.push_back({0.5 + 0.3 * std::cos(a), 0.5 + 0.3 * std::sin(a)});
  }
  auto round_trimmed = tessellate(square, fine, std::vector<TrimLoop>{outer, round});
  ASSERT_TRUE(round_trimmed);
  EXPECT_NEAR(triangle_area(*round_trimmed), 1 + signed_area(round), 2e-4);
  // A hole with no outer loop around it is refused, as is an open loop.
  EXPECT_FALSE(validate_trim(std::vector<TrimLoop>{hole}));
  EXPECT_FALSE(validate_trim(std::vector<TrimLoop>{TrimLoop{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}}}));
}

}  // namespace
}  // namespace glint::geometry
