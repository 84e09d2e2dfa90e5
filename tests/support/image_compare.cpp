#include "support/image_compare.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <glint/core/png.h>

namespace glint::test {

std::string output_dir() {
  const char* env = std::getenv("GLINT_TEST_OUTPUT");
  std::string dir = env != nullptr && *env != '\0' ? env : GLINT_DEFAULT_TEST_OUTPUT;
  std::filesystem::create_directories(dir);
  return dir;
}

std::string source_dir() { return GLINT_SOURCE_DIR; }

std::string shared_dir() {
  const std::string shared = source_dir() + "/../shared";
  std::error_code ec;
  return std::filesystem::is_directory(shared, ec) ? shared : std::string();
}

Comparison compare_images(const Image8& actual, const Image8& expected, const Tolerance& tolerance,
                          const std::string& name) {
  Comparison result;
  if (actual.width != expected.width || actual.height != expected.height || actual.channels != expected.channels) {
    result.report = "image sizes differ: " + std::to_string(actual.width) + "x" + std::to_string(actual.height) +
                    " vs " + std::to_string(expected.width) + "x" + std::to_string(expected.height);
    return result;
  }
  const int channels = std::min(actual.channels, 3);
  Image8 diff(actual.width, actual.height, 3);
  double total = 0;
  std::size_t over = 0;
  for (int y = 0; y < actual.height; ++y) {
    for (int x = 0; x < actual.width; ++x) {
      const std::uint8_t* a = actual.pixel(x, y);
      const std::uint8_t* e = expected.pixel(x, y);
      int largest = 0;
      for (int c = 0; c < channels; ++c) {
        const int d = std::abs(int(a[c]) - int(e[c]));
        total += d;
        largest = std::max(largest, d);
        diff.pixel(x, y)[c] = static_cast<std::uint8_t>(std::min(255, d * 8));
      }
      result.largest_difference = std::max(result.largest_difference, largest);
      if (largest > tolerance.pixel_threshold) ++over;
    }
  }
  const double pixels = double(actual.width) * actual.height;
  result.mean_difference = total / (pixels * channels);
  result.share_over_threshold = double(over) / pixels;
  result.passed = result.mean_difference <= tolerance.max_mean_difference &&
                  result.share_over_threshold <= tolerance.max_share_over_threshold;
  char numbers[256];
  std::snprintf(numbers, sizeof numbers,
                "%s: mean difference %.4f (limit %.2f), %.3f%% of pixels off by more than %d (limit %.2f%%), "
                "largest %d",
                name.c_str(), result.mean_difference, tolerance.max_mean_difference,
                100 * result.share_over_threshold, tolerance.pixel_threshold,
                100 * tolerance.max_share_over_threshold, result.largest_difference);
  result.report = numbers;
  if (!result.passed) {
    const std::string base = output_dir() + "/" + name;
    (void)write_png(base + ".actual.png", actual);
    (void)write_png(base + ".expected.png", expected);
    (void)write_png(base + ".diff.png", diff);
    result.report += "; images written to " + base + ".{actual,expected,diff}.png";
  }
  return result;
}

}  // namespace glint::test
