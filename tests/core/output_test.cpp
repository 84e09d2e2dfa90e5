// Output files: links followed, streams written directly, modes and hard
// links kept, read-only files refused, a full disk named, and OutputSet's
// all-or-none. Device nodes are private ones made with mknod in the test's
// own folder (the suite runs as root); without the privilege those tests skip.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <thread>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <glint/core/file.h>
#include <glint/core/png.h>

#include "support/image_compare.h"

namespace glint {
namespace {

namespace fs = std::filesystem;

std::string folder(const std::string& name) {
  const std::string path = test::output_dir() + "/core-output-" + name;
  fs::remove_all(path);
  fs::create_directories(path);
  return path;
}

std::string contents(const std::string& path) {
  auto text = read_file(path);
  return text ? *text : "<unreadable: " + text.error().message() + ">";
}

// The names in `dir`, to show that no temporary file is left.
std::vector<std::string> names_in(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

struct stat stat_of(const std::string& path) {
  struct stat info {};
  EXPECT_EQ(::lstat(path.c_str(), &info), 0) << path;
  return info;
}

Image8 small_image() {
  Image8 image(8, 8, 3);
  for (std::size_t i = 0; i < image.samples.size(); ++i) image.samples[i] = static_cast<std::uint8_t>(i);
  return image;
}

TEST(OutputFile, SymbolicLinkIsFollowedAndKept) {
  const std::string dir = folder("link");
  ASSERT_TRUE(write_text_file(dir + "/target.txt", "old"));
  fs::create_symlink("target.txt", dir + "/link.txt");
  ASSERT_TRUE(write_text_file(dir + "/link.txt", "new"));
  EXPECT_TRUE(S_ISLNK(stat_of(dir + "/link.txt").st_mode));
  EXPECT_EQ(contents(dir + "/target.txt"), "new");
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"link.txt", "target.txt"}));
}

TEST(OutputFile, DanglingLinkCreatesItsTarget) {
  const std::string dir = folder("dangling");
  fs::create_directories(dir + "/sub");
  fs::create_symlink("sub/made.txt", dir + "/link.txt");
  ASSERT_TRUE(write_text_file(dir + "/link.txt", "made"));
  EXPECT_TRUE(S_ISLNK(stat_of(dir + "/link.txt").st_mode));
  EXPECT_EQ(contents(dir + "/sub/made.txt"), "made");
  EXPECT_EQ(names_in(dir + "/sub"), std::vector<std::string>{"made.txt"});
}

TEST(OutputFile, KeepsTheReplacedFilesMode) {
  const std::string path = folder("mode") + "/secret.txt";
  ASSERT_TRUE(write_text_file(path, "old"));
  ASSERT_EQ(::chmod(path.c_str(), 0600), 0);
  ASSERT_TRUE(write_text_file(path, "new"));
  EXPECT_EQ(stat_of(path).st_mode & 07777, 0600u);
  EXPECT_EQ(contents(path), "new");
}

TEST(OutputFile, RefusesAFileWithoutWritePermission) {
  const std::string dir = folder("readonly");
  const std::string path = dir + "/keep.txt";
  ASSERT_TRUE(write_text_file(path, "precious"));
  ASSERT_EQ(::chmod(path.c_str(), 0444), 0);
  const Status status = write_text_file(path, "overwritten");
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().where, path);
  EXPECT_NE(status.error().what.find("read-only"), std::string::npos) << status.error().what;
  EXPECT_EQ(contents(path), "precious");
  EXPECT_FALSE(check_output_path(path));
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"keep.txt"});
}

