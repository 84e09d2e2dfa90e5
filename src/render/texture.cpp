#include <glint/render/texture.h>

#include <glint/render/state.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace glint::render {
namespace {

bool uses_mipmaps(Filter f) { return f != Filter::nearest && f != Filter::linear; }

int wrap_index(int i, int size, Wrap wrap) {
  if (wrap == Wrap::repeat) {
    i %= size;
    return i < 0 ? i + size : i;
  }
  return std::clamp(i, wrap == Wrap::clamp ? -1 : 0, wrap == Wrap::clamp ? size : size - 1);
}

// One level of one face: its texels (and a depth texture's depths), its
// size, and the wrap modes and border that apply to it.
struct LevelView {
  const Texture& t;
  const Image8& image;
  const float* depths;  // nullptr but for depth textures
  int width, height, depth;
  float reference;  // r, for a depth comparison: clamped to [0, 1] as for llvmpipe's unorm depth formats

  // The texel (i, j) of slice k after wrapping, or the border colour GL_CLAMP reaches.
  [[nodiscard]] glm::vec4 texel(int i, int j, int k) const {
    i = wrap_index(i, width, t.wrap_s);
    j = wrap_index(j, height, t.wrap_t);
    k = depth == 1 ? 0 : wrap_index(k, depth, t.wrap_r);
    if (i < 0 || j < 0 || k < 0 || i >= width || j >= height || k >= depth) return t.border;  // GL_CLAMP's border
    if (depths != nullptr) {
      const float d =
          depths[(std::size_t(k) * std::size_t(height) + std::size_t(j)) * std::size_t(width) + std::size_t(i)];
      const float v = !t.compare ? d : compare(t.compare_func, reference, d) ? 1.0f : 0.0f;
      switch (t.base) {
        case TextureBase::intensity: return glm::vec4(v);
        case TextureBase::alpha: return {0, 0, 0, v};
        default: return {v, v, v, 1};
      }
    }
    const std::uint8_t* p = image.pixel(i, k * height + j);
    return glm::vec4(p[0], p[1], p[2], p[3]) / 255.0f;
  }
};

LevelView level_view(const Texture& t, int face, int level, float r) {
  const std::size_t l = std::size_t(level);
  const Image8& image = face == 0 ? t.levels[l] : t.faces[std::size_t(face - 1)][l];
  const int depth = t.target == TextureTarget::three_d ? t.depths[l] : 1;
  const float* depths = t.depth_levels.size() > l ? t.depth_levels[l].data() : nullptr;
  return {t, image, depths, image.width, image.height / depth, depth, std::clamp(r, 0.0f, 1.0f)};
}

// For GL_CLAMP, coordinates are clamped to [0, 1] before filtering (so that
// linear filtering at the edge blends with the border colour).
float wrap_coordinate(float s, Wrap wrap) { return wrap == Wrap::repeat ? s : std::clamp(s, 0.0f, 1.0f); }

// Nearest filtering never reaches GL_CLAMP's border: s >= 1 gives the
// last texel, as GL's rule (and Mesa) clamp the index to [0, size - 1].
int nearest_index(float coordinate, int size, Wrap wrap) {
  const int i = int(std::floor(coordinate));
  return wrap == Wrap::repeat ? i : std::clamp(i, 0, size - 1);
}

glm::vec4 sample_level(const LevelView& level, const glm::vec3& str, bool linear) {
  const Texture& t = level.t;
  const float u = wrap_coordinate(str.x, t.wrap_s) * float(level.width);
  const float v = wrap_coordinate(str.y, t.wrap_t) * float(level.height);
  const bool volume = level.depth > 1 || t.target == TextureTarget::three_d;
  const float w = volume ? wrap_coordinate(str.z, t.wrap_r) * float(level.depth) : 0.5f;
  if (!linear) {
    return level.texel(nearest_index(u, level.width, t.wrap_s), nearest_index(v, level.height, t.wrap_t),
                       volume ? nearest_index(w, level.depth, t.wrap_r) : 0);
  }
  const float x = u - 0.5f, y = v - 0.5f;
  const int i0 = int(std::floor(x)), j0 = int(std::floor(y));
  const float a = x - float(i0), b = y - float(j0);
  auto bilinear = [&](int k) {
    return (1 - a) * (1 - b) * level.texel(i0, j0, k) + a * (1 - b) * level.texel(i0 + 1, j0, k) +
           (1 - a) * b * level.texel(i0, j0 + 1, k) + a * b * level.texel(i0 + 1, j0 + 1, k);
  };
  if (!volume) return bilinear(0);
  const float z = w - 0.5f;
  const int k0 = int(std::floor(z));
  const float c = z - float(k0);
  return (1 - c) * bilinear(k0) + c * bilinear(k0 + 1);
}

bool level_sizes_halve(const std::vector<Image8>& levels, int w, int h, std::size_t& count) {
  for (std::size_t i = 0;; ++i) {
    if (i >= levels.size() || levels[i].width != w || levels[i].height != h) return false;
    if (w == 1 && h == 1) {
      count = i + 1;
      return true;
    }
    w = std::max(1, w / 2);
    h = std::max(1, h / 2);
  }
}

}  // namespace

