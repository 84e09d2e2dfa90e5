// Escape-time renders: exact agreement with the plain double loop, mirror
// and Julia symmetries, thread-count determinism, smooth and distance values
// against worked examples, colouring, and bad input.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <vector>

#include <glint/color/palette.h>
#include <glint/color/srgb.h>
#include <glint/escape/coloring.h>
#include <glint/escape/escape_time.h>
#include <glint/escape/location.h>
#include <glint/escape/reference_orbit.h>

#include "support/image_compare.h"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace glint::escape {
namespace {

// The plain loop the issue describes, in doubles, as literally as possible.
std::vector<std::uint32_t> plain_loop(const EscapeParams& p) {
  const double zoom = std::stod(p.view.zoom);
  const double s = 4.0 / (zoom * p.height);
  const double re = std::stod(p.view.re), im = std::stod(p.view.im);
  const double sign = p.formula == Formula::minus ? -1.0 : 1.0;
  std::vector<std::uint32_t> counts;
  for (int y = 0; y < p.height; ++y) {
    for (int x = 0; x < p.width; ++x) {
      const double px = re + (x + 0.5 - p.width / 2.0) * s;
      const double py = im + (p.height / 2.0 - y - 0.5) * s;
      double zx = 0, zy = 0, cx = sign * px, cy = sign * py;
      if (p.kind == SetKind::julia) {
        zx = px;
        zy = py;
        cx = sign * p.julia_re;
        cy = sign * p.julia_im;
      }
      std::uint32_t count = never_escaped;
      for (std::uint32_t n = 0; n <= p.max_iterations; ++n) {
        if (zx * zx + zy * zy > 4.0) {
          count = n;
          break;
        }
        if (n == p.max_iterations) break;
        const double x2 = zx * zx - zy * zy + cx;
        zy = 2 * zx * zy + cy;
        zx = x2;
      }
      counts.push_back(count);
    }
  }
  return counts;
}

EscapeParams view(std::string re, std::string im, std::string zoom, int w, int h, std::uint32_t iterations) {
  EscapeParams p;
  p.view = View{std::move(re), std::move(im), std::move(zoom)};
  p.width = w;
  p.height = h;
  p.max_iterations = iterations;
  return p;
}

std::vector<std::uint32_t> render_counts(const EscapeParams& p) {
  auto field = render_escape_time(p);
  EXPECT_TRUE(field.ok()) << (field.ok() ? "" : field.error().message());
  return field.ok() ? field->counts : std::vector<std::uint32_t>{};
}

TEST(MandelbrotEscape, WholeSetMatchesPlainLoopExactly) {
  EscapeParams p = view("-0.75", "0", "1", 203, 151, 256);  // odd sizes: partial tiles and vectors
  for (bool detect : {true, false}) {
    p.interior_detection = detect;
    auto field = render_escape_time(p);
    ASSERT_TRUE(field.ok());
    EXPECT_EQ(field->stats.method, Method::direct_double);
    EXPECT_EQ(field->counts, plain_loop(p)) << "interior detection " << detect;
  }
}

TEST(MandelbrotEscape, MicroViewMatchesPlainLoopExactly) {
  // A 1e-6 view of the seahorse valley at 10^4 iterations.
  EscapeParams p = view("-0.743643887037151", "0.131825904205330", "1e6", 96, 80, 10000);
  EXPECT_EQ(render_counts(p), plain_loop(p));
}

TEST(MandelbrotEscape, JuliaMatchesPlainLoopExactly) {
  EscapeParams p = view("0", "0", "1.2", 97, 64, 500);
  p.kind = SetKind::julia;
  p.julia_re = -0.8;
  p.julia_im = 0.156;
  EXPECT_EQ(render_counts(p), plain_loop(p));
}

TEST(MandelbrotEscape, CourseFormulaIsTheExactMirrorImage) {
  // z^2 - c at centre (a, b) is z^2 + c at (-a, b) mirrored left to right,
  // shallow and deep alike.
  for (const auto& [re, im, zoom, iterations] :
       {std::tuple{"-0.75", "0.1", "1.5", 300u},
        std::tuple{"-1.75981713080484781361082501056", "-0.01259331079974986538374663184", "1e14", 4036u}}) {
    EscapeParams plus = view(re, im, zoom, 48, 40, iterations);
    EscapeParams minus = plus;
    minus.formula = Formula::minus;
    const std::string centre(re);
    minus.view.re = centre.front() == '-' ? centre.substr(1) : std::string("-").append(centre);
    const auto a = render_counts(plus), b = render_counts(minus);
    ASSERT_EQ(a.size(), b.size());
    int mismatches = 0;
    for (int y = 0; y < 40; ++y)
      for (int x = 0; x < 48; ++x) mismatches += a[y * 48 + x] != b[y * 48 + (47 - x)];
    EXPECT_EQ(mismatches, 0) << "zoom " << zoom;
    // And the image is not trivially symmetric itself.
    int asymmetric = 0;
    for (int y = 0; y < 40; ++y)
      for (int x = 0; x < 48; ++x) asymmetric += a[y * 48 + x] != a[y * 48 + (47 - x)];
    EXPECT_GT(asymmetric, 100);
  }
}

TEST(MandelbrotEscape, BasilicaHasItsSymmetries) {
  // c = -1: J is symmetric under z -> -z and, c being real, under z -> conj z.
  EscapeParams p = view("0", "0", "1.5", 64, 48, 400);
  p.kind = SetKind::julia;
  p.julia_re = -1;
  const auto counts = render_counts(p);
  int interior = 0;
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 64; ++x) {
      const std::uint32_t v = counts[y * 64 + x];
      EXPECT_EQ(v, counts[(47 - y) * 64 + (63 - x)]) << x << "," << y;
      EXPECT_EQ(v, counts[(47 - y) * 64 + x]) << x << "," << y;
      interior += v == never_escaped;
    }
  }
  // 0 lies in the basilica (its orbit 0, -1, 0, ... is a 2-cycle).
  EXPECT_GT(interior, 100);
  // The basilica reaches 1.618 on the real axis (the fixed point
  // (1 + sqrt 5) / 2), so pixel (63, 24), at 1.75 - 0.03i, escapes.
  EXPECT_NE(counts[24 * 64 + 63], never_escaped);
}

