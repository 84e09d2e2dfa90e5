#pragma once
// The OpenGL 1.x state machine behind glint's GL entry points. The state is
// grouped as glPushAttrib groups it, so that glPopAttrib restores exactly the
// groups it saved. Geometry between state changes is batched into one pending
// mesh and drawn by render::draw only when the state it depends on changes,
// or when the picture is read (glFlush, glFinish, glReadPixels, a swap).

#include <GL/gl.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <glint/geometry/evaluator.h>
#include <glint/geometry/mesh.h>
#include <glint/render/framebuffer.h>
#include <glint/render/pipeline.h>
#include <glint/render/state.h>
#include <glint/render/texture.h>

namespace glint::gl {

inline constexpr int max_lights = 8;
inline constexpr int modelview_stack_depth = 32;  // Mesa's limits
inline constexpr int projection_stack_depth = 32;
inline constexpr int texture_stack_depth = 10;
inline constexpr int attrib_stack_depth = 16;
inline constexpr int max_list_nesting = 64;
inline constexpr int max_texture_size = 16384;  // llvmpipe's (LP_MAX_TEXTURE_2D_LEVELS 15)
inline constexpr int max_texture_levels = 15;
// Pending vertices above this are drawn at the next glEnd, bounding the batch's memory.
inline constexpr std::size_t flush_vertex_threshold = std::size_t{1} << 20;

// GL's face and colour-material enums as the render layer names them.
render::Face to_face(GLenum face);
render::ColorMaterialMode to_color_material(GLenum mode);

struct CurrentState {  // GL_CURRENT_BIT
  glm::vec4 color{1, 1, 1, 1};
  glm::vec3 normal{0, 0, 1};
  glm::vec4 texcoord{0, 0, 0, 1};
  glm::vec4 raster_position{0, 0, 0, 1};  // window coordinates
  glm::vec4 raster_color{1, 1, 1, 1};
  bool raster_valid = true;
};

// Each glEnable flag lives in the attribute group GL assigns it (GL 1.1
// table 6.x), so that glPushAttrib and glPopAttrib copy whole groups;
// GL_ENABLE_BIT saves all of them (copy_enable_flags).

struct LightingState {                           // GL_LIGHTING_BIT
  bool enabled = false;                          // GL_LIGHTING
  std::array<bool, max_lights> light_enabled{};  // GL_LIGHT0 ..
  bool color_material = false;                   // GL_COLOR_MATERIAL
  GLenum shade_model = GL_SMOOTH;
  std::array<render::Light, max_lights> lights;
  render::LightModel model;
  render::Material front, back;
  GLenum color_material_face = GL_FRONT_AND_BACK;
  GLenum color_material_mode = GL_AMBIENT_AND_DIFFUSE;
};

struct PolygonState {        // GL_POLYGON_BIT
  bool cull = false;         // GL_CULL_FACE
  bool offset_fill = false;  // GL_POLYGON_OFFSET_FILL
  GLenum cull_face = GL_BACK;
  GLenum front_face = GL_CCW;
  GLenum mode_front = GL_FILL, mode_back = GL_FILL;
  double offset_factor = 0, offset_units = 0;  // glPolygonOffset
};

struct DepthState {   // GL_DEPTH_BUFFER_BIT
  bool test = false;  // GL_DEPTH_TEST
  GLenum func = GL_LESS;
  bool mask = true;
  double clear = 1.0;
};

struct ColorBufferState {   // GL_COLOR_BUFFER_BIT
  bool alpha_test = false;  // GL_ALPHA_TEST
  bool blend = false;       // GL_BLEND
  bool dither = true;       // GL_DITHER
  glm::vec4 clear{0, 0, 0, 0};
  glm::bvec4 write{true, true, true, true};  // glColorMask
  GLenum alpha_func = GL_ALWAYS;             // glAlphaFunc
  double alpha_reference = 0;
  GLenum blend_source = GL_ONE, blend_destination = GL_ZERO;
};

struct ViewportState {  // GL_VIEWPORT_BIT
  render::Viewport viewport;
  double depth_near = 0, depth_far = 1;
};

struct ScissorState {    // GL_SCISSOR_BIT
  bool test = false;     // GL_SCISSOR_TEST
  render::Viewport box;  // window coordinates: the window's size at first
};

struct TransformState {         // GL_TRANSFORM_BIT
  bool normalize = false;       // GL_NORMALIZE
  bool rescale_normal = false;  // GL_RESCALE_NORMAL
  GLenum matrix_mode = GL_MODELVIEW;
};

// glTexGen's defaults: every mode GL_EYE_LINEAR; s's planes (1, 0, 0, 0),
// t's (0, 1, 0, 0), r's and q's zero.
render::TexGen default_texgen();

// GL_COMBINE's settings as given (glGetTexEnv returns them).
struct CombineState {
  GLenum rgb = GL_MODULATE, alpha = GL_MODULATE;
  std::array<GLenum, 3> source_rgb{GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT};
  std::array<GLenum, 3> source_alpha{GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT};
  std::array<GLenum, 3> operand_rgb{GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA};
  std::array<GLenum, 3> operand_alpha{GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA};
  float rgb_scale = 1, alpha_scale = 1;
};

struct TextureUnitState {   // GL_TEXTURE_BIT
  bool enabled_1d = false;  // GL_TEXTURE_1D
  bool enabled_2d = false;  // GL_TEXTURE_2D
  GLuint bound_1d = 0;
  GLuint bound_2d = 0;
  GLenum env_mode = GL_MODULATE;
  glm::vec4 env_color{0, 0, 0, 0};
  CombineState combine;
  render::TexGen texgen = default_texgen();  // the enables GL_TEXTURE_GEN_S .. Q included
};

struct EvalState {                                      // GL_EVAL_BIT
  std::array<bool, geometry::map_target_count> map1{};  // GL_MAP1_*
  std::array<bool, geometry::map_target_count> map2{};  // GL_MAP2_*
  bool auto_normal = false;                             // GL_AUTO_NORMAL
};

struct Attributes {
  CurrentState current;
  LightingState lighting;
  PolygonState polygon;
  DepthState depth;
  ColorBufferState color;
  ViewportState viewport;
  ScissorState scissor;
  TransformState transform;
  TextureUnitState texture;
  EvalState eval;
  float line_width = 1;  // GL_LINE_BIT
  float point_size = 1;  // GL_POINT_BIT
  GLuint list_base = 0;  // GL_LIST_BIT
};

// GL_ENABLE_BIT: copies every enable flag of `from`, whichever group holds it, into `to`.
void copy_enable_flags(const Attributes& from, Attributes& to);

struct SavedAttributes {
  GLbitfield mask;
  Attributes attributes;
};

struct ClientArray {
  bool enabled = false;
  GLint size = 4;
  GLenum type = GL_FLOAT;
  GLsizei stride = 0;
  const GLvoid* pointer = nullptr;
};

struct VertexArrayState {  // GL_CLIENT_VERTEX_ARRAY_BIT
  ClientArray vertex, normal, color, texcoord;
};

struct PixelStoreState {  // GL_CLIENT_PIXEL_STORE_BIT
  GLint pack_alignment = 4, unpack_alignment = 4;
  GLint unpack_row_length = 0, pack_row_length = 0;
};

// The client state, as glPushClientAttrib groups it.
struct ClientState : VertexArrayState, PixelStoreState {};

// Selection (glRenderMode(GL_SELECT)): the name stack and the hit being gathered.
inline constexpr int name_stack_depth = 64;  // Mesa's GL_MAX_NAME_STACK_DEPTH
struct SelectionState {
  GLuint* buffer = nullptr;
  GLsizei size = 0;
  GLsizei written = 0;  // entries of the buffer used
  GLint hits = 0;
  bool overflow = false;
  std::vector<GLuint> names;
  bool hit = false;  // a primitive reached the view volume since the last record
  double min_z = 1, max_z = 0;

