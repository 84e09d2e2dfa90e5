#pragma once
// A colour + depth framebuffer in OpenGL's window coordinates: (0, 0) is the
// lower-left pixel. Colour is RGBA8 per sample (what an RGBA8 GL context
// stores), depth a float in [0, 1] cleared to 1. A stencil plane (8 bits per
// sample) and an accumulation plane (four signed 16-bit channels per sample,
// as Mesa keeps it: value times 32767) are added where a drawable asks for them.

#include <cstddef>
#include <cstdint>
#include <new>
#include <vector>

#include <glm/vec4.hpp>

#include <glint/core/image.h>
#include <glint/core/result.h>

namespace glint::render {

// Limits that keep hostile sizes from allocating without bound.
inline constexpr int max_image_side = 16384;
inline constexpr int max_samples_per_side = 8;
inline constexpr std::uint64_t max_framebuffer_samples = std::uint64_t{1} << 27;

// Storage starting on a cache line: threads shade neighbouring tiles at the
// same time, and a tile edge that fell inside a cache line would bounce that
// line between their cores on every row of every triangle.
template <class T>
struct CacheLineAllocator {
  using value_type = T;
  static constexpr std::align_val_t alignment{64};
  CacheLineAllocator() = default;
  template <class U>
  CacheLineAllocator(const CacheLineAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), alignment)); }
  void deallocate(T* p, std::size_t) { ::operator delete(p, alignment); }
  friend bool operator==(const CacheLineAllocator&, const CacheLineAllocator&) { return true; }
};

// glAccum's operations.
enum class AccumOp { accum, load, add, mult, return_ };

class Framebuffer {
 public:
  // Refuses sizes beyond the limits above (each side, and width * height * samples^2).
  static Result<Framebuffer> create(int width, int height, int samples_per_side = 1);

  [[nodiscard]] int width() const { return width_; }    // in samples
  [[nodiscard]] int height() const { return height_; }  // in samples
  [[nodiscard]] int samples_per_side() const { return samples_; }

  void clear(const glm::vec4& color, float depth = 1.0f);

  // The optional planes, cleared to 0 when added.
  void add_stencil();
  void add_accum();
  [[nodiscard]] bool has_stencil() const { return !stencil_.empty(); }
  [[nodiscard]] bool has_accum() const { return !accum_.empty(); }
  // Row y of the stencil plane (only with one).
  std::uint8_t* stencil_row(int y) { return stencil_.data() + static_cast<std::size_t>(y) * width_; }
  [[nodiscard]] std::uint8_t stencil_at(int x, int y) const { return stencil_[static_cast<std::size_t>(y) * width_ + x]; }
  // Row y of the accumulation plane, RGBA per sample (only with one).
  std::int16_t* accum_row(int y) { return accum_.data() + static_cast<std::size_t>(y) * width_ * 4; }

  // The clears of the optional planes over samples [x0, x1) x [y0, y1):
  // the stencil keeps the bits outside write_mask; the accumulation colour
  // is clamped to [-1, 1].
  void clear_stencil(int x0, int y0, int x1, int y1, std::uint8_t value, std::uint8_t write_mask);
  void clear_accum(int x0, int y0, int x1, int y1, const glm::vec4& color);
  // glAccum over samples [x0, x1) x [y0, y1) with Mesa's arithmetic on the
  // 16-bit plane (values truncated towards zero, sums wrapping as its
  // GLshort stores do), which holds linear values of the sRGB-encoded
  // colour plane as Mesa's llvmpipe windows do (see framebuffer.cpp);
  // return_ writes the colour plane through write_mask (glColorMask as packed bits).
  void accumulate(AccumOp op, float value, int x0, int y0, int x1, int y1, std::uint32_t write_mask);

  std::uint32_t* color_row(int y) { return color_.data() + static_cast<std::size_t>(y) * width_; }
  float* depth_row(int y) { return depth_.data() + static_cast<std::size_t>(y) * width_; }
  [[nodiscard]] std::uint32_t color_at(int x, int y) const { return color_[static_cast<std::size_t>(y) * width_ + x]; }
  [[nodiscard]] float depth_at(int x, int y) const { return depth_[static_cast<std::size_t>(y) * width_ + x]; }

  // The picture at output resolution, samples box-filtered, row 0 at the top.
  [[nodiscard]] Image8 resolve(int channels = 3) const;

 private:
  int width_ = 0, height_ = 0, samples_ = 1;
  std::vector<std::uint32_t, CacheLineAllocator<std::uint32_t>> color_;  // R | G << 8 | B << 16 | A << 24
  std::vector<float, CacheLineAllocator<float>> depth_;
  std::vector<std::uint8_t, CacheLineAllocator<std::uint8_t>> stencil_;
  std::vector<std::int16_t> accum_;
};

inline std::uint32_t pack_rgba8(const glm::vec4& c) {
  return std::uint32_t{to_unorm8(c.r)} | std::uint32_t{to_unorm8(c.g)} << 8 | std::uint32_t{to_unorm8(c.b)} << 16 |
         std::uint32_t{to_unorm8(c.a)} << 24;
}

// A packed pixel after writing value with a glColorMask write mask: the
// bits outside the mask keep pixel's.
inline std::uint32_t write_masked(std::uint32_t pixel, std::uint32_t value, std::uint32_t mask) {
  return (value & mask) | (pixel & ~mask);
}

inline glm::vec4 unpack_rgba8(std::uint32_t c) {
  return glm::vec4(float(c & 0xffu), float((c >> 8) & 0xffu), float((c >> 16) & 0xffu), float(c >> 24)) / 255.0f;
}

}  // namespace glint::render
