#pragma once
// Fractal planets: fBm elevation on a sphere, oceans, land colours, clouds
// and a limb glow, as one mesh the scene renderer draws (docs/planets.md).
//
// Elevation is 3D fBm sampled at points of the unit sphere, so it has no seam
// and no pinching at the poles: it depends on the point, never on a
// latitude/longitude grid. The mesh is a subdivided icosahedron whose
// vertices are moved along their directions by the elevation. The north pole
// is +y (y up, as a scene's default camera has it).
//
// The sea level is the elevation below which `ocean` of the surface area
// lies. Triangles that cross it are cut along the shoreline (where the
// elevation, interpolated linearly along the edges, equals the sea level),
// and the water is drawn flat at the sea-level radius. The level starts as
// the area-weighted percentile of the vertices' elevations (each vertex
// weighs a third of the area of its triangles on the unit icosphere) and is
// refined by bisection until the cut triangles hold `ocean` of the area to
// within 1e-6. Areas are summed as integers (units of 2^-56), so the sums
// do not depend on their order and the level is the same bits when the
// surface is split over processes (planet_levels).
//
// Heights: with e the fBm value, s the sea level and e_max the highest vertex,
// a land vertex stands at radius * (1 + relief * (e - s) / (e_max - s)): the
// highest peak is relief * radius above the sea.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include <glint/core/result.h>
#include <glint/geometry/mesh.h>
#include <glint/terrain/noise.h>

