#include <glint/curves/plot.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "curve_text.h"
#include "plot_frame.h"

namespace glint::curves {
namespace {

double distance_to_segment(glm::dvec2 point, glm::dvec2 a, glm::dvec2 b) {
  const glm::dvec2 along = b - a;
  const double length2 = glm::dot(along, along);
  const double t = length2 > 0 ? std::clamp(glm::dot(point - a, along) / length2, 0.0, 1.0) : 0.0;
  return glm::distance(point, a + t * along);
}

// Coverage (0..255) of every pixel near the segment, kept where it is the largest so far.
void draw_segment(std::vector<std::uint8_t>& coverage, int width, int height, glm::dvec2 a, glm::dvec2 b,
                  double half_width) {
  // Long segments are walked in short pieces so only pixels near the line are visited.
  constexpr double piece_length = 16;
  const int pieces = std::max(1, static_cast<int>(std::ceil(glm::distance(a, b) / piece_length)));
  const double reach = half_width + 1;
  for (int piece = 0; piece < pieces; ++piece) {
    const glm::dvec2 p = a + (b - a) * (double(piece) / pieces);
    const glm::dvec2 q = a + (b - a) * (double(piece + 1) / pieces);
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min(p.x, q.x) - reach)));
    const int x1 = std::min(width - 1, static_cast<int>(std::ceil(std::max(p.x, q.x) + reach)));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min(p.y, q.y) - reach)));
    const int y1 = std::min(height - 1, static_cast<int>(std::ceil(std::max(p.y, q.y) + reach)));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const double d = distance_to_segment({x + 0.5, y + 0.5}, a, b);
        const double cover = std::clamp(half_width + 0.5 - d, 0.0, 1.0);
        if (cover <= 0) continue;
        const auto level = static_cast<std::uint8_t>(std::lround(cover * 255));
        std::uint8_t& stored = coverage[std::size_t(y) * std::size_t(width) + std::size_t(x)];
        stored = std::max(stored, level);
      }
    }
  }
}

}  // namespace

namespace detail {

Result<PlotFrame> plot_frame(const Curve& curve, const PlotStyle& style) {
  GLINT_TRY(validate_plot_style(style));
  if (point_count(curve) == 0) return make_error("the curve has no points to draw");
  PlotFrame frame;
  frame.bounds = curve_bounds(curve);
  // The picture spans the curve plus its margin in the curve's units: near
  // the largest double that overflows, and an SVG would say width="inf".
  for (const double c : {frame.bounds.min.x, frame.bounds.min.y, frame.bounds.max.x, frame.bounds.max.y})
    if (!(std::abs(c) <= 1e300)) return make_error("the curve's coordinates pass 1e300, too large to draw");
  const glm::dvec2 extent = frame.bounds.max - frame.bounds.min;
  const double longer = std::max(extent.x, extent.y);
  if (!(longer > 0) || !std::isfinite(longer)) return make_error("the curve has no extent to draw");
  const double margin_pixels = style.margin * style.size;
  frame.scale = (style.size - 2 * margin_pixels) / longer;
  frame.width = std::max(1, static_cast<int>(std::lround(extent.x * frame.scale + 2 * margin_pixels)));
  frame.height = std::max(1, static_cast<int>(std::lround(extent.y * frame.scale + 2 * margin_pixels)));
  frame.offset = {(frame.width - extent.x * frame.scale) / 2, (frame.height - extent.y * frame.scale) / 2};
  return frame;
}

}  // namespace detail

Status validate_plot_style(const PlotStyle& style) {
  if (style.size < 8 || style.size > max_plot_size)
    return make_error("size: must be in 8.." + std::to_string(max_plot_size) + " pixels; got " +
                      std::to_string(style.size));
  if (!(style.stroke_width > 0 && style.stroke_width <= 256))
    return make_error("stroke width: must be in (0, 256] pixels; got " +
                      detail::significant_text(style.stroke_width, 6));
  if (!(style.margin >= 0 && style.margin <= 0.45))
    return make_error("margin: must be in [0, 0.45]; got " + detail::significant_text(style.margin, 6));
  return {};
}

Result<Image8> plot_curve(const Curve& curve, const PlotStyle& style) {
  auto frame = detail::plot_frame(curve, style);
  if (!frame) return frame.error();
  const int width = frame->width, height = frame->height;
  auto to_pixels = [&](glm::dvec2 point) {
    const glm::dvec2 scaled = (point - frame->bounds.min) * frame->scale + frame->offset;
    return glm::dvec2(scaled.x, height - scaled.y);  // rows run downwards
  };
  std::vector<std::uint8_t> coverage(std::size_t(width) * std::size_t(height), 0);
  const double half_width = style.stroke_width / 2;
  for (const Polyline& polyline : curve.polylines) {
    if (polyline.points.size() == 1) {
      const glm::dvec2 p = to_pixels(polyline.points[0]);
      draw_segment(coverage, width, height, p, p, half_width);
    }
    for (std::size_t i = 1; i < polyline.points.size(); ++i)
      draw_segment(coverage, width, height, to_pixels(polyline.points[i - 1]), to_pixels(polyline.points[i]),
                   half_width);
  }
  Image8 image(width, height, 3);
  for (std::size_t i = 0; i < coverage.size(); ++i) {
    const int cover = coverage[i];
    for (int c = 0; c < 3; ++c) {
      const int blended = (style.background[c] * (255 - cover) + style.stroke[c] * cover + 127) / 255;
      image.samples[i * 3 + c] = static_cast<std::uint8_t>(blended);
    }
  }
  return image;
}

}  // namespace glint::curves
