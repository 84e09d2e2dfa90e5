// The scene path's stages: parse (nothing read or built), prepare (every
// mesh built, every model and texture read, every error reported with its
// key path), draw; and the loader's answers to hostile text (duplicate keys,
// long or control-character strings, deep nesting).
#include <algorithm>

#include <gtest/gtest.h>

#include <glint/core/file.h>
#include <glint/core/text.h>
#include <glint/geometry/quadrics.h>
#include <glint/scene/loader.h>
#include <glint/scene/prepare.h>
#include <glint/scene/render.h>

#include "support/image_compare.h"

namespace glint::test {
namespace {

const std::string examples = source_dir() + "/examples/models";

std::string error_of(const std::string& text) {
  auto scene = scene::parse_scene(text, "s.json", examples);
  return scene ? std::string("parsed") : scene.error().message();
}

TEST(SceneText, DuplicateKeyNamesBothPlaces) {
  const std::string text = "{\n  \"image\": {\"width\": 64,\n               \"width\": 32}\n}";
  EXPECT_EQ(error_of(text), "s.json:3:16: duplicate key \"width\" (first at 2:13)");
  EXPECT_EQ(error_of(R"({"objects": [], "objects": []})"), "s.json:1:17: duplicate key \"objects\" (first at 1:2)");
}

TEST(SceneText, EqualKeysInDifferentObjectsAreNotDuplicates) {
  EXPECT_EQ(error_of(R"({"lights": [{"position": [0, 0, 1, 0]}, {"position": [1, 0, 0, 0]}],
                         "materials": {"a": {"shininess": 2}, "b": {"shininess": 3}}})"),
            "parsed");
}

TEST(SceneText, DuplicateKeysAreComparedAfterEscapes) {
  // "\u0077idth" is "width" once the escape is read.
  EXPECT_EQ(error_of(R"({"image": {"width": 8, "\u0077idth": 9}})"),
            "s.json:1:24: duplicate key \"width\" (first at 1:12)");
}

TEST(SceneText, QuotedInputIsEscapedAndCut) {
  const std::string long_name(1 << 20, 'x');
  const std::string message = error_of(R"({"objects": [{"type": ")" + long_name + R"("}]})");
  // The name cut to 80 characters, then the known types.
  EXPECT_LT(message.size(), 600u) << message.substr(0, 600);
  EXPECT_NE(message.find("objects[0].type: unknown object type \"" + std::string(80, 'x') + "...\""), std::string::npos)
      << message.substr(0, 400);

  const std::string control = error_of(R"({"objects": [{"type": "a\u0001b\nc\"d"}]})");
  EXPECT_NE(control.find(R"(unknown object type "a\x01b\x0Ac"d")"), std::string::npos) << control;
  EXPECT_EQ(std::count(control.begin(), control.end(), '\n'), 0) << control;

  const std::string key = error_of(R"({"image": {"wid)" + std::string(1000, 'h') + R"(\t": 1}})");
  EXPECT_LT(key.size(), 300u) << key;
  EXPECT_NE(key.find("image.\"widhhh"), std::string::npos) << key;
}

TEST(SceneText, JsonSyntaxErrorsQuoteAtMostALine) {
  // An unterminated string of a megabyte: nlohmann's message quotes all of it.
  const std::string message = error_of("{\"objects\": \"" + std::string(1 << 20, 'y'));
  EXPECT_LT(message.size(), 400u) << message.substr(0, 400);
  EXPECT_NE(message.find("s.json:1:"), std::string::npos) << message.substr(0, 400);
  EXPECT_NE(message.find("JSON syntax error"), std::string::npos) << message.substr(0, 400);
}

TEST(SceneText, DeepNestingIsRefusedWhereItStarts) {
  const std::string deep = R"({"objects": [{"type": "bezierCurve", "controlPoints": )" + std::string(100, '[') +
                           std::string(100, ']') + "}]}";
  EXPECT_EQ(error_of(deep), "s.json:1:116: arrays and objects nest more than 64 deep");
  // Brackets inside strings do not count.
  EXPECT_EQ(error_of(R"({"materials": {")" + std::string(100, '[') + R"(": {}}})"), "parsed");
}

TEST(ChoiceParams, ValidateToTheirEnums) {
  const scene::ObjectType* sphere = scene::builtin_types().find("sphere");
  ASSERT_NE(sphere, nullptr);
  auto params = scene::read_params(*sphere, {{"type", "sphere"}, {"style", "silhouette"}, {"normals", "flat"}},
                                   "objects[0]", {"type"});
  ASSERT_TRUE(params) << params.error().message();
  EXPECT_EQ(params->choice<geometry::DrawStyle>("style"), geometry::DrawStyle::silhouette);
  EXPECT_EQ(params->choice<geometry::NormalMode>("normals"), geometry::NormalMode::flat);
  EXPECT_EQ(params->choice<geometry::Orientation>("orientation"), geometry::Orientation::outside);
  EXPECT_EQ(params->string("style"), "silhouette");

  auto bad = scene::read_params(*sphere, {{"type", "sphere"}, {"style", "wire"}}, "objects[0]", {"type"});
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message(),
            "objects[0].style: expected one of \"fill\", \"line\", \"point\" or \"silhouette\", got \"wire\"");
}

TEST(ShadingChoices, AreTheLoadersNames) {
  std::vector<std::string> names;
  for (const auto& choice : scene::shading_choices()) names.push_back(choice.first);
  EXPECT_EQ(names, (std::vector<std::string>{"flat", "gouraud", "phong"}));
  auto scene = scene::parse_scene(R"({"shading": "phong"})", "s.json", ".");
  ASSERT_TRUE(scene);
  EXPECT_EQ(scene->shading, render::Shading::phong);
}

