#pragma once
// Where a curve lands in a picture: shared by the PNG plotter and the SVG
// writer so both frame a curve the same way.

#include <glm/vec2.hpp>

#include <glint/core/result.h>
#include <glint/curves/curve.h>
#include <glint/curves/plot.h>

namespace glint::curves::detail {

struct PlotFrame {
  Bounds bounds;
  double scale = 1;         // pixels per curve unit
  glm::dvec2 offset{0, 0};  // pixels from the picture's lower left corner to bounds.min
  int width = 0;
  int height = 0;
};

// Validates the style and fits the curve's bounds into style.size pixels on the longer side.
Result<PlotFrame> plot_frame(const Curve& curve, const PlotStyle& style);

}  // namespace glint::curves::detail
