// `glint render --wireframe` (scene::RenderOptions::wireframe) against Mesa
// drawing the same scene's calls after glPolygonMode(GL_FRONT_AND_BACK,
// GL_LINE): every polygon drawn as its own edges, lit at its vertices,
// culled as filled polygons are. The scenes are golden cases, checked with
// the tolerance cases.json gives them.
#include <algorithm>
#include <cstdio>

#include <gtest/gtest.h>

#include <glint/scene/loader.h>
#include <glint/scene/render.h>

#include "golden/cases.h"
#include "reference/gl_reference.h"
#include "support/image_compare.h"

namespace glint::test {
namespace {

// GLU quadrics (quad strips and fans, flat and smooth, two-sided, a
// spotlight) and built meshes (terrain's triangles, culled).
const std::vector<std::string> wireframe_cases = {"sphere_gouraud_directional", "sphere_flat_positional",
                                                  "cylinder_inside_two_sided", "cylinder_tapered_spot",
                                                  "disk_solid_flat_provoking", "terrain_midpoint_cone_flat",
                                                  "ortho_culling_eight_lights"};

class Wireframe : public ::testing::TestWithParam<std::string> {};

TEST_P(Wireframe, MatchesMesaInPolygonModeLine) {
  auto cases = read_cases(golden_dir() + "/cases.json");
  ASSERT_TRUE(cases) << cases.error().message();
  const auto golden = std::find_if(cases->begin(), cases->end(), [&](const GoldenCase& c) { return c.name == GetParam(); });
  ASSERT_NE(golden, cases->end()) << GetParam() << " is not a golden case";
  auto scene = scene::load_scene(golden_dir() + "/" + golden->scene);
  ASSERT_TRUE(scene) << scene.error().message();
  auto expected = render_with_mesa_wireframe(*scene);
  ASSERT_TRUE(expected) << expected.error().message();
  scene::RenderOptions options;
  options.threads = 2;
  options.wireframe = true;
  auto actual = scene::render_scene(*scene, options);
  ASSERT_TRUE(actual) << actual.error().message();
  const Comparison result = compare_images(*actual, *expected, golden->tolerance, "golden/wireframe-" + GetParam());
  EXPECT_TRUE(result.passed) << result.report;
  std::printf("%s\n", result.report.c_str());
  // Not the filled picture: the edges leave most of each surface showing the background.
  options.wireframe = false;
  auto filled = scene::render_scene(*scene, options);
  ASSERT_TRUE(filled) << filled.error().message();
  EXPECT_FALSE(filled->samples == actual->samples);
}

INSTANTIATE_TEST_SUITE_P(Golden, Wireframe, ::testing::ValuesIn(wireframe_cases),
                         [](const auto& param_info) { return param_info.param; });

}  // namespace
}  // namespace glint::test
