#include <glint/core/jpeg.h>

#include <csetjmp>
#include <cstdio>
#include <memory>

#include <jpeglib.h>

#include <glint/core/file.h>
#include <glint/core/input_file.h>

namespace glint {
namespace {

// libjpeg reports fatal errors through error_exit, which must not return:
// it jumps back to the call, which then cleans up and returns an error.
struct ErrorManager {
  jpeg_error_mgr base;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void jump_on_error(j_common_ptr info) {
  auto* manager = reinterpret_cast<ErrorManager*>(info->err);
  (*info->err->format_message)(info, manager->message);
  std::longjmp(manager->jump, 1);
}

void ignore_message(j_common_ptr, int) {}

}  // namespace

Result<Image8> read_jpeg(const std::string& path) {
  auto opened = open_regular_file(path);
  if (!opened) return opened.error();
  InputFile file = std::move(*opened);
  jpeg_decompress_struct info{};
  ErrorManager errors{};
  info.err = jpeg_std_error(&errors.base);
  errors.base.error_exit = jump_on_error;
  errors.base.emit_message = ignore_message;
  // Declared before setjmp so that a longjmp does not skip their cleanup.
  Image8 image;
  if (setjmp(errors.jump)) {
    jpeg_destroy_decompress(&info);
    return make_error(std::string("corrupt or unsupported JPEG: ") + errors.message, path);
  }
  jpeg_create_decompress(&info);
  jpeg_stdio_src(&info, file.get());
  jpeg_read_header(&info, TRUE);
  if (std::size_t{info.image_width} * info.image_height > max_image_pixels) {
    const std::string size = std::to_string(info.image_width) + " x " + std::to_string(info.image_height);
    jpeg_destroy_decompress(&info);
    return make_error("image is too large (" + size + "; the limit is " + std::to_string(max_image_pixels) + " pixels)",
                      path);
  }
  info.out_color_space = info.num_components == 1 ? JCS_GRAYSCALE : JCS_RGB;
  jpeg_start_decompress(&info);
  image = Image8(int(info.output_width), int(info.output_height), int(info.output_components));
  while (info.output_scanline < info.output_height) {
    JSAMPROW row = image.row(int(info.output_scanline)).data();
    jpeg_read_scanlines(&info, &row, 1);
  }
  jpeg_finish_decompress(&info);
  jpeg_destroy_decompress(&info);
  return image;
}

Status write_jpeg(const std::string& path, const Image8& image, int quality) {
  if (image.width <= 0 || image.height <= 0 || (image.channels != 1 && image.channels != 3))
    return make_error("JPEG holds grey or RGB images, not " + std::to_string(image.channels) + " channels", path);
  if (image.width > JPEG_MAX_DIMENSION || image.height > JPEG_MAX_DIMENSION)
    return make_error("JPEG images are at most " + std::to_string(JPEG_MAX_DIMENSION) + " pixels per side", path);
  if (quality < 1 || quality > 100) return make_error("JPEG quality must be in 1..100", path);
  return write_file_atomically(path, [&](std::FILE* file) -> Status {
    jpeg_compress_struct info{};
    ErrorManager errors{};
    info.err = jpeg_std_error(&errors.base);
    errors.base.error_exit = jump_on_error;
    errors.base.emit_message = ignore_message;
    if (setjmp(errors.jump)) {
      jpeg_destroy_compress(&info);
      return make_error(std::string("libjpeg failed while writing: ") + errors.message, path);
    }
    jpeg_create_compress(&info);
    jpeg_stdio_dest(&info, file);
    info.image_width = JDIMENSION(image.width);
    info.image_height = JDIMENSION(image.height);
    info.input_components = image.channels;
    info.in_color_space = image.channels == 1 ? JCS_GRAYSCALE : JCS_RGB;
    jpeg_set_defaults(&info);
    jpeg_set_quality(&info, quality, TRUE);
    jpeg_start_compress(&info, TRUE);
    for (int y = 0; y < image.height; ++y) {
      auto row = const_cast<JSAMPLE*>(image.row(y).data());
      jpeg_write_scanlines(&info, &row, 1);
    }
    jpeg_finish_compress(&info);
    jpeg_destroy_compress(&info);
    return {};
  });
}

}  // namespace glint
