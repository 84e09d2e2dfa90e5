#include "context.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <set>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include <glint/gl/context.h>
#include <glint/render/pipeline.h>

namespace glint::gl {
namespace {

std::unique_ptr<Context> the_context;
DiagnosticSink the_sink = nullptr;
unsigned default_threads = 0;

render::Face to_face(GLenum face) {
  return face == GL_FRONT ? render::Face::front : face == GL_BACK ? render::Face::back : render::Face::front_and_back;
}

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
    default: return render::BlendFactor::one;
  }
}

render::PolygonMode to_polygon_mode(GLenum mode) {
  return mode == GL_POINT ? render::PolygonMode::point
         : mode == GL_LINE ? render::PolygonMode::line
                           : render::PolygonMode::fill;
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

render::TextureEnvMode to_env(GLenum mode) {
  switch (mode) {
    case GL_REPLACE: return render::TextureEnvMode::replace;
    case GL_DECAL: return render::TextureEnvMode::decal;
    case GL_BLEND: return render::TextureEnvMode::blend;
    default: return render::TextureEnvMode::modulate;
  }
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

// Whether a matrix's upper 3x3 keeps lengths (so GL_NORMALIZE off makes no difference).
bool preserves_lengths(const glm::mat4& m) {
  const glm::mat3 n = glm::mat3(m);
  for (int i = 0; i < 3; ++i)
    if (std::fabs(glm::length(n[i]) - 1.0f) > 1e-3f) return false;
  return true;
}

}  // namespace

Context* current() { return the_context.get(); }

void diagnostic(const std::string& message) {
  static std::mutex mutex;
  static std::set<std::string> said;
  const std::lock_guard lock(mutex);
  if (!said.insert(message).second) return;
  if (the_sink != nullptr) {
    the_sink(message);
  } else {
    std::fprintf(stderr, "glint_gl: %s\n", message.c_str());
  }
}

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

Status create_context(int width, int height) {
  auto fb = render::Framebuffer::create(width, height, 1);
  if (!fb) return fb.error();
  the_context = std::make_unique<Context>(width, height);
  the_context->threads = default_threads;
  return {};
}

Status resize_drawable(int width, int height) {
  if (!the_context) return make_error("no current context", "resize_drawable");
  return the_context->resize(width, height);
}

void destroy_context() { the_context.reset(); }
bool has_context() { return the_context != nullptr; }

Image8 read_drawable(int channels) {
  if (!the_context) return {};
  the_context->flush();
  return the_context->framebuffer().resolve(channels);
}

void set_threads(unsigned threads) {
  default_threads = threads;
  if (the_context) the_context->threads = threads;
}

void set_diagnostic_sink(DiagnosticSink sink) { the_sink = sink; }

Context::Context(int width, int height)
    : framebuffer_(std::move(render::Framebuffer::create(width, height, 1).value())),
      modelview_{glm::mat4(1.0f)},
      projection_{glm::mat4(1.0f)},
      texture_{glm::mat4(1.0f)} {
  framebuffer_.clear(glm::vec4(0), 1.0f);
  attributes.viewport.viewport = {0, 0, width, height};
  attributes.scissor.box = {0, 0, width, height};
  // GL_LIGHT0 is white; the other lights start black (render::Light defaults to white).
  for (int i = 1; i < max_lights; ++i) {
    attributes.lighting.lights[i].diffuse = glm::vec4(0, 0, 0, 1);
    attributes.lighting.lights[i].specular = glm::vec4(0, 0, 0, 1);
  }
  textures_[0].target = GL_TEXTURE_2D;  // the default texture objects
  default_1d_.target = GL_TEXTURE_1D;
  default_1d_.texture.wrap_t = render::Wrap::clamp_to_edge;
}

Status Context::resize(int width, int height) {
  auto fb = render::Framebuffer::create(width, height, 1);
  if (!fb) return fb.error();
  flush();
  clear_pending_ = false;  // the new framebuffer is cleared below
  framebuffer_ = std::move(*fb);
  framebuffer_.clear(glm::vec4(0), 1.0f);
  return {};
}

render::DrawState Context::draw_state() const {
  const Attributes& a = attributes;
  render::DrawState s;
  s.modelview = modelview();
  s.projection = projection();
  s.viewport = a.viewport.viewport;
  s.depth_near = float(a.viewport.depth_near);
  s.depth_far = float(a.viewport.depth_far);
  s.lighting.enabled = a.enable.lighting;
  s.lighting.model = a.lighting.model;
  if (a.enable.lighting) {
    for (int i = 0; i < max_lights; ++i)
      if (a.enable.light[i]) s.lighting.lights.push_back(a.lighting.lights[i]);
  }
  s.front_material = a.lighting.front;
  s.back_material = a.lighting.back;
  switch (a.lighting.shade_model) {
    case GL_FLAT: s.shading = render::Shading::flat; break;
    case GL_PHONG_WIN: s.shading = render::Shading::phong; break;
    default: s.shading = render::Shading::gouraud; break;
  }
  s.flat_point = render::FlatPoint::provoking;
  s.cull = a.enable.cull_face;
  s.cull_face = to_face(a.polygon.cull_face);
  s.front_face = a.polygon.front_face == GL_CW ? render::Winding::cw : render::Winding::ccw;
  s.depth_test = a.enable.depth_test;
  s.scissor_test = a.enable.scissor_test;
  s.scissor = a.scissor.box;
  s.depth_write = a.depth.mask;
  s.color_write_mask = color_write_mask();
  s.alpha_test = a.enable.alpha_test;
  s.polygon_offset_fill = a.enable.polygon_offset_fill;
  s.offset_factor = float(a.polygon.offset_factor);
  s.offset_units = float(a.polygon.offset_units);
  s.alpha_func = to_compare(a.color.alpha_func);
  s.alpha_reference = float(a.color.alpha_reference);
  s.blend.enabled = a.enable.blend;
  s.blend.source = to_blend(a.color.blend_source);
  s.blend.destination = to_blend(a.color.blend_destination);
  s.color_material = a.enable.color_material;
  s.color_material_face = to_face(a.lighting.color_material_face);
  s.color_material_mode = to_color_material(a.lighting.color_material_mode);
  s.polygon_front = to_polygon_mode(a.polygon.mode_front);
  s.polygon_back = to_polygon_mode(a.polygon.mode_back);
  // GL_TEXTURE_2D takes precedence over GL_TEXTURE_1D; an incomplete texture is as none.
  const auto find = [&](GLuint name) -> const TextureObject* {
    const auto it = textures_.find(name);
    return it == textures_.end() ? nullptr : &it->second;
  };
  const TextureObject* object = nullptr;
  if (a.enable.texture_2d) {
    object = find(a.texture.bound_2d);
  } else if (a.enable.texture_1d) {
    object = a.texture.bound_1d == 0 ? &default_1d_ : find(a.texture.bound_1d);
  }
  if (object != nullptr && object->texture.complete()) s.texture = &object->texture;
  s.texture_env = to_env(a.texture.env_mode);
  s.texture_env_color = a.texture.env_color;
  s.texture_matrix = texture_matrix();
  s.current_color = a.current.color;
  s.current_normal = a.current.normal;
  s.line_width = a.line_width;
  s.point_size = a.point_size;
  return s;
}

void Context::flush() {
  if (pending_.ranges.empty()) return;
  render::DrawState state = draw_state();
  if (render_mode == GL_SELECT) {
    select_primitives(state, pending_);
  } else {
    warn_about(state);
    hand_clear_to(state);
    render::draw(framebuffer_, state, pending_, threads);
    damaged_ = true;
  }
  pending_.positions.clear();
  pending_.normals.clear();
  pending_.colors.clear();
  pending_.texcoords.clear();
  pending_.indices.clear();
  pending_.ranges.clear();
}

void Context::settle_clear() {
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

void Context::warn_about(const render::DrawState& state) const {
  if (state.lighting.enabled && !attributes.enable.normalize && !attributes.enable.rescale_normal &&
      !preserves_lengths(state.modelview)) {
    diagnostic("lighting under a scaling modelview without GL_NORMALIZE: glint renormalises normals, "
               "as if GL_NORMALIZE were enabled");
  }
  if (attributes.depth.func != GL_LESS && state.depth_test) {
    diagnostic("glDepthFunc: only GL_LESS is implemented; drawing with GL_LESS");
  }
}

void Context::begin(GLenum mode) {
  geometry::Primitive type;
  if (!to_primitive(mode, type)) return set_error(GL_INVALID_ENUM);
  if (inside_begin_) return set_error(GL_INVALID_OPERATION);
  inside_begin_ = true;
  begin_type_ = type;
  // Consecutive independent primitives of one type continue the same range.
  const std::uint32_t size = independent_size(type);
  if (size != 0 && !pending_.ranges.empty()) {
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
    pending_.colors.resize(keep);
    pending_.texcoords.resize(keep);
    pending_.indices.resize(pending_.indices.size() - extra);
  }
  if (range.count == 0) pending_.ranges.pop_back();
  if (pending_.positions.size() >= flush_vertex_threshold) flush();
}

void Context::append_vertex(const glm::vec3& position, const glm::vec3& normal, const glm::vec4& color,
                            const glm::vec2& texcoord) {
  pending_.indices.push_back(static_cast<std::uint32_t>(pending_.positions.size()));
  pending_.positions.push_back(position);
  pending_.normals.push_back(normal);
  pending_.colors.push_back(color);
  pending_.texcoords.push_back(texcoord);
  pending_.ranges.back().count += 1;
}

void Context::vertex(const glm::vec4& p) {
  if (!inside_begin_) return;  // a vertex outside glBegin/glEnd has no effect
  const CurrentState& c = attributes.current;
  const glm::vec3 position = p.w == 1.0f ? glm::vec3(p) : glm::vec3(p) / p.w;
  append_vertex(position, c.normal, c.color, glm::vec2(c.texcoord));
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
  const CurrentState& c = attributes.current;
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
    pending_.texcoords.resize(base + n, glm::vec2(c.texcoord));
  }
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
  if (render_mode != GL_RENDER) return;  // selection draws nothing, clears included (as Mesa)
  // The write masks hold for clears too: a masked channel keeps its value,
  // the depth buffer without glDepthMask is not cleared.
  const std::uint32_t write = color_write_mask();
  const bool color = (mask & GL_COLOR_BUFFER_BIT) != 0 && write != 0;
  const bool depth = (mask & GL_DEPTH_BUFFER_BIT) != 0 && attributes.depth.mask;
  const glm::vec4 clear_color = glm::clamp(attributes.color.clear, glm::vec4(0), glm::vec4(1));
  const float clear_depth = float(std::clamp(attributes.depth.clear, 0.0, 1.0));
  const render::PixelBox box = drawable_box();
  const bool whole = box.x0 == 0 && box.y0 == 0 && box.x1 == framebuffer_.width() && box.y1 == framebuffer_.height();
  if (color && depth && whole && write == 0xffffffffu) {
    clear_pending_ = true;
    pending_clear_color_ = clear_color;
    pending_clear_depth_ = clear_depth;
  } else if (color || depth) {
    settle_clear();
    const std::uint32_t packed = render::pack_rgba8(clear_color);
    for (int y = box.y0; y < box.y1 && box.x0 < box.x1; ++y) {
      if (color) {
        std::uint32_t* row = framebuffer_.color_row(y);
        for (int x = box.x0; x < box.x1; ++x) row[x] = render::write_masked(row[x], packed, write);
      }
      if (depth) std::fill_n(framebuffer_.depth_row(y) + box.x0, box.x1 - box.x0, clear_depth);
    }
  }
  damaged_ = true;
}

void Context::read_pixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type,
                          GLvoid* pixels) {
  if (width < 0 || height < 0) return set_error(GL_INVALID_VALUE);
  int components = 0;
  switch (format) {
    case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA: case GL_LUMINANCE: case GL_DEPTH_COMPONENT:
      components = 1;
      break;
    case GL_LUMINANCE_ALPHA: components = 2; break;
    case GL_RGB: case GL_BGR: components = 3; break;
    case GL_RGBA: case GL_BGRA: components = 4; break;
    default: return set_error(GL_INVALID_ENUM);
  }
  if (type != GL_UNSIGNED_BYTE && type != GL_FLOAT) return set_error(GL_INVALID_ENUM);
  flush();
  settle_clear();
  const std::size_t component_size = type == GL_FLOAT ? 4 : 1;
  const std::size_t row_pixels = client.pack_row_length > 0 ? std::size_t(client.pack_row_length) : std::size_t(width);
  const std::size_t alignment = std::size_t(client.pack_alignment);
  const std::size_t row_bytes = (row_pixels * components * component_size + alignment - 1) / alignment * alignment;
  auto* out = static_cast<unsigned char*>(pixels);
  for (int j = 0; j < height; ++j) {
    const int fy = y + j;
    if (fy < 0 || fy >= framebuffer_.height()) continue;
    for (int i = 0; i < width; ++i) {
      const int fx = x + i;
      if (fx < 0 || fx >= framebuffer_.width()) continue;
      float values[4];
      if (format == GL_DEPTH_COMPONENT) {
        values[0] = framebuffer_.depth_at(fx, fy);
      } else {
        const glm::vec4 c = render::unpack_rgba8(framebuffer_.color_at(fx, fy));
        switch (format) {
          case GL_RED: values[0] = c.r; break;
          case GL_GREEN: values[0] = c.g; break;
          case GL_BLUE: values[0] = c.b; break;
          case GL_ALPHA: values[0] = c.a; break;
          case GL_LUMINANCE: values[0] = std::min(1.0f, c.r + c.g + c.b); break;
          case GL_LUMINANCE_ALPHA: values[0] = std::min(1.0f, c.r + c.g + c.b); values[1] = c.a; break;
          case GL_RGB: values[0] = c.r; values[1] = c.g; values[2] = c.b; break;
          case GL_BGR: values[0] = c.b; values[1] = c.g; values[2] = c.r; break;
          case GL_RGBA: values[0] = c.r; values[1] = c.g; values[2] = c.b; values[3] = c.a; break;
          default: values[0] = c.b; values[1] = c.g; values[2] = c.r; values[3] = c.a; break;
        }
      }
      unsigned char* p = out + std::size_t(j) * row_bytes + std::size_t(i) * components * component_size;
      for (int k = 0; k < components; ++k) {
        if (type == GL_FLOAT) {
          std::memcpy(p + 4 * k, &values[k], 4);
        } else {
          p[k] = to_unorm8(values[k]);
        }
      }
    }
  }
}

