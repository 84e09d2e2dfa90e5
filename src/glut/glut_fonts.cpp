// GLUT's fonts. Bitmap fonts are read from the X11 fonts GLUT was made from
// (Debian's xfonts-base and xfonts-75dpi, PCF format; found as
// <glint/glut/font_files.h> says) and drawn the way
// freeglut draws its tables: one glBitmap per character, a cell as wide as
// the advance and as tall as the font, the origin at the baseline. Stroke
// fonts are read from the Hershey fonts (below). Both are loaded on first use.
#include <GL/freeglut.h>

#include <zlib.h>

#include <array>
#include <cstdio>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include <glint/gl/context.h>
#include <glint/glut/font_files.h>

namespace glint::glut {
namespace {

struct Glyph {
  int left = 0, right = 0, advance = 0, ascent = 0, descent = 0;
  std::vector<std::uint8_t> pixels;  // (right - left) x (ascent + descent), row 0 at the top, 0 or 1
};

struct BitmapFont {
  int ascent = 0, descent = 0;
  std::map<int, Glyph> glyphs;  // by ISO 8859-1 code
};

struct FontFile {
  void* handle;
  const char* file;
  const char* glut_name;
};

const FontFile font_files[] = {
    {GLUT_BITMAP_8_BY_13, "8x13-ISO8859-1.pcf.gz", "GLUT_BITMAP_8_BY_13"},
    {GLUT_BITMAP_9_BY_15, "9x15-ISO8859-1.pcf.gz", "GLUT_BITMAP_9_BY_15"},
    {GLUT_BITMAP_TIMES_ROMAN_10, "timR10-ISO8859-1.pcf.gz", "GLUT_BITMAP_TIMES_ROMAN_10"},
    {GLUT_BITMAP_TIMES_ROMAN_24, "timR24-ISO8859-1.pcf.gz", "GLUT_BITMAP_TIMES_ROMAN_24"},
    {GLUT_BITMAP_HELVETICA_10, "helvR10-ISO8859-1.pcf.gz", "GLUT_BITMAP_HELVETICA_10"},
    {GLUT_BITMAP_HELVETICA_12, "helvR12-ISO8859-1.pcf.gz", "GLUT_BITMAP_HELVETICA_12"},
    {GLUT_BITMAP_HELVETICA_18, "helvR18-ISO8859-1.pcf.gz", "GLUT_BITMAP_HELVETICA_18"},
};

constexpr std::size_t max_font_file = std::size_t{1} << 24;

std::optional<std::vector<std::uint8_t>> read_gzip(const char* path) {
  gzFile file = gzopen(path, "rb");
  if (file == nullptr) return std::nullopt;
  std::vector<std::uint8_t> data;
  std::array<std::uint8_t, 65536> buffer;
  int n;
  while ((n = gzread(file, buffer.data(), unsigned(buffer.size()))) > 0) {
    data.insert(data.end(), buffer.begin(), buffer.begin() + n);
    if (data.size() > max_font_file) break;
  }
  gzclose(file);
  if (n < 0 || data.size() > max_font_file) return std::nullopt;
  return data;
}

// A bounds-checked reader of one PCF table, in the byte order its format says.
class Table {
 public:
  Table(const std::vector<std::uint8_t>& data, std::size_t offset) : data_(data), at_(offset) {
    format_ = std::uint32_t(u32(false));
    big_endian_ = (format_ & 4u) != 0;
  }
  [[nodiscard]] std::uint32_t format() const { return format_; }
  [[nodiscard]] bool ok() const { return ok_; }
  std::uint32_t u32(bool ordered = true) {
    if (!need(4)) return 0;
    const std::uint8_t* p = &data_[at_];
    at_ += 4;
    return ordered && big_endian_
               ? std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | p[3]
               : std::uint32_t(p[3]) << 24 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[1]) << 8 | p[0];
  }
  std::uint16_t u16() {
    if (!need(2)) return 0;
    const std::uint8_t* p = &data_[at_];
    at_ += 2;
    return big_endian_ ? std::uint16_t(p[0] << 8 | p[1]) : std::uint16_t(p[1] << 8 | p[0]);
  }
  std::uint8_t u8() {
    if (!need(1)) return 0;
    return data_[at_++];
  }
  void skip(std::size_t n) {
    if (need(n)) at_ += n;
  }
  [[nodiscard]] std::size_t position() const { return at_; }

