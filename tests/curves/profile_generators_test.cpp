// Mountain profiles: the Brownian walk's steps, midpoint displacement's
// variances and shape control, spectral synthesis, seeds, validation.

#include <gtest/gtest.h>

#include <cmath>

#include <glint/curves/profile.h>

namespace glint::curves {
namespace {

Profile make(ProfileOptions options) {
  auto profile = generate_profile(options);
  EXPECT_TRUE(profile) << (profile ? "" : profile.error().message());
  return profile ? *profile : Profile{};
}

void expect_step_statistics(std::array<double, 3> probabilities) {
  ProfileOptions options;
  options.method = ProfileMethod::brownian;
  options.points = 200001;
  options.seed = 11;
  options.step_probabilities = probabilities;
  const Profile walk = make(options);
  ASSERT_EQ(walk.points.size(), options.points);
  EXPECT_EQ(walk.points.front(), glm::dvec2(0, 0));
  std::array<double, 3> counts{};
  for (std::size_t i = 1; i < walk.points.size(); ++i) {
    const glm::dvec2 step = walk.points[i] - walk.points[i - 1];
    ASSERT_EQ(step.x, 1.0);
    const double length = std::hypot(step.x, step.y);
    // NE and SE are sqrt 2 long, E is 1 long: nothing else.
    ASSERT_TRUE(length == 1.0 || length == std::sqrt(2.0)) << length;
    ++counts[step.y > 0 ? 0 : (step.y == 0 ? 1 : 2)];
  }
  const double n = double(walk.points.size() - 1);
  for (int k = 0; k < 3; ++k) {
    const double p = probabilities[k];
    EXPECT_NEAR(counts[k] / n, p, 5 * std::sqrt(p * (1 - p) / n)) << "step " << k;  // 5 standard errors
  }
  // The vertical step's variance is P(NE) + P(SE) (its mean is P(NE) - P(SE)).
  double mean = 0, square = 0;
  for (std::size_t i = 1; i < walk.points.size(); ++i) {
    const double dy = walk.points[i].y - walk.points[i - 1].y;
    mean += dy / n;
    square += dy * dy / n;
  }
  const double expected_mean = probabilities[0] - probabilities[2];
  EXPECT_NEAR(square - mean * mean, probabilities[0] + probabilities[2] - expected_mean * expected_mean, 0.01);
}

TEST(BrownianWalk, StepsHaveTheAskedProbabilitiesAndLengths) {
  expect_step_statistics({1.0 / 3, 1.0 / 3, 1.0 / 3});
  expect_step_statistics({0.25, 0.5, 0.25});  // lower variance: the smoother line
  expect_step_statistics({0.5, 0.3, 0.2});
}

TEST(MidpointDisplacement, IncrementVarianceIsExactAtEveryLevel) {
  // Var(y(b) - y(a)) = sigma^2 |b - a|^(2H) on the dyadic intervals, with
  // sigma = amplitude (width 1); checked over 3000 seeds for three interval sizes.
  const double hurst = 0.3, amplitude = 0.4;
  const int seeds = 3000;
  const std::size_t lags[] = {1, 16, 256};
  double sums[3] = {0, 0, 0};
  for (int seed = 1; seed <= seeds; ++seed) {
    ProfileOptions options;
    options.hurst = hurst;
    options.amplitude = amplitude;
    options.points = 1025;
    options.seed = std::uint64_t(seed);
    const Profile profile = make(options);
    for (int k = 0; k < 3; ++k) {
      const double d = profile.points[512 + lags[k]].y - profile.points[512].y;
      sums[k] += d * d / seeds;
    }
  }
  for (int k = 0; k < 3; ++k) {
    const double expected = amplitude * amplitude * std::pow(double(lags[k]) / 1024, 2 * hurst);
    // The sample variance of 3000 normals has a relative standard error of sqrt(2/3000) = 2.6%.
    EXPECT_NEAR(sums[k] / expected, 1.0, 0.11) << "lag " << lags[k];
  }
}

TEST(MidpointDisplacement, ControlPointsAreKeptAndRefined) {
  ProfileOptions options;
  options.control_points = {{0, 0}, {2, 1.5}, {3, 0.2}, {5, 0}};
  options.points = 3 * 64 + 1;
  options.seed = 3;
  options.amplitude = 0.3;
  const Profile profile = make(options);
  ASSERT_EQ(profile.points.size(), 193u);
  for (std::size_t c = 0; c < 4; ++c) EXPECT_EQ(profile.points[c * 64], options.control_points[c]);
  for (std::size_t i = 1; i < profile.points.size(); ++i) EXPECT_GT(profile.points[i].x, profile.points[i - 1].x);
  // The points must fit the controls: (controls - 1) 2^k + 1.
  options.points = 1025;
  auto wrong = generate_profile(options);
  ASSERT_FALSE(wrong);
  EXPECT_NE(wrong.error().what.find("such as 769 or 1537"), std::string::npos) << wrong.error().what;
}

TEST(MidpointDisplacement, JitteredSplitsStayInTheMiddle) {
  ProfileOptions options;
  options.points = 257;
  options.split_jitter = 0.5;
  options.seed = 4;
  const Profile profile = make(options);
  // Every point splits its parent interval within its middle half.
  for (std::size_t step = 256; step >= 2; step /= 2) {
    for (std::size_t start = 0; start + step < profile.points.size(); start += step) {
      const double a = profile.points[start].x, b = profile.points[start + step].x;
      const double t = (profile.points[start + step / 2].x - a) / (b - a);
      EXPECT_GE(t, 0.25 - 1e-12);
      EXPECT_LE(t, 0.75 + 1e-12);
    }
  }
}

TEST(SpectralSynthesis, IncrementVarianceFollowsThePowerLaw) {
  // Exact fBm: Var(y(x + h) - y(x)) = sigma^2 h^(2H) at every lag, over 400 seeds.
  const double hurst = 0.75;
  const int seeds = 400;
  double near = 0, far = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    ProfileOptions options;
    options.method = ProfileMethod::spectral;
    options.hurst = hurst;
    options.points = 513;
    options.amplitude = 1;
    options.seed = std::uint64_t(seed);
    const Profile profile = make(options);
    for (std::size_t i = 0; i + 1 < profile.points.size(); ++i) {
      const double d = profile.points[i + 1].y - profile.points[i].y;
      near += d * d / (512.0 * seeds);
    }
    const double d = profile.points.back().y - profile.points.front().y;
    far += d * d / seeds;
  }
  EXPECT_NEAR(near / std::pow(1.0 / 512, 2 * hurst), 1.0, 0.05);
  EXPECT_NEAR(far, 1.0, 0.15);  // 400 samples: 7% standard error
}

TEST(SpectralSynthesis, AddsToTheShapeThroughTheControls) {
  ProfileOptions options;
  options.method = ProfileMethod::spectral;
  options.control_points = {{0, 10}, {1, 20}};
  options.amplitude = 1e-9;
  options.points = 101;
  const Profile profile = make(options);
  for (std::size_t i = 0; i < profile.points.size(); ++i)
    EXPECT_NEAR(profile.points[i].y, 10 + 10 * profile.points[i].x, 1e-6);
}

TEST(Profiles, TheSameSeedGivesTheSameProfile) {
  for (ProfileMethod method : {ProfileMethod::brownian, ProfileMethod::midpoint, ProfileMethod::spectral}) {
    ProfileOptions options;
    options.method = method;
    options.seed = 7;
    const Profile a = make(options), b = make(options);
    EXPECT_EQ(a.points, b.points);
    options.seed = 8;
    EXPECT_NE(make(options).points, a.points);
  }
}

TEST(Profiles, BadOptionsAreClearErrors) {
  ProfileOptions options;
  options.hurst = 1.0;
  auto rough = generate_profile(options);
  ASSERT_FALSE(rough);
  EXPECT_NE(rough.error().what.find("outside (0, 1)"), std::string::npos);
  options.hurst = 0;
  EXPECT_FALSE(generate_profile(options));
  options.hurst = 0.5;
  options.points = max_profile_points + 1;
  auto big = generate_profile(options);
  ASSERT_FALSE(big);
  EXPECT_NE(big.error().what.find("4194305"), std::string::npos) << big.error().what;
  options.points = 1025;
  options.method = ProfileMethod::brownian;
  options.step_probabilities = {0.5, 0.5, 0.5};
  EXPECT_FALSE(generate_profile(options));
  options.method = ProfileMethod::midpoint;
  options.control_points = {{0, 0}, {0, 1}};
  EXPECT_FALSE(generate_profile(options));
  EXPECT_FALSE(parse_profile_method("fourier"));
}

}  // namespace
}  // namespace glint::curves