void Context::set_raster_position(const glm::vec4& object) {
  const glm::vec4 clip = projection() * (modelview() * object);
  CurrentState& c = attributes.current;
  const bool inside = clip.w > 0 && std::fabs(clip.x) <= clip.w && std::fabs(clip.y) <= clip.w &&
                      std::fabs(clip.z) <= clip.w;
  c.raster_valid = inside;
  if (!inside) return;
  const render::Viewport& v = attributes.viewport.viewport;
  const glm::vec3 ndc = glm::vec3(clip) / clip.w;
  const double n = attributes.viewport.depth_near, f = attributes.viewport.depth_far;
  c.raster_position = {float(v.x) + (ndc.x + 1) * float(v.width) / 2, float(v.y) + (ndc.y + 1) * float(v.height) / 2,
                       float((ndc.z * (f - n) + (n + f)) / 2), clip.w};
  if (attributes.enable.lighting) diagnostic("glRasterPos with lighting on: the raster colour is the current colour, unlit");
  c.raster_color = c.color;
  if (render_mode == GL_SELECT) selection.note_hit(c.raster_position.z);  // as a point would be
}

std::uint32_t Context::color_write_mask() const {
  const glm::bvec4& w = attributes.color.write;
  return (w.r ? 0xffu : 0u) | (w.g ? 0xff00u : 0u) | (w.b ? 0xff0000u : 0u) | (w.a ? 0xff000000u : 0u);
}

