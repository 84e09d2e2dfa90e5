// Cancelling a terrain's generation: a flag set before or during the work
// ends it with "cancelled", and a flag never set changes no sample.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include <glint/terrain/terrain.h>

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

}  // namespace
}  // namespace glint::terrain
