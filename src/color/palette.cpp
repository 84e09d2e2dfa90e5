#include <glint/color/palette.h>

#include <array>
#include <cassert>
#include <cmath>
#include <cstdint>

#include <glint/color/spectrum.h>
#include <glint/color/srgb.h>

namespace glint::color {
namespace {

struct Srgb8 {
  std::uint8_t r, g, b;
};

// Key colours are written as 8-bit sRGB, as a designer picks them, and
// interpolated in linear light.
std::vector<glm::vec3> linear_keys(std::span<const Srgb8> keys) {
  std::vector<glm::vec3> out;
  out.reserve(keys.size());
  for (const Srgb8& key : keys) {
    const glm::dvec3 linear = srgb_to_linear(glm::dvec3(key.r, key.g, key.b) / 255.0);
    out.emplace_back(linear);
  }
  return out;
}

constexpr std::array<Srgb8, 6> fire_keys{
    {{0, 0, 0}, {96, 0, 0}, {200, 16, 0}, {255, 96, 0}, {255, 176, 32}, {255, 240, 160}}};
constexpr std::array<Srgb8, 5> ocean_keys{{{0, 0, 16}, {0, 32, 96}, {0, 96, 160}, {32, 176, 208}, {200, 240, 255}}};
// The gradient most Mandelbrot renderers ship as their default.
constexpr std::array<Srgb8, 5> classic_keys{{{0, 7, 100}, {32, 107, 203}, {237, 255, 255}, {255, 170, 0}, {0, 2, 0}}};

Palette grey_palette(std::size_t size) {
  std::vector<glm::vec3> entries(size);
  for (std::size_t i = 0; i < size; ++i) {
    const double encoded = size == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(size - 1);
    entries[i] = glm::vec3(static_cast<float>(srgb_to_linear(encoded)));
  }
  return Palette(std::move(entries));
}

Palette rainbow_palette(std::size_t size) {
  std::vector<glm::vec3> entries(size);
  for (std::size_t i = 0; i < size; ++i) {
    const double t = size == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(size - 1);
    const double nm = course_min_nm + t * (course_max_nm - course_min_nm);
    entries[i] = glm::vec3(wavelength_to_color(nm)->linear);
  }
  return Palette(std::move(entries));
}

}  // namespace

Palette::Palette(std::vector<glm::vec3> entries) : entries_(std::move(entries)) {
  if (entries_.empty()) entries_.emplace_back(0.0f);
}

const glm::vec3& Palette::operator[](std::size_t i) const {
  assert(i < entries_.size());
  return entries_[i];
}

glm::vec3 Palette::sample(double t) const {
  if (!(t > 0.0)) return entries_.front();  // also catches NaN
  if (t >= 1.0) return entries_.back();
  const double position = t * static_cast<double>(entries_.size() - 1);
  const auto lower = static_cast<std::size_t>(position);
  if (lower + 1 >= entries_.size()) return entries_.back();
  const auto fraction = static_cast<float>(position - static_cast<double>(lower));
  return entries_[lower] + (entries_[lower + 1] - entries_[lower]) * fraction;
}

Palette make_palette(std::span<const glm::vec3> key_colors, std::size_t size) {
  if (size == 0) size = 1;
  if (key_colors.empty()) return Palette(std::vector<glm::vec3>(size, glm::vec3(0.0f)));
  const Palette keys(std::vector<glm::vec3>(key_colors.begin(), key_colors.end()));
  std::vector<glm::vec3> entries(size);
  for (std::size_t i = 0; i < size; ++i) {
    const double t = size == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(size - 1);
    entries[i] = keys.sample(t);
  }
  return Palette(std::move(entries));
}

glint::Result<Palette> named_palette(std::string_view name, std::size_t size) {
  if (size < 1 || size > max_palette_size) {
    return make_error("palette size " + std::to_string(size) + " is out of range; expected 1.." +
                      std::to_string(max_palette_size));
  }
  if (name == "fire") return make_palette(linear_keys(fire_keys), size);
  if (name == "grey") return grey_palette(size);
  if (name == "ocean") return make_palette(linear_keys(ocean_keys), size);
  if (name == "rainbow") return rainbow_palette(size);
  if (name == "classic") return make_palette(linear_keys(classic_keys), size);
  std::string known;
  for (const std::string& n : palette_names()) {
    if (!known.empty()) known += ", ";
    known += n;
  }
  return make_error("no palette named '" + std::string(name) + "'; expected one of " + known);
}

std::vector<std::string> palette_names() { return {"fire", "grey", "ocean", "rainbow", "classic"}; }

}  // namespace glint::color
