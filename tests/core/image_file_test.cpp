// JPEG reading and writing, and reading a picture by its signature.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include <glint/core/file.h>
#include <glint/core/image_file.h>
#include <glint/core/jpeg.h>
#include <glint/core/png.h>

#include "support/image_compare.h"

namespace glint {
namespace {

std::string scratch(const std::string& name) { return test::output_dir() + "/core-" + name; }

// A smooth colour ramp: JPEG's blocks reproduce it closely.
Image8 ramp(int width, int height) {
  Image8 image(width, height, 3);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      p[0] = std::uint8_t(x * 255 / (width - 1));
      p[1] = std::uint8_t(y * 255 / (height - 1));
      p[2] = 128;
    }
  return image;
}

TEST(Jpeg, WrittenAndReadBackCloseToTheOriginal) {
  const Image8 original = ramp(96, 64);
  const std::string path = scratch("ramp.jpg");
  ASSERT_TRUE(write_jpeg(path, original, 95));
  auto decoded = read_jpeg(path);
  ASSERT_TRUE(decoded) << decoded.error().message();
  ASSERT_EQ(decoded->width, 96);
  ASSERT_EQ(decoded->height, 64);
  ASSERT_EQ(decoded->channels, 3);
  double total = 0;
  int largest = 0;
  for (std::size_t i = 0; i < original.samples.size(); ++i) {
    const int d = std::abs(int(original.samples[i]) - int(decoded->samples[i]));
    total += d;
    largest = std::max(largest, d);
  }
  EXPECT_LT(total / double(original.samples.size()), 1.5);
  EXPECT_LT(largest, 12);
}

TEST(Jpeg, GreyStaysGreyAndBecomesRgbaWithOpaqueAlpha) {
  Image8 grey(16, 16, 1);
  for (std::size_t i = 0; i < grey.samples.size(); ++i) grey.samples[i] = 200;
  const std::string path = scratch("grey.jpg");
  ASSERT_TRUE(write_jpeg(path, grey));
  auto decoded = read_jpeg(path);
  ASSERT_TRUE(decoded);
  EXPECT_EQ(decoded->channels, 1);
  auto rgba = read_image_rgba8(path);
  ASSERT_TRUE(rgba);
  ASSERT_EQ(rgba->channels, 4);
  const std::uint8_t* p = rgba->pixel(5, 5);
  EXPECT_NEAR(p[0], 200, 2);
  EXPECT_EQ(p[0], p[1]);
  EXPECT_EQ(p[0], p[2]);
  EXPECT_EQ(p[3], 255);
}

TEST(ImageFile, FormatComesFromTheSignatureNotTheName) {
  const Image8 original = ramp(8, 8);
  const std::string png_named_jpg = scratch("really-png.jpg");
  ASSERT_TRUE(write_png(png_named_jpg, original));
  auto from_png = read_image_rgba8(png_named_jpg);
  ASSERT_TRUE(from_png) << from_png.error().message();
  EXPECT_EQ(from_png->pixel(7, 0)[0], 255);  // PNG is lossless
  EXPECT_EQ(from_png->pixel(7, 0)[3], 255);

  const std::string text = scratch("not-an-image.png");
  ASSERT_TRUE(write_text_file(text, "hello, this is text\n"));
  auto error = read_image_rgba8(text);
  ASSERT_FALSE(error);
  EXPECT_NE(error.error().message().find("not a PNG or JPEG image"), std::string::npos);
  EXPECT_FALSE(read_image_rgba8(scratch("missing.png")));
}

TEST(Jpeg, TruncatedOrCorruptFilesAreErrorsNotCrashes) {
  const std::string path = scratch("whole.jpg");
  ASSERT_TRUE(write_jpeg(path, ramp(64, 64)));
  auto bytes = read_file(path);
  ASSERT_TRUE(bytes);
  const std::string truncated = scratch("truncated.jpg");
  ASSERT_TRUE(write_text_file(truncated, bytes->substr(0, 40)));
  EXPECT_FALSE(read_jpeg(truncated));
  EXPECT_FALSE(read_image_rgba8(truncated));
  std::string corrupt = *bytes;
  for (std::size_t i = 2; i < 200 && i < corrupt.size(); ++i) corrupt[i] = char(0xFF - i);
  const std::string garbled = scratch("garbled.jpg");
  ASSERT_TRUE(write_text_file(garbled, corrupt));
  auto result = read_jpeg(garbled);
  ASSERT_FALSE(result);
  EXPECT_NE(result.error().message().find("JPEG"), std::string::npos) << result.error().message();
}

// A PNG chunk: length, type, data, and the CRC-32 of type and data.
std::string png_chunk(const std::string& type, const std::string& data) {
  auto be32 = [](std::uint32_t v) {
    return std::string{char(v >> 24), char(v >> 16 & 0xFF), char(v >> 8 & 0xFF), char(v & 0xFF)};
  };
  std::uint32_t crc = 0xFFFFFFFFu;
  for (const char c : type + data) {
    crc ^= static_cast<unsigned char>(c);
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return be32(std::uint32_t(data.size())) + type + data + be32(crc ^ 0xFFFFFFFFu);
}

// A small file whose header claims width x height grey pixels: what a
// decompression bomb shows a reader before its first row.
std::string claimed_png(int width, int height) {
  auto be32 = [](std::uint32_t v) {
    return std::string{char(v >> 24), char(v >> 16 & 0xFF), char(v >> 8 & 0xFF), char(v & 0xFF)};
  };
  const std::string header = be32(std::uint32_t(width)) + be32(std::uint32_t(height)) + std::string("\x08\0\0\0\0", 5);
  return std::string("\x89PNG\r\n\x1a\n", 8) + png_chunk("IHDR", header) + png_chunk("IDAT", std::string(64, '\0')) +
         png_chunk("IEND", "");
}

TEST(Png, ASizeOverTheLimitIsRefusedFromTheHeader) {
  const std::string bomb = scratch("bomb.png");
  ASSERT_TRUE(write_text_file(bomb, claimed_png(20000, 20000)));
  auto header = read_png_header(bomb);
  ASSERT_TRUE(header) << header.error().message();
  EXPECT_EQ(header->width, 20000);
  EXPECT_EQ(header->height, 20000);
  EXPECT_EQ(header->channels, 1);
  const std::string refusal = bomb + ": image is too large (20000 x 20000; the limit is 67108864 pixels)";
  auto png = read_png(bomb);
  ASSERT_FALSE(png);
  EXPECT_EQ(png.error().message(), refusal);
  auto texture = read_image_rgba8(bomb);
  ASSERT_FALSE(texture);
  EXPECT_EQ(texture.error().message(), refusal);
  // At the limit the header passes, and the missing rows are what fails.
  ASSERT_TRUE(write_text_file(bomb, claimed_png(8192, 8192)));
  png = read_png(bomb);
  ASSERT_FALSE(png);
  EXPECT_EQ(png.error().what, "corrupt or truncated PNG");
}

TEST(Png, ACallerMayAskForASmallerLimit) {
  const std::string path = scratch("300.png");
  ASSERT_TRUE(write_png(path, Image8(300, 300, 1)));
  EXPECT_TRUE(read_png(path));
  auto small = read_png(path, 256 * 256);
  ASSERT_FALSE(small);
  EXPECT_EQ(small.error().what, "image is too large (300 x 300; the limit is 65536 pixels)");
}

TEST(ImageFile, OnlyRegularFilesAreRead) {
  auto device = read_image_rgba8("/dev/zero");
  ASSERT_FALSE(device);
  EXPECT_EQ(device.error().what, "cannot open: not a regular file (a device, pipe or socket)");
  auto png = read_png("/dev/zero");
  ASSERT_FALSE(png);
  EXPECT_EQ(png.error().what, "cannot open: not a regular file (a device, pipe or socket)");
  auto jpeg = read_jpeg("/dev/zero");
  ASSERT_FALSE(jpeg);
  EXPECT_EQ(jpeg.error().what, "cannot open: not a regular file (a device, pipe or socket)");
}

TEST(Jpeg, WriterRefusesWhatJpegCannotHold) {
  EXPECT_FALSE(write_jpeg(scratch("rgba.jpg"), Image8(4, 4, 4)));
  EXPECT_FALSE(write_jpeg(scratch("empty.jpg"), Image8()));
  EXPECT_FALSE(write_jpeg(scratch("quality.jpg"), Image8(4, 4, 3), 0));
}

// A colour computed from overflowing input (NaN) is defined: black, not undefined behaviour.
TEST(Unorm, NaNBecomesZero) {
  EXPECT_EQ(to_unorm8(std::nanf("")), 0);
  EXPECT_EQ(to_unorm16(std::nanf("")), 0);
  EXPECT_EQ(to_unorm8(2.0f), 255);
  EXPECT_EQ(to_unorm8(-1.0f), 0);
  EXPECT_EQ(to_unorm16(0.5f), 32768);
}

}  // namespace
}  // namespace glint
