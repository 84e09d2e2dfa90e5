// Pixel rectangles call by call: unpacking and packing of every format and
// type GL 1.1 and 1.2 list, checked against values worked out by hand from
// GL's conversion rules (section 2.13 table 2.9, 3.6.4, 4.3.2), the pixel
// store, transfer and map state, zoom, the raster position and glBitmap.
#define GL_GLEXT_PROTOTYPES  // glWindowPos (OpenGL 1.4), declared by glext.h as Mesa's
#include <GL/gl.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include <gtest/gtest.h>

#include <glint/gl/context.h>

namespace {

class GlPixels : public testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(glint::gl::create_context(16, 16));
    glint::gl::set_diagnostic_sink([](const std::string&) {});
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 16, 0, 16, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
  }
  void TearDown() override {
    glint::gl::set_diagnostic_sink(nullptr);
    glint::gl::destroy_context();
  }
  static std::array<int, 4> pixel(int x, int y) {
    GLubyte p[4] = {0, 0, 0, 0};
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    return {p[0], p[1], p[2], p[3]};
  }
  static void draw(int x, int y, GLsizei w, GLsizei h, GLenum format, GLenum type, const void* data) {
    glRasterPos2i(x, y);
    glDrawPixels(w, h, format, type, data);
  }
  static GLint integer(GLenum pname) {
    GLint v = -12345;
    glGetIntegerv(pname, &v);
    return v;
  }
};

using Rgba = std::array<int, 4>;

