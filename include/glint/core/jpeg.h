#pragma once
// JPEG input and output through libjpeg (Debian's libjpeg-turbo), for
// textures: model files name JPEG images as often as PNG ones.

#include <string>

#include <glint/core/image.h>
#include <glint/core/result.h>

namespace glint {

// Reads a baseline or progressive JPEG as 8-bit grey (1 channel) or RGB (3);
// CMYK and other colour spaces are converted to RGB by libjpeg. An image of
// more than max_image_pixels (image.h) is refused from its header.
Result<Image8> read_jpeg(const std::string& path);

// Writes a grey (1 channel) or RGB (3 channels) image; quality 1 to 100.
Status write_jpeg(const std::string& path, const Image8& image, int quality = 90);

}  // namespace glint
