#include "image_size.h"

#include <glint/core/text.h>
#include <glint/render/framebuffer.h>

namespace glint::cli {

Status parse_image_size(const std::string& text, const std::string& flag, int& width, int& height) {
  auto size = glint::parse_image_size(text, render::max_image_side);
  if (!size) return with_location(size.error(), flag);
  width = size->width;
  height = size->height;
  return {};
}

}  // namespace glint::cli
