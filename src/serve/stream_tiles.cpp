#include "stream_tiles.h"

#include <algorithm>
#include <cstdint>

#include <glint/core/png.h>

namespace glint::serve {
namespace {

void append_big_endian(std::string& out, int value) {
  const auto bits = static_cast<std::uint32_t>(value);
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<char>((bits >> shift) & 0xffu));
}

// The values of `rect` of `field`, as a field of its own.
escape::EscapeField copy_rect(const escape::EscapeField& field, const escape::FieldRect& rect) {
  escape::EscapeField out;
  out.width = rect.width;
  out.height = rect.height;
  out.max_iterations = field.max_iterations;
  out.power = field.power;
  const std::size_t pixels = static_cast<std::size_t>(rect.width) * static_cast<std::size_t>(rect.height);
  out.counts.reserve(pixels);
  if (!field.smooth.empty()) out.smooth.reserve(pixels);
  if (!field.distance.empty()) out.distance.reserve(pixels);
  for (int y = rect.y; y < rect.y + rect.height; ++y) {
    const auto begin = static_cast<std::ptrdiff_t>(y) * field.width + rect.x;
    const auto end = begin + rect.width;
    out.counts.insert(out.counts.end(), field.counts.begin() + begin, field.counts.begin() + end);
    if (!field.smooth.empty())
      out.smooth.insert(out.smooth.end(), field.smooth.begin() + begin, field.smooth.begin() + end);
    if (!field.distance.empty())
      out.distance.insert(out.distance.end(), field.distance.begin() + begin, field.distance.begin() + end);
  }
  return out;
}

}  // namespace

TileGatherer::TileGatherer(int width, int height)
    : width_(width), height_(height), blocks_x_((width + stream_tile_side - 1) / stream_tile_side) {
  const int blocks_y = (height + stream_tile_side - 1) / stream_tile_side;
  remaining_.resize(static_cast<std::size_t>(blocks_x_) * static_cast<std::size_t>(blocks_y));
  for (int by = 0; by < blocks_y; ++by) {
    for (int bx = 0; bx < blocks_x_; ++bx) {
      const int w = std::min(stream_tile_side, width - bx * stream_tile_side);
      const int h = std::min(stream_tile_side, height - by * stream_tile_side);
      remaining_[static_cast<std::size_t>(by * blocks_x_ + bx)] = w * h;
    }
  }
}

std::vector<FinishedTile> TileGatherer::add(const escape::EscapeField& field, const escape::FieldRect& rect) {
  std::vector<FinishedTile> finished;
  const int x_end = std::min(rect.x + rect.width, width_), y_end = std::min(rect.y + rect.height, height_);
  for (int by = std::max(0, rect.y) / stream_tile_side; by * stream_tile_side < y_end; ++by) {
    for (int bx = std::max(0, rect.x) / stream_tile_side; bx * stream_tile_side < x_end; ++bx) {
      const escape::FieldRect block{bx * stream_tile_side, by * stream_tile_side,
                                    std::min(stream_tile_side, width_ - bx * stream_tile_side),
                                    std::min(stream_tile_side, height_ - by * stream_tile_side)};
      const int overlap_w = std::min(x_end, block.x + block.width) - std::max(rect.x, block.x);
      const int overlap_h = std::min(y_end, block.y + block.height) - std::max(rect.y, block.y);
      if (overlap_w <= 0 || overlap_h <= 0) continue;
      int& remaining = remaining_[static_cast<std::size_t>(by * blocks_x_ + bx)];
      remaining -= overlap_w * overlap_h;
      if (remaining == 0) finished.push_back({block, copy_rect(field, block)});
    }
  }
  return finished;
}

escape::ColorParams tile_coloring(const escape::ColorParams& picture, const escape::EscapeField& preview) {
  escape::ColorParams coloring = picture;
  if (coloring.mode == escape::Coloring::range && !coloring.range) coloring.range = escaped_range(preview);
  if (coloring.mode == escape::Coloring::equalised && !coloring.equalised_values) {
    std::vector<double> values = escaped_values(preview);
    if (!values.empty()) coloring.equalised_values = std::move(values);
  }
  return coloring;
}

Result<std::string> tile_payload(const FinishedTile& tile, const color::Palette& palette,
                                 const escape::ColorParams& coloring) {
  auto image = escape::color_field8(tile.values, palette, coloring);
  if (!image) return image.error();
  auto png = encode_png(*image, stream_png_level);
  if (!png) return png.error();
  std::string payload;
  payload.reserve(16 + png->size());
  for (int value : {tile.rect.x, tile.rect.y, tile.rect.width, tile.rect.height}) append_big_endian(payload, value);
  return payload + *png;
}

}  // namespace glint::serve
