#pragma once
// Colours as numbers in any of the course's spaces, converted as `glint
// color` converts them: into the course's RGB (sRGB-encoded), the meeting
// point of every space, and out of it, with a colour outside the sRGB gamut
// fitted into it for the RGB-based spaces. notation.h writes and reads the
// same numbers as text (SPACE:COMPONENTS); glint.color.convert applies them
// to arrays.
//
// The meeting point is kept unclamped so that XYZ and L*a*b* values outside
// the sRGB gamut survive between themselves.

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glint/color/models.h>
#include <glint/core/result.h>

namespace glint::color {

enum class Space { rgb, cmy, cmyk, rgb8, rgb15, rgb16, hsv, hsl, hex, xyz, lab, srgb_linear, wavelength };

// Every space, in the order `glint color --all` prints them (wavelength last;
// it is input only).
std::span<const Space> all_spaces();
std::string_view space_name(Space space);  // "rgb", ..., "srgb-linear", "wavelength"
std::optional<Space> space_from_name(std::string_view name);
// "rgb, cmy, ..." for error messages.
std::string space_list();

// One number of a colour: its name in messages and its accepted range.
struct Component {
  std::string_view name;
  double min, max;
};

// A colour's numbers in `space`, in order; empty for hex, which is text only.
//   rgb, cmy, srgb-linear  R,G,B / C,M,Y      each 0..1
//   cmyk                   C,M,Y,K            each 0..1 (C+K etc. above 1 saturates, with a note)
//   rgb8, rgb15, rgb16     whole numbers      0..255, 0..32767, 0..65535
//   hsv, hsl               H,S,V / H,S,L      H 0..360 degrees, the others 0..1
//   xyz                    X,Y,Z              each 0..2 (D65 white is 0.950456,1,1.089058)
//   lab                    L,a,b              L 0..100, a and b -200..200
//   wavelength             nm                 380..780 (shown as sRGB can, with a note)
std::span<const Component> space_components(Space space);
// rgb8, rgb15 and rgb16 take whole numbers only.
bool has_integer_components(Space space);

struct ColorValue {
  Space space = Space::rgb;
  Rgb rgb;                         // the common meeting point; may lie outside [0, 1]
  std::vector<std::string> notes;  // what was adjusted, e.g. an illegal CMYK saturated
};

// Reads a colour given as its numbers in `space`, each checked against its
// range. An error names the component and says what was expected
// ("R = 1.5 is out of range; expected 0..1"); hex has no numbers.
Result<ColorValue> color_from_components(Space space, std::span<const double> components);

// A colour's numbers in one space (the first space_components(space).size()).
struct Components {
  std::array<double, 4> values{};
  std::size_t count = 0;

  [[nodiscard]] std::span<const double> view() const { return {values.data(), count}; }
};

// Writes `rgb` (the meeting point) as numbers in `space`. RGB-based spaces
// need a colour inside the sRGB gamut: one outside it is desaturated (white
// added, in linear light) and, if still too bright, scaled down until it
// fits, with a note added to `notes` when given; xyz and lab are written
// as they are. Integer spaces give whole numbers. Fails for wavelength,
// which is input only, and for hex, which is text (notation.h).
Result<Components> color_to_components(const Rgb& rgb, Space space, std::vector<std::string>* notes = nullptr);

// `rgb` brought into the sRGB gamut as color_to_components brings it (the
// RGB-based spaces' starting point), with the same note.
Rgb fit_srgb_gamut(const Rgb& rgb, std::vector<std::string>* notes = nullptr);

// A number with at most 6 decimals and no trailing zeros ("0.1", "12", "-3.25"):
// how `glint color` prints every component.
std::string format_number(double value);

}  // namespace glint::color
