// Triangulation and the OBJ -> mesh conversion, checked against closed-form answers.

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <glint/io/model.h>
#include <glint/io/triangulate.h>

namespace glint::io {
namespace {

double signed_area_xy(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  return 0.5 * ((double(b.x) - a.x) * (double(c.y) - a.y) - (double(b.y) - a.y) * (double(c.x) - a.x));
}

double polygon_area_xy(const std::vector<glm::vec3>& p) {
  double sum = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const glm::vec3& a = p[i];
    const glm::vec3& b = p[(i + 1) % p.size()];
    sum += double(a.x) * b.y - double(b.x) * a.y;
  }
  return 0.5 * sum;
}

// Every triangle keeps the polygon's winding and together they cover its area exactly.
void expect_exact_cover(const std::vector<glm::vec3>& polygon) {
  std::vector<std::uint32_t> triangles;
  triangulate_polygon(polygon, triangles);
  ASSERT_EQ(triangles.size(), 3 * (polygon.size() - 2));
  double total = 0.0;
  for (std::size_t t = 0; t < triangles.size(); t += 3) {
    const double area = signed_area_xy(polygon[triangles[t]], polygon[triangles[t + 1]], polygon[triangles[t + 2]]);
    EXPECT_GE(area, -1e-9) << "triangle " << t / 3 << " is inverted";
    total += area;
  }
  EXPECT_NEAR(total, polygon_area_xy(polygon), 1e-6);
}

TEST(Triangulate, ConvexPolygonIsAFan) {
  std::vector<glm::vec3> hexagon;
  for (int i = 0; i < 6; ++i) {
    const double a = i * std::numbers::pi / 3;
    hexagon.emplace_back(std::cos(a), std::sin(a), 0.0);
  }
  std::vector<std::uint32_t> triangles;
  triangulate_polygon(hexagon, triangles);
  EXPECT_EQ(triangles, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5}));
  expect_exact_cover(hexagon);
}

TEST(Triangulate, ConcaveElevenGonIsEarClipped) {
  // A comb-like 11-gon: a fan from vertex 0 would leave the polygon (its
  // triangle 0-3-4 is inverted); the ears must cover exactly its area.
  const std::vector<glm::vec3> comb{{0, 0, 0}, {5, 0, 0}, {5, 3, 0}, {4, 3, 0}, {4, 1, 0}, {3, 1, 0},
                                    {3, 3, 0}, {2, 3, 0}, {2, 1, 0}, {1, 1, 0}, {1, 3, 0}};
  EXPECT_NEAR(polygon_area_xy(comb), 9.5, 1e-12);
  expect_exact_cover(comb);
}

