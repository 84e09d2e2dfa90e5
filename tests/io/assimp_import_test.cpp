// Other formats through Assimp: small files written here, counts checked.

#include <fstream>

#include <gtest/gtest.h>

#include <glint/io/model.h>

#include "support/cli_runner.h"

namespace glint::io {
namespace {

std::string write(const std::string& name, const std::string& text) {
  const std::string path = test::scratch_path(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(AssimpImport, PlyQuadAndTriangleAreTriangulatedByGlint) {
  const std::string path = write("io_quad.ply",
                                 "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\n"
                                 "property float z\nelement face 2\nproperty list uchar int vertex_indices\n"
                                 "end_header\n0 0 0\n2 0 0\n2 2 0\n0 2 0\n1 3 0\n4 0 1 2 3\n3 3 2 4\n");
  Result<LoadedModel> model = load_model(path);
  ASSERT_TRUE(model.ok()) << model.error().message();
  EXPECT_EQ(
      model->stats.format.find("PLY") != std::string::npos || model->stats.format.find("Stanford") != std::string::npos,
      true)
      << model->stats.format;
  EXPECT_EQ(model->stats.faces, 2u);
  EXPECT_EQ(model->stats.faces_by_degree, (std::map<std::size_t, std::size_t>{{3, 1}, {4, 1}}));
  EXPECT_EQ(model->stats.triangles, 3u);
  EXPECT_EQ(model->stats.bounds_max, glm::vec3(2, 3, 0));
  std::size_t triangles = 0;
  for (const auto& range : model->mesh.ranges) triangles += geometry::triangle_count(range);
  EXPECT_EQ(triangles, 3u);
  for (const glm::vec3& n : model->mesh.normals) EXPECT_NEAR(n.z, 1.0f, 1e-5f);  // generated, facing +z
}

TEST(AssimpImport, StlTriangle) {
  const std::string path = write("io_triangle.stl",
                                 "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                                 "vertex 0 1 0\nendloop\nendfacet\nendsolid t\n");
  Result<LoadedModel> model = load_model(path);
  ASSERT_TRUE(model.ok()) << model.error().message();
  EXPECT_EQ(model->stats.triangles, 1u);
  EXPECT_EQ(model->mesh.positions.size(), 3u);
}

TEST(AssimpImport, ErrorsArePassedOnWithTheFileName) {
  const std::string path = write("io_broken.ply", "ply\nformat ascii 1.0\nelement vertex 3\nend_header\n1 2\n");
  Result<LoadedModel> model = load_model(path);
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.error().where, path);
  EXPECT_EQ(model.error().what.rfind("Assimp could not read it: ", 0), 0u) << model.error().what;
  EXPECT_GT(model.error().what.size(), std::string("Assimp could not read it: ").size());
  Result<LoadedModel> missing = load_model(test::scratch_path("io_no_such_model.ply"));
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().what, "no such file");
}

}  // namespace
}  // namespace glint::io
