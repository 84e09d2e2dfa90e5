// Planets: the sea covers the asked share of the surface, the elevation has
// no seam and no pole, the colours follow the rules, bad options are refused
// before any work, and the mesh is the same for any thread count; patches
// of the icosphere are its triangles, and the levels over parts its bits.
#include <glint/terrain/planet.h>

#include <barrier>
#include <bit>
#include <cmath>
#include <cstring>
#include <map>
#include <mutex>
#include <thread>
#include <tuple>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

namespace glint::terrain {
namespace {

const geometry::MeshPart* group(const geometry::Mesh& mesh, const std::string& name) {
  for (const geometry::MeshPart& part : mesh.groups)
    if (part.name == name) return &part;
  return nullptr;
}

const geometry::PrimitiveRange* range_of(const geometry::Mesh& mesh, const std::string& name) {
  const geometry::MeshPart* part = group(mesh, name);
  return part == nullptr ? nullptr : &mesh.ranges[part->first_range];
}

// The area of a range's triangles with their corners pushed onto the unit sphere's directions.
double unit_area(const geometry::Mesh& mesh, const geometry::PrimitiveRange* range) {
  if (range == nullptr) return 0;
  double area = 0;
  for (std::uint32_t i = range->first; i < range->first + range->count; i += 3) {
    const glm::dvec3 a = glm::normalize(glm::dvec3(mesh.positions[mesh.indices[i]]));
    const glm::dvec3 b = glm::normalize(glm::dvec3(mesh.positions[mesh.indices[i + 1]]));
    const glm::dvec3 c = glm::normalize(glm::dvec3(mesh.positions[mesh.indices[i + 2]]));
    area += glm::length(glm::cross(b - a, c - a)) / 2;
  }
  return area;
}

PlanetOptions surface_only(double ocean, std::uint32_t seed = 3) {
  PlanetOptions o;
  o.ocean = ocean;
  o.seed = seed;
  o.subdivisions = 6;
  o.clouds = 0;
  o.atmosphere = false;
  return o;
}

TEST(Planet, IcosphereCountsAndWinding) {
  for (int level : {0, 1, 3}) {
    const Icosphere s = make_icosphere(level);
    const std::size_t faces = 20u << (2 * level);
    EXPECT_EQ(s.vertices.size(), faces / 2 + 2);
    EXPECT_EQ(s.triangles.size(), 3 * faces);
    for (const glm::vec3& v : s.vertices) EXPECT_NEAR(glm::length(v), 1.0f, 1e-6f);
    for (std::size_t t = 0; t < s.triangles.size(); t += 3) {
      const glm::vec3 a = s.vertices[s.triangles[t]], b = s.vertices[s.triangles[t + 1]],
                      c = s.vertices[s.triangles[t + 2]];
      EXPECT_GT(glm::dot(glm::cross(b - a, c - a), a + b + c), 0.0f) << "triangle " << t / 3 << " faces inwards";
    }
  }
}

TEST(Planet, GainFollowsDimension) {
  PlanetOptions o;
  o.dimension = 2.2;
  EXPECT_NEAR(elevation_fbm(o).gain, std::pow(2.0, -0.8), 1e-6);
  o.dimension = 2.5;
  EXPECT_NEAR(elevation_fbm(o).gain, std::sqrt(0.5), 1e-6);
  EXPECT_EQ(elevation_fbm(o).lacunarity, 2.0f);
}

TEST(Planet, OceanCoversTheAskedShareOfTheSurface) {
  for (double ocean : {0.3, 0.7, 0.9}) {
    // A coarse mesh too, where the vertices' percentile alone is up to 1.4% off.
    PlanetOptions coarse = surface_only(ocean);
    coarse.subdivisions = 4;
    auto rough = build_planet(coarse, {0, 0, 5}, 2);
    ASSERT_TRUE(rough);
    const double rough_water = unit_area(rough->mesh, range_of(rough->mesh, "ocean"));
    EXPECT_NEAR(rough_water / (rough_water + unit_area(rough->mesh, range_of(rough->mesh, "land"))), ocean, 0.002);

    auto planet = build_planet(surface_only(ocean), {0, 0, 5}, 2);
    ASSERT_TRUE(planet) << planet.error().message();
    const geometry::Mesh& mesh = planet->mesh;
    const double water = unit_area(mesh, range_of(mesh, "ocean"));
    const double land = unit_area(mesh, range_of(mesh, "land"));
    EXPECT_NEAR(water / (water + land), ocean, 0.001) << "ocean " << ocean;
    // The whole sphere is covered: the mesh's area is the icosphere's.
    EXPECT_NEAR(water + land, 4 * M_PI, 4 * M_PI * 1e-3);

    // The same share of the continuous field: evenly spread points (a
    // Fibonacci lattice), none of them a mesh vertex.
    constexpr int count = 100000;
    std::vector<glm::vec3> points;
    const double golden_angle = M_PI * (3 - std::sqrt(5.0));
    for (int i = 0; i < count; ++i) {
      const double y = 1 - (i + 0.5) * 2 / count, r = std::sqrt(1 - y * y);
      points.emplace_back(float(r * std::cos(golden_angle * i)), float(y), float(r * std::sin(golden_angle * i)));
    }
    std::vector<float> elevation(count);
    planet_elevations(surface_only(ocean), points, elevation, 2);
    const auto under =
        std::count_if(elevation.begin(), elevation.end(), [&](float e) { return e < planet->sea_level; });
    EXPECT_NEAR(double(under) / count, ocean, 0.01) << "ocean " << ocean;
  }
}

TEST(Planet, NoOceanAndAllOcean) {
  auto dry = build_planet(surface_only(0), {0, 0, 5}, 2);
  ASSERT_TRUE(dry);
  EXPECT_EQ(range_of(dry->mesh, "ocean"), nullptr);
  EXPECT_NEAR(unit_area(dry->mesh, range_of(dry->mesh, "land")), 4 * M_PI, 4 * M_PI * 1e-3);
  auto wet = build_planet(surface_only(1), {0, 0, 5}, 2);
  ASSERT_TRUE(wet);
  EXPECT_EQ(range_of(wet->mesh, "land"), nullptr);
  for (const glm::vec3& p : wet->mesh.positions) EXPECT_NEAR(glm::length(p), 1.0f, 1e-6f);
}

TEST(Planet, NoSeamAtTheAntimeridianOrThePoles) {
  PlanetOptions o;
  o.seed = 7;
  std::vector<glm::vec3> west, east, near_west, near_east;
  for (double lat = -89.5; lat <= 89.5; lat += 0.5) {
    west.push_back(unit_vector_from_lat_lon(lat, -180));
    east.push_back(unit_vector_from_lat_lon(lat, 180));
    near_west.push_back(unit_vector_from_lat_lon(lat, -180 + 1e-4));
    near_east.push_back(unit_vector_from_lat_lon(lat, 180 - 1e-4));
  }
  std::vector<float> w(west.size()), e(east.size()), nw(west.size()), ne(east.size());
  planet_elevations(o, west, w, 1);
  planet_elevations(o, east, e, 1);
  planet_elevations(o, near_west, nw, 1);
  planet_elevations(o, near_east, ne, 1);
  float spread = 0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    EXPECT_EQ(w[i], e[i]) << "latitude " << -89.5 + 0.5 * double(i);
    // Across the meridian the field is as continuous as anywhere: 2e-4 degrees apart.
    EXPECT_NEAR(nw[i], ne[i], 1e-3f);
    spread = std::max(spread, std::abs(w[i] - w[0]));
  }
  EXPECT_GT(spread, 0.05f) << "the field varies along the meridian";

