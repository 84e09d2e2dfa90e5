#pragma once
// Colouring escape-time fields into images, and zoom sequences.
//
// Coloring modes:
//   range     the default: the smooth count mu (the count where a field has
//             no smooth values) placed on the view's own range of escaped
//             values, palette sampled once (never wrapping, so no seams) at
//             t = ln(1 + (mu - low)/k) / ln(1 + (high - low)/k): low the
//             least escaped value, high the 99.9th percentile (t is 1
//             above it), k the knee that puts the median at
//             range_median_position. The logarithm gives the far exterior,
//             where mu grows slowly, as much of the palette as the filaments
//             near the set, where it leaps by thousands between neighbouring
//             pixels at depth (a fixed cycle turns those leaps into noise);
//             the knee keeps the same contrast at every depth, from the whole
//             set at 256 iterations to 1e1086 at 600,000;
//   bands     the course's: palette[count mod palette size] (with a cycle of
//             C iterations: palette[floor((count mod C) / C * size)]);
//   smooth    the continuous count mu = n + 1 - log_d(log2 |z_n|) (taken at
//             |z_n| > 2^16), palette sampled at (mu mod C) / C, no bands;
//   equalised histogram equalisation: t = the share of escaped pixels whose
//             count (or mu) is at most this pixel's, palette sampled at t, so
//             every colour covers about the same area.
// Distance shading darkens the exterior within a few pixels of the set by
// tanh(distance / 2 pixels), outlining filaments. Interior pixels (never
// escaped) get the interior colour.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include <glint/color/palette.h>
#include <glint/core/image.h>
#include <glint/escape/escape_time.h>

namespace glint::escape {

enum class Coloring { range, bands, smooth, equalised };

// The escaped values (mu, or counts without smooth values) that range mode
// spreads over the palette.
struct ValueRange {
  double low = 0;   // the least
  double high = 0;  // the 99.9th percentile
  double knee = 0;  // k in the position ln(1 + (v - low)/k) / ln(1 + (high - low)/k); 0: (v - low)/(high - low)
};

// Where range mode puts the view's median escaped value on the palette.
inline constexpr double range_median_position = 0.35;

// The view's range of `field`: none when no pixel escaped.
std::optional<ValueRange> escaped_range(const EscapeField& field);

// The escaped values (mu, or counts without smooth values) of `field`,
// sorted: what equalised mode ranks each pixel's value against.
std::vector<double> escaped_values(const EscapeField& field);

struct ColorParams {
  Coloring mode = Coloring::range;
  // range mode: the range to place values on; unset, the field's own
  // (escaped_range). Tiles of one view coloured apart, or the frames of a
  // zoom meant to match, take one range set here.
  std::optional<ValueRange> range;
  // equalised mode: the sorted escaped values to rank against; unset, the
  // field's own (escaped_values). Tiles coloured before the whole view is
  // known take a preview's.
  std::optional<std::vector<double>> equalised_values;
  double cycle = 0;               // bands and smooth: iterations per trip through the palette (0: its size)
  bool distance_shading = false;  // needs the field's distance values
  glm::vec3 interior{0.0f};       // linear RGB
};

// The mode that a front end's choices select, the same for `glint
// mandelbrot`'s flags (--bands, --smooth, --equalize, --cycle),
// glint.colorize's keywords and the server's query: equalise wins over
// smooth (it equalises mu), bands combines with neither, a cycle given
// without a mode is smooth cycling, and no choice at all is range.
Result<Coloring> choose_coloring(bool bands, bool smooth, bool equalize, double cycle);

// 8- or 16-bit sRGB images (3 channels), row 0 at the top. smooth mode and
// equalisation of mu need field.smooth (range mode reads it where present);
// distance shading needs field.distance.
Result<Image8> color_field8(const EscapeField& field, const color::Palette& palette, const ColorParams& params);
Result<Image16> color_field16(const EscapeField& field, const color::Palette& palette, const ColorParams& params);

// The zoom of frame `index` of `frames` (0-based), evenly spaced in log zoom
// from `zoom` (frame 0) out to 1, the whole set (frame frames - 1); with
// zoom_in, the other way round. Decimal string, as a View takes it.
std::string frame_zoom(double log10_zoom, int index, int frames, bool zoom_in);

// "out.png" -> "out-0007.png" (digits enough for `frames`).
std::string frame_path(const std::string& path, int index, int frames);

}  // namespace glint::escape