TEST(MandelbrotEscape, SameCountsForAnyThreadCount) {
  // The last view (BLA skips most of its iterations) moves pixels between
  // the scalar BLA loop and the vectorised kernel.
  const auto deep = read_location(test::source_dir() + "/tests/data/mandelbrot/5e113.txt");
  ASSERT_TRUE(deep.ok());
  for (EscapeParams p :
       {view("-0.75", "0", "1", 130, 70, 500),
        view("-1.75981713080484781361082501056", "-0.01259331079974986538374663184", "1e14", 70, 50, 4036),
        view("-0.0494700290631040937516922267273536301187457124882248793181049402326421947726869034",
             "-0.6747875758446753640113920531305976563347707068224034806979997947909941983454845", "1e300", 40, 30,
             3000),
        view(deep->view.re, deep->view.im, deep->view.zoom, 37, 29, deep->iterations)}) {
    p.smooth = true;
    p.threads = 1;
    auto one = render_escape_time(p);
    p.threads = 2;
    auto two = render_escape_time(p);
    ASSERT_TRUE(one.ok() && two.ok());
    EXPECT_EQ(one->counts, two->counts);
    EXPECT_EQ(one->smooth, two->smooth);
  }
}

TEST(MandelbrotEscape, SmoothAndDistanceAtCEqualsOne) {
  // c = 1: z = 0, 1, 2, 5, 26, 677, 458330; |z_3| = 5 is the first past 2,
  // and |z_6| the first past 2^16, so mu = 6 + 1 - log2(log2 458330).
  EscapeParams p = view("1", "0", "1", 1, 1, 100);  // the single pixel's c is the centre
  p.smooth = true;
  p.distance = true;
  auto field = render_escape_time(p);
  ASSERT_TRUE(field.ok());
  EXPECT_EQ(field->counts[0], 3u);
  EXPECT_NEAR(field->smooth[0], 7.0 - std::log2(std::log2(458330.0)), 1e-5);
  // The set's nearest point to c = 1 is 0.25 (the cusp), 0.75 away; the
  // estimate |z| ln|z| / |dz/dc| is within a factor 2 of the distance
  // (Koebe's quarter theorem). In pixels, s = 4 here.
  const double estimate = field->distance[0] * 4.0;
  EXPECT_GT(estimate, 0.75 / 2);
  EXPECT_LT(estimate, 0.75 * 2);
}

