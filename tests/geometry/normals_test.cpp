// Vertex normals: the course's average of face normals, its weighted variants,
// and the choice of faces by crease angle or smoothing groups.
#include <glint/geometry/normals.h>

#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <glint/geometry/glut_shapes.h>

namespace glint::geometry {
namespace {

Mesh triangles(const std::vector<glm::vec3>& points, const std::vector<std::uint32_t>& faces) {
  Mesh m;
  m.positions = points;
  m.indices = faces;
  m.ranges.push_back({Primitive::triangles, 0, std::uint32_t(faces.size()), 0});
  return m;
}

// The distinct normals a position carries in the result.
std::vector<glm::vec3> normals_at(const Mesh& m, const glm::vec3& position) {
  std::vector<glm::vec3> out;
  for (std::uint32_t i : m.indices) {
    if (m.positions[i] != position) continue;
    bool seen = false;
    for (const auto& n : out) seen = seen || glm::distance(n, m.normals[i]) < 1e-6f;
    if (!seen) out.push_back(m.normals[i]);
  }
  return out;
}

bool contains(const std::vector<glm::vec3>& normals, const glm::vec3& expected) {
  for (const auto& n : normals)
    if (glm::distance(n, expected) < 1e-6f) return true;
  return false;
}

// The saddle of the course: P0 in the middle of P1 .. P4. The surface is
// smooth over P4, P0 and P2 (each side's two faces meet at 10°), while the
// line through P1, P0 and P3 is an abrupt edge (the two sides meet at 126°).
//   F1 = P0 P2 P1, F2 = P0 P3 P2 (around P2); F3 = P0 P4 P3, F4 = P0 P1 P4 (around P4).
const glm::vec3 P0{0, 0, 0}, P1{0, 1, -0.2f}, P2{1, 0, 2}, P3{0, -1, -0.2f}, P4{-1, 0, 2};
Mesh saddle() { return triangles({P0, P1, P2, P3, P4}, {0, 2, 1, 0, 3, 2, 0, 4, 3, 0, 1, 4}); }

TEST(VertexNormals, SaddleIsSmoothAcrossP4P0P2AndCreasedAtP1P3) {
  NormalOptions creased;
  creased.crease_angle_degrees = 60;
  const Mesh m = smooth_normals(saddle(), creased);
  // At P0: one normal for the P2 side (F1, F2), one for the P4 side (F3, F4).
  const auto at_p0 = normals_at(m, P0);
  ASSERT_EQ(at_p0.size(), 2u);
  EXPECT_TRUE(contains(at_p0, glm::normalize(glm::vec3(-2, 0, 1))));
  EXPECT_TRUE(contains(at_p0, glm::normalize(glm::vec3(2, 0, 1))));
  // P2 and P4 are inside a smooth side: one averaged normal each.
  ASSERT_EQ(normals_at(m, P2).size(), 1u);
  EXPECT_LT(glm::distance(normals_at(m, P2)[0], glm::normalize(glm::vec3(-2, 0, 1))), 1e-6f);
  ASSERT_EQ(normals_at(m, P4).size(), 1u);
  // P1 and P3 sit on the abrupt edge: each face keeps its own normal there.
  const auto at_p1 = normals_at(m, P1);
  ASSERT_EQ(at_p1.size(), 2u);
  EXPECT_TRUE(contains(at_p1, face_normal(P0, P2, P1)));
  EXPECT_TRUE(contains(at_p1, face_normal(P0, P1, P4)));
  EXPECT_EQ(normals_at(m, P3).size(), 2u);

  // With no crease limit the course's plain average smooths everything: at P0 it is straight up.
  const Mesh smooth = smooth_normals(saddle());
  ASSERT_EQ(normals_at(smooth, P0).size(), 1u);
  EXPECT_LT(glm::distance(normals_at(smooth, P0)[0], glm::vec3(0, 0, 1)), 1e-6f);
}

TEST(VertexNormals, AreaAndAngleWeightsHaveTheirClosedForms) {
  // Two faces at the origin: A in z = 0 (area 1, angle 90°), B in x = 0 (area 1/2, angle atan(1/2)).
  const Mesh m = triangles({{0, 0, 0}, {2, 0, 0}, {0, 1, 0}, {0, 2, 1}}, {0, 1, 2, 0, 2, 3});
  auto origin_normal = [&](NormalWeighting w) {
    NormalOptions o;
    o.weighting = w;
    return normals_at(smooth_normals(m, o), {0, 0, 0}).at(0);
  };
  const double pi = std::acos(-1.0);
  EXPECT_LT(glm::distance(origin_normal(NormalWeighting::uniform), glm::normalize(glm::vec3(1, 0, 1))), 1e-6f);
  EXPECT_LT(glm::distance(origin_normal(NormalWeighting::area), glm::normalize(glm::vec3(0.5f, 0, 1))), 1e-6f);
  const glm::vec3 angle = glm::normalize(glm::vec3(float(std::atan(0.5)), 0, float(pi / 2)));
  EXPECT_LT(glm::distance(origin_normal(NormalWeighting::angle), angle), 1e-6f);
}

TEST(VertexNormals, SmoothingGroupsChooseTheFacesThatShare) {
  const Mesh cube = glut_platonic(PlatonicSolid::cube, GlutStyle::solid, 2.0);
  const glm::vec3 corner{1, 1, 1};
  NormalOptions one_group;
  one_group.smoothing_groups.assign(12, 1u);
  const auto smooth = normals_at(smooth_normals(cube, one_group), corner);
  ASSERT_EQ(smooth.size(), 1u);
  EXPECT_LT(glm::distance(smooth[0], glm::normalize(corner)), 1e-6f);
  NormalOptions flat;
  flat.smoothing_groups.assign(12, 0u);  // group 0: never smoothed
  const auto faceted = normals_at(smooth_normals(cube, flat), corner);
  EXPECT_EQ(faceted.size(), 3u);
  EXPECT_TRUE(contains(faceted, {1, 0, 0}));
  // By crease angle: the cube's 90° edges are creases below 90°, smooth above.
  NormalOptions crease;
  crease.crease_angle_degrees = 89;
  EXPECT_EQ(normals_at(smooth_normals(cube, crease), corner).size(), 3u);
  crease.crease_angle_degrees = 91;
  EXPECT_EQ(normals_at(smooth_normals(cube, crease), corner).size(), 1u);
}

TEST(VertexNormals, TriangulatesEveryFilledPrimitiveAsGL) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 2, 0}, {1, 2, 0}};
  m.indices = {0, 1, 2, 3, 4, 5};
  m.ranges = {{Primitive::triangle_strip, 0, 6, 0},
              {Primitive::quad_strip, 0, 6, 0},
              {Primitive::polygon, 0, 4, 0},
              {Primitive::line_strip, 0, 6, 0}};
  const auto tris = triangulate_ranges(m);
  EXPECT_EQ(tris.size(), (4 + 4 + 2) * 3u);
  // Every strip triangle keeps the strip's winding (counter-clockwise here).
  for (std::size_t k = 0; k < 8 * 3; k += 3)
    EXPECT_GT(face_normal(m.positions[tris[k]], m.positions[tris[k + 1]], m.positions[tris[k + 2]]).z, 0.0f);
}

}  // namespace
}  // namespace glint::geometry