TEST(Triangulate, ConcavePolygonOnATiltedPlane) {
  // An L shape rotated out of the xy plane: triangulated on its best-fit
  // plane, the triangles' 3D areas add up to the L's area (3).
  const std::vector<glm::vec2> l_shape{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  std::vector<glm::vec3> tilted;
  for (const glm::vec2& p : l_shape) tilted.emplace_back(p.x, p.y * 0.6f, p.y * 0.8f);
  std::vector<std::uint32_t> triangles;
  triangulate_polygon(tilted, triangles);
  ASSERT_EQ(triangles.size(), 12u);
  const glm::vec3 normal = glm::normalize(newell_normal(tilted));
  double area = 0.0;
  for (std::size_t t = 0; t < triangles.size(); t += 3) {
    const glm::vec3 c =
        glm::cross(tilted[triangles[t + 1]] - tilted[triangles[t]], tilted[triangles[t + 2]] - tilted[triangles[t]]);
    EXPECT_GT(glm::dot(c, normal), 0.0f);
    area += 0.5 * glm::length(c);
  }
  EXPECT_NEAR(area, 3.0, 1e-5);
}

TEST(MeshConversion, SmoothingGroupsAverageNormalsAndOffIsFlat) {
  // Two unit squares meeting at a right angle along the x axis edge.
  const std::string text =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 -1\nv 1 0 -1\n"
      "s 1\nf 1 2 3 4\nf 5 6 2 1\n";
  Result<ObjModel> model = parse_obj(text, "m.obj");
  ASSERT_TRUE(model.ok());
  const geometry::Mesh smooth = to_mesh(*model);
  // Shared positions 1 and 2 become one vertex each: 6 vertices in all.
  ASSERT_EQ(smooth.positions.size(), 6u);
  const float r = 1.0f / std::sqrt(2.0f);
  for (std::size_t v = 0; v < smooth.positions.size(); ++v) {
    const glm::vec3 p = smooth.positions[v];
    const glm::vec3 n = smooth.normals[v];
    if (p.y == 0.0f && p.z == 0.0f) {
      EXPECT_NEAR(n.y, -r, 1e-6f);  // (0, -1, 0) and (0, 0, 1) averaged
      EXPECT_NEAR(n.z, r, 1e-6f);
    } else if (p.z == 0.0f) {
      EXPECT_EQ(n, glm::vec3(0, 0, 1));
    } else {
      EXPECT_EQ(n, glm::vec3(0, -1, 0));
    }
  }
  Result<ObjModel> flat_model =
      parse_obj("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 -1\nv 1 0 -1\nf 1 2 3 4\nf 5 6 2 1\n", "m.obj");
  ASSERT_TRUE(flat_model.ok());
  const geometry::Mesh flat = to_mesh(*flat_model);
  ASSERT_EQ(flat.positions.size(), 8u);  // no sharing across a hard edge
  EXPECT_EQ(flat.normals[0], glm::vec3(0, 0, 1));
  EXPECT_EQ(flat.normals[4], glm::vec3(0, -1, 0));
}

TEST(MeshConversion, CornersBecomeVerticesAndRangesFollowMaterialsAndObjects) {
  const std::string text =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
      "o a\nusemtl red\nf 1/1/1 2/2/1 3/3/1 4/4/1\nusemtl blue\nf 1/1/1 3/3/1 4/4/1\no b\nl 1 2 3\np 4\n";
  ObjOptions options;
  options.read_materials = false;
  Result<ObjModel> model = parse_obj(text, "m.obj", options);
  ASSERT_TRUE(model.ok());
  const geometry::Mesh mesh = to_mesh(*model);
  // 4 face corners shared (same v/vt/vn), then the line/point vertices with GL's default normal.
  EXPECT_EQ(mesh.positions.size(), 8u);
  ASSERT_EQ(mesh.texcoords.size(), mesh.positions.size());
  EXPECT_EQ(mesh.texcoords[2], glm::vec2(1, 1));
  ASSERT_EQ(mesh.ranges.size(), 4u);
  EXPECT_EQ(mesh.ranges[0].type, geometry::Primitive::triangles);
  EXPECT_EQ(mesh.ranges[0].count, 6u);
  EXPECT_EQ(mesh.ranges[0].material, 0u);
  EXPECT_EQ(mesh.ranges[1].count, 3u);
  EXPECT_EQ(mesh.ranges[1].material, 1u);
  EXPECT_EQ(mesh.ranges[2].type, geometry::Primitive::lines);
  EXPECT_EQ(mesh.ranges[2].count, 4u);  // a 3-point polyline is 2 segments
  EXPECT_EQ(mesh.ranges[3].type, geometry::Primitive::points);
  EXPECT_EQ(mesh.normals[mesh.indices[mesh.ranges[3].first]], glm::vec3(0, 0, 1));
  ASSERT_EQ(mesh.objects.size(), 2u);  // a: two face ranges; b: a line range and a point range
  EXPECT_EQ(mesh.objects[0].name, "a");
  EXPECT_EQ(mesh.objects[0].range_count, 2u);
  EXPECT_EQ(mesh.objects[1].name, "b");
  EXPECT_EQ(mesh.objects[1].first_range, 2u);
  EXPECT_EQ(mesh.objects[1].range_count, 2u);
  EXPECT_EQ(mesh.materials.size(), 2u);
  EXPECT_EQ(mesh.ranges[2].material, 1u);  // usemtl blue still holds for the line
  // Faces before any usemtl get an appended default material.
  Result<ObjModel> plain = parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nusemtl x\nf 1 2 3\n", "m.obj", options);
  ASSERT_TRUE(plain.ok());
  const geometry::Mesh plain_mesh = to_mesh(*plain);
  ASSERT_EQ(plain_mesh.materials.size(), 2u);
  EXPECT_EQ(plain_mesh.materials[1].name, "default");
  EXPECT_EQ(plain_mesh.ranges[0].material, 1u);
  EXPECT_EQ(plain_mesh.ranges[1].material, 0u);
}

TEST(MeshConversion, SameMeshForAnyThreadCount) {
  // A 130 x 130 grid (33282 triangles, several parallel blocks): the top
  // half in smoothing group 1 shares its vertices, the bottom half is flat,
  // and one row of quads has file normals.
  constexpr int n = 130;
  std::string text;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      text += "v " + std::to_string(i) + " " + std::to_string(j) + " " + std::to_string((i * j) % 7) + "\n";
    }
  }
  text += "vn 0 0 1\n";
  const auto corner = [&](int i, int j) { return std::to_string(j * n + i + 1); };
  for (int j = 0; j + 1 < n; ++j) {
    text += j < n / 2 ? "s 1\n" : "s off\n";
    for (int i = 0; i + 1 < n; ++i) {
      if (j == n / 4) {
        text += "f " + corner(i, j) + "//1 " + corner(i + 1, j) + "//1 " + corner(i + 1, j + 1) + "//1 " +
                corner(i, j + 1) + "//1\n";
      } else {
        text += "f " + corner(i, j) + " " + corner(i + 1, j) + " " + corner(i + 1, j + 1) + "\n";
        text += "f " + corner(i, j) + " " + corner(i + 1, j + 1) + " " + corner(i, j + 1) + "\n";
      }
    }
  }
  Result<ObjModel> model = parse_obj(text, "grid.obj");
  ASSERT_TRUE(model.ok()) << model.error().message();
  const geometry::Mesh one = to_mesh(*model, nullptr, 1);
  // Face rows 0..64 are smooth and touch vertex rows 0..65: one vertex per
  // position. The quads of row 32 add one per position of vertex rows 32
  // and 33 (a file normal is another vertex). Flat rows 65..128 have 3 per
  // triangle.
  const std::size_t smooth_vertices = (n / 2 + 1) * n, file_normal_vertices = 2 * n;
  const std::size_t flat_triangles = (n - 1 - n / 2) * 2 * (n - 1);
  EXPECT_EQ(one.positions.size(), smooth_vertices + file_normal_vertices + 3 * flat_triangles);
  EXPECT_EQ(one.indices.size(), 3u * 2 * (n - 1) * (n - 1));
  for (const unsigned threads : {2u, 3u}) {
    const geometry::Mesh other = to_mesh(*model, nullptr, threads);
    EXPECT_EQ(other.positions, one.positions);
    EXPECT_EQ(other.normals, one.normals);
    EXPECT_EQ(other.indices, one.indices);
  }
}

TEST(MeshConversion, StatsCountFacesByDegree) {
  Result<ObjModel> model = parse_obj(
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 2 0\nf 1 2 3\nf 1 2 3 4\nf 1 2 3 5 4\nl 1 2 3\np 1 2\n", "m.obj");
  ASSERT_TRUE(model.ok());
  const ModelStats stats = obj_stats(*model);
  EXPECT_EQ(stats.faces, 3u);
  EXPECT_EQ(stats.faces_by_degree, (std::map<std::size_t, std::size_t>{{3, 1}, {4, 1}, {5, 1}}));
  EXPECT_EQ(stats.triangles, 1u + 2u + 3u);
  EXPECT_EQ(stats.lines, 1u);
  EXPECT_EQ(stats.line_segments, 2u);
  EXPECT_EQ(stats.points, 2u);
  EXPECT_EQ(stats.bounds_max, glm::vec3(1, 2, 0));
  const geometry::Mesh mesh = to_mesh(*model);
  std::size_t triangles = 0;
  for (const auto& range : mesh.ranges) triangles += geometry::triangle_count(range);
  EXPECT_EQ(triangles, stats.triangles);
}

}  // namespace
}  // namespace glint::io