TEST(MandelbrotEscape, PowersAndTheirSymmetry) {
  // z^3 + c: the Multibrot of degree 3 is symmetric under c -> -c and conjugation.
  EscapeParams p = view("0", "0", "1.3", 50, 40, 200);
  p.power = 3;
  const auto counts = render_counts(p);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 50; ++x) {
      EXPECT_EQ(counts[y * 50 + x], counts[(39 - y) * 50 + (49 - x)]);
      EXPECT_EQ(counts[y * 50 + x], counts[(39 - y) * 50 + x]);
    }
  // c = 0.5 escapes for d = 3 (0, 0.5, 0.625, 0.744, 0.912, 1.26, 2.5):
  p = view("0.5", "0", "1", 1, 1, 100);
  p.power = 3;
  EXPECT_EQ(render_counts(p)[0], 6u);
}

TEST(MandelbrotEscape, ScalarBlaAndVectorKernelsAgree) {
  // The scalar loop with BLA, the scalar loop without, and the vectorised
  // kernel (no BLA) give the same counts.
  const auto location = read_location(test::source_dir() + "/tests/data/mandelbrot/1e14.txt");
  ASSERT_TRUE(location.ok());
  EscapeParams p = view(location->view.re, location->view.im, location->view.zoom, 48, 48, location->iterations);
  p.vector_perturbation = false;
  auto scalar_bla = render_escape_time(p);
  p.use_bla = false;
  auto scalar_plain = render_escape_time(p);
  p.vector_perturbation = true;
  auto vector = render_escape_time(p);
  ASSERT_TRUE(scalar_bla.ok() && scalar_plain.ok() && vector.ok());
  EXPECT_EQ(scalar_bla->stats.method, Method::perturbation_double);
  EXPECT_GT(scalar_bla->stats.skipped, 0u);
  EXPECT_EQ(vector->stats.method, Method::perturbation_vector);
  EXPECT_EQ(scalar_bla->counts, scalar_plain->counts);
  EXPECT_EQ(scalar_bla->counts, vector->counts);
}

TEST(MandelbrotEscape, BlaHandOffAgreesWithPlainPerturbation) {
  // A deep view where BLA skips most iterations: the vectorised kernel that
  // hands pixels to the scalar BLA loop and back, the scalar loop with BLA
  // throughout, and perturbation without BLA (every step taken) agree.
  const auto location = read_location(test::source_dir() + "/tests/data/mandelbrot/5e113.txt");
  ASSERT_TRUE(location.ok());
  EscapeParams p = view(location->view.re, location->view.im, location->view.zoom, 40, 40, location->iterations);
  auto hybrid = render_escape_time(p);
  p.vector_perturbation = false;
  auto scalar_bla = render_escape_time(p);
  p.vector_perturbation = true;
  p.use_bla = false;
  auto plain = render_escape_time(p);
  ASSERT_TRUE(hybrid.ok() && scalar_bla.ok() && plain.ok());
  EXPECT_EQ(hybrid->stats.method, Method::perturbation_vector);
  EXPECT_GT(hybrid->stats.skipped, hybrid->stats.iterations / 2);
  EXPECT_GT(hybrid->stats.bla_steps, 0u);
  EXPECT_EQ(plain->stats.skipped, 0u);
  // Both BLA paths take skips valid only with their dz^2 term, skips valid
  // only with their dz^3 term too, and restart series.
  EXPECT_GT(hybrid->stats.quadratic_steps, 0u);
  EXPECT_GT(hybrid->stats.cubic_steps, 0u);
  EXPECT_GT(hybrid->stats.series_steps, 0u);
  EXPECT_GT(scalar_bla->stats.quadratic_steps, 0u);
  EXPECT_GT(scalar_bla->stats.cubic_steps, 0u);
  EXPECT_GT(scalar_bla->stats.series_steps, 0u);
  EXPECT_EQ(hybrid->counts, plain->counts);
  EXPECT_EQ(scalar_bla->counts, plain->counts);
  EXPECT_EQ(hybrid->stats.iterations, plain->stats.iterations);
}

