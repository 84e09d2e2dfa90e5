// The golden-image runner: every case in tests/golden/cases.json whose
// reference this binary serves (golden/references.h) is drawn by glint, on 1
// and on 2 threads, and by its reference from the same scene, and the
// pictures must agree within the case's tolerance. On failure the comparison
// leaves the images, the amplified diff and the JSON statistics under
// test-output/golden/.
#include <algorithm>
#include <cstdio>

#include <gtest/gtest.h>

#include <glint/scene/loader.h>
#include <glint/scene/render.h>

#include "golden/cases.h"
#include "golden/references.h"
#include "support/image_compare.h"

namespace glint::test {
namespace {

const Reference* find_served(const std::string& kind) {
  const std::vector<Reference>& served = served_references();
  const auto it = std::find_if(served.begin(), served.end(), [&](const Reference& r) { return r.kind == kind; });
  return it == served.end() ? nullptr : &*it;
}

// An unreadable cases file leaves the suite uninstantiated, which GoogleTest
// reports as a failure; GoldenCases.ReadAndComplete prints why.
std::vector<GoldenCase> served_cases() {
  auto cases = read_cases(golden_dir() + "/cases.json");
  if (!cases) return {};
  std::vector<GoldenCase> served;
  for (const GoldenCase& c : *cases)
    if (find_served(c.reference) != nullptr) served.push_back(c);
  return served;
}

class ImageTest : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(ImageTest, MatchesReference) {
  const GoldenCase& golden = GetParam();
  auto scene = scene::load_scene(golden_dir() + "/" + golden.scene);
  ASSERT_TRUE(scene) << scene.error().message();
  auto expected = find_served(golden.reference)->render(*scene);
  ASSERT_TRUE(expected) << golden.reference << " reference: " << expected.error().message();
  for (unsigned threads : {1u, 2u}) {
    scene::RenderOptions options;
    options.threads = threads;
    auto actual = scene::render_scene(*scene, options);
    ASSERT_TRUE(actual) << actual.error().message();
    const Comparison result = compare_images(*actual, *expected, golden.tolerance,
                                             "golden/" + golden.name + "-threads-" + std::to_string(threads));
    EXPECT_TRUE(result.passed) << result.report;
    std::printf("%s\n", result.report.c_str());
  }
}

INSTANTIATE_TEST_SUITE_P(Golden, ImageTest, ::testing::ValuesIn(served_cases()),
                         [](const auto& param_info) { return param_info.param.name; });

}  // namespace
}  // namespace glint::test
