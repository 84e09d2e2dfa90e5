// A bezierSurface's front is the side dP/du x dP/dv points to (the scene
// format's rule), although glEvalMesh2's strips wind clockwise around it:
// under two-sided lighting that side takes the front material.
#include <array>
#include <cstdint>
#include <string>

#include <gtest/gtest.h>

#include <glint/scene/loader.h>
#include <glint/scene/render.h>

namespace glint::test {
namespace {

// A flat patch in the z = 0 plane, u along x and v along y: dP/du x dP/dv
// is +z, towards a camera at z = 4 (or away from one at z = -4).
std::string patch_scene(double eye_z) {
  return R"({
    "image": {"width": 40, "height": 40, "background": [0, 0, 0]},
    "camera": {"eye": [0, 0, )" +
         std::to_string(eye_z) + R"(], "center": [0, 0, 0], "up": [0, 1, 0], "fovy": 40, "near": 1, "far": 10},
    "lighting": {"ambient": [0, 0, 0, 1], "twoSided": true},
    "lights": [{"position": [0, 0, 1, 0], "diffuse": [1, 1, 1, 1]}, {"position": [0, 0, -1, 0], "diffuse": [1, 1, 1, 1]}],
    "objects": [{"type": "bezierSurface", "grid": [4, 4],
                 "controlPoints": [[[-1, -1, 0], [-1, 1, 0]], [[1, -1, 0], [1, 1, 0]]],
                 "material": {"ambient": [0, 0, 0, 1], "diffuse": [1, 0, 0, 1]},
                 "backMaterial": {"ambient": [0, 0, 0, 1], "diffuse": [0, 0, 1, 1]}}]
  })";
}

std::array<int, 3> centre(double eye_z) {
  auto scene = scene::parse_scene(patch_scene(eye_z), "patch.json", ".");
  EXPECT_TRUE(scene) << (scene ? "" : scene.error().message());
  auto image = scene::render_scene(*scene);
  EXPECT_TRUE(image) << (image ? "" : image.error().message());
  const std::uint8_t* p = image->pixel(20, 20);
  return {p[0], p[1], p[2]};
}

TEST(BezierSurface, TheDerivativesCrossProductSideIsTheFront) {
  const std::array<int, 3> front = centre(4), back = centre(-4);
  EXPECT_GT(front[0], 200);  // the front material's red, lit
  EXPECT_LT(front[2], 10);
  EXPECT_GT(back[2], 200);  // from behind: the back material's blue
  EXPECT_LT(back[0], 10);
}

}  // namespace
}  // namespace glint::test
