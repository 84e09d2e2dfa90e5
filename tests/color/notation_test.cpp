// Colour values as text: every pair of spaces round-trips within the
// precision of the two spaces, and bad values say what is wrong.

#include <glint/color/notation.h>

#include <algorithm>
#include <cmath>
#include <map>

#include <gtest/gtest.h>

namespace glint::color {
namespace {

// The largest error, in RGB units (0..1), that writing a colour in a space
// and reading it back can make: half a step for the integer spaces; for
// 6-decimal text, the rounding (5e-7) magnified by the conversion's slope,
// which is steepest near black for the linear-light spaces (the sRGB toe has
// slope 12.92, and XYZ -> RGB sums rows of up to about 5).
double precision(Space space) {
  switch (space) {
    case Space::rgb8:
    case Space::hex: return 0.5 / 255.0 + 1e-12;
    case Space::rgb15: return 0.5 / 32767.0 + 1e-12;
    case Space::rgb16: return 0.5 / 65535.0 + 1e-12;
    case Space::srgb_linear: return 12.92 * 5e-7 + 1e-9;
    case Space::xyz: return 12.92 * 5.3 * 5e-7;
    case Space::lab: return 1e-6;
    case Space::hsv:
    case Space::hsl: return 2e-6;
    default: return 5e-7 + 1e-12;
  }
}

bool is_integer_grid(Space space) {
  return space == Space::rgb8 || space == Space::rgb15 || space == Space::rgb16 || space == Space::hex;
}

Rgb through(const Rgb& rgb, Space space, std::string* text = nullptr) {
  const Result<FormattedColor> formatted = format_color_value(rgb, space);
  EXPECT_TRUE(formatted.ok());
  EXPECT_TRUE(formatted->notes.empty()) << formatted->text << ": " << formatted->notes.front();
  const Result<ColorValue> parsed = parse_color_value(formatted->text);
  EXPECT_TRUE(parsed.ok()) << formatted->text << ": " << (parsed.ok() ? "" : parsed.error().message());
  EXPECT_TRUE(parsed->notes.empty()) << formatted->text;
  if (text) *text = formatted->text;
  return parsed->rgb;
}

double distance(const Rgb& a, const Rgb& b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

TEST(Notation, EveryPairOfSpacesRoundTripsWithinItsPrecision) {
  constexpr int steps = 10;
  std::vector<Space> spaces;
  for (Space s : all_spaces()) {
    if (s != Space::wavelength) spaces.push_back(s);
  }
  std::map<std::pair<Space, Space>, double> worst;
  for (int r = 0; r <= steps; ++r) {
    for (int g = 0; g <= steps; ++g) {
      for (int b = 0; b <= steps; ++b) {
        const Rgb start{r / double(steps), g / double(steps), b / double(steps)};
        for (Space a : spaces) {
          std::string text_a;
          const Rgb in_a = through(start, a, &text_a);
          ASSERT_LE(distance(in_a, start), precision(a)) << text_a;
          for (Space other : spaces) {
            std::string text_back;
            const Rgb back = through(through(in_a, other), a, &text_back);
            const double error = distance(back, in_a);
            worst[{a, other}] = std::max(worst[{a, other}], error);
            // Rounding in `a` may leave its value just outside the gamut by up
            // to precision(a); an RGB-based `other` clamps that, then rounds.
            ASSERT_LE(error, 2 * precision(a) + precision(other))
                << text_a << " -> " << space_name(other) << " -> " << text_back;
            // An integer space's value survives exactly through any space at
            // least as fine: rounding snaps back onto the same step.
            if (is_integer_grid(a) && precision(other) < precision(a) / 2) {
              ASSERT_EQ(text_back, text_a) << "via " << space_name(other);
            }
          }
        }
      }
    }
  }
  // The integer spaces carry each other exactly when the other is finer.
  EXPECT_EQ((worst[{Space::rgb8, Space::rgb16}]), 0.0);
  EXPECT_EQ((worst[{Space::hex, Space::rgb8}]), 0.0);
  EXPECT_EQ((worst[{Space::rgb8, Space::lab}]), 0.0);
}

TEST(Notation, WritesTheCoursesExampleAsTheIssueShows) {
  const Result<ColorValue> value = parse_color_value("rgb:0.3,0.2,0.4");
  ASSERT_TRUE(value.ok());
  EXPECT_EQ(format_color_value(value->rgb, Space::cmyk)->text, "cmyk:0.1,0.2,0,0.6");
  EXPECT_EQ(format_color_value(value->rgb, Space::cmy)->text, "cmy:0.7,0.8,0.6");
  EXPECT_EQ(format_color_value(value->rgb, Space::hex)->text, "hex:#4d3366");
  EXPECT_EQ(format_color_value(value->rgb, Space::rgb8)->text, "rgb8:77,51,102");
  EXPECT_EQ(format_color_value(value->rgb, Space::hsv)->text, "hsv:270,0.5,0.4");
  EXPECT_EQ(format_color_value(parse_color_value("cmyk:0.3,0.2,0.4,0.3")->rgb, Space::rgb)->text, "rgb:0.4,0.5,0.3");
  EXPECT_EQ(format_color_value(parse_color_value("cmy:0.5,0.2,0.7")->rgb, Space::cmyk)->text, "cmyk:0.3,0,0.5,0.2");
}

TEST(Notation, NumbersHaveAtMostSixDecimalsAndNoTrailingZeros) {
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(0.09999999999999998), "0.1");
  EXPECT_EQ(format_number(2.0), "2");
  EXPECT_EQ(format_number(1.0 / 3.0), "0.333333");
  EXPECT_EQ(format_number(-25.7851609), "-25.785161");
  EXPECT_EQ(format_number(-1e-9), "0");
  EXPECT_EQ(format_number(0.0000004), "0");
  EXPECT_EQ(format_number(0.0000006), "0.000001");
}

TEST(Notation, OutOfGamutColorsAreFittedAndReported) {
  // Saturated L*a*b* red beyond sRGB: the RGB-based spaces get a fitted
  // colour and a note; xyz and lab keep the value.
  const Result<ColorValue> value = parse_color_value("lab:50,100,60");
  ASSERT_TRUE(value.ok());
  const Result<FormattedColor> rgb = format_color_value(value->rgb, Space::rgb);
  ASSERT_FALSE(rgb->notes.empty());
  EXPECT_NE(rgb->notes.front().find("outside the sRGB gamut"), std::string::npos);
  const Result<ColorValue> fitted = parse_color_value(rgb->text);
  ASSERT_TRUE(fitted.ok());
  EXPECT_EQ(format_color_value(value->rgb, Space::lab)->text, "lab:50,100,60");
  EXPECT_TRUE(format_color_value(value->rgb, Space::lab)->notes.empty());
}

TEST(Notation, IllegalCmykIsSaturatedWithANote) {
  const Result<ColorValue> value = parse_color_value("cmyk:0.5,0,0,0.7");
  ASSERT_TRUE(value.ok());
  ASSERT_EQ(value->notes.size(), 1u);
  EXPECT_NE(value->notes.front().find("not a legal colour"), std::string::npos);
  EXPECT_EQ(format_color_value(value->rgb, Space::rgb)->text, "rgb:0,0.3,0.3");
}

TEST(Notation, WavelengthsAreInputOnlyAndNamedByBand) {
  const Result<ColorValue> value = parse_color_value("wavelength:550");
  ASSERT_TRUE(value.ok());
  ASSERT_EQ(value->notes.size(), 2u);
  EXPECT_NE(value->notes[0].find("outside the sRGB gamut"), std::string::npos);
  EXPECT_NE(value->notes[1].find("green band"), std::string::npos);
  EXPECT_NE(parse_color_value("wavelength:390")->notes[1].find("outside the course's 400-700 nm"), std::string::npos);
  EXPECT_FALSE(format_color_value(value->rgb, Space::wavelength).ok());
}

TEST(Notation, BadValuesSayWhatIsWrong) {
  const struct {
    const char* text;
    const char* expected;
  } cases[] = {
      {"rgb:1.5,0,0", "R = 1.5 is out of range; expected 0..1"},
      {"cmyk:0.1,0.2", "expected 4 components (C,M,Y,K), got 2"},
      {"wavelength:900", "nm = 900 is out of range; expected 380..780"},
      {"hex:#12345", "expected #rrggbb"},
      {"hex:#12345z", "'z' is not a hexadecimal digit"},
      {"rgb8:256,0,0", "R = 256 is out of range; expected 0..255"},
      {"rgb8:12.5,0,0", "is not a whole number"},
      {"rgb15:32768,0,0", "expected 0..32767"},
      {"rgb16:0,65536,0", "G = 65536 is out of range; expected 0..65535"},
      {"rgb:0.1,,0.3", "G is empty"},
      {"rgb:0.1,0.2,0.3,0.4", "expected 3 components"},
      {"rgb:x,0,0", "R = 'x' is not a number"},
      {"rgb:nan,0,0", "is not a number"},
      {"rgb:inf,0,0", "is not a number"},
      {"hsv:361,0.5,0.5", "H = 361 is out of range; expected 0..360"},
      {"hsl:10,1.2,0.5", "S = 1.2 is out of range"},
      {"xyz:0.5,-0.1,0.5", "Y = -0.1 is out of range; expected 0..2"},
      {"lab:101,0,0", "L = 101 is out of range; expected 0..100"},
      {"lab:50,200,200", "is not a colour"},
      {"cmy:0.2,0.3", "expected 3 components (C,M,Y), got 2"},
      {"rgb 0.1,0.2,0.3", "expected SPACE:COMPONENTS"},
      {"purple:1,2,3", "unknown colour space 'purple'"},
      {"", "expected SPACE:COMPONENTS"},
  };
  for (const auto& c : cases) {
    const Result<ColorValue> value = parse_color_value(c.text);
    ASSERT_FALSE(value.ok()) << c.text;
    EXPECT_NE(value.error().message().find(c.expected), std::string::npos)
        << c.text << " gave: " << value.error().message();
    EXPECT_EQ(value.error().where, c.text);
  }
  const Result<ColorValue> too_long = parse_color_value("rgb:" + std::string(1000, '0'));
  ASSERT_FALSE(too_long.ok());
  EXPECT_NE(too_long.error().what.find("at most 256"), std::string::npos);
}

TEST(Notation, SpaceNamesRoundTrip) {
  for (Space space : all_spaces()) EXPECT_EQ(space_from_name(space_name(space)), space);
  EXPECT_EQ(space_from_name("RGB"), std::nullopt);
  EXPECT_EQ(space_name(Space::srgb_linear), "srgb-linear");
}

}  // namespace
}  // namespace glint::color
