#pragma once
// Drawing curves into images: anti-aliased polylines of any width.

#include <array>
#include <cstdint>

#include <glint/core/image.h>
#include <glint/core/result.h>
#include <glint/curves/curve.h>

namespace glint::curves {

inline constexpr int max_plot_size = 8192;  // pixels on the longer side

struct PlotStyle {
  int size = 1024;            // pixels along the curve's longer side, margins included
  double stroke_width = 1.5;  // pixels
  double margin = 0.04;       // share of `size` left empty on every side
  std::array<std::uint8_t, 3> stroke{0, 0, 0};
  std::array<std::uint8_t, 3> background{255, 255, 255};
};

// Checks the size, stroke width and margin against their limits.
Status validate_plot_style(const PlotStyle& style);

// Maps the curve's bounding box into the image (y up, aspect kept) and draws
// every segment with coverage max(0, min(1, w/2 + 1/2 - d)) at a pixel centre
// at distance d from it, taking the largest coverage where strokes overlap.
Result<Image8> plot_curve(const Curve& curve, const PlotStyle& style = {});

}  // namespace glint::curves
