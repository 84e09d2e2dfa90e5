// Phong shading against a closed-form answer: a ray-cast analytic sphere lit
// by the same model, lights and camera. The picture as a whole is the golden
// case tests/golden/analytic/phong_sphere.json; here, the highlight itself.
#include <algorithm>

#include <gtest/gtest.h>

#include <glint/scene/loader.h>
#include <glint/scene/render.h>

#include "reference/analytic_sphere.h"

namespace glint::test {
namespace {

std::string sphere_scene(int slices, int stacks, const std::string& shading, int size) {
  return R"({
    "image": {"width": )" +
         std::to_string(size) + R"(, "height": )" + std::to_string(size) + R"(,
              "background": [0.1, 0.1, 0.15]},
    "camera": {"eye": [0, 0, 4], "center": [0, 0, 0], "up": [0, 1, 0], "fovy": 40, "near": 1, "far": 10},
    "shading": ")" +
         shading + R"(",
    "lighting": {"ambient": [0.1, 0.1, 0.1, 1]},
    "lights": [{"position": [1, 1.5, 2, 0], "diffuse": [0.8, 0.8, 0.8, 1]},
               {"position": [-2, -0.5, 2, 1], "diffuse": [0.3, 0.3, 0.6, 1], "specular": [0.5, 0.5, 1, 1],
                "attenuation": [1, 0.1, 0.02]}],
    "materials": {"m": {"ambient": [0.3, 0.2, 0.1, 1], "diffuse": [0.8, 0.5, 0.3, 1],
                        "specular": [0.9, 0.9, 0.9, 1], "shininess": 60}},
    "objects": [{"type": "sphere", "radius": 1, "slices": )" +
         std::to_string(slices) + R"(, "stacks": )" + std::to_string(stacks) +
         R"(, "material": "m", "transform": [{"rotate": [-90, 1, 0, 0]}]}]
  })";
}

scene::SceneDescription load(const std::string& text) {
  auto scene = scene::parse_scene(text, "phong.json", ".");
  EXPECT_TRUE(scene) << (scene ? "" : scene.error().message());
  return *scene;
}

int brightest(const Image8& image) {
  int best = 0;
  for (std::uint8_t v : image.samples) best = std::max(best, int(v));
  return best;
}

TEST(PhongShading, ShowsTheHotSpotGouraudMissesOnACoarseMesh) {
  // On 10 slices x 6 stacks the highlight falls inside faces, between vertices.
  const scene::SceneDescription phong = load(sphere_scene(10, 6, "phong", 160));
  const scene::SceneDescription gouraud = load(sphere_scene(10, 6, "gouraud", 160));
  auto phong_image = scene::render_scene(phong);
  auto gouraud_image = scene::render_scene(gouraud);
  ASSERT_TRUE(phong_image && gouraud_image);
  auto exact_image = ray_cast_sphere(phong);
  ASSERT_TRUE(exact_image) << exact_image.error().message();
  const int exact = brightest(*exact_image);
  EXPECT_GE(brightest(*phong_image), exact - 6);
  EXPECT_LE(brightest(*gouraud_image), exact - 30) << "Gouraud should miss the highlight";
}

}  // namespace
}  // namespace glint::test
