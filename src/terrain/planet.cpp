#include <glint/terrain/planet.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <unordered_map>

#include <glm/geometric.hpp>

#include <glint/core/parallel.h>
#include <glint/core/portable_math.h>
#include <glint/core/random.h>

namespace glint::terrain {
namespace {

bool stopped(const std::atomic<bool>* cancel) { return cancel != nullptr && cancel->load(std::memory_order_relaxed); }

double smoothstep(double edge0, double edge1, double x) {
  const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

glm::vec3 mix(const glm::vec3& a, const glm::vec3& b, double t) { return a + (b - a) * float(t); }

// The snow line's height (as a share of the highest peak) at a latitude: the
// given line at the equator, falling with |sin latitude|^3 to below the sea
// (-polar_snow_depth) at the poles.
constexpr double polar_snow_depth = 0.2;
double snow_height(double sin_latitude, double snow_line) {
  const double s = std::abs(sin_latitude);
  return snow_line - (snow_line + polar_snow_depth) * s * s * s;
}

std::string format_count(std::uint64_t n) {
  std::string digits = std::to_string(n), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

// Clouds are soft: finer meshes than this add vertices, not detail.
constexpr int max_cloud_subdivisions = 7;

std::uint64_t icosphere_vertex_count(int level) { return 10 * (std::uint64_t{1} << (2 * level)) + 2; }

std::string format_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

Status check_range(double value, double low, double high, const char* field, const char* what) {
  if (!std::isfinite(value) || value < low || value > high)
    return make_error(std::string("expected ") + what + " in [" + format_number(low) + ", " + format_number(high) +
                          "], got " + format_number(value),
                      field);
  return {};
}

// Cloud density: fBm of 3D noise at the unit point, its domain warped by a
// coarser fBm (for swirls) and squashed along y (so that clouds stretch
// east-west in bands, as winds draw them).
// Its octaves stop where the wavelength reaches about four vertex spacings of
// the cloud mesh (level `level`: spacing about 1.1 / 2^level), so that the
// pattern is not aliased into the mesh's grid.
// Once *cancel is set the chunks not yet started are left at 0.
std::vector<float> cloud_density(const PlanetOptions& options, int level, std::span<const glm::vec3> points,
                                 unsigned threads, const std::atomic<bool>* cancel) {
  FbmOptions warp;
  warp.octaves = 3;
  warp.frequency = 1.2f;
  warp.gain = 0.5f;
  warp.seed = std::uint32_t(mix64(std::uint64_t(options.seed) ^ 0x636c6f7564ull));
  FbmOptions cloud;
  cloud.octaves = std::clamp(level - 2, 2, 7);
  cloud.frequency = 2.0f;
  cloud.gain = 0.55f;
  cloud.seed = std::uint32_t(mix64(std::uint64_t(options.seed) + 0x9e3779b97f4a7c15ull));
  std::vector<float> out(points.size());
  constexpr std::size_t chunk = 4096;
  parallel_for((points.size() + chunk - 1) / chunk, threads, [&](std::size_t c) {
    if (stopped(cancel)) return;
    const std::size_t begin = c * chunk, end = std::min(points.size(), begin + chunk), n = end - begin;
    std::vector<float> x(n), y(n), z(n), wx(n), wy(n), wz(n);
    for (std::size_t i = 0; i < n; ++i) {
      x[i] = points[begin + i].x;
      y[i] = points[begin + i].y;
      z[i] = points[begin + i].z;
    }
    // Three warp components from one field at offset points.
    std::vector<float> ox(n), oy(n), oz(n);
    fbm_3d(warp, x, y, z, wx);
    for (std::size_t i = 0; i < n; ++i) {
      ox[i] = x[i] + 5.2f;
      oy[i] = y[i] + 1.3f;
      oz[i] = z[i] - 2.7f;
    }
    fbm_3d(warp, ox, oy, oz, wy);
    for (std::size_t i = 0; i < n; ++i) {
      ox[i] = x[i] - 3.1f;
      oy[i] = y[i] + 4.4f;
      oz[i] = z[i] + 0.9f;
    }
    fbm_3d(warp, ox, oy, oz, wz);
    constexpr float warp_amount = 0.45f, band_squash = 1.8f;
    for (std::size_t i = 0; i < n; ++i) {
      ox[i] = x[i] + warp_amount * wx[i];
      oy[i] = (y[i] + warp_amount * wy[i]) * band_squash;
      oz[i] = z[i] + warp_amount * wz[i];
    }
    fbm_3d(cloud, ox, oy, oz, std::span<float>(out).subspan(begin, n));
  });
  return out;
}

// Which side of the sea level an edge's two ends lie on, and where it crosses.
struct ShorePoint {
  std::uint32_t land = 0, water = 0;  // the two vertices made at the crossing
};

std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  return a < b ? (std::uint64_t(a) << 32 | b) : (std::uint64_t(b) << 32 | a);
}

geometry::MeshMaterial material(const char* name, const glm::vec3& diffuse, int illum, float opacity) {
  geometry::MeshMaterial m;
  m.name = name;
  m.ambient = diffuse;
  m.diffuse = diffuse;
  m.illum = illum;
  m.opacity = opacity;
  return m;
}

// Appends `indices` as a range of triangles of `material` and a group `name` (none when empty).
void add_range(geometry::Mesh& mesh, const char* name, const std::vector<std::uint32_t>& indices,
               std::uint32_t material) {
  if (indices.empty()) return;
  mesh.groups.push_back({name, std::uint32_t(mesh.ranges.size()), 1});
  mesh.ranges.push_back(
      {geometry::Primitive::triangles, std::uint32_t(mesh.indices.size()), std::uint32_t(indices.size()), material});
  mesh.indices.insert(mesh.indices.end(), indices.begin(), indices.end());
}

// A third of the area of every triangle of `sphere` goes to each of its corners.
std::vector<double> vertex_areas(const Icosphere& sphere) {
  std::vector<double> area(sphere.vertices.size(), 0.0);
  for (std::size_t t = 0; t < sphere.triangles.size(); t += 3) {
    const glm::dvec3 a(sphere.vertices[sphere.triangles[t]]), b(sphere.vertices[sphere.triangles[t + 1]]),
        c(sphere.vertices[sphere.triangles[t + 2]]);
    const double third = glm::length(glm::cross(b - a, c - a)) / 6.0;
    for (int k = 0; k < 3; ++k) area[sphere.triangles[t + std::size_t(k)]] += third;
  }
  return area;
}

}  // namespace

Status validate_planet_options(const PlanetOptions& o) {
  if (!std::isfinite(o.radius) || o.radius <= 0 || o.radius > 1e12)
    return make_error("expected a radius in (0, 1e12], got " + format_number(o.radius), "radius");
  if (!std::isfinite(o.dimension) || o.dimension <= 2 || o.dimension >= 3)
    return make_error(
        "expected a surface dimension D with 2 < D < 3 (H = 3 - D in (0, 1)), got " + format_number(o.dimension),
        "dimension");
  GLINT_TRY(check_range(o.ocean, 0, 1, "ocean", "a share of the surface"));
  GLINT_TRY(check_range(o.relief, 0, 0.5, "relief", "a height as a share of the radius"));
  GLINT_TRY(check_range(o.snow_line, 0, 1, "snowLine", "a share of the highest peak's height"));
  GLINT_TRY(check_range(o.clouds, 0, 1, "clouds", "a share of the sky"));
  if (o.subdivisions < 0 || o.subdivisions > max_planet_subdivisions) {
    const std::string asked = o.subdivisions < 0 ? std::to_string(o.subdivisions)
                              : o.subdivisions > 20
                                  ? std::to_string(o.subdivisions) + " (over 10^12 vertices)"
                                  : std::to_string(o.subdivisions) + " (" +
                                        format_count(icosphere_vertex_count(o.subdivisions)) + " vertices)";
    return make_error("expected an icosphere level from 0 to " + std::to_string(max_planet_subdivisions) + " (" +
                          format_count(icosphere_vertex_count(max_planet_subdivisions)) +
                          " vertices, the most that fits in memory with its clouds), got " + asked,
                      "subdivisions");
  }
  if (o.octaves < 1 || o.octaves > max_fbm_octaves)
    return make_error("expected 1 to " + std::to_string(max_fbm_octaves) + " octaves, got " + std::to_string(o.octaves),
                      "octaves");
  if (!std::isfinite(o.frequency) || o.frequency <= 0 || o.frequency > 1e6)
    return make_error("expected a frequency in (0, 1e6], got " + format_number(o.frequency), "frequency");
  return {};
}

FbmOptions elevation_fbm(const PlanetOptions& options) {
  FbmOptions fbm;
  fbm.octaves = options.octaves;
  fbm.lacunarity = 2.0f;
  fbm.gain = float(portable_pow(2.0, -(3.0 - options.dimension)));
  fbm.frequency = float(options.frequency);
  fbm.seed = options.seed;
  return fbm;
}

glm::vec3 unit_vector_from_lat_lon(double latitude_degrees, double longitude_degrees) {
  const auto [cos_lat, sin_lat] = portable_cos_sin_turns(latitude_degrees / 360.0);
  const auto [cos_lon, sin_lon] = portable_cos_sin_turns(longitude_degrees / 360.0);
  // Adding 0.0 turns a negative zero (sin of -180 degrees, cos at a pole) into +0.
  return {float(cos_lat * cos_lon + 0.0), float(sin_lat + 0.0), float(-cos_lat * sin_lon + 0.0)};
}

namespace {

// planet_elevations; once *cancel is set the chunks not yet started are left alone.
void elevations(const PlanetOptions& options, std::span<const glm::vec3> points, std::span<float> out,
                unsigned threads, const std::atomic<bool>* cancel) {
  const FbmOptions fbm = elevation_fbm(options);
  constexpr std::size_t chunk = 4096;
  parallel_for((points.size() + chunk - 1) / chunk, threads, [&](std::size_t c) {
    if (stopped(cancel)) return;
    const std::size_t begin = c * chunk, end = std::min(points.size(), begin + chunk), n = end - begin;
    std::vector<float> x(n), y(n), z(n);
    for (std::size_t i = 0; i < n; ++i) {
      x[i] = points[begin + i].x;
      y[i] = points[begin + i].y;
      z[i] = points[begin + i].z;
    }
    fbm_3d(fbm, x, y, z, out.subspan(begin, n));
  });
}

}  // namespace

void planet_elevations(const PlanetOptions& options, std::span<const glm::vec3> points, std::span<float> out,
                       unsigned threads) {
  elevations(options, points, out, threads, nullptr);
}

namespace {

// One level finer: each edge split at its midpoint, pushed out to the
// sphere, each triangle replaced by its four (corners first, then the
// middle one). A midpoint depends on its edge's two ends alone (their sum,
// normalised), so a patch subdivided apart from the rest has the same ones.
void subdivide(Icosphere& sphere) {
  // Each edge's midpoint, found from the edge's lower-numbered end: no
  // icosphere vertex has more than 6 neighbours.
  constexpr std::size_t max_valence = 6;
  const std::size_t coarse = sphere.vertices.size();
  std::vector<std::uint32_t> neighbour(coarse * max_valence), middle(coarse * max_valence);
  std::vector<std::uint8_t> known(coarse, 0);
  sphere.vertices.reserve(coarse * 4);
  auto midpoint = [&](std::uint32_t i, std::uint32_t j) {
    const std::uint32_t low = std::min(i, j), high = std::max(i, j);
    const std::size_t slots = std::size_t(low) * max_valence;
    for (std::size_t k = 0; k < known[low]; ++k)
      if (neighbour[slots + k] == high) return middle[slots + k];
    const auto index = std::uint32_t(sphere.vertices.size());
    neighbour[slots + known[low]] = high;
    middle[slots + known[low]] = index;
    ++known[low];
    const glm::dvec3 m = glm::dvec3(sphere.vertices[i]) + glm::dvec3(sphere.vertices[j]);
    sphere.vertices.push_back(glm::vec3(m / std::sqrt(glm::dot(m, m))));
    return index;
  };
  std::vector<std::uint32_t> finer;
  finer.reserve(sphere.triangles.size() * 4);
  for (std::size_t t = 0; t < sphere.triangles.size(); t += 3) {
    const std::uint32_t v0 = sphere.triangles[t], v1 = sphere.triangles[t + 1], v2 = sphere.triangles[t + 2];
    const std::uint32_t m01 = midpoint(v0, v1), m12 = midpoint(v1, v2), m20 = midpoint(v2, v0);
    finer.insert(finer.end(), {v0, m01, m20, v1, m12, m01, v2, m20, m12, m01, m12, m20});
  }
  sphere.triangles = std::move(finer);
}

// make_icosphere; once *cancel is set the levels not yet made are left out.
Icosphere icosphere(int level, const std::atomic<bool>* cancel) {
  Icosphere sphere;
  // The icosahedron with vertices (0, ±1, ±φ) and their cyclic permutations, normalised.
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0, norm = std::sqrt(1.0 + phi * phi);
  const double a = 1.0 / norm, b = phi / norm;
  const double corners[12][3] = {{-a, b, 0},  {a, b, 0},  {-a, -b, 0}, {a, -b, 0}, {0, -a, b},  {0, a, b},
                                 {0, -a, -b}, {0, a, -b}, {b, 0, -a},  {b, 0, a},  {-b, 0, -a}, {-b, 0, a}};
  for (const auto& c : corners) sphere.vertices.emplace_back(float(c[0]), float(c[1]), float(c[2]));
  sphere.triangles = {0, 11, 5,  0, 5,  1, 0, 1, 7, 0, 7,  10, 0, 10, 11, 1, 5, 9, 5, 11,
                      4, 11, 10, 2, 10, 7, 6, 7, 1, 8, 3,  9,  4, 3,  4,  2, 3, 2, 6, 3,
                      6, 8,  3,  8, 9,  4, 9, 5, 2, 4, 11, 6,  2, 10, 8,  6, 7, 9, 8, 1};
  for (int l = 0; l < level && !stopped(cancel); ++l) subdivide(sphere);
  return sphere;
}

}  // namespace

Icosphere make_icosphere(int level) { return icosphere(level, nullptr); }

Icosphere make_icosphere_patch(int level, int patch_level, std::size_t patch) {
  const Icosphere base = make_icosphere(0);
  // The patch's ancestors, a base triangle and then the child of each level
  // (the order subdivide gives them), down to the patch itself.
  const std::size_t face = patch >> (2 * patch_level);
  glm::vec3 corner[3] = {base.vertices[base.triangles[3 * face]], base.vertices[base.triangles[3 * face + 1]],
                         base.vertices[base.triangles[3 * face + 2]]};
  auto midpoint = [](const glm::vec3& i, const glm::vec3& j) {
    const glm::dvec3 m = glm::dvec3(i) + glm::dvec3(j);
    return glm::vec3(m / std::sqrt(glm::dot(m, m)));
  };
  for (int l = patch_level - 1; l >= 0; --l) {
    const glm::vec3 m01 = midpoint(corner[0], corner[1]), m12 = midpoint(corner[1], corner[2]),
                    m20 = midpoint(corner[2], corner[0]);
    const glm::vec3 children[4][3] = {
        {corner[0], m01, m20}, {corner[1], m12, m01}, {corner[2], m20, m12}, {m01, m12, m20}};
    const std::size_t child = (patch >> (2 * l)) & 3;
    for (int k = 0; k < 3; ++k) corner[k] = children[child][k];
  }
  Icosphere sphere;
  sphere.vertices.assign(corner, corner + 3);
  sphere.triangles = {0, 1, 2};
  for (int l = patch_level; l < level; ++l) subdivide(sphere);
  return sphere;
}

glm::vec3 land_color(double h, double sin_latitude, double snow_line) {
  const double lat = std::abs(sin_latitude);
  const glm::vec3 sand(0.76f, 0.70f, 0.50f), tropical(0.16f, 0.38f, 0.11f), temperate(0.30f, 0.42f, 0.17f),
      tundra(0.44f, 0.42f, 0.33f), rock(0.42f, 0.35f, 0.28f), high_rock(0.52f, 0.50f, 0.48f), snow(0.95f, 0.96f, 0.98f);
  const glm::vec3 vegetation =
      mix(mix(tropical, temperate, smoothstep(0.2, 0.5, lat)), tundra, smoothstep(0.6, 0.85, lat));
  glm::vec3 c = mix(sand, vegetation, smoothstep(0.01, 0.05, h));
  c = mix(c, rock, smoothstep(0.25, 0.5, h));
  c = mix(c, high_rock, smoothstep(0.5, 0.8, h));
  const double line = snow_height(sin_latitude, snow_line);
  return mix(c, snow, smoothstep(line - 0.03, line + 0.03, h));
}

glm::vec3 water_color(double d, double sin_latitude, double snow_line) {
  const glm::vec3 shallow(0.10f, 0.38f, 0.60f), deep(0.02f, 0.07f, 0.26f), ice(0.86f, 0.90f, 0.95f);
  const glm::vec3 c = mix(shallow, deep, std::sqrt(std::clamp(d, 0.0, 1.0)));
  // The sea freezes where the snow line is below it; deep water last.
  const double line = snow_height(sin_latitude, snow_line) + polar_snow_depth * d;
  return mix(c, ice, smoothstep(0.03, -0.03, line));
}

geometry::Mesh planet_surface(const PlanetOptions& options, const Icosphere& sphere, std::span<const float> elevation,
                              const PlanetLevels& levels) {
  const double sea = levels.sea_level;
  const double land_span = std::max(double(levels.highest) - sea, 1e-30);
  const double sea_span = std::max(sea - double(levels.lowest), 1e-30);
  const std::size_t n = sphere.vertices.size();
  const auto R = float(options.radius);
  auto is_water = [&](std::uint32_t i) { return double(elevation[i]) < sea; };

  geometry::Mesh mesh;
  // One vertex per icosphere vertex, at its height (water at the sea surface).
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec3 dir = sphere.vertices[i];
    const double e = elevation[i];
    if (e < sea) {
      mesh.positions.push_back(dir * R);
      mesh.colors.emplace_back(water_color((sea - e) / sea_span, dir.y, options.snow_line), 1.0f);
    } else {
      const double h = (e - sea) / land_span;
      mesh.positions.push_back(dir * float(options.radius * (1.0 + options.relief * h)));
      mesh.colors.emplace_back(land_color(h, dir.y, options.snow_line), 1.0f);
    }
  }

