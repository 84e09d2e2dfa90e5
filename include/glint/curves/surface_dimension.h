#pragma once
// Fractal dimensions of surfaces z(x, y) sampled on a grid (heightmaps,
// terrain): pooled row and column increments, and the power spectrum.

#include <atomic>
#include <cstddef>
#include <span>

#include <glint/core/result.h>
#include <glint/curves/dimension.h>

namespace glint::curves {

// Surfaces z(x, y) sampled on a grid (row-major, `width` samples a row).
struct SurfaceDimensionOptions {
  double order = 1;         // 1 madogram, 2 variogram
  std::size_t max_lag = 0;  // 0: (shorter side - 1) / 64, at least 4 and at most 32
  // Not null: once set (from any thread), the estimate stops before its next
  // row or column and returns the error "cancelled".
  const std::atomic<bool>* cancel = nullptr;
};

// The increments along every row and every column pooled (the lags in
// samples, the spacing 1 / (width - 1)); D = 3 - slope / order.
Result<DimensionFit> surface_dimension(std::span<const float> heights, int width, int height,
                                       const SurfaceDimensionOptions& options = {});

struct SpectrumDimensionOptions {
  // The band fitted, in cycles across the analysed square; 0: from 4 to a
  // quarter of the square's side (the lowest frequencies are few and noisy,
  // the highest carry the sampling's and the generator's artefacts).
  double min_frequency = 0;
  double max_frequency = 0;
  // Not null: once set, the estimate stops before its next row or column
  // (of either transform, or of the rings' sums) and returns "cancelled".
  const std::atomic<bool>* cancel = nullptr;
};

// The radially averaged power spectrum of the largest power-of-two square
// at the centre, with a Hann window: fBm has P(k) ~ k^-(2H + 2), so
// D = (8 - beta) / 2 for the fitted slope -beta. The cross-check for the
// increment estimate.
Result<DimensionFit> surface_spectrum_dimension(std::span<const float> heights, int width, int height,
                                                const SpectrumDimensionOptions& options = {});

}  // namespace glint::curves