TEST(ParseStage, ReadsNoModelOrTexture) {
  auto scene = scene::parse_scene(R"({"objects": [{"type": "mesh", "file": "no/such/model.obj"},
      {"type": "sphere", "material": {"texture": "no/such/texture.png"}}]})",
                                  "s.json", examples);
  ASSERT_TRUE(scene) << scene.error().message();
  EXPECT_EQ(scene->objects.size(), 2u);
}

TEST(PrepareStage, ReportsEveryErrorWithItsKeyPath) {
  auto scene = scene::parse_scene(R"({"objects": [
      {"type": "mesh", "file": "no/such/model.obj"},
      {"type": "sphere"},
      {"type": "cylinder", "height": 0},
      {"type": "sphere", "material": {"texture": "no/such/texture.png"}}]})",
                                  "s.json", examples);
  ASSERT_TRUE(scene) << scene.error().message();
  auto prepared = scene::prepare_scene(*scene);
  ASSERT_FALSE(prepared);
  const std::string message = prepared.error().message();
  EXPECT_EQ(message.rfind("s.json: objects[0].file: ", 0), 0u) << message;
  EXPECT_NE(message.find("; and 2 more: objects[2].height: a cylinder of height 0"), std::string::npos) << message;
  EXPECT_NE(message.find("; objects[3].material.texture: "), std::string::npos) << message;
  EXPECT_NE(message.find("texture.png"), std::string::npos) << message;
  EXPECT_EQ(message.find("objects[1]"), std::string::npos) << message;
  EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 0) << message;
}

TEST(PrepareStage, BuildsEveryMeshAndReadsEveryTexture) {
  auto scene = scene::parse_scene(R"({"image": {"width": 48, "height": 32},
      "lights": [{"position": [1, 1, 1, 0]}],
      "objects": [{"type": "mesh", "file": ")" +
                                      examples + R"(/house.obj", "fit": true},
                  {"type": "sphere", "radius": 0.3, "slices": 8, "stacks": 4, "texture": true,
                   "material": {"texture": "checker.png"}},
                  {"type": "cube", "material": {"texture": "./checker.png"}}]})",
                                  "s.json", source_dir() + "/tests/golden/scene/textures");
  ASSERT_TRUE(scene) << scene.error().message();
  auto prepared = scene::prepare_scene(*scene);
  ASSERT_TRUE(prepared) << prepared.error().message();
  ASSERT_EQ(prepared->objects.size(), 3u);
  // Both objects name the same image: it is read once.
  EXPECT_EQ(prepared->textures.size(), 1u);
  EXPECT_EQ(prepared->objects[1].texture, 0u);
  EXPECT_EQ(prepared->objects[2].texture, 0u);
  EXPECT_EQ(prepared->objects[0].texture, scene::no_texture);
  // house.mtl's two materials: "tiles" names a PPM image, which glint does not read as a texture.
  EXPECT_EQ(prepared->objects[0].material_textures, (std::vector<std::size_t>{scene::no_texture, scene::no_texture}));
  EXPECT_FALSE(prepared->objects[0].mesh.positions.empty());
  std::size_t vertices = 0;
  for (const auto& object : prepared->objects) vertices += object.mesh.positions.size();
  EXPECT_EQ(prepared->vertices, vertices);

  // Drawing reads only what was prepared: twice the same picture, and the one-call path's.
  auto first = scene::render_prepared(*prepared);
  auto second = scene::render_prepared(*prepared);
  auto direct = scene::render_scene(*scene);
  ASSERT_TRUE(first && second && direct);
  EXPECT_EQ(first->samples, second->samples);
  EXPECT_EQ(first->samples, direct->samples);
}

TEST(PrepareStage, StopsAtTheVertexBudget) {
  auto scene = scene::parse_scene(R"({"objects": [{"type": "sphere", "slices": 8, "stacks": 4},
      {"type": "sphere", "slices": 8, "stacks": 4}, {"type": "mesh", "file": "no/such/model.obj"}]})",
                                  "s.json", examples);
  ASSERT_TRUE(scene);
  scene::SceneDescription one_sphere = *scene;
  one_sphere.objects.resize(1);
  auto first = scene::prepare_scene(one_sphere);
  ASSERT_TRUE(first) << first.error().message();
  ASSERT_GT(first->vertices, 0u);
  // The first sphere fills the budget; the second is over it, and the missing model is never reached.
  scene::PrepareOptions options;
  options.max_vertices = first->vertices;
  auto prepared = scene::prepare_scene(*scene, options);
  ASSERT_FALSE(prepared);
  EXPECT_EQ(prepared.error().message(),
            "s.json: objects[1]: the scene generates more than " + std::to_string(first->vertices) + " vertices");
}

TEST(OneCall, FileAndTextGiveTheSamePicture) {
  const std::string path = source_dir() + "/examples/geometry/solids.json";
  scene::RenderOptions small;
  small.width = 32;
  small.height = 24;
  auto from_file = scene::render_scene_file(path, small);
  auto text = read_file(path);
  ASSERT_TRUE(text);
  auto from_text = scene::render_scene_text(*text, "solids.json", source_dir() + "/examples/geometry", small);
  ASSERT_TRUE(from_file) << from_file.error().message();
  ASSERT_TRUE(from_text) << from_text.error().message();
  EXPECT_EQ(from_file->width, 32);
  EXPECT_EQ(from_file->samples, from_text->samples);
  auto missing = scene::render_scene_file(source_dir() + "/no-such-scene.json");
  ASSERT_FALSE(missing);
}

}  // namespace
}  // namespace glint::test
