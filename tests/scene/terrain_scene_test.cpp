// The `terrain` object type: parameters, control heights, errors naming the key.
#include <gtest/gtest.h>

#include <glint/scene/loader.h>
#include <glint/scene/render.h>

namespace glint::test {
namespace {

Result<geometry::Mesh> build(const scene::Json& object) {
  const scene::ObjectType* type = scene::builtin_types().find("terrain");
  EXPECT_NE(type, nullptr);
  auto params = scene::read_params(*type, object, "objects[0]", {"type"});
  if (!params) return params.error();
  scene::BuildContext context;
  return type->build(*params, context);
}

TEST(TerrainType, MeshCoversTheExtentWithColoredVertices) {
  auto mesh = build({{"type", "terrain"}, {"size", 33}, {"extent", 4}, {"heightScale", 0.5}, {"seaLevel", 0}});
  ASSERT_TRUE(mesh) << mesh.error().message();
  ASSERT_EQ(mesh->positions.size(), 33u * 33u);
  ASSERT_EQ(mesh->colors.size(), mesh->positions.size());
  glm::vec3 low(1e9f), high(-1e9f);
  for (const glm::vec3& p : mesh->positions) {
    low = glm::min(low, p);
    high = glm::max(high, p);
  }
  EXPECT_FLOAT_EQ(low.x, -2.0f);
  EXPECT_FLOAT_EQ(high.y, 2.0f);
  EXPECT_FLOAT_EQ(low.z, 0.0f);  // normalised heights, no water
  EXPECT_FLOAT_EQ(high.z, 0.5f);
}

TEST(TerrainType, ControlHeightsShapeTheTerrain) {
  // A 3 x 3 grid with a high centre: midpoint displacement keeps it exactly,
  // so the centre sample is the highest point after normalisation.
  auto mesh = build({{"type", "terrain"},
                     {"method", "midpoint"},
                     {"size", 33},
                     {"seaLevel", 0},
                     {"heightScale", 1},
                     {"controls", {{0, 0, 0}, {0, 9, 0}, {0, 0, 0}}}});
  ASSERT_TRUE(mesh) << mesh.error().message();
  EXPECT_FLOAT_EQ(mesh->positions[16 * 33 + 16].z, 1.0f);
}

TEST(TerrainType, BadParametersNameTheKey) {
  auto error_of = [](const scene::Json& object) {
    auto mesh = build(object);
    return mesh ? std::string("ok") : mesh.error().message();
  };
  EXPECT_NE(error_of({{"type", "terrain"}, {"dimension", 3}}).find("dimension"), std::string::npos);
  EXPECT_NE(error_of({{"type", "terrain"}, {"method", "midpoint"}, {"size", 100}}).find("size"), std::string::npos);
  EXPECT_NE(error_of({{"type", "terrain"}, {"controls", {{0, 1}, {2}}}}).find("controls"), std::string::npos);
  EXPECT_NE(error_of({{"type", "terrain"}, {"shape", "cone"}, {"controls", {{0, 1}, {2, 3}}}}).find("not both"),
            std::string::npos);
  EXPECT_NE(error_of({{"type", "terrain"}, {"size", 5000}}).find("size"), std::string::npos);

  auto scene = scene::parse_scene(R"({"objects": [{"type": "terrain", "seaLevel": 1.5}]})", "t.json", ".");
  ASSERT_FALSE(scene);
  EXPECT_NE(scene.error().message().find("objects[0].seaLevel"), std::string::npos) << scene.error().message();
}

}  // namespace
}  // namespace glint::test
