// glint's tessellator against Mesa's libGLU (SGI's libtess): tess/tess_driver.c
// is built against each and run case by case; the two callback streams must
// agree line for line: primitive types, vertex order, edge flags, every
// combine call with its coordinates (to 17 digits), weights and sources, and
// every error.

#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/shell.h"

namespace {

using DriverRun = glint::test::ShellRun;

DriverRun run_driver(const std::string& binary, const std::string& driver_case) {
  return glint::test::run_shell(binary + " " + driver_case);
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

class TessCompare : public testing::TestWithParam<const char*> {};

TEST_P(TessCompare, CallbackStreamMatchesMesa) {
  const DriverRun glint = run_driver(GLINT_TESS_DRIVER_GLINT, GetParam());
  const DriverRun mesa = run_driver(GLINT_TESS_DRIVER_MESA, GetParam());
  ASSERT_EQ(glint.status, 0);
  ASSERT_EQ(mesa.status, 0);
  const std::vector<std::string> ours = lines(glint.output), theirs = lines(mesa.output);
  ASSERT_GT(theirs.size(), 10u) << "the Mesa driver printed too little to compare";
  std::size_t i = 0;
  while (i < ours.size() && i < theirs.size() && ours[i] == theirs[i]) ++i;
  if (i < ours.size() || i < theirs.size()) {
    std::string context;
    for (std::size_t k = i >= 6 ? i - 6 : 0; k < i; ++k) context += "  " + theirs[k] + "\n";
    ADD_FAILURE() << "streams differ at line " << i + 1 << " of " << theirs.size() << "\n"
                  << context << "glint: " << (i < ours.size() ? ours[i] : "(end)") << "\n"
                  << "mesa:  " << (i < theirs.size() ? theirs[i] : "(end)");
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, TessCompare,
                         testing::Values("convex", "concave", "star", "self_intersecting", "no_combine", "holes",
                                         "degenerate", "edge_flags", "data_callbacks", "random_simple",
                                         "random_intersecting", "normals", "errors", "large", "busy_sweep",
                                         "grid_degenerate"));

}  // namespace
