// glint's NURBS tessellator against Mesa's libGLU (SGI's libnurbs) for
// trimmed patches: nurbs/nurbs_driver.c is built against each and run case
// by case. Where glint reproduces libnurbs' tessellation the two callback
// streams must agree primitive for primitive: the same types in the same
// order, the same vertices in the same order, positions to within the
// printed precision (1e-5, plus float rounding) and normals to 2e-4.
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace {

struct DriverRun {
  int status = -1;
  std::string output;
};

DriverRun run_driver(const std::string& binary, const std::string& nurbs_case) {
  DriverRun result;
  FILE* pipe = popen((binary + " " + nurbs_case).c_str(), "r");
  if (pipe == nullptr) return result;
  char buffer[65536];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) result.output.append(buffer, n);
  const int status = pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

struct Line {
  std::string kind;  // begin, n, v, end, error
  std::vector<double> values;
};

std::vector<Line> parse(const std::string& text) {
  std::vector<Line> out;
  std::istringstream in(text);
  for (std::string text_line; std::getline(in, text_line);) {
    std::istringstream words(text_line);
    Line line;
    words >> line.kind;
    for (double value; words >> value;) line.values.push_back(value);
    out.push_back(line);
  }
  return out;
}

int primitive_count(const std::vector<Line>& stream) {
  int count = 0;
  for (const Line& line : stream) count += line.kind == "begin" ? 1 : 0;
  return count;
}

class NurbsCompare : public testing::TestWithParam<const char*> {};

TEST_P(NurbsCompare, CallbackStreamMatchesMesa) {
  const DriverRun glint = run_driver(GLINT_NURBS_DRIVER_GLINT, GetParam());
  const DriverRun mesa = run_driver(GLINT_NURBS_DRIVER_MESA, GetParam());
  ASSERT_EQ(glint.status, 0);
  ASSERT_EQ(mesa.status, 0);
  const std::vector<Line> ours = parse(glint.output), theirs = parse(mesa.output);
  ASSERT_GT(primitive_count(theirs), 10) << "the Mesa driver printed too little to compare";
  EXPECT_EQ(primitive_count(ours), primitive_count(theirs));
  ASSERT_EQ(ours.size(), theirs.size()) << "callback counts differ";
  for (std::size_t i = 0; i < ours.size(); ++i) {
    const Line &a = ours[i], &b = theirs[i];
    ASSERT_EQ(a.kind, b.kind) << "line " << i + 1;
    ASSERT_EQ(a.values.size(), b.values.size()) << "line " << i + 1;
    const double tolerance = a.kind == "v" ? 2e-5 : a.kind == "n" ? 2e-4 : 0;
    for (std::size_t k = 0; k < a.values.size(); ++k)
      ASSERT_LE(std::fabs(a.values[k] - b.values[k]), tolerance)
          << "line " << i + 1 << " (" << a.kind << "), value " << k << ": glint " << a.values[k] << ", mesa "
          << b.values[k];
  }
}

// The rectangle path: the domain's boundary as the only loop under each sampling method, and a
// smaller rectangle inside the domain.
INSTANTIATE_TEST_SUITE_P(Rectangles, NurbsCompare,
                         testing::Values("outer", "inner_rectangle", "outer_domain_distance",
                                         "outer_parametric_error"));

}  // namespace
