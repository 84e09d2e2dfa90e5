// The evaluator API's OpenGL semantics: validation errors, grids, attributes, automatic normals.
#include <glint/geometry/evaluator.h>

#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <glint/geometry/bezier.h>

namespace glint::geometry {
namespace {

std::vector<float> line_points(int order) {
  std::vector<float> p;
  for (int i = 0; i < order; ++i) {
    p.push_back(float(i));
    p.push_back(float(i * i) / 10.f);
    p.push_back(std::sin(float(i)));
  }
  return p;
}

TEST(Evaluators, RefuseWhatOpenGLRefuses) {
  Evaluators gl;
  const std::vector<float> p = line_points(40);
  EXPECT_EQ(gl.map1(MapTarget::vertex3, 0, 1, 3, 0, p).error, GlError::invalid_value);   // order 0
  EXPECT_EQ(gl.map1(MapTarget::vertex3, 0, 1, 3, 31, p).error, GlError::invalid_value);  // above Mesa's 30
  EXPECT_EQ(gl.map1(MapTarget::vertex3, 0, 1, 3, 30, p).error, GlError::none);
  EXPECT_EQ(gl.map1(MapTarget::vertex3, 0, 1, 2, 4, p).error, GlError::invalid_value);  // stride < 3
  EXPECT_EQ(gl.map1(MapTarget::vertex4, 0, 1, 3, 4, p).error, GlError::invalid_value);  // stride < 4
  EXPECT_EQ(gl.map1(MapTarget::vertex3, 2, 2, 3, 4, p).error, GlError::invalid_value);  // u1 == u2
  EXPECT_EQ(gl.map1(static_cast<MapTarget>(42), 0, 1, 3, 4, p).error, GlError::invalid_enum);
  EXPECT_EQ(gl.map1(MapTarget::vertex3, 0, 1, 3, 4, std::span<const float>(p).first(11)).error,
            GlError::invalid_value);  // needs 3 × 3 + 3 floats
  EXPECT_EQ(gl.map2(MapTarget::vertex3, 0, 1, 3, 4, 0, 0, 12, 2, p).error, GlError::invalid_value);  // v1 == v2
  EXPECT_EQ(gl.map2(MapTarget::vertex3, 0, 1, 3, 4, 0, 1, 2, 2, p).error, GlError::invalid_value);   // vstride
  EXPECT_EQ(gl.map2(MapTarget::vertex3, 0, 1, 3, 4, 0, 1, 12, 0, p).error, GlError::invalid_value);  // vorder
  EXPECT_EQ(gl.map_grid1(0, 0, 1).error, GlError::invalid_value);
  EXPECT_EQ(gl.map_grid2(4, 0, 1, 0, 0, 1).error, GlError::invalid_value);
  Mesh mesh;
  EXPECT_EQ(gl.eval_mesh1(EvalMeshMode::fill, 0, 4, mesh).error, GlError::invalid_enum);
  const GlStatus order = gl.map1(MapTarget::vertex3, 0, 1, 3, 0, p);
  EXPECT_NE(order.message.find("order 0"), std::string::npos) << order.message;
}

TEST(Evaluators, AFailedCallLeavesTheMapAsItWas) {
  Evaluators gl;
  const std::vector<float> p = line_points(3);
  ASSERT_TRUE(gl.map1(MapTarget::vertex3, 0, 1, 3, 3, p));
  gl.enable_map1(MapTarget::vertex3, true);
  const auto before = gl.eval_coord1(0.5);
  EXPECT_FALSE(gl.map1(MapTarget::vertex3, 0, 1, 3, 0, p));
  EXPECT_EQ(gl.eval_coord1(0.5)->position, before->position);
}

TEST(Evaluators, NothingIsDrawnWithoutAnEnabledVertexMap) {
  Evaluators gl;
  const std::vector<float> p = line_points(3);
  ASSERT_TRUE(gl.map1(MapTarget::vertex3, 0, 1, 3, 3, p));
  EXPECT_FALSE(gl.eval_coord1(0.5).has_value());
  Mesh mesh;
  EXPECT_TRUE(gl.eval_mesh1(EvalMeshMode::line, 0, 4, mesh));
  EXPECT_TRUE(mesh.ranges.empty());
}

TEST(Evaluators, Map1MatchesDeCasteljauOverTheDomainForEveryOrder) {
  for (int order = 1; order <= max_eval_order; ++order) {
    const std::vector<float> p = line_points(order);
    Evaluators gl;
    ASSERT_TRUE(gl.map1(MapTarget::vertex3, -1, 3, 3, order, p));
    gl.enable_map1(MapTarget::vertex3, true);
    std::vector<glm::dvec3> control;
    for (int i = 0; i < order; ++i) control.push_back({p[3 * i], p[3 * i + 1], p[3 * i + 2]});
    const BezierCurve<3> curve(control);
    for (double u : {-1.0, 0.0, 1.0, 2.5, 3.0}) {
      const glm::dvec3 expected = curve.evaluate((u + 1) / 4);
      EXPECT_LT(glm::distance(glm::dvec3(gl.eval_coord1(u)->position), expected), 1e-9) << "order " << order;
    }
  }
}

TEST(Evaluators, GridPointNLandsExactlyOnU2) {
  Evaluators gl;
  const std::vector<float> p = line_points(4);
  ASSERT_TRUE(gl.map1(MapTarget::vertex3, 0.1, 0.7, 3, 4, p));
  gl.enable_map1(MapTarget::vertex3, true);
  for (int n : {1, 3, 7, 10, 49, 1000}) {
    ASSERT_TRUE(gl.map_grid1(n, 0.1, 0.7));
    EXPECT_EQ(gl.grid_u1(n), 0.7);
    EXPECT_EQ(gl.grid_u1(0), 0.1);
    // ... so the curve's last grid vertex is exactly its last control point.
    EXPECT_EQ(gl.eval_point1(n)->position, glm::dvec4(p[9], p[10], p[11], 1));
    Mesh mesh;
    ASSERT_TRUE(gl.eval_mesh1(EvalMeshMode::line, 0, n, mesh));
    ASSERT_EQ(mesh.positions.size(), std::size_t(n + 1));
    EXPECT_EQ(mesh.positions.back(), glm::vec3(p[9], p[10], p[11]));
    EXPECT_EQ(mesh.ranges[0].type, Primitive::line_strip);
  }
  ASSERT_TRUE(gl.map_grid2(3, 0, 0.3, 7, 1, 0.2));
  EXPECT_EQ(gl.grid_u2(3), 0.3);
  EXPECT_EQ(gl.grid_v2(7), 0.2);
}

TEST(Evaluators, AttributesComeFromMapsOrTheCurrentValues) {
  Evaluators gl;
  const std::vector<float> vertices = {0, 0, 0, 1, 0, 0};
  const std::vector<float> colors = {1, 0, 0, 1, 0, 0, 1, 1};
  const std::vector<float> tex = {0, 1};
  ASSERT_TRUE(gl.map1(MapTarget::vertex3, 0, 1, 3, 2, vertices));
  ASSERT_TRUE(gl.map1(MapTarget::color4, 0, 1, 4, 2, colors));
  ASSERT_TRUE(gl.map1(MapTarget::texture_coord1, 0, 1, 1, 2, tex));
  gl.enable_map1(MapTarget::vertex3, true);
  gl.set_current_color({0.5, 0.5, 0.5, 1});
  gl.set_current_normal({0, 1, 0});
  auto plain = gl.eval_coord1(0.25);
  EXPECT_FALSE(plain->has_color);
  EXPECT_EQ(plain->color, glm::dvec4(0.5, 0.5, 0.5, 1));
  EXPECT_EQ(plain->normal, glm::dvec3(0, 1, 0));
  gl.enable_map1(MapTarget::color4, true);
  gl.enable_map1(MapTarget::texture_coord1, true);
  auto mapped = gl.eval_coord1(0.25);
  EXPECT_TRUE(mapped->has_color);
  EXPECT_NEAR(mapped->color.r, 0.75, 1e-15);
  EXPECT_NEAR(mapped->color.b, 0.25, 1e-15);
  EXPECT_NEAR(mapped->texcoord.s, 0.25, 1e-15);
  EXPECT_EQ(mapped->texcoord.q, 1.0);
  // Evaluation leaves the current values alone.
  gl.enable_map1(MapTarget::color4, false);
  EXPECT_EQ(gl.eval_coord1(0.25)->color, glm::dvec4(0.5, 0.5, 0.5, 1));
}

TEST(Evaluators, AutoNormalIsTheNormalisedCrossProduct) {
  // A paraboloid patch over [0, 2] x [-1, 1].
  std::vector<float> net;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      net.push_back(float(i));
      net.push_back(float(j));
      net.push_back(float((i - 1) * (i - 1) + (j - 1) * (j - 1)));
    }
  Evaluators gl;
  ASSERT_TRUE(gl.map2(MapTarget::vertex3, 0, 2, 9, 3, -1, 1, 3, 3, net));
  gl.enable_map2(MapTarget::vertex3, true);
  gl.set_auto_normal(true);
  std::vector<glm::dvec3> control;
  for (std::size_t k = 0; k < net.size(); k += 3) control.push_back({net[k], net[k + 1], net[k + 2]});
  const BezierPatch<3> patch(3, 3, control);
  for (double u : {0.0, 0.5, 1.3, 2.0})
    for (double v : {-1.0, 0.2, 1.0}) {
      const auto vertex = gl.eval_coord2(u, v);
      const glm::dvec3 expected = glm::normalize(patch_normal(patch, u / 2, (v + 1) / 2));
      EXPECT_LT(glm::distance(vertex->normal, expected), 1e-12);
      EXPECT_LT(glm::distance(glm::dvec3(vertex->position), patch.evaluate(u / 2, (v + 1) / 2)), 1e-12);
    }
  // Auto normals replace a normal map; without them the normal map is used.
  const std::vector<float> normals(27, 0.f);
  ASSERT_TRUE(gl.map2(MapTarget::normal, 0, 2, 9, 3, -1, 1, 3, 3, normals));
  gl.enable_map2(MapTarget::normal, true);
  EXPECT_GT(glm::length(gl.eval_coord2(1, 0)->normal), 0.99);
  gl.set_auto_normal(false);
  EXPECT_EQ(glm::length(gl.eval_coord2(1, 0)->normal), 0.0);
}

TEST(Evaluators, RationalAutoNormalIsThatOfTheProjectedSurface) {
  // A quarter cylinder, rational quadratic along u, linear along v.
  const float w = float(std::sqrt(0.5));
  const std::vector<float> net = {1, 0, 0, 1, 1, 0, 1, 1, w, w, 0, w, w, w, w, w, 0, 1, 0, 1, 0, 1, 1, 1};
  Evaluators gl;
  ASSERT_TRUE(gl.map2(MapTarget::vertex4, 0, 1, 8, 3, 0, 1, 4, 2, net));
  gl.enable_map2(MapTarget::vertex4, true);
  gl.set_auto_normal(true);
  for (double u : {0.0, 0.25, 0.5, 1.0}) {
    const auto vertex = gl.eval_coord2(u, 0.5);
    const glm::dvec3 p = glm::dvec3(vertex->position) / vertex->position.w;
    EXPECT_NEAR(glm::length(glm::dvec2(p)), 1.0, 1e-7);
    EXPECT_NEAR(vertex->normal.x, p.x, 1e-7);
    EXPECT_NEAR(vertex->normal.y, p.y, 1e-7);
  }
}

TEST(Evaluators, EvalMesh2FillIsMesasTriangleStrips) {
  std::vector<float> net;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      net.push_back(float(i));
      net.push_back(float(j));
      net.push_back(0);
    }
  Evaluators gl;
  ASSERT_TRUE(gl.map2(MapTarget::vertex3, 0, 1, 6, 2, 0, 1, 3, 2, net));
  gl.enable_map2(MapTarget::vertex3, true);
  ASSERT_TRUE(gl.map_grid2(4, 0, 1, 3, 0, 1));
  Mesh fill, line, points;
  ASSERT_TRUE(gl.eval_mesh2(EvalMeshMode::fill, 0, 4, 0, 3, fill));
  ASSERT_EQ(fill.ranges.size(), 3u);  // one strip per v step
  EXPECT_EQ(fill.ranges[0].type, Primitive::triangle_strip);
  EXPECT_EQ(fill.ranges[0].count, 10u);
  // The strip alternates (u_i, v_j) and (u_i, v_j+1).
  EXPECT_EQ(fill.positions[0], glm::vec3(0, 0, 0));
  EXPECT_NEAR(fill.positions[1].y, 1.0f / 3, 1e-7);
  EXPECT_NEAR(fill.positions[2].x, 0.25f, 1e-7);
  ASSERT_TRUE(gl.eval_mesh2(EvalMeshMode::line, 0, 4, 0, 3, line));
  EXPECT_EQ(line.ranges.size(), 4u + 5u);  // rows of constant v, then columns of constant u
  ASSERT_TRUE(gl.eval_mesh2(EvalMeshMode::point, 1, 3, 1, 2, points));
  EXPECT_EQ(points.positions.size(), 6u);
}

}  // namespace
}  // namespace glint::geometry
