// glint mandelbrot --exr, then glint colorize: the same colouring flags give
// the same PNG bytes; per-frame keyframes; bad inputs refused.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/cli_runner.h"
#include "support/image_compare.h"

namespace glint::test {
namespace {

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::vector<std::string> joined(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

void expect_same_bytes(const std::vector<std::string>& render, const std::vector<std::string>& colouring,
                       const std::string& name) {
  const std::string dir = fresh_folder("colorize-" + name);
  const std::string exr = dir + "/f.exr", rendered = dir + "/a.png", coloured = dir + "/b.png";
  CliRun run = run_glint(joined(joined(render, colouring), {"--exr", exr, "-o", rendered, "-q"}));
  ASSERT_EQ(run.exit_status, 0) << run.err;
  run = run_glint(joined({"colorize", exr, "-o", coloured}, colouring));
  ASSERT_EQ(run.exit_status, 0) << run.err;
  const std::string a = read_bytes(rendered), b = read_bytes(coloured);
  EXPECT_GT(a.size(), 100u);
  EXPECT_TRUE(a == b) << name << ": colorize's PNG differs from the render's";
}

const std::vector<std::string> view = {"mandelbrot", "--re",   "-0.7436", "--im",         "0.1318", "--zoom",
                                       "300",        "--size", "80x60",   "--iterations", "600"};

TEST(MediaColorize, SameBytesAsTheRenderDefault) { expect_same_bytes(view, {}, "default"); }
TEST(MediaColorize, SameBytesAsTheRenderBands) { expect_same_bytes(view, {"--bands"}, "bands"); }
TEST(MediaColorize, SameBytesAsTheRenderSmooth) {
  expect_same_bytes(view, {"--smooth", "--palette", "ocean", "--cycle", "37.5"}, "smooth");
}
TEST(MediaColorize, SameBytesAsTheRenderEqualised) { expect_same_bytes(view, {"--equalize"}, "equalize"); }
TEST(MediaColorize, SameBytesAsTheRenderDistance16) {
  expect_same_bytes(view, {"--smooth", "--distance", "--depth", "16"}, "distance16");
}
TEST(MediaColorize, SameBytesAsTheRenderJulia) {
  expect_same_bytes({"julia", "--c", "-0.8,0.156", "--size", "64x48", "--iterations", "300"}, {"--smooth"}, "julia");
}
// A deep view (perturbation, extended exponents past 1e290), and one
// location file's (the vectorised kernel and BLA).
TEST(MediaColorize, SameBytesAsTheRenderDeep) {
  expect_same_bytes({"mandelbrot", "--location", source_dir() + "/tests/data/mandelbrot/4e533.txt", "--size", "40x30"},
                    {"--smooth", "--distance"}, "4e533");
}
TEST(MediaColorize, SameBytesAsTheRender5e113) {
  expect_same_bytes({"mandelbrot", "--location", source_dir() + "/tests/data/mandelbrot/5e113.txt", "--size", "37x29"},
                    {"--smooth"}, "5e113");
}

TEST(MediaColorize, FramesWriteAKeyframeEach) {
  const std::string dir = fresh_folder("colorize-frames");
  const CliRun run = run_glint(joined(view, {"--frames", "3", "--exr", dir + "/k.exr", "-o", dir + "/k.png", "-q"}));
  ASSERT_EQ(run.exit_status, 0) << run.err;
  for (const char* name : {"/k-0000.exr", "/k-0001.exr", "/k-0002.exr"})
    EXPECT_GT(read_bytes(dir + name).size(), 1000u) << name;
  const CliRun coloured = run_glint({"colorize", dir + "/k-0002.exr", "-o", dir + "/c.png"});
  EXPECT_EQ(coloured.exit_status, 0) << coloured.err;
  EXPECT_EQ(read_bytes(dir + "/c.png"), read_bytes(dir + "/k-0002.png"));
}

TEST(MediaColorize, RefusesBadInput) {
  const std::string dir = fresh_folder("colorize-bad");
  CliRun run = run_glint({"colorize", dir + "/absent.exr", "-o", dir + "/b.png"});
  EXPECT_EQ(run.exit_status, 2);
  EXPECT_NE(run.err.find("absent.exr"), std::string::npos) << run.err;
  std::ofstream(dir + "/text.exr") << "not an image\n";
  run = run_glint({"colorize", dir + "/text.exr", "-o", dir + "/b.png"});
  EXPECT_EQ(run.exit_status, 2);
  EXPECT_NE(run.err.find("not a readable EXR file"), std::string::npos) << run.err;
  run = run_glint({"colorize", dir + "/text.exr", "-o", dir + "/b.png", "--palette", "nope"});
  EXPECT_EQ(run.exit_status, 2);
  EXPECT_NE(run.err.find("--palette"), std::string::npos) << run.err;
  // Nothing is left behind by a refused run.
  EXPECT_EQ(read_bytes(dir + "/b.png"), "");
}

}  // namespace
}  // namespace glint::test
