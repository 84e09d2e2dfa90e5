// The Context: its drawing batch, the clear, the raster position,
// matrices and the attribute stack.
#include "gl_context.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <glint/gl/context.h>
#include <glint/render/pipeline.h>

namespace glint::gl {

render::Face to_face(GLenum face) {
  return face == GL_FRONT ? render::Face::front : face == GL_BACK ? render::Face::back : render::Face::front_and_back;
}

render::ColorMaterialMode to_color_material(GLenum mode) {
  switch (mode) {
    case GL_EMISSION: return render::ColorMaterialMode::emission;
    case GL_AMBIENT: return render::ColorMaterialMode::ambient;
    case GL_DIFFUSE: return render::ColorMaterialMode::diffuse;
    case GL_SPECULAR: return render::ColorMaterialMode::specular;
    default: return render::ColorMaterialMode::ambient_and_diffuse;
  }
}

namespace {

// GL_NEVER .. GL_ALWAYS, in the same order.
render::CompareFunc to_compare(GLenum func) { return static_cast<render::CompareFunc>(func - GL_NEVER); }

render::BlendFactor to_blend(GLenum f) {
  switch (f) {
    case GL_ZERO: return render::BlendFactor::zero;
    case GL_SRC_COLOR: return render::BlendFactor::src_color;
    case GL_ONE_MINUS_SRC_COLOR: return render::BlendFactor::one_minus_src_color;
    case GL_DST_COLOR: return render::BlendFactor::dst_color;
    case GL_ONE_MINUS_DST_COLOR: return render::BlendFactor::one_minus_dst_color;
    case GL_SRC_ALPHA: return render::BlendFactor::src_alpha;
    case GL_ONE_MINUS_SRC_ALPHA: return render::BlendFactor::one_minus_src_alpha;
    case GL_DST_ALPHA: return render::BlendFactor::dst_alpha;
    case GL_ONE_MINUS_DST_ALPHA: return render::BlendFactor::one_minus_dst_alpha;
    case GL_SRC_ALPHA_SATURATE: return render::BlendFactor::src_alpha_saturate;
    default: return render::BlendFactor::one;
  }
}

render::PolygonMode to_polygon_mode(GLenum mode) {
  return mode == GL_POINT  ? render::PolygonMode::point
         : mode == GL_LINE ? render::PolygonMode::line
                           : render::PolygonMode::fill;
}

// How many vertices one primitive of an independent type takes (0: a connected type).
std::uint32_t independent_size(geometry::Primitive type) {
  switch (type) {
    case geometry::Primitive::points: return 1;
    case geometry::Primitive::lines: return 2;
    case geometry::Primitive::triangles: return 3;
    case geometry::Primitive::quads: return 4;
    default: return 0;
  }
}

// GL_RESCALE_NORMAL's factor, as Mesa computes it (update_modelview_scale):
// 1 / |the inverse modelview's third row|, 1 where that row is near zero.
float rescale_factor(const glm::mat4& modelview) {
  const glm::mat4 inverse = glm::inverse(modelview);
  float f = inverse[0][2] * inverse[0][2] + inverse[1][2] * inverse[1][2] + inverse[2][2] * inverse[2][2];
  if (f < 1e-12f) f = 1.0f;
  return 1.0f / std::sqrt(f);
}

}  // namespace

bool to_primitive(GLenum mode, geometry::Primitive& out) {
  using geometry::Primitive;
  switch (mode) {
    case GL_POINTS: out = Primitive::points; return true;
    case GL_LINES: out = Primitive::lines; return true;
    case GL_LINE_LOOP: out = Primitive::line_loop; return true;
    case GL_LINE_STRIP: out = Primitive::line_strip; return true;
    case GL_TRIANGLES: out = Primitive::triangles; return true;
    case GL_TRIANGLE_STRIP: out = Primitive::triangle_strip; return true;
    case GL_TRIANGLE_FAN: out = Primitive::triangle_fan; return true;
    case GL_QUADS: out = Primitive::quads; return true;
    case GL_QUAD_STRIP: out = Primitive::quad_strip; return true;
    case GL_POLYGON: out = Primitive::polygon; return true;
    default: return false;
  }
}

Context::Context(int width, int height, const DrawableBuffers& buffers)
    : framebuffer_(std::move(render::Framebuffer::create(width, height, 1).value())),
      buffers_(buffers),
      modelview_{glm::mat4(1.0f)},
      projection_{glm::mat4(1.0f)} {
  for (std::vector<glm::mat4>& stack : texture_) stack = {glm::mat4(1.0f)};
  framebuffer_.clear(glm::vec4(0), 1.0f);
  if (buffers_.stencil) framebuffer_.add_stencil();
  if (buffers_.accum) framebuffer_.add_accum();
  if (buffers_.multisample) samples_ = std::move(SampleBuffers::create(width, height, buffers_.stencil).value());
  attributes_.viewport.viewport = {0, 0, width, height};
  attributes_.scissor.box = {0, 0, width, height};
  // GL_LIGHT0 is white; the other lights start black (render::Light defaults to white).
  for (int i = 1; i < max_lights; ++i) {
    attributes_.lighting.lights[i].diffuse = glm::vec4(0, 0, 0, 1);
    attributes_.lighting.lights[i].specular = glm::vec4(0, 0, 0, 1);
  }
  for (std::vector<float>& map : pixel_maps_) map = {0.0f};
  textures_[0].target = GL_TEXTURE_2D;  // the default texture objects
  default_1d_.target = GL_TEXTURE_1D;
  default_1d_.texture.wrap_t = render::Wrap::clamp_to_edge;
  default_3d_.target = GL_TEXTURE_3D;
  default_3d_.texture.target = render::TextureTarget::three_d;
  default_cube_.target = GL_TEXTURE_CUBE_MAP;
  default_cube_.texture.target = render::TextureTarget::cube_map;
}

std::optional<TextureTargetIndex> texture_target_index(GLenum target) {
  switch (target) {
    case GL_TEXTURE_1D: return TextureTargetIndex::one_d;
    case GL_TEXTURE_2D: return TextureTargetIndex::two_d;
    case GL_TEXTURE_3D: return TextureTargetIndex::three_d;
    case GL_TEXTURE_CUBE_MAP: return TextureTargetIndex::cube_map;
    default: return std::nullopt;
  }
}

bool Context::unit_coords_wanted() const {
  const TextureState& t = attributes_.texture;
  const TextureUnitState& first = t.units[0];
  if (first.enabled[std::size_t(TextureTargetIndex::three_d)] ||
      first.enabled[std::size_t(TextureTargetIndex::cube_map)])
    return true;
  for (std::size_t u = 1; u < t.units.size(); ++u)
    if (t.units[u].any_enabled()) return true;
  return false;
}

Status Context::resize(int width, int height) {
  auto fb = render::Framebuffer::create(width, height, 1);
  if (!fb) return fb.error();
  std::optional<SampleBuffers> samples;
  if (buffers_.multisample) {
    auto created = SampleBuffers::create(width, height, buffers_.stencil);
    if (!created) return created.error();
    samples = std::move(*created);
  }
  flush();
  clear_pending_ = false;  // the new framebuffer is cleared below
  framebuffer_ = std::move(*fb);
  framebuffer_.clear(glm::vec4(0), 1.0f);
  if (buffers_.stencil) framebuffer_.add_stencil();
  if (buffers_.accum) framebuffer_.add_accum();
  samples_ = std::move(samples);
  return {};
}

render::DrawState Context::draw_state() const {
  const Attributes& a = attributes_;
  render::DrawState s;
  s.modelview = modelview();
  s.projection = projection();
  s.normalize_normals = a.transform.normalize;
  if (!a.transform.normalize && a.transform.rescale_normal) s.normal_scale = rescale_factor(s.modelview);
  s.viewport = a.viewport.viewport;
  s.depth_near = float(a.viewport.depth_near);
  s.depth_far = float(a.viewport.depth_far);
  s.lighting.enabled = a.lighting.enabled;
  s.lighting.model = a.lighting.model;
  if (a.lighting.enabled) {
    for (int i = 0; i < max_lights; ++i)
      if (a.lighting.light_enabled[i]) s.lighting.lights.push_back(a.lighting.lights[i]);
  }
  s.front_material = a.lighting.front;
  s.back_material = a.lighting.back;
  switch (a.lighting.shade_model) {
    case GL_FLAT: s.shading = render::Shading::flat; break;
    case GL_PHONG_WIN: s.shading = render::Shading::phong; break;
    default: s.shading = render::Shading::gouraud; break;
  }
  s.flat_point = render::FlatPoint::provoking;
  s.cull = a.polygon.cull;
  s.cull_face = to_face(a.polygon.cull_face);
  s.front_face = a.polygon.front_face == GL_CW ? render::Winding::cw : render::Winding::ccw;
  s.depth_test = a.depth.test;
  s.scissor_test = a.scissor.test;
  s.scissor = a.scissor.box;
  s.depth_write = a.depth.mask;
  s.color_write_mask = color_write_mask();
  s.alpha_test = a.color.alpha_test;
  s.polygon_offset_fill = a.polygon.offset_fill;
  s.polygon_offset_line = a.polygon.offset_line;
  s.polygon_offset_point = a.polygon.offset_point;
  s.offset_factor = float(a.polygon.offset_factor);
  s.offset_units = float(a.polygon.offset_units);
  s.alpha_func = to_compare(a.color.alpha_func);
  s.alpha_reference = float(a.color.alpha_reference);
  s.blend.enabled = a.color.blend;
  s.blend.source = to_blend(a.color.blend_source);
  s.blend.destination = to_blend(a.color.blend_destination);
  s.color_material = a.lighting.color_material && (a.lighting.material_holds_color || client_.color.enabled);
  s.color_material_face = to_face(a.lighting.color_material_face);
  s.color_material_mode = to_color_material(a.lighting.color_material_mode);
  s.polygon_front = to_polygon_mode(a.polygon.mode_front);
  s.polygon_back = to_polygon_mode(a.polygon.mode_back);
  // Each unit's enabled target of highest precedence (cube map, 3D, 2D,
  // 1D); an incomplete texture is as none.
  const auto find = [&](GLuint name) -> const TextureObject* {
    const auto it = textures_.find(name);
    return it == textures_.end() ? nullptr : &it->second;
  };
  const TextureObject* defaults[texture_target_count] = {&default_1d_, nullptr, &default_3d_, &default_cube_};
  for (int u = 0; u < max_texture_units; ++u) {
    const TextureUnitState& unit = a.texture.units[std::size_t(u)];
    render::TextureUnit& out = s.texture_units[std::size_t(u)];
    const TextureObject* object = nullptr;
    for (int target = texture_target_count - 1; target >= 0 && object == nullptr; --target) {
      if (!unit.enabled[std::size_t(target)]) continue;
      const GLuint name = unit.bound[std::size_t(target)];
      object = name == 0 && defaults[target] != nullptr ? defaults[target] : find(name);
    }
    if (object != nullptr && object->texture.complete()) out.texture = &object->texture;
    out.env = texture_env(unit, u);
    out.matrix = texture_matrix(u);
    out.texgen = unit.texgen;
    out.current = a.current.texcoord[std::size_t(u)];
  }
  s.current_color = a.current.color;
  s.current_normal = a.current.normal;
  s.line_width = a.line_width;
  s.point_size = a.point_size;
  s.line_smooth = a.line.smooth;
  s.point_smooth = a.point_smooth;
  s.point_size_per_vertex = a.point_attenuation != glm::vec3(1, 0, 0);
  for (int i = 0; i < max_clip_planes; ++i)
    if (a.transform.clip_enabled[std::size_t(i)])
      s.clip_planes.push_back(glm::vec4(a.transform.clip_planes[std::size_t(i)]));
  s.line_stipple = a.line.stipple;
  s.line_stipple_factor = a.line.stipple_factor;
  s.line_stipple_pattern = a.line.stipple_pattern;
  s.polygon_stipple = a.polygon.stipple;
  s.polygon_stipple_rows = a.polygon_stipple;
  apply_fragment_state(a, buffers_, s);
  apply_multisample_state(a, buffers_, s);
  return s;
}

void Context::render_now(const render::MeshView& mesh, std::span<const geometry::PrimitiveRange> ranges) {
  render_now(draw_state(), mesh, ranges);
}

void Context::render_now(render::DrawState state, const render::MeshView& mesh,
                         std::span<const geometry::PrimitiveRange> ranges) {
  if (samples_) {
    render_samples(state, mesh, ranges);
  } else {
    hand_clear_to(state);
    render::draw(framebuffer_, state, mesh, threads_, ranges);
  }
  damaged_ = true;
}

void Context::flush() {
  if (pending_.ranges.empty()) return;
  if (!renders_directly()) keep_every_color();
  if (!pending_materials_.empty())
    pending_material_of_.resize(pending_.positions.size(), std::uint32_t(pending_materials_.size() - 1));
  if (render_mode_ == GL_SELECT) {
    select_primitives(draw_state(), pending_);
  } else if (render_mode_ == GL_FEEDBACK) {
    feedback_primitives(draw_state(), pending_);
  } else if (attributes_.point_attenuation != glm::vec3(1, 0, 0)) {
    draw_attenuated();
  } else {
    split_quads_if_clipped();
    // A batch of one colour and texture coordinate draws with no arrays of
    // them: the renderer takes the state's current ones for every vertex.
    render::DrawState state = draw_state();
    if (uniform_pending_) {
      state.current_color = uniform_color_;
      state.texture_units[0].current = glm::vec4(uniform_texcoord_, 0, 1);
    }
    render_now(std::move(state), pending_view(), pending_.ranges);
  }
  pending_.positions.clear();
  pending_.normals.clear();
  pending_.colors.clear();
  pending_.texcoords.clear();
  pending_.indices.clear();
  pending_.ranges.clear();
  pending_fog_.clear();
  for (std::vector<glm::vec4>& coords : pending_units_) coords.clear();
  units_pending_ = false;
  pending_edge_flags_.clear();
  edge_flags_pending_ = false;
  pending_materials_.clear();
  pending_material_of_.clear();
  uniform_pending_ = true;
}

void Context::change_vertex_material(
    const std::function<void(render::Material& front, render::Material& back)>& change) {
  LightingState& lighting = attributes_.lighting;
  if (pending_materials_.empty()) pending_materials_.push_back({lighting.front, lighting.back});
  const auto last = std::uint32_t(pending_materials_.size() - 1);
  pending_material_of_.resize(pending_.positions.size(), last);
  change(lighting.front, lighting.back);
  // Several calls before the next vertex make one material.
  const bool last_taken = !pending_material_of_.empty() && pending_material_of_.back() == last;
  if (last_taken) {
    pending_materials_.push_back({lighting.front, lighting.back});
  } else {
    pending_materials_.back() = {lighting.front, lighting.back};
  }
}

render::MeshView Context::pending_view() const {
  render::MeshView view{
      pending_.positions, pending_.normals, pending_.texcoords, pending_.colors, pending_.indices, pending_fog_, {}};
  if (units_pending_)
    for (std::size_t u = 0; u < pending_units_.size(); ++u) view.unit_texcoords[u] = pending_units_[u];
  if (edge_flags_pending_) view.edge_flags = pending_edge_flags_;
  if (!pending_materials_.empty()) {
    view.materials = pending_materials_;
    view.material_of = pending_material_of_;
  }
  return view;
}

// A Mesa quirk reproduced on purpose: its draw module splits every GL_QUADS
// quad of a draw along the second and fourth vertices, as the triangles
// (0 1 3) (1 2 3) with the last vertex provoking, when any vertex of the
// draw needs clipping (the clipped path goes through gallium's index
// translation), and along the first and third otherwise. A draw there is
// the immediate-mode buffer between flushes, as the pending batch is here.
// Filled quads only, as for glDrawElements' quads.
void Context::split_quads_if_clipped() {
  const PolygonState& polygon = attributes_.polygon;
  if (polygon.mode_front != GL_FILL || polygon.mode_back != GL_FILL) return;
  const auto is_quads = [](const geometry::PrimitiveRange& r) { return r.type == geometry::Primitive::quads; };
  if (std::none_of(pending_.ranges.begin(), pending_.ranges.end(), is_quads)) return;
  const glm::mat4 eye_to_clip = projection();
  const glm::mat4& object_to_eye = modelview();
  std::vector<glm::vec4> planes;
  for (int i = 0; i < max_clip_planes; ++i)
    if (attributes_.transform.clip_enabled[std::size_t(i)])
      planes.push_back(glm::vec4(attributes_.transform.clip_planes[std::size_t(i)]));
  const bool clipped = std::any_of(pending_.positions.begin(), pending_.positions.end(), [&](const glm::vec3& p) {
    const glm::vec4 eye = object_to_eye * glm::vec4(p, 1.0f);
    const glm::vec4 c = eye_to_clip * eye;
    if (c.x < -c.w || c.x > c.w || c.y < -c.w || c.y > c.w || c.z < -c.w || c.z > c.w) return true;
    return std::any_of(planes.begin(), planes.end(), [&](const glm::vec4& plane) { return glm::dot(plane, eye) < 0; });
  });
  if (!clipped) return;
  std::vector<std::uint32_t> indices;
  indices.reserve(pending_.indices.size() * 3 / 2);
  for (geometry::PrimitiveRange& range : pending_.ranges) {
    const auto first = pending_.indices.begin() + range.first;
    const auto new_first = std::uint32_t(indices.size());
    if (range.type == geometry::Primitive::quads) {
      for (std::uint32_t q = 0; q + 3 < range.count; q += 4)
        indices.insert(indices.end(), {first[q], first[q + 1], first[q + 3], first[q + 1], first[q + 2], first[q + 3]});
      range.type = geometry::Primitive::triangles;
    } else {
      indices.insert(indices.end(), first, first + range.count);
    }
    range.first = new_first;
    range.count = std::uint32_t(indices.size()) - new_first;
  }
  pending_.indices = std::move(indices);
}

void Context::draw_attenuated() {
  render::MeshView view = pending_view();
  view.fog_coords = {};
  const float size = attributes_.point_size;
  const glm::vec3 a = attributes_.point_attenuation;
  for (const geometry::PrimitiveRange& range : pending_.ranges) {
    if (range.type != geometry::Primitive::points) {
      render_now(view, {&range, 1});
      continue;
    }
    // GL 1.4's derived size: size * sqrt(1 / (a + b d + c d^2)), clamped to [GL_POINT_SIZE_MIN,
    // GL_POINT_SIZE_MAX]; each point is drawn at its own size. d is |z| in eye space, not the distance
    // from the eye GL names: Mesa's fixed-function vertex program takes that shortcut, and so does glint.
    for (std::uint32_t k = 0; k < range.count; ++k) {
      const glm::vec3 position = pending_.positions[pending_.indices[range.first + k]];
      const float d = std::fabs((modelview() * glm::vec4(position, 1.0f)).z);
      const float derived = size * std::sqrt(1.0f / (a.x + a.y * d + a.z * d * d));
      attributes_.point_size = std::clamp(derived, attributes_.point_size_min, attributes_.point_size_max);
      const geometry::PrimitiveRange one{geometry::Primitive::points, range.first + k, 1, range.material};
      render_now(view, {&one, 1});
    }
    attributes_.point_size = size;
  }
}

void Context::settle_clear() {
  if (samples_) samples_->resolve_into(framebuffer_);
  if (!clear_pending_) return;
  clear_pending_ = false;
  framebuffer_.clear(pending_clear_color_, pending_clear_depth_);
}

void Context::hand_clear_to(render::DrawState& state) {
  if (!clear_pending_) return;
  // A clear of the whole framebuffer, while this draw is scissored.
  if (state.scissor_test) return settle_clear();
  clear_pending_ = false;
  state.clear_first = true;
  state.clear_color = pending_clear_color_;
  state.clear_depth = pending_clear_depth_;
}

void Context::begin(GLenum mode) {
  geometry::Primitive type;
  if (!to_primitive(mode, type)) return set_error(GL_INVALID_ENUM);
  if (inside_begin_) return set_error(GL_INVALID_OPERATION);
  inside_begin_ = true;
  begin_type_ = type;
  // Consecutive independent primitives of one type continue the same range
  // (but a display list's quads, which end() turns into triangles, start their own).
  const std::uint32_t size = independent_size(type);
  const bool list_quads = replay_depth_ > 0 && type == geometry::Primitive::quads;
  if (size != 0 && !list_quads && !pending_.ranges.empty()) {
    const geometry::PrimitiveRange& last = pending_.ranges.back();
    if (last.type == type && last.count % size == 0 && last.first + last.count == pending_.indices.size()) return;
  }
  pending_.begin(type);
}

void Context::end() {
  if (!inside_begin_) return set_error(GL_INVALID_OPERATION);
  inside_begin_ = false;
  geometry::PrimitiveRange& range = pending_.ranges.back();
  // An incomplete last primitive draws nothing: drop its vertices.
  const std::uint32_t size = independent_size(range.type);
  const std::uint32_t extra = size != 0 ? range.count % size : 0;
  if (extra != 0) {
    range.count -= extra;
    const std::size_t keep = pending_.positions.size() - extra;
    pending_.positions.resize(keep);
    pending_.normals.resize(keep);
    if (!uniform_pending_) {
      pending_.colors.resize(keep);
      pending_.texcoords.resize(keep);
    }
    if (fog_coords_wanted()) pending_fog_.resize(keep);
    if (units_pending_)
      for (std::vector<glm::vec4>& coords : pending_units_) coords.resize(keep);
    if (edge_flags_pending_) pending_edge_flags_.resize(keep);
    if (pending_material_of_.size() > keep) pending_material_of_.resize(keep);
    pending_.indices.resize(pending_.indices.size() - extra);
  }
  if (range.count == 0) {
    pending_.ranges.pop_back();
  } else if (replay_depth_ > 0 && range.type == geometry::Primitive::quads && render_mode_ == GL_RENDER &&
             attributes_.polygon.mode_front == GL_FILL && attributes_.polygon.mode_back == GL_FILL) {
    // Mesa compiles a display list's quads into triangles (vbo_save_api.c,
    // with u_indices' last-provoking-vertex order): (0, 1, 3) and (1, 2, 3),
    // split along the other diagonal from the draw module's immediate quads.
    // glint draws them as Mesa does, on purpose. Drawn as lines or points,
    // Mesa draws them as quads (no diagonal), and so does glint.
    const std::vector<std::uint32_t> quads(pending_.indices.end() - range.count, pending_.indices.end());
    pending_.indices.resize(pending_.indices.size() - range.count);
    for (std::size_t q = 0; q + 3 < quads.size(); q += 4)
      pending_.indices.insert(pending_.indices.end(),
                              {quads[q], quads[q + 1], quads[q + 3], quads[q + 1], quads[q + 2], quads[q + 3]});
    range.type = geometry::Primitive::triangles;
    range.count = std::uint32_t(quads.size() / 4 * 6);
  }
  if (pending_.positions.size() >= flush_vertex_threshold) flush();
}

bool Context::keeps_uniform(const glm::vec4& color, const glm::vec2& texcoord) {
  if (!uniform_pending_) return false;
  if (pending_.positions.empty()) {
    uniform_color_ = color;
    uniform_texcoord_ = texcoord;
    return true;
  }
  // Bit for bit: a colour of -0 stays -0, as an array would keep it.
  if (std::memcmp(&color, &uniform_color_, sizeof color) == 0 &&
      std::memcmp(&texcoord, &uniform_texcoord_, sizeof texcoord) == 0)
    return true;
  keep_every_color();
  return false;
}

void Context::keep_every_color() {
  if (!uniform_pending_) return;
  uniform_pending_ = false;
  pending_.colors.assign(pending_.positions.size(), uniform_color_);
  pending_.texcoords.assign(pending_.positions.size(), uniform_texcoord_);
}

void Context::append_vertex(const glm::vec3& position, const glm::vec3& normal, const glm::vec4& color,
                            const glm::vec4& texcoord) {
  if (!keeps_uniform(color, glm::vec2(texcoord))) {
    pending_.colors.push_back(color);
    pending_.texcoords.push_back(glm::vec2(texcoord));
  }
  pending_.indices.push_back(static_cast<std::uint32_t>(pending_.positions.size()));
  pending_.positions.push_back(position);
  pending_.normals.push_back(normal);
  if (fog_coords_wanted()) pending_fog_.push_back(attributes_.current.fog_coord);
  // The common case, a batch without unit coordinates staying so, copies none (append_unit_coords' own test).
  if (units_pending_ || texcoord.z != 0 || texcoord.w != 1 || unit_coords_wanted()) {
    std::array<glm::vec4, max_texture_units> coords = attributes_.current.texcoord;
    coords[0] = texcoord;
    append_unit_coords(coords);
  }
  if (edge_flags_pending_ || !attributes_.current.edge_flag) append_edge_flag(attributes_.current.edge_flag);
  pending_.ranges.back().count += 1;
}

void Context::append_edge_flag(bool flag) {
  if (!edge_flags_pending_) {
    if (flag) return;
    edge_flags_pending_ = true;
    pending_edge_flags_.assign(pending_.positions.size() - 1, 1);
  }
  pending_edge_flags_.push_back(flag ? 1 : 0);
}

void Context::append_unit_coords(const std::array<glm::vec4, max_texture_units>& coords) {
  if (!units_pending_) {
    if (coords[0].z == 0 && coords[0].w == 1 && !unit_coords_wanted()) return;
    start_unit_coords(pending_.positions.size() - 1);
  }
  for (std::size_t u = 0; u < coords.size(); ++u) pending_units_[u].push_back(coords[u]);
}

void Context::start_unit_coords(std::size_t count) {
  keep_every_color();
  units_pending_ = true;
  for (std::size_t u = 0; u < pending_units_.size(); ++u)
    pending_units_[u].assign(count, attributes_.current.texcoord[u]);
  for (std::size_t i = 0; i < count; ++i) pending_units_[0][i] = glm::vec4(pending_.texcoords[i], 0, 1);
}

void Context::vertex(glm::vec4 p) {
  if (!inside_begin_) return;  // a vertex outside glBegin/glEnd has no effect
  const CurrentState& c = attributes_.current;
  append_vertex(divided_by_w(p), c.normal, c.color, c.texcoord[0]);
}

void Context::emit_mesh(const geometry::Mesh& mesh, bool record_it) {
  if (record_it && recording()) {
    auto copy = std::make_shared<const geometry::Mesh>(mesh);
    record([copy] {
      if (Context* ctx = current()) ctx->emit_mesh(*copy);
    });
    if (!executing()) return;
  }
  if (inside_begin_) return set_error(GL_INVALID_OPERATION);
  keep_every_color();
  const CurrentState& c = attributes_.current;
  const auto base = static_cast<std::uint32_t>(pending_.positions.size());
  const std::size_t n = mesh.positions.size();
  pending_.positions.insert(pending_.positions.end(), mesh.positions.begin(), mesh.positions.end());
  if (mesh.normals.size() == n) {
    pending_.normals.insert(pending_.normals.end(), mesh.normals.begin(), mesh.normals.end());
  } else {
    pending_.normals.resize(base + n, c.normal);
  }
  if (mesh.colors.size() == n) {
    pending_.colors.insert(pending_.colors.end(), mesh.colors.begin(), mesh.colors.end());
  } else {
    pending_.colors.resize(base + n, c.color);
  }
  if (mesh.texcoords.size() == n) {
    pending_.texcoords.insert(pending_.texcoords.end(), mesh.texcoords.begin(), mesh.texcoords.end());
  } else {
    pending_.texcoords.resize(base + n, glm::vec2(c.texcoord[0]));
  }
  if (fog_coords_wanted()) pending_fog_.resize(base + n, c.fog_coord);
  if (!units_pending_ && (unit_coords_wanted() || c.texcoord[0].z != 0 || c.texcoord[0].w != 1))
    start_unit_coords(base);
  if (units_pending_) {
    for (std::size_t u = 0; u < pending_units_.size(); ++u) pending_units_[u].resize(base + n, c.texcoord[u]);
    if (mesh.texcoords.size() == n)
      for (std::size_t i = 0; i < n; ++i) pending_units_[0][base + i] = glm::vec4(mesh.texcoords[i], 0, 1);
  }
  // GLU's and GLUT's shapes draw every edge, whatever the current edge flag.
  if (edge_flags_pending_) pending_edge_flags_.resize(base + n, 1);
  for (const geometry::PrimitiveRange& range : mesh.ranges) {
    pending_.begin(range.type);
    for (std::uint32_t k = 0; k < range.count; ++k) pending_.indices.push_back(base + mesh.indices[range.first + k]);
    pending_.ranges.back().count = range.count;
  }
  if (pending_.positions.size() >= flush_vertex_threshold) flush();
}

void Context::clear(GLbitfield mask) {
  constexpr GLbitfield known = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
  if ((mask & ~known) != 0) return set_error(GL_INVALID_VALUE);
  flush();
  if (render_mode_ != GL_RENDER) return;  // selection draws nothing, clears included (as Mesa)
  // The write masks hold for clears too: a masked channel keeps its value,
  // the depth buffer without glDepthMask is not cleared.
  const std::uint32_t write = color_write_mask();
  const bool color = (mask & GL_COLOR_BUFFER_BIT) != 0 && write != 0;
  const bool depth = (mask & GL_DEPTH_BUFFER_BIT) != 0 && attributes_.depth.mask;
  const glm::vec4 clear_color = glm::clamp(attributes_.color.clear, glm::vec4(0), glm::vec4(1));
  const float clear_depth = float(std::clamp(attributes_.depth.clear, 0.0, 1.0));
  const render::PixelBox box = drawable_box();
  const bool whole = box.x0 == 0 && box.y0 == 0 && box.x1 == framebuffer_.width() && box.y1 == framebuffer_.height();
  const auto stencil_write = std::uint8_t(attributes_.stencil.write_mask & 0xffu);
  const bool stencil = (mask & GL_STENCIL_BUFFER_BIT) != 0 && buffers_.stencil && stencil_write != 0;
  const std::uint32_t packed = render::pack_rgba8(clear_color);
  const auto clear_planes = [&](render::Framebuffer& fb, bool color_and_depth) {
    for (int y = box.y0; y < box.y1 && box.x0 < box.x1 && color_and_depth; ++y) {
      if (color) {
        std::uint32_t* row = fb.color_row(y);
        for (int x = box.x0; x < box.x1; ++x) row[x] = render::write_masked(row[x], packed, write);
      }
      if (depth) std::fill_n(fb.depth_row(y) + box.x0, box.x1 - box.x0, clear_depth);
    }
    if (stencil)
      fb.clear_stencil(box.x0, box.y0, box.x1, box.y1, std::uint8_t(attributes_.stencil.clear & 0xff), stencil_write);
  };
  if (samples_) {
    samples_->begin_writing(framebuffer_);
    for (int s = 0; s < multisample_samples; ++s) clear_planes(samples_->sample(s), color || depth);
  } else if (color && depth && whole && write == 0xffffffffu) {
    clear_pending_ = true;
    pending_clear_color_ = clear_color;
    pending_clear_depth_ = clear_depth;
    clear_planes(framebuffer_, false);
  } else {
    if (color || depth) settle_clear();
    clear_planes(framebuffer_, color || depth);
  }
  if ((mask & GL_ACCUM_BUFFER_BIT) != 0 && buffers_.accum)
    framebuffer_.clear_accum(box.x0, box.y0, box.x1, box.y1, attributes_.accum.clear);
  damaged_ = true;
}

void Context::set_raster_position(const glm::vec4& object) {
  // As Mesa's _mesa_RasterPos: the point is clipped against the view volume
  // (compared with w as Mesa does, so a point at w = 0 on the axes passes),
  // then lit, and its texture coordinates go through the texture matrix.
  const glm::vec4 eye = modelview() * object;
  const glm::vec4 clip = projection() * eye;
  CurrentState& c = attributes_.current;
  const bool inside = !(clip.x > clip.w || clip.x < -clip.w || clip.y > clip.w || clip.y < -clip.w ||
                        clip.z > clip.w || clip.z < -clip.w);
  c.raster_valid = inside;
  if (!inside) return;
  const render::Viewport& v = attributes_.viewport.viewport;
  const float d = clip.w == 0.0f ? 1.0f : 1.0f / clip.w;
  const glm::vec3 ndc = glm::vec3(clip) * d;
  const double n = attributes_.viewport.depth_near, f = attributes_.viewport.depth_far;
  c.raster_position = {float(v.x) + (ndc.x + 1) * float(v.width) / 2, float(v.y) + (ndc.y + 1) * float(v.height) / 2,
                       float((ndc.z * (f - n) + (n + f)) / 2), clip.w};
  c.raster_distance = glm::length(glm::vec3(eye));
  c.raster_color = raster_color_at(glm::vec3(object), render::normal_matrix(modelview()) * c.normal);
  for (int u = 0; u < max_texture_units; ++u)
    c.raster_texcoords[std::size_t(u)] = texture_matrix(u) * c.texcoord[std::size_t(u)];
  if (render_mode_ == GL_SELECT) selection_.note_hit(c.raster_position.z);  // as a point would be
}

void Context::set_window_position(const glm::vec3& window) {
  // Mesa's window_pos3f: z within the depth range, the colour and texture
  // coordinates as they are, no distance, always valid.
  CurrentState& c = attributes_.current;
  const double n = attributes_.viewport.depth_near, f = attributes_.viewport.depth_far;
  c.raster_position = {window.x, window.y, float(std::clamp(double(window.z), 0.0, 1.0) * (f - n) + n), 1};
  c.raster_valid = true;
  c.raster_distance = 0;
  c.raster_color = glm::clamp(c.color, glm::vec4(0), glm::vec4(1));
  c.raster_texcoords = c.texcoord;
  if (render_mode_ == GL_SELECT) selection_.note_hit(c.raster_position.z);
}

glm::vec4 Context::raster_color_at(const glm::vec3& object, const glm::vec3& normal) const {
  const LightingState& l = attributes_.lighting;
  if (!l.enabled) return attributes_.current.color;
  // Mesa's shade_rastpos, quirks included on purpose: the normal is used as
  // transformed, not normalised; positional lights are reached from the
  // OBJECT-space point (Mesa passes vObj while the lights are in eye space,
  // as the state tracker always keeps them); only the front material, and
  // a light behind the point adds only its ambient term.
  const render::Material& m = l.front;
  glm::vec3 color = glm::vec3(m.emission) + glm::vec3(l.model.ambient) * glm::vec3(m.ambient);
  for (int i = 0; i < max_lights; ++i) {
    if (!l.light_enabled[std::size_t(i)]) continue;
    const render::Light& light = l.lights[std::size_t(i)];
    float attenuation = 1;
    glm::vec3 vp;
    const bool positional = light.position.w != 0.0f;
    if (!positional) {
      vp = glm::normalize(glm::vec3(light.position));
    } else {
      vp = glm::vec3(light.position) / light.position.w - object;
      const float d = glm::length(vp);
      if (d > 1e-6f) vp /= d;
      attenuation = 1.0f / (light.constant_attenuation + d * (light.linear_attenuation + d * light.quadratic_attenuation));
      if (light.spot_cutoff != 180.0f) {
        const float pv_dot_dir = -glm::dot(vp, glm::normalize(light.spot_direction));
        if (pv_dot_dir < std::cos(glm::radians(light.spot_cutoff))) continue;
        attenuation *= std::pow(pv_dot_dir, light.spot_exponent);
      }
    }
    if (attenuation < 1e-3f) continue;
    const glm::vec3 ambient = glm::vec3(light.ambient) * glm::vec3(m.ambient);
    const float n_dot_vp = glm::dot(normal, vp);
    if (n_dot_vp < 0.0f) {
      color += attenuation * ambient;
      continue;
    }
    glm::vec3 contribution = ambient + n_dot_vp * glm::vec3(light.diffuse) * glm::vec3(m.diffuse);
    glm::vec3 h;
    if (l.model.local_viewer) {
      h = glm::normalize(vp - glm::normalize(object));
    } else {
      h = glm::normalize(vp + glm::vec3(0, 0, 1));  // the eye's z direction (Mesa's _EyeZDir, _h_inf_norm)
    }
    const float n_dot_h = glm::dot(normal, h);
    if (n_dot_h > 0.0f) {
      const float coefficient = std::pow(n_dot_h, m.shininess);
      // With GL_SEPARATE_SPECULAR_COLOR Mesa keeps this term as the raster
      // secondary colour, which pixel rectangles never use.
      if (coefficient > 1e-10f && !l.model.separate_specular)
        contribution += coefficient * glm::vec3(light.specular) * glm::vec3(m.specular);
    }
    color += attenuation * contribution;
  }
  return glm::clamp(glm::vec4(color, m.diffuse.a), glm::vec4(0), glm::vec4(1));
}

std::uint32_t Context::color_write_mask() const {
  const glm::bvec4& w = attributes_.color.write;
  return (w.r ? 0xffu : 0u) | (w.g ? 0xff00u : 0u) | (w.b ? 0xff0000u : 0u) | (w.a ? 0xff000000u : 0u);
}

render::PixelBox Context::drawable_box() const {
  const render::PixelBox whole{0, 0, framebuffer_.width(), framebuffer_.height()};
  return attributes_.scissor.test ? render::pixels_within(attributes_.scissor.box, 1, whole) : whole;
}

std::vector<glm::mat4>& Context::current_stack() {
  switch (attributes_.transform.matrix_mode) {
    case GL_PROJECTION: return projection_;
    case GL_TEXTURE: return texture_[std::size_t(attributes_.texture.active)];
    default: return modelview_;
  }
}

void Context::multiply(const glm::mat4& m) {
  touch();
  matrix() = matrix() * m;
}

void Context::push_attrib(GLbitfield mask) {
  if (attrib_stack_.size() >= std::size_t(attrib_stack_depth)) return set_error(GL_STACK_OVERFLOW);
  attrib_stack_.push_back({mask, attributes_});
}

void Context::pop_attrib() {
  if (attrib_stack_.empty()) return set_error(GL_STACK_UNDERFLOW);
  touch();
  const SavedAttributes saved = std::move(attrib_stack_.back());
  attrib_stack_.pop_back();
  const Attributes& s = saved.attributes;
  Attributes& a = attributes_;
  const GLbitfield m = saved.mask;
  if (m & GL_CURRENT_BIT) a.current = s.current;
  if (m & GL_ENABLE_BIT) copy_enable_flags(s, a);
  if (m & GL_LIGHTING_BIT) a.lighting = s.lighting;
  if (m & GL_POLYGON_BIT) a.polygon = s.polygon;
  if (m & GL_DEPTH_BUFFER_BIT) a.depth = s.depth;
  if (m & GL_COLOR_BUFFER_BIT) a.color = s.color;
  if (m & GL_VIEWPORT_BIT) a.viewport = s.viewport;
  if (m & GL_SCISSOR_BIT) a.scissor = s.scissor;
  if (m & GL_TRANSFORM_BIT) a.transform = s.transform;
  if (m & GL_TEXTURE_BIT) a.texture = s.texture;
  if (m & GL_EVAL_BIT) a.eval = s.eval;
  if (m & GL_LINE_BIT) {
    a.line_width = s.line_width;
    a.line = s.line;
  }
  if (m & GL_POINT_BIT) {
    a.point_size = s.point_size;
    a.point_smooth = s.point_smooth;
  }
  if (m & GL_POLYGON_STIPPLE_BIT) a.polygon_stipple = s.polygon_stipple;
  if (m & GL_LIST_BIT) a.list_base = s.list_base;
  if (m & GL_MULTISAMPLE_BIT) a.multisample = s.multisample;
  if (m & GL_PIXEL_MODE_BIT) a.pixel = s.pixel;
  if (m & GL_FOG_BIT) a.fog = s.fog;
  if (m & GL_STENCIL_BUFFER_BIT) a.stencil = s.stencil;
  if (m & GL_ACCUM_BUFFER_BIT) a.accum = s.accum;
  if (m & GL_HINT_BIT) a.fog_hint = s.fog_hint;
}

void copy_enable_flags(const Attributes& from, Attributes& to) {
  to.lighting.enabled = from.lighting.enabled;
  to.lighting.light_enabled = from.lighting.light_enabled;
  to.lighting.color_material = from.lighting.color_material;
  to.polygon.cull = from.polygon.cull;
  to.polygon.offset_fill = from.polygon.offset_fill;
  to.polygon.offset_line = from.polygon.offset_line;
  to.polygon.offset_point = from.polygon.offset_point;
  to.polygon.stipple = from.polygon.stipple;
  to.polygon.smooth = from.polygon.smooth;
  to.line.stipple = from.line.stipple;
  to.line.smooth = from.line.smooth;
  to.point_smooth = from.point_smooth;
  to.transform.clip_enabled = from.transform.clip_enabled;
  to.depth.test = from.depth.test;
  to.color.alpha_test = from.color.alpha_test;
  to.color.blend = from.color.blend;
  to.color.dither = from.color.dither;
  to.color.logic_op = from.color.logic_op;
  to.fog.enabled = from.fog.enabled;
  to.stencil.test = from.stencil.test;
  to.scissor.test = from.scissor.test;
  to.transform.normalize = from.transform.normalize;
  to.transform.rescale_normal = from.transform.rescale_normal;
  for (std::size_t u = 0; u < to.texture.units.size(); ++u) {
    to.texture.units[u].enabled = from.texture.units[u].enabled;
    for (std::size_t k = 0; k < 4; ++k)
      to.texture.units[u].texgen.coordinates[k].enabled = from.texture.units[u].texgen.coordinates[k].enabled;
  }
  to.eval = from.eval;  // GL_EVAL_BIT holds nothing but enable flags
  to.multisample.enabled = from.multisample.enabled;
  to.multisample.alpha_to_coverage = from.multisample.alpha_to_coverage;
  to.multisample.alpha_to_one = from.multisample.alpha_to_one;
  to.multisample.coverage = from.multisample.coverage;
}

}  // namespace glint::gl