  // A part of a primitive inside the view volume, at window depth z.
  void note_hit(double z) {
    hit = true;
    min_z = std::min(min_z, z);
    max_z = std::max(max_z, z);
  }
};

// What glPushClientAttrib saved, and which groups of it.
struct SavedClientState {
  GLbitfield mask = 0;
  ClientState state;
};

// A 1D texture is kept as a 2D one of height 1 whose t wraps to its edge,
// so that every t samples its single row (GL ignores t for 1D textures).
struct TextureObject {
  render::Texture texture;
  std::vector<Image8> requested;        // levels as given, before completeness is checked
  std::vector<GLint> internal_formats;  // each requested level's, for glTexSubImage2D
  GLenum target = 0;                    // GL_TEXTURE_1D or GL_TEXTURE_2D once first bound
  GLenum wrap_t = GL_REPEAT;            // as set (a 1D texture's sampler clamps t)
  bool generate_mipmap = false;         // GL_GENERATE_MIPMAP
  float priority = 1;                   // GL_TEXTURE_PRIORITY (no effect: every texture is resident)
};

// What glTexImage of GL_PROXY_TEXTURE_1D or _2D leaves of a level: the size
// and internal format the image would have had, all zero where it would not fit.
struct ProxyLevel {
  GLsizei width = 0, height = 0;
  GLint internal = 0;
};

using ListCommand = std::function<void()>;

class Context {
 public:
  Context(int width, int height);

