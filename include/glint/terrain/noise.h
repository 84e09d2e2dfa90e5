#pragma once
// Gradient noise and fractional Brownian motion (fBm) in 2D and 3D.
//
// The noise is simplex noise (Perlin 2001, Gustavson's formulation): the
// plane or space is cut into simplices (3 corners in 2D, 4 in 3D) by skewing
// the integer lattice, each corner gets a pseudo-random gradient, and a point
// sums the corners' contributions (r0^2 - d^2)^4 * (gradient . d) with
// r0^2 = 0.5, so each kernel reaches zero before it leaves the simplices
// around its corner and the sum is continuous. Gradients are picked by an
// integer hash of the lattice point and the seed, (seed ^ i*p1 ^ j*p2 ^ k*p3)
// times an odd constant, top bits: no permutation table. The 2D gradients
// are the eight (+-1, +-tan(pi/8)) and (+-tan(pi/8), +-1); the 3D ones
// Perlin's twelve cube edges (four of them twice).
//
// The raw sum is multiplied by 92.4 (2D) and 76.8 (3D), just under 1 / the
// largest value any choice of gradients can give (found by a dense search over
// the simplex: 0.0108196 in 2D, 0.0130072 in 3D), so the noise stays in
// [-1, 1]; over 10^6 random points one octave ranged over [-0.9997, 0.9997]
// in 2D and [-0.9984, 0.9987] in 3D, with mean 0 (within 0.001) and variance
// 0.295 (2D) and 0.154 (3D). It is zero at every lattice point (to float
// rounding of the point). 3D evaluates the same function in offsets
// reflected through the plane x + y + z = 0 (FastNoise2's formulation, fewer
// operations; src/terrain/noise_internal.h).
//
// fBm sums octaves:
//   fbm(p) = sum over i < octaves of gain^i * noise(frequency * lacunarity^i * p, seed_i)
// where seed_i is a hash of options.seed and i (every octave its own
// lattice gradients), so |fbm| <= sum of gain^i (under 2 for gain 0.5). With
// the default options (8 octaves, lacunarity 2, gain 0.5) the standard
// deviation is 0.63 (2D) and 0.45 (3D), range about [-1.8, 1.8] and [-1.6, 1.6].
// For a surface of Hurst exponent H (dimension D = 3 - H) the gain is
// lacunarity^-H: the usual gain 0.5 at lacunarity 2 is H = 1, D = 2. Every
// octave is zero at the origin, so fbm(0, 0) = 0.
//
// Every function gives the same bits on every machine, instruction set and
// thread count: the batch functions run in SIMD (Highway, dispatched at run
// time to the best target: 16 float lanes on AVX-512) with the same
// arithmetic in the same order as the scalar ones, fused multiply-adds at the
// same places (each rounded once: the instruction where the target has one,
// std::fma lane by lane where it has not, as on SSE4, which is slow there).
//
// Coordinates: a point whose |x|, |y| or |z| times the highest octave's
// frequency is 2^20 or more, or is not finite, gives 0 (at that scale a float
// resolves 1/8 of a cycle). The functions do not check the options: pass
// options that validate_fbm_options accepts (others give meaningless but
// harmless values; octaves are clamped to [0, max_fbm_octaves]).

#include <atomic>
#include <cstdint>
#include <span>

#include <glint/core/result.h>

namespace glint::terrain {

inline constexpr int max_fbm_octaves = 30;
// The highest octave's frequency, frequency * lacunarity^(octaves - 1), is at
// most 2^20 cycles per unit: beyond it a float coordinate near 1 resolves less
// than 1/16 of a cycle.
inline constexpr double max_fbm_frequency = 1048576.0;

struct FbmOptions {
  int octaves = 8;          // 1 .. max_fbm_octaves
  float lacunarity = 2.0f;  // frequency ratio between octaves, > 1
  float gain = 0.5f;        // amplitude ratio between octaves, in (0, 1)
  float frequency = 1.0f;   // of the first octave, in cycles per unit, > 0
  std::uint32_t seed = 1;
};

// Checks the options against the limits above.
Status validate_fbm_options(const FbmOptions& options);

// Single noise values (one octave, the seed used as given), in [-1, 1], zero
// at every lattice point.
float gradient_noise_2d(float x, float y, std::uint32_t seed);
float gradient_noise_3d(float x, float y, float z, std::uint32_t seed);

// fBm at one point (the reference for the batch functions).
float fbm_2d(const FbmOptions& options, float x, float y);
float fbm_3d(const FbmOptions& options, float x, float y, float z);

// fBm at many points: out[i] = fbm(x[i], y[i] [, z[i]]), in SIMD. All spans
// have the same length (if not, the shortest one's length is used).
void fbm_2d(const FbmOptions& options, std::span<const float> x, std::span<const float> y, std::span<float> out);
void fbm_3d(const FbmOptions& options, std::span<const float> x, std::span<const float> y, std::span<const float> z,
            std::span<float> out);

// fBm on a grid, rows in parallel: out[row * width + column] =
// fbm(x0 + column * step, y0 + row * step), the coordinates computed in
// double and rounded to float. out.size() == width * height (if not, or if
// width or height is not positive, out is left alone). threads 0 = all cores.
// Once *cancel is set, the rows not yet started are left alone.
void fbm_grid_2d(const FbmOptions& options, double x0, double y0, double step, int width, int height,
                 std::span<float> out, int threads, const std::atomic<bool>* cancel = nullptr);

// fBm on a 3D grid, rows (one y and z each) in parallel:
// out[(layer * height + row) * width + column] =
// fbm(x0 + column * step, y0 + row * step, z0 + layer * step), the coordinates
// computed in double and rounded to float. out.size() == width * height * depth
// (if not, or if a size is not positive, out is left alone). threads 0 = all cores.
void fbm_grid_3d(const FbmOptions& options, double x0, double y0, double z0, double step, int width, int height,
                 int depth, std::span<float> out, int threads);

// The instruction set the batch functions run on ("AVX3" is AVX-512, "AVX2",
// "SSE4", ...), chosen at run time.
const char* fbm_kernel_target();

}  // namespace glint::terrain
