// Building a program against glint as a user would, with the pkg-config file
// (cc prog.c $(pkg-config --cflags --libs glint-gl)), and what happens to a
// program that calls an OpenGL/GLUT function glint does not implement: the
// link fails, naming the function.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include <glint/core/file.h>
#include <glint/core/png.h>

#include "support/cli_runner.h"
#include "support/image_compare.h"

namespace {

namespace fs = std::filesystem;

struct Shell {
  int status;
  std::string output;
};

Shell shell(const std::string& command) {
  Shell result{-1, {}};
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return result;
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) result.output.append(buffer, n);
  const int status = pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

std::string compile_command(const std::string& source, const std::string& binary) {
  return std::string("PKG_CONFIG_PATH=") + GLINT_GL_PC_DIR + " " + GLINT_C_COMPILER + " " + GLINT_EXTRA_FLAGS + " " +
         source + " -o " + binary + " $(PKG_CONFIG_PATH=" + GLINT_GL_PC_DIR + " pkg-config --cflags --libs glint-gl)";
}

TEST(GlLink, AnExampleBuildsWithThePkgConfigFileAndRunsHeadless) {
  const fs::path dir = glint::test::scratch_path("gl-link-teapot");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string binary = (dir / "teapot").string();
  const Shell built = shell(compile_command(glint::test::source_dir() + "/examples/gl/teapot.c", binary));
  ASSERT_EQ(built.status, 0) << built.output;
  const Shell ran = shell("GLINT_SIZE=32x24 GLINT_OUTPUT=" + dir.string() + " " + binary);
  ASSERT_EQ(ran.status, 0) << ran.output;
  auto frame = glint::read_png_rgba8((dir / "frame-0000.png").string());
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->width, 32);
  EXPECT_EQ(frame->height, 24);
}

TEST(GlLink, AnUnimplementedFunctionFailsAtLinkTimeByName) {
  const fs::path dir = glint::test::scratch_path("gl-link-missing");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string source = (dir / "missing.c").string();
  ASSERT_TRUE(glint::write_text_file(source,
                                     "#include <GL/freeglut.h>\n"
                                     "int main(void) { glIndexMask(1);"
                                     " return 0; }\n"));
  const Shell built = shell(compile_command(source, (dir / "missing").string()));
  EXPECT_NE(built.status, 0);
  EXPECT_NE(built.output.find("undefined reference to `glIndexMask'"), std::string::npos) << built.output;
  EXPECT_FALSE(fs::exists(dir / "missing"));
}

}  // namespace