CubeCoordinates cube_coordinates(const glm::vec3& str) {
  const float ax = std::fabs(str.x), ay = std::fabs(str.y), az = std::fabs(str.z);
  int face;
  float sc, tc, ma;
  if (az >= std::max(ax, ay)) {
    face = str.z >= 0 ? 4 : 5;
    sc = str.z >= 0 ? str.x : -str.x;
    tc = -str.y;
    ma = az;
  } else if (ax > ay) {
    face = str.x >= 0 ? 0 : 1;
    sc = str.x >= 0 ? -str.z : str.z;
    tc = -str.y;
    ma = ax;
  } else {
    face = str.y >= 0 ? 2 : 3;
    sc = str.x;
    tc = str.y >= 0 ? str.z : -str.z;
    ma = ay;
  }
  if (ma == 0) return {face, glm::vec2(0.5f)};
  return {face, glm::vec2((sc / ma + 1) * 0.5f, (tc / ma + 1) * 0.5f)};
}

bool Texture::complete() const {
  if (levels.empty() || levels[0].width < 1 || levels[0].height < 1) return false;
  if (target == TextureTarget::three_d) {
    if (depths.size() < levels.size()) return false;
    if (!uses_mipmaps(min_filter)) return true;
    int w = levels[0].width, h = levels[0].height / depths[0], d = depths[0];
    for (std::size_t i = 0;; ++i) {
      if (i >= levels.size() || levels[i].width != w || levels[i].height != h * d || depths[i] != d) return false;
      if (w == 1 && h == 1 && d == 1) return true;
      w = std::max(1, w / 2);
      h = std::max(1, h / 2);
      d = std::max(1, d / 2);
    }
  }
  std::size_t count = 1;
  if (uses_mipmaps(min_filter) && !level_sizes_halve(levels, levels[0].width, levels[0].height, count)) return false;
  if (target != TextureTarget::cube_map) return true;
  if (levels[0].width != levels[0].height) return false;
  for (const std::vector<Image8>& face : faces) {
    if (face.size() < count) return false;
    for (std::size_t i = 0; i < count; ++i)
      if (face[i].width != levels[i].width || face[i].height != levels[i].height) return false;
  }
  return true;
}

void Texture::generate_mipmaps() {
  levels.resize(1);
  while (levels.back().width > 1 || levels.back().height > 1) {
    const Image8& src = levels.back();
    Image8 next(std::max(1, src.width / 2), std::max(1, src.height / 2), 4);
    for (int y = 0; y < next.height; ++y) {
      for (int x = 0; x < next.width; ++x) {
        for (int c = 0; c < 4; ++c) {
          unsigned sum = 0;
          for (int dy = 0; dy < 2; ++dy)
            for (int dx = 0; dx < 2; ++dx)
              sum += src.pixel(std::min(src.width - 1, 2 * x + dx), std::min(src.height - 1, 2 * y + dy))[c];
          next.pixel(x, y)[c] = static_cast<std::uint8_t>((sum + 2) / 4);
        }
      }
    }
    levels.push_back(std::move(next));
  }
}