TEST(MandelbrotEscape, RestartSeriesAlongsideTheOrbitAreTheSeriesAfterIt) {
  // With two threads the restart series follow the reference orbit as it
  // is computed; with one, or against an orbit given whole, they are
  // computed after it. The same series, so the same counts and steps.
  const auto location = read_location(test::source_dir() + "/tests/data/mandelbrot/5e113.txt");
  ASSERT_TRUE(location.ok());
  EscapeParams p = view(location->view.re, location->view.im, location->view.zoom, 40, 40, location->iterations);
  p.wide_precision = WidePrecision::off;  // the path a full-size render takes
  p.threads = 2;
  auto alongside = render_escape_time(p);
  auto orbit = compute_reference_orbit(p);
  ASSERT_TRUE(orbit.ok());
  auto given = render_escape_time(p, *orbit);
  p.threads = 1;
  auto after = render_escape_time(p);
  ASSERT_TRUE(alongside.ok() && given.ok() && after.ok());
  EXPECT_GT(alongside->stats.series_steps, 0u);
  EXPECT_EQ(alongside->stats.series_steps, after->stats.series_steps);
  EXPECT_EQ(alongside->stats.series_steps, given->stats.series_steps);
  EXPECT_EQ(alongside->stats.perturbation_steps, after->stats.perturbation_steps);
  EXPECT_EQ(alongside->counts, after->counts);
  EXPECT_EQ(alongside->counts, given->counts);
  // An orbit that escapes at once leaves the series nothing to follow.
  EscapeParams outside = view("2", "0", "1e20", 16, 16, 1000);
  outside.wide_precision = WidePrecision::off;
  outside.threads = 2;
  auto escaped = render_escape_time(outside);
  ASSERT_TRUE(escaped.ok());
  EXPECT_EQ(escaped->stats.series_steps, 0u);
}

TEST(MandelbrotEscape, QuadraticBlaAndRestartSeriesAgreeWithPlainPerturbation) {
  // 1e50: most of its iterations are skipped with the dz^2 term (dz between
  // 2^-45 and 2^-23 of Z, beyond a linear skip's reach) or after a rebase
  // by a restart series. Against perturbation without BLA: at least 99.5%
  // of the counts equal and none off by more than 1% (pixels within a tiny
  // fraction of a pixel of the set change their count under any rounding;
  // at 256 x 256, 0.19% of them differ, 0.29% before these skips).
  const auto location = read_location(test::source_dir() + "/tests/data/mandelbrot/1e50.txt");
  ASSERT_TRUE(location.ok());
  EscapeParams p = view(location->view.re, location->view.im, location->view.zoom, 64, 64, location->iterations);
  p.wide_precision = WidePrecision::off;
  auto bla = render_escape_time(p);
  p.use_bla = false;
  auto plain = render_escape_time(p);
  ASSERT_TRUE(bla.ok() && plain.ok());
  EXPECT_GT(bla->stats.quadratic_steps, bla->stats.bla_steps / 2);
  EXPECT_GT(bla->stats.series_steps, bla->counts.size());
  std::size_t equal = 0;
  double worst = 0;
  for (std::size_t i = 0; i < plain->counts.size(); ++i) {
    if (bla->counts[i] == plain->counts[i]) {
      ++equal;
      continue;
    }
    ASSERT_NE(plain->counts[i], never_escaped) << "pixel " << i;
    ASSERT_NE(bla->counts[i], never_escaped) << "pixel " << i;
    worst = std::max(worst, std::fabs(double(bla->counts[i]) - double(plain->counts[i])) / plain->counts[i]);
  }
  EXPECT_GE(equal * 1000, plain->counts.size() * 995) << equal << " of " << plain->counts.size();
  EXPECT_LE(worst, 0.01);
}