  // The state glPushAttrib groups, and the client state (glPushClientAttrib's).
  // Callers that change what drawing depends on call touch() first.
  Attributes& attributes() { return attributes_; }
  [[nodiscard]] const Attributes& attributes() const { return attributes_; }
  ClientState& client() { return client_; }
  [[nodiscard]] const ClientState& client() const { return client_; }
  void set_threads(unsigned threads) { threads_ = threads; }

  // Errors: the first error since the last glGetError is kept.
  void set_error(GLenum error) {
    if (error_ == GL_NO_ERROR) error_ = error;
  }
  GLenum take_error() {
    const GLenum e = error_;
    error_ = GL_NO_ERROR;
    return e;
  }
  // True (and GL_INVALID_OPERATION raised) between glBegin and glEnd, where most calls are errors.
  bool refuse_inside_begin() {
    if (!inside_begin_) return false;
    set_error(GL_INVALID_OPERATION);
    return true;
  }

  // Display lists (gl_lists.cpp). `recording()` is true while a glNewList is open and no list is being replayed.
  [[nodiscard]] bool recording() const { return compiling_ != 0 && replay_depth_ == 0; }
  // Whether a recorded call also runs now (GL_COMPILE_AND_EXECUTE, or not compiling).
  [[nodiscard]] bool executing() const { return !recording() || compile_mode_ == GL_COMPILE_AND_EXECUTE; }
  void record(ListCommand command) { compiled_.push_back(std::move(command)); }
  void new_list(GLuint list, GLenum mode);
  void end_list();
  void call_list(GLuint list);
  GLuint gen_lists(GLsizei range);
  void delete_lists(GLuint list, GLsizei range);
  [[nodiscard]] bool is_list(GLuint list) const { return lists_.count(list) != 0; }
  [[nodiscard]] GLenum list_mode() const { return compiling_ != 0 ? compile_mode_ : 0; }
  [[nodiscard]] GLuint list_index() const { return compiling_; }

  // Drawing.
  void begin(GLenum mode);
  void end();
  void vertex(const glm::vec4& position);
  // Appends `mesh` as if its primitives were sent with glBegin/glEnd now;
  // missing attributes take the current values.
  // Inside glNewList it records itself unless `record_it` is false (a caller that recorded its own call).
  void emit_mesh(const geometry::Mesh& mesh, bool record_it = true);
  // Draws everything pending (before a state change, or a read).
  void flush();
  // Draws pending geometry only if there is some; call before any change of drawing state.
  void touch() {
    if (!pending_.ranges.empty()) flush();
  }
  void clear(GLbitfield mask);
  void read_pixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type, GLvoid* pixels);
  void bitmap(GLsizei width, GLsizei height, float xorig, float yorig, float xmove, float ymove, const GLubyte* bits);
  void set_raster_position(const glm::vec4& object);