// Unpacking: one pixel of each component type, every colour format, read
// back as bytes: round(255 * c) with GL's normalisation of each type.
TEST_F(GlPixels, EveryComponentTypeUnpacksByGlsConversion) {
  // A component of 3/4 (0.75) in each type, and -1/2 for the signed ones (drawn as 0).
  const GLubyte ub[4] = {191, 64, 255, 0};  // 191/255 = 0.749 -> 191
  draw(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, ub);
  EXPECT_EQ(pixel(0, 0), (Rgba{191, 64, 255, 0}));
  const GLbyte b[4] = {95, -64, 127, 0};  // (2 * 95 + 1) / 255 = 0.749 -> 191; negative -> 0
  draw(1, 0, 1, 1, GL_RGBA, GL_BYTE, b);
  EXPECT_EQ(pixel(1, 0), (Rgba{191, 0, 255, 1}));  // (2 * 0 + 1) / 255 -> 1
  const GLushort us[4] = {49151, 16384, 65535, 0};  // 49151 / 65535 = 0.75 -> 191
  draw(2, 0, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT, us);
  EXPECT_EQ(pixel(2, 0), (Rgba{191, 64, 255, 0}));
  const GLshort s[4] = {24575, -16384, 32767, 0};  // (2 * 24575 + 1) / 65535 = 0.75
  draw(3, 0, 1, 1, GL_RGBA, GL_SHORT, s);
  EXPECT_EQ(pixel(3, 0), (Rgba{191, 0, 255, 0}));
  const GLuint ui[4] = {3221225471u, 1073741824u, 4294967295u, 0};
  draw(4, 0, 1, 1, GL_RGBA, GL_UNSIGNED_INT, ui);
  EXPECT_EQ(pixel(4, 0), (Rgba{191, 64, 255, 0}));
  const GLint i[4] = {1610612735, -1073741824, 2147483647, 0};
  draw(5, 0, 1, 1, GL_RGBA, GL_INT, i);
  EXPECT_EQ(pixel(5, 0), (Rgba{191, 0, 255, 0}));
  const GLfloat f[4] = {0.75f, 1.5f, -0.25f, 0.5f};  // clamped to [0, 1]
  draw(6, 0, 1, 1, GL_RGBA, GL_FLOAT, f);
  EXPECT_EQ(pixel(6, 0), (Rgba{191, 255, 0, 128}));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(GlPixels, EveryColorFormatFillsTheMissingComponents) {
  const GLubyte v[4] = {40, 80, 120, 160};
  struct Case {
    GLenum format;
    Rgba expected;
  };
  const Case cases[] = {
      {GL_RED, {40, 0, 0, 255}},         {GL_GREEN, {0, 40, 0, 255}},
      {GL_BLUE, {0, 0, 40, 255}},        {GL_ALPHA, {0, 0, 0, 40}},
      {GL_LUMINANCE, {40, 40, 40, 255}}, {GL_LUMINANCE_ALPHA, {40, 40, 40, 80}},
      {GL_RGB, {40, 80, 120, 255}},      {GL_BGR, {120, 80, 40, 255}},
      {GL_RGBA, {40, 80, 120, 160}},     {GL_BGRA, {120, 80, 40, 160}},
  };
  int x = 0;
  for (const Case& c : cases) {
    draw(x, 1, 1, 1, c.format, GL_UNSIGNED_BYTE, v);
    EXPECT_EQ(pixel(x, 1), c.expected) << std::hex << c.format;
    ++x;
  }
}

TEST_F(GlPixels, EveryPackedTypeUnpacksItsBitFields) {
  struct Case {
    GLenum format, type;
    std::uint32_t bits;
    Rgba expected;
  };
  // Fields of all ones but one: each component's position and width shows.
  const Case cases[] = {
      {GL_RGB, GL_UNSIGNED_BYTE_3_3_2, 0xE0u | 0x03u, {255, 0, 255, 255}},           // r = 7/7, g = 0, b = 3/3
      {GL_RGB, GL_UNSIGNED_BYTE_2_3_3_REV, 0x07u, {255, 0, 0, 255}},                 // r in the low 3 bits
      {GL_RGB, GL_UNSIGNED_SHORT_5_6_5, 0x07E0u, {0, 255, 0, 255}},                  // g in bits 5-10
      {GL_RGB, GL_UNSIGNED_SHORT_5_6_5_REV, 0x001Fu, {255, 0, 0, 255}},              // r in bits 0-4
      {GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, 0x8F00u, {136, 255, 0, 0}},               // r = 8/15
      {GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4_REV, 0x8F00u, {0, 0, 255, 136}},           // a = 8/15 on top
      {GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, 0x0001u, {0, 0, 0, 255}},                 // a in bit 0
      {GL_RGBA, GL_UNSIGNED_SHORT_1_5_5_5_REV, 0x8000u | 0x1Fu, {255, 0, 0, 255}},   // a in bit 15
      {GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, 0x11223344u, {0x11, 0x22, 0x33, 0x44}},     // r in the top byte
      {GL_RGBA, GL_UNSIGNED_INT_8_8_8_8_REV, 0x11223344u, {0x44, 0x33, 0x22, 0x11}}, // r in the low byte
      {GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, 0x11223344u, {0x22, 0x33, 0x44, 0x11}}, // b in the low byte
      {GL_RGBA, GL_UNSIGNED_INT_10_10_10_2, 0xFFC00000u | 2u, {255, 0, 0, 170}},     // a = 2/3
      {GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV, 0x3FFu << 10, {0, 255, 0, 0}},       // g in bits 10-19
  };
  int x = 0;
  for (const Case& c : cases) {
    unsigned char data[4];
    std::memcpy(data, &c.bits, 4);  // little-endian: the low bytes of a short or byte come first
    draw(x % 16, 2 + x / 16, 1, 1, c.format, c.type, data);
    EXPECT_EQ(pixel(x % 16, 2 + x / 16), c.expected) << std::hex << c.type;
    ++x;
  }
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(GlPixels, FormatsAndTypesThatDoNotGoTogetherAreErrors) {
  const GLubyte data[16] = {};
  glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, data);  // 3 components for 4
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glDrawPixels(1, 1, GL_BGR, GL_UNSIGNED_BYTE_3_3_2, data);  // only GL_RGB
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glDrawPixels(1, 1, GL_RGB, GL_BITMAP, data);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glDrawPixels(1, 1, GL_RGB, GL_DOUBLE, data);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glDrawPixels(-1, 1, GL_RGB, GL_UNSIGNED_BYTE, data);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  GLubyte out[16];
  glReadPixels(0, 0, 1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, out);  // an RGBA drawable
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glReadPixels(0, 0, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, out);  // no stencil buffer
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glCopyPixels(0, 0, 1, 1, GL_RGB);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
}

// Packing: a known pixel read back in every format and type.
TEST_F(GlPixels, ReadPixelsPacksEveryTypeByRounding) {
  const GLubyte c[4] = {51, 102, 153, 204};  // 0.2, 0.4, 0.6, 0.8
  draw(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, c);
  GLbyte b[4];
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_BYTE, b);  // round(127 c)
  EXPECT_EQ(std::vector<int>(b, b + 4), (std::vector<int>{25, 51, 76, 102}));
  GLushort us[4];
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT, us);  // c * 65535 = 257 * byte
  EXPECT_EQ(std::vector<int>(us, us + 4), (std::vector<int>{13107, 26214, 39321, 52428}));
  GLshort s[4];
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_SHORT, s);  // round(32767 c)
  EXPECT_EQ(std::vector<int>(s, s + 4), (std::vector<int>{6553, 13107, 19660, 26214}));
  GLuint ui[4];
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_INT, ui);  // c * (2^32 - 1) = 0x01010101 * byte
  EXPECT_EQ(ui[0], 0x33333333u);
  EXPECT_EQ(ui[3], 0xCCCCCCCCu);
  GLint i[4];
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_INT, i);  // round((2^31 - 1) c)
  EXPECT_EQ(i[0], 429496729);
  GLfloat f[4];
  glReadPixels(0, 0, 1, 1, GL_BGRA, GL_FLOAT, f);
  EXPECT_FLOAT_EQ(f[0], 153 / 255.0f);
  EXPECT_FLOAT_EQ(f[3], 204 / 255.0f);
  GLubyte l[2];
  glReadPixels(0, 0, 1, 1, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, l);  // L = R + G + B, clamped
  EXPECT_EQ(l[0], 255);
  EXPECT_EQ(l[1], 204);
  GLushort p565;
  glReadPixels(0, 0, 1, 1, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, &p565);  // round(31 r) << 11 | round(63 g) << 5 | round(31 b)
  EXPECT_EQ(p565, (6u << 11) | (25u << 5) | 19u);
  GLuint p8888;
  glReadPixels(0, 0, 1, 1, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8, &p8888);  // b in the top byte
  EXPECT_EQ(p8888, 0x996633CCu);
  GLuint p1010102;
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV, &p1010102);
  EXPECT_EQ(p1010102, 205u | (409u << 10) | (614u << 20) | (2u << 30));
  GLubyte single;
  glReadPixels(0, 0, 1, 1, GL_GREEN, GL_UNSIGNED_BYTE, &single);
  EXPECT_EQ(single, 102);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(GlPixels, UnpackStateCutsAndOrdersTheClientImage) {
  // A 5 x 4 image of bytes v = 10 y + x; draw its 2 x 2 part from (2, 1).
  GLubyte image[4][8] = {};
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 5; ++x) image[y][x] = GLubyte(10 * y + x);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 8);  // rows of 5 bytes padded to 8
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 5);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
  draw(0, 0, 2, 2, GL_LUMINANCE, GL_UNSIGNED_BYTE, image);
  EXPECT_EQ(pixel(0, 0)[0], 12);
  EXPECT_EQ(pixel(1, 0)[0], 13);
  EXPECT_EQ(pixel(0, 1)[0], 22);
  EXPECT_EQ(integer(GL_UNPACK_SKIP_PIXELS), 2);
  EXPECT_EQ(integer(GL_UNPACK_SKIP_ROWS), 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);

  // Alignment 2 for 3-byte RGB rows of width 1: the second row starts at byte 4.
  const GLubyte rows[8] = {9, 9, 9, 0, 200, 100, 50, 0};
  glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
  draw(4, 0, 1, 2, GL_RGB, GL_UNSIGNED_BYTE, rows);
  EXPECT_EQ(pixel(4, 1), (Rgba{200, 100, 50, 255}));

  // Swapped bytes of 16-bit components.
  const GLushort big_endian[1] = {0x00FF};  // 0xFF00 once swapped: 65280 / 65535 -> 254
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
  draw(5, 0, 1, 1, GL_LUMINANCE, GL_UNSIGNED_SHORT, big_endian);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
  EXPECT_EQ(pixel(5, 0)[0], 254);
  EXPECT_EQ(integer(GL_UNPACK_SWAP_BYTES), 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, -1);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
}