render::PixelBox Context::drawable_box() const {
  const render::PixelBox whole{0, 0, framebuffer_.width(), framebuffer_.height()};
  return attributes.enable.scissor_test ? render::pixels_within(attributes.scissor.box, 1, whole) : whole;
}

void Context::bitmap(GLsizei width, GLsizei height, float xorig, float yorig, float xmove, float ymove,
                     const GLubyte* bits) {
  if (width < 0 || height < 0) return set_error(GL_INVALID_VALUE);
  CurrentState& c = attributes.current;
  if (!c.raster_valid) return;
  flush();
  settle_clear();
  const int x0 = int(std::floor(c.raster_position.x - xorig));
  const int y0 = int(std::floor(c.raster_position.y - yorig));
  const std::size_t alignment = std::size_t(client.unpack_alignment);
  const std::size_t row_bytes = ((std::size_t(width) + 7) / 8 + alignment - 1) / alignment * alignment;
  const std::uint32_t color = render::pack_rgba8(glm::clamp(c.raster_color, glm::vec4(0), glm::vec4(1)));
  const std::uint32_t write = color_write_mask();
  const float depth = c.raster_position.z;
  const bool depth_test = attributes.enable.depth_test;
  const render::PixelBox box = drawable_box();
  const bool alpha_passes = !attributes.enable.alpha_test ||
                            render::compare(to_compare(attributes.color.alpha_func),
                                            glm::clamp(c.raster_color.a, 0.0f, 1.0f),
                                            float(attributes.color.alpha_reference));
  if (bits != nullptr && render_mode != GL_SELECT && alpha_passes) {  // selection makes no pixels
    for (int j = 0; j < height; ++j) {
      const int y = y0 + j;
      if (y < box.y0 || y >= box.y1) continue;
      for (int i = 0; i < width; ++i) {
        const int x = x0 + i;
        if (x < box.x0 || x >= box.x1) continue;
        if ((bits[std::size_t(j) * row_bytes + std::size_t(i) / 8] & (0x80u >> (i % 8))) == 0) continue;
        float& stored = framebuffer_.depth_row(y)[x];
        if (depth_test && !(depth < stored)) continue;
        if (depth_test && attributes.depth.mask) stored = depth;
        std::uint32_t& pixel = framebuffer_.color_row(y)[x];
        pixel = render::write_masked(pixel, color, write);
      }
    }
  }
  c.raster_position.x += xmove;
  c.raster_position.y += ymove;
  damaged_ = true;
}

