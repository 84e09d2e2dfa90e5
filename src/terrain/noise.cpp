// Gradient noise and fBm: the scalar reference, option checks, the octave plan
// and the public entry points (the batch ones hand over to noise_simd.cpp).
//
// Compiled with -ffp-contract=off: every product is rounded before it is
// added, as in the SIMD kernels, so the two agree bit for bit.

#include <glint/terrain/noise.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glint/core/parallel.h>

#include "noise_internal.h"

namespace glint::terrain {
namespace {

using detail::lattice_hash;

// The kernel's contribution of one corner, given the gradient's dot product.
float kernel(float dx, float dy, float dot) {
  float t = (detail::kernel_radius_squared - dx * dx) - dy * dy;
  t = t > 0.0f ? t : 0.0f;  // t is never NaN or -0 here, so this is also max(t, 0)
  const float t2 = t * t;
  return (t2 * t2) * dot;
}

float kernel(float dx, float dy, float dz, float dot) {
  float t = ((detail::kernel_radius_squared - dx * dx) - dy * dy) - dz * dz;
  t = t > 0.0f ? t : 0.0f;  // t is never NaN or -0 here, so this is also max(t, 0)
  const float t2 = t * t;
  return (t2 * t2) * dot;
}

// The integer lattice coordinate, offset by a constant (see lattice_magic).
std::uint32_t lattice_bits(float cell) { return std::bit_cast<std::uint32_t>(cell + detail::lattice_magic); }

float flip_if(bool flip, float v) { return flip ? -v : v; }

// Bit 29 swaps the axes, bits 31 and 30 give the signs.
float gradient_dot_2d(std::uint32_t hash, float dx, float dy) {
  const bool swap = (hash & 0x20000000u) != 0;
  const float major = swap ? dy : dx;
  const float minor = swap ? dx : dy;
  return flip_if((hash & 0x80000000u) != 0, major) +
         flip_if((hash & 0x40000000u) != 0, minor * detail::gradient_2d_minor);
}

// Perlin's twelve cube-edge gradients from the top four bits (four of them
// twice); bits 28 and 29 give the signs.
float gradient_dot_3d(std::uint32_t hash, float dx, float dy, float dz) {
  const std::uint32_t top = hash >> 28;
  const float u = top < 8 ? dx : dy;
  const float v = top < 4 ? dy : ((top | 2u) == 14 ? dx : dz);
  return flip_if((hash & 0x10000000u) != 0, u) + flip_if((hash & 0x20000000u) != 0, v);
}

// Skewing is linear, so fBm skews each point once and scales the skewed
// coordinates by each octave's frequency.
struct Skewed2 {
  float u, v;
};
Skewed2 skew(float x, float y) {
  const float s = (x + y) * detail::skew_2d;
  return {x + s, y + s};
}

struct Skewed3 {
  float u, v, w;
};
Skewed3 skew(float x, float y, float z) {
  const float s = ((x + y) + z) * detail::skew_3d;
  return {x + s, y + s, z + s};
}

// Unscaled simplex noise at the skewed point (u, v); |u| and |v| are below
// twice detail::coordinate_limit.
float simplex_2d(float u, float v, std::uint32_t seed) {
  const float cell_x = std::floor(u);
  const float cell_y = std::floor(v);
  // The offsets in the cell, skewed, then unskewed.
  const float a = u - cell_x;
  const float b = v - cell_y;
  const float t = (a + b) * detail::unskew_2d;
  const float x0 = a - t;
  const float y0 = b - t;
  // The second corner is (1, 0) in the lower triangle (a > b), else (0, 1).
  const bool lower = a > b;
  const float x1 = x0 + (lower ? detail::unskew_2d_minus_one : detail::unskew_2d);
  const float y1 = y0 + (lower ? detail::unskew_2d : detail::unskew_2d_minus_one);
  const float x2 = x0 + detail::two_unskew_2d_minus_one;
  const float y2 = y0 + detail::two_unskew_2d_minus_one;

  const std::uint32_t px = lattice_bits(cell_x) * detail::prime_x;
  const std::uint32_t py = lattice_bits(cell_y) * detail::prime_y;
  const std::uint32_t px1 = px + detail::prime_x;
  const std::uint32_t py1 = py + detail::prime_y;
  const std::uint32_t h0 = lattice_hash(seed, px, py);
  const std::uint32_t h1 = lattice_hash(seed, lower ? px1 : px, lower ? py : py1);
  const std::uint32_t h2 = lattice_hash(seed, px1, py1);

  const float n0 = kernel(x0, y0, gradient_dot_2d(h0, x0, y0));
  const float n1 = kernel(x1, y1, gradient_dot_2d(h1, x1, y1));
  const float n2 = kernel(x2, y2, gradient_dot_2d(h2, x2, y2));
  return (n0 + n1) + n2;
}

float simplex_3d(float u, float v, float w, std::uint32_t seed) {
  const float cell_x = std::floor(u);
  const float cell_y = std::floor(v);
  const float cell_z = std::floor(w);
  const float a = u - cell_x;
  const float b = v - cell_y;
  const float c = w - cell_z;
  const float t = ((a + b) + c) * detail::unskew_3d;
  const float x0 = a - t;
  const float y0 = b - t;
  const float z0 = c - t;
  // The simplex is picked by the order of a, b, c: the second corner steps
  // along the largest, the third along the two largest.
  const bool x_ge_y = a >= b;
  const bool y_ge_z = b >= c;
  const bool x_ge_z = a >= c;
  const bool i1 = x_ge_y && x_ge_z;
  const bool j1 = !x_ge_y && y_ge_z;
  const bool k1 = !x_ge_z && !y_ge_z;
  const bool i2 = x_ge_y || x_ge_z;
  const bool j2 = !x_ge_y || y_ge_z;
  const bool k2 = !x_ge_z || !y_ge_z;
  const float x1 = x0 + (i1 ? detail::unskew_3d_minus_one : detail::unskew_3d);
  const float y1 = y0 + (j1 ? detail::unskew_3d_minus_one : detail::unskew_3d);
  const float z1 = z0 + (k1 ? detail::unskew_3d_minus_one : detail::unskew_3d);
  const float x2 = x0 + (i2 ? detail::two_unskew_3d_minus_one : detail::two_unskew_3d);
  const float y2 = y0 + (j2 ? detail::two_unskew_3d_minus_one : detail::two_unskew_3d);
  const float z2 = z0 + (k2 ? detail::two_unskew_3d_minus_one : detail::two_unskew_3d);
  const float x3 = x0 + detail::three_unskew_3d_minus_one;
  const float y3 = y0 + detail::three_unskew_3d_minus_one;
  const float z3 = z0 + detail::three_unskew_3d_minus_one;

  const std::uint32_t px = lattice_bits(cell_x) * detail::prime_x;
  const std::uint32_t py = lattice_bits(cell_y) * detail::prime_y;
  const std::uint32_t pz = lattice_bits(cell_z) * detail::prime_z;
  const std::uint32_t px1 = px + detail::prime_x;
  const std::uint32_t py1 = py + detail::prime_y;
  const std::uint32_t pz1 = pz + detail::prime_z;
  const std::uint32_t h0 = lattice_hash(seed, px, py, pz);
  const std::uint32_t h1 = lattice_hash(seed, i1 ? px1 : px, j1 ? py1 : py, k1 ? pz1 : pz);
  const std::uint32_t h2 = lattice_hash(seed, i2 ? px1 : px, j2 ? py1 : py, k2 ? pz1 : pz);
  const std::uint32_t h3 = lattice_hash(seed, px1, py1, pz1);

  const float n0 = kernel(x0, y0, z0, gradient_dot_3d(h0, x0, y0, z0));
  const float n1 = kernel(x1, y1, z1, gradient_dot_3d(h1, x1, y1, z1));
  const float n2 = kernel(x2, y2, z2, gradient_dot_3d(h2, x2, y2, z2));
  const float n3 = kernel(x3, y3, z3, gradient_dot_3d(h3, x3, y3, z3));
  return ((n0 + n1) + n2) + n3;
}

bool within_limit(float v) { return std::fabs(v) < detail::coordinate_limit; }

// A well-mixed seed for every octave (the murmur3 finaliser of seed + i * golden ratio).
std::uint32_t octave_seed(std::uint32_t seed, int octave) {
  std::uint32_t h = seed + static_cast<std::uint32_t>(octave) * 0x9E3779B9u;
  h ^= h >> 16;
  h *= 0x85EBCA6Bu;
  h ^= h >> 13;
  h *= 0xC2B2AE35u;
  h ^= h >> 16;
  return h;
}

detail::OctavePlan make_plan(const FbmOptions& options, float scale) {
  detail::OctavePlan plan;
  plan.count = std::clamp(options.octaves, 0, max_fbm_octaves);
  float frequency = options.frequency;
  float amplitude = 1.0f;
  for (int i = 0; i < plan.count; ++i) {
    plan.frequency[i] = frequency;
    plan.weight[i] = amplitude * scale;
    plan.seed[i] = octave_seed(options.seed, i);
    plan.highest_frequency = std::max(plan.highest_frequency, std::fabs(frequency));
    frequency = frequency * options.lacunarity;
    amplitude = amplitude * options.gain;
  }
  return plan;
}

float fbm_2d_point(const detail::OctavePlan& plan, float x, float y) {
  if (!within_limit(x * plan.highest_frequency) || !within_limit(y * plan.highest_frequency)) return 0.0f;
  const Skewed2 p = skew(x, y);
  float sum = 0.0f;
  for (int i = 0; i < plan.count; ++i) {
    const float f = plan.frequency[i];
    sum = sum + plan.weight[i] * simplex_2d(p.u * f, p.v * f, plan.seed[i]);
  }
  return sum;
}

float fbm_3d_point(const detail::OctavePlan& plan, float x, float y, float z) {
  if (!within_limit(x * plan.highest_frequency) || !within_limit(y * plan.highest_frequency) ||
      !within_limit(z * plan.highest_frequency))
    return 0.0f;
  const Skewed3 p = skew(x, y, z);
  float sum = 0.0f;
  for (int i = 0; i < plan.count; ++i) {
    const float f = plan.frequency[i];
    sum = sum + plan.weight[i] * simplex_3d(p.u * f, p.v * f, p.w * f, plan.seed[i]);
  }
  return sum;
}

}  // namespace

namespace detail {

OctavePlan make_octave_plan_2d(const FbmOptions& options) { return make_plan(options, noise_2d_scale); }
OctavePlan make_octave_plan_3d(const FbmOptions& options) { return make_plan(options, noise_3d_scale); }

}  // namespace detail

Status validate_fbm_options(const FbmOptions& options) {
  if (options.octaves < 1 || options.octaves > max_fbm_octaves)
    return make_error("fBm octaves must be between 1 and " + std::to_string(max_fbm_octaves) + ", got " +
                      std::to_string(options.octaves));
  if (!(options.lacunarity > 1.0f) || !std::isfinite(options.lacunarity))
    return make_error("fBm lacunarity must be a finite number greater than 1, got " +
                      std::to_string(options.lacunarity));
  if (!(options.gain > 0.0f && options.gain < 1.0f))
    return make_error("fBm gain must be between 0 and 1 (exclusive), got " + std::to_string(options.gain));
  if (!(options.frequency > 0.0f) || !std::isfinite(options.frequency))
    return make_error("fBm frequency must be a finite number greater than 0, got " + std::to_string(options.frequency));
  const double highest =
      static_cast<double>(options.frequency) * std::pow(static_cast<double>(options.lacunarity), options.octaves - 1);
  if (!(highest <= max_fbm_frequency))
    return make_error("fBm highest octave frequency (frequency * lacunarity^(octaves - 1)) must be at most " +
                      std::to_string(static_cast<long long>(max_fbm_frequency)) + ", got " + std::to_string(highest));
  return {};
}

float gradient_noise_2d(float x, float y, std::uint32_t seed) {
  if (!within_limit(x) || !within_limit(y)) return 0.0f;
  const Skewed2 p = skew(x, y);
  return simplex_2d(p.u, p.v, seed) * detail::noise_2d_scale;
}

float gradient_noise_3d(float x, float y, float z, std::uint32_t seed) {
  if (!within_limit(x) || !within_limit(y) || !within_limit(z)) return 0.0f;
  const Skewed3 p = skew(x, y, z);
  return simplex_3d(p.u, p.v, p.w, seed) * detail::noise_3d_scale;
}

float fbm_2d(const FbmOptions& options, float x, float y) {
  return fbm_2d_point(detail::make_octave_plan_2d(options), x, y);
}

float fbm_3d(const FbmOptions& options, float x, float y, float z) {
  return fbm_3d_point(detail::make_octave_plan_3d(options), x, y, z);
}

void fbm_2d(const FbmOptions& options, std::span<const float> x, std::span<const float> y, std::span<float> out) {
  const std::size_t count = std::min({x.size(), y.size(), out.size()});
  detail::fbm_2d_batch(detail::make_octave_plan_2d(options), x.data(), y.data(), out.data(), count);
}

void fbm_3d(const FbmOptions& options, std::span<const float> x, std::span<const float> y, std::span<const float> z,
            std::span<float> out) {
  const std::size_t count = std::min({x.size(), y.size(), z.size(), out.size()});
  detail::fbm_3d_batch(detail::make_octave_plan_3d(options), x.data(), y.data(), z.data(), out.data(), count);
}

const char* fbm_kernel_target() { return detail::noise_kernel_target(); }

void fbm_grid_2d(const FbmOptions& options, double x0, double y0, double step, int width, int height,
                 std::span<float> out, int threads, const std::atomic<bool>* cancel) {
  if (width <= 0 || height <= 0) return;
  const auto columns = static_cast<std::size_t>(width);
  const auto rows = static_cast<std::size_t>(height);
  if (out.size() != columns * rows) return;
  const detail::OctavePlan plan = detail::make_octave_plan_2d(options);
  std::vector<float> x(columns);
  for (std::size_t c = 0; c < columns; ++c) x[c] = static_cast<float>(x0 + static_cast<double>(c) * step);
  parallel_for(rows, static_cast<unsigned>(std::max(threads, 0)), [&](std::size_t row) {
    if (cancel != nullptr && cancel->load(std::memory_order_relaxed)) return;
    const auto y = static_cast<float>(y0 + static_cast<double>(row) * step);
    detail::fbm_2d_row(plan, x.data(), y, out.data() + row * columns, columns);
  });
}

void fbm_grid_3d(const FbmOptions& options, double x0, double y0, double z0, double step, int width, int height,
                 int depth, std::span<float> out, int threads) {
  if (width <= 0 || height <= 0 || depth <= 0) return;
  const auto columns = static_cast<std::size_t>(width);
  const auto rows = static_cast<std::size_t>(height);
  const auto layers = static_cast<std::size_t>(depth);
  if (out.size() / columns / rows != layers || out.size() != columns * rows * layers) return;
  const detail::OctavePlan plan = detail::make_octave_plan_3d(options);
  std::vector<float> x(columns);
  for (std::size_t c = 0; c < columns; ++c) x[c] = static_cast<float>(x0 + static_cast<double>(c) * step);
  parallel_for(rows * layers, static_cast<unsigned>(std::max(threads, 0)), [&](std::size_t line) {
    const auto y = static_cast<float>(y0 + static_cast<double>(line % rows) * step);
    const auto z = static_cast<float>(z0 + static_cast<double>(line / rows) * step);
    detail::fbm_3d_row(plan, x.data(), y, z, out.data() + line * columns, columns);
  });
}

}  // namespace glint::terrain
