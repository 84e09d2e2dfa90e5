// Scenes from anyone (PrepareOptions::confine, `glint render --confine`):
// every model and texture the scene names, and every material library and
// texture those models name, must lie inside the confining folder (by
// default the scene file's). Each refusal names the key's path and the file;
// without confinement the same scenes are read.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include <glint/scene/loader.h>
#include <glint/scene/prepare.h>

#include "support/image_compare.h"

namespace glint::test {
namespace {

namespace fs = std::filesystem;

const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n";

// A fresh folder under the test output holding `files` (name -> contents);
// names ending in ".png" get a real image, the golden tests' checker.
fs::path folder_with(const std::string& name, const std::vector<std::pair<std::string, std::string>>& files) {
  const fs::path folder = fs::path(output_dir()) / ("scene-confine-" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  for (const auto& [file, text] : files) {
    fs::create_directories((folder / file).parent_path());
    if (file.ends_with(".png"))
      fs::copy_file(source_dir() + "/tests/golden/scene/textures/checker.png", folder / file);
    else
      std::ofstream(folder / file, std::ios::binary) << text;
  }
  return folder;
}

// Prepares the scene `objects` (JSON) of scene file FOLDER/scene/s.json.
Result<scene::PreparedScene> prepare(const fs::path& folder, const std::string& objects, bool confine,
                                     const std::string& root = {}) {
  const fs::path scene_dir = folder / "scene";
  auto scene = scene::parse_scene(R"({"image": {"width": 8, "height": 8}, "objects": )" + objects + "}",
                                  (scene_dir / "s.json").string(), scene_dir.string());
  if (!scene) return scene.error();
  scene::PrepareOptions options;
  options.confine = confine;
  options.confine_root = root;
  return scene::prepare_scene(*scene, options);
}

std::string mesh(const std::string& file) { return R"([{"type": "mesh", "file": ")" + file + R"("}])"; }

// Refused with confinement, with exactly `message` after the scene file's
// name; read without it.
void expect_confined(const fs::path& folder, const std::string& objects, const std::string& message) {
  auto confined = prepare(folder, objects, true);
  ASSERT_FALSE(confined) << objects;
  EXPECT_EQ(confined.error().message(), (folder / "scene" / "s.json").string() + ": " + message);
  auto open = prepare(folder, objects, false);
  EXPECT_TRUE(open) << open.error().message();
}

TEST(SceneConfine, RefusesAModelNamedOutsideTheScenesFolder) {
  const fs::path folder = folder_with("escape", {{"outside.obj", triangle}, {"scene/inside.obj", triangle}});
  expect_confined(folder, mesh("../outside.obj"),
                  "objects[0].file: \"../outside.obj\" is outside the scene's folder; refused (reading is confined "
                  "to it)");
  // The same file by its absolute name.
  const std::string absolute = (folder / "outside.obj").string();
  expect_confined(folder, mesh(absolute),
                  "objects[0].file: \"" + absolute +
                      "\" is outside the scene's folder; refused (reading is confined to it)");
  // A "../" that comes back inside is inside.
  auto back_inside = prepare(folder, mesh("../scene/inside.obj"), true);
  EXPECT_TRUE(back_inside) << back_inside.error().message();
}

TEST(SceneConfine, RefusesASymbolicLinkLeadingOut) {
  const fs::path folder = folder_with("link", {{"outside.obj", triangle}, {"scene/.keep", ""}});
  fs::create_symlink(folder / "outside.obj", folder / "scene" / "link.obj");
  expect_confined(folder, mesh("link.obj"),
                  "objects[0].file: \"link.obj\" is outside the scene's folder; refused (reading is confined to "
                  "it)");
}

TEST(SceneConfine, RefusesWhatAModelInsideNamesOutside) {
  const fs::path folder = folder_with(
      "model-files", {{"secret.mtl", "newmtl s\nKd 1 0 0\n"},
                      {"scene/models/a.obj", "mtllib ../../secret.mtl\n" + triangle},
                      {"scene/models/b.mtl", "newmtl m\nmap_Kd /etc/hostname\n"},
                      {"scene/models/b.obj", "mtllib b.mtl\nusemtl m\n" + triangle},
                      {"scene/models/c.mtl", "newmtl m\nmap_Kd ../maps/wood.png\n"},
                      {"scene/maps/wood.png", ""},
                      {"scene/models/c.obj", "mtllib c.mtl\nusemtl m\n" + triangle}});
  const std::string scene_dir = (folder / "scene").string();
  expect_confined(folder, mesh("models/a.obj"),
                  "objects[0].file: " + scene_dir +
                      "/models/a.obj:1:1: material library '../../secret.mtl' is outside the folder '" + scene_dir +
                      "'; refused (reading is confined to it)");
  expect_confined(folder, mesh("models/b.obj"),
                  "objects[0].file: " + scene_dir +
                      "/models/b.mtl: texture '/etc/hostname' (map_Kd of material 'm') is outside the folder '" +
                      scene_dir + "'; refused (reading is confined to it)");
  // A texture beside the model's folder is still inside the scene's, and is read.
  auto inside = prepare(folder, mesh("models/c.obj"), true);
  ASSERT_TRUE(inside) << inside.error().message();
  EXPECT_EQ(inside->textures.size(), 1u);
  EXPECT_TRUE(inside->warnings.empty());
}

TEST(SceneConfine, RefusesATextureNamedOutsideTheScenesFolder) {
  const fs::path folder = folder_with("texture", {{"checker.png", ""}, {"scene/checker.png", ""}});
  const std::string cube = R"([{"type": "cube"}, {"type": "cube", "material": {"texture": "../checker.png"}}])";
  expect_confined(folder, cube,
                  "objects[1].material.texture: \"../checker.png\" is outside the scene's folder; refused (reading "
                  "is confined to it)");
  auto inside = prepare(folder, R"([{"type": "cube", "material": {"texture": "checker.png"}}])", true);
  ASSERT_TRUE(inside) << inside.error().message();
  EXPECT_EQ(inside->textures.size(), 1u);
}

TEST(SceneConfine, TheCallerMayNameTheFolder) {
  // A server keeps scenes and models in one tree: scene/ names ../models/.
  const fs::path folder = folder_with("root", {{"models/m.obj", triangle}, {"scene/.keep", ""}});
  EXPECT_FALSE(prepare(folder, mesh("../models/m.obj"), true)) << "outside the scene's own folder";
  auto in_root = prepare(folder, mesh("../models/m.obj"), true, folder.string());
  EXPECT_TRUE(in_root) << in_root.error().message();
  // A root narrower than the scene's folder confines the scene's own files too.
  auto narrow = prepare(folder, mesh("../models/m.obj"), true, (folder / "models" / "none").string());
  ASSERT_FALSE(narrow);
  EXPECT_NE(narrow.error().message().find("objects[0].file: \"../models/m.obj\" is outside the folder '" +
                                          (folder / "models" / "none").string() + "'"),
            std::string::npos)
      << narrow.error().message();
}

}  // namespace
}  // namespace glint::test
