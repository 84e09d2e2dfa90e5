#include <glint/curves/dimension.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "curve_text.h"

namespace glint::curves {
namespace {

std::string number(double value) { return detail::significant_text(value, 6); }

// Cells of side 1 (in grid units) that the segment from p to q passes
// through, by Amanatides and Woo's traversal; cells are half-open, so a
// segment along a grid line counts the cells above or right of it.
template <class Visit>
void traverse_cells(glm::dvec2 p, glm::dvec2 q, Visit&& visit) {
  std::int64_t ix = static_cast<std::int64_t>(std::floor(p.x));
  std::int64_t iy = static_cast<std::int64_t>(std::floor(p.y));
  const std::int64_t end_x = static_cast<std::int64_t>(std::floor(q.x));
  const std::int64_t end_y = static_cast<std::int64_t>(std::floor(q.y));
  visit(ix, iy);
  const glm::dvec2 d = q - p;
  const int step_x = d.x > 0 ? 1 : (d.x < 0 ? -1 : 0);
  const int step_y = d.y > 0 ? 1 : (d.y < 0 ? -1 : 0);
  const double inf = std::numeric_limits<double>::infinity();
  const double delta_x = step_x != 0 ? std::abs(1 / d.x) : inf;
  const double delta_y = step_y != 0 ? std::abs(1 / d.y) : inf;
  double next_x = step_x > 0 ? (double(ix) + 1 - p.x) * delta_x : (step_x < 0 ? (p.x - double(ix)) * delta_x : inf);
  double next_y = step_y > 0 ? (double(iy) + 1 - p.y) * delta_y : (step_y < 0 ? (p.y - double(iy)) * delta_y : inf);
  // The walk ends at q's cell; the step count bounds it against rounding.
  std::int64_t remaining = std::abs(end_x - ix) + std::abs(end_y - iy);
  while (remaining > 0 && (ix != end_x || iy != end_y)) {
    if (next_x < next_y) {
      ix += step_x;
      next_x += delta_x;
      --remaining;
    } else if (next_y < next_x) {
      iy += step_y;
      next_y += delta_y;
      --remaining;
    } else {  // through a corner: straight to the diagonal cell
      ix += step_x;
      iy += step_y;
      next_x += delta_x;
      next_y += delta_y;
      remaining -= 2;
    }
    visit(ix, iy);
  }
}

std::uint64_t cell_key(std::int64_t ix, std::int64_t iy) {
  return (static_cast<std::uint64_t>(ix + (std::int64_t{1} << 31)) << 32) |
         static_cast<std::uint32_t>(iy + (std::int64_t{1} << 31));
}

struct BoxInput {
  std::vector<std::span<const glm::dvec2>> polylines;  // a lone point is a polyline of one point
  Bounds bounds;
  double total_length = 0;
  std::size_t elements = 0;  // segments, or points when none are joined
  double typical_step = 0;   // median segment length
};

std::size_t count_boxes(const BoxInput& input, double box, glm::dvec2 origin, std::vector<std::uint64_t>& keys) {
  keys.clear();
  for (std::span<const glm::dvec2> line : input.polylines) {
    auto visit = [&](std::int64_t ix, std::int64_t iy) {
      const std::uint64_t key = cell_key(ix, iy);
      if (keys.empty() || keys.back() != key) keys.push_back(key);
    };
    if (line.size() == 1) {
      const glm::dvec2 p = (line[0] - origin) / box;
      visit(static_cast<std::int64_t>(std::floor(p.x)), static_cast<std::int64_t>(std::floor(p.y)));
      continue;
    }
    for (std::size_t i = 1; i < line.size(); ++i)
      traverse_cells((line[i - 1] - origin) / box, (line[i] - origin) / box, visit);
  }
  std::sort(keys.begin(), keys.end());
  return static_cast<std::size_t>(std::unique(keys.begin(), keys.end()) - keys.begin());
}

double predicted_visits(const BoxInput& input, double box, int offsets) {
  return double(offsets) * (2 * input.total_length / box + 2 * double(input.elements));
}

Result<DimensionFit> box_count(const BoxInput& input, const BoxCountingOptions& options) {
  if (options.scale_count < 2 || options.scale_count > 100)
    return make_error("box counting: the number of scales must be in 2..100; got " +
                      std::to_string(options.scale_count));
  if (options.grid_offsets < 1 || options.grid_offsets > 64)
    return make_error("box counting: the number of grid offsets must be in 1..64; got " +
                      std::to_string(options.grid_offsets));
  if (!(options.min_scale >= 0) || !(options.max_scale >= 0) || !std::isfinite(options.min_scale) ||
      !std::isfinite(options.max_scale))
    return make_error("box counting: scales must be positive and finite (or 0 for automatic)");
  const glm::dvec2 extent = input.bounds.max - input.bounds.min;
  const double size = std::max(extent.x, extent.y);
  if (!(size > 0)) return make_error("box counting: every point is the same; there is nothing to measure");

  const double largest = options.max_scale > 0 ? options.max_scale : size / 4;
  // Boxes that divide the larger extent a whole number of times, so that the
  // unshifted grid fits the data's bounding box without a ragged last row.
  auto plan = [&](double smallest, std::vector<double>& scales) {
    scales.clear();
    double visits = 0;
    const double fewest_boxes = size / largest;
    const double most_boxes = size / smallest;
    for (int i = options.scale_count - 1; i >= 0; --i) {
      const double divisions =
          std::round(fewest_boxes * std::pow(most_boxes / fewest_boxes, double(i) / (options.scale_count - 1)));
      const double box = size / std::max(1.0, divisions) * (1 + 1e-9);
      if (!scales.empty() && box <= scales.back()) continue;
      scales.push_back(box);
      visits += predicted_visits(input, box, options.grid_offsets);
    }
    return visits;
  };
  std::vector<double> scales;
  double smallest = options.min_scale;
  double total_visits = 0;
  // Every segment costs a visit per scale and grid, whatever the box size.
  const double least_visits = double(options.scale_count) * options.grid_offsets * 2 * double(input.elements);
  if (least_visits > double(max_box_visits))
    return make_error("box counting: " + std::to_string(input.elements) + " segments or points over " +
                      std::to_string(options.scale_count) + " scales and " + std::to_string(options.grid_offsets) +
                      " grids would take more than the limit of " + std::to_string(max_box_visits) +
                      " box visits (use fewer scales or grid offsets)");
  if (smallest == 0) {
    smallest = input.typical_step > 0 ? 2 * input.typical_step : 2 * size / std::sqrt(double(input.elements));
    // Automatic scales stop before the box visits would pass the budget.
    while ((total_visits = plan(smallest, scales)) > double(max_box_visits) && smallest < largest) smallest *= 1.25;
  }
  if (!(smallest < largest))
    return make_error("box counting: the smallest box (" + number(smallest) + ") must be smaller than the largest (" +
                      number(largest) + "); the data are too coarse for automatic scales, so give them");
  total_visits = plan(smallest, scales);
  if (scales.size() < 2)
    return make_error("box counting: the scales from " + number(smallest) + " to " + number(largest) +
                      " give fewer than two distinct box sizes");
  if (total_visits > double(max_box_visits))
    return make_error("box counting: boxes as small as " + number(smallest) + " would take about " +
                      number(total_visits) + " box visits; the limit is " + std::to_string(max_box_visits) +
                      " (use larger boxes)");

  std::vector<double> counts(scales.size());
  std::vector<std::uint64_t> keys;
  for (std::size_t s = 0; s < scales.size(); ++s) {
    std::size_t fewest = std::numeric_limits<std::size_t>::max();
    for (int o = 0; o < options.grid_offsets; ++o) {
      // Shifted grids, spread over the box in both directions; the fewest boxes is the best cover.
      const double shift_x = double(o) / options.grid_offsets;
      const double shift_y = double((o * 3) % options.grid_offsets) / options.grid_offsets;
      const glm::dvec2 origin = input.bounds.min - scales[s] * glm::dvec2(shift_x, shift_y);
      fewest = std::min(fewest, count_boxes(input, scales[s], origin, keys));
    }
    counts[s] = double(fewest);
  }
  auto fit = fit_log_log(scales, counts);
  if (!fit) return fit.error();
  fit->method = "box counting";
  fit->dimension = -fit->slope;
  return fit;
}

BoxInput box_input_from(std::vector<std::span<const glm::dvec2>> polylines) {
  BoxInput input;
  input.polylines = std::move(polylines);
  std::vector<double> lengths;
  bool first = true;
  for (std::span<const glm::dvec2> line : input.polylines) {
    for (std::size_t i = 0; i < line.size(); ++i) {
      if (first) {
        input.bounds.min = input.bounds.max = line[i];
        first = false;
      }
      input.bounds.min = glm::min(input.bounds.min, line[i]);
      input.bounds.max = glm::max(input.bounds.max, line[i]);
      if (i > 0) {
        const double length = glm::distance(line[i - 1], line[i]);
        input.total_length += length;
        if (length > 0) lengths.push_back(length);
      }
    }
    input.elements += line.size() == 1 ? 1 : line.size() - 1;
  }
  if (!lengths.empty()) {
    std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
    input.typical_step = lengths[lengths.size() / 2];
  }
  return input;
}

Status check_finite(std::span<const glm::dvec2> points) {
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!std::isfinite(points[i].x) || !std::isfinite(points[i].y))
      return make_error("point " + std::to_string(i + 1) + " is not finite");
  return {};
}

}  // namespace

