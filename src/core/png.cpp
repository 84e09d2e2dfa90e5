#include <glint/core/png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <vector>

#include <png.h>

#include <glint/core/file.h>
#include <glint/core/input_file.h>

namespace glint {
namespace {

int png_color_type(int channels) {
  switch (channels) {
    case 1: return PNG_COLOR_TYPE_GRAY;
    case 2: return PNG_COLOR_TYPE_GRAY_ALPHA;
    case 3: return PNG_COLOR_TYPE_RGB;
    default: return PNG_COLOR_TYPE_RGB_ALPHA;
  }
}

// libpng reports through these, never on standard error: an error is kept
// and jumps back to the setjmp; warnings are dropped.
struct PngErrors {
  std::jmp_buf jump;
  char message[200] = "";
};

extern "C" [[noreturn]] void keep_error(png_structp png, png_const_charp message) {
  auto* errors = static_cast<PngErrors*>(png_get_error_ptr(png));
  std::snprintf(errors->message, sizeof errors->message, "%s", message);
  std::longjmp(errors->jump, 1);
}

extern "C" void ignore_warning(png_structp, png_const_charp) {}

// Where a PNG's bytes go, with the system's cause of a failed write.
struct PngSink {
  std::FILE* file = nullptr;
  int error_number = 0;
};

extern "C" void write_to_sink(png_structp png, png_bytep data, png_size_t length) {
  auto* sink = static_cast<PngSink*>(png_get_io_ptr(png));
  if (std::fwrite(data, 1, length, sink->file) != length) {
    sink->error_number = errno;
    png_error(png, "write failed");
  }
}

extern "C" void flush_sink(png_structp png) {
  auto* sink = static_cast<PngSink*>(png_get_io_ptr(png));
  if (std::fflush(sink->file) != 0) {
    sink->error_number = errno;
    png_error(png, "write failed");
  }
}

// Encodes the PNG whose rows come from row(y), top to bottom (a pointer to
// row y's samples, native order, valid until the next call), into `file`;
// errors are located at `where`; `level` is zlib's compression level.
Status write_png_rows(std::FILE* file, int width, int height, int channels, int bit_depth,
                      const std::function<Result<const void*>(int y)>& row, const std::string& where,
                      int level = 6) {
  PngErrors errors;
  PngSink sink{file, 0};
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &errors, keep_error, ignore_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    return make_error("out of memory while writing PNG", where);
  }
  if (setjmp(errors.jump)) {
    png_destroy_write_struct(&png, &info);
    if (sink.error_number != 0) return make_error(errno_text(sink.error_number), where);
    return make_error(std::string("libpng failed while writing: ") + errors.message, where);
  }
  png_set_write_fn(png, &sink, write_to_sink, flush_sink);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), bit_depth,
               png_color_type(channels), PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, level);
  // Quick levels try one row filter (Sub) instead of all five: libpng's
  // adaptive choice costs more than zlib's level 1 itself.
  if (level <= 2) png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_write_info(png, info);
  if (bit_depth == 16) png_set_swap(png);  // PNG is big-endian; our samples are native
  for (int y = 0; y < height; ++y) {
    auto samples = row(y);
    if (!samples) {  // returned, not thrown through libpng's longjmp
      png_destroy_write_struct(&png, &info);
      return samples.error();
    }
    png_write_row(png, static_cast<png_const_bytep>(*samples));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return {};
}

// The same, into the file at `path`, put in place only when complete.
Status write_png_rows(const std::string& path, int width, int height, int channels, int bit_depth,
                      const std::function<Result<const void*>(int y)>& row) {
  if (width <= 0 || height <= 0 || channels < 1 || channels > 4 || (bit_depth != 8 && bit_depth != 16))
    return make_error("cannot write an empty image", path);
  return write_file_atomically(
      path, [&](std::FILE* file) { return write_png_rows(file, width, height, channels, bit_depth, row, path); });
}