  for (double pole : {-90.0, 90.0}) {
    std::vector<glm::vec3> at_pole, near_pole;
    for (double lon = -180; lon <= 180; lon += 15) {
      at_pole.push_back(unit_vector_from_lat_lon(pole, lon));
      near_pole.push_back(unit_vector_from_lat_lon(pole - std::copysign(1e-3, pole), lon));
    }
    std::vector<float> p(at_pole.size()), q(near_pole.size());
    planet_elevations(o, at_pole, p, 1);
    planet_elevations(o, near_pole, q, 1);
    for (std::size_t i = 0; i < p.size(); ++i) {
      EXPECT_EQ(p[i], p[0]) << "pole " << pole;
      EXPECT_NEAR(q[i], p[0], 1e-3f) << "pole " << pole << ", longitude " << -180 + 15 * double(i);
    }
  }
}

TEST(Planet, SurfaceIsClosedWithoutCracks) {
  auto planet = build_planet(surface_only(0.6, 5), {0, 0, 5}, 2);
  ASSERT_TRUE(planet);
  const geometry::Mesh& mesh = planet->mesh;
  // Vertices welded by exact position: every edge of the land and the water
  // (shoreline included) borders exactly two triangles.
  std::map<std::tuple<float, float, float>, std::uint32_t> welded;
  auto id = [&](std::uint32_t v) {
    const glm::vec3 p = mesh.positions[v];
    return welded.try_emplace({p.x, p.y, p.z}, std::uint32_t(welded.size())).first->second;
  };
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (const char* name : {"land", "ocean"}) {
    const geometry::PrimitiveRange* r = range_of(mesh, name);
    ASSERT_NE(r, nullptr);
    for (std::uint32_t i = r->first; i < r->first + r->count; i += 3) {
      const std::uint32_t t[3] = {id(mesh.indices[i]), id(mesh.indices[i + 1]), id(mesh.indices[i + 2])};
      for (int k = 0; k < 3; ++k) ++edges[std::minmax(t[k], t[(k + 1) % 3])];
    }
  }
  int open = 0;
  for (const auto& [edge, count] : edges) open += count != 2;
  EXPECT_EQ(open, 0);
}

TEST(Planet, WaterIsAtSeaLevelAndBlueLandAboveIt) {
  auto planet = build_planet(surface_only(0.7), {0, 0, 5}, 2);
  ASSERT_TRUE(planet);
  const geometry::Mesh& mesh = planet->mesh;
  const geometry::PrimitiveRange* ocean = range_of(mesh, "ocean");
  ASSERT_NE(ocean, nullptr);
  int checked = 0;
  for (std::uint32_t i = ocean->first; i < ocean->first + ocean->count; ++i) {
    const glm::vec3 p = mesh.positions[mesh.indices[i]];
    const glm::vec4 c = mesh.colors[mesh.indices[i]];
    EXPECT_NEAR(glm::length(p), 1.0f, 1e-6f);
    // Open water (away from the polar ice) is blue.
    if (std::abs(p.y) < 0.5f) {
      EXPECT_GT(c.b, c.r);
      EXPECT_GT(c.b, c.g);
      ++checked;
    }
  }
  EXPECT_GT(checked, 10000);
  const geometry::PrimitiveRange* land = range_of(mesh, "land");
  ASSERT_NE(land, nullptr);
  float highest = 0;
  for (std::uint32_t i = land->first; i < land->first + land->count; ++i) {
    const float r = glm::length(mesh.positions[mesh.indices[i]]);
    EXPECT_GE(r, 1.0f - 1e-6f);
    highest = std::max(highest, r);
  }
  EXPECT_NEAR(highest, 1.03f, 1e-5f) << "the highest peak stands relief * radius above the sea";
  // Water deepens: the deepest point is darker than the shore.
  EXPECT_LT(glm::length(water_color(1, 0, 0.75)), 0.5f * glm::length(water_color(0, 0, 0.75)));
}

TEST(Planet, SnowAtThePolesAndOnHighPeaks) {
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    auto planet = build_planet(surface_only(0.7, seed), {0, 0, 5}, 2);
    ASSERT_TRUE(planet);
    const geometry::Mesh& mesh = planet->mesh;
    int polar = 0;
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      const glm::vec3 dir = glm::normalize(mesh.positions[v]);
      if (std::abs(dir.y) < std::sin(88.0 * M_PI / 180)) continue;
      ++polar;
      const glm::vec4 c = mesh.colors[v];
      EXPECT_GT(std::min({c.r, c.g, c.b}), 0.8f) << "seed " << seed << ", vertex " << v << " is not white";
    }
    EXPECT_GT(polar, 10);
  }
  // At the equator: snow above the snow line only.
  EXPECT_GT(land_color(0.9, 0, 0.75).g, 0.9f);
  EXPECT_LT(land_color(0.2, 0, 0.75).r, 0.5f);
  EXPECT_GT(land_color(0.2, 0, 0.75).g, land_color(0.2, 0, 0.75).b) << "lowland is green";
  EXPECT_GT(land_color(0.0, 0, 0.75).r, 0.7f) << "the shore is sand";
  // The line falls towards the poles: mid-height land is snowy at 70 degrees, not at the equator.
  EXPECT_GT(land_color(0.45, std::sin(70 * M_PI / 180), 0.75).b, 0.9f);
  EXPECT_LT(land_color(0.45, 0, 0.75).b, 0.5f);
}

