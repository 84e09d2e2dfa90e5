#include <glint/color/notation.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>

#include <glint/color/cie.h>
#include <glint/color/intensity.h>
#include <glint/color/spectrum.h>
#include <glint/color/srgb.h>

namespace glint::color {
namespace {

constexpr std::array<Space, 13> spaces{Space::rgb,   Space::cmy,         Space::cmyk,      Space::rgb8, Space::rgb15,
                                       Space::rgb16, Space::hsv,         Space::hsl,       Space::hex,  Space::xyz,
                                       Space::lab,   Space::srgb_linear, Space::wavelength};
constexpr std::array<std::string_view, 13> names{"rgb", "cmy", "cmyk", "rgb8", "rgb15",       "rgb16",     "hsv",
                                                 "hsl", "hex", "xyz",  "lab",  "srgb-linear", "wavelength"};

// Rounding error below this (such as a white point printed to 6 decimals and
// read back) is not reported as leaving the gamut.
constexpr double gamut_slack = 5e-5;  // linear units; covers values printed to 6 decimals

// A component's name and accepted range, for parsing and its errors.
struct Component {
  std::string_view name;
  double min, max;
};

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

std::string range_text(const Component& c) { return format_number(c.min) + ".." + format_number(c.max); }

// Parses the components against their names and ranges.
template <std::size_t N>
glint::Result<std::array<double, N>> parse_components(const std::string& components,
                                                      const std::array<Component, N>& expected, bool integers) {
  const std::vector<std::string> parts = split_components(components);
  std::string names_text;
  for (const Component& c : expected) {
    if (!names_text.empty()) names_text += ',';
    names_text += c.name;
  }
  if (parts.size() != N) {
    return make_error("expected " + std::to_string(N) + (N == 1 ? " component (" : " components (") + names_text +
                      "), got " + std::to_string(parts.size()));
  }
  std::array<double, N> values{};
  for (std::size_t i = 0; i < N; ++i) {
    const std::string& part = parts[i];
    const std::string label = std::string(expected[i].name);
    if (part.empty()) return make_error(label + " is empty; expected a number");
    double value = 0.0;
    const char* end = part.data() + part.size();
    const auto [stop, error] = std::from_chars(part.data(), end, value);
    if (error != std::errc() || stop != end || !std::isfinite(value)) {
      return make_error(label + " = '" + part + "' is not a number");
    }
    if (integers && (part.find_first_not_of("0123456789") != std::string::npos)) {
      return make_error(label + " = " + part + " is not a whole number; expected an integer " +
                        range_text(expected[i]));
    }
    if (value < expected[i].min || value > expected[i].max) {
      return make_error(label + " = " + part + " is out of range; expected " + range_text(expected[i]));
    }
    values[i] = value;
  }
  return values;
}

template <std::size_t N>
std::string join(std::string_view space, const std::array<double, N>& values) {
  std::string out(space);
  out += ':';
  for (std::size_t i = 0; i < N; ++i) {
    if (i > 0) out += ',';
    out += format_number(values[i]);
  }
  return out;
}

glint::Result<Rgb> parse_integer_rgb(const std::string& components, std::uint32_t max) {
  const double top = static_cast<double>(max);
  auto values = parse_components<3>(components, {{{"R", 0, top}, {"G", 0, top}, {"B", 0, top}}}, true);
  if (!values) return values.error();
  const auto& v = *values;
  return to_unit(
      IntegerRgb{static_cast<std::uint32_t>(v[0]), static_cast<std::uint32_t>(v[1]), static_cast<std::uint32_t>(v[2])},
      max);
}

glint::Result<ColorValue> parse_in_space(Space space, const std::string& components) {
  ColorValue value;
  value.space = space;
  constexpr std::array<Component, 3> unit_rgb{{{"R", 0, 1}, {"G", 0, 1}, {"B", 0, 1}}};
  switch (space) {
    case Space::rgb: {
      auto v = parse_components<3>(components, unit_rgb, false);
      if (!v) return v.error();
      value.rgb = {(*v)[0], (*v)[1], (*v)[2]};
      return value;
    }
    case Space::srgb_linear: {
      auto v = parse_components<3>(components, unit_rgb, false);
      if (!v) return v.error();
      const glm::dvec3 encoded = linear_to_srgb(glm::dvec3((*v)[0], (*v)[1], (*v)[2]));
      value.rgb = {encoded.x, encoded.y, encoded.z};
      return value;
    }
    case Space::cmy: {
      auto v = parse_components<3>(components, {{{"C", 0, 1}, {"M", 0, 1}, {"Y", 0, 1}}}, false);
      if (!v) return v.error();
      value.rgb = cmy_to_rgb({(*v)[0], (*v)[1], (*v)[2]});
      return value;
    }
    case Space::cmyk: {
      auto v = parse_components<4>(components, {{{"C", 0, 1}, {"M", 0, 1}, {"Y", 0, 1}, {"K", 0, 1}}}, false);
      if (!v) return v.error();
      const RgbFromCmyk converted = cmyk_to_rgb({(*v)[0], (*v)[1], (*v)[2], (*v)[3]});
      value.rgb = converted.rgb;
      if (!converted.legal) {
        value.notes.push_back("cmyk:" + components +
                              " is not a legal colour (C, M or Y plus K exceeds 1); saturated at 1");
      }
      return value;
    }
    case Space::rgb8:
    case Space::rgb15:
    case Space::rgb16: {
      const std::uint32_t max = space == Space::rgb8 ? max_8bit : space == Space::rgb15 ? max_15bit : max_16bit;
      auto rgb = parse_integer_rgb(components, max);
      if (!rgb) return rgb.error();
      value.rgb = *rgb;
      return value;
    }
    case Space::hsv: {
      auto v = parse_components<3>(components, {{{"H", 0, 360}, {"S", 0, 1}, {"V", 0, 1}}}, false);
      if (!v) return v.error();
      value.rgb = hsv_to_rgb({(*v)[0], (*v)[1], (*v)[2]});
      return value;
    }
    case Space::hsl: {
      auto v = parse_components<3>(components, {{{"H", 0, 360}, {"S", 0, 1}, {"L", 0, 1}}}, false);
      if (!v) return v.error();
      value.rgb = hsl_to_rgb({(*v)[0], (*v)[1], (*v)[2]});
      return value;
    }
    case Space::hex: {
      auto rgb = parse_hex(trim(components));
      if (!rgb) return rgb.error();
      value.rgb = *rgb;
      return value;
    }
    case Space::xyz: {
      auto v = parse_components<3>(components, {{{"X", 0, 2}, {"Y", 0, 2}, {"Z", 0, 2}}}, false);
      if (!v) return v.error();
      value.rgb = xyz_to_rgb({(*v)[0], (*v)[1], (*v)[2]});
      return value;
    }
    case Space::lab: {
      auto v = parse_components<3>(components, {{{"L", 0, 100}, {"a", -200, 200}, {"b", -200, 200}}}, false);
      if (!v) return v.error();
      // Not every L*a*b* triple is a colour: the XYZ it stands for must be
      // light that exists (no negative component) and fit the xyz range.
      const Xyz xyz = lab_to_xyz({(*v)[0], (*v)[1], (*v)[2]});
      if (std::min({xyz.x, xyz.y, xyz.z}) < -gamut_slack || std::max({xyz.x, xyz.y, xyz.z}) > 2.0) {
        return make_error("L*a*b* " + components + " is not a colour: its XYZ (" + format_number(xyz.x) + "," +
                          format_number(xyz.y) + "," + format_number(xyz.z) + ") falls outside 0..2");
      }
      value.rgb = xyz_to_rgb(xyz);
      return value;
    }
    case Space::wavelength: {
      auto v = parse_components<1>(components, {{{"nm", visible_min_nm, visible_max_nm}}}, false);
      if (!v) return v.error();
      const double nm = (*v)[0];
      const SpectralColor color = *wavelength_to_color(nm);
      value.rgb = color.rgb;
      if (color.out_of_gamut) {
        value.notes.push_back("wavelength " + format_number(nm) +
                              " nm lies outside the sRGB gamut; shown desaturated (linear white " +
                              format_number(color.white_added) + " added) and scaled to full brightness");
      }
      const std::optional<Band> band = band_of(nm);
      if (band) {
        const BandRange& range = course_bands()[static_cast<std::size_t>(*band)];
        value.notes.push_back("wavelength " + format_number(nm) + " nm is in the course's " + std::string(range.name) +
                              " band (" + format_number(range.min_nm) + "-" + format_number(range.max_nm) + " nm)");
      } else {
        value.notes.push_back("wavelength " + format_number(nm) + " nm is outside the course's " +
                              format_number(course_min_nm) + "-" + format_number(course_max_nm) + " nm range");
      }
      return value;
    }
  }
  return make_error("unknown space");
}

// Brings a colour into the sRGB gamut for the RGB-based spaces.
Rgb fit_gamut(const Rgb& rgb, std::vector<std::string>& notes) {
  glm::dvec3 linear = srgb_to_linear(glm::dvec3(rgb.r, rgb.g, rgb.b));
  const double lowest = std::min({linear.x, linear.y, linear.z});
  const double highest = std::max({linear.x, linear.y, linear.z});
  if (lowest < -gamut_slack || highest > 1.0 + gamut_slack) {
    std::string what;
    if (lowest < 0.0) {
      linear += glm::dvec3(-lowest);
      what = "desaturated (linear white " + format_number(-lowest) + " added)";
    }
    const double top = std::max({linear.x, linear.y, linear.z});
    if (top > 1.0) {
      linear /= top;
      if (!what.empty()) what += " and ";
      what += "scaled down by " + format_number(top);
    }
    notes.push_back("the colour lies outside the sRGB gamut; " + what + " for the RGB-based spaces");
  }
  linear = glm::clamp(linear, glm::dvec3(0.0), glm::dvec3(1.0));
  // Colours that were inside the gamut keep their exact RGB, untouched by the
  // decode and encode above.
  if (lowest >= -gamut_slack && highest <= 1.0 + gamut_slack) {
    return {std::clamp(rgb.r, 0.0, 1.0), std::clamp(rgb.g, 0.0, 1.0), std::clamp(rgb.b, 0.0, 1.0)};
  }
  const glm::dvec3 encoded = linear_to_srgb(linear);
  return {encoded.x, encoded.y, encoded.z};
}

}  // namespace

std::span<const Space> all_spaces() { return spaces; }

std::string_view space_name(Space space) { return names[static_cast<std::size_t>(space)]; }

std::optional<Space> space_from_name(std::string_view name) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return spaces[i];
  }
  return std::nullopt;
}

