// Colours as numbers: the same checks, conversions and gamut fitting as the
// text form, which `glint color` prints and glint.color.convert returns.

#include <glint/color/conversion.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <glint/color/notation.h>

namespace glint::color {
namespace {

std::string as_text(Space space, const Components& numbers) {
  std::string text(space_name(space));
  text += ':';
  for (std::size_t i = 0; i < numbers.count; ++i) text += (i > 0 ? "," : "") + format_number(numbers.values[i]);
  return text;
}

TEST(ColorComponents, OutOfGamutColoursAreFittedAsTheTextFormFitsThem) {
  // Saturated L*a*b* and XYZ colours that sRGB cannot show, and one inside.
  const std::vector<std::pair<Space, std::vector<double>>> colours{{Space::lab, {50, 80, -100}},
                                                                   {Space::lab, {90, -100, 90}},
                                                                   {Space::xyz, {0.2, 0.6, 0.05}},
                                                                   {Space::xyz, {1.5, 1.5, 1.5}},
                                                                   {Space::rgb, {0.3, 0.2, 0.4}}};
  for (const auto& [space, values] : colours) {
    const Result<ColorValue> value = color_from_components(space, values);
    ASSERT_TRUE(value) << value.error().message();
    std::string text(space_name(space));
    for (std::size_t i = 0; i < values.size(); ++i) text += (i > 0 ? "," : ":") + format_number(values[i]);
    const Result<ColorValue> parsed = parse_color_value(text);
    ASSERT_TRUE(parsed) << parsed.error().message();
    for (Space target :
         {Space::rgb, Space::cmyk, Space::cmy, Space::hsv, Space::rgb8, Space::srgb_linear, Space::lab}) {
      std::vector<std::string> notes;
      const Result<Components> numbers = color_to_components(value->rgb, target, &notes);
      ASSERT_TRUE(numbers);
      const Result<FormattedColor> formatted = format_color_value(parsed->rgb, target);
      ASSERT_TRUE(formatted);
      EXPECT_EQ(as_text(target, *numbers), formatted->text) << text;
      EXPECT_EQ(notes, formatted->notes) << text;
    }
  }
}

TEST(ColorComponents, AFittedColourLiesInsideTheGamut) {
  std::vector<std::string> notes;
  const Result<ColorValue> value = color_from_components(Space::lab, std::array{50.0, 80.0, -100.0});
  ASSERT_TRUE(value);
  const Rgb& rgb = value->rgb;
  EXPECT_TRUE(std::min({rgb.r, rgb.g, rgb.b}) < 0.0 || std::max({rgb.r, rgb.g, rgb.b}) > 1.0);  // outside to start
  const Result<Components> cmyk = color_to_components(value->rgb, Space::cmyk, &notes);
  ASSERT_TRUE(cmyk);
  for (double component : cmyk->view()) {
    EXPECT_GE(component, 0.0);
    EXPECT_LE(component, 1.0);
  }
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0].rfind("the colour lies outside the sRGB gamut; ", 0), 0u) << notes[0];
  // Without a notes vector the numbers are the same.
  const Result<Components> quiet = color_to_components(value->rgb, Space::cmyk);
  ASSERT_TRUE(quiet);
  EXPECT_EQ(quiet->values, cmyk->values);
}

TEST(ColorComponents, ErrorsNameTheComponentAndTheRange) {
  auto message = [](Space space, std::vector<double> values) {
    const Result<ColorValue> value = color_from_components(space, values);
    return value ? std::string("accepted") : value.error().message();
  };
  EXPECT_EQ(message(Space::rgb, {1.5, 0, 0}), "R = 1.5 is out of range; expected 0..1");
  EXPECT_EQ(message(Space::rgb8, {12.5, 0, 0}), "R = 12.5 is not a whole number; expected an integer 0..255");
  EXPECT_EQ(message(Space::wavelength, {900}), "nm = 900 is out of range; expected 380..780");
  EXPECT_EQ(message(Space::cmyk, {0, 0, 0}), "expected 4 components (C,M,Y,K), got 3");
  EXPECT_EQ(message(Space::hsv, {0, std::nan(""), 0}), "S = nan is not a number");
  EXPECT_EQ(message(Space::hex, {}), "hex is text (#rrggbb); give its numbers as rgb8");
  EXPECT_EQ(color_to_components(Rgb{}, Space::wavelength).error().message(),
            "wavelength is an input space only: a colour has no single wavelength");
}

}  // namespace
}  // namespace glint::color
