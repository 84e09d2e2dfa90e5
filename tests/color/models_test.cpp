// The course's RGB, CMY and CMYK definitions, its worked examples and
// exercises, and the hue-based models.

#include <glint/color/models.h>

#include <array>

#include <gtest/gtest.h>

namespace glint::color {
namespace {

constexpr double tight = 1e-12;

void expect_cmy(const Cmy& actual, const Cmy& expected) {
  EXPECT_NEAR(actual.c, expected.c, tight);
  EXPECT_NEAR(actual.m, expected.m, tight);
  EXPECT_NEAR(actual.y, expected.y, tight);
}
void expect_cmyk(const Cmyk& actual, const Cmyk& expected) {
  EXPECT_NEAR(actual.c, expected.c, tight);
  EXPECT_NEAR(actual.m, expected.m, tight);
  EXPECT_NEAR(actual.y, expected.y, tight);
  EXPECT_NEAR(actual.k, expected.k, tight);
}
void expect_rgb(const Rgb& actual, const Rgb& expected, double tolerance = tight) {
  EXPECT_NEAR(actual.r, expected.r, tolerance);
  EXPECT_NEAR(actual.g, expected.g, tolerance);
  EXPECT_NEAR(actual.b, expected.b, tolerance);
}

TEST(CourseExamples, RgbToCmy) { expect_cmy(rgb_to_cmy({0.2, 0.7, 0.3}), {0.8, 0.3, 0.7}); }

TEST(CourseExamples, CmyToCmyk) {
  // The issue quotes CMY (0.8, 0.4, 0.7) -> CMYK (0.2, 0, 0.1, 0.6), but the
  // course's definition, K = min(C, M, Y) = 0.4, gives (0.4, 0, 0.3, 0.4);
  // the quoted answer is that of CMY (0.8, 0.6, 0.7), where K = 0.6. Both
  // are checked against the definition.
  expect_cmyk(cmy_to_cmyk({0.8, 0.4, 0.7}), {0.8 - 0.4, 0.0, 0.7 - 0.4, 0.4});
  expect_cmyk(cmy_to_cmyk({0.8, 0.6, 0.7}), {0.2, 0.0, 0.1, 0.6});
  expect_cmyk(cmy_to_cmyk({0.3, 0.4, 0.0}), {0.3, 0.4, 0.0, 0.0});
}

TEST(CourseExamples, CmyAsBlackPlusColor) {
  // CMY (0.5, 0.2, 0.7) is black 0.2 plus (0.3, 0, 0.5).
  expect_cmyk(cmy_to_cmyk({0.5, 0.2, 0.7}), {0.3, 0.0, 0.5, 0.2});
  const CmyFromCmyk back = cmyk_to_cmy({0.3, 0.0, 0.5, 0.2});
  EXPECT_TRUE(back.legal);
  expect_cmy(back.cmy, {0.5, 0.2, 0.7});
}

TEST(CourseExercises, RgbToCmyk) {
  // Exercise 1, RGB (0.3, 0.2, 0.4): CMY = 1 - RGB = (0.7, 0.8, 0.6);
  // K = min = 0.6; CMYK = (0.7 - 0.6, 0.8 - 0.6, 0.6 - 0.6, 0.6).
  const Rgb rgb{0.3, 0.2, 0.4};
  const Cmy cmy{1.0 - rgb.r, 1.0 - rgb.g, 1.0 - rgb.b};
  const double k = 0.6;
  expect_cmyk(rgb_to_cmyk(rgb), {cmy.c - k, cmy.m - k, cmy.y - k, k});
  expect_cmyk(rgb_to_cmyk(rgb), {0.1, 0.2, 0.0, 0.6});
}

TEST(CourseExercises, CmykToRgb) {
  // Exercise 2, CMYK (0.3, 0.2, 0.4, 0.3): CMY = (0.3 + 0.3, 0.2 + 0.3, 0.4 + 0.3)
  // = (0.6, 0.5, 0.7); RGB = 1 - CMY = (0.4, 0.5, 0.3).
  const RgbFromCmyk rgb = cmyk_to_rgb({0.3, 0.2, 0.4, 0.3});
  EXPECT_TRUE(rgb.legal);
  expect_rgb(rgb.rgb, {0.4, 0.5, 0.3});
}

TEST(Cmyk, IllegalSumsSaturateAndAreReported) {
  const CmyFromCmyk over = cmyk_to_cmy({0.5, 0.1, 0.0, 0.7});
  EXPECT_FALSE(over.legal);
  expect_cmy(over.cmy, {1.0, 0.8, 0.7});
  const CmyFromCmyk edge = cmyk_to_cmy({0.3, 0.0, 0.0, 0.7});  // exactly 1: legal
  EXPECT_TRUE(edge.legal);
  EXPECT_NEAR(edge.cmy.c, 1.0, tight);
  EXPECT_FALSE(cmyk_to_rgb({1, 1, 1, 1}).legal);
  expect_rgb(cmyk_to_rgb({1, 1, 1, 1}).rgb, {0, 0, 0});
}

struct Corner {
  const char* name;
  Rgb rgb;
  Cmy cmy;
  Cmyk cmyk;
  double hue;  // degrees; 0 for black and white
};

// The cube corners: black, the primaries, the secondaries, white.
const std::array<Corner, 8> corners{{
    {"black", {0, 0, 0}, {1, 1, 1}, {0, 0, 0, 1}, 0},
    {"red", {1, 0, 0}, {0, 1, 1}, {0, 1, 1, 0}, 0},
    {"green", {0, 1, 0}, {1, 0, 1}, {1, 0, 1, 0}, 120},
    {"blue", {0, 0, 1}, {1, 1, 0}, {1, 1, 0, 0}, 240},
    {"cyan", {0, 1, 1}, {1, 0, 0}, {1, 0, 0, 0}, 180},
    {"magenta", {1, 0, 1}, {0, 1, 0}, {0, 1, 0, 0}, 300},
    {"yellow", {1, 1, 0}, {0, 0, 1}, {0, 0, 1, 0}, 60},
    {"white", {1, 1, 1}, {0, 0, 0}, {0, 0, 0, 0}, 0},
}};

TEST(CubeCorners, EveryModelAgrees) {
  for (const Corner& corner : corners) {
    SCOPED_TRACE(corner.name);
    EXPECT_EQ(rgb_to_cmy(corner.rgb), corner.cmy);
    EXPECT_EQ(cmy_to_rgb(corner.cmy), corner.rgb);
    EXPECT_EQ(rgb_to_cmyk(corner.rgb), corner.cmyk);
    EXPECT_EQ(cmyk_to_rgb(corner.cmyk).rgb, corner.rgb);
    const Hsv hsv = rgb_to_hsv(corner.rgb);
    EXPECT_DOUBLE_EQ(hsv.h, corner.hue);
    EXPECT_EQ(hsv_to_rgb(hsv), corner.rgb);
    const Hsl hsl = rgb_to_hsl(corner.rgb);
    EXPECT_DOUBLE_EQ(hsl.h, corner.hue);
    EXPECT_EQ(hsl_to_rgb(hsl), corner.rgb);
  }
  EXPECT_EQ(rgb_to_hsv({1, 0, 0}), (Hsv{0, 1, 1}));
  EXPECT_EQ(rgb_to_hsl({1, 0, 0}), (Hsl{0, 1, 0.5}));
}

TEST(CubeCorners, GreyDiagonal) {
  // R = G = B: CMY is equal too, all of it black; no hue, no saturation.
  for (int i = 0; i <= 1000; ++i) {
    const double level = i / 1000.0;
    const Rgb grey{level, level, level};
    const Cmyk cmyk = rgb_to_cmyk(grey);
    EXPECT_EQ(cmyk.c, 0.0);
    EXPECT_EQ(cmyk.m, 0.0);
    EXPECT_EQ(cmyk.y, 0.0);
    EXPECT_NEAR(cmyk.k, 1.0 - level, tight);
    EXPECT_EQ(rgb_to_hsv(grey), (Hsv{0, 0, level}));
    EXPECT_EQ(rgb_to_hsl(grey), (Hsl{0, 0, level}));
    expect_rgb(cmyk_to_rgb(cmyk).rgb, grey);
  }
}

TEST(HueModels, KnownValues) {
  // Worked by hand: RGB (0.3, 0.2, 0.4): max 0.4 (blue), min 0.2, chroma 0.2;
  // hue = 60 * (4 + (R - G) / chroma) = 60 * 4.5 = 270; S_v = 0.2 / 0.4 = 0.5;
  // L = 0.3, S_l = 0.2 / (1 - |2 * 0.3 - 1|) = 1/3.
  const Hsv hsv = rgb_to_hsv({0.3, 0.2, 0.4});
  EXPECT_NEAR(hsv.h, 270.0, 1e-9);
  EXPECT_NEAR(hsv.s, 0.5, tight);
  EXPECT_NEAR(hsv.v, 0.4, tight);
  const Hsl hsl = rgb_to_hsl({0.3, 0.2, 0.4});
  EXPECT_NEAR(hsl.h, 270.0, 1e-9);
  EXPECT_NEAR(hsl.s, 1.0 / 3.0, tight);
  EXPECT_NEAR(hsl.l, 0.3, tight);
  // Orange: hue 30.
  EXPECT_NEAR(rgb_to_hsv({1.0, 0.5, 0.0}).h, 30.0, 1e-9);
  // Hue wraps: 360 and -60 are 0 and 300.
  expect_rgb(hsv_to_rgb({360, 1, 1}), {1, 0, 0});
  expect_rgb(hsv_to_rgb({-60, 1, 1}), {1, 0, 1});
}

TEST(RoundTrips, DenseRgbGridThroughEveryModel) {
  constexpr int steps = 40;
  for (int r = 0; r <= steps; ++r) {
    for (int g = 0; g <= steps; ++g) {
      for (int b = 0; b <= steps; ++b) {
        const Rgb rgb{r / double(steps), g / double(steps), b / double(steps)};
        expect_rgb(cmy_to_rgb(rgb_to_cmy(rgb)), rgb);
        const RgbFromCmyk via_cmyk = cmyk_to_rgb(rgb_to_cmyk(rgb));
        EXPECT_TRUE(via_cmyk.legal);
        expect_rgb(via_cmyk.rgb, rgb);
        expect_rgb(hsv_to_rgb(rgb_to_hsv(rgb)), rgb, 1e-12);
        expect_rgb(hsl_to_rgb(rgb_to_hsl(rgb)), rgb, 1e-12);
      }
    }
  }
}

TEST(RoundTrips, CanonicalCmykAndChromaticHueModels) {
  // CMYK with one of C, M, Y zero is what cmy_to_cmyk produces; those survive
  // CMYK -> RGB -> CMYK. HSV/HSL with chroma survive HSV -> RGB -> HSV.
  constexpr int steps = 20;
  for (int i = 0; i <= steps; ++i) {
    for (int j = 0; j <= steps; ++j) {
      for (int k = 0; k <= steps; ++k) {
        const double a = i / double(steps), b = j / double(steps), black = k / double(steps);
        if (a + black > 1.0 + tight || b + black > 1.0 + tight) continue;
        for (const Cmyk& cmyk : {Cmyk{0, a, b, black}, Cmyk{a, 0, b, black}, Cmyk{a, b, 0, black}}) {
          const Cmyk back = rgb_to_cmyk(cmyk_to_rgb(cmyk).rgb);
          expect_cmyk(back, cmyk);
        }
        const double h = 360.0 * i / (steps + 1), s = 0.05 + 0.95 * b, v = 0.05 + 0.95 * black;
        const Hsv hsv = rgb_to_hsv(hsv_to_rgb({h, s, v}));
        EXPECT_NEAR(hsv.h, h, 1e-9);
        EXPECT_NEAR(hsv.s, s, 1e-12);
        EXPECT_NEAR(hsv.v, v, 1e-12);
        const Hsl hsl = rgb_to_hsl(hsl_to_rgb({h, s, 0.05 + 0.9 * black}));
        EXPECT_NEAR(hsl.h, h, 1e-9);
        EXPECT_NEAR(hsl.s, s, 1e-9);
        EXPECT_NEAR(hsl.l, 0.05 + 0.9 * black, 1e-12);
      }
    }
  }
}

}  // namespace
}  // namespace glint::color
