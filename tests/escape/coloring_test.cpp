// The default colouring (range mode): the view's own range of escaped
// values, its knee, the mode each front end's choices select, and above all
// that a deep view comes out smooth where the course's bands are noise.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numeric>

#include <glint/color/palette.h>
#include <glint/color/srgb.h>
#include <glint/escape/coloring.h>
#include <glint/escape/escape_time.h>
#include <glint/escape/location.h>

#include "support/image_compare.h"

namespace glint::escape {
namespace {

// A 1-row field whose pixels escape with the given counts.
EscapeField field_of(const std::vector<std::uint32_t>& counts) {
  EscapeField field;
  field.width = int(counts.size());
  field.height = 1;
  field.counts = counts;
  return field;
}

// The mean absolute difference between each pixel and its right and lower
// neighbours, over every channel (0..255): how noisy a picture is.
double neighbour_difference(const Image8& image) {
  double sum = 0;
  std::size_t pairs = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      for (auto [dx, dy] : {std::pair{1, 0}, {0, 1}}) {
        if (x + dx >= image.width || y + dy >= image.height) continue;
        for (int k = 0; k < 3; ++k) sum += std::abs(int(image.pixel(x, y)[k]) - int(image.pixel(x + dx, y + dy)[k]));
        pairs += 3;
      }
    }
  }
  return sum / double(pairs);
}

TEST(RangeColoring, RangeIsTheLeastEscapedValueToThe999thPercentile) {
  // 100 + i^2/1000 for i < 2000 (100 .. 4096, crowded low), one pixel beside
  // a minibrot and one that never escaped.
  std::vector<std::uint32_t> counts;
  for (std::uint32_t i = 0; i < 2000; ++i) counts.push_back(100 + i * i / 1000);
  counts.push_back(1000000);
  counts.push_back(never_escaped);
  auto range = escaped_range(field_of(counts));
  ASSERT_TRUE(range);
  EXPECT_EQ(range->low, 100);
  // 2001 escaped values: the 99.9th percentile is rank floor(2000 x 0.999) = 1998, 100 + 1998^2/1000.
  EXPECT_EQ(range->high, 4092);
  // The median, rank 1000 (1100: 1000 above low, a quarter of the span),
  // sits at 0.35 on the knee's logarithm.
  ASSERT_GT(range->knee, 0);
  EXPECT_NEAR(std::log1p(1000 / range->knee) / std::log1p(3992 / range->knee), 0.35, 1e-9);
  EXPECT_FALSE(escaped_range(field_of({never_escaped, never_escaped})));
  // Values spread towards the top already put the median past 0.35: linear.
  auto top_heavy = escaped_range(field_of({1, 90, 95, 99, 100}));
  ASSERT_TRUE(top_heavy);
  EXPECT_EQ(top_heavy->knee, 0);
}

TEST(RangeColoring, MonotoneOnePassThroughThePalette) {
  std::vector<std::uint32_t> counts(1000);
  for (std::size_t i = 0; i < counts.size(); ++i) counts[i] = std::uint32_t(10 + i * i / 50);
  auto palette = color::named_palette("grey", 256);
  ASSERT_TRUE(palette);
  auto image = color_field8(field_of(counts), *palette, ColorParams{});  // the default mode
  ASSERT_TRUE(image) << image.error().message();
  EXPECT_EQ(image->pixel(0, 0)[0], 0);  // the least escaped value: the palette's first entry
  EXPECT_EQ(image->pixel(998, 0)[0], 255);
  for (int x = 1; x < 1000; ++x) EXPECT_GE(image->pixel(x, 0)[0], image->pixel(x - 1, 0)[0]) << x;
  // An explicit range replaces the field's own: the same values twice as far.
  ColorParams wider;
  wider.range = ValueRange{10, 40000, 0};
  auto linear = color_field8(field_of(counts), *palette, wider);
  ASSERT_TRUE(linear);
  const auto expected = color::linear_to_srgb8(palette->sample((counts[500] - 10) / 39990.0));
  EXPECT_EQ(linear->pixel(500, 0)[0], expected[0]);
}

