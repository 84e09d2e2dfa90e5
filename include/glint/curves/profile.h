#pragma once
// Mountain profiles (graphs y(x)): the course's Brownian random walk, and
// fractional Brownian motion of Hurst exponent H (dimension D = 2 - H) by
// random midpoint displacement or by spectral synthesis.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>

#include <glint/core/result.h>
#include <glint/curves/curve.h>

namespace glint::curves {

enum class ProfileMethod { brownian, midpoint, spectral };

Result<ProfileMethod> parse_profile_method(std::string_view name);  // "brownian", "midpoint", "spectral"
std::string profile_method_name(ProfileMethod method);

inline constexpr std::size_t max_profile_points = (std::size_t{1} << 22) + 1;

struct ProfileOptions {
  ProfileMethod method = ProfileMethod::midpoint;
  double hurst = 0.85;  // H in (0, 1); D = 2 - H (brownian walks have H = 1/2)
  std::size_t points = 1025;
  std::uint64_t seed = 1;

  // fBm: the standard deviation of y(x1) - y(x0) across the whole width;
  // 0 means a quarter of the width. Generally Var(y(x+h) - y(x)) = sigma^2 h^(2H).
  double amplitude = 0;
  // The basic shape, points with increasing x. Midpoint displacement keeps
  // them and refines every interval between them (points must then be
  // (controls - 1) 2^k + 1); spectral synthesis adds its fBm, starting at 0,
  // to the polyline through them. Empty: midpoint displacement starts from
  // (0, 0) and (1, sigma g) with g standard normal, spectral from 0 on [0, 1].
  std::vector<glm::dvec2> control_points;
  // Midpoint displacement only: 0 splits every interval at its midpoint; j in
  // (0, 1) splits it at a point drawn uniformly from the middle j of it.
  double split_jitter = 0;

  // Brownian walk: probabilities of the steps NE (1, 1), E (1, 0), SE (1, -1).
  std::array<double, 3> step_probabilities{1.0 / 3, 1.0 / 3, 1.0 / 3};
  glm::dvec2 start{0, 0};
};

struct Profile {
  std::vector<glm::dvec2> points;  // increasing x
  double hurst = 0;
  std::string description;
};

// Checks every option against its limits before any work.
Status validate_profile_options(const ProfileOptions& options);

Result<Profile> generate_profile(const ProfileOptions& options);

// The profile as a one-polyline curve, for drawing and box counting.
Curve profile_curve(const Profile& profile);

}  // namespace glint::curves