namespace glint::terrain {

// Icosphere levels: level n has 10 * 4^n + 2 vertices and 20 * 4^n triangles.
// Level 9 (2,621,442 vertices; with its clouds about 3 million mesh vertices
// and 550 MB at the peak of building) is the most glint builds.
inline constexpr int max_planet_subdivisions = 9;

struct PlanetOptions {
  double radius = 1.0;     // of the sea surface, > 0
  double dimension = 2.2;  // surface fractal dimension D in (2, 3); H = 3 - D, fBm gain = lacunarity^-H
  std::uint32_t seed = 1;
  double ocean = 0.7;    // share of the surface area under water, in [0, 1]
  double relief = 0.03;  // the highest peak's height above the sea as a share of the radius, in [0, 0.5]
  // Snow covers land above this height at the equator, as a share of the
  // highest peak's height (0 = the shore, 1 = the peak); the line falls
  // towards the poles, below the sea at high latitudes, where the sea freezes.
  double snow_line = 0.75;  // in [0, 1]
  int subdivisions = 7;     // icosphere level, 0 .. max_planet_subdivisions
  double clouds = 0.4;      // share of the sky covered by clouds, in [0, 1]; 0 = no cloud layer
  bool atmosphere = true;   // the limb glow
  int octaves = 10;         // of the elevation fBm, 1 .. max_fbm_octaves
  double frequency = 1.2;   // of the first octave, in cycles per unit of the unit sphere, > 0
};

// Checks every field against the limits above before any work is done.
// Errors name the field ("dimension", "ocean", ...).
Status validate_planet_options(const PlanetOptions& options);

// The elevation fBm's parameters: lacunarity 2, gain 2^-(3 - D).
FbmOptions elevation_fbm(const PlanetOptions& options);

// The point of the unit sphere at a latitude and longitude (degrees; +y is
// north, longitude 0 is +x, 90 east is -z). Computed with turn-based
// trigonometry, so that longitudes -180 and +180 give the same point and both
// poles one point whatever the longitude.
glm::vec3 unit_vector_from_lat_lon(double latitude_degrees, double longitude_degrees);

// fBm elevation at points of the unit sphere: out[i] = fbm(points[i]).
// Parallel over chunks; identical for any thread count.
void planet_elevations(const PlanetOptions& options, std::span<const glm::vec3> points, std::span<float> out,
                       unsigned threads = 0);

// The vertices (on the unit sphere) and triangles of the icosahedron
// subdivided `level` times, each edge split at its midpoint and pushed out to
// the sphere. Deterministic: the same level gives the same arrays.
struct Icosphere {
  std::vector<glm::vec3> vertices;
  std::vector<std::uint32_t> triangles;  // counter-clockwise seen from outside
};
Icosphere make_icosphere(int level);

// Patch `patch` of the 20 * 4^patch_level triangles of make_icosphere(
// patch_level) (0 <= patch_level <= level), subdivided to `level`: its
// vertices are the same floats as those of make_icosphere(level) (an edge
// shared by two patches has the same vertices in both), and its triangles
// are make_icosphere(level)'s triangles [patch * 4^(level - patch_level),
// (patch + 1) * 4^(level - patch_level)), in order, with the same corners in
// the same order (numbered as the patch's vertices).
Icosphere make_icosphere_patch(int level, int patch_level, std::size_t patch);

// What the sea level is chosen from: the triangles of (part of) the
// icosphere, each its corners' elevations and its area (on the unit
// icosphere) in units of planet_area_unit, an integer so that sums over any
// split of the surface are exact.
inline constexpr double planet_area_unit = 0x1p-56;
struct SurfaceSample {
  std::vector<float> elevations;      // 3 per triangle: its corners', in order
  std::vector<std::uint64_t> areas;   // 1 per triangle
};
void append_surface_sample(SurfaceSample& sample, const Icosphere& sphere, std::span<const float> elevation);

// Reductions over every process that holds part of the surface, in place:
// the element-wise sum (exact: integers) and minimum. Left empty, one
// process holds all of it.
struct SurfaceReduce {
  std::function<void(std::span<std::uint64_t>)> sum;
  std::function<void(std::span<std::uint32_t>)> min;
};

// The elevations the colours and heights are measured from.
struct PlanetLevels {
  float sea_level = 0;            // `ocean` of the area below it (see above)
  float lowest = 0, highest = 0;  // the lowest and highest vertices'
};

// The levels of the surface whose parts the processes hold, on every
// process (each calls it with its part, the same options and the same
// reduce): the same bits however the surface is split. Memory: the
// samples; communication: about 30 reductions of up to 32 KB.
PlanetLevels planet_levels(const SurfaceSample& part, double ocean, const SurfaceReduce& reduce = {},
                           unsigned threads = 0);

// The elevation of which `share` of the sample's area (each triangle's
// third on each corner) lies below: the area-weighted percentile the sea
// level starts from.
float surface_percentile(const SurfaceSample& part, double share, const SurfaceReduce& reduce = {});

// The land and water of `sphere` (the whole icosphere or a patch of it) as
// build_planet makes them: per vertex its height and colour, the shoreline
// cut, land normals averaging the sphere's (patch's) own triangles,
// materials [land, ocean] and groups "land" and "ocean".
geometry::Mesh planet_surface(const PlanetOptions& options, const Icosphere& sphere, std::span<const float> elevation,
                              const PlanetLevels& levels);

// What build_planet returns besides the mesh.
struct Planet {
  // Materials [land, ocean, clouds, glow] (clouds and glow present when
  // asked for, and drawn in this order). Groups "land", "ocean", "clouds" and
  // "glow" name the ranges; a group with nothing in it is left out. Land and
  // ocean are opaque and lit, coloured per vertex; the clouds are white with
  // per-vertex alpha, lit, translucent (opacity < 1); the glow is unlit
  // (illum 0) and translucent.
  geometry::Mesh mesh;
  float sea_level = 0;            // the fBm elevation of the sea surface
  float lowest = 0, highest = 0;  // the fBm elevations of the lowest and highest vertices
  double cloud_radius = 0;        // 0 without clouds
  double glow_radius = 0;         // the sphere whose silhouette the glow rings; 0 without a glow
};

// Which parts build_planet makes.
struct PlanetParts {
  bool clouds = true;  // with options.clouds > 0
  bool glow = true;    // with options.atmosphere and an eye outside the atmosphere
};

// Builds the planet seen from `eye` (object coordinates; the glow is a ring
// facing it). Fails for options that validate_planet_options refuses, and
// with "cancelled" once *cancel is set (from any thread): the sphere's
// levels, the elevations' and clouds' chunks not yet started and the later
// stages are left undone.
Result<Planet> build_planet(const PlanetOptions& options, const glm::vec3& eye, unsigned threads = 0,
                            const PlanetParts& parts = {}, const std::atomic<bool>* cancel = nullptr);

// The colour of land at normalised height h (0 = shore, 1 = highest peak)
// and latitude sine `sin_latitude` (the unit point's y), and of water at
// normalised depth d (0 = shore, 1 = deepest point).
glm::vec3 land_color(double h, double sin_latitude, double snow_line);
glm::vec3 water_color(double d, double sin_latitude, double snow_line);

}  // namespace glint::terrain
