#include <glint/color/conversion.h>

#include <algorithm>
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

constexpr std::array<Component, 3> unit_rgb{{{"R", 0, 1}, {"G", 0, 1}, {"B", 0, 1}}};
constexpr std::array<Component, 3> unit_cmy{{{"C", 0, 1}, {"M", 0, 1}, {"Y", 0, 1}}};
constexpr std::array<Component, 4> unit_cmyk{{{"C", 0, 1}, {"M", 0, 1}, {"Y", 0, 1}, {"K", 0, 1}}};
constexpr std::array<Component, 3> rgb8{{{"R", 0, max_8bit}, {"G", 0, max_8bit}, {"B", 0, max_8bit}}};
constexpr std::array<Component, 3> rgb15{{{"R", 0, max_15bit}, {"G", 0, max_15bit}, {"B", 0, max_15bit}}};
constexpr std::array<Component, 3> rgb16{{{"R", 0, max_16bit}, {"G", 0, max_16bit}, {"B", 0, max_16bit}}};
constexpr std::array<Component, 3> hsv{{{"H", 0, 360}, {"S", 0, 1}, {"V", 0, 1}}};
constexpr std::array<Component, 3> hsl{{{"H", 0, 360}, {"S", 0, 1}, {"L", 0, 1}}};
constexpr std::array<Component, 3> xyz{{{"X", 0, 2}, {"Y", 0, 2}, {"Z", 0, 2}}};
constexpr std::array<Component, 3> lab{{{"L", 0, 100}, {"a", -200, 200}, {"b", -200, 200}}};
constexpr std::array<Component, 1> wavelength{{{"nm", visible_min_nm, visible_max_nm}}};

std::uint32_t integer_max(Space space) {
  return space == Space::rgb8 ? max_8bit : space == Space::rgb15 ? max_15bit : max_16bit;
}

std::string joined(std::span<const double> values) {
  std::string out;
  for (double value : values) {
    if (!out.empty()) out += ',';
    out += format_number(value);
  }
  return out;
}

