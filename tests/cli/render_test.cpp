// `glint render` end to end, above all its answers to bad and hostile input:
// one clear line on standard error, exit status 2 (1 for failures while
// running), and never an output file, nor a damaged existing one.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include <glint/core/file.h>
#include <glint/core/png.h>

#include "support/cli_runner.h"
#include "support/image_compare.h"

namespace glint::test {
namespace {

const std::string good_object = R"({"type": "sphere", "radius": 1, "slices": 12, "stacks": 8})";

std::string scene_with(const std::string& camera, const std::string& objects, const std::string& image = "") {
  return R"({"image": )" + (image.empty() ? std::string(R"({"width": 64, "height": 48})") : image) + R"(, "camera": )" +
         camera + R"(, "lights": [{"position": [1, 1, 1, 0]}], "objects": [)" + objects + "]}";
}
const std::string good_camera = R"({"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0]})";

struct Outcome {
  CliRun run;
  bool output_exists;
};

Outcome render_text(const std::string& name, const std::string& text, std::vector<std::string> extra = {}) {
  const std::string scene = scratch_path(name + ".json");
  const std::string out = scratch_path(name + ".png");
  std::filesystem::remove(out);
  EXPECT_TRUE(write_text_file(scene, text));
  std::vector<std::string> args = {"render", scene, "-o", out};
  args.insert(args.end(), extra.begin(), extra.end());
  Outcome o{run_glint(args), std::filesystem::exists(out)};
  return o;
}

void expect_refused(const Outcome& o, const std::string& message_part, int status = 2) {
  EXPECT_EQ(o.run.exit_status, status) << o.run.err;
  EXPECT_FALSE(o.output_exists);
  EXPECT_EQ(o.run.err.rfind("glint: ", 0), 0u) << o.run.err;
  EXPECT_NE(o.run.err.find(message_part), std::string::npos) << o.run.err;
  EXPECT_EQ(std::count(o.run.err.begin(), o.run.err.end(), '\n'), 1) << "one line: " << o.run.err;
}

TEST(RenderCli, RendersAScene) {
  Outcome o = render_text("good", scene_with(good_camera, good_object));
  EXPECT_EQ(o.run.exit_status, 0) << o.run.err;
  ASSERT_TRUE(o.output_exists);
  auto image = read_png(scratch_path("good.png"));
  ASSERT_TRUE(image);
  EXPECT_EQ(std::get<Image8>(*image).width, 64);
  EXPECT_EQ(std::get<Image8>(*image).height, 48);
}

TEST(RenderCli, OptionsOverrideTheFile) {
  Outcome o = render_text("override", scene_with(good_camera, good_object),
                          {"--size", "40x30", "--samples", "2", "--shading", "phong", "--threads", "1"});
  EXPECT_EQ(o.run.exit_status, 0) << o.run.err;
  auto image = read_png(scratch_path("override.png"));
  ASSERT_TRUE(image);
  EXPECT_EQ(std::get<Image8>(*image).width, 40);
  EXPECT_EQ(std::get<Image8>(*image).height, 30);
}

TEST(RenderCli, JsonSyntaxErrorNamesLineAndColumn) {
  const std::string text = "{\n  \"image\": {\"width\": 64,\n    \"height\": 48,, }\n}";
  Outcome o = render_text("syntax", text);
  expect_refused(o, "syntax.json:3:18: JSON syntax error");
}

TEST(RenderCli, BadValueNamesTheKeyPath) {
  Outcome o = render_text("badslices", scene_with(good_camera, good_object + R"(, {"type": "sphere", "slices": 1.5})"));
  expect_refused(o, "badslices.json: objects[1].slices: expected an integer >= 2, got 1.5");
}

TEST(RenderCli, AbsurdImageSizeInTheFileAndOnTheCommandLine) {
  expect_refused(render_text("huge", scene_with(good_camera, good_object, R"({"width": 1000000, "height": 1000000})")),
                 "image.width: expected an integer <= 16384, got 1000000");
  expect_refused(render_text("hugeflag", scene_with(good_camera, good_object), {"--size", "1000000x1000000"}),
                 "--size");
  expect_refused(
      render_text("hugesamples", scene_with(good_camera, good_object, R"({"width": 16384, "height": 16384})"),
                  {"--samples", "8"}),
      "over the limit");
}

TEST(RenderCli, AbsurdTessellation) {
  expect_refused(render_text("slices", scene_with(good_camera, R"({"type": "sphere", "slices": 1000000000})")),
                 "objects[0].slices: expected an integer <= 100000, got 1000000000");
  expect_refused(
      render_text("stacks", scene_with(good_camera, R"({"type": "cylinder", "slices": 200, "stacks": 100000})")),
      "objects[0].stacks: would generate");
}

TEST(RenderCli, NonFiniteNumbers) {
  expect_refused(render_text("inf", scene_with(good_camera, R"({"type": "sphere", "radius": 1e999})")),
                 "number is out of range");
  expect_refused(render_text("nan", scene_with(good_camera, R"({"type": "sphere", "radius": NaN})")),
                 "JSON syntax error");
  // Finite as a double, infinite as the float lighting computes with (the scene fuzzer's find).
  const std::string far_light = R"({"lights": [{"position": [3, 4, 5.4e82, 0]}], "camera": )" +
                                std::string(good_camera) + R"(, "objects": [)" + good_object + "]}";
  expect_refused(render_text("farlight", far_light), "lights[0].position[2]: expected a number in [");
}