TEST_F(GlPixels, PackStatePlacesTheReadImage) {
  const GLubyte c[4] = {10, 20, 30, 40};
  for (int x = 0; x < 3; ++x) draw(x, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, c);
  std::vector<GLubyte> out(64, 0xEE);
  glPixelStorei(GL_PACK_ROW_LENGTH, 4);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 1);
  glPixelStorei(GL_PACK_SKIP_ROWS, 2);
  glPixelStorei(GL_PACK_ALIGNMENT, 8);  // 4 RGB pixels = 12 bytes per row, padded to 16
  glReadPixels(0, 0, 2, 1, GL_RGB, GL_UNSIGNED_BYTE, out.data());
  EXPECT_EQ(out[2 * 16 + 3], 10);  // row 2, pixel 1
  EXPECT_EQ(out[2 * 16 + 8], 30);
  EXPECT_EQ(out[2 * 16 + 9], 0xEE);  // only the two pixels asked for
  EXPECT_EQ(out[2 * 16 + 2], 0xEE);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_PACK_SKIP_ROWS, 0);
  GLushort swapped = 0;
  glPixelStorei(GL_PACK_SWAP_BYTES, GL_TRUE);
  glReadPixels(0, 0, 1, 1, GL_RED, GL_UNSIGNED_SHORT, &swapped);
  EXPECT_EQ(swapped, 0x0A0A);  // 10 * 257 is 0x0A0A either way round
  glReadPixels(0, 0, 1, 1, GL_ALPHA, GL_UNSIGNED_SHORT, &swapped);
  EXPECT_EQ(swapped, 0x2828);
  GLuint word = 0;  // 0x0A141E28 (red on top), its bytes swapped
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, &word);
  EXPECT_EQ(word, 0x281E140Au);
  glPixelStorei(GL_PACK_SWAP_BYTES, GL_FALSE);
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, &word);
  EXPECT_EQ(word, 0x0A141E28u);
}

