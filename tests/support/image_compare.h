#pragma once
// Image comparison with explicit tolerances (after Filament's image tests):
// the mean absolute difference over all colour channels, and the share of
// pixels whose largest channel difference exceeds a threshold. Every image
// test compares through here, so a failure always leaves the same files
// behind: NAME.actual.png, NAME.expected.png, NAME.diff.png (the absolute
// difference amplified 8 times) and NAME.json (the numbers, the tolerance and
// the images' paths), under output_dir().

#include <cstddef>
#include <string>

#include <glint/core/image.h>

namespace glint::test {

struct Tolerance {
  double max_mean_difference = 1.0;  // on the 0..255 scale
  int pixel_threshold = 8;           // levels in any channel
  double max_share_over_threshold = 0.01;
};

struct Comparison {
  double mean_difference = 0;
  double share_over_threshold = 0;
  std::size_t pixels_over_threshold = 0;
  int largest_difference = 0;
  bool passed = false;
  std::string report;      // the numbers, and on failure where the files went
  std::string files_base;  // on failure, output_dir()/NAME: the files are FILES_BASE.{actual,expected,diff}.png, .json
};

// Compares RGB(A) images (alpha is ignored). Images of different sizes fail,
// writing both images and the statistics (no diff).
Comparison compare_images(const Image8& actual, const Image8& expected, const Tolerance& tolerance,
                          const std::string& name);

// Where tests write their files: $GLINT_TEST_OUTPUT, else the build tree's test-output/.
std::string output_dir();

// The source tree's root, for reading examples/ and tests/data/.
std::string source_dir();

// ../shared beside the checkout (the deep-zoom locations and real models
// that CI provides), or "" when it is absent.
std::string shared_dir();

}  // namespace glint::test

// Skips a test that needs ../shared when the checkout has none beside it; such
// tests carry the ctest label "shared".
#define GLINT_REQUIRE_SHARED()                                                                  \
  do {                                                                                          \
    if (::glint::test::shared_dir().empty())                                                    \
      GTEST_SKIP() << "needs ../shared beside the checkout (real models, deep-zoom locations)"; \
  } while (false)