template <class Sample>
std::function<Result<const void*>(int y)> image_rows(const Image<Sample>& image) {
  return [&image](int y) -> Result<const void*> { return static_cast<const void*>(image.row(y).data()); };
}

template <class Sample>
Status write_png_image(const std::string& path, const Image<Sample>& image) {
  if (image.width <= 0 || image.height <= 0 || image.channels < 1 || image.channels > 4)
    return make_error("cannot write an empty image", path);
  return write_png_rows(path, image.width, image.height, image.channels, int(sizeof(Sample)) * 8, image_rows(image));
}

// A regular file that starts with PNG's signature, positioned after it.
Result<InputFile> open_png(const std::string& path) {
  auto opened = open_regular_file(path);
  if (!opened) return opened.error();
  unsigned char signature[8] = {};
  if (std::fread(signature, 1, 8, opened->get()) != 8 || png_sig_cmp(signature, 0, 8) != 0)
    return make_error("not a PNG file", path);
  return opened;
}

// libpng reads the rest of `file` (its signature already read), refusing
// images over 65536 pixels a side before it allocates for them.
void start_reading(png_structp png, std::FILE* file) {
  png_init_io(png, file);
  png_set_sig_bytes(png, 8);
  png_set_user_limits(png, 1u << 16, 1u << 16);
}

}  // namespace

Status write_png(const std::string& path, const Image8& image) { return write_png_image(path, image); }

Status write_png_streamed(const std::string& path, int width, int height, int channels, int bit_depth,
                          const std::function<Result<std::vector<std::uint8_t>>(int first_row)>& band) {
  const std::size_t row_bytes =
      static_cast<std::size_t>(width) * static_cast<std::size_t>(channels) * static_cast<std::size_t>(bit_depth / 8);
  std::vector<std::uint8_t> samples;
  int band_first = 0, band_rows = 0;
  return write_png_rows(path, width, height, channels, bit_depth, [&](int y) -> Result<const void*> {
    if (y >= band_first + band_rows) {
      auto next = band(y);
      if (!next) return next.error();
      if (next->empty() || row_bytes == 0 || next->size() % row_bytes != 0 ||
          next->size() / row_bytes > static_cast<std::size_t>(height - y))
        return make_error("a band of " + std::to_string(next->size()) + " bytes is not whole rows of " +
                              std::to_string(row_bytes) + " within the image",
                          path);
      samples = std::move(*next);
      band_first = y;
      band_rows = static_cast<int>(samples.size() / row_bytes);
    }
    return static_cast<const void*>(samples.data() + static_cast<std::size_t>(y - band_first) * row_bytes);
  });
}
Status write_png(const std::string& path, const Image16& image) { return write_png_image(path, image); }

template <class Sample>
Result<std::string> encode_png_image(const Image<Sample>& image, int level) {
  if (image.width <= 0 || image.height <= 0 || image.channels < 1 || image.channels > 4)
    return make_error("cannot encode an empty image");
  if (level < 0 || level > 9) return make_error("expected a compression level from 0 to 9");
  char* buffer = nullptr;
  std::size_t size = 0;
  std::FILE* memory = open_memstream(&buffer, &size);
  if (memory == nullptr) return make_error("out of memory while encoding PNG");
  const Status written = write_png_rows(memory, image.width, image.height, image.channels, int(sizeof(Sample)) * 8,
                                        image_rows(image), "", level);
  const bool closed = std::fclose(memory) == 0;
  std::string bytes = written && closed ? std::string(buffer, size) : std::string();
  std::free(buffer);
  if (!written) return written.error();
  if (!closed) return make_error("out of memory while encoding PNG");
  return bytes;
}

Result<std::string> encode_png(const Image8& image, int level) { return encode_png_image(image, level); }
Result<std::string> encode_png(const Image16& image, int level) { return encode_png_image(image, level); }

