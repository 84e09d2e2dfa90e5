// Models from anyone: only regular files are read, --confine keeps every
// read inside the model's folder, a file that is not of the format is named
// but never quoted, and what is quoted cannot reach the terminal raw.

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include <glint/io/model.h>
#include <glint/io/mtl.h>
#include <glint/io/obj.h>

#include "support/image_compare.h"

namespace glint::io {
namespace {

namespace fs = std::filesystem;

// A fresh folder under the test output, with `files` (name -> contents) in it.
fs::path folder_with(const std::string& name, const std::vector<std::pair<std::string, std::string>>& files) {
  const fs::path folder = fs::path(test::output_dir()) / ("io-untrusted-" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  for (const auto& [file, text] : files) {
    fs::create_directories((folder / file).parent_path());
    std::ofstream(folder / file, std::ios::binary) << text;
  }
  return folder;
}

const std::string secret = "root:x:0:0:SECRET-LINE:/root:/bin/bash\ndaemon:x:1:1:ANOTHER-SECRET\n";
const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

std::string all_text(const Result<LoadedModel>& model) {
  if (!model) return model.error().message();
  std::string text;
  for (const std::string& warning : model->stats.warnings) text += warning + "\n";
  return text;
}

TEST(UntrustedInput, ConfineRefusesAMaterialLibraryOutsideTheModelsFolder) {
  const fs::path root =
      folder_with("confine-mtllib", {{"secret.txt", secret}, {"model/a.obj", "mtllib ../secret.txt\n" + triangle}});
  LoadOptions confined;
  confined.confine = true;
  auto model = load_model((root / "model" / "a.obj").string(), confined);
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message(),
            (root / "model" / "a.obj").string() +
                ":1:1: material library '../secret.txt' is outside the model's folder; refused (reading is "
                "confined to it)");
}

TEST(UntrustedInput, ConfineFollowsSymbolicLinksOutOfTheFolder) {
  const fs::path root = folder_with(
      "confine-link", {{"secret.mtl", "newmtl s\nKd 1 0 0\n"}, {"model/a.obj", "mtllib inside.mtl\n" + triangle}});
  fs::create_symlink(root / "secret.mtl", root / "model" / "inside.mtl");
  LoadOptions confined;
  confined.confine = true;
  EXPECT_FALSE(load_model((root / "model" / "a.obj").string(), confined));
  EXPECT_TRUE(load_model((root / "model" / "a.obj").string())) << "without --confine the link is read";
}

TEST(UntrustedInput, ConfineRefusesATextureOutsideTheModelsFolder) {
  const fs::path root = folder_with("confine-texture", {{"model/a.mtl", "newmtl m\nmap_Kd /etc/hostname\n"},
                                                        {"model/b.mtl", "newmtl m\nmap_Kd maps/wood.png\n"},
                                                        {"model/maps/wood.png", "not decoded here"},
                                                        {"model/a.obj", "mtllib a.mtl\nusemtl m\n" + triangle},
                                                        {"model/b.obj", "mtllib b.mtl\nusemtl m\n" + triangle}});
  LoadOptions confined;
  confined.confine = true;
  auto outside = load_model((root / "model" / "a.obj").string(), confined);
  ASSERT_FALSE(outside);
  EXPECT_EQ(outside.error().message(), (root / "model" / "a.mtl").string() +
                                           ": texture '/etc/hostname' (map_Kd of material 'm') is outside the "
                                           "model's folder; refused (reading is confined to it)");
  auto inside = load_model((root / "model" / "b.obj").string(), confined);
  ASSERT_TRUE(inside) << inside.error().message();
  EXPECT_TRUE(inside->stats.warnings.empty()) << all_text(inside);
}

TEST(UntrustedInput, DevicesAreNeverOpened) {
  const fs::path root = folder_with("devices", {{"a.mtl", "newmtl m\nmap_Kd /dev/zero\n"},
                                                {"a.obj", "mtllib /dev/zero a.mtl\nusemtl m\n" + triangle}});
  auto model = load_model((root / "a.obj").string());
  ASSERT_TRUE(model) << model.error().message();
  const std::vector<std::string> expected = {
      (root / "a.obj").string() +
          ":1:1: material library '/dev/zero': cannot open: not a regular file (a device, pipe or socket); its "
          "materials use the default",
      (root / "a.mtl").string() +
          ": texture '/dev/zero' (map_Kd of material 'm'): cannot open: not a regular file (a device, pipe or socket)"};
  EXPECT_EQ(model->stats.warnings, expected);

  auto device_model = load_model("/dev/zero.obj");
  EXPECT_FALSE(device_model);
  auto info = load_model("/dev/null");
  ASSERT_FALSE(info);
  EXPECT_EQ(info.error().message(), "/dev/null: cannot open: not a regular file (a device, pipe or socket)");
}

TEST(UntrustedInput, AFileThatIsNoMaterialLibraryIsNamedButNotQuoted) {
  const fs::path root = folder_with("not-mtl", {{"secret.txt", secret}, {"a.obj", "mtllib secret.txt\n" + triangle}});
  auto failed = load_model((root / "a.obj").string());
  ASSERT_FALSE(failed);
  EXPECT_EQ(failed.error().message(),
            (root / "secret.txt").string() + ":1:1: not a material library: this line is no MTL statement");

  LoadOptions skip;
  skip.obj.on_bad_element = BadElementPolicy::skip;
  auto skipped = load_model((root / "a.obj").string(), skip);
  ASSERT_TRUE(skipped) << skipped.error().message();
  const std::string warnings = all_text(skipped);
  EXPECT_NE(warnings.find("secret.txt:1:1: not a material library"), std::string::npos) << warnings;
  EXPECT_EQ(warnings.find("SECRET"), std::string::npos) << warnings;
  EXPECT_EQ(warnings.find("root:x"), std::string::npos) << warnings;
}

TEST(UntrustedInput, AFileThatIsNoObjIsNamedButNotQuoted) {
  const fs::path root = folder_with("not-obj", {{"secret.obj", secret}, {"comments.obj", "# nothing yet\n"}});
  auto model = load_model((root / "secret.obj").string());
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message(),
            (root / "secret.obj").string() + ":1:1: not an OBJ file: this line is no OBJ statement, nor is any other");
  EXPECT_TRUE(load_model((root / "comments.obj").string())) << "an OBJ of comments alone is empty, not foreign";
}

TEST(UntrustedInput, QuotedTokensAreEscapedAndCut) {
  std::string message = parse_obj("v 1 \x1b[2J\n", "m.obj").error().message();
  EXPECT_EQ(message, "m.obj:1:5: malformed number '\\x1B[2J'");
  message = parse_obj("f 1 2 \x1b]0;title\x07\n", "m.obj").error().message();
  EXPECT_EQ(message.find('\x1b'), std::string::npos) << message;
  EXPECT_EQ(message.find('\x07'), std::string::npos) << message;
  message = parse_obj("v 1 " + std::string(1'000'000, '7') + "x 3\n", "m.obj").error().message();
  EXPECT_LT(message.size(), 120u) << message;
  EXPECT_NE(message.find("...'"), std::string::npos) << message;

  auto model = parse_obj(triangle + "\x1b[31mred 1\nglint:\rforged 2\n", "m.obj");
  ASSERT_TRUE(model) << model.error().message();
  for (const std::string& warning : model->warnings) {
    EXPECT_EQ(warning.find('\x1b'), std::string::npos) << warning;
    EXPECT_EQ(warning.find('\r'), std::string::npos) << warning;
  }
  ASSERT_EQ(model->warnings.size(), 2u);
  EXPECT_EQ(model->warnings[0], "m.obj:5:1: unknown statement '\\x1B[31mred'; 1 statement ignored");

  std::vector<std::string> warnings;
  auto mtl = parse_mtl("newmtl a\nKd 1 \x1b[0m 0\n", "lib.mtl", "", warnings);
  ASSERT_FALSE(mtl);
  EXPECT_EQ(mtl.error().message(), "lib.mtl:2:6: malformed number '\\x1B[0m'");
}

}  // namespace
}  // namespace glint::io
