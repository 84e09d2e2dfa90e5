// The madogram / variogram estimator on generated profiles: D = 2 - H.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <vector>

#include <glint/curves/dimension.h>
#include <glint/curves/profile.h>
#include <glint/curves/surface_dimension.h>

namespace glint::curves {
namespace {

struct Spread {
  double mean = 0, lowest = 1e9, highest = -1e9;
};

Spread measure(ProfileMethod method, double hurst, int seeds, double order = 1) {
  Spread spread;
  for (int seed = 1; seed <= seeds; ++seed) {
    ProfileOptions options;
    options.method = method;
    options.hurst = hurst;
    options.points = 1025;
    options.seed = std::uint64_t(seed);
    auto profile = generate_profile(options);
    EXPECT_TRUE(profile);
    ProfileDimensionOptions estimate;
    estimate.order = order;
    auto fit = profile_dimension(profile->points, estimate);
    EXPECT_TRUE(fit);
    spread.mean += fit->dimension / seeds;
    spread.lowest = std::min(spread.lowest, fit->dimension);
    spread.highest = std::max(spread.highest, fit->dimension);
  }
  return spread;
}

// The check: over many seeds the mean within 0.05 of 2 - H, every
// single 1025-point profile within 0.1 (measured over these 100 seeds:
// docs/fractal-curves.md).
constexpr int seeds = 100;

class GeneratedProfiles : public ::testing::TestWithParam<std::tuple<ProfileMethod, double>> {};

TEST_P(GeneratedProfiles, MadogramWithinFiveHundredthsOnAverageAndATenthEach) {
  const auto [method, hurst] = GetParam();
  const Spread spread = measure(method, hurst, seeds);
  EXPECT_NEAR(spread.mean, 2 - hurst, 0.05);
  EXPECT_GT(spread.lowest, 2 - hurst - 0.1);
  EXPECT_LT(spread.highest, 2 - hurst + 0.1);
  const Spread variogram = measure(method, hurst, seeds, 2);
  EXPECT_NEAR(variogram.mean, 2 - hurst, 0.05);
}

INSTANTIATE_TEST_SUITE_P(Hurst, GeneratedProfiles,
                         ::testing::Combine(::testing::Values(ProfileMethod::spectral, ProfileMethod::midpoint),
                                            ::testing::Values(0.3, 0.5, 0.85)));

TEST(MidpointProfiles, OverlappingIncrementsReadSmootherAtSmallHurst) {
  // Midpoint displacement's increments are not stationary: pairs that straddle
  // two parent intervals vary more than the construction's own intervals, so
  // at H = 0.3 overlapping increments at lags 1..16 read D about 0.05 low;
  // the profile estimator's disjoint increments do not.
  double overlapping_mean = 0;
  for (int seed = 1; seed <= 40; ++seed) {
    ProfileOptions options;
    options.method = ProfileMethod::midpoint;
    options.hurst = 0.3;
    options.points = 1025;
    options.seed = std::uint64_t(seed);
    auto profile = generate_profile(options);
    ASSERT_TRUE(profile);
    std::vector<double> heights;
    for (const glm::dvec2& point : profile->points) heights.push_back(point.y);
    auto statistics = *IncrementStatistics::make(dyadic_lags(16), 1, IncrementPairs::overlapping);
    statistics.add_series(heights);
    overlapping_mean += statistics.fit(1.0 / 1024, 1)->dimension / 40;
  }
  EXPECT_NEAR(overlapping_mean, 1.70 - 0.05, 0.02);
  EXPECT_NEAR(measure(ProfileMethod::midpoint, 0.3, 40).mean, 1.70, 0.03);
}

TEST(BrownianProfiles, ReadOneAndAHalf) {
  const Spread spread = measure(ProfileMethod::brownian, 0.5, 40);
  EXPECT_NEAR(spread.mean, 1.5, 0.05);
  EXPECT_GT(spread.lowest, 1.4);
  EXPECT_LT(spread.highest, 1.6);
}

TEST(IncrementStatistics, RowsAndColumnsOfAGridGiveTheSameFit) {
  // A surface adds its rows and columns as strided series; a grid whose columns
  // are profiles measured with stride gives the same numbers as the profiles.
  const std::size_t width = 9, height = 257;
  std::vector<double> grid(width * height);
  auto by_rows = *IncrementStatistics::make(geometric_lags(8), 1);
  for (std::size_t column = 0; column < width; ++column) {
    ProfileOptions options;
    options.method = ProfileMethod::spectral;
    options.hurst = 0.7;
    options.points = height;
    options.seed = column + 1;
    auto profile = generate_profile(options);
    ASSERT_TRUE(profile);
    std::vector<double> heights;
    for (std::size_t row = 0; row < height; ++row) {
      grid[row * width + column] = profile->points[row].y;
      heights.push_back(profile->points[row].y);
    }
    by_rows.add_series(heights);
  }
  auto by_columns = *IncrementStatistics::make(geometric_lags(8), 1);
  for (std::size_t column = 0; column < width; ++column)
    by_columns.add_series(std::span<const double>(grid).subspan(column), width);
  auto a = by_rows.fit(1.0 / 256, 2);
  auto b = by_columns.fit(1.0 / 256, 2);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->values, b->values);
  EXPECT_NEAR(a->dimension, 3 - 0.7, 0.1);  // a surface's dimension: 3 - H
}

TEST(IncrementStatistics, KnownIncrementsGiveTheirSlope) {
  // A straight line's |increment| is proportional to the lag: slope 1, so H = 1 and D = 1.
  std::vector<glm::dvec2> line;
  for (int i = 0; i < 100; ++i) line.emplace_back(i, 3.0 * i);
  auto fit = profile_dimension(line);
  ASSERT_TRUE(fit);
  EXPECT_NEAR(fit->slope, 1.0, 1e-12);
  EXPECT_NEAR(fit->dimension, 1.0, 1e-12);
  EXPECT_NEAR(fit->r_squared, 1.0, 1e-12);
  std::vector<glm::dvec2> flat;
  for (int i = 0; i < 100; ++i) flat.emplace_back(i, 1.0);
  EXPECT_FALSE(profile_dimension(flat));
  std::vector<glm::dvec2> backwards{{0, 0}, {1, 1}, {0.5, 2}, {2, 0}, {3, 1}};
  EXPECT_FALSE(profile_dimension(backwards));
  EXPECT_FALSE(profile_dimension(line, {.max_lag = 1}));
  EXPECT_FALSE(IncrementStatistics::make({2, 1}, 1));
  EXPECT_FALSE(IncrementStatistics::make({1, 2}, 3));
}

TEST(IncrementStatistics, DisjointPairsStartOnTheLagsGrid) {
  // Lag 2 overlapping: |0 - 4|, |1 - 9|, |4 - 16|, |9 - 25| (mean 10); disjoint: |0 - 4|, |4 - 16| (mean 8).
  const std::vector<double> squares{0, 1, 4, 9, 16, 25};
  auto overlapping = *IncrementStatistics::make({1, 2}, 1, IncrementPairs::overlapping);
  auto disjoint = *IncrementStatistics::make({1, 2}, 1, IncrementPairs::disjoint);
  overlapping.add_series(squares);
  disjoint.add_series(squares);
  EXPECT_NEAR(overlapping.fit(1, 1)->values[1], 10.0 / 2, 1e-12);
  EXPECT_NEAR(disjoint.fit(1, 1)->values[1], 8.0 / 2, 1e-12);
  EXPECT_NEAR(disjoint.fit(1, 1)->values[0], overlapping.fit(1, 1)->values[0], 1e-12);
}

TEST(IncrementStatistics, UnevenlySpacedProfilesAreResampled) {
  // A line sampled unevenly is still a line.
  std::vector<glm::dvec2> uneven;
  for (int i = 0; i < 200; ++i) {
    const double x = i + 0.3 * std::sin(i * 1.7);
    uneven.emplace_back(x, 2 * x);
  }
  EXPECT_FALSE(is_evenly_spaced_profile(uneven));
  auto fit = profile_dimension(uneven);
  ASSERT_TRUE(fit);
  EXPECT_NEAR(fit->dimension, 1.0, 1e-9);
}

// A surface's estimates given a cancel flag: never set, the same fits as
// without one; set, the error "cancelled" (the server's superseded terrain).
TEST(SurfaceDimension, ACancelFlagNeverSetChangesNothingAndASetOneStops) {
  constexpr int side = 129;
  std::vector<float> heights(side * side);
  std::uint32_t seed = 3;
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) {
      seed = seed * 1664525u + 1013904223u;
      const float above = y > 0 ? heights[std::size_t((y - 1) * side + x)] : 0.0f;
      const float left = x > 0 ? heights[std::size_t(y * side + x - 1)] : 0.0f;
      heights[std::size_t(y * side + x)] = 0.5f * (above + left) + float(seed >> 8) / float(1u << 24) - 0.5f;
    }
  const std::atomic<bool> never{false}, set{true};
  auto plain = surface_dimension(heights, side, side);
  auto watched = surface_dimension(heights, side, side, {.cancel = &never});
  ASSERT_TRUE(plain && watched);
  EXPECT_EQ(watched->dimension, plain->dimension);
  EXPECT_EQ(watched->values, plain->values);
  auto spectrum = surface_spectrum_dimension(heights, side, side);
  auto watched_spectrum = surface_spectrum_dimension(heights, side, side, {.cancel = &never});
  ASSERT_TRUE(spectrum && watched_spectrum);
  EXPECT_EQ(watched_spectrum->dimension, spectrum->dimension);
  EXPECT_EQ(watched_spectrum->values, spectrum->values);

  auto stopped = surface_dimension(heights, side, side, {.cancel = &set});
  ASSERT_FALSE(stopped);
  EXPECT_EQ(stopped.error().message(), "cancelled");
  auto stopped_spectrum = surface_spectrum_dimension(heights, side, side, {.cancel = &set});
  ASSERT_FALSE(stopped_spectrum);
  EXPECT_EQ(stopped_spectrum.error().message(), "cancelled");
}

}  // namespace
}  // namespace glint::curves
