#pragma once
// Golden-image comparison with explicit tolerances (after Filament's model):
// mean absolute difference over all channels, and the share of pixels whose
// largest channel difference exceeds a threshold. A failed comparison writes
// the two images and an amplified diff image for inspection.

#include <string>

#include <glint/core/image.h>

namespace glint::test {

struct Tolerance {
  double max_mean_difference = 1.0;   // on the 0..255 scale
  int pixel_threshold = 8;            // levels in any channel
  double max_share_over_threshold = 0.01;
};

struct Comparison {
  double mean_difference = 0;
  double share_over_threshold = 0;
  int largest_difference = 0;
  bool passed = false;
  std::string report;  // numbers and where the diff image went
};

// Compares RGB(A) images of the same size. On failure, writes
// NAME.actual.png, NAME.expected.png and NAME.diff.png under output_dir().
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
#define GLINT_REQUIRE_SHARED()                                                                \
  do {                                                                                       \
    if (::glint::test::shared_dir().empty())                                                 \
      GTEST_SKIP() << "needs ../shared beside the checkout (real models, deep-zoom locations)"; \
  } while (false)