 private:
  bool need(std::size_t n) {
    if (at_ + n > data_.size()) ok_ = false;
    return ok_;
  }
  const std::vector<std::uint8_t>& data_;
  std::size_t at_;
  std::uint32_t format_ = 0;
  bool big_endian_ = false;
  bool ok_ = true;
};

// Parses the metrics, bitmaps, encodings and accelerators of a PCF font.
std::optional<BitmapFont> parse_pcf(const std::vector<std::uint8_t>& data) {
  constexpr std::uint32_t accelerators = 1u << 1, metrics = 1u << 2, bitmaps = 1u << 3, encodings = 1u << 5;
  if (data.size() < 8 || data[0] != 1 || data[1] != 'f' || data[2] != 'c' || data[3] != 'p') return std::nullopt;
  Table header(data, 0);  // reads the magic as its "format"; the rest is little-endian
  const std::uint32_t count = header.u32(false);
  if (count > 64) return std::nullopt;
  std::map<std::uint32_t, std::size_t> offsets;
  for (std::uint32_t i = 0; i < count; ++i) {
    const std::uint32_t type = header.u32(false);
    header.u32(false);  // format, repeated at the table
    header.u32(false);  // size
    offsets[type] = header.u32(false);
  }
  if (!header.ok() || !offsets.count(metrics) || !offsets.count(bitmaps) || !offsets.count(encodings))
    return std::nullopt;

  BitmapFont font;
  std::vector<Glyph> glyphs;
  {
    Table t(data, offsets[metrics]);
    const bool compressed = (t.format() & 0x100u) != 0;
    const std::uint32_t n = compressed ? t.u16() : t.u32();
    if (n > 65536) return std::nullopt;
    for (std::uint32_t i = 0; i < n && t.ok(); ++i) {
      Glyph g;
      if (compressed) {
        g.left = int(t.u8()) - 0x80;
        g.right = int(t.u8()) - 0x80;
        g.advance = int(t.u8()) - 0x80;
        g.ascent = int(t.u8()) - 0x80;
        g.descent = int(t.u8()) - 0x80;
      } else {
        g.left = std::int16_t(t.u16());
        g.right = std::int16_t(t.u16());
        g.advance = std::int16_t(t.u16());
        g.ascent = std::int16_t(t.u16());
        g.descent = std::int16_t(t.u16());
        t.u16();
      }
      glyphs.push_back(g);
    }
    if (!t.ok()) return std::nullopt;
  }
  {
    Table t(data, offsets[bitmaps]);
    const std::uint32_t n = t.u32();
    if (n != glyphs.size()) return std::nullopt;
    std::vector<std::uint32_t> starts(n);
    for (auto& s : starts) s = t.u32();
    for (int i = 0; i < 4; ++i) t.u32();
    const std::size_t base = t.position();
    if (!t.ok()) return std::nullopt;
    const std::size_t pad = std::size_t{1} << (t.format() & 3u);
    const bool msb_bit_first = (t.format() & 8u) != 0;
    for (std::uint32_t i = 0; i < n; ++i) {
      Glyph& g = glyphs[i];
      const int width = g.right - g.left, height = g.ascent + g.descent;
      if (width < 0 || height < 0 || width > 256 || height > 256) return std::nullopt;
      const std::size_t row_bytes = (std::size_t(width) + 7) / 8;
      const std::size_t stride = (row_bytes + pad - 1) / pad * pad;
      if (base + starts[i] + stride * std::size_t(height) > data.size()) return std::nullopt;
      g.pixels.assign(std::size_t(width) * std::size_t(height), 0);
      for (int y = 0; y < height; ++y) {
        const std::uint8_t* row = &data[base + starts[i] + stride * std::size_t(y)];
        for (int x = 0; x < width; ++x) {
          const std::uint8_t byte = row[x / 8];
          const int bit = msb_bit_first ? 7 - x % 8 : x % 8;
          g.pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)] = std::uint8_t(byte >> bit & 1);
        }
      }
    }
  }
  {
    Table t(data, offsets[encodings]);
    const int min2 = t.u16(), max2 = t.u16(), min1 = t.u16(), max1 = t.u16();
    t.u16();  // default character
    if (max2 < min2 || max1 < min1 || max2 > 255) return std::nullopt;
    for (int b1 = min1; b1 <= max1; ++b1) {
      for (int b2 = min2; b2 <= max2; ++b2) {
        const std::uint16_t index = t.u16();
        if (b1 == 0 && index != 0xFFFF && index < glyphs.size()) font.glyphs[b2] = glyphs[index];
      }
    }
    if (!t.ok()) return std::nullopt;
  }
  if (offsets.count(accelerators)) {
    Table t(data, offsets[accelerators]);
    t.skip(8);
    font.ascent = int(t.u32());
    font.descent = int(t.u32());
    if (!t.ok() || font.ascent < 0 || font.descent < 0 || font.ascent > 256 || font.descent > 256) return std::nullopt;
  } else {
    for (const auto& [code, g] : font.glyphs) {
      font.ascent = std::max(font.ascent, g.ascent);
      font.descent = std::max(font.descent, g.descent);
    }
  }
  return font;
}

