#pragma once
// Shared by the scalar reference (noise.cpp) and the SIMD kernels
// (noise_simd.cpp): the lattice constants, the hash and the per-octave plan.
// Both files spell out the same operations in the same order, so the two agree
// bit for bit; the constants live here so that they are the same floats.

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
inline constexpr float unskew_3d = 1.0f / 6.0f;
inline constexpr float unskew_3d_minus_one = unskew_3d - 1.0f;
inline constexpr float two_unskew_3d = 2.0f * unskew_3d;
inline constexpr float two_unskew_3d_minus_one = 2.0f * unskew_3d - 1.0f;
inline constexpr float three_unskew_3d_minus_one = 3.0f * unskew_3d - 1.0f;

// Squared radius of the kernel (r0^2 - d^2)^4: 0.5 is the largest that keeps
// every kernel inside the simplices around its corner, so the sum is continuous.
inline constexpr float kernel_radius_squared = 0.5f;

// 2D gradients are (+-1, +-a) and (+-a, +-1) with a = tan(pi / 8): eight
// directions 45 degrees apart, none along an axis.
inline constexpr float gradient_2d_minor = 0.41421356237309504880f;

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

// Lattice cells become integers without a float-to-int conversion: for an
// integral float |c| < 2^22, the bits of c + 1.5 * 2^23 are those of the
// constant plus c, which is all the hash needs (and one add, where Highway's
// ConvertTo spends five instructions guarding against overflow).
inline constexpr float lattice_magic = 12582912.0f;

// Scaled coordinates must stay below this in magnitude so that every lattice
// cell (under twice the coordinate) is below 2^22; a point beyond it at its
// highest octave, or not finite, gives 0. At 2^20 a float resolves 1/8 of a
// cycle, so nothing useful is lost.
inline constexpr float coordinate_limit = 1048576.0f;  // 2^20

// Everything an fBm evaluation needs, computed once per call. weight[i] is
// gain^i times the noise scale.
struct OctavePlan {
  int count = 0;
  float frequency[max_fbm_octaves] = {};
  float weight[max_fbm_octaves] = {};
  std::uint32_t seed[max_fbm_octaves] = {};
  float highest_frequency = 0.0f;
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