  // Matrices.
  glm::mat4& matrix() { return current_stack().back(); }
  std::vector<glm::mat4>& current_stack();
  [[nodiscard]] const glm::mat4& modelview() const { return modelview_.back(); }
  [[nodiscard]] const glm::mat4& projection() const { return projection_.back(); }
  [[nodiscard]] const glm::mat4& texture_matrix() const { return texture_.back(); }
  [[nodiscard]] std::size_t modelview_depth() const { return modelview_.size(); }
  [[nodiscard]] std::size_t projection_depth() const { return projection_.size(); }
  [[nodiscard]] std::size_t texture_depth() const { return texture_.size(); }
  void multiply(const glm::mat4& m);

  // Attribute stack.
  void push_attrib(GLbitfield mask);
  void pop_attrib();
  [[nodiscard]] int attrib_depth() const { return int(attrib_stack_.size()); }
  // glPushClientAttrib / glPopClientAttrib (not compiled into display lists: client state).
  void push_client_attrib(GLbitfield mask);
  void pop_client_attrib();
  [[nodiscard]] int client_attrib_depth() const { return int(client_stack_.size()); }

  // Selection (gl_select.cpp): in GL_SELECT mode drawing records hits instead of pixels.
  [[nodiscard]] GLenum render_mode() const { return render_mode_; }
  void set_render_mode(GLenum mode) { render_mode_ = mode; }
  SelectionState& selection() { return selection_; }
  [[nodiscard]] const SelectionState& selection() const { return selection_; }
  // Writes the hit record of the names now on the stack, if there was a hit.
  void write_hit_record();

  // Texture objects (gl_textures.cpp).
  // The object bound to GL_TEXTURE_1D or GL_TEXTURE_2D (each has its own default object, name 0).
  TextureObject* bound_texture(GLenum target);
  TextureObject& texture_object(GLuint name);
  void delete_texture(GLuint name);
  // A name glGenTextures returned or glBindTexture used, not since deleted.
  [[nodiscard]] bool texture_exists(GLuint name) const { return name != 0 && textures_.count(name) != 0; }
  // ... and bound at least once (glIsTexture).
  [[nodiscard]] bool is_texture(GLuint name) const {
    const auto it = textures_.find(name);
    return name != 0 && it != textures_.end() && it->second.target != 0;
  }
  GLuint gen_texture_name();
  // The levels of GL_PROXY_TEXTURE_1D or GL_PROXY_TEXTURE_2D.
  std::vector<ProxyLevel>& proxy_levels(GLenum target) { return proxies_[target == GL_PROXY_TEXTURE_1D ? 0 : 1]; }

  // Arrays (gl_arrays.cpp; glDrawArrays, glDrawElements outside display lists: the fast path into the batch).
  void draw_arrays(geometry::Primitive type, GLint first, GLsizei count);
  void draw_elements(geometry::Primitive type, GLsizei count, GLenum index_type, const GLvoid* indices);

  // Evaluators (gl_eval.cpp), with the enables and current values of this context applied.
  geometry::Evaluators& evaluators();
  void emit_evaluated(const geometry::EvaluatedVertex& v);

  // The drawable.
  render::Framebuffer& framebuffer() {
    settle_clear();
    return framebuffer_;
  }
  Status resize(int width, int height);
  [[nodiscard]] bool inside_begin() const { return inside_begin_; }
  // Whether anything was drawn or cleared since the last call (for single-buffered frames).
  bool take_damage() {
    const bool d = damaged_;
    damaged_ = false;
    return d;
  }

