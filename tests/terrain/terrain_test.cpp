// Fractal terrain: every method's measured dimension against its target,
// increment scaling, normalisation, seeds, thread counts, tiles, shapes,
// validation, and the mesh and colours built from a heightfield.

#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <cstring>

#include <glm/geometric.hpp>

#include <glint/curves/dimension.h>
#include <glint/curves/surface_dimension.h>
#include <glint/terrain/terrain.h>
#include <glint/terrain/terrain_mesh.h>

namespace glint::terrain {
namespace {

Heightfield make(const TerrainOptions& options, int threads = 2) {
  auto field = generate_terrain(options, threads);
  EXPECT_TRUE(field) << (field ? "" : field.error().message());
  return field ? std::move(*field) : Heightfield{};
}

struct DimensionCase {
  TerrainMethod method;
  double dimension;
  double tolerance;  // on the mean over seeds (the issue's: 0.05 fbm and spectral, 0.1 displacement)
};

class TerrainDimension : public ::testing::TestWithParam<DimensionCase> {};

TEST_P(TerrainDimension, MeasuredMadogramDimensionMatchesTheTarget) {
  const DimensionCase c = GetParam();
  constexpr int seeds = 6;
  double sum = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    TerrainOptions options;
    options.method = c.method;
    options.dimension = c.dimension;
    options.size = 513;
    options.seed = std::uint64_t(seed);
    const Heightfield field = make(options);
    auto fit = curves::surface_dimension(field.heights, field.width, field.height);
    ASSERT_TRUE(fit) << fit.error().message();
    EXPECT_GT(fit->r_squared, 0.98);
    sum += fit->dimension;
  }
  EXPECT_NEAR(sum / seeds, c.dimension, c.tolerance) << terrain_method_name(c.method);
}

INSTANTIATE_TEST_SUITE_P(
    Methods, TerrainDimension,
    ::testing::Values(
        DimensionCase{TerrainMethod::fbm, 2.15, 0.05}, DimensionCase{TerrainMethod::fbm, 2.3, 0.05},
        DimensionCase{TerrainMethod::fbm, 2.5, 0.05}, DimensionCase{TerrainMethod::spectral, 2.15, 0.05},
        DimensionCase{TerrainMethod::spectral, 2.3, 0.05}, DimensionCase{TerrainMethod::spectral, 2.5, 0.05},
        DimensionCase{TerrainMethod::midpoint, 2.15, 0.1}, DimensionCase{TerrainMethod::midpoint, 2.3, 0.1},
        DimensionCase{TerrainMethod::midpoint, 2.5, 0.1}, DimensionCase{TerrainMethod::diamond_square, 2.15, 0.1},
        DimensionCase{TerrainMethod::diamond_square, 2.3, 0.1}, DimensionCase{TerrainMethod::diamond_square, 2.5, 0.1}),
    [](const ::testing::TestParamInfo<DimensionCase>& param_info) {
      std::string name = terrain_method_name(param_info.param.method) + "_D" +
                         std::to_string(std::lround(param_info.param.dimension * 100));
      for (char& ch : name)
        if (ch == '-') ch = '_';
      return name;
    });

TEST(TerrainDimension, CourseTriangleMethodReadsRougherAsDocumented) {
  // Displacing a point near each triangle's centre never splits the first
  // triangles' edges, so creases and slivers remain at every scale:
  // docs/terrain.md gives the measured bias, +0.1 to +0.2.
  for (double target : {2.15, 2.5}) {
    double sum = 0;
    for (int seed = 1; seed <= 4; ++seed) {
      TerrainOptions options;
      options.method = TerrainMethod::triangles;
      options.dimension = target;
      options.seed = std::uint64_t(seed);
      const Heightfield field = make(options);
      auto fit = curves::surface_dimension(field.heights, field.width, field.height);
      ASSERT_TRUE(fit);
      sum += fit->dimension / 4;
    }
    EXPECT_GT(sum - target, 0.05) << target;
    EXPECT_LT(sum - target, 0.25) << target;
  }
}

TEST(TerrainDimension, SpectrumCrossCheckAgreesForSpectralSynthesis) {
  for (double target : {2.15, 2.5}) {
    double sum = 0;
    for (int seed = 1; seed <= 4; ++seed) {
      TerrainOptions options;
      options.method = TerrainMethod::spectral;
      options.dimension = target;
      options.seed = std::uint64_t(seed);
      const Heightfield field = make(options);
      auto fit = curves::surface_spectrum_dimension(field.heights, field.width, field.height);
      ASSERT_TRUE(fit) << fit.error().message();
      EXPECT_EQ(fit->method, "power spectrum");
      sum += fit->dimension;
    }
    EXPECT_NEAR(sum / 4, target, 0.05);
  }
}

TEST(TerrainStatistics, IncrementVarianceScalesAsLagToTwoH) {
  // Midpoint displacement makes Var(z(p + h) - z(p)) = sigma^2 |h|^2H exact
  // along the terrain's edges (every level splits those edges, as in one
  // dimension); inside, the variogram's slope is close to 2H.
  for (double hurst : {0.5, 0.85}) {
    TerrainOptions options;
    options.method = TerrainMethod::midpoint;
    options.dimension = 3 - hurst;
    options.size = 513;
    options.normalize = false;
    const std::vector<int> lags = {2, 4, 8, 16, 32};
    std::vector<double> sums(lags.size(), 0), counts(lags.size(), 0);
    double interior_slope = 0;
    constexpr int seeds = 16;
    for (int seed = 1; seed <= seeds; ++seed) {
      options.seed = std::uint64_t(seed);
      const Heightfield field = make(options);
      for (std::size_t l = 0; l < lags.size(); ++l)
        for (int x = 0; x + lags[l] < 513; x += lags[l])
          for (int edge : {0, 512}) {
            const double along_row = field.at(x + lags[l], edge) - field.at(x, edge);
            const double along_column = field.at(edge, x + lags[l]) - field.at(edge, x);
            sums[l] += along_row * along_row + along_column * along_column;
            counts[l] += 2;
          }
      auto fit = curves::surface_dimension(field.heights, field.width, field.height, {.order = 2, .max_lag = 16});
      ASSERT_TRUE(fit);
      interior_slope += fit->slope / seeds;
    }
    std::vector<double> scales, variances;
    for (std::size_t l = 0; l < lags.size(); ++l) {
      const double h = lags[l] / 512.0;
      const double expected = options.amplitude * options.amplitude * std::pow(h, 2 * hurst);
      EXPECT_NEAR(sums[l] / counts[l], expected, 0.12 * expected) << "H = " << hurst << ", lag " << lags[l];
      scales.push_back(h);
      variances.push_back(sums[l] / counts[l]);
    }
    auto edge_fit = curves::fit_log_log(scales, variances);
    ASSERT_TRUE(edge_fit);
    EXPECT_NEAR(edge_fit->slope, 2 * hurst, 0.05) << "H = " << hurst;
    EXPECT_NEAR(interior_slope, 2 * hurst, 0.15) << "H = " << hurst;
  }
}

TEST(TerrainStatistics, NormalisedHeightsSpanZeroToOne) {
  for (TerrainMethod method : {TerrainMethod::fbm, TerrainMethod::spectral, TerrainMethod::midpoint,
                               TerrainMethod::diamond_square, TerrainMethod::triangles}) {
    TerrainOptions options;
    options.method = method;
    options.size = 129;
    const Heightfield field = make(options);
    ASSERT_EQ(field.heights.size(), 129u * 129u);
    const auto [low, high] = std::minmax_element(field.heights.begin(), field.heights.end());
    EXPECT_EQ(*low, 0.0f) << terrain_method_name(method);
    EXPECT_EQ(*high, 1.0f) << terrain_method_name(method);
    double mean = 0;
    for (float h : field.heights) mean += h / double(field.heights.size());
    EXPECT_GT(mean, 0.15) << terrain_method_name(method);
    EXPECT_LT(mean, 0.85) << terrain_method_name(method);
  }
}

TEST(TerrainSeeds, SameSeedSameBitsForAnyThreadCountOtherSeedsDiffer) {
  for (TerrainMethod method : {TerrainMethod::fbm, TerrainMethod::spectral, TerrainMethod::midpoint,
                               TerrainMethod::diamond_square, TerrainMethod::triangles}) {
    TerrainOptions options;
    options.method = method;
    options.size = 257;
    options.seed = 7;
    const Heightfield one = make(options, 1);
    for (int threads : {2, 3}) {
      const Heightfield many = make(options, threads);
      ASSERT_EQ(one.heights.size(), many.heights.size());
      EXPECT_EQ(std::memcmp(one.heights.data(), many.heights.data(), one.heights.size() * sizeof(float)), 0)
          << terrain_method_name(method) << " with " << threads << " threads";
    }
    options.seed = 8;
    const Heightfield other = make(options, 2);
    EXPECT_NE(std::memcmp(one.heights.data(), other.heights.data(), one.heights.size() * sizeof(float)), 0);
  }
}

TEST(TerrainTiles, NeighbouringTilesShareTheirEdgesExactly) {
  for (TerrainMethod method : {TerrainMethod::fbm, TerrainMethod::midpoint}) {
    TerrainOptions options;
    options.method = method;
    options.size = 129;
    options.tiled = true;
    auto tile = [&](int x, int y) {
      options.tile_x = x;
      options.tile_y = y;
      return make(options);
    };
    const Heightfield origin = tile(0, 0), east = tile(1, 0), south = tile(0, 1), west = tile(-1, 0);
    for (int i = 0; i < 129; ++i) {
      ASSERT_EQ(origin.at(128, i), east.at(0, i)) << terrain_method_name(method) << " row " << i;
      ASSERT_EQ(origin.at(i, 128), south.at(i, 0)) << terrain_method_name(method) << " column " << i;
      ASSERT_EQ(west.at(128, i), origin.at(0, i)) << terrain_method_name(method) << " row " << i;
    }
    // Different tiles are different terrain, not copies.
    EXPECT_NE(origin.at(64, 64), east.at(64, 64));
  }
}

TEST(TerrainShapes, DisplacementKeepsTheControlHeightsAndRefinesBetweenThem) {
  TerrainOptions options;
  options.method = TerrainMethod::midpoint;
  options.size = 65;
  options.normalize = false;
  options.shape = {{0, 1, 0, 1, 3, 1, 0, 1, 0}, 3, 3};
  const Heightfield field = make(options);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) EXPECT_EQ(field.at(i * 32, j * 32), float(options.shape.controls[j * 3 + i]));
  EXPECT_NE(field.at(16, 16), 0.0f);

