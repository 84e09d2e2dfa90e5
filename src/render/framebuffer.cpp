#include <glint/render/framebuffer.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace glint::render {

Result<Framebuffer> Framebuffer::create(int width, int height, int samples_per_side) {
  if (width < 1 || height < 1 || width > max_image_side || height > max_image_side)
    return make_error("image size " + std::to_string(width) + "x" + std::to_string(height) + " is outside 1x1 .. " +
                      std::to_string(max_image_side) + "x" + std::to_string(max_image_side));
  if (samples_per_side < 1 || samples_per_side > max_samples_per_side)
    return make_error("samples must be between 1 and " + std::to_string(max_samples_per_side) + ", got " +
                      std::to_string(samples_per_side));
  const std::uint64_t total =
      std::uint64_t(width) * std::uint64_t(height) * std::uint64_t(samples_per_side) * std::uint64_t(samples_per_side);
  if (total > max_framebuffer_samples)
    return make_error("image of " + std::to_string(width) + "x" + std::to_string(height) + " with " +
                      std::to_string(samples_per_side) + "x" + std::to_string(samples_per_side) + " samples needs " +
                      std::to_string(total) + " samples, over the limit of " + std::to_string(max_framebuffer_samples));
  Framebuffer fb;
  fb.width_ = width * samples_per_side;
  fb.height_ = height * samples_per_side;
  fb.samples_ = samples_per_side;
  fb.color_.assign(total, 0);
  fb.depth_.assign(total, 1.0f);
  return fb;
}

void Framebuffer::clear(const glm::vec4& color, float depth) {
  std::fill(color_.begin(), color_.end(), pack_rgba8(color));
  std::fill(depth_.begin(), depth_.end(), std::clamp(depth, 0.0f, 1.0f));
}

void Framebuffer::add_stencil() { stencil_.assign(color_.size(), 0); }

void Framebuffer::add_accum() { accum_.assign(color_.size() * 4, 0); }

void Framebuffer::clear_stencil(int x0, int y0, int x1, int y1, std::uint8_t value, std::uint8_t write_mask) {
  const auto kept = static_cast<std::uint8_t>(~write_mask);
  for (int y = y0; y < y1; ++y) {
    std::uint8_t* row = stencil_row(y);
    for (int x = x0; x < x1; ++x) row[x] = static_cast<std::uint8_t>((row[x] & kept) | (value & write_mask));
  }
}

namespace {

// Mesa's FLOAT_TO_SHORT: ((int)(65535 x) - 1) / 2.
std::int16_t float_to_short(float x) { return static_cast<std::int16_t>((static_cast<int>(65535.0f * x) - 1) / 2); }

// What a C assignment to a GLshort stores: the value modulo 2^16.
std::int16_t wrap_short(int value) { return static_cast<std::int16_t>(static_cast<std::uint16_t>(value)); }

// Mesa's llvmpipe windows have an sRGB-capable colour buffer, and its
// glAccum converts through the buffer's format whatever GL_FRAMEBUFFER_SRGB
// says: the red, green and blue it reads are decoded from sRGB to linear,
// and those it returns encoded back (alpha as it is). Reproduced on purpose,
// so that accumulated pictures match Mesa's.
float srgb_to_linear(float c) {
  return c <= 0.04045f ? c / 12.92f : float(std::pow((double(c) + 0.055) / 1.055, 2.4));
}
float linear_to_srgb(float c) {
  if (!(c > 0.0f)) return 0.0f;
  if (c >= 1.0f) return 1.0f;
  return c <= 0.0031308f ? c * 12.92f : float(1.055 * std::pow(double(c), 1.0 / 2.4) - 0.055);
}

}  // namespace

void Framebuffer::clear_accum(int x0, int y0, int x1, int y1, const glm::vec4& color) {
  std::int16_t value[4];
  for (int k = 0; k < 4; ++k) value[k] = float_to_short(std::clamp(color[k], -1.0f, 1.0f));
  for (int y = y0; y < y1; ++y) {
    std::int16_t* row = accum_row(y);
    for (int x = x0; x < x1; ++x) std::copy_n(value, 4, row + 4 * x);
  }
}

void Framebuffer::accumulate(AccumOp op, float value, int x0, int y0, int x1, int y1, std::uint32_t write_mask) {
  // Mesa skips the operations that would change nothing.
  if ((op == AccumOp::add || op == AccumOp::accum) && value == 0.0f) return;
  if (op == AccumOp::mult && value == 1.0f) return;
  const auto increment = static_cast<std::int16_t>(value * 32767.0f);
  const float load_scale = value * 32767.0f;
  const float return_scale = value / 32767.0f;
  for (int y = y0; y < y1; ++y) {
    std::int16_t* acc = accum_row(y);
    std::uint32_t* colors = color_row(y);
    for (int x = x0; x < x1; ++x) {
      std::int16_t* a = acc + 4 * x;
      switch (op) {
        case AccumOp::add:
          for (int k = 0; k < 4; ++k) a[k] = wrap_short(a[k] + increment);
          break;
        case AccumOp::mult:
          for (int k = 0; k < 4; ++k) a[k] = static_cast<std::int16_t>(float(a[k]) * value);
          break;
        case AccumOp::accum:
        case AccumOp::load: {
          const std::uint32_t c = colors[x];
          for (int k = 0; k < 4; ++k) {
            const float stored = float((c >> (8 * k)) & 0xffu) / 255.0f;
            const float channel = k < 3 ? srgb_to_linear(stored) : stored;
            const auto term = static_cast<std::int16_t>(channel * load_scale);
            a[k] = op == AccumOp::load ? term : wrap_short(a[k] + term);
          }
          break;
        }
        case AccumOp::return_: {
          const glm::vec4 c{linear_to_srgb(float(a[0]) * return_scale), linear_to_srgb(float(a[1]) * return_scale),
                            linear_to_srgb(float(a[2]) * return_scale), float(a[3]) * return_scale};
          colors[x] = write_masked(colors[x], pack_rgba8(c), write_mask);
          break;
        }
      }
    }
  }
}

Image8 Framebuffer::resolve(int channels) const {
  const int out_width = width_ / samples_;
  const int out_height = height_ / samples_;
  Image8 image(out_width, out_height, channels);
  const int count = samples_ * samples_;
  for (int y = 0; y < out_height; ++y) {
    const int source_top = (out_height - 1 - y) * samples_;  // GL rows run bottom-up
    for (int x = 0; x < out_width; ++x) {
      unsigned sums[4] = {0, 0, 0, 0};
      for (int sy = 0; sy < samples_; ++sy) {
        for (int sx = 0; sx < samples_; ++sx) {
          const std::uint32_t c = color_at(x * samples_ + sx, source_top + sy);
          for (int k = 0; k < 4; ++k) sums[k] += (c >> (8 * k)) & 0xffu;
        }
      }
      std::uint8_t* out = image.pixel(x, y);
      for (int k = 0; k < channels; ++k)
        out[k] = static_cast<std::uint8_t>((sums[k] + static_cast<unsigned>(count) / 2) / static_cast<unsigned>(count));
    }
  }
  return image;
}

}  // namespace glint::render
