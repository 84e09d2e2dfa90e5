// glint's portable random numbers and elementary functions.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include <glint/core/portable_math.h>
#include <glint/core/random.h>

namespace glint {
namespace {

TEST(RandomSplitMix, MatchesTheReferenceSequence) {
  // The reference outputs of SplitMix64 from state 0 (Steele, Lea and Flood; Vigna's splitmix64.c).
  std::uint64_t state = 0;
  EXPECT_EQ(splitmix64(state), 0xE220A8397B1DCDAFull);
  EXPECT_EQ(splitmix64(state), 0x6E789E6AA1B965F4ull);
  EXPECT_EQ(splitmix64(state), 0x06C45D188009454Full);
}

TEST(RandomXoshiro, SameSeedSameSequenceAndStreamsDiffer) {
  Random a(7), b(7), c(8), d(7, 1);
  int same_as_other_seed = 0, same_as_other_stream = 0;
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t value = a.next_u64();
    EXPECT_EQ(value, b.next_u64());
    same_as_other_seed += value == c.next_u64();
    same_as_other_stream += value == d.next_u64();
  }
  EXPECT_EQ(same_as_other_seed, 0);
  EXPECT_EQ(same_as_other_stream, 0);
}

TEST(RandomXoshiro, KnownFirstOutputsGuardTheAlgorithm) {
  // xoshiro256** seeded through SplitMix64 from 0: state words are the three
  // reference values above and the fourth; the first output is
  // rotl(s1 * 5, 7) * 9, computed here from the reference seeding.
  std::uint64_t state = 0;
  splitmix64(state);
  const std::uint64_t s1 = splitmix64(state);
  const std::uint64_t expected = ((s1 * 5) << 7 | (s1 * 5) >> 57) * 9;
  Random random(0);
  EXPECT_EQ(random.next_u64(), expected);
}

TEST(RandomUniform, MeanVarianceAndRange) {
  Random random(12345);
  const int n = 200000;
  double sum = 0, sum2 = 0, low = 1, high = 0;
  for (int i = 0; i < n; ++i) {
    const double u = random.uniform();
    sum += u;
    sum2 += u * u;
    low = std::min(low, u);
    high = std::max(high, u);
  }
  const double mean = sum / n, variance = sum2 / n - mean * mean;
  // Standard errors: 1/sqrt(12 n) = 0.00065 for the mean; the bounds are 5 of them.
  EXPECT_NEAR(mean, 0.5, 0.0033);
  EXPECT_NEAR(variance, 1.0 / 12, 0.001);
  EXPECT_GE(low, 0.0);
  EXPECT_LT(high, 1.0);
}

TEST(RandomBelow, EveryResidueEquallyLikely) {
  Random random(99);
  std::vector<int> counts(7, 0);
  const int n = 70000;
  for (int i = 0; i < n; ++i) ++counts[random.below(7)];
  for (int c : counts) EXPECT_NEAR(c, n / 7, 5 * std::sqrt(n / 7.0));  // 5 sigma
}

TEST(RandomGaussian, MomentsOfTheStandardNormal) {
  Random random(2024);
  const int n = 200000;
  double m1 = 0, m2 = 0, m3 = 0, m4 = 0;
  int within_one = 0;
  for (int i = 0; i < n; ++i) {
    const double g = random.gaussian();
    m1 += g;
    m2 += g * g;
    m3 += g * g * g;
    m4 += g * g * g * g;
    within_one += std::abs(g) < 1;
  }
  EXPECT_NEAR(m1 / n, 0.0, 0.012);
  EXPECT_NEAR(m2 / n, 1.0, 0.016);
  EXPECT_NEAR(m3 / n, 0.0, 0.03);
  EXPECT_NEAR(m4 / n, 3.0, 0.1);
  EXPECT_NEAR(double(within_one) / n, 0.682689, 0.005);
}

TEST(PortableMath, AgreesWithTheLibraryToAFewUlps) {
  Random random(5);
  for (int i = 0; i < 20000; ++i) {
    const double x = std::exp(random.uniform(-700, 700));
    EXPECT_NEAR(portable_log(x), std::log(x), 4e-16 * std::max(1.0, std::abs(std::log(x)))) << x;
    const double y = random.uniform(-700, 700);
    EXPECT_NEAR(portable_exp(y) / std::exp(y), 1.0, 4e-16 * std::max(1.0, std::abs(y) / 50)) << y;
    const double t = random.uniform(-3, 3);
    const auto [c, s] = portable_cos_sin_turns(t);
    // The reference's own argument 2 pi t is rounded, by up to 2e-15 for |t| <= 3.
    EXPECT_NEAR(c, std::cos(2 * std::numbers::pi * t), 4e-15) << t;
    EXPECT_NEAR(s, std::sin(2 * std::numbers::pi * t), 4e-15) << t;
    const double base = random.uniform(0.01, 100), power = random.uniform(-3, 3);
    EXPECT_NEAR(portable_pow(base, power) / std::pow(base, power), 1.0, 1e-14);
  }
}

TEST(PortableMath, ExactValuesWhereTheyShouldBe) {
  EXPECT_EQ(portable_log(1.0), 0.0);
  EXPECT_EQ(portable_exp(0.0), 1.0);
  const double quarter_turns[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  for (int q = 0; q < 4; ++q) {
    const auto [c, s] = portable_cos_sin_turns(q * 0.25);
    EXPECT_EQ(c, quarter_turns[q][0]);
    EXPECT_EQ(s, quarter_turns[q][1]);
  }
  const auto [c, s] = portable_cos_sin_turns(0.125);
  EXPECT_NEAR(c, std::sqrt(0.5), 2e-16);
  EXPECT_NEAR(c, s, 2e-16);
  EXPECT_EQ(portable_log(0.0), -INFINITY);
  EXPECT_EQ(portable_exp(-1000.0), 0.0);
}

}  // namespace
}  // namespace glint
