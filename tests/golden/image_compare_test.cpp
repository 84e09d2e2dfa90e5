// The comparison every image test uses can fail, and a failure leaves its files.
#include <algorithm>
#include <filesystem>

#include <gtest/gtest.h>

#include <glint/core/file.h>
#include <glint/core/png.h>
#include <glint/scene/params.h>

#include "support/image_compare.h"

namespace glint::test {
namespace {

namespace fs = std::filesystem;

Image8 filled(int width, int height, std::uint8_t value) {
  Image8 image(width, height, 3);
  std::fill(image.samples.begin(), image.samples.end(), value);
  return image;
}

void remove_files(const std::string& base) {
  for (const char* suffix : {".actual.png", ".expected.png", ".diff.png", ".json"}) fs::remove(base + suffix);
}

TEST(ImageCompare, ADifferenceBeyondToleranceFailsAndWritesTheDiffAndStatistics) {
  const std::string name = "image-compare-test/differ";
  remove_files(output_dir() + "/" + name);
  const Image8 expected = filled(20, 10, 100);
  Image8 actual = expected;
  // 4 of 200 pixels (2%, over the 1% allowed) off by 50 in red.
  for (int x = 0; x < 4; ++x) actual.pixel(x, 0)[0] = 150;
  const Comparison result = compare_images(actual, expected, Tolerance{}, name);
  EXPECT_FALSE(result.passed);
  EXPECT_EQ(result.pixels_over_threshold, 4u);
  EXPECT_DOUBLE_EQ(result.share_over_threshold, 0.02);
  EXPECT_EQ(result.largest_difference, 50);
  EXPECT_DOUBLE_EQ(result.mean_difference, 4 * 50 / 600.0);
  ASSERT_EQ(result.files_base, output_dir() + "/" + name);
  EXPECT_NE(result.report.find(result.files_base + ".json"), std::string::npos) << result.report;

  auto diff = read_png_rgba8(result.files_base + ".diff.png");
  ASSERT_TRUE(diff) << diff.error().message();
  EXPECT_EQ(diff->pixel(0, 0)[0], 255);  // 50 x 8, clamped
  EXPECT_EQ(diff->pixel(5, 0)[0], 0);
  auto written_actual = read_png_rgba8(result.files_base + ".actual.png");
  auto written_expected = read_png_rgba8(result.files_base + ".expected.png");
  ASSERT_TRUE(written_actual && written_expected);
  EXPECT_EQ(written_actual->pixel(0, 0)[0], 150);
  EXPECT_EQ(written_expected->pixel(0, 0)[0], 100);

  auto text = read_file(result.files_base + ".json");
  ASSERT_TRUE(text) << text.error().message();
  const scene::Json stats = scene::Json::parse(*text);
  EXPECT_EQ(stats["name"], name);
  EXPECT_EQ(stats["passed"], false);
  EXPECT_EQ(stats["pixels_over_threshold"], 4);
  EXPECT_EQ(stats["largest_difference"], 50);
  EXPECT_DOUBLE_EQ(stats["share_over_threshold"].get<double>(), 0.02);
  EXPECT_EQ(stats["tolerance"]["threshold"], 8);
  EXPECT_EQ(stats["images"]["diff"], result.files_base + ".diff.png");
}

TEST(ImageCompare, AMeanDifferenceBeyondToleranceFailsAlone) {
  // Every pixel off by 2, under the threshold of 8, but a mean of 2 > 1.
  const Comparison result =
      compare_images(filled(8, 8, 102), filled(8, 8, 100), Tolerance{}, "image-compare-test/mean");
  EXPECT_FALSE(result.passed);
  EXPECT_EQ(result.pixels_over_threshold, 0u);
  EXPECT_DOUBLE_EQ(result.mean_difference, 2.0);
  EXPECT_TRUE(fs::exists(result.files_base + ".diff.png"));
}

TEST(ImageCompare, WithinToleranceItPassesAndWritesNothing) {
  const std::string name = "image-compare-test/within";
  remove_files(output_dir() + "/" + name);
  Image8 actual = filled(20, 10, 100);
  actual.pixel(3, 3)[1] = 120;  // 1 of 200 pixels, 0.5%
  const Comparison result = compare_images(actual, filled(20, 10, 100), Tolerance{}, name);
  EXPECT_TRUE(result.passed) << result.report;
  EXPECT_TRUE(result.files_base.empty());
  EXPECT_FALSE(fs::exists(output_dir() + "/" + name + ".json"));
}

TEST(ImageCompare, DifferentSizesFailAndWriteBothImages) {
  const Comparison result = compare_images(filled(8, 8, 0), filled(8, 9, 0), Tolerance{}, "image-compare-test/sizes");
  EXPECT_FALSE(result.passed);
  EXPECT_NE(result.report.find("sizes differ"), std::string::npos);
  EXPECT_TRUE(fs::exists(result.files_base + ".actual.png"));
  EXPECT_TRUE(fs::exists(result.files_base + ".expected.png"));
  EXPECT_TRUE(fs::exists(result.files_base + ".json"));
}

}  // namespace
}  // namespace glint::test