Result<PngHeader> read_png_header(const std::string& path) {
  auto opened = open_png(path);
  if (!opened) return opened.error();
  InputFile file = std::move(*opened);
  PngErrors errors;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &errors, keep_error, ignore_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return make_error("out of memory while reading PNG", path);
  }
  if (setjmp(errors.jump)) {
    png_destroy_read_struct(&png, &info, nullptr);
    return make_error("corrupt or truncated PNG", path);
  }
  start_reading(png, file.get());
  png_read_info(png, info);
  png_set_expand(png);  // as read_png does, so that channels and depth are what it returns
  png_read_update_info(png, info);
  PngHeader header;
  header.width = static_cast<int>(png_get_image_width(png, info));
  header.height = static_cast<int>(png_get_image_height(png, info));
  header.channels = png_get_channels(png, info);
  header.bit_depth = png_get_bit_depth(png, info);
  png_destroy_read_struct(&png, &info, nullptr);
  return header;
}

Result<std::variant<Image8, Image16>> read_png(const std::string& path, std::size_t max_pixels) {
  auto opened = open_png(path);
  if (!opened) return opened.error();
  InputFile file = std::move(*opened);

  PngErrors errors;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &errors, keep_error, ignore_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return make_error("out of memory while reading PNG", path);
  }
  // Declared before setjmp so that a longjmp does not skip their cleanup.
  std::variant<Image8, Image16> result;
  if (setjmp(errors.jump)) {
    png_destroy_read_struct(&png, &info, nullptr);
    return make_error("corrupt or truncated PNG", path);
  }
  start_reading(png, file.get());
  png_read_info(png, info);
  const std::size_t pixels = std::size_t{png_get_image_width(png, info)} * png_get_image_height(png, info);
  if (pixels > max_pixels) {
    const std::string size =
        std::to_string(png_get_image_width(png, info)) + " x " + std::to_string(png_get_image_height(png, info));
    png_destroy_read_struct(&png, &info, nullptr);
    return make_error("image is too large (" + size + "; the limit is " + std::to_string(max_pixels) + " pixels)",
                      path);
  }
  png_set_expand(png);  // palette -> RGB, low-bit grey -> 8 bits, tRNS -> alpha
  png_set_swap(png);    // 16-bit samples to native (little-endian) order
  png_read_update_info(png, info);

  const auto width = static_cast<int>(png_get_image_width(png, info));
  const auto height = static_cast<int>(png_get_image_height(png, info));
  const int channels = png_get_channels(png, info);
  const int depth = png_get_bit_depth(png, info);
  auto read_rows = [&](auto& image) {
    for (int y = 0; y < height; ++y) png_read_row(png, reinterpret_cast<png_bytep>(image.row(y).data()), nullptr);
  };
  if (depth == 16) {
    result = Image16(width, height, channels);
    read_rows(std::get<Image16>(result));
  } else {
    result = Image8(width, height, channels);
    read_rows(std::get<Image8>(result));
  }
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return result;
}

Result<Image8> read_png_rgba8(const std::string& path, std::size_t max_pixels) {
  auto decoded = read_png(path, max_pixels);
  if (!decoded) return decoded.error();
  Image8 out;
  std::visit(
      [&](const auto& image) {
        out = Image8(image.width, image.height, 4);
        constexpr bool wide = sizeof(image.samples[0]) == 2;
        for (int y = 0; y < image.height; ++y) {
          for (int x = 0; x < image.width; ++x) {
            const auto* in = image.pixel(x, y);
            std::uint8_t* o = out.pixel(x, y);
            auto get = [&](int c) -> std::uint8_t {
              if constexpr (wide)
                return static_cast<std::uint8_t>((in[c] * 255u + 32767u) / 65535u);
              else
                return static_cast<std::uint8_t>(in[c]);
            };
            const bool grey = image.channels <= 2;
            o[0] = get(0);
            o[1] = grey ? get(0) : get(1);
            o[2] = grey ? get(0) : get(2);
            o[3] = (image.channels == 2) ? get(1) : (image.channels == 4 ? get(3) : 255);
          }
        }
      },
      *decoded);
  return out;
}

}  // namespace glint