TEST_F(GlPixels, BitmapsReadTheirBitsAsTheUnpackStateSays) {
  // One row: 0b10110000 with MSB first lights x = 0, 2, 3.
  const GLubyte bits[2] = {0xB0, 0x00};
  glColor3f(1, 1, 1);
  glRasterPos2i(0, 0);
  glBitmap(8, 1, 0, 0, 0, 0, bits);
  EXPECT_EQ(pixel(0, 0)[0], 255);
  EXPECT_EQ(pixel(1, 0)[0], 0);
  EXPECT_EQ(pixel(3, 0)[0], 255);
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);  // the same byte lights x = 4, 5, 7
  glRasterPos2i(0, 1);
  glBitmap(8, 1, 0, 0, 0, 0, bits);
  EXPECT_EQ(pixel(0, 1)[0], 0);
  EXPECT_EQ(pixel(4, 1)[0], 255);
  EXPECT_EQ(pixel(7, 1)[0], 255);
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);  // from bit 2: 1, 1, 0, 0, ...
  glRasterPos2i(0, 2);
  glBitmap(3, 1, 0, 0, 0, 0, bits);
  EXPECT_EQ(pixel(0, 2)[0], 255);
  EXPECT_EQ(pixel(1, 2)[0], 255);
  EXPECT_EQ(pixel(2, 2)[0], 0);
}

TEST_F(GlPixels, BitmapsFloorTheRasterPositionPlusATenThousandth) {
  // Mesa: floor(raster x + 1e-4 - xorig). Just below 3 by less than 1e-4 lands on 3.
  const GLubyte bit[1] = {0x80};
  glColor3f(1, 1, 1);
  glRasterPos2f(2.99995f, 5.0f);
  glBitmap(1, 1, 0, 0, 0, 0, bit);
  EXPECT_EQ(pixel(3, 5)[0], 255);
  EXPECT_EQ(pixel(2, 5)[0], 0);
  glRasterPos2f(7.9997f, 5.0f);  // below by more: stays on 7
  glBitmap(1, 1, 0, 0, 0, 0, bit);
  EXPECT_EQ(pixel(7, 5)[0], 255);
  glRasterPos2f(10.5f, 8.5f);
  glBitmap(1, 1, 0.5f, 0.5f, 1.25f, 0, bit);  // 10.5 - 0.5 = 10
  EXPECT_EQ(pixel(10, 8)[0], 255);
  GLfloat raster[4];
  glGetFloatv(GL_CURRENT_RASTER_POSITION, raster);
  EXPECT_FLOAT_EQ(raster[0], 11.75f);
}

