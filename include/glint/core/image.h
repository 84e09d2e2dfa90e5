#pragma once
// Interleaved 8- or 16-bit images, row 0 at the top (as a PNG stores them).

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace glint {

// The most pixels glint decodes from an image file (PNG or JPEG): 2^26, such
// as 8192 x 8192, 256 MiB as 8-bit RGBA. Readers check it against the file's
// header before decoding, so a small file claiming a huge size costs nothing.
inline constexpr std::size_t max_image_pixels = std::size_t{1} << 26;

template <class Sample>
struct Image {
  int width = 0;
  int height = 0;
  int channels = 0;  // 1 grey, 2 grey+alpha, 3 RGB, 4 RGBA
  std::vector<Sample> samples;

  Image() = default;
  Image(int w, int h, int c)
      : width(w),
        height(h),
        channels(c),
        samples(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * static_cast<std::size_t>(c)) {}

  [[nodiscard]] std::size_t index(int x, int y) const {
    return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) *
           static_cast<std::size_t>(channels);
  }
  Sample* pixel(int x, int y) { return samples.data() + index(x, y); }
  const Sample* pixel(int x, int y) const { return samples.data() + index(x, y); }
  std::span<Sample> row(int y) { return {samples.data() + index(0, y), static_cast<std::size_t>(width * channels)}; }
  std::span<const Sample> row(int y) const {
    return {samples.data() + index(0, y), static_cast<std::size_t>(width * channels)};
  }
};

using Image8 = Image<std::uint8_t>;
using Image16 = Image<std::uint16_t>;

// Converts a float in [0, 1] (clamped) to an n-bit unsigned normalised
// integer, rounding to nearest as OpenGL's float-to-unorm conversion does.
// NaN becomes 0 (a colour computed from overflowing input stays defined).
inline std::uint8_t to_unorm8(float value) {
  value = value > 0.0f ? (value < 1.0f ? value : 1.0f) : 0.0f;
  return static_cast<std::uint8_t>(value * 255.0f + 0.5f);
}
inline std::uint16_t to_unorm16(float value) {
  value = value > 0.0f ? (value < 1.0f ? value : 1.0f) : 0.0f;
  return static_cast<std::uint16_t>(value * 65535.0f + 0.5f);
}

}  // namespace glint