glm::vec4 Texture::sample(const glm::vec3& str_in, float lod) const {
  if (!complete()) return {1, 1, 1, 1};  // an incomplete texture disables texturing, as in GL
  int face = 0;
  glm::vec3 str = str_in;
  if (target == TextureTarget::cube_map) {
    const CubeCoordinates c = cube_coordinates(str_in);
    face = c.face;
    str = glm::vec3(c.st, 0);
  }
  const float r = str_in.z;
  if (lod <= 0 || !uses_mipmaps(min_filter)) {
    const Filter f = lod <= 0 ? mag_filter : min_filter;
    return sample_level(level_view(*this, face, 0, r), str, f == Filter::linear);
  }
  const int last = int(levels.size()) - 1;
  const bool linear_within = min_filter == Filter::linear_mipmap_nearest || min_filter == Filter::linear_mipmap_linear;
  if (min_filter == Filter::nearest_mipmap_nearest || min_filter == Filter::linear_mipmap_nearest) {
    const int level = std::min(last, int(std::ceil(lod + 0.5f)) - 1);
    return sample_level(level_view(*this, face, std::max(level, 0), r), str, linear_within);
  }
  const int lower = std::min(last, int(std::floor(lod)));
  const int upper = std::min(last, lower + 1);
  const float blend = lower == last ? 0.0f : lod - std::floor(lod);
  return (1 - blend) * sample_level(level_view(*this, face, lower, r), str, linear_within) +
         blend * sample_level(level_view(*this, face, upper, r), str, linear_within);
}

// As Mesa's fixed-function vertex program builds them (ffvertex_prog.c:
// build_sphere_texgen, build_reflect_texgen): u is the unit vector from the
// eye to the vertex, r = u - 2 (n.u) n its reflection, and the sphere map's
// m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2).
glm::vec4 TexGen::generate(const glm::vec4& object, const glm::vec4& eye, const glm::vec3& normal,
                           const glm::vec4& given) const {
  glm::vec3 reflected(0);
  bool reflection_needed = false;
  for (const TexGenCoordinate& c : coordinates)
    reflection_needed = reflection_needed || (c.enabled && (c.mode == TexGenMode::sphere_map ||
                                                            c.mode == TexGenMode::reflection_map));
  if (reflection_needed) {
    const glm::vec3 u = glm::normalize(glm::vec3(eye));
    const float n_dot_u = glm::dot(normal, u);
    reflected = u - (n_dot_u + n_dot_u) * normal;
  }
  glm::vec4 out = given;
  for (int k = 0; k < 4; ++k) {
    const TexGenCoordinate& c = coordinates[std::size_t(k)];
    if (!c.enabled) continue;
    switch (c.mode) {
      case TexGenMode::object_linear: out[k] = glm::dot(object, c.object_plane); break;
      case TexGenMode::eye_linear: out[k] = glm::dot(eye, c.eye_plane); break;
      case TexGenMode::sphere_map: {
        const glm::vec3 r = reflected + glm::vec3(0, 0, 1);
        const float inverse_m = 0.5f / std::sqrt(glm::dot(r, r));
        out[k] = k < 3 ? reflected[k] * inverse_m + 0.5f : 0.5f;
        break;
      }
      case TexGenMode::reflection_map: out[k] = k < 3 ? reflected[k] : 0.0f; break;
      case TexGenMode::normal_map: out[k] = k < 3 ? normal[k] : 0.0f; break;
    }
  }
  return out;
}