  // A cone under fbm detail: the centre stands well above the edges.
  options.method = TerrainMethod::fbm;
  options.size = 129;
  options.shape = cone_shape(2.0);
  const Heightfield cone = make(options);
  double edge = 0;
  for (int i = 0; i < 129; ++i) edge += (cone.at(i, 0) + cone.at(0, i)) / 258.0;
  EXPECT_GT(cone.at(64, 64) - edge, 1.0);
}

TEST(TerrainValidation, BadOptionsAreClearErrorsNamingTheOption) {
  auto error_of = [](TerrainOptions options) {
    Status status = validate_terrain_options(options);
    return status ? std::string("ok") : status.error().message();
  };
  TerrainOptions options;
  options.dimension = 3;
  EXPECT_NE(error_of(options).find("dimension"), std::string::npos) << error_of(options);
  options.dimension = 2;
  EXPECT_NE(error_of(options).find("(2, 3)"), std::string::npos);
  options = {};
  options.size = max_terrain_size + 1;
  EXPECT_NE(error_of(options).find("8193"), std::string::npos) << error_of(options);
  options = {};
  options.method = TerrainMethod::diamond_square;
  options.size = 500;
  EXPECT_NE(error_of(options).find("2^k + 1"), std::string::npos) << error_of(options);
  options = {};
  options.method = TerrainMethod::spectral;
  options.tiled = true;
  EXPECT_NE(error_of(options).find("tile"), std::string::npos) << error_of(options);
  options = {};
  options.method = TerrainMethod::midpoint;
  options.size = 100;
  options.shape = cone_shape(1, 4);
  EXPECT_NE(error_of(options).find("(n - 1) 2^k + 1"), std::string::npos) << error_of(options);
  EXPECT_EQ(error_of(TerrainOptions{}), "ok");
  EXPECT_FALSE(generate_terrain(options));
}