TEST(Planet, RefusesBadOptionsBeforeWork) {
  struct Case {
    PlanetOptions options;
    std::string where, words;
  };
  std::vector<Case> cases;
  auto with = [](auto change) {
    PlanetOptions o;
    change(o);
    return o;
  };
  cases.push_back({with([](PlanetOptions& o) { o.dimension = 2; }), "dimension", "2 < D < 3"});
  cases.push_back({with([](PlanetOptions& o) { o.dimension = 3; }), "dimension", "2 < D < 3"});
  cases.push_back({with([](PlanetOptions& o) { o.dimension = NAN; }), "dimension", "2 < D < 3"});
  cases.push_back({with([](PlanetOptions& o) { o.ocean = -0.1; }), "ocean", "in [0, 1], got -0.1"});
  cases.push_back({with([](PlanetOptions& o) { o.ocean = 1.5; }), "ocean", "in [0, 1]"});
  cases.push_back(
      {with([](PlanetOptions& o) { o.subdivisions = 12; }), "subdivisions", "from 0 to 9 (2,621,442 vertices"});
  cases.push_back({with([](PlanetOptions& o) { o.subdivisions = 1000; }), "subdivisions", "over 10^12"});
  cases.push_back({with([](PlanetOptions& o) { o.subdivisions = -1; }), "subdivisions", "from 0 to 9"});
  cases.push_back({with([](PlanetOptions& o) { o.radius = 0; }), "radius", "(0, 1e12]"});
  cases.push_back({with([](PlanetOptions& o) { o.relief = 0.8; }), "relief", "[0, 0.5]"});
  cases.push_back({with([](PlanetOptions& o) { o.clouds = -1; }), "clouds", "[0, 1]"});
  cases.push_back({with([](PlanetOptions& o) { o.snow_line = 2; }), "snowLine", "[0, 1]"});
  cases.push_back({with([](PlanetOptions& o) { o.octaves = 0; }), "octaves", "1 to 30"});
  for (const Case& c : cases) {
    const Status status = validate_planet_options(c.options);
    ASSERT_FALSE(status) << c.where;
    EXPECT_EQ(status.error().where, c.where);
    EXPECT_NE(status.error().what.find(c.words), std::string::npos) << status.error().what;
    auto planet = build_planet(c.options, {0, 0, 5});
    ASSERT_FALSE(planet);
    EXPECT_EQ(planet.error().message(), status.error().message());
  }
  EXPECT_TRUE(validate_planet_options(PlanetOptions{}));
}

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

