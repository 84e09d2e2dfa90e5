#include <glint/core/image_file.h>

#include <cstdio>
#include <memory>

#include <glint/core/input_file.h>
#include <glint/core/jpeg.h>
#include <glint/core/png.h>

namespace glint {
namespace {

Image8 rgb_to_rgba(const Image8& image) {
  Image8 out(image.width, image.height, 4);
  const bool grey = image.channels == 1;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* in = image.pixel(x, y);
      std::uint8_t* o = out.pixel(x, y);
      o[0] = in[0];
      o[1] = grey ? in[0] : in[1];
      o[2] = grey ? in[0] : in[2];
      o[3] = 255;
    }
  return out;
}

}  // namespace

Result<Image8> read_image_rgba8(const std::string& path) {
  unsigned char signature[8] = {};
  {
    auto file = open_regular_file(path);
    if (!file) return file.error();
    if (std::fread(signature, 1, sizeof signature, file->get()) < 3)
      return make_error("not a PNG or JPEG image (too short)", path);
  }
  if (signature[0] == 0x89 && signature[1] == 'P' && signature[2] == 'N' && signature[3] == 'G')
    return read_png_rgba8(path);
  if (signature[0] == 0xFF && signature[1] == 0xD8 && signature[2] == 0xFF) {
    auto image = read_jpeg(path);
    if (!image) return image.error();
    return rgb_to_rgba(*image);
  }
  return make_error("not a PNG or JPEG image (glint reads textures in those two formats)", path);
}

}  // namespace glint