TEST_F(GlPixels, ScaleBiasAndMapsTransformDrawnColours) {
  const GLubyte c[3] = {102, 204, 51};  // 0.4, 0.8, 0.2
  glPixelTransferf(GL_RED_SCALE, 0.5f);
  glPixelTransferf(GL_GREEN_BIAS, 0.5f);  // clamped to 1
  glPixelTransferf(GL_BLUE_SCALE, 2.0f);
  glPixelTransferf(GL_BLUE_BIAS, -0.1f);
  draw(0, 0, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, c);
  GLfloat scale = 0;
  glGetFloatv(GL_BLUE_BIAS, &scale);
  EXPECT_FLOAT_EQ(scale, -0.1f);
  // glReadPixels applies them too: read once as they are, then without them.
  GLubyte twice[3];
  glReadPixels(0, 0, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, twice);
  EXPECT_EQ(twice[0], 26);  // 0.4 * 0.5 * 0.5
  glPixelTransferf(GL_RED_SCALE, 1);
  glPixelTransferf(GL_GREEN_BIAS, 0);
  glPixelTransferf(GL_BLUE_SCALE, 1);
  glPixelTransferf(GL_BLUE_BIAS, 0);
  EXPECT_EQ(pixel(0, 0), (Rgba{51, 255, 77, 255}));  // 0.2, 1, 0.3

  // An inverting two-entry red map: as Mesa's state tracker samples it,
  // entry floor(256 c) * size / 256.
  const GLfloat invert[2] = {1.0f, 0.25f};
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, invert);
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  draw(1, 0, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, c);  // red 0.4 -> entry 0; green, blue: one-entry maps of 0
  const GLubyte bright[3] = {200, 0, 0};  // 0.78 -> entry 1
  draw(2, 0, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, bright);
  // glReadPixels maps as Mesa's _mesa_map_rgba: entry round(c * (size - 1)).
  GLubyte mapped[3];
  glReadPixels(2, 0, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, mapped);  // 0.25 -> entry 0
  EXPECT_EQ(mapped[0], 255);
  glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
  EXPECT_EQ(pixel(1, 0), (Rgba{255, 0, 0, 0}));
  EXPECT_EQ(pixel(2, 0)[0], 64);
}

TEST_F(GlPixels, ColourIndicesGoThroughShiftOffsetAndTheIndexMaps) {
  GLfloat red[4] = {0.0f, 0.25f, 0.5f, 1.0f};
  glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 4, red);
  const GLubyte index[1] = {1};
  draw(0, 0, 1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, index);
  EXPECT_EQ(pixel(0, 0), (Rgba{64, 0, 0, 0}));  // the other maps hold one 0
  glPixelTransferi(GL_INDEX_SHIFT, 1);
  glPixelTransferi(GL_INDEX_OFFSET, 4);  // (1 << 1) + 4 = 6, masked to 4 entries: 2
  draw(1, 0, 1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, index);
  EXPECT_EQ(pixel(1, 0)[0], 128);
  glPixelTransferi(GL_INDEX_SHIFT, -1);  // 1 >> 1 = 0, + 4 -> 0
  draw(2, 0, 1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, index);
  EXPECT_EQ(pixel(2, 0)[0], 0);
  const GLubyte bits[1] = {0x40};  // GL_BITMAP indices: 0, 1
  glPixelTransferi(GL_INDEX_SHIFT, 0);
  glPixelTransferi(GL_INDEX_OFFSET, 2);
  draw(3, 0, 2, 1, GL_COLOR_INDEX, GL_BITMAP, bits);
  EXPECT_EQ(pixel(3, 0)[0], 128);
  EXPECT_EQ(pixel(4, 0)[0], 255);
}

