// Correctness at depth: perturbation renders against brute-force MPFR
// iteration of the same pixels, for every benchmark location in
// tests/data/mandelbrot and for views of our own at 1e25, 1e100 and 1e300.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include <mpfr.h>

#include <glint/core/parallel.h>
#include <glint/escape/decimal.h>
#include <glint/escape/escape_time.h>
#include <glint/escape/location.h>

#include "support/image_compare.h"

namespace glint::escape {
namespace {

struct BruteForce {
  long precision;
  mpfr_t cr, ci, zr, zi, x2, y2, xy, s, t;
  explicit BruteForce(long bits) : precision(bits) {
    for (mpfr_ptr v : {cr, ci, zr, zi, x2, y2, xy, s, t}) mpfr_init2(v, bits);
  }
  ~BruteForce() {
    for (mpfr_ptr v : {cr, ci, zr, zi, x2, y2, xy, s, t}) mpfr_clear(v);
  }
  BruteForce(const BruteForce&) = delete;
  BruteForce& operator=(const BruteForce&) = delete;

  // The first n with |z_n| > 2 for z <- z^2 + c, z_0 = 0, at pixel (x, y) of
  // a W x H view, every operation in MPFR; never_escaped after max.
  std::uint32_t count(const View& view, int width, int height, int x, int y, std::uint32_t max) {
    mpfr_set_str(s, view.zoom.c_str(), 10, MPFR_RNDN);
    mpfr_mul_si(s, s, height, MPFR_RNDN);
    mpfr_si_div(s, 4, s, MPFR_RNDN);  // s = 4 / (zoom H)
    mpfr_set_str(cr, view.re.c_str(), 10, MPFR_RNDN);
    mpfr_set_d(t, x + 0.5 - width / 2.0, MPFR_RNDN);
    mpfr_fma(cr, t, s, cr, MPFR_RNDN);
    mpfr_set_str(ci, view.im.c_str(), 10, MPFR_RNDN);
    mpfr_set_d(t, height / 2.0 - y - 0.5, MPFR_RNDN);
    mpfr_fma(ci, t, s, ci, MPFR_RNDN);
    mpfr_set_zero(zr, 1);
    mpfr_set_zero(zi, 1);
    for (std::uint32_t n = 0; n < max; ++n) {
      mpfr_sqr(x2, zr, MPFR_RNDN);
      mpfr_sqr(y2, zi, MPFR_RNDN);
      mpfr_mul(xy, zr, zi, MPFR_RNDN);
      mpfr_sub(zr, x2, y2, MPFR_RNDN);
      mpfr_add(zr, zr, cr, MPFR_RNDN);
      mpfr_mul_2ui(zi, xy, 1, MPFR_RNDN);
      mpfr_add(zi, zi, ci, MPFR_RNDN);
      // |z|^2 > 4, tested cheaply in doubles: z is O(1) here.
      const double a = mpfr_get_d(zr, MPFR_RNDN), b = mpfr_get_d(zi, MPFR_RNDN);
      if (a * a + b * b > 4.0) return n + 1;
    }
    return never_escaped;
  }
};

struct DepthCase {
  std::string name;
  View view;
  std::uint32_t iterations;
};

Location load_benchmark(const std::string& file) {
  auto location = read_location(test::source_dir() + "/tests/data/mandelbrot/" + file);
  EXPECT_TRUE(location.ok()) << (location.ok() ? "" : location.error().message());
  return location.ok() ? *location : Location{};
}

void check_against_brute_force(const DepthCase& c) {
  constexpr int size = 64;
  constexpr int sample_size = 200;
  EscapeParams params;
  params.view = c.view;
  params.width = params.height = size;
  params.max_iterations = c.iterations;
  const auto start = std::chrono::steady_clock::now();
  auto field = render_escape_time(params);
  ASSERT_TRUE(field.ok()) << field.error().message();
  const double render_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_NE(field->stats.method, Method::direct_double);

  std::vector<int> pixels(size * size);
  std::iota(pixels.begin(), pixels.end(), 0);
  std::mt19937 random(20261213);
  std::shuffle(pixels.begin(), pixels.end(), random);
  pixels.resize(sample_size);

  // More than enough bits: the renderer's reference precision plus 64.
  const double log2_zoom = *log10_of_decimal(c.view.zoom, "zoom") * std::log2(10.0);
  const long bits = static_cast<long>(log2_zoom + std::log2(size)) + 20 + 64 + 64;
  std::vector<std::uint32_t> expected(sample_size);
  parallel_for(sample_size, 0, [&](std::size_t k) {
    BruteForce brute(bits);
    expected[k] = brute.count(c.view, size, size, pixels[k] % size, pixels[k] / size, c.iterations);
  });
  const double total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  int agree = 0, far_off = 0;
  for (int k = 0; k < sample_size; ++k) {
    const std::uint32_t got = field->counts[static_cast<std::size_t>(pixels[k])];
    if (got == expected[k]) {
      ++agree;
      continue;
    }
    const double reference = expected[k] == never_escaped ? c.iterations : expected[k];
    const double value = got == never_escaped ? c.iterations : got;
    if (std::fabs(value - reference) > 0.01 * reference) ++far_off;
    ADD_FAILURE() << c.name << ": pixel " << pixels[k] % size << "," << pixels[k] / size << " count " << got
                  << ", brute force " << expected[k];
  }
  // At least 99.9% of the 200 agree: with 200 pixels that means all of them.
  EXPECT_GE(agree, static_cast<int>(std::ceil(0.999 * sample_size))) << c.name;
  EXPECT_EQ(far_off, 0) << c.name;
  std::printf("[ depth    ] %s: %d/%d agree, render %.2f s, brute force %.2f s, %s, %llu%% skipped by BLA\n",
              c.name.c_str(), agree, sample_size, render_seconds, total_seconds - render_seconds,
              field->stats.method == Method::perturbation_extended ? "FloatExp"
              : field->stats.method == Method::perturbation_vector ? "vector kernel"
                                                                   : "double",
              static_cast<unsigned long long>(
                  field->stats.iterations == 0 ? 0 : 100 * field->stats.skipped / field->stats.iterations));
}

DepthCase benchmark_case(const std::string& file) {
  const Location location = load_benchmark(file);
  return {file, location.view, location.iterations};
}

TEST(MandelbrotDepth, Location1e14) { check_against_brute_force(benchmark_case("1e14.txt")); }
TEST(MandelbrotDepth, Location5e113) { check_against_brute_force(benchmark_case("5e113.txt")); }
TEST(MandelbrotDepth, LocationFlake) { check_against_brute_force(benchmark_case("flake.txt")); }
TEST(MandelbrotDepth, Location1e50) { check_against_brute_force(benchmark_case("1e50.txt")); }
TEST(MandelbrotDepth, Location4e533) { check_against_brute_force(benchmark_case("4e533.txt")); }

// Our own views, centred on the 1e1086 location's point (deep structure at
// every scale) at shallower zooms.
TEST(MandelbrotDepth, View1e25) {
  const Location deep = load_benchmark("1e1086.txt");
  check_against_brute_force({"own 1e25", View{deep.view.re, deep.view.im, "1e25"}, 20000});
}
TEST(MandelbrotDepth, View1e100) {
  const Location deep = load_benchmark("1e1086.txt");
  check_against_brute_force({"own 1e100", View{deep.view.re, deep.view.im, "1e100"}, 20000});
}
TEST(MandelbrotDepth, View1e300) {
  const Location deep = load_benchmark("1e1086.txt");
  check_against_brute_force({"own 1e300", View{deep.view.re, deep.view.im, "1e300"}, 50000});
}

// At 1e1086 (600,100 iterations) pixel 0,57 of the 64 x 64 view lies 2^-47
// pixel from the set: 53-bit perturbation gives 539,158 (539,165 without
// BLA), the brute force 539,694 (the same at 3,761 and 7,522 bits). The
// automatic choice re-iterates it with the 106-bit mantissa, the same way
// for any thread count.
TEST(MandelbrotDepth, WidePrecisionGivesTheSensitivePixelsCount) {
  const Location deep = load_benchmark("1e1086.txt");
  EscapeParams params;
  params.view = deep.view;
  params.width = params.height = 64;
  params.max_iterations = deep.iterations;
  params.threads = 2;
  auto automatic = render_escape_time(params);
  ASSERT_TRUE(automatic.ok()) << automatic.error().message();
  EXPECT_EQ(automatic->counts[57 * 64 + 0], 539694u);
  EXPECT_GE(automatic->stats.wide_pixels, 1u);
  EXPECT_LE(automatic->stats.wide_pixels, 16u);  // only where the distance estimate is tiny
  EXPECT_EQ(automatic->stats.sensitive_pixels, automatic->stats.wide_pixels);  // within the budget
  params.wide_precision = WidePrecision::sensitive_pixels;
  params.threads = 1;
  auto one_thread = render_escape_time(params);
  ASSERT_TRUE(one_thread.ok()) << one_thread.error().message();
  EXPECT_EQ(one_thread->counts, automatic->counts);
}

// The heaviest locations: 600,000 and 1,200,000 iterations at up to 3700
// bits per pixel in the brute force, and a wide-precision pass at 5e227:
// 4.7 minutes on 2 cores in the sanitizer build. Disabled in the default
// run; the ctest escape_mandelbrot_depth_slow (label "slow", configured with
// -DGLINT_SLOW_TESTS=ON) runs them.
TEST(MandelbrotDepthSlow, DISABLED_Location5e227) { check_against_brute_force(benchmark_case("5e227.txt")); }
TEST(MandelbrotDepthSlow, DISABLED_Location1e1086) { check_against_brute_force(benchmark_case("1e1086.txt")); }

}  // namespace
}  // namespace glint::escape
