// glint's drop-in headers against the system's Mesa and freeglut headers:
// every GL_, GLU_ and GLUT_ constant glint defines with a number must have
// the value the reference headers give it (so that a program compiled
// against either header means the same thing); every enumerant and entry
// point of OpenGL 1.1 and GLU 1.3 is declared, except those
// pending_entry_points.h lists; every prototype has Mesa's signature, checked
// by the compiler against Mesa's own headers; and GL_GLEXT_PROTOTYPES
// decides which prototypes are visible as it does with Mesa's headers.

#include <filesystem>
#include <map>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include <glint/core/file.h>

#include "header_parse.h"
#include "pending_entry_points.h"
#include "support/cli_runner.h"
#include "support/image_compare.h"
#include "support/shell.h"

namespace {

using glint::test::numeric_defines;
using glint::test::Prototype;
using glint::test::prototypes;
using glint::test::read_text;
using glint::test::up_to;

const std::string mesa_dir = "/usr/include/GL/";
// Mesa's gl.h declares OpenGL 1.0 and 1.1 before this comment, 1.2 and 1.3 after it.
const std::string mesa_gl12_marker = " * OpenGL 1.2";

std::string glint_header(const std::string& name) {
  return read_text(glint::test::source_dir() + "/include/glint/gl/GL/" + name);
}
std::string mesa_header(const std::string& name) { return read_text(mesa_dir + name); }

std::map<std::string, long long> glint_defines(const std::vector<std::string>& names) {
  std::map<std::string, long long> values;
  for (const auto& n : names) values.merge(numeric_defines(glint_header(n)));
  return values;
}

std::map<std::string, Prototype> by_name(const std::vector<Prototype>& list) {
  std::map<std::string, Prototype> named;
  for (const Prototype& p : list) named.emplace(p.name, p);
  return named;
}

std::map<std::string, Prototype> glint_prototypes() {
  std::map<std::string, Prototype> all;
  for (const char* header : {"gl.h", "glext.h", "glu.h", "freeglut_std.h", "freeglut_ext.h"})
    all.merge(by_name(prototypes(glint_header(header))));
  return all;
}

void expect_same_values(const std::vector<std::string>& ours, const std::vector<std::string>& theirs,
                        std::size_t minimum_shared) {
  std::map<std::string, long long> reference;
  for (const auto& p : theirs) reference.merge(numeric_defines(mesa_header(p)));
  ASSERT_FALSE(reference.empty()) << "the reference headers are missing";
  std::size_t shared = 0;
  for (const auto& [name, value] : glint_defines(ours)) {
    auto it = reference.find(name);
    if (it == reference.end()) continue;
    ++shared;
    EXPECT_EQ(value, it->second) << name;
  }
  EXPECT_GE(shared, minimum_shared);
}

TEST(GlHeaders, GlConstantsHaveMesasValues) { expect_same_values({"gl.h", "glext.h"}, {"gl.h", "glext.h"}, 900); }
TEST(GlHeaders, GluConstantsHaveMesasValues) { expect_same_values({"glu.h"}, {"glu.h"}, 110); }
TEST(GlHeaders, GlutConstantsHaveFreeglutsValues) {
  expect_same_values({"freeglut_std.h", "freeglut_ext.h"}, {"freeglut_std.h", "freeglut_ext.h"}, 210);
}

TEST(GlHeaders, EveryOpenGl11EnumerantIsDefined) {
  const auto mesa = numeric_defines(up_to(mesa_header("gl.h"), mesa_gl12_marker));
  ASSERT_GT(mesa.size(), 500u) << "Mesa's gl.h is missing or has changed its layout";
  const auto ours = glint_defines({"gl.h"});
  for (const auto& [name, value] : mesa) {
    // Feature macros, not enumerants: glint's gl.h does not claim all of OpenGL 1.2, 1.3 or the imaging subset.
    if (name.rfind("GL_VERSION_", 0) == 0 || name == "GL_ARB_imaging") continue;
    EXPECT_TRUE(ours.count(name)) << name << " (" << value << ") is not defined in glint's gl.h";
  }
}

// Every function of Mesa's gl.h up to OpenGL 1.1 and of its glu.h is either
// declared by glint or listed as pending, never both.
TEST(GlHeaders, EveryOpenGl11AndGlu13FunctionIsDeclaredOrPending) {
  std::map<std::string, std::string> pending;
  for (const auto& p : glint::test::pending_entry_points) pending.emplace(p.name, p.reason);
  const auto ours = glint_prototypes();
  auto reference = by_name(prototypes(up_to(mesa_header("gl.h"), mesa_gl12_marker)));
  ASSERT_GT(reference.size(), 300u) << "Mesa's gl.h is missing or has changed its layout";
  reference.merge(by_name(prototypes(mesa_header("glu.h"))));
  for (const auto& [name, prototype] : reference) {
    const bool declared = ours.count(name) != 0;
    const auto listed = pending.find(name);
    if (listed == pending.end()) {
      EXPECT_TRUE(declared) << name << " is neither declared by glint nor listed in pending_entry_points.h";
    } else {
      EXPECT_FALSE(declared) << name << " is declared now: remove it from pending_entry_points.h";
    }
  }
  for (const auto& [name, reason] : pending)
    EXPECT_TRUE(reference.count(name)) << name << " (pending: " << reason << ") is not in Mesa's gl.h or glu.h";
}

TEST(GlHeaders, EveryFreeglutFunctionIsDeclared) {
  auto reference = by_name(prototypes(mesa_header("freeglut_std.h")));
  reference.merge(by_name(prototypes(mesa_header("freeglut_ext.h"))));
  ASSERT_GT(reference.size(), 150u) << "freeglut's headers are missing";
  std::set<std::string> pending;
  for (const auto& p : glint::test::pending_glut_functions) pending.insert(std::string(p.name));
  const auto ours = glint_prototypes();
  for (const auto& [name, prototype] : reference) {
    if (pending.count(name)) {
      EXPECT_FALSE(ours.count(name)) << name << " is declared now: remove it from pending_entry_points.h";
    } else {
      EXPECT_TRUE(ours.count(name)) << name << " is declared by freeglut, not by glint";
    }
  }
}

// The compiler checks each of glint's prototypes against Mesa's and
// freeglut's declaration of the same function: the function types must be
// the same type (parameter names aside).
TEST(GlHeaders, EveryPrototypeHasMesasSignature) {
  const auto ours = glint_prototypes();
  ASSERT_GT(ours.size(), 500u);
  const std::string dir = glint::test::fresh_folder("gl-header-signatures");
  std::string source =
      "#define GL_GLEXT_PROTOTYPES 1\n#include <GL/gl.h>\n#include <GL/glu.h>\n#include <GL/freeglut.h>\n"
      "#include <type_traits>\n";
  for (const auto& [name, p] : ours)
    source += "static_assert(std::is_same_v<decltype(" + name + "), " + p.result + "(" + p.parameters + ")>, \"" +
              name + ": " + p.result + "(" + p.parameters + ")\");\n";
  const std::string path = dir + "/signatures.cpp";
  ASSERT_TRUE(glint::write_text_file(path, source));
  const std::string command = std::string(GLINT_CXX_COMPILER) + " -std=c++17 -fsyntax-only " + path + " 2>&1";
  const glint::test::ShellRun compiled = glint::test::run_shell(command);
  EXPECT_EQ(compiled.status, 0) << compiled.output;
}

// With Mesa's headers, OpenGL 1.0 to 1.3 and GL_ARB_multitexture are always
// declared and the rest of glext.h only with GL_GLEXT_PROTOTYPES; glint's
// headers make the same choice for every function both declare.
TEST(GlHeaders, GlextPrototypesAreDeclaredWhereMesaDeclaresThem) {
  auto reference = by_name(prototypes(mesa_header("gl.h")));
  reference.merge(by_name(prototypes(mesa_header("glext.h"))));
  std::size_t compared = 0, conditional = 0;
  for (const auto& [name, p] : glint_prototypes()) {
    const auto it = reference.find(name);
    if (it == reference.end()) continue;
    ++compared;
    conditional += p.needs_glext_prototypes ? 1 : 0;
    EXPECT_EQ(p.needs_glext_prototypes, it->second.needs_glext_prototypes)
        << name << (it->second.needs_glext_prototypes ? ": Mesa declares it only with GL_GLEXT_PROTOTYPES"
                                                      : ": Mesa declares it without GL_GLEXT_PROTOTYPES");
  }
  EXPECT_GT(compared, 290u);
  EXPECT_GT(conditional, 5u);
}

}  // namespace
