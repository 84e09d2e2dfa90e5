#pragma once
// Visible wavelengths: the CIE 1931 2-degree colour-matching functions as
// tabulated by the CIE (5 nm steps, 380-780 nm), the colour a wavelength
// shows on an sRGB display, and the course's seven named bands in 400-700 nm.

#include <optional>
#include <span>
#include <string_view>

#include <glm/vec3.hpp>

#include <glint/color/cie.h>
#include <glint/color/models.h>
#include <glint/core/result.h>

namespace glint::color {

inline constexpr double visible_min_nm = 380.0;  // the CIE table's range
inline constexpr double visible_max_nm = 780.0;
inline constexpr double course_min_nm = 400.0;  // the course's visible range
inline constexpr double course_max_nm = 700.0;

// One row of the CIE table: x-bar, y-bar and z-bar at a wavelength.
struct CmfSample {
  double nm;
  double x, y, z;
};

// The 81 rows of CIE 015:2004 Table T.4, 380 to 780 nm in 5 nm steps.
std::span<const CmfSample> cie1931_table();

// The colour-matching functions at any wavelength in 380..780 nm, linearly
// interpolated between the table's rows (zero outside that range): the XYZ
// of one unit of radiant power at that wavelength (y-bar peaks at 1 at 555 nm).
Xyz cie1931_cmf(double nm);

// What an sRGB display can show of a wavelength. Every pure spectral colour
// lies outside the sRGB gamut, so the exact colour (XYZ -> linear sRGB) has a
// negative component; it is desaturated by adding the least white (equal
// linear R, G, B) that makes every component non-negative, then scaled so its
// largest component is 1 (full brightness). `out_of_gamut` and `white_added`
// report what was done.
struct SpectralColor {
  double nm = 0;
  Xyz xyz;                    // the exact tristimulus values, cie1931_cmf(nm)
  glm::dvec3 exact_linear{};  // xyz in linear sRGB, before gamut mapping
  glm::dvec3 linear{};        // the displayable colour, linear light, max component 1
  Rgb rgb;                    // the same, sRGB-encoded (the course's RGB)
  bool out_of_gamut = false;
  double white_added = 0;  // linear white added before scaling, relative to exact_linear
};

// Fails outside 380..780 nm.
glint::Result<SpectralColor> wavelength_to_color(double nm);

// The course's seven bands of its 400-700 nm range, from short to long
// wavelengths. The course names them; the boundaries are the usual textbook ones.
enum class Band { violet, indigo, blue, green, yellow, orange, red };

struct BandRange {
  Band band;
  std::string_view name;
  double min_nm;  // inclusive
  double max_nm;  // exclusive, except red, which includes 700 nm
};

std::span<const BandRange> course_bands();
// The band a wavelength falls in; none outside 400..700 nm.
std::optional<Band> band_of(double nm);
std::string_view band_name(Band band);

}  // namespace glint::color
