// `glint explain` end to end: the terms printed as text and as JSON, the
// explained colour equal to `glint render`'s pixel, and one clear line with
// exit status 2 for a pixel outside the picture, a background pixel, a
// malformed --pixel and a bad scene.
#include <algorithm>
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <glint/core/file.h>
#include <glint/core/png.h>

#include "support/cli_runner.h"
#include "support/image_compare.h"

namespace glint::test {
namespace {

const std::string sphere_scene = R"({
  "image": {"width": 64, "height": 48, "background": [0, 0, 0]},
  "camera": {"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0], "fovy": 30},
  "shading": "phong",
  "lights": [{"position": [1, 1, 1, 0]}],
  "materials": {"m": {"diffuse": [0.8, 0.4, 0.2, 1], "specular": [1, 1, 1, 1], "shininess": 20}},
  "objects": [{"type": "sphere", "radius": 1, "slices": 24, "stacks": 12, "material": "m"}]
})";

std::string scene_file(const std::string& name, const std::string& text) {
  const std::string path = scratch_path(name + ".json");
  EXPECT_TRUE(write_text_file(path, text));
  return path;
}

void expect_refused(const CliRun& run, const std::string& message_part) {
  EXPECT_EQ(run.exit_status, 2) << run.err;
  EXPECT_TRUE(run.out.empty()) << run.out;
  EXPECT_EQ(run.err.rfind("glint: ", 0), 0u) << run.err;
  EXPECT_NE(run.err.find(message_part), std::string::npos) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << "one line: " << run.err;
}

TEST(ExplainCli, PrintsTheTermsAndTheRenderedPixel) {
  const std::string scene = scene_file("explain_sphere", sphere_scene);
  const CliRun run = run_glint({"explain", scene, "--pixel", "32,24"});
  ASSERT_EQ(run.exit_status, 0) << run.err;
  for (const char* part : {"objects[0] (sphere)", "shading phong, lit", "light 0: L (", "N.H", "attenuation 1",
                           "global ambient", "before clamping", "after clamping", "rendered"})
    EXPECT_NE(run.out.find(part), std::string::npos) << part << " in\n" << run.out;
}

TEST(ExplainCli, JsonAgreesWithTheRenderedPicture) {
  const std::string scene = scene_file("explain_sphere_json", sphere_scene);
  const std::string png = scratch_path("explain_sphere_json.png");
  for (const char* shading : {"flat", "gouraud", "phong"}) {
    SCOPED_TRACE(shading);
    ASSERT_EQ(run_glint({"render", scene, "-o", png, "--shading", shading, "--size", "80x60"}).exit_status, 0);
    auto read = read_png(png);
    ASSERT_TRUE(read) << read.error().message();
    const Image8* image = &std::get<Image8>(*read);
    for (auto [x, y] : {std::pair{40, 30}, {33, 22}, {48, 37}, {40, 19}}) {
      const CliRun run = run_glint({"explain", scene, "--pixel", std::to_string(x) + "," + std::to_string(y),
                                    "--shading", shading, "--size", "80x60", "--json"});
      ASSERT_EQ(run.exit_status, 0) << run.err;
      const nlohmann::json j = nlohmann::json::parse(run.out);
      EXPECT_EQ(j["shading"], shading);
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(j["rendered"][k].get<int>(), image->pixel(x, y)[k]) << x << "," << y;
        EXPECT_LE(std::abs(j["explained"][k].get<int>() - int(image->pixel(x, y)[k])), 1) << x << "," << y;
      }
      EXPECT_EQ(j.contains("terms"), std::string(shading) != "gouraud");
      EXPECT_EQ(j["corners"].size(), 3u);
    }
  }
}

TEST(ExplainCli, RefusesBadPixelsAndScenes) {
  const std::string scene = scene_file("explain_refusals", sphere_scene);
  expect_refused(run_glint({"explain", scene, "--pixel", "64,10"}), "pixel 64,10 is outside the 64x48 picture");
  expect_refused(run_glint({"explain", scene, "--pixel", "10,48"}), "outside the 64x48 picture");
  expect_refused(run_glint({"explain", scene, "--pixel", "100,100", "--size", "200x100"}), "outside the 200x100");
  expect_refused(run_glint({"explain", scene, "--pixel", "0,0"}), "pixel 0,0 shows the background");
  for (const char* bad : {"12", "a,b", "1,2,3", "1.5,2", "", " 1,2", "99999999999,1"})
    expect_refused(run_glint({"explain", scene, "--pixel", bad}), "--pixel: expected X,Y");
  expect_refused(run_glint({"explain", scene_file("explain_broken", "{\"objects\": [}"), "--pixel", "1,1"}),
                 "explain_broken.json:1:");
  expect_refused(run_glint({"explain", scratch_path("no-such-scene.json"), "--pixel", "1,1"}), "no-such-scene.json");
  const CliRun no_pixel = run_glint({"explain", scene});
  EXPECT_EQ(no_pixel.exit_status, 2);
  EXPECT_NE(no_pixel.err.find("--pixel"), std::string::npos) << no_pixel.err;
}

}  // namespace
}  // namespace glint::test
