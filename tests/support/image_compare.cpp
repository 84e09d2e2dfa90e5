#include "support/image_compare.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <glint/core/file.h>
#include <glint/core/png.h>

namespace glint::test {
namespace {

std::string json_string(const std::string& text) {
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') quoted += '\\';
    quoted += c;
  }
  return quoted + "\"";
}

std::string statistics_json(const std::string& name, const Comparison& result, const Tolerance& tolerance,
                            const Image8& actual, const Image8& expected, bool with_diff) {
  char numbers[512];
  std::snprintf(numbers, sizeof numbers,
                "  \"passed\": %s,\n"
                "  \"actual_size\": [%d, %d],\n"
                "  \"expected_size\": [%d, %d],\n"
                "  \"mean_difference\": %.6f,\n"
                "  \"share_over_threshold\": %.6f,\n"
                "  \"pixels_over_threshold\": %zu,\n"
                "  \"largest_difference\": %d,\n"
                "  \"tolerance\": {\"mean\": %g, \"threshold\": %d, \"share\": %g},\n",
                result.passed ? "true" : "false", actual.width, actual.height, expected.width, expected.height,
                result.mean_difference, result.share_over_threshold, result.pixels_over_threshold,
                result.largest_difference, tolerance.max_mean_difference, tolerance.pixel_threshold,
                tolerance.max_share_over_threshold);
  const std::string& base = result.files_base;
  std::string images = "  \"images\": {\"actual\": " + json_string(base + ".actual.png") +
                       ", \"expected\": " + json_string(base + ".expected.png");
  if (with_diff) images += ", \"diff\": " + json_string(base + ".diff.png");
  return "{\n  \"name\": " + json_string(name) + ",\n" + numbers + images + "}\n}\n";
}

// Writes the failure's files; the report says where they went, or what could not be written.
void write_failure_files(const std::string& name, Comparison& result, const Tolerance& tolerance, const Image8& actual,
                         const Image8& expected, const Image8* diff) {
  result.files_base = output_dir() + "/" + name;
  const std::string& base = result.files_base;
  std::filesystem::create_directories(std::filesystem::path(base).parent_path());
  Status written = write_png(base + ".actual.png", actual);
  if (written) written = write_png(base + ".expected.png", expected);
  if (written && diff != nullptr) written = write_png(base + ".diff.png", *diff);
  if (written)
    written =
        write_text_file(base + ".json", statistics_json(name, result, tolerance, actual, expected, diff != nullptr));
  result.report += written ? "; files written to " + base + ".{actual,expected" + (diff != nullptr ? ",diff" : "") +
                                 "}.png and " + base + ".json"
                           : "; writing the failure's files failed: " + written.error().message();
}

}  // namespace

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
  if (actual.width != expected.width || actual.height != expected.height) {
    result.report = name + ": image sizes differ: " + std::to_string(actual.width) + "x" +
                    std::to_string(actual.height) + " vs " + std::to_string(expected.width) + "x" +
                    std::to_string(expected.height) + " expected";
    write_failure_files(name, result, tolerance, actual, expected, nullptr);
    return result;
  }
  const int channels = std::min({actual.channels, expected.channels, 3});
  Image8 diff(actual.width, actual.height, 3);
  double total = 0;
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
      if (largest > tolerance.pixel_threshold) ++result.pixels_over_threshold;
    }
  }
  const double pixels = double(actual.width) * actual.height;
  result.mean_difference = total / (pixels * channels);
  result.share_over_threshold = double(result.pixels_over_threshold) / pixels;
  result.passed = result.mean_difference <= tolerance.max_mean_difference &&
                  result.share_over_threshold <= tolerance.max_share_over_threshold;
  char numbers[256];
  std::snprintf(numbers, sizeof numbers,
                "%s: mean difference %.4f (limit %.2f), %.3f%% of pixels off by more than %d (limit %.2f%%), "
                "largest %d",
                name.c_str(), result.mean_difference, tolerance.max_mean_difference, 100 * result.share_over_threshold,
                tolerance.pixel_threshold, 100 * tolerance.max_share_over_threshold, result.largest_difference);
  result.report = numbers;
  if (!result.passed) write_failure_files(name, result, tolerance, actual, expected, &diff);
  return result;
}

}  // namespace glint::test
