#include <glint/media/exr.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <limits>
#include <optional>
#include <vector>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfInputFile.h>
#include <ImfIntAttribute.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>
#include <half.h>
#include <openexr.h>

#include <glint/color/srgb.h>
#include <glint/core/file.h>

namespace glint::media {
namespace {

namespace Imf = OPENEXR_IMF_NAMESPACE;
using escape::EscapeField;
using escape::never_escaped;

// OpenEXR writes its line offset table last, seeking back to it, so the file
// is built in memory and handed to write_file_atomically whole (a stream,
// such as standard output, cannot seek).
class MemoryStream : public Imf::OStream {
 public:
  MemoryStream() : Imf::OStream("memory") {}
  void write(const char c[], int n) override {
    const std::size_t end = position_ + static_cast<std::size_t>(n);
    if (end > bytes.size()) bytes.resize(end);
    std::memcpy(bytes.data() + position_, c, static_cast<std::size_t>(n));
    position_ = end;
  }
  std::uint64_t tellp() override { return position_; }
  void seekp(std::uint64_t position) override { position_ = static_cast<std::size_t>(position); }

  std::vector<char> bytes;

 private:
  std::size_t position_ = 0;
};

// The direction in which the smooth count falls fastest at pixel (x, y),
// x right and y down: away from the set. Central differences where both
// neighbours escaped, one-sided where one did, 0 along an axis where none did.
std::pair<double, double> outward_direction(const EscapeField& field, int x, int y) {
  auto mu = [&](int px, int py) -> std::optional<double> {
    if (px < 0 || py < 0 || px >= field.width || py >= field.height) return std::nullopt;
    const std::size_t i =
        static_cast<std::size_t>(py) * static_cast<std::size_t>(field.width) + static_cast<std::size_t>(px);
    if (field.counts[i] == never_escaped) return std::nullopt;
    return static_cast<double>(field.smooth[i]);
  };
  auto slope = [&](std::optional<double> before, std::optional<double> here, std::optional<double> after) {
    if (before && after) return 0.5 * (*after - *before);
    if (after) return *after - *here;
    if (before) return *here - *before;
    return 0.0;
  };
  const auto here = mu(x, y);
  const double gx = slope(mu(x - 1, y), here, mu(x + 1, y));
  const double gy = slope(mu(x, y - 1), here, mu(x, y + 1));
  const double length = std::hypot(gx, gy);
  if (!(length > 0) || !std::isfinite(length)) return {1.0, 0.0};
  return {-gx / length, -gy / length};
}

// The length read back is float(hypot(DEX, DEY)); the larger component is
// stepped an ulp at a time (each step moves the length by at most an ulp of
// it) until that is the distance again.
std::pair<float, float> directional_distance(float distance, std::pair<double, double> direction) {
  float dx = static_cast<float>(distance * direction.first);
  float dy = static_cast<float>(distance * direction.second);
  float& larger = std::fabs(dx) >= std::fabs(dy) ? dx : dy;
  const float sign = larger < 0 ? -1.0f : 1.0f;
  auto length = [&] { return static_cast<float>(std::hypot(static_cast<double>(dx), static_cast<double>(dy))); };
  for (int step = 0; step < 8 && length() != distance; ++step) {
    const float magnitude = std::fabs(larger);
    const float next = length() < distance ? std::nextafter(magnitude, std::numeric_limits<float>::infinity())
                                           : std::nextafter(magnitude, 0.0f);
    larger = sign * next;
  }
  return {dx, dy};
}

template <class Sample>
Status write_exr(const std::string& path, const EscapeField& field, const Image<Sample>& image,
                 const std::string& view_text) {
  const std::size_t pixels = field.counts.size();
  if (field.width <= 0 || field.height <= 0 ||
      pixels != static_cast<std::size_t>(field.width) * static_cast<std::size_t>(field.height))
    return make_error("the field's counts do not match its size", path);
  if (image.width != field.width || image.height != field.height || image.channels != 3)
    return make_error("the image is not the field's size in RGB", path);
  if (field.max_iterations > static_cast<std::uint32_t>(std::numeric_limits<int>::max()) - exr_iterations_bias)
    return make_error("Iterations too large for an int attribute", path);
  const bool smooth = field.smooth.size() == pixels;
  const bool phase = field.phase.size() == pixels;
  const bool distance = field.distance.size() == pixels && smooth;

  std::vector<half> rgb(3 * pixels);
  constexpr double full = static_cast<double>(std::numeric_limits<Sample>::max());
  for (std::size_t k = 0; k < rgb.size(); ++k)
    rgb[k] = half(static_cast<float>(color::srgb_to_linear(static_cast<double>(image.samples[k]) / full)));
  std::vector<std::uint32_t> n(pixels);
  std::vector<float> nf(smooth ? pixels : 0), t(phase ? pixels : 0), dex(distance ? pixels : 0),
      dey(distance ? pixels : 0);
  for (int y = 0; y < field.height; ++y) {
    for (int x = 0; x < field.width; ++x) {
      const std::size_t i =
          static_cast<std::size_t>(y) * static_cast<std::size_t>(field.width) + static_cast<std::size_t>(x);
      const std::uint32_t count = field.counts[i];
      if (count == never_escaped) {
        n[i] = exr_never_escaped;  // NF, T, DEX, DEY stay 0
        continue;
      }
      if (smooth) {
        // Exact: a float minus its whole part is a float. mu stays far above -bias.
        const double whole = std::max(std::floor(static_cast<double>(field.smooth[i])), 1.0 - exr_iterations_bias);
        n[i] = static_cast<std::uint32_t>(whole + exr_iterations_bias);
        nf[i] = static_cast<float>(static_cast<double>(field.smooth[i]) - whole);
      } else {
        n[i] = count + exr_iterations_bias;
      }
      if (phase) t[i] = field.phase[i];
      if (distance) {
        const auto [px, py] = directional_distance(field.distance[i], outward_direction(field, x, y));
        dex[i] = px;
        dey[i] = py;
      }
    }
  }

  MemoryStream stream;
  try {
    Imf::Header header(field.width, field.height);
    header.insert("Iterations", Imf::IntAttribute(static_cast<int>(field.max_iterations)));
    header.insert("IterationsBias", Imf::IntAttribute(static_cast<int>(exr_iterations_bias)));
    if (!view_text.empty()) {
      header.insert("glint", Imf::StringAttribute(view_text));
      header.insert("KallesFraktaler2+", Imf::StringAttribute(view_text));
    }
    Imf::FrameBuffer frame;
    const std::size_t row = static_cast<std::size_t>(field.width);
    auto add = [&](const char* name, Imf::PixelType type, const void* data, std::size_t x_stride) {
      header.channels().insert(name, Imf::Channel(type));
      frame.insert(name, Imf::Slice(type, static_cast<char*>(const_cast<void*>(data)), x_stride, x_stride * row));
    };
    add("R", Imf::HALF, rgb.data() + 0, 3 * sizeof(half));
    add("G", Imf::HALF, rgb.data() + 1, 3 * sizeof(half));
    add("B", Imf::HALF, rgb.data() + 2, 3 * sizeof(half));
    add("N", Imf::UINT, n.data(), sizeof(std::uint32_t));
    if (smooth) add("glint.count", Imf::UINT, field.counts.data(), sizeof(std::uint32_t));
    if (smooth) add("NF", Imf::FLOAT, nf.data(), sizeof(float));
    if (phase) add("T", Imf::FLOAT, t.data(), sizeof(float));
    if (distance) {
      add("DEX", Imf::FLOAT, dex.data(), sizeof(float));
      add("DEY", Imf::FLOAT, dey.data(), sizeof(float));
    }
    Imf::OutputFile file(stream, header, 0);
    file.setFrameBuffer(frame);
    file.writePixels(field.height);
  } catch (const std::exception& e) {
    return make_error(std::string("cannot encode the EXR: ") + e.what(), path);
  }
  return write_file_atomically(path, [&](std::FILE* out) -> Status {
    if (std::fwrite(stream.bytes.data(), 1, stream.bytes.size(), out) != stream.bytes.size())
      return make_error("write failed: " + errno_text(errno), path);
    return {};
  });
}

// What OpenEXR's C core reads from the header alone (it takes no pixel or
// offset-table memory), checked before the C++ reader allocates anything.
Status check_header(const std::string& path, std::size_t max_pixels) {
  exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
  init.error_handler_fn = [](exr_const_context_t, exr_result_t, const char*) {};  // the library never prints
  exr_context_t context = nullptr;
  if (exr_result_t result = exr_start_read(&context, path.c_str(), &init); result != EXR_ERR_SUCCESS) {
    exr_finish(&context);
    return make_error(std::string("not a readable EXR file (") + exr_get_error_code_as_string(result) + ")", path);
  }
  int parts = 0;
  exr_storage_t storage = EXR_STORAGE_LAST_TYPE;
  exr_attr_box2i_t window{};
  const bool read = exr_get_count(context, &parts) == EXR_ERR_SUCCESS &&
                    exr_get_storage(context, 0, &storage) == EXR_ERR_SUCCESS &&
                    exr_get_data_window(context, 0, &window) == EXR_ERR_SUCCESS;
  exr_finish(&context);
  if (!read) return make_error("the EXR header cannot be read", path);
  if (parts != 1) return make_error("a multi-part EXR (" + std::to_string(parts) + " parts); expected one", path);
  if (storage != EXR_STORAGE_SCANLINE && storage != EXR_STORAGE_TILED)
    return make_error("a deep EXR; expected a scanline or tiled image", path);
  const std::int64_t width = std::int64_t{window.max.x} - window.min.x + 1;
  const std::int64_t height = std::int64_t{window.max.y} - window.min.y + 1;
  if (width < 1 || height < 1) return make_error("an empty data window", path);
  if (width > escape::max_image_side || height > escape::max_image_side ||
      static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height) > max_pixels)
    return make_error("the image is " + std::to_string(width) + "x" + std::to_string(height) + ", more than " +
                          std::to_string(max_pixels) + " pixels or " + std::to_string(escape::max_image_side) +
                          " on a side",
                      path);
  return {};
}

// An int or decimal-string attribute (KF and F3 write strings past int's range).
std::optional<std::int64_t> integer_attribute(const Imf::Header& header, const char* name) {
  if (const auto* value = header.findTypedAttribute<Imf::IntAttribute>(name)) return value->value();
  if (const auto* text = header.findTypedAttribute<Imf::StringAttribute>(name)) {
    try {
      std::size_t used = 0;
      const long long parsed = std::stoll(text->value(), &used);
      if (used == text->value().size()) return parsed;
    } catch (const std::exception&) {}
  }
  return std::nullopt;
}

}  // namespace

