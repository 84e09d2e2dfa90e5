#pragma once
// Labels in pictures: a built-in 5 x 7 pixel font (glint's own glyphs) for
// the letters A-Z (lower case drawn as upper case), digits, space, '-', '.'
// and '/', scaled by whole pixels.

#include <cstddef>
#include <string>
#include <string_view>

#include <glm/vec3.hpp>

#include <glint/core/image.h>

namespace glint {

struct TextStyle {
  glm::vec3 color{1, 1, 1};   // sRGB in 0..1
  int scale = 2;              // each font pixel becomes scale x scale image pixels
  bool outline = true;        // a one-pixel dark outline, legible on any background
};

// Width and height in image pixels of `text` drawn at `style.scale`.
int text_width(std::string_view text, const TextStyle& style);
int text_height(const TextStyle& style);

// Draws `text` centred on (x, y) (image pixels, row 0 at the top) into an RGB
// or RGBA image; characters without a glyph are drawn as spaces.
void draw_text(Image8& image, int x, int y, std::string_view text, const TextStyle& style);

// Input text as it may appear in a message: in double quotes, with quotes,
// backslashes and control characters escaped (\n, \t, \u001b, ...), and cut
// after `max_chars` characters (at a UTF-8 boundary) with "..." and the full
// length in bytes, so that a hostile 60 MB string gives a short, one-line message.
std::string quoted_excerpt(std::string_view text, std::size_t max_chars = 80);

}  // namespace glint
