// Mesh export: OBJ + MTL, PLY (binary and ASCII), binary STL, SVG.
#include <glint/geometry/export.h>

#include <cstring>
#include <filesystem>
#include <sstream>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <glint/core/file.h>
#include <glint/geometry/glut_shapes.h>
#include <glint/geometry/nurbs.h>

#include "support/cli_runner.h"

namespace glint::geometry {
namespace {

std::string read(const std::string& path) {
  auto text = read_file(path);
  EXPECT_TRUE(text) << path;
  return text ? *text : std::string();
}

int count_lines_starting(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  int n = 0;
  for (std::string line; std::getline(in, line);)
    if (line.rfind(prefix, 0) == 0) ++n;
  return n;
}

TEST(Export, ObjHasEveryVertexFaceAndItsMaterial) {
  const Mesh cube = glut_platonic(PlatonicSolid::cube, GlutStyle::solid, 2.0);
  const std::string path = test::scratch_path("export_cube.obj");
  MeshMaterial gold;
  gold.name = "gold";
  gold.diffuse = {0.75f, 0.6f, 0.23f};
  gold.shininess = 51.2f;
  gold.maps["map_Kd"] = {"textures/gold leaf.png", "-clamp on"};
  ASSERT_TRUE(write_obj(path, cube, "export_cube.mtl", gold));
  const std::string obj = read(path);
  EXPECT_EQ(count_lines_starting(obj, "v "), 24);
  EXPECT_EQ(count_lines_starting(obj, "vn "), 24);
  EXPECT_EQ(count_lines_starting(obj, "f "), 12);
  EXPECT_NE(obj.find("mtllib export_cube.mtl"), std::string::npos);
  EXPECT_NE(obj.find("usemtl gold"), std::string::npos);
  EXPECT_NE(obj.find("v 1 1 1\n"), std::string::npos);
  EXPECT_NE(obj.find("f 1//1 2//2 3//3\n"), std::string::npos);
  const std::string mtl = read((std::filesystem::path(path).parent_path() / "export_cube.mtl").string());
  EXPECT_NE(mtl.find("newmtl gold"), std::string::npos);
  EXPECT_NE(mtl.find("Kd 0.75 0.600000024 0.230000004"), std::string::npos);
  EXPECT_NE(mtl.find("Ns 51.2000008"), std::string::npos);
  EXPECT_NE(mtl.find("map_Kd -clamp on textures/gold leaf.png\n"), std::string::npos) << mtl;

  // Lines become `l` records (a loop closes on its first vertex).
  const Mesh wire = glut_platonic(PlatonicSolid::tetrahedron, GlutStyle::wire);
  ASSERT_TRUE(write_obj(path, wire, "export_cube.mtl"));
  const std::string lines = read(path);
  EXPECT_EQ(count_lines_starting(lines, "l "), 4);
  EXPECT_NE(lines.find("l 1 2 3 1\n"), std::string::npos);
}

TEST(Export, PlyBinaryAndAsciiDescribeTheSameMesh) {
  const Mesh octa = glut_platonic(PlatonicSolid::octahedron, GlutStyle::solid);
  const std::string ascii_path = test::scratch_path("export_octa_ascii.ply");
  const std::string binary_path = test::scratch_path("export_octa.ply");
  ASSERT_TRUE(write_ply(ascii_path, octa, PlyFormat::ascii));
  ASSERT_TRUE(write_ply(binary_path, octa, PlyFormat::binary));
  const std::string ascii = read(ascii_path), binary = read(binary_path);
  EXPECT_EQ(ascii.rfind("ply\nformat ascii 1.0\n", 0), 0u);
  EXPECT_EQ(binary.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
  EXPECT_NE(ascii.find("element vertex 24\n"), std::string::npos);
  EXPECT_NE(ascii.find("element face 8\n"), std::string::npos);
  EXPECT_NE(ascii.find("\n3 0 1 2\n"), std::string::npos);
  // Binary body: 24 vertices of 6 floats, 8 faces of 1 + 3 × 4 bytes.
  const std::size_t body = binary.size() - (binary.find("end_header\n") + 11);
  EXPECT_EQ(body, 24u * 6 * 4 + 8u * 13);
  float first[3];
  std::memcpy(first, binary.data() + binary.find("end_header\n") + 11, sizeof first);
  EXPECT_EQ(first[0], octa.positions[0].x);
  EXPECT_EQ(first[1], octa.positions[0].y);
  EXPECT_EQ(first[2], octa.positions[0].z);
}

TEST(Export, VertexColorsReachPlyAndObj) {
  Mesh octa = glut_platonic(PlatonicSolid::octahedron, GlutStyle::solid);
  octa.colors.assign(octa.positions.size(), glm::vec4(1, 0.5f, 0, 1));
  octa.colors[0] = glm::vec4(0.2f, 0.4f, 0.6f, 0.8f);
  const std::string ply_path = test::scratch_path("export_colours.ply");
  ASSERT_TRUE(write_ply(ply_path, octa, PlyFormat::ascii));
  const std::string ply = read(ply_path);
  EXPECT_NE(ply.find("property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n"),
            std::string::npos);
  EXPECT_NE(ply.find(" 51 102 153 204\n"), std::string::npos) << ply.substr(0, 600);
  ASSERT_TRUE(write_ply(ply_path, octa, PlyFormat::binary));
  const std::string binary = read(ply_path);
  EXPECT_EQ(binary.size() - (binary.find("end_header\n") + 11), 24u * (6 * 4 + 4) + 8u * 13);

  const std::string obj_path = test::scratch_path("export_colours.obj");
  ASSERT_TRUE(write_obj(obj_path, octa, "export_colours.mtl"));
  const std::string obj = read(obj_path);
  EXPECT_NE(obj.find(" 0.2 0.4 0.6\n"), std::string::npos) << obj.substr(0, 300);
  EXPECT_EQ(count_lines_starting(obj, "v "), 24);
}

TEST(Export, StlHoldsEveryTriangleWithItsFaceNormal) {
  const Mesh ico = glut_platonic(PlatonicSolid::icosahedron, GlutStyle::solid);
  const std::string path = test::scratch_path("export_ico.stl");
  ASSERT_TRUE(write_stl(path, ico));
  const std::string stl = read(path);
  ASSERT_EQ(stl.size(), 84u + 20u * 50);
  std::uint32_t count = 0;
  std::memcpy(&count, stl.data() + 80, 4);
  EXPECT_EQ(count, 20u);
  float record[12];
  std::memcpy(record, stl.data() + 84, sizeof record);
  // The first face's unit normal: freeglut's (0.7608, 0.4702, 0.3416) normalised.
  const glm::vec3 expected = glm::normalize(glm::vec3(0.760845213f, 0.470228202f, 0.341640786f));
  EXPECT_NEAR(record[0], expected.x, 1e-6);
  EXPECT_NEAR(record[1], expected.y, 1e-6);
  EXPECT_NEAR(record[2], expected.z, 1e-6);
  EXPECT_FALSE(write_stl(test::scratch_path("export_lines.stl"), glut_platonic(PlatonicSolid::cube, GlutStyle::wire)));
  EXPECT_FALSE(std::filesystem::exists(test::scratch_path("export_lines.stl")));
}

TEST(Export, SvgDrawsA2DCurve) {
  NurbsCurve circle;
  circle.order = 3;
  circle.knots = {0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1};
  const double w = std::sqrt(0.5);
  const double xy[9][2] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}, {1, 0}};
  for (int i = 0; i < 9; ++i) {
    const double weight = i % 2 ? w : 1;
    circle.points.push_back({xy[i][0] * weight, xy[i][1] * weight, 0, weight});
  }
  auto mesh = tessellate(circle, Sampling{});
  ASSERT_TRUE(mesh);
  const std::string path = test::scratch_path("export_circle.svg");
  ASSERT_TRUE(write_svg(path, mesh_polylines(*mesh)));
  const std::string svg = read(path);
  EXPECT_NE(svg.find("viewBox=\"-1.1 -1.1 2.2 2.2\""), std::string::npos) << svg.substr(0, 200);
  EXPECT_EQ(count_lines_starting(svg, "  <polyline"), 1);
  EXPECT_NE(svg.find("points=\"1,-0 "), std::string::npos);
  EXPECT_FALSE(write_svg(test::scratch_path("export_empty.svg"), {}));
}

}  // namespace
}  // namespace glint::geometry