std::vector<glm::mat4>& Context::current_stack() {
  switch (attributes.transform.matrix_mode) {
    case GL_PROJECTION: return projection_;
    case GL_TEXTURE: return texture_;
    default: return modelview_;
  }
}

void Context::multiply(const glm::mat4& m) {
  touch();
  matrix() = matrix() * m;
}

void Context::push_client_attrib(GLbitfield mask) {
  if (client_stack_.size() >= std::size_t(attrib_stack_depth)) return set_error(GL_STACK_OVERFLOW);
  client_stack_.push_back({mask, client});
}

void Context::pop_client_attrib() {
  if (client_stack_.empty()) return set_error(GL_STACK_UNDERFLOW);
  const SavedClientState saved = client_stack_.back();
  client_stack_.pop_back();
  if (saved.mask & GL_CLIENT_VERTEX_ARRAY_BIT) {
    client.vertex = saved.state.vertex;
    client.normal = saved.state.normal;
    client.color = saved.state.color;
    client.texcoord = saved.state.texcoord;
  }
  if (saved.mask & GL_CLIENT_PIXEL_STORE_BIT) {
    client.pack_alignment = saved.state.pack_alignment;
    client.unpack_alignment = saved.state.unpack_alignment;
    client.pack_row_length = saved.state.pack_row_length;
    client.unpack_row_length = saved.state.unpack_row_length;
  }
}