TEST(MandelbrotEscape, DeepJuliaBlaAgreesWithPlainPerturbation) {
  // A Julia set deep in: the basilica (c = -1) at 1e20 around its fixed
  // point (1 + sqrt 5) / 2, where the filled set's real segment ends: the
  // left half of the middle rows never escapes, the rest escapes after about
  // 40 iterations (41 at pixel 0,0 and 38 at 39,0 by exact decimal
  // iteration). Pixel offsets are 2^-60 of Z_0 here, so a rebase test
  // computed as (Z_0 + dz) - Z_0 saw 0 and threw dz away. The scalar loop
  // with BLA, the vectorised kernel and perturbation without BLA agree.
  EscapeParams p = view("1.6180339887498948482045868343656381177203091798", "0", "1e20", 40, 40, 3000);
  p.kind = SetKind::julia;
  p.julia_re = -1.0;
  auto hybrid = render_escape_time(p);
  p.vector_perturbation = false;
  auto scalar_bla = render_escape_time(p);
  p.vector_perturbation = true;
  p.use_bla = false;
  auto plain = render_escape_time(p);
  ASSERT_TRUE(hybrid.ok() && scalar_bla.ok() && plain.ok());
  EXPECT_EQ(hybrid->stats.method, Method::perturbation_vector);
  EXPECT_GT(scalar_bla->stats.skipped, 0u);
  EXPECT_EQ(plain->counts[0], 41u);
  EXPECT_EQ(plain->counts[39], 38u);
  EXPECT_EQ(plain->counts[20 * 40], never_escaped);
  EXPECT_EQ(hybrid->counts, plain->counts);
  EXPECT_EQ(scalar_bla->counts, plain->counts);
}

TEST(MandelbrotEscape, ExtendedKernelPathAgreesWithScalarFloatExp) {
  // Past 1e300 dz starts below double's range: the path through the scalar
  // FloatExp loop, the double kernel and the double BLA loop over the table
  // scaled by the pixel spacing gives the counts of the scalar loop that
  // keeps the FloatExp table throughout, for one thread or two; both take
  // skips with the dz^2 term, and agree with perturbation without BLA.
  const auto location = read_location(test::source_dir() + "/tests/data/mandelbrot/4e533.txt");
  ASSERT_TRUE(location.ok());
  EscapeParams p = view(location->view.re, location->view.im, location->view.zoom, 24, 24, location->iterations);
  p.threads = 1;
  auto kernel = render_escape_time(p);
  p.threads = 2;
  auto kernel_two_threads = render_escape_time(p);
  p.vector_perturbation = false;
  auto scalar = render_escape_time(p);
  ASSERT_TRUE(kernel.ok() && kernel_two_threads.ok() && scalar.ok());
  EXPECT_EQ(kernel->stats.method, Method::perturbation_extended);
  EXPECT_GT(kernel->stats.skipped, kernel->stats.iterations / 2);
  EXPECT_GT(kernel->stats.quadratic_steps, 0u);
  EXPECT_GT(scalar->stats.quadratic_steps, 0u);
  EXPECT_EQ(kernel->counts, kernel_two_threads->counts);
  EXPECT_EQ(kernel->counts, scalar->counts);
  p.vector_perturbation = true;
  p.use_bla = false;
  auto plain = render_escape_time(p);
  ASSERT_TRUE(plain.ok());
  EXPECT_EQ(kernel->counts, plain->counts);
}

#if defined(__GLIBC__)
// A deep view's tables are large tables, whose elements are not zeroed
// first (large_table.h), so what their memory held before (the views a
// long-lived process such as glint serve drew earlier) must never reach
// the counts. glibc's M_PERTURB fills every allocation with the complement
// of its byte (0x80: 0x7f bytes, large positive doubles; 0x01: 0xfe bytes,
// large negative ones), and the two renders must be the same. The extended
// table's copy in doubles once left its cubic radii unwritten, and a large
// positive one made every skip valid with a cubic term of garbage.
TEST(MandelbrotEscape, ExtendedViewIsTheSameWhateverItsTablesMemoryHeld) {
  const auto location = read_location(test::source_dir() + "/tests/data/mandelbrot/4e533.txt");
  ASSERT_TRUE(location.ok());
  const EscapeParams p = view(location->view.re, location->view.im, location->view.zoom, 24, 24, location->iterations);
  auto render_over = [&p](int perturb_byte) {
    mallopt(M_PERTURB, perturb_byte);
    auto field = render_escape_time(p);
    mallopt(M_PERTURB, 0);
    EXPECT_TRUE(field.ok());
    if (!field.ok()) return std::vector<std::uint32_t>{};
    EXPECT_EQ(field->stats.method, Method::perturbation_extended);
    return field->counts;
  };
  EXPECT_EQ(render_over(0x80), render_over(0x01));
}
#endif