  // The shoreline: each edge between land and water gets two vertices where
  // it crosses the sea level, one coloured as shore, one as shallow water.
  std::unordered_map<std::uint64_t, ShorePoint> shore;
  std::vector<glm::vec3> shore_directions;  // per mesh vertex past the first n
  auto shore_point = [&](std::uint32_t a, std::uint32_t b) -> const ShorePoint& {
    auto [it, added] = shore.try_emplace(edge_key(a, b));
    if (added) {
      const std::uint32_t low = is_water(a) ? a : b, high = low == a ? b : a;
      const double t = (sea - elevation[low]) / (double(elevation[high]) - elevation[low]);
      const glm::dvec3 p = glm::mix(glm::dvec3(sphere.vertices[low]), glm::dvec3(sphere.vertices[high]), t);
      const glm::vec3 dir(p / std::sqrt(glm::dot(p, p)));
      it->second.land = std::uint32_t(mesh.positions.size());
      mesh.positions.push_back(dir * R);
      mesh.colors.emplace_back(land_color(0, dir.y, options.snow_line), 1.0f);
      it->second.water = std::uint32_t(mesh.positions.size());
      mesh.positions.push_back(dir * R);
      mesh.colors.emplace_back(water_color(0, dir.y, options.snow_line), 1.0f);
      shore_directions.push_back(dir);
      shore_directions.push_back(dir);
    }
    return it->second;
  };
  std::vector<std::uint32_t> land, water;
  land.reserve(sphere.triangles.size());
  water.reserve(sphere.triangles.size());
  for (std::size_t t = 0; t < sphere.triangles.size(); t += 3) {
    std::uint32_t v[3] = {sphere.triangles[t], sphere.triangles[t + 1], sphere.triangles[t + 2]};
    const int wet = int(is_water(v[0])) + int(is_water(v[1])) + int(is_water(v[2]));
    if (wet == 0 || wet == 3) {
      (wet == 0 ? land : water).insert((wet == 0 ? land : water).end(), {v[0], v[1], v[2]});
      continue;
    }
    // Rotate (keeping the winding) so that v[0] is the corner alone on its side.
    while (is_water(v[0]) == is_water(v[1]) || is_water(v[0]) == is_water(v[2])) std::rotate(v, v + 1, v + 3);
    const ShorePoint s01 = shore_point(v[0], v[1]), s02 = shore_point(v[0], v[2]);
    const bool corner_wet = is_water(v[0]);
    std::vector<std::uint32_t>& corner_side = corner_wet ? water : land;
    std::vector<std::uint32_t>& other_side = corner_wet ? land : water;
    const std::uint32_t c01 = corner_wet ? s01.water : s01.land, c02 = corner_wet ? s02.water : s02.land;
    const std::uint32_t o01 = corner_wet ? s01.land : s01.water, o02 = corner_wet ? s02.land : s02.water;
    corner_side.insert(corner_side.end(), {v[0], c01, c02});
    other_side.insert(other_side.end(), {o01, v[1], v[2], o01, v[2], o02});
  }

