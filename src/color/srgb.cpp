#include <glint/color/srgb.h>

#include <algorithm>
#include <cmath>

namespace glint::color {
namespace {

// IEC 61966-2-1 constants: the linear toe below 0.04045 (encoded) or
// 0.0031308 (linear), a 2.4 power above.
constexpr double encoded_knee = 0.04045;
constexpr double linear_knee = 0.0031308;
constexpr double toe_slope = 12.92;
constexpr double offset = 0.055;
constexpr double gamma = 2.4;

double decode_magnitude(double c) {
  return c <= encoded_knee ? c / toe_slope : std::pow((c + offset) / (1.0 + offset), gamma);
}

double encode_magnitude(double l) {
  return l <= linear_knee ? l * toe_slope : (1.0 + offset) * std::pow(l, 1.0 / gamma) - offset;
}

}  // namespace

double srgb_to_linear(double encoded) {
  return encoded < 0.0 ? -decode_magnitude(-encoded) : decode_magnitude(encoded);
}

double linear_to_srgb(double linear) { return linear < 0.0 ? -encode_magnitude(-linear) : encode_magnitude(linear); }

glm::dvec3 srgb_to_linear(const glm::dvec3& encoded) {
  return {srgb_to_linear(encoded.x), srgb_to_linear(encoded.y), srgb_to_linear(encoded.z)};
}

glm::dvec3 linear_to_srgb(const glm::dvec3& linear) {
  return {linear_to_srgb(linear.x), linear_to_srgb(linear.y), linear_to_srgb(linear.z)};
}

std::array<std::uint8_t, 3> linear_to_srgb8(const glm::vec3& linear) {
  std::array<std::uint8_t, 3> out{};
  for (int i = 0; i < 3; ++i) {
    const double clamped = std::clamp(static_cast<double>(linear[i]), 0.0, 1.0);
    out[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(std::lround(linear_to_srgb(clamped) * 255.0));
  }
  return out;
}

}  // namespace glint::color
