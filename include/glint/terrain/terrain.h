#pragma once
// Fractal terrain: heightfields of a chosen surface dimension D = 3 - H
// (H the Hurst exponent), by the course's methods and the usual modern ones.
//
// The terrain covers the unit square [0, 1]^2 (or the square of a tile, see
// TerrainOptions::tile) with size x size samples, row 0 at y = 0. Every
// method aims at fractional Brownian motion: Var(z(p + h) - z(p)) grows as
// |h|^(2H). Each maps D to its own parameters:
//   fbm            octaves of gradient noise at lacunarity L with gain L^-H
//   spectral       amplitudes |k|^-(H + 1) with random phases, one inverse FFT
//   midpoint       edge midpoints of the grid's triangles (Fournier, Fussell
//                  and Carpenter), displacements of variance
//                  sigma^2 l^(2H) (2^-2H - 1/4) for an edge of length l
//   diamond-square the square grid's diamond and square steps, the
//                  displacement scaled by 2^(-H/2) per half step
//   triangles      the course's method: displace a point near each
//                  triangle's centre, join it to the corners, recurse
// Random numbers come from hashes of the seed and the sample's position, so
// the result is the same on every machine and for any thread count.

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glint/core/image.h>
#include <glint/core/result.h>

namespace glint::terrain {

enum class TerrainMethod { fbm, spectral, midpoint, diamond_square, triangles };

Result<TerrainMethod> parse_terrain_method(
    std::string_view name);  // "fbm", "spectral", "midpoint", "diamond-square", "triangles"
std::string terrain_method_name(TerrainMethod method);

// Samples in row-major order, row 0 first.
struct Heightfield {
  int width = 0;
  int height = 0;
  std::vector<float> heights;

  [[nodiscard]] float at(int x, int y) const { return heights[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
};

// Largest side and sample count a terrain may have (the grid's floats plus
// the generators' work space stay under about 1.5 GiB).
inline constexpr int max_terrain_size = 8193;

// The most control heights a shape may have (256 x 256).
inline constexpr std::size_t max_shape_controls = std::size_t{1} << 16;

// An initial coarse shape that the fractal detail refines.
struct TerrainShape {
  // Control heights on a regular grid over the terrain (row-major, rows of
  // `columns`), in the same units as the result. Empty: a flat start.
  std::vector<double> controls;
  int columns = 0;
  int rows = 0;
};

// A cone (a single peak at the centre, falling to 0 at the edges) and a
// ridge (along the diagonal from (0, 0) to (1, 1)), as control grids.
TerrainShape cone_shape(double peak, int resolution = 9);
TerrainShape ridge_shape(double peak, int resolution = 9);

// The shapes known by name, as `glint terrain --shape` and glint.terrain take
// them: "none" (a flat start), "cone" and "ridge" of the given peak; nullopt
// for any other name.
std::optional<TerrainShape> named_shape(std::string_view name, double peak);

struct TerrainOptions {
  TerrainMethod method = TerrainMethod::fbm;
  double dimension = 2.15;  // D in (2, 3)
  int size = 513;           // samples per side, 2 .. max_terrain_size
  std::uint64_t seed = 1;
  // The standard deviation of z(p + h) - z(p) for |h| = the terrain's width,
  // before normalisation (see `normalize`).
  double amplitude = 0.25;
  // fbm: the first octave's frequency in cycles per terrain width, the
  // lacunarity, and the octaves (0: down to a wavelength of one sample).
  double frequency = 1.0;
  double lacunarity = 2.0;
  int octaves = 0;
  // The coarse shape; midpoint and diamond-square start from it exactly (the
  // size must then be (columns - 1) 2^k + 1 with rows == columns), the others
  // add their detail to its bilinear interpolation.
  TerrainShape shape;
  // A tile of a larger terrain (fbm and midpoint only): tile (i, j) covers
  // [i, i + 1] x [j, j + 1], and neighbouring tiles share their edge samples
  // exactly. Tiles are not normalised, so that they join.
  int tile_x = 0;
  int tile_y = 0;
  bool tiled = false;
  // Maps the heights linearly onto [0, 1] (min 0, max 1); ignored for tiles.
  bool normalize = true;
};

// Checks every option before any work; errors name the option.
Status validate_terrain_options(const TerrainOptions& options);

// Once *cancel is set (from any thread) the generator leaves its remaining
// rows and levels undone and returns the error "cancelled"; a cancel that
// is never set changes nothing in the result.
Result<Heightfield> generate_terrain(const TerrainOptions& options, int threads = 0,
                                     const std::atomic<bool>* cancel = nullptr);

// The height below which `fraction` of the samples lie (0 <= fraction <= 1).
float height_quantile(const Heightfield& field, double fraction);

// The heights with everything below `sea_level` raised to it (flat water).
Heightfield flooded(const Heightfield& field, float sea_level);

// The heights as 16-bit grey samples, `low` at 0 and `high` at 65535,
// clamped (a heightmap file); low >= high maps every height as if the range were 1.
Image16 heightmap_image(const Heightfield& field, float low, float high);
// The same over the field's own range, lowest height to highest.
Image16 heightmap_image(const Heightfield& field);

}  // namespace glint::terrain