double similarity_dimension(std::uint64_t pieces, double ratio) { return std::log(double(pieces)) / -std::log(ratio); }

Result<double> similarity_dimension(std::span<const double> ratios) {
  if (ratios.empty()) return make_error("similarity dimension: no pieces");
  for (std::size_t i = 0; i < ratios.size(); ++i)
    if (!(ratios[i] > 0 && ratios[i] < 1))
      return make_error("similarity dimension: ratio " + std::to_string(i + 1) + " is " + number(ratios[i]) +
                        "; every ratio must be in (0, 1)");
  // f(D) = sum r_i^D - 1 falls strictly from n - 1 at D = 0 towards -1.
  auto excess = [&](double d) {
    double sum = 0;
    for (double r : ratios) sum += std::pow(r, d);
    return sum - 1;
  };
  double low = 0;
  double high = 1;
  while (excess(high) > 0) {
    low = high;
    high *= 2;
  }
  for (int i = 0; i < 200 && high - low > 1e-15 * high; ++i) {
    const double middle = 0.5 * (low + high);
    (excess(middle) > 0 ? low : high) = middle;
  }
  return 0.5 * (low + high);
}

Result<DimensionFit> fit_log_log(std::span<const double> x, std::span<const double> y) {
  if (x.size() != y.size() || x.size() < 2) return make_error("fit: needs two or more (x, y) pairs");
  double sx = 0, sy = 0;
  const double n = double(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] > 0) || !(y[i] > 0))
      return make_error("fit: value " + number(y[i]) + " at scale " + number(x[i]) + " is not positive");
    sx += std::log(x[i]);
    sy += std::log(y[i]);
  }
  const double mx = sx / n, my = sy / n;
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double dx = std::log(x[i]) - mx, dy = std::log(y[i]) - my;
    sxx += dx * dx;
    sxy += dx * dy;
    syy += dy * dy;
  }
  if (!(sxx > 0)) return make_error("fit: the scales are all the same");
  DimensionFit fit;
  fit.scales.assign(x.begin(), x.end());
  fit.values.assign(y.begin(), y.end());
  fit.slope = sxy / sxx;
  fit.intercept = my - fit.slope * mx;
  fit.r_squared = syy > 0 ? (sxy * sxy) / (sxx * syy) : 1.0;
  return fit;
}