// The font for a GLUT handle, loaded once; nullptr (and one message) if unknown or unreadable.
const BitmapFont* bitmap_font(void* handle, const char* function) {
  static std::map<void*, std::unique_ptr<BitmapFont>> loaded;
  auto it = loaded.find(handle);
  if (it != loaded.end()) return it->second.get();
  for (const FontFile& f : font_files) {
    if (f.handle != handle) continue;
    std::unique_ptr<BitmapFont> font;
    const Result<std::string> path = find_font_file(f.file);
    if (!path) {
      gl::diagnostic(std::string(function) + "(" + f.glut_name + "): cannot find the font " + path.error().message() +
                     " (Debian packages xfonts-base and xfonts-75dpi); drawing no text");
    } else if (auto data = read_gzip(path->c_str())) {
      if (auto parsed = parse_pcf(*data)) font = std::make_unique<BitmapFont>(std::move(*parsed));
    }
    if (path && !font)
      gl::diagnostic(std::string(function) + "(" + f.glut_name + "): cannot read the font " + *path +
                     "; drawing no text");
    return (loaded[handle] = std::move(font)).get();
  }
  gl::diagnostic(std::string(function) + ": not a GLUT bitmap font");
  loaded[handle] = nullptr;
  return nullptr;
}

void draw_character(const BitmapFont& font, int character) {
  auto it = font.glyphs.find(character);
  if (it == font.glyphs.end()) return;
  const Glyph& g = it->second;
  // freeglut's cell: advance wide, font height tall, origin at (0, descent).
  const int width = std::max(g.advance, 0), height = font.ascent + font.descent;
  const std::size_t row_bytes = (std::size_t(width) + 7) / 8;
  std::vector<GLubyte> bits(row_bytes * std::size_t(height), 0);
  const int glyph_width = g.right - g.left;
  for (int j = 0; j < g.ascent + g.descent; ++j) {
    const int y = font.descent + g.ascent - 1 - j;  // glyph row j (from the top) in the cell (from the bottom)
    if (y < 0 || y >= height) continue;
    for (int i = 0; i < glyph_width; ++i) {
      const int x = g.left + i;
      if (x < 0 || x >= width || g.pixels[std::size_t(j) * std::size_t(glyph_width) + std::size_t(i)] == 0) continue;
      bits[std::size_t(y) * row_bytes + std::size_t(x) / 8] |= GLubyte(0x80u >> (x % 8));
    }
  }
  if (!gl::has_context()) return;
  GLint saved = 4;
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &saved);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glBitmap(width, height, 0.0f, float(font.descent), float(g.advance), 0.0f, bits.data());
  glPixelStorei(GL_UNPACK_ALIGNMENT, saved);
}

int advance(const BitmapFont& font, int character) {
  auto it = font.glyphs.find(character);
  return it == font.glyphs.end() ? 0 : it->second.advance;
}

// GLUT's stroke fonts come from the Hershey fonts; GLUT_STROKE_ROMAN is the
// Hershey Roman Simplex (Debian's hershey-fonts-data, rowmans.jhf) scaled as
// GLUT scales it: 100 units of cap height for Hershey's 21, baseline at y = 0,
// y up; GLUT_STROKE_MONO_ROMAN centres the same strokes in a fixed advance of
// 104.76 units. Advances follow Hershey's spacing, which is not freeglut's
// table character for character.
constexpr const char* hershey_roman = "rowmans.jhf";
constexpr double hershey_scale = 100.0 / 21.0;
constexpr double mono_advance = 104.76;
constexpr double stroke_height = 152.38;  // Hershey's 32 units

struct StrokeGlyph {
  double advance = 0;
  double left = 0;  // Hershey's left extent, in GLUT units
  std::vector<std::vector<glm::vec2>> strokes;
};

