// The geometry object types in scene files: parameters as the issue names
// them, meshes as the geometry functions build them, and bad values refused
// with errors that name the parameter.
#include <gtest/gtest.h>

#include <glint/geometry/glut_shapes.h>
#include <glint/geometry/teapot.h>
#include <glint/scene/loader.h>
#include <glint/scene/render.h>

namespace glint::scene {
namespace {

std::string scene_with(const std::string& object) {
  return R"({"image": {"width": 8, "height": 8}, "objects": [)" + object + "]}";
}

// The error message of loading and rendering a one-object scene ("" if it works).
std::string error_of(const std::string& object) {
  auto scene = parse_scene(scene_with(object), "s.json", ".");
  if (!scene) return scene.error().message();
  auto image = render_scene(*scene);
  return image ? std::string() : image.error().message();
}

Result<geometry::Mesh> build(const std::string& object) {
  const Json json = Json::parse(object);
  const ObjectType* type = builtin_types().find(json.at("type").get<std::string>());
  if (type == nullptr) return make_error("no such type");
  auto params = read_params(*type, json, "objects[0]", {"type"});
  if (!params) return params.error();
  BuildContext context;
  return type->build(*params, context);
}

TEST(GeometryTypes, AreRegisteredWithTheIssuesNames) {
  for (const char* name : {"tetrahedron", "cube", "octahedron", "dodecahedron", "icosahedron", "teapot", "torus",
                           "cone", "regularPolygon", "bezierCurve", "bezierSurface", "nurbsCurve", "nurbsSurface"})
    EXPECT_NE(builtin_types().find(name), nullptr) << name;
  EXPECT_TRUE(builtin_types().find("bezierCurve")->unlit);
  EXPECT_FALSE(builtin_types().find("bezierSurface")->unlit);
}

TEST(GeometryTypes, BuildTheGlutShapes) {
  auto cube = build(R"({"type": "cube", "size": 3, "style": "line"})");
  ASSERT_TRUE(cube);
  EXPECT_EQ(cube->positions,
            geometry::glut_platonic(geometry::PlatonicSolid::cube, geometry::GlutStyle::wire, 3).positions);
  auto torus = build(R"({"type": "torus", "innerRadius": 0.2, "outerRadius": 0.8, "sides": 5, "rings": 7})");
  ASSERT_TRUE(torus);
  EXPECT_EQ(torus->positions.size(), 35u);
  auto teapot = build(R"({"type": "teapot", "size": 0.5})");
  ASSERT_TRUE(teapot);
  EXPECT_EQ(teapot->positions, geometry::glut_teapot(0.5, geometry::GlutStyle::solid).positions);
  auto polygon = build(R"({"type": "regularPolygon", "sides": 7, "radius": 2})");
  ASSERT_TRUE(polygon);
  EXPECT_EQ(polygon->positions.size(), 7u);
}

TEST(GeometryTypes, BezierCurveIsSampledAtGridPlusOnePoints) {
  auto curve = build(R"({"type": "bezierCurve", "controlPoints": [[0,0,0],[1,2,0],[3,2,0],[4,0,0]], "grid": 10})");
  ASSERT_TRUE(curve);
  ASSERT_EQ(curve->positions.size(), 11u);
  EXPECT_EQ(curve->positions.front(), glm::vec3(0, 0, 0));
  EXPECT_EQ(curve->positions.back(), glm::vec3(4, 0, 0));
  EXPECT_NEAR(curve->positions[5].y, 1.5f, 1e-6);  // 3 · 0.25 · 2 · 2 at t = 1/2
  auto surface = build(R"({"type": "bezierSurface", "grid": [4, 2],
      "controlPoints": [[[0,0,0],[0,1,0]], [[1,0,0],[1,1,0]]]})");
  ASSERT_TRUE(surface);
  EXPECT_EQ(surface->positions.size(), 2u * 5 * 2);  // two strips of 5 pairs
  for (const auto& n : surface->normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
}

TEST(GeometryTypes, NurbsTypesBuildFromKnotsAndPoints) {
  auto circle = build(R"({"type": "nurbsCurve", "order": 3, "tolerance": 0.001,
      "knots": [0,0,0,0.25,0.25,0.5,0.5,0.75,0.75,1,1,1],
      "controlPoints": [[1,0,0,1],[0.70710678,0.70710678,0,0.70710678],[0,1,0,1],[-0.70710678,0.70710678,0,0.70710678],
                        [-1,0,0,1],[-0.70710678,-0.70710678,0,0.70710678],[0,-1,0,1],[0.70710678,-0.70710678,0,0.70710678],[1,0,0,1]]})");
  ASSERT_TRUE(circle) << circle.error().message();
  for (const auto& p : circle->positions) EXPECT_NEAR(glm::length(p), 1.0f, 1e-6);
  auto patch = build(R"({"type": "nurbsSurface", "orderU": 2, "orderV": 2, "knotsU": [0,0,1,1], "knotsV": [0,0,1,1],
      "controlPoints": [[[0,0,0],[0,1,0]], [[1,0,0],[1,1,0]]],
      "trim": [[[0,0],[1,0],[1,1],[0,1],[0,0]], [[0.3,0.3],[0.3,0.7],[0.7,0.7],[0.7,0.3],[0.3,0.3]]]})");
  ASSERT_TRUE(patch) << patch.error().message();
  EXPECT_FALSE(patch->indices.empty());
}

