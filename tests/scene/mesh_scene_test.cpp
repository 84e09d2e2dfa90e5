// The `mesh` object type: model files in scenes, `fit`, and the model's own
// materials, on the project's own models; the same on real ones from
// ../shared (label "shared").
#include <algorithm>

#include <gtest/gtest.h>

#include <glint/scene/loader.h>
#include <glint/scene/render.h>

#include "support/image_compare.h"

namespace glint::test {
namespace {

const std::string models = source_dir() + "/tests/data/models";

void expect_fit_into_unit_cube(const std::string& folder, const std::string& file) {
  const scene::ObjectType* type = scene::builtin_types().find("mesh");
  ASSERT_NE(type, nullptr);
  auto params = scene::read_params(*type, {{"type", "mesh"}, {"file", file}, {"fit", true}}, "objects[0]", {"type"});
  ASSERT_TRUE(params) << params.error().message();
  scene::BuildContext context;
  context.base_dir = folder;
  auto mesh = type->build(*params, context);
  ASSERT_TRUE(mesh) << mesh.error().message();
  glm::vec3 low(1e9f), high(-1e9f);
  for (const glm::vec3& p : mesh->positions) {
    low = glm::min(low, p);
    high = glm::max(high, p);
  }
  const glm::vec3 extent = high - low;
  EXPECT_NEAR(std::max({extent.x, extent.y, extent.z}), 1.0f, 1e-5f);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(low[c] + high[c], 0.0f, 1e-5f);
}

// Colours along the middle row, where the left wall should be red and the right one green.
void expect_red_left_green_right(const std::string& folder, const std::string& file, const std::string& rotation) {
  auto scene = scene::parse_scene(R"({
      "image": {"width": 96, "height": 96},
      "camera": {"eye": [0, 0, 1.9], "center": [0, 0, 0], "fovy": 40},
      "lighting": {"ambient": [0.3, 0.3, 0.3, 1]},
      "lights": [{"position": [0, 0.3, 1, 1]}],
      "objects": [{"type": "mesh", "file": ")" +
                                      file + R"(", "fit": true,
                   "transform": [{"rotate": [)" +
                                      rotation + R"(, 0, 1, 0]}]}]})",
                                  "walls.json", folder);
  ASSERT_TRUE(scene) << scene.error().message();
  auto image = scene::render_scene(*scene);
  ASSERT_TRUE(image) << image.error().message();
  const std::uint8_t* left = image->pixel(6, 48);
  const std::uint8_t* right = image->pixel(89, 48);
  EXPECT_GT(left[0], 2 * left[1]);
  EXPECT_GT(right[1], 2 * right[0]);
}

TEST(MeshType, FitScalesAndCentresIntoTheUnitCube) { expect_fit_into_unit_cube(models, "walls.obj"); }

TEST(MeshType, MissingModelIsAnErrorNamingTheObject) {
  auto scene = scene::parse_scene(R"({"objects": [{"type": "mesh", "file": "no/such/model.obj"}]})", "s.json", models);
  ASSERT_TRUE(scene);
  auto image = scene::render_scene(*scene);
  ASSERT_FALSE(image);
  EXPECT_NE(image.error().message().find("s.json: objects[0]"), std::string::npos) << image.error().message();
}

// The left wall is red and the right wall green, as walls.mtl says.
TEST(MeshType, ModelMaterialsColorTheWalls) { expect_red_left_green_right(models, "walls.obj", "0"); }

TEST(MeshTypeShared, FitScalesAndCentresTheBunnyIntoTheUnitCube) {
  GLINT_REQUIRE_SHARED();
  expect_fit_into_unit_cube(shared_dir() + "/models", "stanford-bunny/stanford-bunny.obj");
}

// The left wall is red and the right wall green, as cornell_box.mtl says.
TEST(MeshTypeShared, ModelMaterialsColorTheCornellBox) {
  GLINT_REQUIRE_SHARED();
  expect_red_left_green_right(shared_dir() + "/models", "cornell_box/cornell_box.obj", "180");
}

}  // namespace
}  // namespace glint::test
