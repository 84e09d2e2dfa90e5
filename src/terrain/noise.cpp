// Gradient noise and fBm: the scalar reference, option checks, the octave plan
// and the public entry points (the batch ones hand over to noise_simd.cpp).
//
// Compiled with -ffp-contract=off: the only fused multiply-adds are the
// std::fma calls, each matched by one in the SIMD kernels, so the two agree
// bit for bit.

#include <glint/terrain/noise.h>

#include <algorithm>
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

// r0^2 - d^2 for the offset d from a corner (negative outside the kernel).
float falloff(float dx, float dy) { return std::fma(-dy, dy, std::fma(-dx, dx, detail::kernel_radius_squared)); }
float falloff(float dx, float dy, float dz) {
  return std::fma(-dz, dz, std::fma(-dy, dy, std::fma(-dx, dx, detail::kernel_radius_squared)));
}

// The kernel's weight (r0^2 - d^2)^4 inside its radius, 0 outside.
float kernel_weight(float falloff) {
  const float t = falloff > 0.0f ? falloff : 0.0f;  // never NaN or -0 here, so this is also max(t, 0)
  const float t2 = t * t;
  return t2 * t2;
}

// The integral cell (|cell| < 2^22) as an integer, as the hash takes it.
std::uint32_t lattice_bits(float cell) { return static_cast<std::uint32_t>(static_cast<std::int32_t>(cell)); }

float flip_if(bool flip, float v) { return flip ? -v : v; }

// Bit 29 swaps the axes, bits 31 and 30 give the signs: +-major +- a * minor.
float gradient_dot_2d(std::uint32_t hash, float dx, float dy) {
  const bool swap = (hash & 0x20000000u) != 0;
  const float major = swap ? dy : dx;
  const float minor = swap ? dx : dy;
  return std::fma(flip_if((hash & 0x40000000u) != 0, detail::gradient_2d_minor), minor,
                  flip_if((hash & 0x80000000u) != 0, major));
}

// The reflected gradient of the top four bits (noise_internal.h).
float gradient_dot_3d(std::uint32_t hash, float dx, float dy, float dz) {
  const std::uint32_t top = hash >> 28;
  const detail::GradientTable3& g = detail::reflected_gradients_3d;
  return std::fma(g.z[top], dz, std::fma(g.y[top], dy, g.x[top] * dx));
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

  const float n = kernel_weight(falloff(x0, y0)) * gradient_dot_2d(h0, x0, y0);
  const float n01 = std::fma(kernel_weight(falloff(x1, y1)), gradient_dot_2d(h1, x1, y1), n);
  return std::fma(kernel_weight(falloff(x2, y2)), gradient_dot_2d(h2, x2, y2), n01);
}

// In offsets reflected through the plane x + y + z = 0 (FastNoise2's
// formulation, see noise_internal.h), where each corner's offset is the
// first one's plus 0, +-1/2 or 1 along each axis.
float simplex_3d(float u, float v, float w, std::uint32_t seed) {
  const float cell_x = std::floor(u);
  const float cell_y = std::floor(v);
  const float cell_z = std::floor(w);
  const float a = u - cell_x;
  const float b = v - cell_y;
  const float c = w - cell_z;
  const float sum = (a + b) + c;
  const float x0 = std::fma(sum, detail::reflected_unskew_3d, a);
  const float y0 = std::fma(sum, detail::reflected_unskew_3d, b);
  const float z0 = std::fma(sum, detail::reflected_unskew_3d, c);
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
  const float x3 = x0 + detail::reflected_last_corner;
  const float y3 = y0 + detail::reflected_last_corner;
  const float z3 = z0 + detail::reflected_last_corner;
  const float x1 = i1 ? x3 - 1.0f : x3;
  const float y1 = j1 ? y3 - 1.0f : y3;
  const float z1 = k1 ? z3 - 1.0f : z3;
  const float x2 = i2 ? x0 : x0 + 1.0f;
  const float y2 = j2 ? y0 : y0 + 1.0f;
  const float z2 = k2 ? z0 : z0 + 1.0f;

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

  const float falloff0 = falloff(x0, y0, z0);
  // |d3|^2 = |d0|^2 + (x0 + y0 + z0) + 3/4, and x0 + y0 + z0 = -sum / 2.
  const float falloff3 = falloff0 - std::fma(sum, detail::reflected_unskew_3d, detail::reflected_last_corner_distance);
  const float n = kernel_weight(falloff0) * gradient_dot_3d(h0, x0, y0, z0);
  const float n01 = std::fma(kernel_weight(falloff(x1, y1, z1)), gradient_dot_3d(h1, x1, y1, z1), n);
  const float n012 = std::fma(kernel_weight(falloff(x2, y2, z2)), gradient_dot_3d(h2, x2, y2, z2), n01);
  return std::fma(kernel_weight(falloff3), gradient_dot_3d(h3, x3, y3, z3), n012);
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
  plan.frequencies_double = options.lacunarity == 2.0f;
  return plan;
}

float fbm_2d_point(const detail::OctavePlan& plan, float x, float y) {
  if (!within_limit(x * plan.highest_frequency) || !within_limit(y * plan.highest_frequency)) return 0.0f;
  const Skewed2 p = skew(x, y);
  float u = p.u * plan.frequency[0];
  float v = p.v * plan.frequency[0];
  float sum = 0.0f;
  for (int i = 0; i < plan.count; ++i) {
    if (!plan.frequencies_double) {
      u = p.u * plan.frequency[i];
      v = p.v * plan.frequency[i];
    }
    sum = std::fma(plan.weight[i], simplex_2d(u, v, plan.seed[i]), sum);
    if (plan.frequencies_double) {
      u = u + u;
      v = v + v;
    }
  }
  return sum;
}

float fbm_3d_point(const detail::OctavePlan& plan, float x, float y, float z) {
  if (!within_limit(x * plan.highest_frequency) || !within_limit(y * plan.highest_frequency) ||
      !within_limit(z * plan.highest_frequency))
    return 0.0f;
  const Skewed3 p = skew(x, y, z);
  float u = p.u * plan.frequency[0];
  float v = p.v * plan.frequency[0];
  float w = p.w * plan.frequency[0];
  float sum = 0.0f;
  for (int i = 0; i < plan.count; ++i) {
    if (!plan.frequencies_double) {
      u = p.u * plan.frequency[i];
      v = p.v * plan.frequency[i];
      w = p.w * plan.frequency[i];
    }
    sum = std::fma(plan.weight[i], simplex_3d(u, v, w, plan.seed[i]), sum);
    if (plan.frequencies_double) {
      u = u + u;
      v = v + v;
      w = w + w;
    }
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
