#include <glint/escape/coloring.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glint/color/srgb.h>
#include <glint/core/parallel.h>

namespace glint::escape {
namespace {

// Calls body(i) for every pixel i, in blocks across the cores: each pixel's
// colour is its own (the same bytes for any thread count), and a picture's
// colours and their sRGB encoding (three pows a pixel) took some 50 ms of
// a 740 x 710 picture on one thread. A tile's few thousand pixels are one
// block, coloured on the calling thread.
template <class Body>
void for_each_pixel(std::size_t pixels, Body&& body) {
  constexpr std::size_t block = 16384;
  parallel_for((pixels + block - 1) / block, 0, [&](std::size_t b) {
    const std::size_t end = std::min(pixels, (b + 1) * block);
    for (std::size_t i = b * block; i < end; ++i) body(i);
  });
}

// The value a colouring reads of pixel i: mu where the field has it.
double field_value(const EscapeField& field, std::size_t i) {
  return field.smooth.empty() ? static_cast<double>(field.counts[i]) : static_cast<double>(field.smooth[i]);
}

// range mode's palette position of value v, in [0, 1].
double range_position(double v, const ValueRange& range) {
  const double span = range.high - range.low;
  if (!(span > 0)) return 0;
  const double above = std::clamp(v - range.low, 0.0, span);
  if (range.knee == 0) return above / span;
  return std::log1p(above / range.knee) / std::log1p(span / range.knee);
}

// Linear RGB colours of every pixel.
Result<std::vector<glm::vec3>> color_linear(const EscapeField& field, const color::Palette& palette,
                                            const ColorParams& params) {
  const std::size_t pixels = field.counts.size();
  const bool use_smooth = !field.smooth.empty();
  if (params.mode == Coloring::smooth && !use_smooth)
    return make_error("smooth colouring needs a field rendered with smooth values");
  if (params.distance_shading && field.distance.size() != pixels)
    return make_error("distance shading needs a field rendered with distance estimates");
  auto value = [&](std::size_t i) { return field_value(field, i); };
  std::optional<ValueRange> range = params.range;
  if (params.mode == Coloring::range && !range) range = escaped_range(field);
  std::vector<double> own;
  if (params.mode == Coloring::equalised && !params.equalised_values) own = escaped_values(field);
  const std::vector<double>& sorted = params.equalised_values ? *params.equalised_values : own;
  const double size = static_cast<double>(palette.size());
  const double cycle = params.cycle > 0 ? params.cycle : size;
  std::vector<glm::vec3> out(pixels);
  auto color_pixel = [&](std::size_t i) {
    if (field.counts[i] == never_escaped) {
      out[i] = params.interior;
      return;
    }
    glm::vec3 rgb;
    switch (params.mode) {
      case Coloring::range: rgb = palette.sample(range_position(value(i), *range)); break;
      case Coloring::bands: {
        const double position = std::fmod(static_cast<double>(field.counts[i]), cycle) / cycle * size;
        rgb = palette[std::min(palette.size() - 1, static_cast<std::size_t>(position))];
        break;
      }
      case Coloring::smooth: {
        const double mu = std::max(0.0, value(i));
        rgb = palette.sample(std::fmod(mu, cycle) / cycle);
        break;
      }
      case Coloring::equalised: {
        const auto rank = std::upper_bound(sorted.begin(), sorted.end(), value(i)) - sorted.begin();
        // A given list may be empty (a preview with nothing escaped): position 0.
        rgb = palette.sample(sorted.empty() ? 0.0 : static_cast<double>(rank) / static_cast<double>(sorted.size()));
        break;
      }
    }
    if (params.distance_shading) rgb *= static_cast<float>(std::tanh(0.5 * static_cast<double>(field.distance[i])));
    out[i] = rgb;
  };
  for_each_pixel(pixels, color_pixel);
  return out;
}

template <class Sample>
Result<Image<Sample>> color_field(const EscapeField& field, const color::Palette& palette, const ColorParams& params) {
  auto linear = color_linear(field, palette, params);
  if (!linear) return linear.error();
  Image<Sample> image(field.width, field.height, 3);
  for_each_pixel(linear->size(), [&](std::size_t i) {
    const glm::vec3& c = (*linear)[i];
    Sample* px = image.samples.data() + 3 * i;
    if constexpr (sizeof(Sample) == 1) {
      const auto srgb = color::linear_to_srgb8(c);
      px[0] = srgb[0];
      px[1] = srgb[1];
      px[2] = srgb[2];
    } else {
      for (int k = 0; k < 3; ++k)
        px[k] = to_unorm16(static_cast<float>(color::linear_to_srgb(std::clamp(static_cast<double>(c[k]), 0.0, 1.0))));
    }
  });
  return image;
}

}  // namespace

std::vector<double> escaped_values(const EscapeField& field) {
  std::vector<double> values;
  for (std::size_t i = 0; i < field.counts.size(); ++i)
    if (field.counts[i] != never_escaped) values.push_back(field_value(field, i));
  std::sort(values.begin(), values.end());
  return values;
}

std::optional<ValueRange> escaped_range(const EscapeField& field) {
  std::vector<double> values;
  for (std::size_t i = 0; i < field.counts.size(); ++i)
    if (field.counts[i] != never_escaped) values.push_back(std::max(0.0, field_value(field, i)));
  if (values.empty()) return std::nullopt;
  // The 99.9th percentile: a handful of pixels beside a minibrot, thousands
  // of iterations past the rest, would otherwise leave the view dark.
  auto at_share = [&](double share) {
    const auto at = values.begin() + static_cast<std::ptrdiff_t>(static_cast<double>(values.size() - 1) * share);
    std::nth_element(values.begin(), at, values.end());
    return *at;
  };
  ValueRange range;
  range.high = at_share(0.999);
  range.low = *std::min_element(values.begin(), values.end());
  const double span = range.high - range.low;
  const double median = at_share(0.5) - range.low;
  if (!(span > 0) || median / span >= range_median_position) return range;  // linear already puts it there
  // The knee k that puts the median m at the position: ln(1 + m/k) /
  // ln(1 + span/k) falls from 1 (k -> 0) to m/span (k -> infinity), so
  // bisection (on log k) finds it.
  double small = span * 1e-12, large = span * 1e12;
  for (int step = 0; step < 100; ++step) {
    const double knee = std::sqrt(small * large);
    if (std::log1p(median / knee) / std::log1p(span / knee) > range_median_position)
      small = knee;
    else
      large = knee;
  }
  range.knee = std::sqrt(small * large);
  return range;
}

Result<Coloring> choose_coloring(bool bands, bool smooth, bool equalize, double cycle) {
  if (bands && (smooth || equalize)) return make_error("cannot be combined with smooth or equalised colouring", "bands");
  if (equalize) return Coloring::equalised;
  if (bands) return Coloring::bands;
  if (smooth || cycle > 0) return Coloring::smooth;
  return Coloring::range;
}

Result<Image8> color_field8(const EscapeField& field, const color::Palette& palette, const ColorParams& params) {
  return color_field<std::uint8_t>(field, palette, params);
}

Result<Image16> color_field16(const EscapeField& field, const color::Palette& palette, const ColorParams& params) {
  return color_field<std::uint16_t>(field, palette, params);
}

std::string frame_zoom(double log10_zoom, int index, int frames, bool zoom_in) {
  const double share = frames <= 1 ? 0.0 : static_cast<double>(index) / static_cast<double>(frames - 1);
  const double exponent = log10_zoom * (zoom_in ? share : 1.0 - share);
  // Mantissa and exponent written apart, so any depth stays exact enough.
  const double whole = std::floor(exponent);
  char text[64];
  std::snprintf(text, sizeof text, "%.15fe%.0f", std::pow(10.0, exponent - whole), whole);
  return text;
}

std::string frame_path(const std::string& path, int index, int frames) {
  int digits = 1;
  for (int last = frames - 1; last >= 10; last /= 10) ++digits;
  digits = std::max(digits, 4);
  char number[32];
  std::snprintf(number, sizeof number, "-%0*d", digits, index);
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return path + number;
  return path.substr(0, dot) + number + path.substr(dot);
}

}  // namespace glint::escape