TEST(TerrainMesh, GridMeshHasAveragedUnitNormalsAndTheHeights) {
  // A plane z = 0.5 x (in sample steps): every normal is the plane's.
  Heightfield field;
  field.width = 5;
  field.height = 4;
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 5; ++x) field.heights.push_back(0.5f * float(x));
  const geometry::Mesh mesh = heightfield_mesh(field, 4.0, 1.0);
  ASSERT_EQ(mesh.positions.size(), 20u);
  EXPECT_EQ(mesh.indices.size(), 4u * 3u * 6u);
  EXPECT_EQ(geometry::triangle_count(mesh.ranges.at(0)), 24u);
  const glm::vec3 expected = glm::normalize(glm::vec3(-0.5f, 0, 1));
  for (const glm::vec3& n : mesh.normals) EXPECT_LT(glm::length(n - expected), 1e-6f);
  EXPECT_EQ(mesh.positions[7], glm::vec3(2, 4 - 4.0f / 3, 1));  // sample (2, 1)
  // Every triangle faces up (counter-clockwise from above).
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const glm::vec3 a = mesh.positions[mesh.indices[t]], b = mesh.positions[mesh.indices[t + 1]],
                    c = mesh.positions[mesh.indices[t + 2]];
    EXPECT_GT(glm::cross(b - a, c - a).z, 0);
  }
}

TEST(TerrainLook, WaterCoversTheAskedFractionAndColorsFollowElevation) {
  TerrainOptions options;
  options.size = 257;
  const Heightfield field = make(options);
  TerrainLook look;
  look.sea_level = 0.4;
  look.snow_line = 0.95;
  const TerrainModel model = terrain_model(field, look);
  std::size_t under = 0, blue = 0, white = 0, high = 0;
  for (std::size_t i = 0; i < field.heights.size(); ++i) {
    const bool water = field.heights[i] < model.sea_height;
    under += water;
    const glm::vec4 c = model.colors[i];
    if (water) {
      blue += c.b > c.r && c.b > c.g;
      // Water is drawn flat at sea level.
      EXPECT_FLOAT_EQ(model.mesh.positions[i].z, float(look.height_scale) * model.sea_height);
    }
    if (field.heights[i] > model.snow_height) {
      ++high;
      white += c.r > 0.8f && c.g > 0.8f && c.b > 0.8f;
    }
  }
  EXPECT_NEAR(double(under) / double(field.heights.size()), 0.4, 0.005);
  EXPECT_EQ(blue, under);
  EXPECT_GT(high, 0u);
  // Snow above the snow line, except on the steepest slopes.
  EXPECT_GT(double(white), 0.7 * double(high));
}

}  // namespace
}  // namespace glint::terrain