void Context::push_attrib(GLbitfield mask) {
  if (attrib_stack_.size() >= std::size_t(attrib_stack_depth)) return set_error(GL_STACK_OVERFLOW);
  attrib_stack_.push_back({mask, attributes});
}

void Context::pop_attrib() {
  if (attrib_stack_.empty()) return set_error(GL_STACK_UNDERFLOW);
  touch();
  const SavedAttributes saved = std::move(attrib_stack_.back());
  attrib_stack_.pop_back();
  const Attributes& s = saved.attributes;
  Attributes& a = attributes;
  const GLbitfield m = saved.mask;
  if (m & GL_CURRENT_BIT) a.current = s.current;
  if (m & GL_ENABLE_BIT) a.enable = s.enable;
  if (m & GL_LIGHTING_BIT) {
    a.lighting = s.lighting;
    a.enable.lighting = s.enable.lighting;
    a.enable.light = s.enable.light;
    a.enable.color_material = s.enable.color_material;
  }
  if (m & GL_POLYGON_BIT) {
    a.polygon = s.polygon;
    a.enable.cull_face = s.enable.cull_face;
    a.enable.polygon_offset_fill = s.enable.polygon_offset_fill;
  }
  if (m & GL_DEPTH_BUFFER_BIT) {
    a.depth = s.depth;
    a.enable.depth_test = s.enable.depth_test;
  }
  if (m & GL_COLOR_BUFFER_BIT) {
    a.color = s.color;
    a.enable.blend = s.enable.blend;
    a.enable.alpha_test = s.enable.alpha_test;
    a.enable.dither = s.enable.dither;
  }
  if (m & GL_VIEWPORT_BIT) a.viewport = s.viewport;
  if (m & GL_SCISSOR_BIT) {
    a.scissor = s.scissor;
    a.enable.scissor_test = s.enable.scissor_test;
  }
  if (m & GL_TRANSFORM_BIT) {
    a.transform = s.transform;
    a.enable.normalize = s.enable.normalize;
    a.enable.rescale_normal = s.enable.rescale_normal;
  }
  if (m & GL_TEXTURE_BIT) {
    a.texture = s.texture;
    a.enable.texture_1d = s.enable.texture_1d;
    a.enable.texture_2d = s.enable.texture_2d;
  }
  if (m & GL_EVAL_BIT) {
    a.enable.map1 = s.enable.map1;
    a.enable.map2 = s.enable.map2;
    a.enable.auto_normal = s.enable.auto_normal;
  }
  if (m & GL_LINE_BIT) a.line_width = s.line_width;
  if (m & GL_POINT_BIT) a.point_size = s.point_size;
  if (m & GL_LIST_BIT) a.list_base = s.list_base;
}

