// Gradient noise and fBm: exact agreement of the scalar reference, the SIMD
// batches and the threaded grid; statistics that pin down the noise itself.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <hwy/targets.h>

#include <glint/core/random.h>
#include <glint/terrain/noise.h>

namespace glint::terrain {
namespace {

std::vector<float> random_coordinates(Random& random, std::size_t count, double low, double high) {
  std::vector<float> v(count);
  for (float& value : v) value = static_cast<float>(random.uniform(low, high));
  return v;
}

bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(NoiseBatch, TwoDimensionalBatchMatchesTheScalarBitForBit) {
  Random random(11);
  // 78 blocks of 4 vectors of 16, 3 single vectors and a tail of 3 on AVX-512.
  const std::size_t count = 5043;
  const auto x = random_coordinates(random, count, -300.0, 300.0);
  const auto y = random_coordinates(random, count, -300.0, 300.0);
  for (const FbmOptions& options :
       {FbmOptions{}, FbmOptions{5, 2.3f, 0.6f, 0.37f, 99}, FbmOptions{1, 2.0f, 0.5f, 1.0f, 0}}) {
    std::vector<float> out(count);
    fbm_2d(options, x, y, out);
    int mismatches = 0;
    for (std::size_t i = 0; i < count; ++i) mismatches += !same_bits(out[i], fbm_2d(options, x[i], y[i]));
    EXPECT_EQ(mismatches, 0) << "octaves " << options.octaves;
  }
}

TEST(NoiseBatch, ThreeDimensionalBatchMatchesTheScalarBitForBit) {
  Random random(12);
  const std::size_t count = 5043;  // 157 pairs of vectors of 16, 1 single vector and a tail of 3
  const auto x = random_coordinates(random, count, -300.0, 300.0);
  const auto y = random_coordinates(random, count, -300.0, 300.0);
  const auto z = random_coordinates(random, count, -300.0, 300.0);
  for (const FbmOptions& options :
       {FbmOptions{}, FbmOptions{5, 2.3f, 0.6f, 0.37f, 99}, FbmOptions{1, 2.0f, 0.5f, 1.0f, 0}}) {
    std::vector<float> out(count);
    fbm_3d(options, x, y, z, out);
    int mismatches = 0;
    for (std::size_t i = 0; i < count; ++i) mismatches += !same_bits(out[i], fbm_3d(options, x[i], y[i], z[i]));
    EXPECT_EQ(mismatches, 0) << "octaves " << options.octaves;
  }
}

// Restricts Highway's dispatch to each instruction set the library was built
// for and this CPU has (here AVX-512, AVX2, SSE4, SSSE3 and the portable
// emulation) in turn: every one must give the scalar's bits.
TEST(NoiseTargets, EveryInstructionSetGivesTheScalarBits) {
  Random random(13);
  const std::size_t count = 1001;
  const auto x = random_coordinates(random, count, -50.0, 50.0);
  const auto y = random_coordinates(random, count, -50.0, 50.0);
  const auto z = random_coordinates(random, count, -50.0, 50.0);
  std::vector<std::string> tested;
  // Lacunarity 2.1 scales each octave's point by its frequency, 2 doubles the one before.
  for (const FbmOptions& options : {FbmOptions{6, 2.1f, 0.55f, 0.8f, 3}, FbmOptions{8, 2.0f, 0.5f, 0.7f, 4}}) {
    std::vector<float> reference_2d(count), reference_3d(count);
    for (std::size_t i = 0; i < count; ++i) {
      reference_2d[i] = fbm_2d(options, x[i], y[i]);
      reference_3d[i] = fbm_3d(options, x[i], y[i], z[i]);
    }
    std::vector<float> reference_grid(37 * 5);
    for (int row = 0; row < 5; ++row)
      for (int column = 0; column < 37; ++column)
        reference_grid[row * 37 + column] =
            fbm_2d(options, static_cast<float>(1.5 + column * 0.37), static_cast<float>(-2.0 + row * 0.37));
    std::vector<float> reference_volume(37 * 3 * 2);
    for (int layer = 0; layer < 2; ++layer)
      for (int row = 0; row < 3; ++row)
        for (int column = 0; column < 37; ++column)
          reference_volume[(layer * 3 + row) * 37 + column] =
              fbm_3d(options, static_cast<float>(1.5 + column * 0.37), static_cast<float>(-2.0 + row * 0.37),
                     static_cast<float>(0.25 + layer * 0.37));
    tested.clear();
    for (const std::int64_t target : hwy::SupportedAndGeneratedTargets()) {
      hwy::SetSupportedTargetsForTest(target);
      ASSERT_STREQ(fbm_kernel_target(), hwy::TargetName(target));
      tested.push_back(fbm_kernel_target());
      std::vector<float> out_2d(count), out_3d(count), grid(reference_grid.size()), volume(reference_volume.size());
      fbm_2d(options, x, y, out_2d);
      fbm_3d(options, x, y, z, out_3d);
      fbm_grid_2d(options, 1.5, -2.0, 0.37, 37, 5, grid, 1);
      fbm_grid_3d(options, 1.5, -2.0, 0.25, 0.37, 37, 3, 2, volume, 1);
      const std::string where = tested.back() + ", lacunarity " + std::to_string(options.lacunarity);
      EXPECT_EQ(std::memcmp(out_2d.data(), reference_2d.data(), count * sizeof(float)), 0) << where;
      EXPECT_EQ(std::memcmp(out_3d.data(), reference_3d.data(), count * sizeof(float)), 0) << where;
      EXPECT_EQ(std::memcmp(grid.data(), reference_grid.data(), grid.size() * sizeof(float)), 0) << where;
      EXPECT_EQ(std::memcmp(volume.data(), reference_volume.data(), volume.size() * sizeof(float)), 0) << where;
    }
    hwy::SetSupportedTargetsForTest(0);
  }
  std::string names;
  for (const std::string& name : tested) names += name + " ";
  std::printf("noise kernels compared: %s(dispatch now picks %s)\n", names.c_str(), fbm_kernel_target());
  EXPECT_GE(tested.size(), 2u);
}

TEST(NoiseBatch, UsesTheShortestSpanAndAcceptsEmptyOnes) {
  const std::vector<float> x{0.5f, 1.5f, 2.5f, 3.5f, 4.5f, 5.5f}, y{0.25f, 0.75f, 1.25f};
  std::vector<float> out(6, 9.0f);
  fbm_2d(FbmOptions{}, x, y, out);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(same_bits(out[i], fbm_2d(FbmOptions{}, x[i], y[i])));
  for (int i = 3; i < 6; ++i) EXPECT_EQ(out[i], 9.0f);
  fbm_3d(FbmOptions{}, x, y, {}, out);
  EXPECT_EQ(out[5], 9.0f);
  fbm_2d(FbmOptions{}, {}, {}, {});
}

TEST(NoiseGrid, MatchesTheScalarAndIsIdenticalForAnyThreadCount) {
  const FbmOptions options{8, 2.0f, 0.5f, 1.0f / 64.0f, 5};
  const int width = 237, height = 67;  // rows of 3 blocks, 2 single vectors and a tail of 13
  const double x0 = -40.25, y0 = 17.5, step = 0.75;
  std::vector<float> one(width * height), two(width * height), three(width * height);
  fbm_grid_2d(options, x0, y0, step, width, height, one, 1);
  fbm_grid_2d(options, x0, y0, step, width, height, two, 2);
  fbm_grid_2d(options, x0, y0, step, width, height, three, 3);
  EXPECT_EQ(std::memcmp(one.data(), two.data(), one.size() * sizeof(float)), 0);
  EXPECT_EQ(std::memcmp(one.data(), three.data(), one.size() * sizeof(float)), 0);
  int mismatches = 0;
  for (int row = 0; row < height; ++row)
    for (int column = 0; column < width; ++column) {
      const auto x = static_cast<float>(x0 + column * step);
      const auto y = static_cast<float>(y0 + row * step);
      mismatches += !same_bits(one[row * width + column], fbm_2d(options, x, y));
    }
  EXPECT_EQ(mismatches, 0);
}

// A value depends only on its coordinates, so tiles whose origins fall on the
// big grid's points (exact in binary) reproduce it exactly: no seams.
TEST(NoiseGrid, TilesJoinTheWholeGridExactly) {
  const FbmOptions options{7, 2.0f, 0.6f, 1.0f / 16.0f, 77};
  const int size = 64, tile = 32;
  const double x0 = -8.0, y0 = 4.0, step = 0.25;
  std::vector<float> whole(size * size), part(tile * tile);
  fbm_grid_2d(options, x0, y0, step, size, size, whole, 2);
  int mismatches = 0;
  for (int ty = 0; ty < size; ty += tile)
    for (int tx = 0; tx < size; tx += tile) {
      fbm_grid_2d(options, x0 + tx * step, y0 + ty * step, step, tile, tile, part, 1);
      for (int row = 0; row < tile; ++row)
        for (int column = 0; column < tile; ++column)
          mismatches += !same_bits(part[row * tile + column], whole[(ty + row) * size + tx + column]);
    }
  EXPECT_EQ(mismatches, 0);
}

TEST(NoiseGrid, LeavesTheOutputAloneWhenItsSizeIsWrong) {
  std::vector<float> out(10, 7.0f);
  fbm_grid_2d(FbmOptions{}, 0, 0, 1, 4, 4, out, 1);
  fbm_grid_3d(FbmOptions{}, 0, 0, 0, 1, 2, 2, 3, out, 1);
  fbm_grid_3d(FbmOptions{}, 0, 0, 0, 1, 5, 2, 0, out, 1);
  for (float v : out) EXPECT_EQ(v, 7.0f);
}

TEST(NoiseGrid, ThreeDimensionalGridMatchesTheScalarForAnyThreadCount) {
  const FbmOptions options{8, 2.0f, 0.5f, 1.0f / 32.0f, 9};
  const int width = 71, height = 5, depth = 4;  // rows of 2 pairs of vectors, 0 single ones and a tail of 7
  const double x0 = -10.5, y0 = 3.25, z0 = -1.0, step = 0.625;
  const std::size_t size = static_cast<std::size_t>(width) * height * depth;
  std::vector<float> one(size), two(size), three(size);
  fbm_grid_3d(options, x0, y0, z0, step, width, height, depth, one, 1);
  fbm_grid_3d(options, x0, y0, z0, step, width, height, depth, two, 2);
  fbm_grid_3d(options, x0, y0, z0, step, width, height, depth, three, 3);
  EXPECT_EQ(std::memcmp(one.data(), two.data(), size * sizeof(float)), 0);
  EXPECT_EQ(std::memcmp(one.data(), three.data(), size * sizeof(float)), 0);
  int mismatches = 0;
  for (int layer = 0; layer < depth; ++layer)
    for (int row = 0; row < height; ++row)
      for (int column = 0; column < width; ++column) {
        const auto x = static_cast<float>(x0 + column * step);
        const auto y = static_cast<float>(y0 + row * step);
        const auto z = static_cast<float>(z0 + layer * step);
        mismatches += !same_bits(one[(layer * height + row) * width + column], fbm_3d(options, x, y, z));
      }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(std::fabs(one[size / 2]), 0.0f);
}

TEST(NoiseOptions, RejectsBadValuesWithAClearMessage) {
  EXPECT_TRUE(validate_fbm_options(FbmOptions{}).ok());
  auto message = [](FbmOptions options) {
    const Status status = validate_fbm_options(options);
    return status.ok() ? std::string("ok") : status.error().message();
  };
  EXPECT_EQ(message({0, 2.0f, 0.5f, 1.0f, 1}), "fBm octaves must be between 1 and 30, got 0");
  EXPECT_EQ(message({31, 2.0f, 0.5f, 1.0f, 1}), "fBm octaves must be between 1 and 30, got 31");
  EXPECT_NE(message({8, 1.0f, 0.5f, 1.0f, 1}).find("lacunarity must be a finite number greater than 1"),
            std::string::npos);
  EXPECT_NE(message({8, NAN, 0.5f, 1.0f, 1}).find("lacunarity"), std::string::npos);
  EXPECT_NE(message({8, 2.0f, 0.0f, 1.0f, 1}).find("gain must be between 0 and 1"), std::string::npos);
  EXPECT_NE(message({8, 2.0f, 1.0f, 1.0f, 1}).find("gain must be between 0 and 1"), std::string::npos);
  EXPECT_NE(message({8, 2.0f, NAN, 1.0f, 1}).find("gain"), std::string::npos);
  EXPECT_NE(message({8, 2.0f, 0.5f, -1.0f, 1}).find("frequency must be a finite number greater than 0"),
            std::string::npos);
  EXPECT_NE(message({8, 2.0f, 0.5f, INFINITY, 1}).find("frequency must be"), std::string::npos);
  EXPECT_EQ(message({22, 2.0f, 0.5f, 1.0f, 1}),
            "fBm highest octave frequency (frequency * lacunarity^(octaves - 1)) must be at most 1048576, got "
            "2097152.000000");
  EXPECT_TRUE(validate_fbm_options({21, 2.0f, 0.5f, 1.0f, 1}).ok());  // 2^20 exactly
}

// The simplex lattice point (i, j) in unskewed space: (i, j) - (i + j) * (3 - sqrt(3)) / 6.
TEST(NoiseValues, ZeroAtLatticePoints) {
  const double g2 = (3.0 - std::sqrt(3.0)) / 6.0;
  double largest_at_lattice = 0.0, largest_off_lattice = 0.0;
  for (int i = -12; i <= 12; ++i)
    for (int j = -12; j <= 12; ++j) {
      const double x = i - (i + j) * g2, y = j - (i + j) * g2;
      largest_at_lattice = std::max<double>(
          largest_at_lattice, std::fabs(gradient_noise_2d(static_cast<float>(x), static_cast<float>(y), 4)));
      largest_off_lattice = std::max<double>(
          largest_off_lattice, std::fabs(gradient_noise_2d(static_cast<float>(x + 0.3), static_cast<float>(y), 4)));
    }
  EXPECT_LT(largest_at_lattice, 1e-4);
  EXPECT_GT(largest_off_lattice, 0.3);
  largest_at_lattice = largest_off_lattice = 0.0;
  for (int i = -5; i <= 5; ++i)
    for (int j = -5; j <= 5; ++j)
      for (int k = -5; k <= 5; ++k) {
        const double offset = (i + j + k) / 6.0;
        const auto x = static_cast<float>(i - offset), y = static_cast<float>(j - offset),
                   z = static_cast<float>(k - offset);
        largest_at_lattice = std::max<double>(largest_at_lattice, std::fabs(gradient_noise_3d(x, y, z, 4)));
        largest_off_lattice = std::max<double>(largest_off_lattice, std::fabs(gradient_noise_3d(x + 0.3f, y, z, 4)));
      }
  EXPECT_LT(largest_at_lattice, 1e-4);
  EXPECT_GT(largest_off_lattice, 0.3);
}

struct Moments {
  double mean = 0, variance = 0, low = 0, high = 0;
};

Moments moments(const std::vector<float>& v) {
  Moments m{0, 0, v[0], v[0]};
  for (float x : v) {
    m.mean += x;
    m.low = std::min<double>(m.low, x);
    m.high = std::max<double>(m.high, x);
  }
  m.mean /= static_cast<double>(v.size());
  for (float x : v) m.variance += (x - m.mean) * (x - m.mean);
  m.variance /= static_cast<double>(v.size());
  return m;
}

// One octave at 10^6 points spread over a region much larger than the
// lattice: the mean is 0 within a few standard errors (about 0.0003), the
// variance is what was measured when the scale was fixed, and no value
// leaves [-1, 1].
TEST(NoiseValues, MeanVarianceAndRangeOverManySamples) {
  Random random(21);
  const std::size_t count = 1000000;
  const auto x = random_coordinates(random, count, -2000.0, 2000.0);
  const auto y = random_coordinates(random, count, -2000.0, 2000.0);
  const auto z = random_coordinates(random, count, -2000.0, 2000.0);
  const FbmOptions one_octave{1, 2.0f, 0.5f, 1.0f, 8};
  std::vector<float> out(count);
  fbm_2d(one_octave, x, y, out);
  const Moments m2 = moments(out);
  fbm_3d(one_octave, x, y, z, out);
  const Moments m3 = moments(out);
  std::printf("2D mean %.5f variance %.5f range [%.4f, %.4f]; 3D mean %.5f variance %.5f range [%.4f, %.4f]\n", m2.mean,
              m2.variance, m2.low, m2.high, m3.mean, m3.variance, m3.low, m3.high);
  EXPECT_NEAR(m2.mean, 0.0, 0.002);
  EXPECT_NEAR(m2.variance, 0.295, 0.01);  // measured 0.2950 (2D) and 0.1537 (3D)
  EXPECT_NEAR(m3.variance, 0.154, 0.01);
  EXPECT_NEAR(m3.mean, 0.0, 0.002);
  EXPECT_GE(m2.low, -1.0);
  EXPECT_LE(m2.high, 1.0);
  EXPECT_GE(m3.low, -1.0);
  EXPECT_LE(m3.high, 1.0);
}

// Different seeds give unrelated fields: the correlation over 10^5 points
// spread far apart (measured 0.0011 in 2D, -0.0001 in 3D) is within five
// standard errors (0.003 each) of 0, while the same seed correlates perfectly.
TEST(NoiseValues, DifferentSeedsAreUncorrelated) {
  Random random(23);
  const std::size_t count = 100000;
  const auto x = random_coordinates(random, count, -500.0, 500.0);
  const auto y = random_coordinates(random, count, -500.0, 500.0);
  const auto z = random_coordinates(random, count, -500.0, 500.0);
  auto correlation = [](const std::vector<float>& a, const std::vector<float>& b) {
    double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      sa += a[i];
      sb += b[i];
      saa += a[i] * a[i];
      sbb += b[i] * b[i];
      sab += a[i] * b[i];
    }
    const auto n = static_cast<double>(a.size());
    return (sab / n - sa / n * sb / n) / std::sqrt((saa / n - sa * sa / n / n) * (sbb / n - sb * sb / n / n));
  };
  std::vector<float> a(count), b(count), c(count), d(count);
  fbm_2d(FbmOptions{4, 2.0f, 0.5f, 1.0f, 1}, x, y, a);
  fbm_2d(FbmOptions{4, 2.0f, 0.5f, 1.0f, 2}, x, y, b);
  fbm_3d(FbmOptions{4, 2.0f, 0.5f, 1.0f, 1}, x, y, z, c);
  fbm_3d(FbmOptions{4, 2.0f, 0.5f, 1.0f, 2}, x, y, z, d);
  EXPECT_NEAR(correlation(a, b), 0.0, 0.015);
  EXPECT_NEAR(correlation(c, d), 0.0, 0.015);
  EXPECT_NEAR(correlation(a, a), 1.0, 1e-9);
}

// A step of 1e-4 changes the noise by at most 1e-4 times its steepest slope:
// a kernel cut off before it reaches zero would jump instead.
TEST(NoiseValues, ContinuousAcrossSimplexBoundaries) {
  Random random(22);
  const float step = 1e-4f;
  double steepest_2d = 0.0, steepest_3d = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const auto x = static_cast<float>(random.uniform(-20.0, 20.0));
    const auto y = static_cast<float>(random.uniform(-20.0, 20.0));
    const auto z = static_cast<float>(random.uniform(-20.0, 20.0));
    const double dx = (gradient_noise_2d(x + step, y, 2) - gradient_noise_2d(x, y, 2)) / step;
    const double dy = (gradient_noise_2d(x, y + step, 2) - gradient_noise_2d(x, y, 2)) / step;
    steepest_2d = std::max({steepest_2d, std::fabs(dx), std::fabs(dy)});
    const double dz = (gradient_noise_3d(x, y, z + step, 2) - gradient_noise_3d(x, y, z, 2)) / step;
    steepest_3d = std::max(steepest_3d, std::fabs(dz));
  }
  std::printf("steepest slope 2D %.3f 3D %.3f\n", steepest_2d, steepest_3d);
  EXPECT_LT(steepest_2d, 10.0);
  EXPECT_LT(steepest_3d, 10.0);
}

