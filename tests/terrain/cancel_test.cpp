// Cancelling a terrain's generation, its coloured mesh and a planet's build:
// a flag set before or during the work ends it with "cancelled", and a flag
// never set changes no sample, vertex or colour.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include <glint/terrain/planet.h>
#include <glint/terrain/terrain.h>
#include <glint/terrain/terrain_mesh.h>

namespace glint::terrain {
namespace {

using Clock = std::chrono::steady_clock;

const TerrainMethod every_method[] = {TerrainMethod::fbm, TerrainMethod::spectral, TerrainMethod::midpoint,
                                      TerrainMethod::diamond_square, TerrainMethod::triangles};

TerrainOptions options_for(TerrainMethod method, int size) {
  TerrainOptions options;
  options.method = method;
  options.size = size;
  options.seed = 11;
  options.dimension = 2.3;
  return options;
}

TEST(TerrainCancel, AFlagNeverSetGivesTheSameSamples) {
  for (TerrainMethod method : every_method) {
    const TerrainOptions options = options_for(method, 129);
    const std::atomic<bool> never{false};
    auto plain = generate_terrain(options, 2);
    auto watched = generate_terrain(options, 2, &never);
    ASSERT_TRUE(plain) << plain.error().message();
    ASSERT_TRUE(watched) << watched.error().message();
    EXPECT_TRUE(plain->heights == watched->heights) << terrain_method_name(method);
  }
}

TEST(TerrainCancel, AFlagSetBeforehandEndsTheWorkWithCancelled) {
  for (TerrainMethod method : every_method) {
    const std::atomic<bool> set{true};
    const Clock::time_point start = Clock::now();
    auto field = generate_terrain(options_for(method, 2049), 2, &set);
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    ASSERT_FALSE(field) << terrain_method_name(method);
    EXPECT_EQ(field.error().message(), "cancelled");
    EXPECT_LT(seconds, 0.1) << terrain_method_name(method);
  }
}

TEST(TerrainCancel, AFlagSetDuringTheWorkEndsItSoon) {
  for (TerrainMethod method : every_method) {
    const TerrainOptions options = options_for(method, 1025);
    const Clock::time_point start = Clock::now();
    ASSERT_TRUE(generate_terrain(options, 2));
    const double whole = std::chrono::duration<double>(Clock::now() - start).count();

    std::atomic<bool> cancel{false};
    std::thread canceller([&] {
      std::this_thread::sleep_for(std::chrono::duration<double>(whole / 10));
      cancel = true;
    });
    const Clock::time_point begun = Clock::now();
    auto field = generate_terrain(options, 2, &cancel);
    const double seconds = std::chrono::duration<double>(Clock::now() - begun).count();
    canceller.join();
    ASSERT_FALSE(field) << terrain_method_name(method);
    EXPECT_EQ(field.error().message(), "cancelled");
    EXPECT_LT(seconds, whole * 0.6) << terrain_method_name(method) << ": the whole took " << whole << " s";
  }
}

bool same_mesh(const geometry::Mesh& a, const geometry::Mesh& b) {
  return a.positions == b.positions && a.normals == b.normals && a.colors == b.colors &&
         a.texcoords == b.texcoords && a.indices == b.indices && a.ranges.size() == b.ranges.size();
}

// Runs `work(flag)` once with a flag set a tenth of the way through (as long
// as `whole` seconds take) and returns how long it took; `work` asserts the
// outcome.
template <typename Work>
double seconds_cancelled_at_a_tenth(double whole, Work work) {
  std::atomic<bool> cancel{false};
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::duration<double>(whole / 10));
    cancel = true;
  });
  const Clock::time_point begun = Clock::now();
  work(cancel);
  const double seconds = std::chrono::duration<double>(Clock::now() - begun).count();
  canceller.join();
  return seconds;
}

TEST(TerrainModelCancel, AFlagNeverSetGivesTheSameModel) {
  auto field = generate_terrain(options_for(TerrainMethod::fbm, 257), 2);
  ASSERT_TRUE(field) << field.error().message();
  const TerrainModel plain = terrain_model(*field, {});
  const std::atomic<bool> never{false};
  auto watched = terrain_model(*field, {}, never);
  ASSERT_TRUE(watched) << watched.error().message();
  EXPECT_EQ(plain.sea_height, watched->sea_height);
  EXPECT_EQ(plain.snow_height, watched->snow_height);
  EXPECT_TRUE(plain.colors == watched->colors);
  EXPECT_TRUE(same_mesh(plain.mesh, watched->mesh));
}

TEST(TerrainModelCancel, AFlagSetBeforehandOrDuringTheWorkEndsIt) {
  auto field = generate_terrain(options_for(TerrainMethod::fbm, 1025), 2);
  ASSERT_TRUE(field) << field.error().message();
  const std::atomic<bool> set{true};
  auto refused = terrain_model(*field, {}, set);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().message(), "cancelled");

  const Clock::time_point start = Clock::now();
  const TerrainModel whole_model = terrain_model(*field, {});
  const double whole = std::chrono::duration<double>(Clock::now() - start).count();
  ASSERT_FALSE(whole_model.mesh.indices.empty());
  const double seconds = seconds_cancelled_at_a_tenth(whole, [&](const std::atomic<bool>& cancel) {
    auto model = terrain_model(*field, {}, cancel);
    ASSERT_FALSE(model);
    EXPECT_EQ(model.error().message(), "cancelled");
  });
  EXPECT_LT(seconds, whole * 0.6) << "the whole model took " << whole << " s";
}

PlanetOptions cloudy_planet(int subdivisions) {
  PlanetOptions options;
  options.subdivisions = subdivisions;
  options.clouds = 0.4;
  return options;
}

TEST(PlanetCancel, AFlagNeverSetGivesTheSameMesh) {
  const std::atomic<bool> never{false};
  auto plain = build_planet(cloudy_planet(4), {0, 0, 5}, 2);
  auto watched = build_planet(cloudy_planet(4), {0, 0, 5}, 2, {}, &never);
  ASSERT_TRUE(plain) << plain.error().message();
  ASSERT_TRUE(watched) << watched.error().message();
  EXPECT_TRUE(same_mesh(plain->mesh, watched->mesh));
  EXPECT_EQ(plain->sea_level, watched->sea_level);
}

TEST(PlanetCancel, AFlagSetBeforehandOrDuringTheBuildEndsIt) {
  const std::atomic<bool> set{true};
  const Clock::time_point refused_at = Clock::now();
  auto refused = build_planet(cloudy_planet(8), {0, 0, 5}, 2, {}, &set);
  const double refusal = std::chrono::duration<double>(Clock::now() - refused_at).count();
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().message(), "cancelled");
  EXPECT_LT(refusal, 0.1);

  const Clock::time_point start = Clock::now();
  ASSERT_TRUE(build_planet(cloudy_planet(7), {0, 0, 5}, 2));
  const double whole = std::chrono::duration<double>(Clock::now() - start).count();
  const double seconds = seconds_cancelled_at_a_tenth(whole, [&](const std::atomic<bool>& cancel) {
    auto planet = build_planet(cloudy_planet(7), {0, 0, 5}, 2, {}, &cancel);
    ASSERT_FALSE(planet);
    EXPECT_EQ(planet.error().message(), "cancelled");
  });
  EXPECT_LT(seconds, whole * 0.6) << "the whole planet took " << whole << " s";
}

}  // namespace
}  // namespace glint::terrain
