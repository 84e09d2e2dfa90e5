#pragma once
// Colouring escape-time fields into images, and zoom sequences.
//
// Coloring modes:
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
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include <glint/color/palette.h>
#include <glint/core/image.h>
#include <glint/escape/escape_time.h>

namespace glint::escape {

enum class Coloring { bands, smooth, equalised };

struct ColorParams {
  Coloring mode = Coloring::bands;
  double cycle = 0;               // bands and smooth: iterations per trip through the palette (0: its size)
  bool distance_shading = false;  // needs the field's distance values
  glm::vec3 interior{0.0f};       // linear RGB
};

// 8- or 16-bit sRGB images (3 channels), row 0 at the top. smooth mode and
// equalisation of mu need field.smooth; distance shading needs field.distance.
Result<Image8> color_field8(const EscapeField& field, const color::Palette& palette, const ColorParams& params);
Result<Image16> color_field16(const EscapeField& field, const color::Palette& palette, const ColorParams& params);

// The zoom of frame `index` of `frames` (0-based), evenly spaced in log zoom
// from `zoom` (frame 0) out to 1, the whole set (frame frames - 1); with
// zoom_in, the other way round. Decimal string, as a View takes it.
std::string frame_zoom(double log10_zoom, int index, int frames, bool zoom_in);

// "out.png" -> "out-0007.png" (digits enough for `frames`).
std::string frame_path(const std::string& path, int index, int frames);

}  // namespace glint::escape