 private:
  render::DrawState draw_state() const;
  // The one way into the renderer: draws `ranges` of `mesh` with the state
  // in force (the pending batch, or client arrays in place).
  void render_now(const render::MeshView& mesh, std::span<const geometry::PrimitiveRange> ranges);
  // Notes the window depths of the pending primitives' parts inside the view volume.
  void select_primitives(const render::DrawState& state, const geometry::Mesh& mesh);
  void append_vertex(const glm::vec3& position, const glm::vec3& normal, const glm::vec4& color,
                     const glm::vec2& texcoord);
  void append_array_vertex(std::size_t index);
  // Draws a large glDrawArrays/glDrawElements straight from the client
  // arrays when their layout is the one render::MeshView reads (tightly
  // packed floats); false (nothing drawn) when it is not. `indices` refer to
  // array elements from `lowest`, as many as the range's count.
  bool draw_in_place(geometry::Primitive type, std::size_t lowest, std::size_t highest,
                     std::span<const std::uint32_t> indices);
  // What a draw tells about a draw state glint draws differently from GL.
  void warn_about(const render::DrawState& state) const;
  // A glClear of colour and depth waits for the next draw, which clears each
  // tile as it reaches it; anything else that reads or writes the
  // framebuffer settles it first.
  void settle_clear();
  // The pixels glClear and glBitmap may write: the framebuffer, or with
  // GL_SCISSOR_TEST the scissor box within it.
  [[nodiscard]] render::PixelBox drawable_box() const;
  // glColorMask as the bits of a packed RGBA8 pixel that may be written.
  [[nodiscard]] std::uint32_t color_write_mask() const;
  void hand_clear_to(render::DrawState& state);

  Attributes attributes_;
  ClientState client_;
  unsigned threads_ = 0;
  GLenum render_mode_ = GL_RENDER;
  SelectionState selection_;

  render::Framebuffer framebuffer_;
  GLenum error_ = GL_NO_ERROR;
  bool inside_begin_ = false;
  bool damaged_ = false;
  geometry::Primitive begin_type_ = geometry::Primitive::points;
  geometry::Mesh pending_;
  bool clear_pending_ = false;
  glm::vec4 pending_clear_color_{0};
  float pending_clear_depth_ = 1;
  std::vector<std::uint32_t> in_place_indices_;  // rebased or widened indices of the last in-place draw

  std::vector<glm::mat4> modelview_, projection_, texture_;
  std::vector<SavedAttributes> attrib_stack_;
  std::vector<SavedClientState> client_stack_;

  std::map<GLuint, std::shared_ptr<const std::vector<ListCommand>>> lists_;
  GLuint compiling_ = 0;
  GLenum compile_mode_ = GL_COMPILE;
  std::vector<ListCommand> compiled_;
  int replay_depth_ = 0;

  std::map<GLuint, TextureObject> textures_;  // name 0: the default 2D texture
  TextureObject default_1d_;
  std::array<std::vector<ProxyLevel>, 2> proxies_;
  GLuint next_texture_ = 1;
  geometry::Evaluators evaluators_;
};

// The current context, or nullptr before one is created.
Context* current();

// Called after glFlush and glFinish have drawn everything (set_flush_hook).
extern void (*flush_hook)();

// Decodes client pixels (format, type, unpack alignment and row length) into
// their components (`components` per pixel, rows bottom-up as given), integers
// normalised to [0, 1] or [-1, 1]; errors name a bad format or type.
Result<std::vector<float>> unpack_components(const Context& ctx, GLsizei width, GLsizei height, GLenum format,
                                             GLenum type, const GLvoid* pixels, int& components);
// The same pixels as RGBA8 with the internal format's components.
Result<Image8> unpack_image(const Context& ctx, GLsizei width, GLsizei height, GLenum format, GLenum type,
                            const GLvoid* pixels, GLint internal);

// Writes width x height RGBA values (rows bottom-up) as client pixels of
// `format` and `type` by the pack state (alignment, row length): one
// component per GL_RED .. GL_ALPHA, GL_LUMINANCE taking red; unsigned types
// round c (2^n - 1) (GL_UNSIGNED_INT replicates the nearest 8-bit value),
// signed ones c (2^(n-1) - 1). False for a format or type
// GL 1.1 does not list (nothing written). glGetTexImage's packing, kept
// apart so that glReadPixels can share it.
bool pack_image(const PixelStoreState& store, GLsizei width, GLsizei height, GLenum format, GLenum type,
                std::span<const glm::vec4> rgba, GLvoid* pixels);

// The texture environment of `unit` as the render layer takes it.
render::TextureEnv texture_env(const TextureUnitState& unit);

// Converts a primitive enum; false for an invalid one.
bool to_primitive(GLenum mode, geometry::Primitive& out);

}  // namespace glint::gl
