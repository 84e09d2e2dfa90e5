// glint mesh: every scene type to OBJ, PLY, STL or SVG, with the renderer's
// own positions and normals; bad parameters are errors naming the flag.
#include <cstring>
#include <filesystem>
#include <sstream>

#include <gtest/gtest.h>

#include <glint/core/file.h>
#include <glint/geometry/quadrics.h>
#include <glint/geometry/teapot.h>

#include "support/cli_runner.h"

namespace glint::test {
namespace {

std::string contents(const std::string& path) {
  auto text = read_file(path);
  return text ? *text : std::string();
}

int count_prefix(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  int n = 0;
  for (std::string line; std::getline(in, line);)
    if (line.rfind(prefix, 0) == 0) ++n;
  return n;
}

TEST(MeshCommand, WritesGluSphereVertexForVertex) {
  const std::string out = scratch_path("mesh_sphere.obj");
  const CliRun run = run_glint({"mesh", "sphere", "--radius", "1", "--slices", "32", "--stacks", "16", "-o", out});
  ASSERT_EQ(run.exit_status, 0) << run.err;
  const std::string obj = contents(out);
  glm::vec3 current(0, 0, 1);
  auto sphere = geometry::glu_sphere(1, 32, 16, {}, current);
  ASSERT_TRUE(sphere);
  EXPECT_EQ(count_prefix(obj, "v "), int(sphere->positions.size()));
  EXPECT_EQ(count_prefix(obj, "vn "), int(sphere->normals.size()));
  // The first vertex GLU sends, printed to round-trip exactly.
  std::istringstream in(obj.substr(obj.find("\nv ") + 3));
  float x = 0, y = 0, z = 0;
  in >> x >> y >> z;
  EXPECT_EQ(glm::vec3(x, y, z), sphere->positions[0]);
  EXPECT_TRUE(std::filesystem::exists(scratch_path("mesh_sphere.mtl")));
  EXPECT_NE(contents(scratch_path("mesh_sphere.mtl")).find("newmtl sphere"), std::string::npos);
}

TEST(MeshCommand, WritesTheTeapotAsStlAndPly) {
  const std::string stl = scratch_path("mesh_teapot.stl");
  CliRun run = run_glint({"mesh", "teapot", "--size", "2", "-o", stl});
  ASSERT_EQ(run.exit_status, 0) << run.err;
  const std::string data = contents(stl);
  std::uint32_t triangles = 0;
  ASSERT_GE(data.size(), 84u);
  std::memcpy(&triangles, data.data() + 80, 4);
  EXPECT_EQ(triangles, 32u * 7 * 7 * 2);
  EXPECT_EQ(data.size(), 84u + 50u * triangles);

  const std::string ply = scratch_path("mesh_teapot.ply");
  run = run_glint({"mesh", "teapot", "--size=2", "--ascii", "-o", ply});
  ASSERT_EQ(run.exit_status, 0) << run.err;
  const std::string text = contents(ply);
  EXPECT_NE(text.find("format ascii 1.0"), std::string::npos);
  EXPECT_NE(text.find("element vertex 2048\n"), std::string::npos);
  const glm::vec3 first = geometry::glut_teapot(2, geometry::GlutStyle::solid).positions[0];
  std::istringstream body(text.substr(text.find("end_header\n") + 11));
  glm::vec3 read;
  body >> read.x >> read.y >> read.z;
  EXPECT_EQ(read, first);
}

TEST(MeshCommand, TakesJsonValuedParametersAndWritesCurvesAsSvg) {
  const std::string svg = scratch_path("mesh_curve.svg");
  const CliRun run = run_glint(
      {"mesh", "bezierCurve", "--controlPoints", "[[0,0,0],[1,2,0],[3,2,0],[4,0,0]]", "--grid", "16", "-o", svg});
  ASSERT_EQ(run.exit_status, 0) << run.err;
  const std::string text = contents(svg);
  EXPECT_NE(text.find("<polyline"), std::string::npos);
  EXPECT_NE(text.find("points=\"0,-0 "), std::string::npos);
}

TEST(MeshCommand, RecomputesNormalsByCreaseAngle) {
  const std::string out = scratch_path("mesh_cube_smooth.obj");
  const CliRun run = run_glint({"mesh", "cube", "--size", "2", "--crease", "180", "-o", out});
  ASSERT_EQ(run.exit_status, 0) << run.err;
  // All faces smoothed: one vertex (and one normal) per corner.
  EXPECT_EQ(count_prefix(contents(out), "v "), 8);
  EXPECT_NE(contents(out).find("vn 0.577350259 0.577350259 0.577350259"), std::string::npos);
}

struct BadCase {
  std::vector<std::string> args;
  std::string message;
};

TEST(MeshCommand, RefusesBadParametersNamingTheFlag) {
  const std::string out = scratch_path("mesh_never.obj");
  const BadCase cases[] = {
      {{"mesh", "sphere", "--slices", "1", "-o", out}, "glint: --slices: expected an integer >= 2, got 1\n"},
      {{"mesh", "bezierCurve", "--controlPoints", "[]", "-o", out},
       "glint: --controlPoints: expected 1 to 30 control points (the curve's order, GL's limit 30), got an array "
       "of 0\n"},
      {{"mesh", "nurbsCurve", "--order", "0", "--knots", "[0,1]", "--controlPoints", "[[0,0,0]]", "-o", out},
       "glint: --order: expected an integer >= 1, got 0\n"},
      {{"mesh", "nurbsCurve", "--order", "2", "--knots", "[0,0,1,0.5,1]", "--controlPoints",
        "[[0,0,0],[1,0,0],[2,0,0]]", "-o", out},
       "glint: --knots: decreasing knot sequence: knot 3 (0.5) is less than knot 2 (1)\n"},
      {{"mesh", "bezierSurface", "--controlPoints", "[[[0,0,0],[1,0,0]]]", "--grid", "200000,200000", "-o", out},
       "glint: --grid[0]: expected a number in [1, 100000], got 200000\n"},
      {{"mesh", "sphere", "--colour", "red", "-o", out},
       "glint: --colour: not a parameter of sphere (its parameters: --radius, --slices, --stacks, --style, --normals, "
       "--orientation, --texture)\n"},
      {{"mesh", "spline", "-o", out}, ""},
      {{"mesh", "sphere", "-o", scratch_path("mesh_never.gltf")}, ""},
      {{"mesh", "cube", "--style", "line", "-o", scratch_path("mesh_never.stl")},
       "glint: " + scratch_path("mesh_never.stl") + ": the mesh has no filled polygons to write as STL\n"},
  };
  for (const BadCase& c : cases) {
    const CliRun run = run_glint(c.args);
    EXPECT_EQ(run.exit_status, 2) << c.args[1] << ": " << run.err;
    if (!c.message.empty())
      EXPECT_EQ(run.err, c.message);
    else
      EXPECT_EQ(run.err.rfind("glint: ", 0), 0u) << run.err;
  }
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_FALSE(std::filesystem::exists(scratch_path("mesh_never.stl")));
}

}  // namespace
}  // namespace glint::test