TEST_F(GlPixels, PixelMapsStoreAndReportAsMesaDoes) {
  EXPECT_EQ(integer(GL_PIXEL_MAP_R_TO_R_SIZE), 1);
  EXPECT_EQ(integer(GL_MAX_PIXEL_MAP_TABLE), 256);
  const GLushort values[4] = {0, 21845, 43690, 65535};
  glPixelMapusv(GL_PIXEL_MAP_G_TO_G, 4, values);
  EXPECT_EQ(integer(GL_PIXEL_MAP_G_TO_G_SIZE), 4);
  GLfloat f[4];
  glGetPixelMapfv(GL_PIXEL_MAP_G_TO_G, f);
  EXPECT_FLOAT_EQ(f[1], 1.0f / 3.0f);
  GLuint ui[4];
  glGetPixelMapuiv(GL_PIXEL_MAP_G_TO_G, ui);
  EXPECT_EQ(ui[3], 4294967295u);
  const GLfloat clamped[3] = {-1.0f, 0.5f, 2.0f};  // colour maps clamp; R_TO_R need not be a power of two
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 3, clamped);
  glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, f);
  EXPECT_EQ(std::vector<float>(f, f + 3), (std::vector<float>{0.0f, 0.5f, 1.0f}));
  const GLfloat stencil[2] = {2.6f, 7.0f};  // S_TO_S rounds
  glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 2, stencil);
  GLushort us[2];
  glGetPixelMapusv(GL_PIXEL_MAP_S_TO_S, us);
  EXPECT_EQ(us[0], 3);
  const GLuint indices[2] = {5, 9};  // I_TO_I keeps integers as they are
  glPixelMapuiv(GL_PIXEL_MAP_I_TO_I, 2, indices);
  glGetPixelMapuiv(GL_PIXEL_MAP_I_TO_I, ui);
  EXPECT_EQ(ui[1], 9u);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, clamped);  // index maps: powers of two only
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  const std::vector<GLfloat> too_many(257, 0.5f);
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 257, too_many.data());
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glPixelMapfv(GL_RED_SCALE, 1, clamped);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
}

TEST_F(GlPixels, ZoomCoversThePixelsWhoseCentresTheZoomedImageCovers) {
  const GLubyte row[3] = {10, 20, 30};
  glPixelZoom(2, 1);
  draw(0, 0, 3, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, row);
  std::vector<int> seen;
  for (int x = 0; x < 7; ++x) seen.push_back(pixel(x, 0)[0]);
  EXPECT_EQ(seen, (std::vector<int>{10, 10, 20, 20, 30, 30, 0}));
  glPixelZoom(-1, 1);  // mirrored to the left of the raster position
  draw(8, 1, 3, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, row);
  EXPECT_EQ(pixel(7, 1)[0], 10);
  EXPECT_EQ(pixel(5, 1)[0], 30);
  EXPECT_EQ(pixel(8, 1)[0], 0);
  // 4.5 columns wide: the centres 0.5 .. 3.5 are inside, and show texels
  // floor(centre / 1.5): 0, 1, 1, 2; the two rows below y = 6.
  glPixelZoom(1.5f, -2);
  draw(0, 6, 3, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, row);
  seen.clear();
  for (int x = 0; x < 5; ++x) seen.push_back(pixel(x, 4)[0]);
  EXPECT_EQ(seen, (std::vector<int>{10, 20, 20, 30, 0}));
  EXPECT_EQ(pixel(0, 5)[0], 10);
  EXPECT_EQ(pixel(0, 6)[0], 0);
  GLfloat zoom[2];
  glGetFloatv(GL_ZOOM_X, &zoom[0]);
  glGetFloatv(GL_ZOOM_Y, &zoom[1]);
  EXPECT_FLOAT_EQ(zoom[0], 1.5f);
  EXPECT_FLOAT_EQ(zoom[1], -2.0f);
}