  // Normals: water is flat (radial); land averages its triangles' normals,
  // weighted by their areas (the cross products' lengths).
  const std::size_t surface_vertices = mesh.positions.size();
  mesh.normals.resize(surface_vertices);
  for (std::size_t i = 0; i < surface_vertices; ++i)
    mesh.normals[i] = i < n ? sphere.vertices[i] : shore_directions[i - n];
  std::vector<glm::dvec3> land_normal(surface_vertices, glm::dvec3(0));
  std::vector<bool> on_land(surface_vertices, false);
  for (std::size_t t = 0; t < land.size(); t += 3) {
    const glm::dvec3 a(mesh.positions[land[t]]), b(mesh.positions[land[t + 1]]), c(mesh.positions[land[t + 2]]);
    const glm::dvec3 face = glm::cross(b - a, c - a);
    for (int k = 0; k < 3; ++k) {
      land_normal[land[t + std::size_t(k)]] += face;
      on_land[land[t + std::size_t(k)]] = true;
    }
  }
  for (std::size_t i = 0; i < surface_vertices; ++i) {
    const double length = glm::length(land_normal[i]);
    if (on_land[i] && length > 0) mesh.normals[i] = glm::vec3(land_normal[i] / length);
  }

  mesh.materials.push_back(material("land", glm::vec3(0.8f), 1, 1.0f));
  geometry::MeshMaterial ocean = material("ocean", glm::vec3(0.1f, 0.3f, 0.6f), 2, 1.0f);
  ocean.specular = glm::vec3(0.35f);
  ocean.shininess = 40;
  mesh.materials.push_back(ocean);
  add_range(mesh, "land", land, 0);
  add_range(mesh, "ocean", water, 1);
  return mesh;
}

Result<Planet> build_planet(const PlanetOptions& options, const glm::vec3& eye, unsigned threads,
                            const PlanetParts& parts, const std::atomic<bool>* cancel) {
  GLINT_TRY(validate_planet_options(options));
  const Error cancelled = make_error("cancelled");
  const Icosphere sphere = icosphere(options.subdivisions, cancel);
  if (stopped(cancel)) return cancelled;
  const std::size_t n = sphere.vertices.size();
  std::vector<float> elevation(n);
  elevations(options, sphere.vertices, elevation, threads, cancel);
  if (stopped(cancel)) return cancelled;

  const PlanetLevels levels = [&] {
    SurfaceSample sample;
    append_surface_sample(sample, sphere, elevation);
    return planet_levels(sample, options.ocean, {}, threads);
  }();
  Planet planet;
  planet.lowest = levels.lowest;
  planet.highest = levels.highest;
  planet.sea_level = levels.sea_level;
  if (stopped(cancel)) return cancelled;
  planet.mesh = planet_surface(options, sphere, elevation, levels);
  if (stopped(cancel)) return cancelled;
  geometry::Mesh& mesh = planet.mesh;

  // The cloud layer: a third of the way up the mountains (the highest peaks
  // stand out of it), white, with alpha rising smoothly from 0 at the density
  // that `clouds` of the sky's area lies above.
  // The glow rings the silhouette of the clouds' sphere, or of one a little
  // above the sea without clouds (the highest peaks may stand out of it).
  double top_radius = options.radius * (1 + 0.35 * options.relief + 0.003);
  if (parts.clouds && options.clouds > 0) {
    const int sky_level = std::min(options.subdivisions, max_cloud_subdivisions);
    const Icosphere sky = icosphere(sky_level, cancel);
    const std::vector<float> density = cloud_density(options, sky_level, sky.vertices, threads, cancel);
    if (stopped(cancel)) return cancelled;
    const std::vector<double> sky_area = vertex_areas(sky);
    SurfaceSample sky_sample;
    append_surface_sample(sky_sample, sky, density);
    const double threshold = surface_percentile(sky_sample, 1.0 - options.clouds);
    double mean = 0, square = 0, total = 0;
    for (std::size_t i = 0; i < density.size(); ++i) {
      mean += sky_area[i] * density[i];
      square += sky_area[i] * double(density[i]) * density[i];
      total += sky_area[i];
    }
    mean /= total;
    const double ramp = 1.2 * std::sqrt(std::max(square / total - mean * mean, 0.0));
    constexpr float cloud_opacity = 0.85f;
    planet.cloud_radius = options.radius * (1 + 0.35 * options.relief + 0.003);
    std::vector<float> alpha(density.size());
    for (std::size_t i = 0; i < density.size(); ++i)
      alpha[i] = cloud_opacity * float(smoothstep(threshold, threshold + ramp, density[i]));
    // Only triangles with some cloud are drawn; their vertices are renumbered.
    std::vector<std::uint32_t> renumber(sky.vertices.size(), UINT32_MAX), cloud;
    for (std::size_t t = 0; t < sky.triangles.size(); t += 3) {
      const std::uint32_t a = sky.triangles[t], b = sky.triangles[t + 1], c = sky.triangles[t + 2];
      if (alpha[a] == 0 && alpha[b] == 0 && alpha[c] == 0) continue;
      for (std::uint32_t v : {a, b, c}) {
        if (renumber[v] == UINT32_MAX) {
          renumber[v] = std::uint32_t(mesh.positions.size());
          mesh.positions.push_back(sky.vertices[v] * float(planet.cloud_radius));
          mesh.normals.push_back(sky.vertices[v]);
          mesh.colors.emplace_back(1.0f, 1.0f, 1.0f, alpha[v]);
        }
        cloud.push_back(renumber[v]);
      }
    }
    mesh.materials.push_back(material("clouds", glm::vec3(1.0f), 1, cloud_opacity));
    add_range(mesh, "clouds", cloud, std::uint32_t(mesh.materials.size() - 1));
  }

  // The limb glow: a ring facing the eye around the silhouette of the top of
  // the atmosphere, brightest at the silhouette and fading inwards (haze over
  // the limb) and outwards. It lies in the plane that touches the sphere at
  // the point nearest the eye, so the planet never hides it.
  const double distance = glm::length(glm::dvec3(eye));
  const double glow_radius = top_radius * 1.002;
  if (parts.glow && options.atmosphere && distance > glow_radius * 1.02) {
    planet.glow_radius = glow_radius;
    const glm::dvec3 axis = glm::dvec3(eye) / distance;
    const glm::dvec3 reference = std::abs(axis.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
    const glm::dvec3 u = glm::normalize(glm::cross(reference, axis)), w = glm::cross(axis, u);
    // The silhouette's radius as seen in that plane: (distance - r) tan(asin(r / distance)).
    const double silhouette =
        (distance - glow_radius) * glow_radius / std::sqrt(distance * distance - glow_radius * glow_radius);
    struct Ring {
      double scale;
      float alpha;
    };
    constexpr Ring rings[] = {{0.88, 0.0f}, {0.97, 0.18f}, {1.0, 0.5f}, {1.02, 0.2f}, {1.06, 0.0f}};
    constexpr int segments = 256;
    const glm::vec3 glow_color(0.45f, 0.68f, 1.0f);
    const auto first = std::uint32_t(mesh.positions.size());
    for (const Ring& ring : rings) {
      for (int s = 0; s < segments; ++s) {
        const auto [c, sn] = portable_cos_sin_turns(double(s) / segments);
        const glm::dvec3 p = axis * glow_radius + (u * c + w * sn) * (silhouette * ring.scale);
        mesh.positions.push_back(glm::vec3(p));
        mesh.normals.push_back(glm::vec3(axis));
        mesh.colors.emplace_back(glow_color, ring.alpha);
      }
    }
    std::vector<std::uint32_t> glow;
    constexpr auto ring_count = std::uint32_t(std::size(rings));
    for (std::uint32_t r = 0; r + 1 < ring_count; ++r) {
      for (std::uint32_t s = 0; s < segments; ++s) {
        const std::uint32_t next = (s + 1) % segments;
        const std::uint32_t i00 = first + r * segments + s, i01 = first + r * segments + next;
        const std::uint32_t i10 = i00 + segments, i11 = i01 + segments;
        glow.insert(glow.end(), {i00, i11, i01, i00, i10, i11});  // counter-clockwise seen from the eye
      }
    }
    mesh.materials.push_back(material("glow", glow_color, 0, 0.5f));
    add_range(mesh, "glow", glow, std::uint32_t(mesh.materials.size() - 1));
  }
  return planet;
}

}  // namespace glint::terrain