TEST(MandelbrotEscape, CancelStopsTheRender) {
  std::atomic<bool> cancel{true};
  RenderControl control;
  control.cancel = &cancel;
  auto field = render_escape_time(view("-0.75", "0", "1", 64, 64, 1000), control);
  ASSERT_FALSE(field.ok());
  EXPECT_EQ(field.error().what, "interrupted");
}

TEST(MandelbrotEscape, ProgressReachesTheEnd) {
  std::size_t last = 0, total = 0;
  RenderControl control;
  control.progress = [&](std::size_t done, std::size_t all) {
    EXPECT_GT(done, last);
    last = done;
    total = all;
  };
  ASSERT_TRUE(render_escape_time(view("-0.75", "0", "1", 100, 70, 100), control).ok());
  EXPECT_EQ(last, total);
  EXPECT_EQ(total, 4u * 3u);  // 32-pixel tiles
}

// Each tile is reported once, its pixels already holding their final values:
// together the tiles cover the image exactly once, on the direct path and on
// both perturbation loops (vectorised, and scalar with distance estimates).
TEST(MandelbrotEscape, TilesAreReportedOnceWithTheirFinalValues) {
  EscapeParams deep = view("-1.7490096", "0.0000003", "1e12", 90, 70, 3000);
  EscapeParams scalar = deep;
  scalar.distance = true;
  const std::vector<std::pair<EscapeParams, Method>> cases = {
      {view("-0.75", "0", "1", 100, 70, 200), Method::direct_double},
      {deep, Method::perturbation_vector},
      {scalar, Method::perturbation_double}};
  for (auto [p, method] : cases) {
    p.smooth = true;
    p.wide_precision = WidePrecision::off;
    std::vector<int> covered(static_cast<std::size_t>(p.width * p.height), 0);
    std::vector<std::uint32_t> counts(covered.size(), 0);
    std::vector<float> smooth(covered.size(), 0.0f);
    std::size_t tiles = 0, progress_calls = 0;
    RenderControl control;
    control.progress = [&](std::size_t, std::size_t) { ++progress_calls; };
    control.tile = [&](const EscapeField& field, const FieldRect& rect) {
      ++tiles;
      EXPECT_EQ(field.width, p.width);
      ASSERT_GE(rect.x, 0);
      ASSERT_GE(rect.y, 0);
      ASSERT_LE(rect.x + rect.width, p.width);
      ASSERT_LE(rect.y + rect.height, p.height);
      for (int y = rect.y; y < rect.y + rect.height; ++y) {
        for (int x = rect.x; x < rect.x + rect.width; ++x) {
          const std::size_t i = static_cast<std::size_t>(y * p.width + x);
          ++covered[i];
          counts[i] = field.counts[i];
          smooth[i] = field.smooth[i];
        }
      }
    };
    auto field = render_escape_time(p, control);
    ASSERT_TRUE(field.ok()) << field.error().message();
    EXPECT_EQ(field->stats.method, method) << p.view.zoom;
    EXPECT_EQ(tiles, progress_calls);
    EXPECT_TRUE(std::all_of(covered.begin(), covered.end(), [](int n) { return n == 1; })) << p.view.zoom;
    EXPECT_EQ(counts, field->counts) << p.view.zoom;
    EXPECT_EQ(smooth, field->smooth) << p.view.zoom;
  }
}

