// Bézier curves and patches: the properties the course states, checked numerically.
#include <glint/geometry/bezier.h>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace glint::geometry {
namespace {

BezierCurve<3> random_curve(int order, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coordinate(-2.0, 2.0);
  std::vector<glm::dvec3> points(order);
  for (auto& p : points) p = {coordinate(rng), coordinate(rng), coordinate(rng)};
  return BezierCurve<3>(points);
}

TEST(Bezier, BernsteinBasisIsAPartitionOfUnity) {
  for (int n = 0; n <= 29; ++n)
    for (double t : {0.0, 0.1, 0.37, 0.5, 0.93, 1.0}) {
      double sum = 0;
      for (int i = 0; i <= n; ++i) {
        EXPECT_GE(bernstein(n, i, t), 0.0);
        sum += bernstein(n, i, t);
      }
      EXPECT_NEAR(sum, 1.0, 1e-12) << "degree " << n << " at " << t;
    }
  // A worked value: B(1, 3)(0.5) = 3 · 0.5 · 0.25.
  EXPECT_DOUBLE_EQ(bernstein(3, 1, 0.5), 0.375);
}

TEST(Bezier, DeCasteljauEqualsTheBernsteinSum) {
  for (int order = 1; order <= 30; ++order) {
    const BezierCurve<3> c = random_curve(order, unsigned(order));
    for (double t : {0.0, 0.2, 0.5, 0.8, 1.0}) {
      glm::dvec3 sum(0);
      for (int i = 0; i < order; ++i) sum += bernstein(order - 1, i, t) * c.points()[i];
      EXPECT_LT(glm::length(c.evaluate(t) - sum), 1e-10) << "order " << order;
    }
  }
}

TEST(Bezier, InterpolatesItsEndPointsAndLeavesAlongTheEndTangents) {
  for (int order = 2; order <= 12; ++order) {
    const BezierCurve<3> c = random_curve(order, 100 + unsigned(order));
    const auto& p = c.points();
    EXPECT_EQ(c.evaluate(0.0), p.front());
    EXPECT_EQ(c.evaluate(1.0), p.back());
    // C'(0) = n (P1 − P0), C'(1) = n (Pn − Pn−1).
    const double n = order - 1;
    EXPECT_LT(glm::length(c.derivative(0.0, 1) - n * (p[1] - p[0])), 1e-12);
    EXPECT_LT(glm::length(c.derivative(1.0, 1) - n * (p[order - 1] - p[order - 2])), 1e-12);
    EXPECT_LT(glm::length(c.start_tangent() - (p[1] - p[0])), 1e-15);
    EXPECT_LT(glm::length(c.end_tangent() - (p[order - 1] - p[order - 2])), 1e-15);
  }
}

TEST(Bezier, StaysInsideTheConvexHullOfItsControlPoints) {
  // Checked against every separating plane through a hull face would be
  // costly; a direction test is equivalent: for any direction d, the curve's
  // extent along d lies within the control points' extent along d.
  std::mt19937 rng(7);
  std::normal_distribution<double> gauss;
  for (int order = 2; order <= 10; ++order) {
    const BezierCurve<3> c = random_curve(order, 200 + unsigned(order));
    for (int k = 0; k < 50; ++k) {
      const glm::dvec3 d = glm::normalize(glm::dvec3(gauss(rng), gauss(rng), gauss(rng)));
      double lo = 1e300, hi = -1e300;
      for (const auto& p : c.points()) {
        lo = std::min(lo, glm::dot(p, d));
        hi = std::max(hi, glm::dot(p, d));
      }
      for (int s = 0; s <= 64; ++s) {
        const double x = glm::dot(c.evaluate(s / 64.0), d);
        EXPECT_GE(x, lo - 1e-12);
        EXPECT_LE(x, hi + 1e-12);
      }
    }
  }
}

TEST(Bezier, DerivativeMatchesFiniteDifferences) {
  const BezierCurve<3> c = random_curve(7, 5);
  const double h = 1e-6;
  for (double t : {0.1, 0.33, 0.5, 0.77, 0.9}) {
    const glm::dvec3 numeric = (c.evaluate(t + h) - c.evaluate(t - h)) / (2 * h);
    EXPECT_LT(glm::length(c.derivative(t, 1) - numeric), 1e-6);
    const glm::dvec3 second = (c.evaluate(t + 1e-4) - 2.0 * c.evaluate(t) + c.evaluate(t - 1e-4)) / 1e-8;
    EXPECT_LT(glm::length(c.derivative(t, 2) - second), 1e-3);
  }
  // Beyond the degree every derivative vanishes.
  EXPECT_EQ(glm::length(c.derivative(0.4, 7)), 0.0);
}

TEST(Bezier, SubdivisionReproducesTheCurve) {
  for (int order = 2; order <= 12; ++order) {
    const BezierCurve<3> c = random_curve(order, 300 + unsigned(order));
    for (double split : {0.25, 0.5, 0.8}) {
      const auto [left, right] = c.subdivide(split);
      ASSERT_EQ(left.order(), order);
      ASSERT_EQ(right.order(), order);
      for (int s = 0; s <= 20; ++s) {
        const double t = s / 20.0;
        EXPECT_LT(glm::length(left.evaluate(t) - c.evaluate(split * t)), 1e-12);
        EXPECT_LT(glm::length(right.evaluate(t) - c.evaluate(split + (1 - split) * t)), 1e-12);
      }
    }
  }
}

TEST(Bezier, DegreeElevationKeepsTheCurve) {
  BezierCurve<3> c = random_curve(4, 11);
  const BezierCurve<3> original = c;
  for (int k = 0; k < 5; ++k) c = c.elevate();
  EXPECT_EQ(c.order(), 9);
  for (int s = 0; s <= 40; ++s) EXPECT_LT(glm::length(c.evaluate(s / 40.0) - original.evaluate(s / 40.0)), 1e-12);
  // Elevating a line gives the evenly spaced points on it.
  const BezierCurve<2> line(std::vector<glm::dvec2>{{0, 0}, {3, 0}});
  const auto raised = line.elevate().elevate();
  EXPECT_NEAR(raised.points()[1].x, 1.0, 1e-15);
  EXPECT_NEAR(raised.points()[2].x, 2.0, 1e-15);
}

TEST(Bezier, RationalQuadraticQuarterIsACircle) {
  // (1, 0), (1, 1) with weight √2/2, (0, 1): a quarter of the unit circle.
  const double w = std::sqrt(0.5);
  const BezierCurve<4> quarter(std::vector<glm::dvec4>{{1, 0, 0, 1}, {w, w, 0, w}, {0, 1, 0, 1}});
  for (int s = 0; s <= 100; ++s) {
    const double t = s / 100.0;
    EXPECT_NEAR(glm::length(rational_point(quarter, t)), 1.0, 1e-14);
    // The tangent is perpendicular to the radius.
    EXPECT_NEAR(glm::dot(rational_point(quarter, t), rational_derivative(quarter, t)), 0.0, 1e-12);
  }
}

TEST(Bezier, JoinsWithTheRequestedContinuity) {
  const BezierCurve<2> first(std::vector<glm::dvec2>{{0, 0}, {1, 2}, {3, 3}, {4, 1}});
  const BezierCurve<2> shape(std::vector<glm::dvec2>{{10, 10}, {11, 12}, {13, 9}});
  const BezierCurve<2> c0 = join_curve(first, shape, Continuity::c0);
  EXPECT_EQ(c0.points()[0], first.points().back());
  EXPECT_EQ(c0.points()[1] - c0.points()[0], shape.points()[1] - shape.points()[0]);

  const BezierCurve<2> c1 = join_curve(first, shape, Continuity::c1);
  EXPECT_EQ(c1.evaluate(0), first.evaluate(1));
  EXPECT_LT(glm::length(c1.derivative(0, 1) - first.derivative(1, 1)), 1e-12);

  const BezierCurve<2> g1 = join_curve(first, shape, Continuity::g1, 0.5);
  const glm::dvec2 a = glm::normalize(first.derivative(1, 1)), b = glm::normalize(g1.derivative(0, 1));
  EXPECT_NEAR(glm::dot(a, b), 1.0, 1e-12);
  EXPECT_NEAR(glm::length(g1.points()[1] - g1.points()[0]), 0.5 * glm::length(first.end_tangent()), 1e-12);
}

TEST(BezierPatch, PassesThroughItsCornersWithNormalsFromThePartials) {
  std::vector<glm::dvec3> net;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) net.push_back({i, j, std::sin(i + 2.0 * j)});
  const BezierPatch<3> patch(4, 3, net);
  EXPECT_EQ(patch.evaluate(0, 0), patch.at(0, 0));
  EXPECT_EQ(patch.evaluate(1, 0), patch.at(3, 0));
  EXPECT_EQ(patch.evaluate(0, 1), patch.at(0, 2));
  EXPECT_EQ(patch.evaluate(1, 1), patch.at(3, 2));
  const double h = 1e-6;
  for (double u : {0.2, 0.6})
    for (double v : {0.3, 0.9}) {
      const glm::dvec3 pu = (patch.evaluate(u + h, v) - patch.evaluate(u - h, v)) / (2 * h);
      const glm::dvec3 pv = (patch.evaluate(u, v + h) - patch.evaluate(u, v - h)) / (2 * h);
      EXPECT_LT(glm::length(patch.partial_u(u, v) - pu), 1e-6);
      EXPECT_LT(glm::length(patch.partial_v(u, v) - pv), 1e-6);
      EXPECT_LT(glm::length(patch_normal(patch, u, v) - glm::cross(pu, pv)), 1e-5);
    }
  // A planar patch in z = 0 with u along x and v along y has normal +z.
  std::vector<glm::dvec3> flat;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) flat.push_back({i, j, 0});
  const glm::dvec3 n = glm::normalize(patch_normal(BezierPatch<3>(3, 3, flat), 0.4, 0.7));
  EXPECT_NEAR(n.z, 1.0, 1e-15);
}

TEST(BezierPatch, RationalNormalIsTheProjectedSurfacesNormal) {
  // A cylinder quarter: rational quadratic in u times linear in v.
  const double w = std::sqrt(0.5);
  std::vector<glm::dvec4> net;
  for (const glm::dvec4& p : {glm::dvec4(1, 0, 0, 1), glm::dvec4(w, w, 0, w), glm::dvec4(0, 1, 0, 1)})
    for (double z : {0.0, 1.0}) net.push_back({p.x, p.y, z * p.w, p.w});
  const BezierPatch<4> patch(3, 2, net);
  for (double u : {0.0, 0.3, 0.5, 1.0}) {
    const glm::dvec4 p = patch.evaluate(u, 0.5);
    const glm::dvec3 point = glm::dvec3(p) / p.w;
    const glm::dvec3 n = glm::normalize(patch_normal(patch, u, 0.5));
    // On a cylinder around z the normal is the radial direction (here pointing outwards).
    EXPECT_NEAR(n.x, point.x, 1e-12);
    EXPECT_NEAR(n.y, point.y, 1e-12);
    EXPECT_NEAR(n.z, 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace glint::geometry