TEST_F(GlPixels, DrawnPixelsGoThroughTheFragmentOperations) {
  const GLubyte half[4] = {200, 100, 0, 128};
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  draw(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, half);
  glDisable(GL_BLEND);
  const Rgba blended = pixel(0, 0);
  EXPECT_NEAR(blended[0], 100, 1);
  EXPECT_NEAR(blended[2], 127, 1);
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(GL_GREATER, 0.6f);
  draw(1, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, half);
  glDisable(GL_ALPHA_TEST);
  EXPECT_EQ(pixel(1, 0), (Rgba{0, 0, 255, 255}));
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
  draw(2, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, half);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  EXPECT_EQ(pixel(2, 0), (Rgba{200, 0, 0, 128}));
  glEnable(GL_SCISSOR_TEST);
  glScissor(4, 0, 1, 1);
  const GLubyte two[8] = {9, 9, 9, 9, 9, 9, 9, 9};
  draw(3, 0, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, two);
  glDisable(GL_SCISSOR_TEST);
  EXPECT_EQ(pixel(3, 0)[0], 0);
  EXPECT_EQ(pixel(4, 0)[0], 9);

  // Depths from GL_DEPTH_COMPONENT through the depth test, in the raster colour.
  glEnable(GL_DEPTH_TEST);
  const GLfloat depths[2] = {0.25f, 0.75f};
  glColor3f(1, 1, 0);
  draw(0, 2, 2, 1, GL_DEPTH_COMPONENT, GL_FLOAT, depths);
  glColor3f(0, 1, 0);
  glBegin(GL_QUADS);  // at window depth 0.5
  glVertex2f(0, 2);
  glVertex2f(2, 2);
  glVertex2f(2, 3);
  glVertex2f(0, 3);
  glEnd();
  glDisable(GL_DEPTH_TEST);
  EXPECT_EQ(pixel(0, 2), (Rgba{255, 255, 0, 255}));  // the drawn depth 0.25 is nearer
  EXPECT_EQ(pixel(1, 2), (Rgba{0, 255, 0, 255}));
  GLfloat read[2];
  glReadPixels(0, 2, 2, 1, GL_DEPTH_COMPONENT, GL_FLOAT, read);
  EXPECT_NEAR(read[0], 0.25f, 1e-6f);
  EXPECT_NEAR(read[1], 0.5f, 1e-6f);
  glPixelTransferf(GL_DEPTH_SCALE, 2.0f);  // read back scaled, clamped
  glReadPixels(0, 2, 2, 1, GL_DEPTH_COMPONENT, GL_FLOAT, read);
  EXPECT_NEAR(read[0], 0.5f, 1e-6f);
  EXPECT_FLOAT_EQ(read[1], 1.0f);
}

TEST_F(GlPixels, CopyPixelsReadsTheWholeSourceFirst) {
  const GLubyte row[4] = {10, 20, 30, 40};
  draw(0, 0, 4, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, row);
  glRasterPos2i(1, 0);  // onto itself, one to the right
  glCopyPixels(0, 0, 4, 1, GL_COLOR);
  std::vector<int> seen;
  for (int x = 0; x < 5; ++x) seen.push_back(pixel(x, 0)[0]);
  EXPECT_EQ(seen, (std::vector<int>{10, 10, 20, 30, 40}));
  glPixelTransferf(GL_GREEN_SCALE, 0.5f);
  glRasterPos2i(0, 3);
  glCopyPixels(1, 0, 1, 1, GL_COLOR);
  glPixelTransferf(GL_GREEN_SCALE, 1.0f);
  EXPECT_EQ(pixel(0, 3), (Rgba{10, 5, 10, 255}));
}

