#include <glint/render/framebuffer.h>

#include <algorithm>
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
