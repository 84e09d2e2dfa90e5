// Opening only regular files, with the cause in words; the --confine test.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <sys/stat.h>

#include <glint/core/file.h>
#include <glint/core/input_file.h>

#include "support/image_compare.h"

namespace glint {
namespace {

namespace fs = std::filesystem;

std::string scratch(const std::string& name) { return test::output_dir() + "/core-input-" + name; }

std::string message_of(const std::string& path) {
  auto file = open_regular_file(path);
  return file ? std::string("opened") : file.error().message();
}

TEST(OpenRegularFile, SaysWhyAFileCannotBeRead) {
  const std::string file = scratch("plain.txt");
  std::ofstream(file) << "text";
  EXPECT_EQ(message_of(file), "opened");
  EXPECT_EQ(message_of(scratch("missing.txt")), scratch("missing.txt") + ": cannot open: no such file");
  EXPECT_EQ(message_of(test::output_dir()), test::output_dir() + ": is a directory, not a file");
  EXPECT_EQ(message_of("/dev/zero"), "/dev/zero: cannot open: not a regular file (a device, pipe or socket)");
}

TEST(OpenRegularFile, AFifoIsRefusedWithoutWaitingForAWriter) {
  const std::string fifo = scratch("fifo");
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(message_of(fifo), fifo + ": cannot open: not a regular file (a device, pipe or socket)");
  fs::remove(fifo);
}

TEST(OpenRegularFile, ReadFileRefusesDevices) {
  // /dev/zero never ends: read_file would fill memory up to its limit.
  auto text = read_file("/dev/zero");
  ASSERT_FALSE(text);
  EXPECT_EQ(text.error().what, "cannot open: not a regular file (a device, pipe or socket)");
}

TEST(InsideFolder, ResolvesDotDotAndSymbolicLinks) {
  const fs::path root = scratch("confine");
  fs::remove_all(root);
  fs::create_directories(root / "textures");
  std::ofstream(root / "textures" / "wood.png") << "x";
  std::ofstream(scratch("outside.mtl")) << "x";
  fs::create_symlink(fs::absolute(scratch("outside.mtl")), root / "link.mtl");
  fs::create_symlink("textures", root / "inner");

  const std::string folder = root.string();
  EXPECT_TRUE(is_inside_folder((root / "textures" / "wood.png").string(), folder));
  EXPECT_TRUE(is_inside_folder((root / "textures" / ".." / "model.mtl").string(), folder));
  EXPECT_TRUE(is_inside_folder((root / "inner" / "wood.png").string(), folder));
  EXPECT_TRUE(is_inside_folder((root / "not yet written.png").string(), folder));
  EXPECT_TRUE(is_inside_folder(folder, folder));
  EXPECT_FALSE(is_inside_folder((root / ".." / "outside.mtl").string(), folder));
  EXPECT_FALSE(is_inside_folder((root / "link.mtl").string(), folder));
  EXPECT_FALSE(is_inside_folder("/etc/passwd", folder));
  EXPECT_FALSE(is_inside_folder((root / "textures" / ".." / ".." / ".." / "etc" / "passwd").string(), folder));
  EXPECT_FALSE(is_inside_folder(folder + "-sibling/file", folder));
}

}  // namespace
}  // namespace glint