Result<DimensionFit> box_counting_dimension(std::span<const glm::dvec2> points, PointConnection connection,
                                            const BoxCountingOptions& options) {
  if (points.empty()) return make_error("box counting: no points");
  GLINT_TRY(check_finite(points));
  std::vector<std::span<const glm::dvec2>> lines;
  if (connection == PointConnection::polyline) {
    lines.push_back(points);
  } else {
    for (std::size_t i = 0; i < points.size(); ++i) lines.push_back(points.subspan(i, 1));
  }
  return box_count(box_input_from(std::move(lines)), options);
}

Result<DimensionFit> box_counting_dimension(const Curve& curve, const BoxCountingOptions& options) {
  std::vector<std::span<const glm::dvec2>> lines;
  for (const Polyline& polyline : curve.polylines) {
    if (polyline.points.empty()) continue;
    GLINT_TRY(check_finite(polyline.points));
    lines.emplace_back(polyline.points);
  }
  if (lines.empty()) return make_error("box counting: the curve has no points");
  return box_count(box_input_from(std::move(lines)), options);
}

Result<IncrementStatistics> IncrementStatistics::make(std::vector<std::size_t> lags, double order,
                                                      IncrementPairs pairs) {
  if (lags.empty()) return make_error("increments: no lags");
  for (std::size_t i = 0; i < lags.size(); ++i)
    if (lags[i] == 0 || (i > 0 && lags[i] <= lags[i - 1]))
      return make_error("increments: lags must be increasing and at least 1");
  if (!(order > 0 && order <= 2)) return make_error("increments: the order must be in (0, 2]; got " + number(order));
  IncrementStatistics statistics;
  statistics.lags_ = std::move(lags);
  statistics.order_ = order;
  statistics.pairs_ = pairs;
  statistics.sums_.assign(statistics.lags_.size(), 0);
  statistics.counts_.assign(statistics.lags_.size(), 0);
  return statistics;
}