TEST(GeometryTypes, BadParametersAreErrorsNamingTheParameter) {
  EXPECT_EQ(error_of(R"({"type": "sphere", "slices": 1})"),
            "s.json: objects[0].slices: expected an integer >= 2, got 1");
  EXPECT_EQ(error_of(R"({"type": "bezierCurve", "controlPoints": []})"),
            "s.json: objects[0].controlPoints: expected 1 to 30 control points (the curve's order, GL's limit 30), "
            "got an array of 0");
  EXPECT_EQ(error_of(R"({"type": "nurbsCurve", "order": 0, "knots": [0, 1], "controlPoints": [[0,0,0]]})"),
            "s.json: objects[0].order: expected an integer >= 1, got 0");
  EXPECT_EQ(error_of(R"({"type": "nurbsCurve", "order": 2, "knots": [0, 0, 1, 0.5, 1],
                         "controlPoints": [[0,0,0],[1,0,0],[2,0,0]]})"),
            "s.json: objects[0].knots: decreasing knot sequence: knot 3 (0.5) is less than knot 2 (1)");
  EXPECT_EQ(error_of(R"({"type": "bezierCurve", "controlPoints": [[0,0,0],[1,1,0]], "grid": 200000})"),
            "s.json: objects[0].grid: expected an integer <= 100000, got 200000");
  EXPECT_EQ(error_of(R"({"type": "bezierSurface", "controlPoints": [[[0,0,0],[0,1,0]]], "grid": [200000, 200000]})"),
            "s.json: objects[0].grid[0]: expected a number in [1, 100000], got 200000");
  EXPECT_EQ(error_of(R"({"type": "bezierSurface", "controlPoints": [[[0,0,0],[0,1,0]]], "grid": [100000, 100000]})"),
            "s.json: objects[0].grid: would generate 20000400002 vertices, over the limit of 16777216");
  EXPECT_EQ(error_of(R"({"type": "torus", "sides": 1})"), "s.json: objects[0].sides: expected an integer >= 2, got 1");
  EXPECT_EQ(error_of(R"({"type": "torus", "sides": 1000, "rings": 1000})"),
            "s.json: objects[0].rings: the torus would have 1000000 vertices; freeglut indexes at most 65535");
  EXPECT_EQ(error_of(R"({"type": "cube", "style": "point"})"),
            "s.json: objects[0].style: expected one of \"fill\" or \"line\", got \"point\"");
  EXPECT_EQ(error_of(R"({"type": "bezierCurve", "controlPoints": [[0,0,0],[1,1]]})"),
            "s.json: objects[0].controlPoints[1]: expected 3 numbers like the first point, got 2");
  EXPECT_EQ(error_of(R"({"type": "bezierCurve", "controlPoints": [[0,0,0,1],[1,1,0,-1]]})"),
            "s.json: objects[0].controlPoints[1][3]: expected a weight w > 0, got -1");
  EXPECT_EQ(error_of(R"({"type": "nurbsSurface", "knotsU": [0,0,1,1], "knotsV": [0,0,1,1], "orderU": 2, "orderV": 2,
                         "controlPoints": [[[0,0,0],[0,1,0]], [[1,0,0],[1,1,0]]], "trim": [[[0,0],[1,0],[1,1],[0,0]],
                         [[0.5,0.2],[0.4,0.3],[0.6,0.3],[0.5,0.2]]]})"),
            "");
  EXPECT_NE(error_of(R"({"type": "nurbsSurface", "knotsU": [0,0,1,1], "knotsV": [0,0,1,1], "orderU": 2, "orderV": 2,
                         "controlPoints": [[[0,0,0],[0,1,0]], [[1,0,0],[1,1,0]]], "trim": [[[0,0],[1,0],[1,1]]]})")
                .find("objects[0].trim[0]: expected a closed loop"),
            std::string::npos);
}

}  // namespace
}  // namespace glint::scene
