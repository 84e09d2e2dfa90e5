// The cases file itself: it reads, it lists every scene under tests/golden,
// and its checks catch what would otherwise drop or misname a case.
#include <algorithm>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "golden/cases.h"

namespace glint::test {
namespace {

namespace fs = std::filesystem;

TEST(GoldenCases, ReadAndComplete) {
  auto cases = read_cases(golden_dir() + "/cases.json");
  ASSERT_TRUE(cases) << cases.error().message();
  // A scene file that no case lists would never run.
  for (const auto& entry : fs::recursive_directory_iterator(golden_dir())) {
    if (entry.path().extension() != ".json" || entry.path().filename() == "cases.json") continue;
    const std::string scene = fs::relative(entry.path(), golden_dir()).string();
    EXPECT_TRUE(std::any_of(cases->begin(), cases->end(), [&](const GoldenCase& c) { return c.scene == scene; }))
        << scene << " is not listed in cases.json";
  }
}

TEST(GoldenCases, EveryReferenceKindHasCases) {
  auto cases = read_cases(golden_dir() + "/cases.json");
  ASSERT_TRUE(cases) << cases.error().message();
  for (const std::string& kind : reference_kinds)
    EXPECT_TRUE(std::any_of(cases->begin(), cases->end(), [&](const GoldenCase& c) { return c.reference == kind; }))
        << kind;
  EXPECT_GE(std::count_if(cases->begin(), cases->end(), [](const GoldenCase& c) { return c.reference == "osmesa"; }),
            12);
}

TEST(GoldenCases, TheFilesToleranceAppliesUnlessACaseReplacesIt) {
  const fs::path path = fs::path(output_dir()) / "cases-tolerance.json";
  std::ofstream(path) << R"({"tolerance": {"mean": 0.5, "threshold": 4},
    "cases": [{"scene": "scene/wire_styles.json", "reference": "osmesa"},
              {"scene": "analytic/phong_sphere.json", "reference": "analytic", "tolerance": {"share": 0.02}}]})";
  auto cases = read_cases(path.string());
  ASSERT_TRUE(cases) << cases.error().message();
  ASSERT_EQ(cases->size(), 2u);
  EXPECT_EQ((*cases)[0].name, "wire_styles");
  EXPECT_EQ((*cases)[0].tolerance.max_mean_difference, 0.5);
  EXPECT_EQ((*cases)[0].tolerance.pixel_threshold, 4);
  EXPECT_EQ((*cases)[0].tolerance.max_share_over_threshold, Tolerance{}.max_share_over_threshold);
  EXPECT_EQ((*cases)[1].tolerance.pixel_threshold, 4);
  EXPECT_EQ((*cases)[1].tolerance.max_share_over_threshold, 0.02);
}

TEST(GoldenCases, BadCasesAreErrorsWithTheirPlace) {
  const fs::path path = fs::path(output_dir()) / "cases-bad.json";
  const std::pair<std::string, std::string> bad[] = {
      {R"({"cases": [{"scene": "scene/wire_styles.json", "reference": "vulkan"}]})", "cases[0].reference"},
      {R"({"cases": [{"scene": "scene/no_such_scene.json", "reference": "osmesa"}]})", "cases[0].scene"},
      {R"({"cases": [{"scene": "scene/wire_styles.json", "reference": "osmesa", "tolerence": {}}]})", "cases[0]"},
      {R"({"cases": [{"scene": "scene/wire_styles.json", "reference": "osmesa"},
                     {"scene": "scene/wire_styles.json", "reference": "osmesa"}]})",
       "cases[1].scene"},
      {R"({"tolerance": {"share": 2}, "cases": []})", "tolerance.share"},
  };
  for (const auto& [text, place] : bad) {
    std::ofstream(path) << text;
    auto cases = read_cases(path.string());
    ASSERT_FALSE(cases) << text;
    EXPECT_NE(cases.error().message().find(path.string() + ": " + place), std::string::npos) << cases.error().message();
  }
}

}  // namespace
}  // namespace glint::test