TEST(OutputFile, HardLinksKeepSharingTheNewContent) {
  const std::string dir = folder("hardlink");
  ASSERT_TRUE(write_text_file(dir + "/a.txt", "old"));
  fs::create_hard_link(dir + "/a.txt", dir + "/b.txt");
  const ino_t inode = stat_of(dir + "/a.txt").st_ino;
  ASSERT_TRUE(write_text_file(dir + "/a.txt", "new and longer"));
  EXPECT_EQ(contents(dir + "/b.txt"), "new and longer");
  EXPECT_EQ(stat_of(dir + "/a.txt").st_ino, inode);
  EXPECT_EQ(stat_of(dir + "/a.txt").st_nlink, 2u);
  ASSERT_TRUE(write_text_file(dir + "/b.txt", "short"));
  EXPECT_EQ(contents(dir + "/a.txt"), "short");
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"a.txt", "b.txt"}));
}

TEST(OutputFile, FolderAndMissingFolderAreErrors) {
  const std::string dir = folder("folders");
  const Status into_folder = write_text_file(dir, "x");
  ASSERT_FALSE(into_folder);
  EXPECT_NE(into_folder.error().what.find("is a folder"), std::string::npos) << into_folder.error().what;
  const Status missing = check_output_path(dir + "/nowhere/x.txt");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().where, dir + "/nowhere/x.txt");
  EXPECT_NE(missing.error().what.find("no such file or directory"), std::string::npos) << missing.error().what;
}

TEST(OutputFile, FifoIsWrittenDirectly) {
  const std::string fifo = folder("fifo") + "/pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] {
    std::FILE* in = std::fopen(fifo.c_str(), "rb");
    if (in == nullptr) return;
    char buffer[256];
    std::size_t got = 0;
    while ((got = std::fread(buffer, 1, sizeof buffer, in)) > 0) received.append(buffer, got);
    std::fclose(in);
  });
  const Status status = write_text_file(fifo, "through the pipe");
  reader.join();
  ASSERT_TRUE(status) << status.error().message();
  EXPECT_EQ(received, "through the pipe");
  EXPECT_TRUE(S_ISFIFO(stat_of(fifo).st_mode));
}

// A private copy of a character device (1, minor): /dev/null is 3, /dev/full 7.
std::string device_node(const std::string& dir, const std::string& name, unsigned minor) {
  const std::string path = dir + "/" + name;
  return ::mknod(path.c_str(), S_IFCHR | 0666, makedev(1, minor)) == 0 ? path : std::string();
}

TEST(OutputFile, DeviceIsWrittenNotReplaced) {
  const std::string dir = folder("device");
  const std::string null = device_node(dir, "null", 3);
  if (null.empty()) GTEST_SKIP() << "mknod needs CAP_MKNOD (the suite runs as root)";
  ASSERT_TRUE(write_png(null, small_image()));
  EXPECT_TRUE(S_ISCHR(stat_of(null).st_mode));
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"null"});
}

TEST(OutputFile, FullDiskIsNamedAndLibpngStaysQuiet) {
  const std::string dir = folder("full");
  const std::string full = device_node(dir, "full", 7);
  if (full.empty()) GTEST_SKIP() << "mknod needs CAP_MKNOD (the suite runs as root)";
  // libpng's own messages would go to standard error: catch it.
  const std::string caught = dir + "/stderr.txt";
  std::fflush(stderr);
  const int saved = ::dup(2);
  const int into = ::open(caught.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  ::dup2(into, 2);
  const Status png = write_png(full, small_image());
  const Status text = write_text_file(full, std::string(100000, 'x'));
  std::fflush(stderr);
  ::dup2(saved, 2);
  ::close(saved);
  ::close(into);
  ASSERT_FALSE(png);
  EXPECT_EQ(png.error().message(), full + ": no space left on device");
  ASSERT_FALSE(text);
  EXPECT_EQ(text.error().message(), full + ": no space left on device");
  EXPECT_EQ(contents(caught), "");
}

TEST(OutputSet, WritesAllAtCommit) {
  const std::string dir = folder("set");
  ASSERT_TRUE(write_text_file(dir + "/b.txt", "old b"));
  {
    OutputSet outputs;
    ASSERT_TRUE(outputs.add(dir + "/a.txt"));
    ASSERT_TRUE(outputs.add(dir + "/b.txt"));
    ASSERT_TRUE(write_text_file(dir + "/a.txt", "new a"));
    ASSERT_TRUE(write_text_file(dir + "/b.txt", "new b"));
    ASSERT_TRUE(write_text_file(dir + "/c.txt", "joined on write"));
    EXPECT_FALSE(fs::exists(dir + "/a.txt"));
    EXPECT_EQ(contents(dir + "/b.txt"), "old b");
    ASSERT_TRUE(outputs.commit());
  }
  EXPECT_EQ(contents(dir + "/a.txt"), "new a");
  EXPECT_EQ(contents(dir + "/b.txt"), "new b");
  EXPECT_EQ(contents(dir + "/c.txt"), "joined on write");
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"a.txt", "b.txt", "c.txt"}));
}

