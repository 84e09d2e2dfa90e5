#pragma once
// Shared by the scalar reference (noise.cpp) and the SIMD kernels
// (noise_simd.cpp): the lattice constants, the hash and the per-octave plan.
// Both files spell out the same operations in the same order (the same fused
// multiply-adds), so the two agree bit for bit; the constants live here so
// that they are the same floats.

#include <cstddef>
#include <cstdint>

#include <glint/terrain/noise.h>

namespace glint::terrain::detail {

// Skew and unskew factors of the simplex lattice: F = (sqrt(n + 1) - 1) / n,
// G = (1 - 1 / sqrt(n + 1)) / n.
inline constexpr float skew_2d = 0.36602540378443864676f;
inline constexpr float unskew_2d = 0.21132486540518711775f;
inline constexpr float unskew_2d_minus_one = unskew_2d - 1.0f;
inline constexpr float two_unskew_2d_minus_one = 2.0f * unskew_2d - 1.0f;
inline constexpr float skew_3d = 1.0f / 3.0f;

// 3D offsets are taken reflected through the plane x + y + z = 0, R(d) =
// d - (2/3) (d . 1) 1 (FastNoise2's formulation). R keeps lengths and dot
// products, so with each gradient g replaced by R(g) the noise is the same
// function; and where the unskewed offsets from the cell's four corners are
// d0, d0 - e_i + G, d0 - e_i - e_j + 2G and d0 - 1 + 3G (G = 1/6), the
// reflected ones are d0' = f - (f . 1) / 2 for the cell fraction f, then
// d0' + 1/2 - e_i, d0' + 1 - e_i - e_j and d0' + 1/2: each corner an add or
// none per axis. |d3'|^2 = |d0'|^2 + (d0' . 1) + 3/4, which gives the last
// corner's kernel from the first one's.
inline constexpr float reflected_unskew_3d = -0.5f;
inline constexpr float reflected_last_corner = 0.5f;
inline constexpr float reflected_last_corner_distance = 0.75f;

// Squared radius of the kernel (r0^2 - d^2)^4: 0.5 is the largest that keeps
// every kernel inside the simplices around its corner, so the sum is continuous.
inline constexpr float kernel_radius_squared = 0.5f;

// 2D gradients are (+-1, +-a) and (+-a, +-1) with a = tan(pi / 8): eight
// directions 45 degrees apart, none along an axis.
inline constexpr float gradient_2d_minor = 0.41421356237309504880f;

// Perlin's twelve cube-edge gradients (four of them twice), indexed by a
// hash's top four bits, reflected as above: an edge g with g . 1 = 0 stays
// as it is, one with g . 1 = +-2 becomes g -+ 4/3 (components +-1/3, +-4/3).
struct GradientTable3 {
  alignas(64) float x[16], y[16], z[16];
};

constexpr GradientTable3 make_reflected_gradients_3d() {
  GradientTable3 table{};
  for (int top = 0; top < 16; ++top) {
    // Components u and v are picked by top < 8, top < 4 and (top | 2) == 14; bits 0 and 1 give their signs.
    double g[3] = {0.0, 0.0, 0.0};
    g[top < 8 ? 0 : 1] = (top & 1) ? -1.0 : 1.0;
    g[top < 4 ? 1 : ((top | 2) == 14 ? 0 : 2)] = (top & 2) ? -1.0 : 1.0;
    const double reflect = 2.0 / 3.0 * (g[0] + g[1] + g[2]);
    table.x[top] = static_cast<float>(g[0] - reflect);
    table.y[top] = static_cast<float>(g[1] - reflect);
    table.z[top] = static_cast<float>(g[2] - reflect);
  }
  return table;
}

inline constexpr GradientTable3 reflected_gradients_3d = make_reflected_gradients_3d();

// Multiply the raw kernel sums into [-1, 1] (see noise.h for the bound).
inline constexpr float noise_2d_scale = 92.4f;
inline constexpr float noise_3d_scale = 76.8f;

// Lattice coordinates are hashed as (seed ^ i * prime_x ^ j * prime_y ^ ...) * hash_multiplier;
// the gradient comes from the top bits, the best mixed ones of a product.
inline constexpr std::uint32_t prime_x = 0x9E3779B1u;
inline constexpr std::uint32_t prime_y = 0x85EBCA77u;
inline constexpr std::uint32_t prime_z = 0xC2B2AE3Du;
inline constexpr std::uint32_t hash_multiplier = 0x27D4EB2Du;

inline constexpr std::uint32_t lattice_hash(std::uint32_t seed, std::uint32_t x_primed, std::uint32_t y_primed) {
  return (seed ^ x_primed ^ y_primed) * hash_multiplier;
}
inline constexpr std::uint32_t lattice_hash(std::uint32_t seed, std::uint32_t x_primed, std::uint32_t y_primed,
                                            std::uint32_t z_primed) {
  return (seed ^ x_primed ^ y_primed ^ z_primed) * hash_multiplier;
}

// Scaled coordinates must stay below this in magnitude so that every lattice
// cell (under twice the coordinate) is below 2^22, well inside an int32; a
// point beyond it at its highest octave, or not finite, gives 0. At 2^20 a
// float resolves 1/8 of a cycle, so nothing useful is lost.
inline constexpr float coordinate_limit = 1048576.0f;  // 2^20

// Everything an fBm evaluation needs, computed once per call. weight[i] is
// gain^i times the noise scale.
struct OctavePlan {
  int count = 0;
  float frequency[max_fbm_octaves] = {};
  float weight[max_fbm_octaves] = {};
  std::uint32_t seed[max_fbm_octaves] = {};
  float highest_frequency = 0.0f;
  // Lacunarity 2: each octave's point is the one before doubled (an add
  // where a multiply by the frequency would be; the same numbers but where
  // the point is subnormal), in the scalar code and the kernels alike.
  bool frequencies_double = false;
};

OctavePlan make_octave_plan_2d(const FbmOptions& options);
OctavePlan make_octave_plan_3d(const FbmOptions& options);

// The SIMD kernels (noise_simd.cpp), dispatched to the best target at run time.
void fbm_2d_batch(const OctavePlan& plan, const float* x, const float* y, float* out, std::size_t count);
void fbm_3d_batch(const OctavePlan& plan, const float* x, const float* y, const float* z, float* out,
                  std::size_t count);
// One grid row: the points (x[i], y).
void fbm_2d_row(const OctavePlan& plan, const float* x, float y, float* out, std::size_t count);
// One row of a 3D grid: the points (x[i], y, z).
void fbm_3d_row(const OctavePlan& plan, const float* x, float y, float z, float* out, std::size_t count);
const char* noise_kernel_target();

}  // namespace glint::terrain::detail