TEST_F(GlPixels, RasterPositionCarriesLitColourTextureAndDistance) {
  // Lit: GL_LIGHT0 (white, along +z) on the normal (0, 0, 2), which Mesa
  // uses as given: N.L = 2 times the diffuse (0.5, 0.25, 1), plus the
  // scene's ambient 0.2 times the material's 0.2, clamped.
  const GLfloat diffuse[4] = {0.5f, 0.25f, 1.0f, 1.0f};
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glNormal3f(0, 0, 2);
  glRasterPos3f(4, 4, 0);
  GLfloat color[4];
  glGetFloatv(GL_CURRENT_RASTER_COLOR, color);
  EXPECT_NEAR(color[0], 1.0f, 1e-6f);
  EXPECT_NEAR(color[1], 0.5f + 0.04f, 1e-6f);
  EXPECT_NEAR(color[3], 1.0f, 1e-6f);
  glDisable(GL_LIGHTING);

  glMatrixMode(GL_TEXTURE);
  glTranslatef(0.5f, 0, 0);
  glMatrixMode(GL_MODELVIEW);
  glTexCoord2f(0.25f, 0.75f);
  glTranslatef(0, 0, -0.5f);
  glRasterPos3f(3, 4, 0);  // eye (3, 4, -0.5)
  GLfloat tex[4], distance = 0, position[4];
  glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, tex);
  EXPECT_FLOAT_EQ(tex[0], 0.75f);
  EXPECT_FLOAT_EQ(tex[1], 0.75f);
  glGetFloatv(GL_CURRENT_RASTER_DISTANCE, &distance);
  EXPECT_NEAR(distance, std::sqrt(25.25f), 1e-5f);
  glGetFloatv(GL_CURRENT_RASTER_POSITION, position);
  EXPECT_FLOAT_EQ(position[2], 0.75f);  // glOrtho(-1, 1): eye z -0.5 -> ndc 0.5

  glRasterPos3f(3, 4, 5);  // beyond the far plane
  EXPECT_EQ(integer(GL_CURRENT_RASTER_POSITION_VALID), 0);
  const GLubyte bit[1] = {0x80};
  glBitmap(1, 1, 0, 0, 5, 5, bit);  // ignored, the move too
  glWindowPos2i(2, 3);  // valid again, in window coordinates
  EXPECT_EQ(integer(GL_CURRENT_RASTER_POSITION_VALID), 1);
  glGetFloatv(GL_CURRENT_RASTER_POSITION, position);
  EXPECT_EQ(std::vector<float>(position, position + 4), (std::vector<float>{2, 3, 0, 1}));
  glGetFloatv(GL_CURRENT_RASTER_DISTANCE, &distance);
  EXPECT_EQ(distance, 0.0f);
  glDepthRange(0.5, 1.0);
  glWindowPos3f(1, 1, 0.5f);
  glGetFloatv(GL_CURRENT_RASTER_POSITION, position);
  EXPECT_FLOAT_EQ(position[2], 0.75f);
}

TEST_F(GlPixels, AttributeGroupsSaveThePixelState) {
  glPushAttrib(GL_PIXEL_MODE_BIT);
  glPixelTransferf(GL_RED_SCALE, 3);
  glPixelTransferi(GL_MAP_COLOR, 1);
  glPixelZoom(2, 2);
  glPopAttrib();
  GLfloat v = 0;
  glGetFloatv(GL_RED_SCALE, &v);
  EXPECT_EQ(v, 1.0f);
  glGetFloatv(GL_ZOOM_X, &v);
  EXPECT_EQ(v, 1.0f);
  EXPECT_EQ(integer(GL_MAP_COLOR), 0);

  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 3);
  glPixelStorei(GL_PACK_LSB_FIRST, 1);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
  glPopClientAttrib();
  EXPECT_EQ(integer(GL_UNPACK_SKIP_ROWS), 0);
  EXPECT_EQ(integer(GL_PACK_LSB_FIRST), 0);
  EXPECT_EQ(integer(GL_UNPACK_ALIGNMENT), 1);
}

TEST_F(GlPixels, DisplayListsKeepTheirOwnCopyOfTheImage) {
  GLubyte image[2] = {50, 60};
  const GLuint list = glGenLists(1);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);  // the list reads as the unpack state said at compile time
  glNewList(list, GL_COMPILE);
  glRasterPos2i(0, 0);
  glDrawPixels(1, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, image);
  glPixelZoom(3, 1);
  glEndList();
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  image[1] = 99;
  EXPECT_EQ(pixel(0, 0)[0], 0);  // GL_COMPILE draws nothing now
  glCallList(list);
  EXPECT_EQ(pixel(0, 0)[0], 60);
  GLfloat zoom = 0;
  glGetFloatv(GL_ZOOM_X, &zoom);
  EXPECT_EQ(zoom, 3.0f);
}

}  // namespace