std::string space_list() {
  std::string out;
  for (std::string_view name : names) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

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
  if (space == Space::xyz) {
    const Xyz xyz = rgb_to_xyz(rgb);
    out.text = join<3>("xyz", {xyz.x, xyz.y, xyz.z});
    return out;
  }
  if (space == Space::lab) {
    const Lab lab = xyz_to_lab(rgb_to_xyz(rgb));
    out.text = join<3>("lab", {lab.l, lab.a, lab.b});
    return out;
  }
  if (space == Space::wavelength) {
    return make_error("wavelength is an input space only: a colour has no single wavelength");
  }
  const Rgb fitted = fit_gamut(rgb, out.notes);
  switch (space) {
    case Space::rgb: out.text = join<3>("rgb", {fitted.r, fitted.g, fitted.b}); break;
    case Space::cmy: {
      const Cmy cmy = rgb_to_cmy(fitted);
      out.text = join<3>("cmy", {cmy.c, cmy.m, cmy.y});
      break;
    }
    case Space::cmyk: {
      const Cmyk cmyk = rgb_to_cmyk(fitted);
      out.text = join<4>("cmyk", {cmyk.c, cmyk.m, cmyk.y, cmyk.k});
      break;
    }
    case Space::rgb8:
    case Space::rgb15:
    case Space::rgb16: {
      const std::uint32_t max = space == Space::rgb8 ? max_8bit : space == Space::rgb15 ? max_15bit : max_16bit;
      const IntegerRgb v = to_integer(fitted, max);
      out.text = join<3>(space_name(space), {double(v.r), double(v.g), double(v.b)});
      break;
    }
    case Space::hsv: {
      const Hsv hsv = rgb_to_hsv(fitted);
      out.text = join<3>("hsv", {hsv.h, hsv.s, hsv.v});
      break;
    }
    case Space::hsl: {
      const Hsl hsl = rgb_to_hsl(fitted);
      out.text = join<3>("hsl", {hsl.h, hsl.s, hsl.l});
      break;
    }
    case Space::hex: out.text = "hex:" + to_hex(fitted); break;
    case Space::srgb_linear: {
      const glm::dvec3 linear = srgb_to_linear(glm::dvec3(fitted.r, fitted.g, fitted.b));
      out.text = join<3>("srgb-linear", {linear.x, linear.y, linear.z});
      break;
    }
    default: break;
  }
  return out;
}

std::string format_number(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6f", value);
  std::string text(buffer);
  text.erase(text.find_last_not_of('0') + 1);
  if (text.back() == '.') text.pop_back();
  if (text == "-0") text = "0";
  return text;
}

}  // namespace glint::color
