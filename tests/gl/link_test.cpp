// Building a program against glint as a user would, with the pkg-config file
// (cc prog.c $(pkg-config --cflags --libs glint-gl)): every function glint's
// headers declare links (and glutGetProcAddress finds it by name), and a
// program that calls an OpenGL/GLU function glint does not implement fails
// to link, naming the function.
#include <filesystem>
#include <iterator>
#include <set>
#include <vector>
#include <string>

#include <gtest/gtest.h>

#include <glint/core/file.h>
#include <glint/core/png.h>

#include "header_parse.h"
#include "pending_entry_points.h"
#include "support/cli_runner.h"
#include "support/image_compare.h"
#include "support/shell.h"

namespace {

namespace fs = std::filesystem;

using Shell = glint::test::ShellRun;

Shell shell(const std::string& command) { return glint::test::run_shell(command + " 2>&1"); }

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

// The entry points pending_entry_points.h lists (and one of the imaging
// subset, which glint does not implement), called by a program that declares
// them itself as Mesa's headers would: the link fails, naming each.
TEST(GlLink, AProgramThatInitialisesGlewBuildsWithoutLibGlewAndSeesGlintsExtensions) {
  const fs::path dir = glint::test::scratch_path("gl-link-glew");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string source = (dir / "glew.c").string();
  ASSERT_TRUE(glint::write_text_file(
      source,
      "#include <GL/glew.h>\n#include <GL/glut.h>\n#include <stdio.h>\n"
      "static void display(void) {\n"
      "  printf(\"%d %d %d %d %d %d\\n\", GLEW_VERSION_1_1, GLEW_VERSION_1_2, GLEW_ARB_window_pos,\n"
      "         GLEW_ARB_multitexture, glewIsSupported(\"GL_EXT_fog_coord GL_ARB_window_pos\"),\n"
      "         glewIsSupported(\"GL_EXT_fog GL_ARB_window_pos\"));\n"
      "  glWindowPos2i(1, 1);\n  glFlush();\n}\n"
      "int main(int argc, char** argv) {\n  glutInit(&argc, argv);\n  glutCreateWindow(\"glew\");\n"
      "  glewExperimental = GL_TRUE;\n  if (glewInit() != GLEW_OK) return 1;\n"
      "  glutDisplayFunc(display);\n  glutMainLoop();\n  return 0;\n}\n"));
  const std::string binary = (dir / "glew").string();
  const Shell built = shell(compile_command(source, binary));
  ASSERT_EQ(built.status, 0) << built.output;
  const Shell ran = shell("GLINT_SIZE=8x8 GLINT_OUTPUT=" + dir.string() + " " + binary);
  ASSERT_EQ(ran.status, 0) << ran.output;
  // OpenGL 1.1, not 1.2; window positions and multitexture yes; a list is supported only whole.
  EXPECT_NE(ran.output.find("1 0 1 1 1 0\n"), std::string::npos) << ran.output;
}

TEST(GlLink, AnUnimplementedFunctionFailsAtLinkTimeByName) {
  const fs::path dir = glint::test::scratch_path("gl-link-missing");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string source = (dir / "missing.c").string();
  std::string program = "#include <GL/freeglut.h>\nvoid glColorTable(void);\n";
  std::string calls = "glColorTable();";
  std::vector<glint::test::PendingEntryPoint> pending_all(std::begin(glint::test::pending_entry_points),
                                                          std::end(glint::test::pending_entry_points));
  pending_all.insert(pending_all.end(), std::begin(glint::test::pending_glut_functions),
                     std::end(glint::test::pending_glut_functions));
  for (const auto& pending : pending_all) {
    program += "void " + std::string(pending.name) + "(void);\n";
    calls += " " + std::string(pending.name) + "();";
  }
  ASSERT_TRUE(glint::write_text_file(source, program + "int main(void) { " + calls + " return 0; }\n"));
  const Shell built = shell(compile_command(source, (dir / "missing").string()));
  EXPECT_NE(built.status, 0);
  EXPECT_NE(built.output.find("undefined reference to `glColorTable'"), std::string::npos) << built.output;
  for (const auto& pending : pending_all)
    EXPECT_NE(built.output.find("undefined reference to `" + std::string(pending.name) + "'"), std::string::npos)
        << pending.name << " links now (" << pending.reason
        << "): declare it in glint's header and remove it from pending_entry_points.h";
  EXPECT_FALSE(fs::exists(dir / "missing"));
}

// A program that takes the address of every function glint's headers
// declare links, and glutGetProcAddress returns each of those addresses by name.
TEST(GlLink, EveryDeclaredFunctionLinksAndIsFoundByName) {
  const fs::path dir = glint::test::scratch_path("gl-link-declared");
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::set<std::string> names;
  for (const char* header : {"gl.h", "glext.h", "glu.h", "freeglut_std.h", "freeglut_ext.h"})
    for (const auto& p : glint::test::prototypes(
             glint::test::read_text(glint::test::source_dir() + "/include/glint/gl/GL/" + header)))
      names.insert(p.name);
  ASSERT_GT(names.size(), 500u);
  std::string program =
      "#define GL_GLEXT_PROTOTYPES 1\n#include <GL/freeglut.h>\n#include <GL/glu.h>\n#include <stdio.h>\n"
      "struct named { const char* name; GLUTproc proc; };\nstatic const struct named procs[] = {\n";
  for (const std::string& name : names) program += "  {\"" + name + "\", (GLUTproc)" + name + "},\n";
  program +=
      "};\nint main(void) {\n  int missing = 0;\n"
      "  for (size_t i = 0; i < sizeof procs / sizeof procs[0]; ++i)\n"
      "    if (glutGetProcAddress(procs[i].name) != procs[i].proc) { printf(\"not found: %s\\n\", procs[i].name); "
      "++missing; }\n"
      "  if (glutGetProcAddress(\"glColorTable\") != NULL) { printf(\"found glColorTable\\n\"); ++missing; }\n"
      "  printf(\"%d of %d\\n\", (int)(sizeof procs / sizeof procs[0]) - missing, (int)(sizeof procs / sizeof "
      "procs[0]));\n  return missing != 0;\n}\n";
  const std::string source = (dir / "declared.c").string();
  ASSERT_TRUE(glint::write_text_file(source, program));
  const std::string binary = (dir / "declared").string();
  const Shell built = shell(compile_command(source, binary));
  ASSERT_EQ(built.status, 0) << built.output;
  const Shell ran = shell(binary);
  EXPECT_EQ(ran.status, 0) << ran.output;
}

}  // namespace