// The slope of log E[(h(x + lag) - h(x))^2] against log lag, fitted by least
// squares over lags 4, 8, ..., 64 samples along the rows of a grid.
double increment_slope(const FbmOptions& options, int width, int height, int lag_low, int lag_high) {
  std::vector<float> grid(static_cast<std::size_t>(width) * height);
  fbm_grid_2d(options, 0.0, 0.0, 1.0, width, height, grid, 2);
  std::vector<double> log_lag, log_variance;
  for (int lag = lag_low; lag <= lag_high; lag *= 2) {
    double sum = 0;
    std::size_t n = 0;
    for (int row = 0; row < height; ++row)
      for (int column = 0; column + lag < width; ++column) {
        const double d = grid[row * width + column + lag] - grid[row * width + column];
        sum += d * d;
        ++n;
      }
    log_lag.push_back(std::log(lag));
    log_variance.push_back(std::log(sum / static_cast<double>(n)));
  }
  const auto k = static_cast<double>(log_lag.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < log_lag.size(); ++i) {
    sx += log_lag[i];
    sy += log_variance[i];
    sxx += log_lag[i] * log_lag[i];
    sxy += log_lag[i] * log_variance[i];
  }
  return (k * sxy - sx * sy) / (k * sxx - sx * sx);
}

