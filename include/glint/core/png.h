#pragma once
// PNG input and output through libpng.

#include <cstdint>
#include <functional>
#include <string>
#include <variant>
#include <vector>

#include <glint/core/image.h>
#include <glint/core/result.h>

namespace glint {

Status write_png(const std::string& path, const Image8& image);
Status write_png(const std::string& path, const Image16& image);

// The PNG file write_png would write, in memory (for a server's responses);
// `level` is zlib's compression level, 0 to 9 (write_png's is 6; 1 is several
// times faster, for interactive frames).
Result<std::string> encode_png(const Image8& image, int level = 6);
Result<std::string> encode_png(const Image16& image, int level = 6);
// A PNG written as its rows come, for images larger than memory should
// hold: band(y) is called with the first row not yet written and returns
// whole rows from there (at least one; row-major, `channels` samples per
// pixel of bit_depth 8 or 16, 16-bit samples in native order), or an error,
// which ends the write and leaves no file. The bytes are write_png's for
// the same rows. Memory: one band at a time.
Status write_png_streamed(const std::string& path, int width, int height, int channels, int bit_depth,
                          const std::function<Result<std::vector<std::uint8_t>>(int first_row)>& band);

// What a PNG's header says, read without decoding any pixel.
struct PngHeader {
  int width = 0, height = 0;
  int channels = 0;   // 1 grey, 2 grey+alpha, 3 RGB (palette images too), 4 RGBA
  int bit_depth = 0;  // of each sample as read_png returns it: 8 or 16
};
Result<PngHeader> read_png_header(const std::string& path);

// Reads any PNG; 1-, 2- and 4-bit and palette images are expanded to 8 bits.
// An image of more than `max_pixels` pixels is refused from its header,
// before anything is decoded; so is any file but a regular one.
Result<std::variant<Image8, Image16>> read_png(const std::string& path, std::size_t max_pixels = max_image_pixels);

// Reads a PNG as 8-bit RGBA (16-bit samples are scaled down).
Result<Image8> read_png_rgba8(const std::string& path, std::size_t max_pixels = max_image_pixels);

}  // namespace glint