TEST(RenderCli, DegenerateCamera) {
  expect_refused(
      render_text("zeroup", scene_with(R"({"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 0, 0]})", good_object)),
      "camera.up: up vector has zero length");
  expect_refused(
      render_text("parallelup", scene_with(R"({"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 0, 2]})", good_object)),
      "camera.up: up vector is parallel to the direction of view");
  expect_refused(render_text("sameeye", scene_with(R"({"eye": [1, 2, 3], "center": [1, 2, 3]})", good_object)),
                 "eye and center are the same point");
}

TEST(RenderCli, ZeroLengthDirections) {
  expect_refused(
      render_text("axis", scene_with(good_camera, R"({"type": "sphere", "transform": [{"rotate": [30, 0, 0, 0]}]})")),
      "objects[0].transform[0].rotate: rotation axis has zero length");
  const std::string spot = R"({"image": {"width": 8, "height": 8}, "lights": [{"position": [0, 0, 1, 1],
      "spotCutoff": 30, "spotDirection": [0, 0, 0]}]})";
  expect_refused(render_text("spot", spot), "lights[0].spotDirection: spot direction has zero length");
}

TEST(RenderCli, DegenerateTrianglesRenderAsNothing) {
  // A cone of zero radius and a sphere of radius zero: every triangle has zero area.
  Outcome o = render_text(
      "degenerate",
      scene_with(
          good_camera,
          R"({"type": "cylinder", "baseRadius": 0, "topRadius": 0, "height": 2}, {"type": "sphere", "radius": 0})",
          R"({"width": 16, "height": 16, "background": [0.2, 0.4, 0.6]})"));
  ASSERT_EQ(o.run.exit_status, 0) << o.run.err;
  auto image = read_png(scratch_path("degenerate.png"));
  ASSERT_TRUE(image);
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 16; ++x) {
      const std::uint8_t* p = std::get<Image8>(*image).pixel(x, y);
      EXPECT_EQ(p[0], 51);
      EXPECT_EQ(p[1], 102);
      EXPECT_EQ(p[2], 153);
    }
  }
}

TEST(RenderCli, UnknownTypeAndKey) {
  expect_refused(render_text("type", scene_with(good_camera, R"({"type": "hyperboloid"})")),
                 "objects[0].type: unknown object type \"hyperboloid\"");
  expect_refused(render_text("key", scene_with(good_camera, R"({"type": "sphere", "radiuss": 2})")),
                 "objects[0].radiuss: unknown key \"radiuss\"");
}

TEST(RenderCli, MissingOrUnreadableScene) {
  const std::string out = scratch_path("missing.png");
  std::filesystem::remove(out);
  CliRun run = run_glint({"render", scratch_path("no-such-scene.json"), "-o", out});
  EXPECT_EQ(run.exit_status, 2);
  EXPECT_NE(run.err.find("cannot open"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(out));

  run = run_glint({"render", output_dir(), "-o", out});
  EXPECT_EQ(run.exit_status, 2);
  EXPECT_NE(run.err.find("is a directory"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(RenderCli, ExistingOutputSurvivesAFailedRender) {
  const std::string out = scratch_path("keep.png");
  ASSERT_TRUE(write_text_file(out, "previous picture"));
  const std::string scene = scratch_path("keep.json");
  ASSERT_TRUE(write_text_file(scene, scene_with(good_camera, R"({"type": "sphere", "slices": 1})")));
  CliRun run = run_glint({"render", scene, "-o", out});
  EXPECT_EQ(run.exit_status, 2);
  auto text = read_file(out);
  ASSERT_TRUE(text);
  EXPECT_EQ(*text, "previous picture");
}

TEST(RenderCli, UnwritableOutputIsAFailureWhileRunning) {
  const std::string scene = scratch_path("unwritable.json");
  ASSERT_TRUE(write_text_file(scene, scene_with(good_camera, good_object)));
  CliRun run = run_glint({"render", scene, "-o", "/nonexistent-directory/out.png"});
  EXPECT_EQ(run.exit_status, 1) << run.err;
  EXPECT_NE(run.err.find("/nonexistent-directory/out.png"), std::string::npos) << run.err;
}

TEST(RenderCli, BadOptions) {
  expect_refused(render_text("badsize", scene_with(good_camera, good_object), {"--size", "64by48"}), "--size");
  expect_refused(render_text("badshading", scene_with(good_camera, good_object), {"--shading", "toon"}), "--shading");
  expect_refused(render_text("badsamples", scene_with(good_camera, good_object), {"--samples", "0"}), "--samples");
}

TEST(RenderCli, HelpDescribesTheCommand) {
  CliRun run = run_glint({"help", "render"});
  EXPECT_EQ(run.exit_status, 0);
  for (const char* option : {"--size", "--samples", "--shading", "--threads", "--output"})
    EXPECT_NE(run.out.find(option), std::string::npos) << option;
}

TEST(RenderCli, ShowcaseRenders) {
  const std::string out = scratch_path("showcase.png");
  CliRun run = run_glint({"render", source_dir() + "/examples/showcase.json", "-o", out, "--size", "320x180"});
  EXPECT_EQ(run.exit_status, 0) << run.err;
  EXPECT_TRUE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace glint::test