// With gain = lacunarity^-H the increments' variance grows as lag^(2H) in the
// middle of the band: 16 octaves from a wavelength of 65536 samples down to 2,
// fitted over lags 8 to 128. The finite band bends the fit a little (towards
// its ends' slopes, 2 and 0): over 24 seeds the mean slopes came out 1.654
// for H = 0.85, 1.002 for H = 0.5 and 0.548 for H = 0.25, with a spread of
// about 0.05 between seeds; 8 seeds are averaged here.
TEST(NoiseFbm, IncrementVarianceScalesAsLagToTwiceH) {
  struct Case {
    double hurst, tolerance;
  };
  for (const Case c : {Case{0.85, 0.12}, Case{0.5, 0.06}, Case{0.25, 0.1}}) {
    double mean_slope = 0;
    const int seeds = 8;
    for (int seed = 1; seed <= seeds; ++seed) {
      const FbmOptions options{16, 2.0f, static_cast<float>(std::pow(2.0, -c.hurst)), 1.0f / 65536.0f,
                               static_cast<std::uint32_t>(seed)};
      mean_slope += increment_slope(options, 8192, 32, 8, 128) / seeds;
    }
    EXPECT_NEAR(mean_slope, 2 * c.hurst, c.tolerance) << "H " << c.hurst;
  }
}

}  // namespace
}  // namespace glint::terrain