TEST(MandelbrotEscape, BadInputIsRefused) {
  auto expect_error = [](EscapeParams p, const std::string& fragment) {
    const Status status = validate(p);
    ASSERT_FALSE(status.ok()) << fragment;
    EXPECT_NE(status.error().what.find(fragment), std::string::npos) << status.error().what;
  };
  expect_error(view("-0.75", "0", "0", 8, 8, 10), "greater than 0");
  expect_error(view("-0.75", "0", "-1e5", 8, 8, 10), "greater than 0");
  expect_error(view("-0.75", "0", "1e100001", 8, 8, 10), "beyond the limit");
  expect_error(view("-0.7x5", "0", "1", 8, 8, 10), "not a decimal");
  expect_error(view("-0.75", "", "1", 8, 8, 10), "not a decimal");
  expect_error(view("-0.75", "0", "1", 8, 8, 0), "iterations");
  expect_error(view("-0.75", "0", "1", 1000000, 1000000, 10), "image size");
  expect_error(view("-0.75", "0", "1", 0, 8, 10), "image size");
  EscapeParams p = view("-0.75", "0", "1", 8, 8, 10);
  p.power = 1;
  expect_error(p, "power");
  EscapeParams deep = view("-0.75", "0", "1e20", 8, 8, max_deep_iterations + 1);
  auto field = render_escape_time(deep);
  ASSERT_FALSE(field.ok());
  EXPECT_NE(field.error().what.find("at most"), std::string::npos);
}

TEST(MandelbrotColor, BandsSmoothAndEqualised) {
  EscapeParams p = view("-0.75", "0", "1", 64, 48, 200);
  p.smooth = true;
  auto field = render_escape_time(p);
  ASSERT_TRUE(field.ok());
  auto palette = color::named_palette("grey", 256);
  ASSERT_TRUE(palette.ok());
  ColorParams bands;
  bands.mode = Coloring::bands;
  auto image = color_field8(*field, *palette, bands);
  ASSERT_TRUE(image.ok());
  EXPECT_EQ(image->width, 64);
  EXPECT_EQ(image->channels, 3);
  // Band colouring is the table lookup palette[count mod 256].
  for (std::size_t i = 0; i < field->counts.size(); ++i) {
    const std::uint8_t* px = image->samples.data() + 3 * i;
    if (field->counts[i] == never_escaped) {
      EXPECT_EQ(px[0], 0);
      continue;
    }
    const auto expected = color::linear_to_srgb8((*palette)[field->counts[i] % 256]);
    EXPECT_EQ(px[0], expected[0]);
  }
  // Equalised grey: the escaped pixels' brightness ranks are spread evenly,
  // so about half of them lie below the median grey.
  ColorParams equalised;
  equalised.mode = Coloring::equalised;
  auto eq = color_field16(*field, *palette, equalised);
  ASSERT_TRUE(eq.ok());
  std::vector<std::uint16_t> escaped;
  for (std::size_t i = 0; i < field->counts.size(); ++i)
    if (field->counts[i] != never_escaped) escaped.push_back(eq->samples[3 * i]);
  std::sort(escaped.begin(), escaped.end());
  ASSERT_GT(escaped.size(), 1000u);
  EXPECT_GT(escaped.back(), 60000);  // the top rank reaches white (16-bit)
  // The grey table is even in sRGB, so the median pixel's grey is near half.
  EXPECT_NEAR(escaped[escaped.size() / 2] / 65535.0, 0.5, 0.1);
  ColorParams smooth;
  smooth.mode = Coloring::smooth;
  EXPECT_TRUE(color_field8(*field, *palette, smooth).ok());
  smooth.distance_shading = true;
  EXPECT_FALSE(color_field8(*field, *palette, smooth).ok());  // no distance values rendered
}

TEST(MandelbrotFrames, ZoomsAndPaths) {
  EXPECT_EQ(frame_zoom(50, 0, 11, false), "1.000000000000000e50");
  EXPECT_EQ(frame_zoom(50, 10, 11, false), "1.000000000000000e0");
  EXPECT_EQ(frame_zoom(50, 5, 11, false), "1.000000000000000e25");
  EXPECT_EQ(frame_zoom(50, 0, 11, true), "1.000000000000000e0");
  EXPECT_EQ(frame_zoom(3, 1, 3, false), "3.162277660168380e1");
  EXPECT_EQ(frame_path("dir.v2/out.png", 7, 20), "dir.v2/out-0007.png");
  EXPECT_EQ(frame_path("out", 3, 100000), "out-00003");
}

}  // namespace
}  // namespace glint::escape
