#pragma once
// Text in pictures and in messages. Labels: a built-in 5 x 7 pixel font
// (glint's own glyphs) for the letters A-Z (lower case drawn as upper case),
// digits, space, '-', '.' and '/', scaled by whole pixels. Messages: user
// input quoted safely, and the two small grammars every command shares
// (WIDTHxHEIGHT sizes, file-name extensions).

#include <cstddef>
#include <string>
#include <string_view>

#include <glm/vec3.hpp>

#include <glint/core/image.h>
#include <glint/core/result.h>

namespace glint {

struct TextStyle {
  glm::vec3 color{1, 1, 1};  // sRGB in 0..1
  int scale = 2;             // each font pixel becomes scale x scale image pixels
  bool outline = true;       // a one-pixel dark outline, legible on any background
};

// Width and height in image pixels of `text` drawn at `style.scale`.
int text_width(std::string_view text, const TextStyle& style);
int text_height(const TextStyle& style);

// Draws `text` centred on (x, y) (image pixels, row 0 at the top) into an RGB
// or RGBA image; characters without a glyph are drawn as spaces.
void draw_text(Image8& image, int x, int y, std::string_view text, const TextStyle& style);

// `text` fit to quote in a one-line message: control characters, DEL and
// bytes that are not UTF-8 become \xNN (so input cannot end the line, forge
// another "glint:" line or send escape sequences to a terminal), and past
// `max_chars` characters it is cut, ending in "...".
std::string quoted_excerpt(std::string_view text, std::size_t max_chars = 80);

// The same in double quotes, as scene files write their strings.
inline std::string double_quoted_excerpt(std::string_view text, std::size_t max_chars = 80) {
  return '"' + quoted_excerpt(text, max_chars) + '"';
}

// `text` without a leading UTF-8 byte-order mark (EF BB BF).
std::string_view without_utf8_bom(std::string_view text);

// The extension of a file name's last component, in lower case and with its
// dot (".obj"), or "" when it has none ("model", ".hidden").
std::string file_extension(std::string_view path);

// An error whose place is an option's camel-case key ("widePrecision") placed
// at the command-line flag instead ("--wide-precision"), as the CLI and the
// server name options; an error without a place keeps none.
Error with_flag_place(Error error);

struct ImageSize {
  int width = 0, height = 0;
};

// Parses WIDTHxHEIGHT ("640x480" or "640X480": decimal digits only, no sign,
// leading zeros allowed) with each side in 1 .. max_side. The error says which rule
// the text breaks, with the text quoted.
Result<ImageSize> parse_image_size(std::string_view text, int max_side);

}  // namespace glint