Status write_escape_exr(const std::string& path, const EscapeField& field, const Image8& image,
                        const std::string& view_text) {
  return write_exr(path, field, image, view_text);
}

Status write_escape_exr(const std::string& path, const EscapeField& field, const Image16& image,
                        const std::string& view_text) {
  return write_exr(path, field, image, view_text);
}

Result<ExrKeyframe> read_escape_exr(const std::string& path, std::size_t max_pixels) {
  GLINT_TRY(check_header(path, max_pixels));
  ExrKeyframe keyframe;
  EscapeField& field = keyframe.field;
  std::vector<std::uint32_t> n0, n1, glint_counts;
  std::vector<float> nf, dex, dey;
  std::optional<std::int64_t> iterations;
  try {
    Imf::InputFile file(path.c_str(), 0);
    const Imf::Header& header = file.header();
    const Imath::Box2i window = header.dataWindow();
    field.width = window.max.x - window.min.x + 1;
    field.height = window.max.y - window.min.y + 1;
    const std::size_t pixels = static_cast<std::size_t>(field.width) * static_cast<std::size_t>(field.height);
    const Imf::ChannelList& channels = header.channels();
    auto uint_channel = [&](const char* name) {
      const Imf::Channel* channel = channels.findChannel(name);
      return channel != nullptr && channel->type == Imf::UINT && channel->xSampling == 1 && channel->ySampling == 1;
    };
    auto float_channel = [&](const char* name) {
      const Imf::Channel* channel = channels.findChannel(name);
      return channel != nullptr && channel->xSampling == 1 && channel->ySampling == 1;
    };
    const bool split = uint_channel("N0") && uint_channel("N1");
    if (!split && !uint_channel("N"))
      return make_error("no iteration count: expected a UINT channel N (or N0 and N1)", path);
    Imf::FrameBuffer frame;
    auto add = [&](const char* name, Imf::PixelType type, auto& values) {
      values.assign(pixels, 0);
      frame.insert(name, Imf::Slice::Make(type, values.data(), window));
    };
    add(split ? "N0" : "N", Imf::UINT, n0);
    if (split) add("N1", Imf::UINT, n1);
    if (uint_channel("glint.count")) add("glint.count", Imf::UINT, glint_counts);
    if (float_channel("NF")) add("NF", Imf::FLOAT, nf);
    if (float_channel("T")) add("T", Imf::FLOAT, field.phase);
    if (float_channel("DEX") && float_channel("DEY")) {
      add("DEX", Imf::FLOAT, dex);
      add("DEY", Imf::FLOAT, dey);
    }
    iterations = integer_attribute(header, "Iterations");
    keyframe.bias = integer_attribute(header, "IterationsBias").value_or(exr_iterations_bias);
    for (const char* name : {"glint", "KallesFraktaler2+"}) {
      if (const auto* text = header.findTypedAttribute<Imf::StringAttribute>(name)) {
        keyframe.view_text = text->value();
        break;
      }
    }
    file.setFrameBuffer(frame);
    if (!file.isComplete()) return make_error("the EXR is truncated (some pixel data is missing)", path);
    file.readPixels(window.min.y, window.max.y);
  } catch (const std::exception& e) {
    return make_error(std::string("cannot read the EXR: ") + e.what(), path);
  }

  const std::size_t pixels = n0.size();
  field.counts.assign(pixels, never_escaped);
  if (!nf.empty()) field.smooth.assign(pixels, 0.0f);
  if (!dex.empty()) field.distance.assign(pixels, 0.0f);
  std::uint32_t largest = 0;
  for (std::size_t i = 0; i < pixels; ++i) {
    const std::uint64_t high = n1.empty() ? 0 : n1[i];
    const std::uint64_t biased = high << 32 | n0[i];
    const bool all_ones = n0[i] == exr_never_escaped && (n1.empty() || n1[i] == exr_never_escaped);
    if (all_ones || (biased == 0 && (nf.empty() || nf[i] == 0.0f))) {
      if (!all_ones) ++keyframe.not_calculated;
      if (!field.phase.empty()) field.phase[i] = 0.0f;
      continue;
    }
    const std::int64_t count = static_cast<std::int64_t>(biased) - keyframe.bias;
    if (count >= static_cast<std::int64_t>(never_escaped) - 1)
      return make_error(
          "pixel " + std::to_string(i) + " has count " + std::to_string(count) + ", beyond glint's 32-bit counts",
          path);
    field.counts[i] =
        glint_counts.empty() ? static_cast<std::uint32_t>(std::max<std::int64_t>(count, 0)) : glint_counts[i];
    if (field.counts[i] == never_escaped)
      return make_error("pixel " + std::to_string(i) + ": glint.count says never escaped, N does not", path);
    largest = std::max(largest, field.counts[i]);
    if (!nf.empty()) field.smooth[i] = static_cast<float>(static_cast<double>(count) + static_cast<double>(nf[i]));
    if (!dex.empty()) {
      const float length = static_cast<float>(std::hypot(static_cast<double>(dex[i]), static_cast<double>(dey[i])));
      field.distance[i] = std::isfinite(length) ? length : 0.0f;
    }
  }
  if (iterations && *iterations >= 1 && *iterations < static_cast<std::int64_t>(never_escaped))
    field.max_iterations = static_cast<std::uint32_t>(*iterations);
  else
    field.max_iterations = largest + 1;
  return keyframe;
}

}  // namespace glint::media
