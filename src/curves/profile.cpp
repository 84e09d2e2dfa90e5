#include <glint/curves/profile.h>

#include <algorithm>
#include <cmath>
#include <complex>

#include <glint/core/fft.h>
#include <glint/core/portable_math.h>
#include <glint/core/random.h>

#include "curve_text.h"

namespace glint::curves {
namespace {

constexpr std::size_t max_control_points = 10000;

std::string number(double value) { return detail::significant_text(value, 6); }

bool is_power_of_two(std::size_t n) { return n != 0 && (n & (n - 1)) == 0; }

std::vector<glm::dvec2> shape_of(const ProfileOptions& options) {
  return options.control_points.empty() ? std::vector<glm::dvec2>{{0, 0}, {1, 0}} : options.control_points;
}

double amplitude_of(const ProfileOptions& options, double width) {
  return options.amplitude > 0 ? options.amplitude : 0.25 * width;
}

Profile brownian_walk(const ProfileOptions& options) {
  Random random(options.seed);
  Profile profile;
  profile.hurst = 0.5;
  profile.points.reserve(options.points);
  glm::dvec2 position = options.start;
  profile.points.push_back(position);
  const double up = options.step_probabilities[0];
  const double level = options.step_probabilities[1];
  for (std::size_t i = 1; i < options.points; ++i) {
    const double u = random.uniform();
    position += glm::dvec2(1, u < up ? 1.0 : (u < up + level ? 0.0 : -1.0));
    profile.points.push_back(position);
  }
  profile.description = "brownian walk: " + std::to_string(options.points - 1) + " steps NE/E/SE with probabilities " +
                        number(options.step_probabilities[0]) + ", " + number(options.step_probabilities[1]) + ", " +
                        number(options.step_probabilities[2]) + ", seed " + std::to_string(options.seed);
  return profile;
}

// The variance factor of a point splitting its interval at fraction t:
// Var(y(t) - interpolation) = sigma^2 L^(2H) c(t), the mean of the excesses
// that keep Var(y(t) - y(a)) and Var(y(b) - y(t)) exact. At t = 1/2 it is
// 2^(-2H) - 1/4, which makes every increment's variance exact.
double split_variance_factor(double t, double hurst) {
  const double s = 1 - t;
  return 0.5 * ((portable_pow(t, 2 * hurst) - t * t) + (portable_pow(s, 2 * hurst) - s * s));
}

Profile midpoint_displacement(const ProfileOptions& options) {
  Random random(options.seed);
  std::vector<glm::dvec2> controls = shape_of(options);
  const double width = controls.back().x - controls.front().x;
  const double sigma = amplitude_of(options, width) / portable_pow(width, options.hurst);
  if (options.control_points.empty()) controls.back().y = sigma * random.gaussian();
  const std::size_t intervals = controls.size() - 1;
  const std::size_t per_interval = (options.points - 1) / intervals;  // a power of two, validated
  std::vector<glm::dvec2> points(options.points);
  for (std::size_t c = 0; c < controls.size(); ++c) points[c * per_interval] = controls[c];
  // Level by level over the whole profile, left to right: a fixed order of random draws.
  for (std::size_t step = per_interval; step >= 2; step /= 2) {
    for (std::size_t start = 0; start + step < options.points; start += step) {
      const glm::dvec2 a = points[start];
      const glm::dvec2 b = points[start + step];
      const double t = options.split_jitter == 0 ? 0.5 : 0.5 + options.split_jitter * (random.uniform() - 0.5);
      const double length = b.x - a.x;
      const double deviation =
          sigma * portable_pow(length, options.hurst) * std::sqrt(split_variance_factor(t, options.hurst));
      points[start + step / 2] = {a.x + t * length, (1 - t) * a.y + t * b.y + deviation * random.gaussian()};
    }
  }
  Profile profile;
  profile.points = std::move(points);
  profile.hurst = options.hurst;
  profile.description = "midpoint displacement: H = " + number(options.hurst) + " (D = " + number(2 - options.hurst) +
                        "), " + std::to_string(options.points) + " points, " +
                        (options.split_jitter == 0 ? std::string("exact midpoints")
                                                   : "split points jittered by " + number(options.split_jitter)) +
                        ", seed " + std::to_string(options.seed);
  return profile;
}

double shape_height(const std::vector<glm::dvec2>& controls, double x) {
  auto after = std::upper_bound(controls.begin(), controls.end(), x,
                                [](double value, const glm::dvec2& point) { return value < point.x; });
  if (after == controls.begin()) return controls.front().y;
  if (after == controls.end()) return controls.back().y;
  const glm::dvec2 b = *after, a = *(after - 1);
  return a.y + (x - a.x) / (b.x - a.x) * (b.y - a.y);
}

// Exact fractional Brownian motion by spectral synthesis (Davies and Harte
// 1987): the autocovariance of fractional Gaussian noise, embedded in a
// circulant matrix, has a non-negative spectrum; Fourier coefficients drawn
// with those variances and transformed back give noise with exactly that
// autocovariance, and its running sum is fBm at the sample points. (A plain
// k^-(2H+1) power law, cut off at the Nyquist frequency, lacks the highest
// frequencies and reads smoother than asked: about 0.08 too low in D at H = 0.3.)
Result<Profile> spectral_synthesis(const ProfileOptions& options) {
  Random random(options.seed);
  const std::vector<glm::dvec2> controls = shape_of(options);
  const std::size_t n = options.points;
  std::size_t increments = 2;
  while (increments < n - 1) increments *= 2;
  const std::size_t size = 2 * increments;
  const double two_h = 2 * options.hurst;
  auto power = [&](double x) { return x == 0 ? 0.0 : portable_pow(x, two_h); };
  auto covariance = [&](double k) {  // of unit-variance fractional Gaussian noise at lag k >= 0
    return 0.5 * (power(k + 1) - 2 * power(k) + power(std::abs(k - 1)));
  };
  std::vector<std::complex<double>> row(size);
  for (std::size_t k = 0; k <= increments; ++k) row[k] = covariance(double(k));
  for (std::size_t k = increments + 1; k < size; ++k) row[k] = row[size - k];
  GLINT_TRY(fft(row, false));  // the circulant's eigenvalues, real and (for fGn) non-negative
  std::vector<std::complex<double>> coefficients(size);
  for (std::size_t k = 0; k <= increments; ++k) {
    const double eigenvalue = std::max(0.0, row[k].real());
    if (k == 0 || k == increments) {
      coefficients[k] = std::sqrt(eigenvalue / double(size)) * random.gaussian();
    } else {
      const double deviation = std::sqrt(eigenvalue / (2 * double(size)));
      const double re = random.gaussian();
      const double im = random.gaussian();
      coefficients[k] = {deviation * re, deviation * im};
      coefficients[size - k] = std::conj(coefficients[k]);
    }
  }
  GLINT_TRY(fft(coefficients, false));
  const double width = controls.back().x - controls.front().x;
  const double spacing = width / double(n - 1);
  // Unit noise has unit variance per step; scale it to sigma^2 spacing^(2H).
  const double sigma = amplitude_of(options, width) / portable_pow(width, options.hurst);
  const double step_deviation = sigma * portable_pow(spacing, options.hurst);
  Profile profile;
  profile.points.resize(n);
  double height = 0;
  for (std::size_t j = 0; j < n; ++j) {
    if (j > 0) height += step_deviation * coefficients[j - 1].real();
    const double x = j + 1 == n ? controls.back().x : controls.front().x + spacing * double(j);
    profile.points[j] = {x, shape_height(controls, x) + height};
  }
  profile.hurst = options.hurst;
  profile.description = "spectral synthesis (exact fBm, Davies-Harte): H = " + number(options.hurst) +
                        " (D = " + number(2 - options.hurst) + "), " + std::to_string(n) + " points from a " +
                        std::to_string(size) + "-point FFT, seed " + std::to_string(options.seed);
  return profile;
}

}  // namespace

Result<ProfileMethod> parse_profile_method(std::string_view name) {
  if (name == "brownian") return ProfileMethod::brownian;
  if (name == "midpoint") return ProfileMethod::midpoint;
  if (name == "spectral") return ProfileMethod::spectral;
  return make_error("method: '" + std::string(name) + "' is not one of brownian, midpoint, spectral");
}

std::string profile_method_name(ProfileMethod method) {
  switch (method) {
    case ProfileMethod::brownian: return "brownian";
    case ProfileMethod::midpoint: return "midpoint";
    default: return "spectral";
  }
}

Status validate_profile_options(const ProfileOptions& options) {
  if (options.points < 3 || options.points > max_profile_points)
    return make_error("points: must be in 3.." + std::to_string(max_profile_points) + "; got " +
                      std::to_string(options.points));
  if (options.method == ProfileMethod::brownian) {
    double sum = 0;
    for (double p : options.step_probabilities) {
      if (!(p >= 0 && p <= 1)) return make_error("probabilities: each must be in [0, 1]; got " + number(p));
      sum += p;
    }
    if (std::abs(sum - 1) > 1e-9) return make_error("probabilities: must add up to 1; they add up to " + number(sum));
    if (!options.control_points.empty())
      return make_error("control points: a Brownian walk takes a start point, not control points");
    if (!std::isfinite(options.start.x) || !std::isfinite(options.start.y)) return make_error("start: must be finite");
    return {};
  }
  if (!(options.hurst > 0 && options.hurst < 1))
    return make_error("Hurst exponent: H = " + number(options.hurst) +
                      " is outside (0, 1), so D = 2 - H = " + number(2 - options.hurst) + " is outside (1, 2)");
  if (!(options.amplitude >= 0) || !std::isfinite(options.amplitude))
    return make_error("amplitude: must be positive and finite (0 for a quarter of the width)");
  if (!(options.split_jitter >= 0 && options.split_jitter < 1))
    return make_error("jitter: must be in [0, 1); got " + number(options.split_jitter));
  if (options.split_jitter != 0 && options.method != ProfileMethod::midpoint)
    return make_error("jitter: applies to midpoint displacement only");
  const auto& controls = options.control_points;
  if (controls.size() == 1) return make_error("control points: need at least 2");
  if (controls.size() > max_control_points)
    return make_error("control points: more than " + std::to_string(max_control_points) + " (the limit)");
  for (std::size_t i = 0; i < controls.size(); ++i) {
    if (!std::isfinite(controls[i].x) || !std::isfinite(controls[i].y))
      return make_error("control points: point " + std::to_string(i + 1) + " is not finite");
    if (i > 0 && !(controls[i].x > controls[i - 1].x))
      return make_error("control points: x must increase; point " + std::to_string(i + 1) + " does not");
  }
  if (options.method == ProfileMethod::midpoint) {
    const std::size_t intervals = controls.empty() ? 1 : controls.size() - 1;
    const std::size_t per_interval = (options.points - 1) / intervals;
    if ((options.points - 1) % intervals != 0 || !is_power_of_two(per_interval)) {
      std::size_t suggestion = 1;
      while (intervals * suggestion * 2 + 1 <= options.points) suggestion *= 2;
      return make_error("points: midpoint displacement over " + std::to_string(intervals) +
                        (intervals == 1 ? " interval" : " intervals") +
                        " needs (intervals x 2^k) + 1 points, such as " + std::to_string(intervals * suggestion + 1) +
                        " or " + std::to_string(intervals * suggestion * 2 + 1) + "; got " +
                        std::to_string(options.points));
    }
  }
  return {};
}

Result<Profile> generate_profile(const ProfileOptions& options) {
  GLINT_TRY(validate_profile_options(options));
  switch (options.method) {
    case ProfileMethod::brownian: return brownian_walk(options);
    case ProfileMethod::midpoint: return midpoint_displacement(options);
    default: return spectral_synthesis(options);
  }
}

Curve profile_curve(const Profile& profile) { return Curve{{Polyline{profile.points}}}; }

}  // namespace glint::curves
