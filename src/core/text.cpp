#include <glint/core/text.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>

namespace glint {
namespace {

constexpr int glyph_width = 5, glyph_height = 7, advance = 6;

// Rows top to bottom; bit 4 is the leftmost column.
using Glyph = std::array<std::uint8_t, glyph_height>;

const Glyph* glyph_for(char c) {
  static const Glyph letters[26] = {
      {0x0E, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}, {0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E},
      {0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E}, {0x1E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x1E},
      {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F}, {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10},
      {0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F}, {0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11},
      {0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E}, {0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C},
      {0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11}, {0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F},
      {0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11}, {0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11},
      {0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}, {0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10},
      {0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D}, {0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11},
      {0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E}, {0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04},
      {0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}, {0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04},
      {0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A}, {0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11},
      {0x11, 0x11, 0x0A, 0x04, 0x04, 0x04, 0x04}, {0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F},
  };
  static const Glyph digits[10] = {
      {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}, {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E},
      {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}, {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E},
      {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}, {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E},
      {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}, {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08},
      {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}, {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C},
  };
  static const Glyph dash = {0, 0, 0, 0x1F, 0, 0, 0};
  static const Glyph dot = {0, 0, 0, 0, 0, 0x0C, 0x0C};
  static const Glyph slash = {0x01, 0x01, 0x02, 0x04, 0x08, 0x10, 0x10};
  if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  if (c >= 'A' && c <= 'Z') return &letters[c - 'A'];
  if (c >= '0' && c <= '9') return &digits[c - '0'];
  if (c == '-') return &dash;
  if (c == '.') return &dot;
  if (c == '/') return &slash;
  return nullptr;
}

void fill(Image8& image, int x0, int y0, int size, const std::uint8_t* rgb) {
  for (int y = std::max(0, y0); y < std::min(image.height, y0 + size); ++y)
    for (int x = std::max(0, x0); x < std::min(image.width, x0 + size); ++x)
      for (int c = 0; c < 3; ++c) image.pixel(x, y)[c] = rgb[c];
}

// The length of the UTF-8 sequence starting at text[i] when it is well
// formed (shortest form, no surrogate, at most U+10FFFF) and not a C1
// control, else 0.
std::size_t utf8_length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  const std::size_t length = lead >= 0xF0 ? 4 : lead >= 0xE0 ? 3 : 2;
  if (lead < 0xC2 || lead > 0xF4 || i + length > text.size()) return 0;
  for (std::size_t k = 1; k < length; ++k)
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
  const unsigned char second = byte(i + 1);
  if (lead == 0xC2 && second < 0xA0) return 0;   // U+0080..U+009F, the C1 controls
  if (lead == 0xE0 && second < 0xA0) return 0;   // overlong
  if (lead == 0xED && second >= 0xA0) return 0;  // surrogates
  if (lead == 0xF0 && second < 0x90) return 0;   // overlong
  if (lead == 0xF4 && second >= 0x90) return 0;  // past U+10FFFF
  return length;
}

}  // namespace

std::string quoted_excerpt(std::string_view text, std::size_t max_chars) {
  std::string out;
  std::size_t chars = 0;
  for (std::size_t i = 0; i < text.size(); ++chars) {
    if (chars == max_chars) return out + "...";
    const auto byte = static_cast<unsigned char>(text[i]);
    if (byte >= 0x20 && byte < 0x7F) {
      out += text[i++];
    } else if (const std::size_t length = byte >= 0x80 ? utf8_length(text, i) : 0) {
      out.append(text.substr(i, length));
      i += length;
    } else {
      static constexpr char hex[] = "0123456789ABCDEF";
      out += "\\x";
      out += hex[byte >> 4];
      out += hex[byte & 0xF];
      ++i;
    }
  }
  return out;
}

std::string_view without_utf8_bom(std::string_view text) {
  return text.starts_with("\xEF\xBB\xBF") ? text.substr(3) : text;
}

std::string file_extension(std::string_view path) {
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return extension;
}

Result<ImageSize> parse_image_size(std::string_view text, int max_side) {
  const std::size_t x = text.find_first_of("xX");
  const auto digits_only = [](std::string_view part) {
    return !part.empty() && std::all_of(part.begin(), part.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  if (x == std::string_view::npos || !digits_only(text.substr(0, x)) || !digits_only(text.substr(x + 1)))
    return make_error("expected WIDTHxHEIGHT such as 640x480, got \"" + quoted_excerpt(text, 40) + "\"");
  // Sides are read saturating at max_side + 1, so any number of digits is safe.
  const auto side = [&](std::string_view part) {
    long long value = 0;
    for (const char c : part) value = std::min<long long>(value * 10 + (c - '0'), max_side + 1LL);
    return static_cast<int>(value);
  };
  const ImageSize size{side(text.substr(0, x)), side(text.substr(x + 1))};
  const std::string shown = quoted_excerpt(text, 40);
  if (size.width < 1 || size.height < 1)
    return make_error(shown + " has a side of 0 pixels; each side must be 1 or more");
  if (size.width > max_side || size.height > max_side)
    return make_error(shown + " is over the limit of " + std::to_string(max_side) + " pixels per side");
  return size;
}

int text_width(std::string_view text, const TextStyle& style) {
  return text.empty() ? 0 : (int(text.size()) * advance - 1) * style.scale;
}

int text_height(const TextStyle& style) { return glyph_height * style.scale; }

void draw_text(Image8& image, int x, int y, std::string_view text, const TextStyle& style) {
  const int left = x - text_width(text, style) / 2;
  const int top = y - text_height(style) / 2;
  const std::uint8_t color[3] = {to_unorm8(style.color.r), to_unorm8(style.color.g), to_unorm8(style.color.b)};
  const std::uint8_t dark[3] = {0, 0, 0};
  const int s = style.scale;
  // Outline first (every lit font pixel, grown by one image pixel), then the glyphs.
  for (int pass = style.outline ? 0 : 1; pass < 2; ++pass) {
    for (std::size_t i = 0; i < text.size(); ++i) {
      const Glyph* glyph = glyph_for(text[i]);
      if (glyph == nullptr) continue;
      const int gx = left + int(i) * advance * s;
      for (int row = 0; row < glyph_height; ++row) {
        for (int col = 0; col < glyph_width; ++col) {
          if (((*glyph)[std::size_t(row)] >> (glyph_width - 1 - col) & 1) == 0) continue;
          const int px = gx + col * s, py = top + row * s;
          if (pass == 0)
            fill(image, px - 1, py - 1, s + 2, dark);
          else
            fill(image, px, py, s, color);
        }
      }
    }
  }
}

Error with_flag_place(Error error) {
  std::string flag;
  for (char c : error.where) {
    if (c >= 'A' && c <= 'Z') flag += '-', c = static_cast<char>(c - 'A' + 'a');
    flag += c;
  }
  if (!flag.empty()) error.where = "--" + flag;
  return error;
}

}  // namespace glint