// Parses a Hershey .jhf file: per glyph a 5-digit number, a 3-digit count of
// coordinate pairs, the left/right extents, then pairs (letter - 'R'), " R"
// lifting the pen. Records may wrap over several lines.
std::optional<std::vector<StrokeGlyph>> parse_jhf(const std::vector<std::uint8_t>& data) {
  std::vector<StrokeGlyph> glyphs;
  std::size_t at = 0;
  while (at < data.size()) {
    if (data[at] == '\n' || data[at] == '\r') {
      ++at;
      continue;
    }
    if (at + 8 > data.size()) return std::nullopt;
    int count = 0;
    for (std::size_t k = at + 5; k < at + 8; ++k) {
      if (data[k] == ' ') continue;
      if (data[k] < '0' || data[k] > '9') return std::nullopt;
      count = count * 10 + (data[k] - '0');
    }
    at += 8;
    std::vector<std::uint8_t> pairs;
    while (pairs.size() < std::size_t(count) * 2 && at < data.size()) {
      if (data[at] != '\n' && data[at] != '\r') pairs.push_back(data[at]);
      ++at;
    }
    if (pairs.size() < 2 || pairs.size() < std::size_t(count) * 2) return std::nullopt;
    StrokeGlyph g;
    const int left = pairs[0] - 'R', right = pairs[1] - 'R';
    g.left = left * hershey_scale;
    g.advance = (right - left) * hershey_scale;
    std::vector<glm::vec2> stroke;
    for (std::size_t k = 2; k + 1 < pairs.size(); k += 2) {
      if (pairs[k] == ' ' && pairs[k + 1] == 'R') {
        if (!stroke.empty()) g.strokes.push_back(std::move(stroke));
        stroke.clear();
        continue;
      }
      const int x = pairs[k] - 'R', y = pairs[k + 1] - 'R';
      // Hershey's y grows downwards with the baseline at 9.
      stroke.push_back({float((x - left) * hershey_scale), float((9 - y) * hershey_scale)});
    }
    if (!stroke.empty()) g.strokes.push_back(std::move(stroke));
    glyphs.push_back(std::move(g));
  }
  return glyphs;
}

// The glyphs for ASCII 32..127, or nullptr (and one message).
const std::vector<StrokeGlyph>* stroke_font(void* handle, const char* function) {
  if (handle != GLUT_STROKE_ROMAN && handle != GLUT_STROKE_MONO_ROMAN) {
    gl::diagnostic(std::string(function) + ": not a GLUT stroke font");
    return nullptr;
  }
  static std::optional<std::vector<StrokeGlyph>> glyphs;
  static bool tried = false;
  if (!tried) {
    tried = true;
    std::vector<std::uint8_t> data;
    const Result<std::string> path = find_font_file(hershey_roman);
    FILE* file = path ? std::fopen(path->c_str(), "rb") : nullptr;
    if (file != nullptr) {
      std::array<std::uint8_t, 65536> buffer;
      std::size_t n;
      while ((n = std::fread(buffer.data(), 1, buffer.size(), file)) > 0 && data.size() < max_font_file)
        data.insert(data.end(), buffer.begin(), buffer.begin() + std::ptrdiff_t(n));
      std::fclose(file);
      glyphs = parse_jhf(data);
      if (glyphs && glyphs->size() < 95) glyphs.reset();
    }
    if (!glyphs) {
      const std::string what =
          path ? "cannot read the Hershey font " + *path : "cannot find the Hershey font " + path.error().message();
      gl::diagnostic(std::string(function) + ": " + what + " (Debian package hershey-fonts-data); drawing no text");
    }
  }
  return glyphs ? &*glyphs : nullptr;
}

const StrokeGlyph* stroke_glyph(const std::vector<StrokeGlyph>& glyphs, int character) {
  if (character < 32 || character - 32 >= int(glyphs.size())) return nullptr;
  return &glyphs[std::size_t(character - 32)];
}

double stroke_advance(void* font, const StrokeGlyph& g) {
  return font == GLUT_STROKE_MONO_ROMAN ? mono_advance : g.advance;
}

// The longest line's advance in `string` (0 for an unknown font), for glutStrokeLength and glutStrokeLengthf.
double stroke_length(void* font, const unsigned char* string, const char* caller) {
  const auto* glyphs = stroke_font(font, caller);
  if (glyphs == nullptr || string == nullptr) return 0;
  double longest = 0, line = 0;
  for (const unsigned char* c = string; *c != 0; ++c) {
    if (*c == '\n') {
      longest = std::max(longest, line);
      line = 0;
    } else if (const StrokeGlyph* g = stroke_glyph(*glyphs, *c)) {
      line += stroke_advance(font, *g);
    }
  }
  return std::max(longest, line);
}

}  // namespace
}  // namespace glint::glut

