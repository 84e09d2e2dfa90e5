// A planet's sea level, lowest and highest elevations from its surface's
// triangles, exactly whether one process holds them all or many hold a part
// each (planet.h): every sum is of integers, every choice is made from
// reduced sums, so the result does not depend on how the surface is split.

#include <glint/terrain/planet.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include <glint/core/parallel.h>

namespace glint::terrain {
namespace {

// Keys that order floats as their values: a < b exactly when key(a) <
// key(b); -0 and +0 share one key (that of +0).
std::uint32_t order_key(float value) {
  const auto bits = std::bit_cast<std::uint32_t>(value + 0.0f);
  return (bits & 0x80000000u) != 0 ? ~bits : bits | 0x80000000u;
}

float key_value(std::uint32_t key) {
  return std::bit_cast<float>((key & 0x80000000u) != 0 ? key & 0x7fffffffu : ~key);
}

// No float orders there: both are NaNs' keys.
constexpr std::uint32_t no_key = std::numeric_limits<std::uint32_t>::max();

void sum_all(const SurfaceReduce& reduce, std::span<std::uint64_t> values) {
  if (reduce.sum) reduce.sum(values);
}
void min_all(const SurfaceReduce& reduce, std::span<std::uint32_t> values) {
  if (reduce.min) reduce.min(values);
}

std::uint64_t total_area(const SurfaceSample& part, const SurfaceReduce& reduce) {
  std::uint64_t total[1] = {0};
  for (std::uint64_t area : part.areas) total[0] += area;
  sum_all(reduce, total);
  return total[0];
}

// The lowest and highest keys of every part.
std::pair<std::uint32_t, std::uint32_t> extreme_keys(const SurfaceSample& part, const SurfaceReduce& reduce) {
  std::uint32_t extremes[2] = {no_key, no_key};  // the lowest, ~(the highest)
  for (float e : part.elevations) {
    const std::uint32_t k = order_key(e);
    extremes[0] = std::min(extremes[0], k);
    extremes[1] = std::min(extremes[1], ~k);
  }
  min_all(reduce, extremes);
  return {extremes[0], ~extremes[1]};
}

// The smallest key q whose corners with keys <= q weigh more than `target`,
// narrowed by the key's top 12 bits, then 10, then 10: each pass reduces
// one histogram. `below` gets the weight of the keys under q, `at` q's own.
std::uint32_t crossing_key(const SurfaceSample& part, double target, const SurfaceReduce& reduce,
                           std::uint64_t& below, std::uint64_t& at) {
  constexpr int widths[] = {12, 10, 10};
  std::uint32_t prefix = 0;
  int known = 0;  // the top bits of q found so far
  below = 0;
  for (int width : widths) {
    const int shift = 32 - known - width;
    std::vector<std::uint64_t> weight(std::size_t{1} << width, 0);
    for (std::size_t c = 0; c < part.elevations.size(); ++c) {
      const std::uint32_t key = order_key(part.elevations[c]);
      if (known > 0 && (key >> (32 - known)) != prefix) continue;
      weight[(key >> shift) & ((1u << width) - 1)] += part.areas[c / 3];
    }
    sum_all(reduce, weight);
    std::size_t bucket = 0;
    while (bucket + 1 < weight.size() && double(below + weight[bucket]) <= target) below += weight[bucket++];
    at = weight[bucket];
    prefix = (prefix << width) | std::uint32_t(bucket);
    known += width;
  }
  return prefix;
}

// The largest key below `key` and the smallest above it, of every part
// (no_key where there is none).
std::pair<std::uint32_t, std::uint32_t> neighbour_keys(const SurfaceSample& part, std::uint32_t key,
                                                       const SurfaceReduce& reduce) {
  std::uint32_t nearest[2] = {no_key, no_key};  // ~(the largest below), the smallest above
  for (float e : part.elevations) {
    const std::uint32_t k = order_key(e);
    if (k < key) nearest[0] = std::min(nearest[0], ~k);
    if (k > key) nearest[1] = std::min(nearest[1], k);
  }
  min_all(reduce, nearest);
  return {nearest[0] == no_key ? no_key : ~nearest[0], nearest[1]};
}

// The share of the area under water when the shoreline cuts the triangles
// where the elevation, linear along each edge, equals `sea`: a triangle
// with one corner on the other side loses (or keeps) the corner's
// sub-triangle, t1 * t2 of its area.
double flooded_share(const SurfaceSample& part, std::uint64_t total, double sea, const SurfaceReduce& reduce,
                     unsigned threads) {
  constexpr std::size_t chunk = 16384;
  const std::size_t triangles = part.areas.size();
  std::vector<std::uint64_t> sums((triangles + chunk - 1) / chunk, 0);
  parallel_for(sums.size(), threads, [&](std::size_t c) {
    std::uint64_t sum = 0;
    for (std::size_t t = c * chunk; t < std::min(triangles, (c + 1) * chunk); ++t) {
      const float* corner = &part.elevations[3 * t];
      const double e[3] = {corner[0], corner[1], corner[2]};
      const int wet = int(e[0] < sea) + int(e[1] < sea) + int(e[2] < sea);
      if (wet == 0) continue;
      const std::uint64_t area = part.areas[t];
      if (wet == 3) {
        sum += area;
        continue;
      }
      // The corner alone on its side, and the parameters where its edges cross.
      int k = 0;
      while ((e[k] < sea) == (e[(k + 1) % 3] < sea) || (e[k] < sea) == (e[(k + 2) % 3] < sea)) ++k;
      const double t1 = (sea - e[k]) / (e[(k + 1) % 3] - e[k]), t2 = (sea - e[k]) / (e[(k + 2) % 3] - e[k]);
      const auto cut = std::min(area, std::uint64_t(std::llround(std::clamp(t1 * t2, 0.0, 1.0) * double(area))));
      sum += e[k] < sea ? cut : area - cut;
    }
    sums[c] = sum;
  });
  std::uint64_t flooded[1] = {0};
  for (std::uint64_t sum : sums) flooded[0] += sum;
  sum_all(reduce, flooded);
  return double(flooded[0]) / double(total);
}

}  // namespace

void append_surface_sample(SurfaceSample& sample, const Icosphere& sphere, std::span<const float> elevation) {
  const std::size_t triangles = sphere.triangles.size() / 3;
  sample.elevations.reserve(sample.elevations.size() + 3 * triangles);
  sample.areas.reserve(sample.areas.size() + triangles);
  for (std::size_t t = 0; t < triangles; ++t) {
    const std::uint32_t* v = &sphere.triangles[3 * t];
    const glm::dvec3 a(sphere.vertices[v[0]]), b(sphere.vertices[v[1]]), c(sphere.vertices[v[2]]);
    const double area = glm::length(glm::cross(b - a, c - a)) / 2;
    sample.areas.push_back(std::uint64_t(std::llround(area / planet_area_unit)));
    for (int k = 0; k < 3; ++k) sample.elevations.push_back(elevation[v[k]]);
  }
}

// Of the distinct elevations u_1 < ... < u_m, each weighing its corners'
// areas, the j lowest are put below, for the j whose weight P_j comes
// nearest share * total (the lower j on a tie), and the level is set
// between u_j and u_(j+1): u_1 for j = 0, just above u_m for j = m.
float surface_percentile(const SurfaceSample& part, double share, const SurfaceReduce& reduce) {
  // Each corner weighs its triangle's area: a third of it, scaled by 3.
  const std::uint64_t weight = 3 * total_area(part, reduce);
  const double target = share * double(weight);
  if (double(weight) <= target)  // every elevation below
    return std::nextafter(key_value(extreme_keys(part, reduce).second), std::numeric_limits<float>::infinity());
  std::uint64_t below = 0, at = 0;
  const std::uint32_t q = crossing_key(part, target, reduce, below, at);
  const auto [lower, higher] = neighbour_keys(part, q, reduce);
  const double passed = double(below + at);
  const bool take_q = passed - target < target - double(below);
  if (take_q) {
    if (higher == no_key) return std::nextafter(key_value(q), std::numeric_limits<float>::infinity());
    return float(0.5 * (double(key_value(q)) + double(key_value(higher))));
  }
  if (lower == no_key) return key_value(q);
  return float(0.5 * (double(key_value(lower)) + double(key_value(q))));
}

// The percentile alone is off by up to 1.4% of the area on a level-4 mesh:
// bisection between the percentiles of ocean -/+ 0.05 brings the cut
// triangles' share within 1e-6 of ocean.
PlanetLevels planet_levels(const SurfaceSample& part, double ocean, const SurfaceReduce& reduce, unsigned threads) {
  PlanetLevels levels;
  const auto [lowest, highest] = extreme_keys(part, reduce);
  levels.lowest = key_value(lowest);
  levels.highest = key_value(highest);
  const float start = surface_percentile(part, ocean, reduce);
  if (ocean <= 0 || ocean >= 1) {
    levels.sea_level = start;
    return levels;
  }
  double low = surface_percentile(part, std::max(0.0, ocean - 0.05), reduce);
  double high = surface_percentile(part, std::min(1.0, ocean + 0.05), reduce);
  const std::uint64_t total = total_area(part, reduce);
  double best = start;
  double best_error = std::abs(flooded_share(part, total, best, reduce, threads) - ocean);
  for (int step = 0; step < 60 && best_error > 1e-6; ++step) {
    const double middle = 0.5 * (low + high);
    const double share = flooded_share(part, total, middle, reduce, threads);
    if (std::abs(share - ocean) < best_error) {
      best = middle;
      best_error = std::abs(share - ocean);
    }
    (share < ocean ? low : high) = middle;
  }
  levels.sea_level = float(best);
  return levels;
}

}  // namespace glint::terrain