TEST(RangeColoring, EqualisationRanksAgainstGivenValues) {
  const EscapeField field = field_of({10, 20, 30, 40, never_escaped});
  EXPECT_EQ(escaped_values(field), (std::vector<double>{10, 20, 30, 40}));
  auto palette = color::named_palette("grey", 256);
  ASSERT_TRUE(palette);
  ColorParams own;
  own.mode = Coloring::equalised;
  ColorParams given = own;
  given.equalised_values = escaped_values(field);
  auto a = color_field8(field, *palette, own);
  auto b = color_field8(field, *palette, given);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->samples, b->samples);  // the field's own values: the same picture
  // Against other values: 20 ranks above 3 of {5, 15, 18, 100}.
  given.equalised_values = std::vector<double>{5, 15, 18, 100};
  auto c = color_field8(field, *palette, given);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->pixel(1, 0)[0], color::linear_to_srgb8(palette->sample(0.75))[0]);
  given.equalised_values = std::vector<double>{};
  auto empty = color_field8(field, *palette, given);
  ASSERT_TRUE(empty);
  EXPECT_EQ(empty->pixel(3, 0)[0], color::linear_to_srgb8(palette->sample(0))[0]);
}

TEST(RangeColoring, EachFrontEndsChoicesSelectOneMode) {
  EXPECT_EQ(*choose_coloring(false, false, false, 0), Coloring::range);
  EXPECT_EQ(*choose_coloring(true, false, false, 0), Coloring::bands);
  EXPECT_EQ(*choose_coloring(true, false, false, 32), Coloring::bands);
  EXPECT_EQ(*choose_coloring(false, true, false, 0), Coloring::smooth);
  EXPECT_EQ(*choose_coloring(false, false, false, 32), Coloring::smooth);  // a cycle alone: smooth cycling
  EXPECT_EQ(*choose_coloring(false, true, true, 0), Coloring::equalised);  // --smooth --equalize: equalised mu
  auto both = choose_coloring(true, false, true, 0);
  ASSERT_FALSE(both);
  EXPECT_EQ(both.error().message(), "bands: cannot be combined with smooth or equalised colouring");
  EXPECT_FALSE(choose_coloring(true, true, false, 0));
}

// The shared 1e50 location (tests/data/mandelbrot/1e50.txt, from the Kalles
// Fraktaler 2 benchmark set): counts leap by thousands between neighbouring
// pixels near the set, so the course's palette[n mod 256] is noise there.
TEST(RangeColoring, DeepViewIsSmoothWhereBandsAreNoise) {
  const auto location = read_location(test::source_dir() + "/tests/data/mandelbrot/1e50.txt");
  ASSERT_TRUE(location.ok());
  EscapeParams p;
  p.view = location->view;
  p.width = p.height = 64;
  p.max_iterations = location->iterations;
  p.smooth = true;
  auto field = render_escape_time(p);
  ASSERT_TRUE(field.ok()) << field.error().message();
  auto palette = color::named_palette("fire", 256);
  ASSERT_TRUE(palette);
  ColorParams bands;
  bands.mode = Coloring::bands;
  auto banded = color_field8(*field, *palette, bands);
  auto ranged = color_field8(*field, *palette, ColorParams{});
  ASSERT_TRUE(banded && ranged);
  const double noise_bands = neighbour_difference(*banded);
  const double noise_range = neighbour_difference(*ranged);
  RecordProperty("bands", std::to_string(noise_bands));
  RecordProperty("range", std::to_string(noise_range));
  // Seen: bands 58.1, range 6.5 (64 x 64).
  EXPECT_GT(noise_bands, 20);
  EXPECT_LT(noise_range, noise_bands / 5) << "bands " << noise_bands << ", range " << noise_range;
  // Not smooth by being flat: the view still spans most of the palette.
  int darkest = 255, brightest = 0;
  for (std::size_t i = 0; i < ranged->samples.size(); i += 3) {
    darkest = std::min(darkest, int(ranged->samples[i]));
    brightest = std::max(brightest, int(ranged->samples[i]));
  }
  EXPECT_GT(brightest - darkest, 150) << darkest << " .. " << brightest;
}

}  // namespace
}  // namespace glint::escape
