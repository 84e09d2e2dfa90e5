#pragma once
// Colour values as text, SPACE:COMPONENTS, for example "rgb:0.3,0.2,0.4",
// "cmyk:0.1,0.2,0,0.6", "hex:#4d3366" or "wavelength:550", and conversion of
// such a value into any other space. Formatting writes the same syntax the
// parser reads, so every output can be fed back in.
//
// The spaces and their numbers are conversion.h's; this is their text form.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <glint/color/conversion.h>
#include <glint/core/result.h>

namespace glint::color {

// The longest value text parse_color_value accepts.
inline constexpr std::size_t max_value_length = 256;

// Parses SPACE:COMPONENTS, the components as conversion.h's
// space_components lists them (integers written as digits; hex as #rrggbb).
// An error names the value and says what was expected.
glint::Result<ColorValue> parse_color_value(std::string_view text);

struct FormattedColor {
  std::string text;
  std::vector<std::string> notes;  // e.g. the colour was outside the sRGB gamut
};

// Writes `rgb` (the meeting point) in `space`: color_to_components's
// numbers, gamut fitting and notes, or #rrggbb for hex.
glint::Result<FormattedColor> format_color_value(const Rgb& rgb, Space space);

}  // namespace glint::color