void Context::new_list(GLuint list, GLenum mode) {
  if (list == 0) return set_error(GL_INVALID_VALUE);
  if (mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE) return set_error(GL_INVALID_ENUM);
  if (compiling_ != 0 || inside_begin_) return set_error(GL_INVALID_OPERATION);
  compiling_ = list;
  compile_mode_ = mode;
  compiled_.clear();
}

void Context::end_list() {
  if (compiling_ == 0 || inside_begin_) return set_error(GL_INVALID_OPERATION);
  lists_[compiling_] = std::make_shared<const std::vector<ListCommand>>(std::move(compiled_));
  compiled_.clear();
  compiling_ = 0;
}

void Context::call_list(GLuint list) {
  if (recording()) {
    record([list] {
      if (Context* ctx = current()) ctx->call_list(list);
    });
    if (!executing()) return;
  }
  if (replay_depth_ >= max_list_nesting) return;
  auto it = lists_.find(list);
  if (it == lists_.end() || !it->second) return;
  const auto commands = it->second;  // kept alive if the list deletes itself
  ++replay_depth_;
  for (const ListCommand& command : *commands) command();
  --replay_depth_;
}

GLuint Context::gen_lists(GLsizei range) {
  if (range < 0) {
    set_error(GL_INVALID_VALUE);
    return 0;
  }
  if (range == 0) return 0;
  GLuint first = 1;
  for (auto it = lists_.lower_bound(first); it != lists_.end(); it = lists_.lower_bound(first)) {
    if (it->first >= first + GLuint(range)) break;
    first = it->first + 1;
  }
  for (GLuint i = 0; i < GLuint(range); ++i) lists_[first + i] = std::make_shared<const std::vector<ListCommand>>();
  return first;
}

void Context::delete_lists(GLuint list, GLsizei range) {
  if (range < 0) return set_error(GL_INVALID_VALUE);
  lists_.erase(lists_.lower_bound(list), lists_.lower_bound(list + GLuint(range)));
}

TextureObject* Context::bound_texture(GLenum target) {
  if (target == GL_TEXTURE_1D) {
    return attributes.texture.bound_1d == 0 ? &default_1d_ : &textures_[attributes.texture.bound_1d];
  }
  return &textures_[attributes.texture.bound_2d];
}
TextureObject& Context::texture_object(GLuint name) { return textures_[name]; }

void Context::delete_texture(GLuint name) {
  if (name == 0) return;
  touch();
  if (attributes.texture.bound_1d == name) attributes.texture.bound_1d = 0;
  if (attributes.texture.bound_2d == name) attributes.texture.bound_2d = 0;
  textures_.erase(name);
}

GLuint Context::gen_texture_name() {
  while (textures_.count(next_texture_) != 0) ++next_texture_;
  return next_texture_++;
}

geometry::Evaluators& Context::evaluators() {
  for (int t = 0; t < geometry::map_target_count; ++t) {
    evaluators_.enable_map1(static_cast<geometry::MapTarget>(t), attributes.enable.map1[t]);
    evaluators_.enable_map2(static_cast<geometry::MapTarget>(t), attributes.enable.map2[t]);
  }
  evaluators_.set_auto_normal(attributes.enable.auto_normal);
  const CurrentState& c = attributes.current;
  evaluators_.set_current_normal(glm::dvec3(c.normal));
  evaluators_.set_current_color(glm::dvec4(c.color));
  evaluators_.set_current_texcoord(glm::dvec4(c.texcoord));
  return evaluators_;
}

void Context::emit_evaluated(const geometry::EvaluatedVertex& v) {
  if (!inside_begin_) return;
  const CurrentState& c = attributes.current;
  const glm::dvec3 position = glm::dvec3(v.position) / v.position.w;
  append_vertex(glm::vec3(position), glm::vec3(v.normal), v.has_color ? glm::vec4(v.color) : c.color,
                v.has_texcoord ? glm::vec2(v.texcoord) : glm::vec2(c.texcoord));
}

}  // namespace glint::gl
