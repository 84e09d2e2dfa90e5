#include <glint/color/intensity.h>

#include <cmath>

#include <gtest/gtest.h>

namespace glint::color {
namespace {

TEST(Intensity, EveryIntegerRoundTripsExactly) {
  for (std::uint32_t max : {max_8bit, max_15bit, max_16bit}) {
    for (std::uint32_t i = 0; i <= max; ++i) {
      ASSERT_EQ(to_integer(to_unit(i, max), max), i) << "range 0.." << max;
    }
  }
}

TEST(Intensity, StepsOfTheRangeRoundTripExactlyAsFloats) {
  for (std::uint32_t max : {max_8bit, max_15bit, max_16bit}) {
    for (std::uint32_t i = 0; i <= max; ++i) {
      const double unit = static_cast<double>(i) / static_cast<double>(max);
      ASSERT_EQ(to_unit(to_integer(unit, max), max), unit);
    }
  }
}

TEST(Intensity, RoundsToNearestWithHalvesUp) {
  EXPECT_EQ(to_integer(0.5, max_8bit), 128u);     // 127.5 -> 128
  EXPECT_EQ(to_integer(0.5, max_16bit), 32768u);  // 32767.5 -> 32768
  EXPECT_EQ(to_integer(0.5, max_15bit), 16384u);  // 16383.5 -> 16384
  EXPECT_EQ(to_integer(0.3, max_8bit), 77u);      // 76.5 -> 77
  EXPECT_EQ(to_integer(0.2, max_8bit), 51u);      // exactly 51
  EXPECT_EQ(to_integer(1.0 / 510.0 - 1e-9, max_8bit), 0u);
  EXPECT_EQ(to_integer(1.0 / 510.0 + 1e-9, max_8bit), 1u);
  EXPECT_EQ(to_integer(-0.25, max_8bit), 0u);  // clamped
  EXPECT_EQ(to_integer(1.75, max_16bit), max_16bit);
  EXPECT_EQ(to_integer(std::nan(""), max_8bit), 0u);
}

TEST(Intensity, RangesConvertIntoEachOther) {
  // 8 -> 16 bits is multiplication by 257 (65535 = 255 * 257), exactly.
  for (std::uint32_t i = 0; i <= max_8bit; ++i) {
    EXPECT_EQ(to_integer(to_unit(i, max_8bit), max_16bit), i * 257);
    EXPECT_EQ(to_integer(to_unit(i * 257, max_16bit), max_8bit), i);
    // 8 -> 15 -> 8 survives: 15 bits is finer.
    EXPECT_EQ(to_integer(to_unit(to_integer(to_unit(i, max_8bit), max_15bit), max_15bit), max_8bit), i);
  }
  // The error of a float -> integer conversion is at most half a step.
  for (int k = 0; k <= 10000; ++k) {
    const double unit = k / 10000.0;
    for (std::uint32_t max : {max_8bit, max_15bit, max_16bit}) {
      EXPECT_LE(std::abs(to_unit(to_integer(unit, max), max) - unit), 0.5 / max + 1e-15);
    }
  }
}

TEST(Hex, FormatsAndParses) {
  EXPECT_EQ(to_hex({0.3, 0.2, 0.4}), "#4d3366");
  EXPECT_EQ(to_hex({1, 1, 1}), "#ffffff");
  EXPECT_EQ(to_hex({0, 0, 0}), "#000000");
  const Result<Rgb> parsed = parse_hex("#4D3366");
  ASSERT_TRUE(parsed.ok());
  EXPECT_EQ(*parsed, (Rgb{77 / 255.0, 51 / 255.0, 102 / 255.0}));
  EXPECT_TRUE(parse_hex("ff8000").ok());
  for (std::uint32_t v = 0; v <= max_8bit; ++v) {
    const Rgb rgb = to_unit(IntegerRgb{v, 255 - v, v / 2}, max_8bit);
    EXPECT_EQ(*parse_hex(to_hex(rgb)), rgb);
  }
}

TEST(Hex, BadTextIsAnError) {
  for (const char* bad : {"#12345", "#1234567", "", "#", "#12345g", "12 456", "#ff00ff00"}) {
    const Result<Rgb> parsed = parse_hex(bad);
    EXPECT_FALSE(parsed.ok()) << bad;
    if (!parsed.ok()) {
      EXPECT_NE(parsed.error().what.find("#rrggbb"), std::string::npos) << bad;
    }
  }
}

}  // namespace
}  // namespace glint::color