Status check_components(Space space, std::span<const double> values) {
  const std::span<const Component> expected = space_components(space);
  if (values.size() != expected.size()) {
    std::string names_text;
    for (const Component& c : expected) names_text += (names_text.empty() ? "" : ",") + std::string(c.name);
    return make_error("expected " + std::to_string(expected.size()) +
                      (expected.size() == 1 ? " component (" : " components (") + names_text + "), got " +
                      std::to_string(values.size()));
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    const Component& c = expected[i];
    const std::string label(c.name);
    const double value = values[i];
    const std::string range = format_number(c.min) + ".." + format_number(c.max);
    if (!std::isfinite(value)) return make_error(label + " = " + format_number(value) + " is not a number");
    if (has_integer_components(space) && value != std::floor(value))
      return make_error(label + " = " + format_number(value) + " is not a whole number; expected an integer " + range);
    if (value < c.min || value > c.max)
      return make_error(label + " = " + format_number(value) + " is out of range; expected " + range);
  }
  return {};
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

std::span<const Component> space_components(Space space) {
  switch (space) {
    case Space::rgb:
    case Space::srgb_linear: return unit_rgb;
    case Space::cmy: return unit_cmy;
    case Space::cmyk: return unit_cmyk;
    case Space::rgb8: return rgb8;
    case Space::rgb15: return rgb15;
    case Space::rgb16: return rgb16;
    case Space::hsv: return hsv;
    case Space::hsl: return hsl;
    case Space::xyz: return xyz;
    case Space::lab: return lab;
    case Space::wavelength: return wavelength;
    case Space::hex: break;
  }
  return {};
}

bool has_integer_components(Space space) {
  return space == Space::rgb8 || space == Space::rgb15 || space == Space::rgb16;
}

Result<ColorValue> color_from_components(Space space, std::span<const double> v) {
  if (space == Space::hex) return make_error("hex is text (#rrggbb); give its numbers as rgb8");
  GLINT_TRY(check_components(space, v));
  ColorValue value;
  value.space = space;
  switch (space) {
    case Space::rgb: value.rgb = {v[0], v[1], v[2]}; break;
    case Space::srgb_linear: {
      const glm::dvec3 encoded = linear_to_srgb(glm::dvec3(v[0], v[1], v[2]));
      value.rgb = {encoded.x, encoded.y, encoded.z};
      break;
    }
    case Space::cmy: value.rgb = cmy_to_rgb({v[0], v[1], v[2]}); break;
    case Space::cmyk: {
      const RgbFromCmyk converted = cmyk_to_rgb({v[0], v[1], v[2], v[3]});
      value.rgb = converted.rgb;
      if (!converted.legal)
        value.notes.push_back("cmyk:" + joined(v) +
                              " is not a legal colour (C, M or Y plus K exceeds 1); saturated at 1");
      break;
    }
    case Space::rgb8:
    case Space::rgb15:
    case Space::rgb16:
      value.rgb = to_unit(IntegerRgb{static_cast<std::uint32_t>(v[0]), static_cast<std::uint32_t>(v[1]),
                                     static_cast<std::uint32_t>(v[2])},
                          integer_max(space));
      break;
    case Space::hsv: value.rgb = hsv_to_rgb({v[0], v[1], v[2]}); break;
    case Space::hsl: value.rgb = hsl_to_rgb({v[0], v[1], v[2]}); break;
    case Space::xyz: value.rgb = xyz_to_rgb({v[0], v[1], v[2]}); break;
    case Space::lab: {
      // Not every L*a*b* triple is a colour: the XYZ it stands for must be
      // light that exists (no negative component) and fit the xyz range.
      const Xyz from_lab = lab_to_xyz({v[0], v[1], v[2]});
      if (std::min({from_lab.x, from_lab.y, from_lab.z}) < -gamut_slack ||
          std::max({from_lab.x, from_lab.y, from_lab.z}) > 2.0) {
        return make_error("L*a*b* " + joined(v) + " is not a colour: its XYZ (" + format_number(from_lab.x) + "," +
                          format_number(from_lab.y) + "," + format_number(from_lab.z) + ") falls outside 0..2");
      }
      value.rgb = xyz_to_rgb(from_lab);
      break;
    }
    case Space::wavelength: {
      const double nm = v[0];
      const SpectralColor color = *wavelength_to_color(nm);
      value.rgb = color.rgb;
      if (color.out_of_gamut) {
        value.notes.push_back("wavelength " + format_number(nm) +
                              " nm lies outside the sRGB gamut; shown desaturated (linear white " +
                              format_number(color.white_added) + " added) and scaled to full brightness");
      }
      if (const std::optional<Band> band = band_of(nm)) {
        const BandRange& range = course_bands()[static_cast<std::size_t>(*band)];
        value.notes.push_back("wavelength " + format_number(nm) + " nm is in the course's " + std::string(range.name) +
                              " band (" + format_number(range.min_nm) + "-" + format_number(range.max_nm) + " nm)");
      } else {
        value.notes.push_back("wavelength " + format_number(nm) + " nm is outside the course's " +
                              format_number(course_min_nm) + "-" + format_number(course_max_nm) + " nm range");
      }
      break;
    }
    case Space::hex: break;
  }
  return value;
}

Rgb fit_srgb_gamut(const Rgb& rgb, std::vector<std::string>* notes) {
  glm::dvec3 linear = srgb_to_linear(glm::dvec3(rgb.r, rgb.g, rgb.b));
  const double lowest = std::min({linear.x, linear.y, linear.z});
  const double highest = std::max({linear.x, linear.y, linear.z});
  // Colours inside the gamut keep their exact RGB, untouched by a decode and encode.
  if (lowest >= -gamut_slack && highest <= 1.0 + gamut_slack)
    return {std::clamp(rgb.r, 0.0, 1.0), std::clamp(rgb.g, 0.0, 1.0), std::clamp(rgb.b, 0.0, 1.0)};
  std::string what;
  if (lowest < 0.0) {
    linear += glm::dvec3(-lowest);
    if (notes) what = "desaturated (linear white " + format_number(-lowest) + " added)";
  }
  const double top = std::max({linear.x, linear.y, linear.z});
  if (top > 1.0) {
    linear /= top;
    if (notes) what += (what.empty() ? "" : " and ") + ("scaled down by " + format_number(top));
  }
  if (notes) notes->push_back("the colour lies outside the sRGB gamut; " + what + " for the RGB-based spaces");
  const glm::dvec3 encoded = linear_to_srgb(glm::clamp(linear, glm::dvec3(0.0), glm::dvec3(1.0)));
  return {encoded.x, encoded.y, encoded.z};
}

Result<Components> color_to_components(const Rgb& rgb, Space space, std::vector<std::string>* notes) {
  Components out;
  auto put = [&out](std::initializer_list<double> values) {
    std::copy(values.begin(), values.end(), out.values.begin());
    out.count = values.size();
  };
  switch (space) {
    case Space::xyz: {
      const Xyz x = rgb_to_xyz(rgb);
      put({x.x, x.y, x.z});
      return out;
    }
    case Space::lab: {
      const Lab l = xyz_to_lab(rgb_to_xyz(rgb));
      put({l.l, l.a, l.b});
      return out;
    }
    case Space::wavelength: return make_error("wavelength is an input space only: a colour has no single wavelength");
    case Space::hex: return make_error("hex is text (#rrggbb); its numbers are rgb8");
    default: break;
  }
  const Rgb fitted = fit_srgb_gamut(rgb, notes);
  switch (space) {
    case Space::rgb: put({fitted.r, fitted.g, fitted.b}); break;
    case Space::cmy: {
      const Cmy c = rgb_to_cmy(fitted);
      put({c.c, c.m, c.y});
      break;
    }
    case Space::cmyk: {
      const Cmyk c = rgb_to_cmyk(fitted);
      put({c.c, c.m, c.y, c.k});
      break;
    }
    case Space::rgb8:
    case Space::rgb15:
    case Space::rgb16: {
      const IntegerRgb v = to_integer(fitted, integer_max(space));
      put({double(v.r), double(v.g), double(v.b)});
      break;
    }
    case Space::hsv: {
      const Hsv h = rgb_to_hsv(fitted);
      put({h.h, h.s, h.v});
      break;
    }
    case Space::hsl: {
      const Hsl h = rgb_to_hsl(fitted);
      put({h.h, h.s, h.l});
      break;
    }
    case Space::srgb_linear: {
      const glm::dvec3 linear = srgb_to_linear(glm::dvec3(fitted.r, fitted.g, fitted.b));
      put({linear.x, linear.y, linear.z});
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