TEST(Planet, IdenticalForAnyThreadCount) {
  PlanetOptions o;
  o.subdivisions = 5;
  o.seed = 42;
  auto reference = build_planet(o, {1, 2, 6}, 1);
  ASSERT_TRUE(reference);
  for (unsigned threads : {2u, 3u}) {
    auto other = build_planet(o, {1, 2, 6}, threads);
    ASSERT_TRUE(other);
    EXPECT_TRUE(same_bytes(reference->mesh.positions, other->mesh.positions)) << threads << " threads";
    EXPECT_TRUE(same_bytes(reference->mesh.normals, other->mesh.normals)) << threads << " threads";
    EXPECT_TRUE(same_bytes(reference->mesh.colors, other->mesh.colors)) << threads << " threads";
    EXPECT_TRUE(same_bytes(reference->mesh.indices, other->mesh.indices)) << threads << " threads";
  }
}

TEST(Planet, CloudsCoverTheAskedShareOfTheSky) {
  PlanetOptions o = surface_only(0.7);
  o.subdivisions = 5;
  for (double cover : {0.2, 0.5}) {
    o.clouds = cover;
    auto planet = build_planet(o, {0, 0, 5}, 2);
    ASSERT_TRUE(planet);
    const geometry::Mesh& mesh = planet->mesh;
    const geometry::PrimitiveRange* clouds = range_of(mesh, "clouds");
    ASSERT_NE(clouds, nullptr);
    EXPECT_LT(mesh.materials[clouds->material].opacity, 1.0f);
    // Cloud vertices are the sky icosphere's (those with any cloud near
    // them); nearly equal areas, so counting the cloudy ones measures the cover.
    std::size_t first = mesh.indices[clouds->first], dense = 0;
    for (std::uint32_t i = clouds->first; i < clouds->first + clouds->count; ++i)
      first = std::min<std::size_t>(first, mesh.indices[i]);
    float densest = 0;
    for (std::size_t v = first; v < mesh.positions.size(); ++v) {
      EXPECT_NEAR(glm::length(mesh.positions[v]), planet->cloud_radius, 1e-5);
      dense += mesh.colors[v].a > 0;
      densest = std::max(densest, mesh.colors[v].a);
    }
    EXPECT_FLOAT_EQ(densest, mesh.materials[clouds->material].opacity);
    EXPECT_NEAR(double(dense) / double(make_icosphere(5).vertices.size()), cover, 0.03) << "cover " << cover;
  }
}

