// glint curve, glint profile and glint dimension end to end.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <glint/core/file.h>
#include <glint/core/png.h>

#include "support/cli_runner.h"
#include "support/image_compare.h"

namespace glint::test {
namespace {

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(CurveCommand, TheCoursesSquareC2MatchesTheGoldenFile) {
  const std::string out = scratch_path("cli_course_square_c2.csv");
  CliRun run =
      run_glint({"curve", "koch", "--initiator", "square", "--generator", "square-bump", "--depth", "2", "-o", out});
  ASSERT_EQ(run.exit_status, 0) << run.err;
  EXPECT_TRUE(contains(run.out, "segments: 100\n")) << run.out;
  EXPECT_TRUE(contains(run.out, "length: 11.11111111\n")) << run.out;  // 4 (5/3)^2
  EXPECT_TRUE(contains(run.out, "similarity dimension: 1.46497 (log 5 / log 3)")) << run.out;
  auto written = read_file(out);
  auto golden = read_file(source_dir() + "/examples/curves/course-square-c2.csv");
  ASSERT_TRUE(written && golden);
  EXPECT_EQ(*written, *golden);
}

TEST(CurveCommand, SpaceFillingAndLSystemCurves) {
  CliRun hilbert = run_glint({"curve", "hilbert", "--order", "6"});
  ASSERT_EQ(hilbert.exit_status, 0) << hilbert.err;
  EXPECT_TRUE(contains(hilbert.out, "segments: 4095\n"));
  EXPECT_TRUE(contains(hilbert.out, "length: 63.984375\n"));
  CliRun peano = run_glint({"curve", "peano", "--order", "4"});
  EXPECT_TRUE(contains(peano.out, "segments: 6560\n")) << peano.out;
  const std::string svg = scratch_path("cli_quadratic.svg");
  CliRun lsystem = run_glint(
      {"curve", "lsystem", "--axiom", "F", "--rule", "F=F+F-F-F+F", "--angle", "90", "--depth", "4", "-o", svg});
  ASSERT_EQ(lsystem.exit_status, 0) << lsystem.err;
  EXPECT_TRUE(contains(lsystem.out, "segments: 625\n"));
  EXPECT_TRUE(contains(lsystem.out, "similarity dimension: 1.46497 (log 5 / log 3)"));
  EXPECT_TRUE(std::filesystem::exists(svg));
  CliRun own = run_glint({"curve", "koch", "--generator", "0,0 0.333,0 0.5,0.289 0.667,0 1,0", "--depth", "3"});
  ASSERT_EQ(own.exit_status, 0) << own.err;
  EXPECT_TRUE(contains(own.out, "segments: 64\n"));
  EXPECT_TRUE(contains(own.out, "unequal scale"));
}

TEST(CurveCommand, WritesAPngOfTheAskedSize) {
  const std::string png = scratch_path("cli_snowflake.png");
  CliRun run = run_glint({"curve", "snowflake", "--depth", "3", "--size", "200", "-o", png});
  ASSERT_EQ(run.exit_status, 0) << run.err;
  auto image = read_png_rgba8(png);
  ASSERT_TRUE(image);
  EXPECT_EQ(std::max(image->width, image->height), 200);  // the snowflake is taller than wide
  EXPECT_LT(image->width, image->height);
}

TEST(CurveCommand, BadInputIsAnErrorBeforeAnyWorkAndLeavesNoFile) {
  const std::string out = scratch_path("cli_too_deep.svg");
  std::filesystem::remove(out);
  CliRun deep =
      run_glint({"curve", "koch", "--initiator", "square", "--generator", "square-bump", "--depth", "40", "-o", out});
  EXPECT_EQ(deep.exit_status, 2);
  EXPECT_EQ(deep.err.rfind("glint: curve: ", 0), 0u) << deep.err;
  EXPECT_TRUE(contains(deep.err, "4 x 5^40 = 3.638e+28 segments")) << deep.err;
  EXPECT_TRUE(contains(deep.err, "4194304 segments and 30 generations")) << deep.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  CliRun generator = run_glint({"curve", "koch", "--generator", "0,0 0.5,0.5 0.9,0"});
  EXPECT_EQ(generator.exit_status, 2);
  EXPECT_TRUE(contains(generator.err, "must end at (1, 0)")) << generator.err;
  CliRun kind = run_glint({"curve", "circle"});
  EXPECT_EQ(kind.exit_status, 2);
  CliRun extension = run_glint({"curve", "hilbert", "-o", scratch_path("cli_hilbert.gif")});
  EXPECT_EQ(extension.exit_status, 2);
  EXPECT_TRUE(contains(extension.err, ".svg, .png or .csv")) << extension.err;
}

TEST(ProfileCommand, WritesAProfileAndMeasuresIt) {
  const std::string out = scratch_path("cli_profile.csv");
  CliRun run = run_glint(
      {"profile", "--method", "spectral", "--dimension", "1.3", "--points", "1025", "--seed", "7", "-o", out});
  ASSERT_EQ(run.exit_status, 0) << run.err;
  EXPECT_TRUE(contains(run.out, "H = 0.7 (D = 1.3)")) << run.out;
  EXPECT_TRUE(contains(run.out, "measured: D = 1.")) << run.out;
  CliRun again = run_glint({"profile", "--method", "spectral", "--dimension", "1.3", "--points", "1025", "--seed", "7",
                            "-o", scratch_path("cli_profile_again.csv")});
  ASSERT_EQ(again.exit_status, 0);
  EXPECT_EQ(*read_file(out), *read_file(scratch_path("cli_profile_again.csv")));  // same seed, same bytes

  CliRun measured = run_glint({"dimension", out});
  ASSERT_EQ(measured.exit_status, 0) << measured.err;
  EXPECT_TRUE(contains(measured.out, "(madogram over 3 lags")) << measured.out;
  const std::size_t at = measured.out.find("D = ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_NEAR(std::stod(measured.out.substr(at + 4)), 1.3, 0.1);
}

TEST(ProfileCommand, BadParametersAreClearErrors) {
  CliRun hurst = run_glint({"profile", "--hurst", "1.2"});
  EXPECT_EQ(hurst.exit_status, 2);
  EXPECT_TRUE(contains(hurst.err, "outside (0, 1)")) << hurst.err;
  CliRun dimension = run_glint({"profile", "--dimension", "2.3"});
  EXPECT_EQ(dimension.exit_status, 2);
  CliRun points = run_glint({"profile", "--points", "1000"});
  EXPECT_EQ(points.exit_status, 2);
  EXPECT_TRUE(contains(points.err, "such as 513 or 1025")) << points.err;
  CliRun probabilities = run_glint({"profile", "--method", "brownian", "--probabilities", "0.5,0.5,0.5"});
  EXPECT_EQ(probabilities.exit_status, 2);
  EXPECT_TRUE(contains(probabilities.err, "add up to 1")) << probabilities.err;
}

TEST(DimensionCommand, BoxCountingOfACurveFile) {
  const std::string svg = scratch_path("cli_koch8.svg");
  ASSERT_EQ(run_glint({"curve", "koch", "--depth", "8", "-o", svg}).exit_status, 0);
  CliRun run = run_glint({"dimension", svg});
  ASSERT_EQ(run.exit_status, 0) << run.err;
  EXPECT_TRUE(contains(run.out, "(box counting over 10 scales from")) << run.out;
  EXPECT_TRUE(contains(run.out, "r^2 = 0.99")) << run.out;
  const std::size_t at = run.out.find("D = ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_NEAR(std::stod(run.out.substr(at + 4)), std::log(4.0) / std::log(3.0), 0.03);
}

TEST(DimensionCommand, BadFilesAreClearErrors) {
  CliRun missing = run_glint({"dimension", scratch_path("no_such_curve.csv")});
  EXPECT_EQ(missing.exit_status, 2);
  EXPECT_EQ(missing.err.rfind("glint: dimension: ", 0), 0u) << missing.err;
  const std::string text = scratch_path("cli_garbage.csv");
  ASSERT_TRUE(write_text_file(text, "0,0\n1,one\n"));
  CliRun garbage = run_glint({"dimension", text});
  EXPECT_EQ(garbage.exit_status, 2);
  EXPECT_TRUE(contains(garbage.err, "cli_garbage.csv:2")) << garbage.err;
  CliRun madogram =
      run_glint({"dimension", source_dir() + "/examples/curves/course-square-c2.svg", "--method", "madogram"});
  EXPECT_EQ(madogram.exit_status, 2);
  EXPECT_TRUE(contains(madogram.err, "needs a profile")) << madogram.err;
}

}  // namespace
}  // namespace glint::test