using namespace glint;
using namespace glint::glut;

extern "C" {

void glutBitmapCharacter(void* font, int character) {
  if (const BitmapFont* f = bitmap_font(font, "glutBitmapCharacter")) draw_character(*f, character);
}

int glutBitmapWidth(void* font, int character) {
  const BitmapFont* f = bitmap_font(font, "glutBitmapWidth");
  return f != nullptr ? advance(*f, character) : 0;
}

int glutBitmapLength(void* font, const unsigned char* string) {
  const BitmapFont* f = bitmap_font(font, "glutBitmapLength");
  if (f == nullptr || string == nullptr) return 0;
  int longest = 0, line = 0;  // as freeglut: the longest line of a multi-line string
  for (const unsigned char* c = string; *c != 0; ++c) {
    if (*c == '\n') {
      longest = std::max(longest, line);
      line = 0;
    } else {
      line += advance(*f, *c);
    }
  }
  return std::max(longest, line);
}

int glutBitmapHeight(void* font) {
  const BitmapFont* f = bitmap_font(font, "glutBitmapHeight");
  return f != nullptr ? f->ascent + f->descent : 0;
}

void glutBitmapString(void* font, const unsigned char* string) {
  const BitmapFont* f = bitmap_font(font, "glutBitmapString");
  if (f == nullptr || string == nullptr) return;
  int x = 0;
  for (const unsigned char* c = string; *c != 0; ++c) {
    if (*c == '\n') {  // back to the start of the line, one font height down
      glBitmap(0, 0, 0, 0, float(-x), float(-(f->ascent + f->descent)), nullptr);
      x = 0;
    } else {
      draw_character(*f, *c);
      x += advance(*f, *c);
    }
  }
}

void glutStrokeCharacter(void* font, int character) {
  const auto* glyphs = stroke_font(font, "glutStrokeCharacter");
  if (glyphs == nullptr) return;
  const StrokeGlyph* g = stroke_glyph(*glyphs, character);
  if (g == nullptr) return;
  const float shift = font == GLUT_STROKE_MONO_ROMAN ? float((mono_advance - g->advance) / 2) : 0.0f;
  for (const auto& stroke : g->strokes) {
    glBegin(GL_LINE_STRIP);
    for (const glm::vec2& p : stroke) glVertex2f(p.x + shift, p.y);
    glEnd();
  }
  glTranslatef(float(stroke_advance(font, *g)), 0.0f, 0.0f);
}

int glutStrokeWidth(void* font, int character) {
  const auto* glyphs = stroke_font(font, "glutStrokeWidth");
  const StrokeGlyph* g = glyphs != nullptr ? stroke_glyph(*glyphs, character) : nullptr;
  return g != nullptr ? int(stroke_advance(font, *g) + 0.5) : 0;
}

GLfloat glutStrokeWidthf(void* font, int character) {
  const auto* glyphs = stroke_font(font, "glutStrokeWidthf");
  const StrokeGlyph* g = glyphs != nullptr ? stroke_glyph(*glyphs, character) : nullptr;
  return g != nullptr ? GLfloat(stroke_advance(font, *g)) : 0.0f;
}

GLfloat glutStrokeLengthf(void* font, const unsigned char* string) {
  return GLfloat(stroke_length(font, string, "glutStrokeLengthf"));
}

int glutStrokeLength(void* font, const unsigned char* string) {
  return int(stroke_length(font, string, "glutStrokeLength") + 0.5);
}

GLfloat glutStrokeHeight(void* font) {
  return stroke_font(font, "glutStrokeHeight") != nullptr ? GLfloat(stroke_height) : 0.0f;
}

void glutStrokeString(void* font, const unsigned char* string) {
  const auto* glyphs = stroke_font(font, "glutStrokeString");
  if (glyphs == nullptr || string == nullptr) return;
  double x = 0;
  for (const unsigned char* c = string; *c != 0; ++c) {
    if (*c == '\n') {  // back to the line's start, one font height down
      glTranslatef(float(-x), float(-stroke_height), 0.0f);
      x = 0;
    } else if (const StrokeGlyph* g = stroke_glyph(*glyphs, *c)) {
      glutStrokeCharacter(font, *c);
      x += stroke_advance(font, *g);
    }
  }
}

}  // extern "C"