TEST(Planet, GlowRingsTheSilhouetteSeenFromTheEye) {
  PlanetOptions o = surface_only(0.7);
  o.subdivisions = 3;
  o.atmosphere = true;
  const glm::vec3 eye(1, 2, 6);
  auto planet = build_planet(o, eye, 1);
  ASSERT_TRUE(planet);
  const geometry::Mesh& mesh = planet->mesh;
  const geometry::PrimitiveRange* glow = range_of(mesh, "glow");
  ASSERT_NE(glow, nullptr);
  EXPECT_EQ(mesh.materials[glow->material].illum, 0);
  EXPECT_LT(mesh.materials[glow->material].opacity, 1.0f);
  // The brightest ring's vertices are seen at the silhouette's angle from
  // the centre: asin(r / distance).
  const double distance = glm::length(glm::dvec3(eye));
  const double silhouette = std::asin(planet->glow_radius / distance);
  float brightest = 0;
  for (std::uint32_t i = glow->first; i < glow->first + glow->count; ++i)
    brightest = std::max(brightest, mesh.colors[mesh.indices[i]].a);
  int on_silhouette = 0;
  for (std::uint32_t i = glow->first; i < glow->first + glow->count; ++i) {
    const std::uint32_t v = mesh.indices[i];
    if (mesh.colors[v].a != brightest) continue;
    const glm::dvec3 to_vertex = glm::normalize(glm::dvec3(mesh.positions[v]) - glm::dvec3(eye));
    EXPECT_NEAR(std::acos(glm::dot(to_vertex, -glm::dvec3(eye) / distance)), silhouette, 1e-5);
    ++on_silhouette;
  }
  EXPECT_GT(on_silhouette, 100);
  // Inside the atmosphere there is no ring to draw.
  auto inside = build_planet(o, {0, 0, 1.001f}, 1);
  ASSERT_TRUE(inside);
  EXPECT_EQ(range_of(inside->mesh, "glow"), nullptr);
}

}  // namespace
}  // namespace glint::terrain

