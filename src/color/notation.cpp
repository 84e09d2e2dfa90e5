#include <glint/color/notation.h>

#include <charconv>
#include <cmath>

#include <glint/color/intensity.h>

namespace glint::color {
namespace {

std::string trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t");
  return std::string(text.substr(first, last - first + 1));
}

std::vector<std::string> split_components(std::string_view text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    parts.push_back(trim(text.substr(start, comma == std::string_view::npos ? comma : comma - start)));
    if (comma == std::string_view::npos) return parts;
    start = comma + 1;
  }
}

// The text's numbers, read strictly (integers as digits); their ranges are
// color_from_components's to check.
glint::Result<std::vector<double>> parse_numbers(Space space, const std::string& components) {
  const std::span<const Component> expected = space_components(space);
  const std::vector<std::string> parts = split_components(components);
  // A wrong count is reported first, in color_from_components's words.
  if (parts.size() != expected.size()) return color_from_components(space, std::vector<double>(parts.size())).error();
  std::vector<double> values;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    const std::string label(expected[i].name);
    if (part.empty()) return make_error(label + " is empty; expected a number");
    double value = 0.0;
    const char* end = part.data() + part.size();
    const auto [stop, error] = std::from_chars(part.data(), end, value);
    if (error != std::errc() || stop != end || !std::isfinite(value)) {
      return make_error(label + " = '" + part + "' is not a number");
    }
    if (has_integer_components(space) && part.find_first_not_of("0123456789") != std::string::npos) {
      return make_error(label + " = " + part + " is not a whole number; expected an integer " +
                        format_number(expected[i].min) + ".." + format_number(expected[i].max));
    }
    values.push_back(value);
  }
  return values;
}

glint::Result<ColorValue> parse_in_space(Space space, const std::string& components) {
  if (space == Space::hex) {
    auto rgb = parse_hex(trim(components));
    if (!rgb) return rgb.error();
    return ColorValue{space, *rgb, {}};
  }
  auto values = parse_numbers(space, components);
  if (!values) return values.error();
  return color_from_components(space, *values);
}

}  // namespace

glint::Result<ColorValue> parse_color_value(std::string_view text) {
  if (text.size() > max_value_length) {
    return make_error("the value is " + std::to_string(text.size()) + " characters long; at most " +
                      std::to_string(max_value_length) + " are accepted");
  }
  const std::string where(text);
  const std::size_t colon = text.find(':');
  if (colon == std::string_view::npos) {
    return make_error("expected SPACE:COMPONENTS, for example rgb:0.3,0.2,0.4; spaces: " + space_list(), where);
  }
  const std::string name = trim(text.substr(0, colon));
  const std::optional<Space> space = space_from_name(name);
  if (!space) return make_error("unknown colour space '" + name + "'; expected one of " + space_list(), where);
  glint::Result<ColorValue> value = parse_in_space(*space, std::string(text.substr(colon + 1)));
  if (!value) return with_location(value.error(), where);
  return value;
}

glint::Result<FormattedColor> format_color_value(const Rgb& rgb, Space space) {
  FormattedColor out;
  if (space == Space::hex) {
    out.text = "hex:" + to_hex(fit_srgb_gamut(rgb, &out.notes));
    return out;
  }
  auto numbers = color_to_components(rgb, space, &out.notes);
  if (!numbers) return numbers.error();
  out.text = std::string(space_name(space)) + ":";
  for (std::size_t i = 0; i < numbers->count; ++i) out.text += (i > 0 ? "," : "") + format_number(numbers->values[i]);
  return out;
}

}  // namespace glint::color
