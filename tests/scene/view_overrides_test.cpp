// The scene viewer's overrides in RenderOptions (glint render --shininess,
// --light-position, --orbit/--dolly/--pan, --wireframe): each draws what
// the scene file edited the same way draws, or does what its definition says.
#include <cmath>

#include <gtest/gtest.h>

#include <glint/scene/explain.h>
#include <glint/scene/loader.h>
#include <glint/scene/render.h>

namespace glint::test {
namespace {

// Two lit spheres, one with a model-free scene material of its own, under a
// positional and a directional light.
std::string spheres(const std::string& shininess, const std::string& light0, const std::string& camera) {
  return R"({"image": {"width": 96, "height": 64, "samples": 1},
             "camera": )" + camera + R"(,
             "shading": "phong",
             "lights": [{"position": )" + light0 + R"(, "specular": [1, 1, 1, 1]},
                        {"position": [-1, 1, 1, 0], "diffuse": [0.3, 0.3, 0.6, 1]}],
             "materials": {"a": {"diffuse": [0.8, 0.3, 0.2, 1], "specular": [1, 1, 1, 1], "shininess": )" +
         shininess + R"(},
                           "b": {"diffuse": [0.2, 0.7, 0.3, 1], "specular": [0.8, 0.8, 0.8, 1], "shininess": )" +
         shininess + R"(}},
             "objects": [{"type": "sphere", "radius": 1, "slices": 24, "stacks": 16, "material": "a",
                          "transform": [{"translate": [-1.2, 0, 0]}]},
                         {"type": "sphere", "radius": 1, "slices": 24, "stacks": 16, "material": "b",
                          "transform": [{"translate": [1.2, 0, 0]}]}]})";
}

const std::string default_camera = R"({"eye": [0, 1, 6], "center": [0, 0, 0], "up": [0, 1, 0]})";

Image8 render(const std::string& text, const scene::RenderOptions& options = {}) {
  auto image = scene::render_scene_text(text, "view.json", ".", options);
  EXPECT_TRUE(image) << image.error().message();
  return image ? *image : Image8{};
}

TEST(ViewOverrides, ShininessReplacesEveryMaterialsShininess) {
  scene::RenderOptions options;
  options.shininess = 100;
  const Image8 overridden = render(spheres("10", "[2, 3, 4, 1]", default_camera), options);
  EXPECT_TRUE(overridden.samples == render(spheres("100", "[2, 3, 4, 1]", default_camera)).samples);
  EXPECT_FALSE(overridden.samples == render(spheres("10", "[2, 3, 4, 1]", default_camera)).samples);
}

TEST(ViewOverrides, AMovedLightDrawsAsTheSceneWithItThere) {
  scene::RenderOptions options;
  options.lights = {{0, glm::vec3(-3, 2, 1)}};
  const Image8 moved = render(spheres("40", "[2, 3, 4, 1]", default_camera), options);
  EXPECT_TRUE(moved.samples == render(spheres("40", "[-3, 2, 1, 1]", default_camera)).samples);
  EXPECT_FALSE(moved.samples == render(spheres("40", "[2, 3, 4, 1]", default_camera)).samples);
  // A directional light keeps w = 0: the position is its direction.
  const Image8 turned = render(spheres("40", "[2, 3, 4, 0]", default_camera), options);
  EXPECT_TRUE(turned.samples == render(spheres("40", "[-3, 2, 1, 0]", default_camera)).samples);
}

TEST(ViewOverrides, AMissingLightOrAShininessOutOfRangeIsRefused) {
  scene::RenderOptions options;
  options.lights = {{2, glm::vec3(0, 1, 0)}};
  auto image = scene::render_scene_text(spheres("40", "[2, 3, 4, 1]", default_camera), "view.json", ".", options);
  ASSERT_FALSE(image);
  EXPECT_EQ(image.error().message(), "light: expected a light of the scene, 0 to 1, got 2");
  options.lights.clear();
  options.shininess = 129;
  image = scene::render_scene_text(spheres("40", "[2, 3, 4, 1]", default_camera), "view.json", ".", options);
  ASSERT_FALSE(image);
  EXPECT_EQ(image.error().message().rfind("shininess: expected a number from 0 to 128", 0), 0u)
      << image.error().message();
}

TEST(ViewOverrides, CameraMovesTurnDollyAndPanAboutTheCentreOfView) {
  const scene::Camera camera{{0, 0, 5}, {0, 0, 0}, {0, 1, 0}};
  const scene::Camera same = scene::moved_camera(camera, {});
  EXPECT_EQ(same.eye, camera.eye);
  EXPECT_EQ(same.up, camera.up);
  // Yaw 90 about +y takes the eye from +z to +x; pitch 30 lifts it by sin 30.
  scene::Camera turned = scene::moved_camera(camera, {90, 0, 1, 0, 0});
  EXPECT_NEAR(turned.eye.x, 5, 1e-5);
  EXPECT_NEAR(turned.eye.z, 0, 1e-5);
  turned = scene::moved_camera(camera, {0, 30, 2, 0, 0});
  EXPECT_NEAR(turned.eye.y, 10 * 0.5, 1e-5);
  EXPECT_NEAR(turned.eye.z, 10 * std::sqrt(3.0) / 2, 1e-5);
  // Pan moves eye and centre along right (+x here) and up, by the distance.
  const scene::Camera panned = scene::moved_camera(camera, {0, 0, 1, 0.2, -0.1});
  EXPECT_NEAR(panned.center.x, 1, 1e-5);
  EXPECT_NEAR(panned.center.y, -0.5, 1e-5);
  EXPECT_NEAR(panned.eye.x, 1, 1e-5);
}

TEST(ViewOverrides, WireframeDrawsEdgesOnlyAndLeavesNothingFilledToExplain) {
  // A disk of 8 slices facing the camera, lit from the front: filled, about
  // pi 100^2 pixels; as edges, its rim and 8 spokes, a few thousand.
  const std::string text = R"({"image": {"width": 384, "height": 256, "samples": 1},
      "camera": {"eye": [0, 0, 6], "center": [0, 0, 0], "up": [0, 1, 0], "fovy": 45},
      "lights": [{"position": [0, 0, 5, 1]}],
      "objects": [{"type": "disk", "innerRadius": 0, "outerRadius": 2, "slices": 8, "loops": 1}]})";
  scene::RenderOptions options;
  const Image8 filled = render(text, options);
  options.wireframe = true;
  const Image8 wire = render(text, options);
  auto drawn = [](const Image8& image) {
    std::size_t count = 0;
    for (std::size_t i = 0; i < image.samples.size(); i += 3)
      count += image.samples[i] != 0 || image.samples[i + 1] != 0 || image.samples[i + 2] != 0;
    return count;
  };
  EXPECT_GT(drawn(filled), 25000u);
  EXPECT_GT(drawn(wire), 800u);
  EXPECT_LT(drawn(wire), 3000u);
  // Its centre is filled in the one picture and no filled triangle in the other.
  auto description = scene::parse_scene(text, "view.json", ".");
  ASSERT_TRUE(description);
  auto prepared = scene::prepare_scene(*description);
  ASSERT_TRUE(prepared);
  EXPECT_TRUE(scene::explain_pixel(*prepared, 150, 100));
  auto explained = scene::explain_pixel(*prepared, 150, 100, options);
  ASSERT_FALSE(explained);
  EXPECT_NE(explained.error().message().find("no filled triangle"), std::string::npos) << explained.error().message();
}

}  // namespace
}  // namespace glint::test