namespace {

struct CombineInputs {
  const glm::vec4& previous;
  const glm::vec4& texel;
  const glm::vec4& constant;
  const glm::vec4& primary;
  const UnitTexels* units;  // nullptr: no unit's texel but this one's (a pixel rectangle's)
};

glm::vec4 source_value(CombineSource source, const CombineInputs& in) {
  switch (source) {
    case CombineSource::texture: return in.texel;
    case CombineSource::constant: return in.constant;
    case CombineSource::primary_color: return in.primary;
    case CombineSource::previous: return in.previous;
    default: {
      const auto unit = std::size_t(int(source) - int(CombineSource::unit_texture));
      return in.units != nullptr ? (*in.units)[unit] : glm::vec4(0);
    }
  }
}

glm::vec3 rgb_argument(CombineOperand operand, const glm::vec4& v) {
  switch (operand) {
    case CombineOperand::src_color: return glm::vec3(v);
    case CombineOperand::one_minus_src_color: return glm::vec3(1) - glm::vec3(v);
    case CombineOperand::src_alpha: return glm::vec3(v.a);
    case CombineOperand::one_minus_src_alpha: return glm::vec3(1 - v.a);
  }
  return glm::vec3(v);
}

float alpha_argument(CombineOperand operand, const glm::vec4& v) {
  return operand == CombineOperand::one_minus_src_alpha ? 1 - v.a : v.a;
}

// GL 1.3 table 3.24's functions, on three components or one.
template <class T>
T combine_function(CombineFunction f, const T& a0, const T& a1, const T& a2) {
  switch (f) {
    case CombineFunction::replace: return a0;
    case CombineFunction::modulate: return a0 * a1;
    case CombineFunction::add: return a0 + a1;
    case CombineFunction::add_signed: return a0 + a1 - T(0.5f);
    case CombineFunction::interpolate: return a0 * a2 + a1 * (T(1) - a2);
    case CombineFunction::subtract: return a0 - a1;
    default: return a0;  // the dot products are taken by the caller
  }
}

glm::vec4 apply_combine(const Combine& c, const CombineInputs& in) {
  glm::vec3 rgb_args[3];
  float alpha_args[3];
  for (std::size_t k = 0; k < 3; ++k) {
    rgb_args[k] = rgb_argument(c.rgb_operand[k], source_value(c.rgb_source[k], in));
    alpha_args[k] = alpha_argument(c.alpha_operand[k], source_value(c.alpha_source[k], in));
  }
  glm::vec4 out;
  const bool dot3 = c.rgb == CombineFunction::dot3_rgb || c.rgb == CombineFunction::dot3_rgba;
  if (dot3) {
    const glm::vec3 a = rgb_args[0] - glm::vec3(0.5f), b = rgb_args[1] - glm::vec3(0.5f);
    out = glm::vec4(4 * glm::dot(a, b));
  } else {
    out = glm::vec4(combine_function(c.rgb, rgb_args[0], rgb_args[1], rgb_args[2]), 0);
  }
  // GL_DOT3_RGBA puts the dot product in alpha too, whatever GL_COMBINE_ALPHA says.
  if (c.rgb != CombineFunction::dot3_rgba)
    out.a = combine_function(c.alpha, alpha_args[0], alpha_args[1], alpha_args[2]);
  const glm::vec4 scale(c.rgb_scale, c.rgb_scale, c.rgb_scale,
                        c.rgb == CombineFunction::dot3_rgba ? c.rgb_scale : c.alpha_scale);
  return glm::clamp(out * scale, 0.0f, 1.0f);
}

}  // namespace

// GL 1.3 tables 3.22 and 3.23: what each mode does with each base format.
glm::vec4 apply_texture_env(const TextureEnv& env, TextureBase base, const glm::vec4& f, const glm::vec4& t,
                            const glm::vec4& primary, const UnitTexels* units) {
  if (env.mode == TextureEnvMode::combine) return apply_combine(env.combine, {f, t, env.color, primary, units});
  const glm::vec3 cf(f), ct(t), cc(env.color);
  const bool has_color = base != TextureBase::alpha;
  const bool has_alpha = base == TextureBase::alpha || base == TextureBase::luminance_alpha ||
                         base == TextureBase::intensity || base == TextureBase::rgba;
  switch (env.mode) {
    case TextureEnvMode::replace: return {has_color ? ct : cf, has_alpha ? t.a : f.a};
    case TextureEnvMode::modulate: return {has_color ? cf * ct : cf, has_alpha ? f.a * t.a : f.a};
    case TextureEnvMode::decal:  // defined for RGB and RGBA; Mesa leaves the fragment as it is for the others
      if (base == TextureBase::rgba) return {cf * (1 - t.a) + ct * t.a, f.a};
      return base == TextureBase::rgb ? glm::vec4(ct, f.a) : f;
    case TextureEnvMode::blend: {
      const glm::vec3 color = has_color ? cf * (glm::vec3(1) - ct) + cc * ct : cf;
      if (base == TextureBase::intensity) return {color, f.a * (1 - t.a) + env.color.a * t.a};
      return {color, has_alpha ? f.a * t.a : f.a};
    }
    case TextureEnvMode::add: {
      const glm::vec3 color = has_color ? glm::min(cf + ct, glm::vec3(1)) : cf;
      if (base == TextureBase::intensity) return {color, std::min(f.a + t.a, 1.0f)};
      return {color, has_alpha ? f.a * t.a : f.a};
    }
    default: return f;
  }
}

glm::vec4 apply_texture_env(TextureEnvMode mode, const glm::vec4& f, const glm::vec4& t, const glm::vec4& env) {
  return apply_texture_env(TextureEnv{mode, env, {}}, TextureBase::rgba, f, t);
}

}  // namespace glint::render