TEST(OutputSet, UncommittedLeavesNothing) {
  const std::string dir = folder("rollback");
  ASSERT_TRUE(write_text_file(dir + "/b.txt", "old b"));
  {
    OutputSet outputs;
    ASSERT_TRUE(outputs.add(dir + "/a.txt"));
    ASSERT_TRUE(outputs.add(dir + "/b.txt"));
    const Status missing = outputs.add(dir + "/nowhere/c.txt");
    EXPECT_FALSE(missing);
    ASSERT_TRUE(write_text_file(dir + "/a.txt", "new a"));
    ASSERT_TRUE(write_text_file(dir + "/b.txt", "new b"));
  }
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"b.txt"});
  EXPECT_EQ(contents(dir + "/b.txt"), "old b");
}

TEST(OutputSet, TheSameFileTwiceIsAnError) {
  const std::string dir = folder("twice");
  ASSERT_TRUE(write_text_file(dir + "/a.txt", "a"));
  fs::create_symlink("a.txt", dir + "/alias.txt");
  OutputSet outputs;
  ASSERT_TRUE(outputs.add(dir + "/a.txt"));
  EXPECT_FALSE(outputs.add(dir + "/./a.txt"));
  const Status alias = outputs.add(dir + "/alias.txt");
  ASSERT_FALSE(alias);
  EXPECT_NE(alias.error().what.find("twice"), std::string::npos);
}

TEST(OutputSet, AnInnerSetJoinsTheOpenOne) {
  const std::string dir = folder("nested");
  OutputSet outer;
  {
    OutputSet inner;
    ASSERT_TRUE(inner.add(dir + "/a.txt"));
    ASSERT_TRUE(write_text_file(dir + "/a.txt", "a"));
    ASSERT_TRUE(inner.commit());
  }
  EXPECT_FALSE(fs::exists(dir + "/a.txt"));
  EXPECT_FALSE(outer.add(dir + "/a.txt"));  // already the outer set's
  ASSERT_TRUE(outer.commit());
  EXPECT_EQ(contents(dir + "/a.txt"), "a");
}

TEST(OutputSet, AFullDiskAtCommitLeavesTheRenamesUndone) {
  const std::string dir = folder("set-full");
  const std::string full = device_node(dir, "full", 7);
  if (full.empty()) GTEST_SKIP() << "mknod needs CAP_MKNOD (the suite runs as root)";
  OutputSet outputs;
  ASSERT_TRUE(outputs.add(dir + "/a.txt"));
  ASSERT_TRUE(outputs.add(full));
  ASSERT_TRUE(write_text_file(dir + "/a.txt", "a"));
  ASSERT_TRUE(write_text_file(full, "held back until commit"));
  const Status committed = outputs.commit();
  ASSERT_FALSE(committed);
  EXPECT_EQ(committed.error().message(), full + ": no space left on device");
  EXPECT_FALSE(fs::exists(dir + "/a.txt"));
}

}  // namespace
}  // namespace glint