void IncrementStatistics::add_series(std::span<const double> samples, std::size_t stride) {
  if (stride == 0 || samples.empty()) return;
  const std::size_t count = (samples.size() + stride - 1) / stride;
  for (std::size_t l = 0; l < lags_.size(); ++l) {
    const std::size_t lag = lags_[l];
    if (lag >= count) continue;
    const std::size_t step = pairs_ == IncrementPairs::disjoint ? lag : 1;
    double sum = 0;
    std::size_t pairs = 0;
    for (std::size_t i = 0; i + lag < count; i += step, ++pairs) {
      const double difference = std::abs(samples[(i + lag) * stride] - samples[i * stride]);
      sum += order_ == 1 ? difference : (order_ == 2 ? difference * difference : std::pow(difference, order_));
    }
    sums_[l] += sum;
    counts_[l] += double(pairs);
  }
}

Result<DimensionFit> IncrementStatistics::fit(double sample_spacing, int domain_dimension) const {
  if (!(sample_spacing > 0) || !std::isfinite(sample_spacing))
    return make_error("increments: the sample spacing must be positive");
  std::vector<double> scales, values;
  for (std::size_t l = 0; l < lags_.size(); ++l) {
    if (counts_[l] == 0)
      return make_error("increments: lag " + std::to_string(lags_[l]) + " is as long as the data; use shorter lags");
    const double mean = sums_[l] / counts_[l] / 2;
    if (!(mean > 0))
      return make_error("increments: the samples do not change at lag " + std::to_string(lags_[l]) +
                        ", so they have no fractal dimension");
    scales.push_back(double(lags_[l]) * sample_spacing);
    values.push_back(mean);
  }
  auto fit = fit_log_log(scales, values);
  if (!fit) return fit.error();
  fit->method = order_ == 1 ? "madogram" : (order_ == 2 ? "variogram" : "increments of order " + number(order_));
  fit->dimension = domain_dimension + 1 - fit->slope / order_;
  return fit;
}

std::vector<std::size_t> geometric_lags(std::size_t max_lag) {
  std::vector<std::size_t> lags;
  for (std::size_t lag = 1; lag <= max_lag;
       lag = std::max(lag + 1, static_cast<std::size_t>(std::lround(double(lag) * std::sqrt(2.0)))))
    lags.push_back(lag);
  return lags;
}

std::vector<std::size_t> dyadic_lags(std::size_t max_lag) {
  std::vector<std::size_t> lags;
  for (std::size_t lag = 1; lag <= max_lag; lag *= 2) lags.push_back(lag);
  return lags;
}

bool is_evenly_spaced_profile(std::span<const glm::dvec2> points) {
  if (points.size() < 2) return false;
  const double spacing = (points.back().x - points.front().x) / double(points.size() - 1);
  if (!(spacing > 0)) return false;
  for (std::size_t i = 1; i < points.size(); ++i)
    if (std::abs((points[i].x - points[i - 1].x) - spacing) > 1e-6 * spacing) return false;
  return true;
}

Result<DimensionFit> profile_dimension(std::span<const glm::dvec2> profile, const ProfileDimensionOptions& options) {
  GLINT_TRY(check_finite(profile));
  const std::size_t n = profile.size();
  if (n < 4) return make_error("profile: needs at least 4 points; got " + std::to_string(n));
  for (std::size_t i = 1; i < n; ++i)
    if (!(profile[i].x > profile[i - 1].x))
      return make_error("profile: x must increase from point to point; point " + std::to_string(i + 1) +
                        " does not (is it a curve rather than a profile?)");
  const std::size_t max_lag = options.max_lag;
  if (max_lag < 2 || max_lag >= n - 1)
    return make_error("profile: the largest lag (" + std::to_string(max_lag) +
                      ") must be at least 2 and below the number of points - 1 (" + std::to_string(n - 1) + ")");
  const double spacing = (profile.back().x - profile.front().x) / double(n - 1);
  std::vector<double> heights(n);
  if (is_evenly_spaced_profile(profile)) {
    for (std::size_t i = 0; i < n; ++i) heights[i] = profile[i].y;
  } else {
    // Linear interpolation onto n evenly spaced x.
    std::size_t segment = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double x = i + 1 == n ? profile.back().x : profile.front().x + spacing * double(i);
      while (segment + 2 < n && profile[segment + 1].x < x) ++segment;
      const glm::dvec2 a = profile[segment], b = profile[segment + 1];
      const double t = std::clamp((x - a.x) / (b.x - a.x), 0.0, 1.0);
      heights[i] = a.y + t * (b.y - a.y);
    }
  }
  auto statistics = IncrementStatistics::make(dyadic_lags(max_lag), options.order, IncrementPairs::disjoint);
  if (!statistics) return statistics.error();
  statistics->add_series(heights);
  return statistics->fit(spacing, 1);
}

}  // namespace glint::curves