namespace glint::terrain {
namespace {

// Each patch's triangles are the whole icosphere's, in order, corner for corner.
TEST(PlanetPatches, PatchesAreTheIcospheresTrianglesInOrder) {
  const int level = 4;
  const Icosphere whole = make_icosphere(level);
  for (int patch_level : {0, 1, 2, 4}) {
    const std::size_t patches = 20u << (2 * patch_level), per_patch = std::size_t{1} << (2 * (level - patch_level));
    for (std::size_t p = 0; p < patches; ++p) {
      const Icosphere patch = make_icosphere_patch(level, patch_level, p);
      ASSERT_EQ(patch.triangles.size(), 3 * per_patch);
      for (std::size_t t = 0; t < per_patch; ++t)
        for (int k = 0; k < 3; ++k) {
          const glm::vec3 mine = patch.vertices[patch.triangles[3 * t + std::size_t(k)]];
          const glm::vec3 global = whole.vertices[whole.triangles[3 * (p * per_patch + t) + std::size_t(k)]];
          ASSERT_EQ(std::memcmp(&mine, &global, sizeof mine), 0)
              << "patch level " << patch_level << ", patch " << p << ", triangle " << t << ", corner " << k;
        }
    }
  }
}

// Three "processes" (threads) each holding a third of the patches, reducing
// through shared memory: the levels are the bits of the whole sphere's.
class ThreadRanks {
 public:
  explicit ThreadRanks(int ranks) : sync_(ranks) {}
  template <class T>
  void reduce(std::span<T> values, std::vector<T>& shared, bool sum) {
    {
      const std::lock_guard guard(lock_);
      if (shared.size() != values.size() || !started_) {
        shared.assign(values.begin(), values.end());
        started_ = true;
      } else {
        for (std::size_t i = 0; i < values.size(); ++i)
          shared[i] = sum ? shared[i] + values[i] : std::min(shared[i], values[i]);
      }
    }
    sync_.arrive_and_wait();
    std::copy(shared.begin(), shared.end(), values.begin());
    sync_.arrive_and_wait();
    started_ = false;
    sync_.arrive_and_wait();
  }
  SurfaceReduce reducer() {
    return {[this](std::span<std::uint64_t> v) { reduce(v, sums_, true); },
            [this](std::span<std::uint32_t> v) { reduce(v, mins_, false); }};
  }

 private:
  std::mutex lock_;
  std::barrier<> sync_;
  bool started_ = false;
  std::vector<std::uint64_t> sums_;
  std::vector<std::uint32_t> mins_;
};

TEST(PlanetPatches, LevelsOverPartsAreTheWholeSpheresBits) {
  for (double ocean : {0.0, 0.3, 0.7, 1.0}) {
    PlanetOptions options = surface_only(ocean, 11);
    options.subdivisions = 5;
    auto whole = build_planet(options, {0, 0, 5}, 1);
    ASSERT_TRUE(whole);
    constexpr int ranks = 3, patch_level = 1;
    std::vector<PlanetLevels> got(ranks);
    ThreadRanks shared(ranks);
    std::vector<std::thread> threads;
    for (int r = 0; r < ranks; ++r)
      threads.emplace_back([&, r] {
        SurfaceSample part;
        for (std::size_t p = std::size_t(r); p < (20u << (2 * patch_level)); p += ranks) {
          const Icosphere patch = make_icosphere_patch(options.subdivisions, patch_level, p);
          std::vector<float> elevation(patch.vertices.size());
          planet_elevations(options, patch.vertices, elevation, 1);
          append_surface_sample(part, patch, elevation);
        }
        got[std::size_t(r)] = planet_levels(part, ocean, shared.reducer(), 1);
      });
    for (std::thread& t : threads) t.join();
    for (const PlanetLevels& levels : got) {
      EXPECT_EQ(std::bit_cast<std::uint32_t>(levels.sea_level), std::bit_cast<std::uint32_t>(whole->sea_level))
          << "ocean " << ocean << ": " << levels.sea_level << " against " << whole->sea_level;
      EXPECT_EQ(levels.lowest, whole->lowest);
      EXPECT_EQ(levels.highest, whole->highest);
    }
  }
}

}  // namespace
}  // namespace glint::terrain
