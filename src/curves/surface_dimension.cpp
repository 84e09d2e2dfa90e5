// Fractal dimensions of heightfields: pooled increments and the power spectrum.
#include <glint/curves/surface_dimension.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include <glint/core/fft.h>

namespace glint::curves {
namespace {

Status check_grid(std::span<const float> heights, int width, int height, int minimum) {
  if (width < minimum || height < minimum)
    return make_error("the surface needs at least " + std::to_string(minimum) + " x " + std::to_string(minimum) +
                      " samples, got " + std::to_string(width) + " x " + std::to_string(height));
  if (heights.size() != std::size_t(width) * std::size_t(height))
    return make_error("the surface has " + std::to_string(heights.size()) + " samples, not " + std::to_string(width) +
                      " x " + std::to_string(height));
  for (float h : heights)
    if (!std::isfinite(h)) return make_error("the surface has a sample that is not a finite number");
  return {};
}

bool stopped(const std::atomic<bool>* cancel) { return cancel != nullptr && cancel->load(std::memory_order_relaxed); }

Error cancelled() { return make_error("cancelled"); }

}  // namespace

Result<DimensionFit> surface_dimension(std::span<const float> heights, int width, int height,
                                       const SurfaceDimensionOptions& options) {
  GLINT_TRY(check_grid(heights, width, height, 5));
  const std::size_t side = std::size_t(std::min(width, height));
  std::size_t max_lag = options.max_lag != 0 ? options.max_lag : std::clamp<std::size_t>((side - 1) / 64, 4, 32);
  if (max_lag >= side - 1)
    return make_error("--max-lag " + std::to_string(max_lag) + " must be below the surface's side (" +
                      std::to_string(side) + " samples) less one");
  auto statistics = IncrementStatistics::make(geometric_lags(max_lag), options.order);
  if (!statistics) return statistics.error();
  std::vector<double> line;
  for (int y = 0; y < height; ++y) {
    if (stopped(options.cancel)) return cancelled();
    line.assign(heights.begin() + std::ptrdiff_t(y) * width, heights.begin() + std::ptrdiff_t(y + 1) * width);
    statistics->add_series(line);
  }
  line.resize(std::size_t(height));
  for (int x = 0; x < width; ++x) {
    if (stopped(options.cancel)) return cancelled();
    for (int y = 0; y < height; ++y)
      line[std::size_t(y)] = heights[std::size_t(y) * std::size_t(width) + std::size_t(x)];
    statistics->add_series(line);
  }
  return statistics->fit(1.0 / double(std::max(width, height) - 1), 2);
}

Result<DimensionFit> surface_spectrum_dimension(std::span<const float> heights, int width, int height,
                                                const SpectrumDimensionOptions& options) {
  GLINT_TRY(check_grid(heights, width, height, 32));
  std::size_t n = 1;
  while (n * 2 <= std::size_t(std::min(width, height))) n *= 2;
  const double low = options.min_frequency > 0 ? options.min_frequency : 4.0;
  const double high = options.max_frequency > 0 ? options.max_frequency : double(n) / 4;
  if (!(high > low) || high > double(n) / 2)
    return make_error("the spectrum's band must satisfy 0 < low < high <= " + std::to_string(n / 2) +
                      " cycles (half the analysed " + std::to_string(n) + "-sample square), got " +
                      std::to_string(low) + " to " + std::to_string(high));
  const std::size_t x0 = (std::size_t(width) - n) / 2, y0 = (std::size_t(height) - n) / 2;
  double mean = 0;
  for (std::size_t y = 0; y < n; ++y)
    for (std::size_t x = 0; x < n; ++x) mean += heights[(y0 + y) * std::size_t(width) + x0 + x];
  mean /= double(n * n);
  std::vector<double> window(n);
  for (std::size_t i = 0; i < n; ++i) window[i] = 0.5 - 0.5 * std::cos(2 * std::numbers::pi * double(i) / double(n));
  std::vector<std::complex<double>> grid(n * n);
  for (std::size_t y = 0; y < n; ++y)
    for (std::size_t x = 0; x < n; ++x)
      grid[y * n + x] = (heights[(y0 + y) * std::size_t(width) + x0 + x] - mean) * window[x] * window[y];
  for (std::size_t y = 0; y < n; ++y) {
    if (stopped(options.cancel)) return cancelled();
    GLINT_TRY(fft(std::span(grid).subspan(y * n, n), false));
  }
  std::vector<std::complex<double>> column(n);
  for (std::size_t x = 0; x < n; ++x) {
    if (stopped(options.cancel)) return cancelled();
    for (std::size_t y = 0; y < n; ++y) column[y] = grid[y * n + x];
    GLINT_TRY(fft(column, false));
    for (std::size_t y = 0; y < n; ++y) grid[y * n + x] = column[y];
  }
  // Radial averages over rings one frequency unit wide.
  const std::size_t rings = n / 2 + 1;
  std::vector<double> power(rings, 0), count(rings, 0);
  for (std::size_t y = 0; y < n; ++y) {
    if (stopped(options.cancel)) return cancelled();
    const double ky = y < n / 2 ? double(y) : double(y) - double(n);
    for (std::size_t x = 0; x < n; ++x) {
      const double kx = x < n / 2 ? double(x) : double(x) - double(n);
      const auto ring = std::size_t(std::lround(std::sqrt(kx * kx + ky * ky)));
      if (ring >= rings) continue;
      power[ring] += std::norm(grid[y * n + x]);
      count[ring] += 1;
    }
  }
  std::vector<double> frequencies, values;
  for (std::size_t k = 1; k < rings; ++k) {
    if (double(k) < low || double(k) > high || count[k] == 0) continue;
    if (!(power[k] > 0)) return make_error("the surface is flat at frequency " + std::to_string(k));
    frequencies.push_back(double(k));
    values.push_back(power[k] / count[k]);
  }
  auto fit = fit_log_log(frequencies, values);
  if (!fit) return fit.error();
  fit->method = "power spectrum";
  fit->dimension = (8 + fit->slope) / 2;
  return fit;
}

}  // namespace glint::curves
