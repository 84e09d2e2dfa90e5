#pragma once
// Fractal dimensions: the similarity dimension of a construction, and
// estimates measured on data (box counting for any curve or point set; the
// madogram / variogram for profiles; surface_dimension.h applies it to
// heightfields).

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include <glint/core/result.h>
#include <glint/curves/curve.h>

namespace glint::curves {

// D = log n / log(1/s) for n pieces scaled by s (0 < s < 1).
double similarity_dimension(std::uint64_t pieces, double ratio);
// The D with sum of ratios[i]^D = 1 (Moran's equation), for any ratios in (0, 1).
Result<double> similarity_dimension(std::span<const double> ratios);

// An estimate from a straight-line fit in log-log coordinates.
struct DimensionFit {
  double dimension = 0;
  std::string method;          // "box counting", "madogram", "variogram"
  std::vector<double> scales;  // box sizes, or lags in x units, from small to large
  std::vector<double> values;  // boxes occupied, or mean |increment|^order, per scale
  double slope = 0;            // of log(value) against log(scale)
  double intercept = 0;
  double r_squared = 0;  // the fit's coefficient of determination
};

// The least-squares line through (log x, log y); needs two or more distinct x.
Result<DimensionFit> fit_log_log(std::span<const double> x, std::span<const double> y);

struct BoxCountingOptions {
  // Box sides in the data's units; 0 chooses automatically: from a quarter of
  // the larger extent down to twice the median segment length (points: the
  // size at which boxes hold one point each on average).
  double min_scale = 0;
  double max_scale = 0;
  int scale_count = 10;  // geometric between min and max
  int grid_offsets = 4;  // each scale counted on this many shifted grids; the fewest boxes is kept
};

// Limits on box counting: at most this many box visits over all scales.
inline constexpr std::uint64_t max_box_visits = std::uint64_t{1} << 29;

enum class PointConnection { polyline, separate_points };

// Box counting: N(s) boxes of side s meet the set; D is the slope of log N
// against log(1/s). A polyline's boxes are those its segments pass through.
Result<DimensionFit> box_counting_dimension(std::span<const glm::dvec2> points, PointConnection connection,
                                            const BoxCountingOptions& options = {});
Result<DimensionFit> box_counting_dimension(const Curve& curve, const BoxCountingOptions& options = {});

// Increment statistics of evenly spaced samples (the structure function of
// order p): gamma(l) = mean over i of |z[i + l] - z[i]|^p / 2. For fractional
// Brownian motion gamma(l) ~ l^(pH), so H = slope / p and the graph's
// dimension is (topological dimension of the domain) + 1 - H: 2 - H for a
// profile, 3 - H for a surface. p = 1 is the madogram, p = 2 the variogram
// (Gneiting, Ševčíková and Percival 2012). Series are added one by one, so a
// surface adds its rows and columns and fits them together.
// Which pairs (i, i + lag) a series contributes: every i (overlapping
// increments, the least variance for a stationary process), or only i a
// multiple of the lag (disjoint increments: each lag measures the series
// resampled at that lag, the intervals a dyadic construction such as midpoint
// displacement controls exactly).
enum class IncrementPairs { overlapping, disjoint };

class IncrementStatistics {
 public:
  // lags: increasing sample offsets >= 1; order in (0, 2].
  static Result<IncrementStatistics> make(std::vector<std::size_t> lags, double order,
                                          IncrementPairs pairs = IncrementPairs::overlapping);

  // Adds samples[0], samples[stride], samples[2 stride], ... as one series.
  void add_series(std::span<const double> samples, std::size_t stride = 1);
  // Fits log gamma against log(lag x sample_spacing).
  Result<DimensionFit> fit(double sample_spacing, int domain_dimension) const;

  const std::vector<std::size_t>& lags() const { return lags_; }
  double order() const { return order_; }

 private:
  std::vector<std::size_t> lags_;
  double order_ = 1;
  IncrementPairs pairs_ = IncrementPairs::overlapping;
  std::vector<double> sums_;
  std::vector<double> counts_;
};

// Lags 1, 2, 3, 4, 6, 8, ... (about a factor √2 apart) up to max_lag.
std::vector<std::size_t> geometric_lags(std::size_t max_lag);
// Lags 1, 2, 4, 8, ... up to max_lag.
std::vector<std::size_t> dyadic_lags(std::size_t max_lag);

struct ProfileDimensionOptions {
  double order = 1;         // 1 madogram, 2 variogram
  std::size_t max_lag = 4;  // lags 1, 2, 4, ... up to this
};

// The dimension of a profile y(x) with increasing x, from disjoint increments
// at the smallest lags (Gneiting, Ševčíková and Percival recommend the
// smallest; disjoint pairs keep midpoint displacement's profiles, whose
// increments are not stationary, from reading smoother than they are built).
// Unevenly spaced x are first resampled linearly onto an even grid with the
// same number of points.
Result<DimensionFit> profile_dimension(std::span<const glm::dvec2> profile,
                                       const ProfileDimensionOptions& options = {});

// True when x increases strictly and evenly (to 1e-6 of the spacing).
bool is_evenly_spaced_profile(std::span<const glm::dvec2> points);

}  // namespace glint::curves
