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
#include <glint/gl/context.h>
#include <glint/geometry/mesh.h>
#include <glint/render/framebuffer.h>
#include <glint/render/pipeline.h>
#include <glint/render/state.h>
#include <glint/render/texture.h>

#include "gl_multisample.h"

namespace glint::gl {

inline constexpr int max_lights = 8;
inline constexpr int modelview_stack_depth = 32;  // Mesa's limits
inline constexpr int projection_stack_depth = 32;
inline constexpr int texture_stack_depth = 10;
inline constexpr int attrib_stack_depth = 16;
inline constexpr int max_list_nesting = 64;
inline constexpr int max_clip_planes = 8;  // Mesa's GL_MAX_CLIP_PLANES
inline constexpr int max_texture_size = 16384;  // llvmpipe's (LP_MAX_TEXTURE_2D_LEVELS 15)
inline constexpr int max_texture_levels = 15;
inline constexpr int max_3d_texture_size = 2048;  // llvmpipe's (LP_MAX_TEXTURE_3D_LEVELS 12)
inline constexpr int max_3d_texture_levels = 12;
inline constexpr int max_texture_units = render::max_texture_units;
// Pending vertices above this are drawn at the next glEnd, bounding the batch's memory.
inline constexpr std::size_t flush_vertex_threshold = std::size_t{1} << 20;

// GL's face and colour-material enums as the render layer names them.
render::Face to_face(GLenum face);
render::ColorMaterialMode to_color_material(GLenum mode);

struct CurrentState {  // GL_CURRENT_BIT
  glm::vec4 color{1, 1, 1, 1};
  glm::vec3 normal{0, 0, 1};
  std::array<glm::vec4, max_texture_units> texcoord = [] {  // each unit's (glMultiTexCoord)
    std::array<glm::vec4, max_texture_units> units;
    units.fill(glm::vec4(0, 0, 0, 1));
    return units;
  }();
  // The current raster state (glRasterPos, glWindowPos): window x, y, z
  // and the clip w; the colour lit as a vertex would be; each unit's texture
  // coordinates through its texture matrix (GL_CURRENT_RASTER_TEXTURE_COORDS
  // reads the active unit's); the eye distance, for fog.
  glm::vec4 raster_position{0, 0, 0, 1};
  glm::vec4 raster_color{1, 1, 1, 1};
  std::array<glm::vec4, max_texture_units> raster_texcoords = [] {
    std::array<glm::vec4, max_texture_units> units;
    units.fill(glm::vec4(0, 0, 0, 1));
    return units;
  }();
  float raster_distance = 0;
  bool raster_valid = true;
  float fog_coord = 0;  // glFogCoordEXT
  bool edge_flag = true;  // glEdgeFlag
  float index = 1;        // glIndex (kept, as an RGBA visual keeps it, without effect)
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
  // Whether the tracked material properties hold the current colour. A Mesa
  // quirk reproduced on purpose: glEnable(GL_COLOR_MATERIAL) leaves the
  // material as glMaterial set it, and only the next glColor (or a colour
  // array) reaches it; until then draws are lit with the material's own values.
  bool material_holds_color = true;
};

struct PolygonState {         // GL_POLYGON_BIT
  bool cull = false;          // GL_CULL_FACE
  bool offset_fill = false;   // GL_POLYGON_OFFSET_FILL
  bool offset_line = false;   // GL_POLYGON_OFFSET_LINE
  bool offset_point = false;  // GL_POLYGON_OFFSET_POINT
  bool stipple = false;       // GL_POLYGON_STIPPLE
  bool smooth = false;        // GL_POLYGON_SMOOTH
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
  bool logic_op = false;  // GL_COLOR_LOGIC_OP
  GLenum logic_op_mode = GL_COPY;
};

struct FogState {       // GL_FOG_BIT
  bool enabled = false;  // GL_FOG
  GLenum mode = GL_EXP;
  double density = 1, start = 0, end = 1;
  glm::vec4 color{0, 0, 0, 0};  // clamped to [0, 1]
  GLenum coordinate_source = GL_FRAGMENT_DEPTH_EXT;  // GL_FOG_COORDINATE_SOURCE_EXT
};

struct StencilState {  // GL_STENCIL_BUFFER_BIT
  bool test = false;   // GL_STENCIL_TEST
  GLenum func = GL_ALWAYS;
  GLint reference = 0;  // as given; drawing and glGet clamp it to the buffer's bits
  GLuint value_mask = ~0u;
  GLenum fail = GL_KEEP, depth_fail = GL_KEEP, depth_pass = GL_KEEP;
  GLuint write_mask = ~0u;
  GLint clear = 0;
};

struct AccumState {  // GL_ACCUM_BUFFER_BIT
  glm::vec4 clear{0, 0, 0, 0};  // clamped to [-1, 1]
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
  std::array<bool, max_clip_planes> clip_enabled{};       // GL_CLIP_PLANE0 ..
  std::array<glm::dvec4, max_clip_planes> clip_planes{};  // glClipPlane, in eye coordinates
};

struct MultisampleState {  // GL_MULTISAMPLE_BIT; the enables also in GL_ENABLE_BIT
  // Each has no effect without multisample buffers, and the last three none with GL_MULTISAMPLE off.
  bool enabled = true;             // GL_MULTISAMPLE
  bool alpha_to_coverage = false;  // GL_SAMPLE_ALPHA_TO_COVERAGE
  bool alpha_to_one = false;       // GL_SAMPLE_ALPHA_TO_ONE
  bool coverage = false;           // GL_SAMPLE_COVERAGE
  double coverage_value = 1;       // glSampleCoverage, clamped to [0, 1]
  bool coverage_invert = false;
};

struct LineState {       // GL_LINE_BIT, with Attributes::line_width
  bool smooth = false;   // GL_LINE_SMOOTH
  bool stipple = false;  // GL_LINE_STIPPLE
  GLint stipple_factor = 1;
  GLushort stipple_pattern = 0xffff;
};

// glPolygonStipple's 32 x 32 pattern (GL_POLYGON_STIPPLE_BIT): row 0 is the
// bottom one, each row's leftmost pixel its most significant bit.
using PolygonStipple = std::array<std::uint32_t, 32>;
inline constexpr PolygonStipple solid_stipple = [] {
  PolygonStipple rows{};
  rows.fill(0xffffffffu);
  return rows;
}();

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

// The texture targets, in the order GL prefers an enabled one (cube map,
// 3D, 2D, 1D: Mesa's _mesa_update_texture_state).
enum class TextureTargetIndex { one_d, two_d, three_d, cube_map };
inline constexpr int texture_target_count = 4;
// The index of GL_TEXTURE_1D .. GL_TEXTURE_CUBE_MAP, or nothing for another enum.
std::optional<TextureTargetIndex> texture_target_index(GLenum target);

struct TextureUnitState {  // one unit of GL_TEXTURE_BIT
  std::array<bool, texture_target_count> enabled{};  // GL_TEXTURE_1D .. GL_TEXTURE_CUBE_MAP
  std::array<GLuint, texture_target_count> bound{};  // glBindTexture's names
  GLenum env_mode = GL_MODULATE;
  glm::vec4 env_color{0, 0, 0, 0};
  CombineState combine;
  render::TexGen texgen = default_texgen();  // the enables GL_TEXTURE_GEN_S .. Q included

  [[nodiscard]] bool any_enabled() const { return enabled[0] || enabled[1] || enabled[2] || enabled[3]; }
};

struct TextureState {  // GL_TEXTURE_BIT
  std::array<TextureUnitState, max_texture_units> units;
  int active = 0;  // glActiveTexture's unit, which the other texture calls set
  TextureUnitState& unit() { return units[std::size_t(active)]; }
  [[nodiscard]] const TextureUnitState& unit() const { return units[std::size_t(active)]; }
};

// GL_PIXEL_MODE_BIT: what glPixelTransfer and glPixelZoom set. The pixel
// maps are not in any attribute group (as in Mesa), so they live in the Context.
struct PixelModeState {
  glm::vec4 scale{1, 1, 1, 1}, bias{0, 0, 0, 0};  // GL_RED_SCALE .. GL_ALPHA_BIAS
  float depth_scale = 1, depth_bias = 0;
  GLint index_shift = 0, index_offset = 0;
  bool map_color = false, map_stencil = false;
  float zoom_x = 1, zoom_y = 1;
  // Whether colours go through scale and bias or the colour maps at all.
  [[nodiscard]] bool transfers_color() const {
    return map_color || scale != glm::vec4(1) || bias != glm::vec4(0);
  }
};

// glPixelMap's ten tables, GL_PIXEL_MAP_I_TO_I .. GL_PIXEL_MAP_A_TO_A in
// GL's order; each starts as one entry of 0.
inline constexpr int pixel_map_count = 10;
inline constexpr int max_pixel_map_table = 256;  // Mesa's MAX_PIXEL_MAP_TABLE
using PixelMaps = std::array<std::vector<float>, pixel_map_count>;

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
  TextureState texture;
  EvalState eval;
  PixelModeState pixel;
  FogState fog;
  StencilState stencil;
  AccumState accum;
  GLenum fog_hint = GL_DONT_CARE;  // GL_HINT_BIT
  float line_width = 1;  // GL_LINE_BIT
  LineState line;
  float point_size = 1;       // GL_POINT_BIT
  bool point_smooth = false;  // GL_POINT_SMOOTH
  // glPointParameter (GL_POINT_BIT): the size range and distance attenuation (a, b, c) of points.
  float point_size_min = 0, point_size_max = 255, point_fade_threshold = 1;  // 255: GL_POINT_SIZE_RANGE's end
  glm::vec3 point_attenuation{1, 0, 0};
  PolygonStipple polygon_stipple = solid_stipple;
  GLuint list_base = 0;  // GL_LIST_BIT
  MultisampleState multisample;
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
  ClientArray vertex, normal, color;
  std::array<ClientArray, max_texture_units> texcoord;  // each unit's (glClientActiveTexture chooses)
  int client_active_texture = 0;
  ClientArray index;      // accepted; glint's batch carries no colour indices
  ClientArray edge_flag;  // GLboolean per vertex
};

// How client memory holds an image, one direction of glPixelStore.
struct PixelStorage {
  GLint alignment = 4, row_length = 0, skip_pixels = 0, skip_rows = 0;
  bool swap_bytes = false, lsb_first = false;
};

struct PixelStoreState {  // GL_CLIENT_PIXEL_STORE_BIT
  GLint pack_alignment = 4, unpack_alignment = 4;
  GLint unpack_row_length = 0, pack_row_length = 0;
  GLint pack_skip_pixels = 0, pack_skip_rows = 0, unpack_skip_pixels = 0, unpack_skip_rows = 0;
  bool pack_swap_bytes = false, pack_lsb_first = false, unpack_swap_bytes = false, unpack_lsb_first = false;

  [[nodiscard]] PixelStorage pack() const {
    return {pack_alignment, pack_row_length, pack_skip_pixels, pack_skip_rows, pack_swap_bytes, pack_lsb_first};
  }
  [[nodiscard]] PixelStorage unpack() const {
    return {unpack_alignment, unpack_row_length, unpack_skip_pixels, unpack_skip_rows, unpack_swap_bytes,
            unpack_lsb_first};
  }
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

// Feedback (glRenderMode(GL_FEEDBACK)): the buffer, the vertex layout
// (GL_2D .. GL_4D_COLOR_TEXTURE), and the values written so far, counted
// past the buffer's end so that glRenderMode can report an overflow.
struct FeedbackState {
  GLfloat* buffer = nullptr;
  GLsizei size = 0;
  GLenum type = GL_2D;
  GLsizei written = 0;

  void put(GLfloat value) {
    if (written < size) buffer[written] = value;
    ++written;
  }
};

// What glPushClientAttrib saved, and which groups of it.
struct SavedClientState {
  GLbitfield mask = 0;
  ClientState state;
};

// The images of one level as given (one face of a cube map), before
// completeness is checked: a 3D level's slices one above the other, and a
// depth texture's depths beside its texels.
struct RequestedLevel {
  Image8 image;
  int depth = 1;              // a 3D level's slices
  std::vector<float> depths;  // a depth texture's, rows as `image`'s
  GLint internal = 0;         // 0: no image
};

// A 1D texture is kept as a 2D one of height 1 whose t wraps to its edge,
// so that every t samples its single row (GL ignores t for 1D textures).
struct TextureObject {
  render::Texture texture;
  // The levels as given: one list, or a cube map's six (GL's face order).
  std::array<std::vector<RequestedLevel>, render::cube_faces> requested;
  GLenum target = 0;          // GL_TEXTURE_1D .. GL_TEXTURE_CUBE_MAP once first bound
  GLenum wrap_t = GL_REPEAT;  // as set (a 1D texture's sampler clamps t)
  bool generate_mipmap = false;  // GL_GENERATE_MIPMAP
  float priority = 1;            // GL_TEXTURE_PRIORITY (no effect: every texture is resident)
  GLenum compare_mode = GL_NONE, compare_func = GL_LEQUAL;  // ARB_shadow
  GLenum depth_mode = GL_LUMINANCE;                         // GL_DEPTH_TEXTURE_MODE
};

// What glTexImage of GL_PROXY_TEXTURE_1D, _2D or _3D leaves of a level: the size
// and internal format the image would have had, all zero where it would not fit.
struct ProxyLevel {
  GLsizei width = 0, height = 0, depth = 0;
  GLint internal = 0;
};

using ListCommand = std::function<void()>;

// A vertex's object position as the pending batch keeps it.
inline glm::vec3 divided_by_w(const glm::vec4& p) { return p.w == 1.0f ? glm::vec3(p) : glm::vec3(p) / p.w; }

// Consecutive glNormal and glVertex calls compiled into a display list, kept
// as one command that replays them in order (gl_lists.cpp): a mesh's strips
// are two calls a vertex, each otherwise a closure and a context lookup.
// Kept as the pending batch keeps them (a vertex's position divided by its
// w, and the normal in effect at it), so that replay copies whole arrays.
struct VertexRun {
  std::vector<glm::vec3> positions;
  // The normal of each vertex after the first glNormal of the run; the
  // `inherited` vertices before it take the current normal.
  std::vector<glm::vec3> normals;
  std::size_t inherited = 0;
  bool sets_normal = false;  // some glNormal in the run: the last one is the current normal after it
  glm::vec3 last_normal{0};
};

// A display list of nothing but glBegin/glEnd pairs of triangles, strips or
// fans around VertexRuns (glNormal between the pairs too): the batch its
// replay would append, built once by glEndList, so that glCallList draws it
// from the list's own arrays instead of copying every vertex into the
// pending batch first (gl_lists.cpp). Colours and texture coordinates are the
// current ones at the call, as replay would copy them; `commands` is the list
// as recorded, replayed where the batch cannot stand in for it.
struct ListBatch {
  std::vector<glm::vec3> positions, normals;
  std::vector<std::uint32_t> indices;
  std::vector<geometry::PrimitiveRange> ranges;
  bool sets_normal = false;  // the current normal after the list is last_normal
  glm::vec3 last_normal{0};
  std::shared_ptr<const std::vector<ListCommand>> commands;
};

// A step of a list that may become a ListBatch: glBegin (its mode), a
// VertexRun, or glEnd (neither).
struct ListStep {
  GLenum begin = 0;
  std::shared_ptr<const VertexRun> run;
};

// Fewer vertices than this go through the pending batch as replayed
// commands: a draw of their own would cost more than the copy saves, and
// many small lists called in a row draw as one batch.
inline constexpr std::size_t list_batch_min_vertices = 4096;

// The fragment-operation state (fog, stencil, logic op, depth function) of
// `a` in the render layer's terms, for a drawable with `buffers` (gl_fragment.cpp).
void apply_fragment_state(const Attributes& a, const DrawableBuffers& buffers, render::DrawState& s);
// GL_SAMPLE_ALPHA_TO_COVERAGE and _TO_ONE as a draw reads them (gl_multisample.cpp).
void apply_multisample_state(const Attributes& a, const DrawableBuffers& buffers, render::DrawState& s);

class Context {
 public:
  Context(int width, int height, const DrawableBuffers& buffers = {});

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
  void record(ListCommand command) {
    list_shape_.possible = false;
    push_command(std::move(command));
  }
  // Records glBegin or glEnd, noting them in the list's shape (ListBatch).
  void record_begin(GLenum mode);
  void record_end();
  // Records glNormal or glVertex into the list's open VertexRun (a new one after any other command).
  void record_normal(const glm::vec3& normal) {
    VertexRun& run = open_run();
    run.sets_normal = true;
    run.last_normal = normal;
  }
  void record_vertex(const glm::vec4& position) {
    VertexRun& run = open_run();
    run.positions.push_back(divided_by_w(position));
    if (run.sets_normal)
      run.normals.push_back(run.last_normal);
    else
      ++run.inherited;
  }
  void replay(const VertexRun& run);
  void new_list(GLuint list, GLenum mode);
  void end_list();
  void call_list(GLuint list);
  // Draws a ListBatch in place where its replay would append plain vertices, or replays its commands.
  void call_batch(const ListBatch& batch);
  GLuint gen_lists(GLsizei range);
  void delete_lists(GLuint list, GLsizei range);
  [[nodiscard]] bool is_list(GLuint list) const { return lists_.count(list) != 0; }
  [[nodiscard]] GLenum list_mode() const { return compiling_ != 0 ? compile_mode_ : 0; }
  [[nodiscard]] GLuint list_index() const { return compiling_; }

  // Drawing.
  void begin(GLenum mode);
  void end();
  void vertex(glm::vec4 position);  // by value, as send_vertex (entry.h)
  // Appends `mesh` as if its primitives were sent with glBegin/glEnd now;
  // missing attributes take the current values.
  // Inside glNewList it records itself unless `record_it` is false (a caller that recorded its own call).
  void emit_mesh(const geometry::Mesh& mesh, bool record_it = true);
  // Draws everything pending (before a state change, or a read).
  void flush();
  // Whether a draw reads more of the texture coordinates than the first
  // unit's s and t: another unit is enabled, or the first has a 3D texture or a cube map.
  [[nodiscard]] bool unit_coords_wanted() const;
  // Draws pending geometry only if there is some; call before any change of drawing state.
  void touch() {
    if (!pending_.ranges.empty()) flush();
  }
  // glMaterial between glBegin and glEnd: `change` applied to the lighting
  // state's materials, which the vertices from now on take and those before it do not.
  void change_vertex_material(const std::function<void(render::Material& front, render::Material& back)>& change);
  void clear(GLbitfield mask);
  // Pixel rectangles (gl_pixels.cpp). `storage` says how the client's
  // memory holds the image (the pack or unpack state, or a display list's
  // own copy); formats and types are checked by the entry points.
  void read_pixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type,
                   const PixelStorage& storage, GLvoid* pixels);
  void draw_pixels(GLsizei width, GLsizei height, GLenum format, GLenum type, const PixelStorage& storage,
                   const GLvoid* pixels);
  void copy_pixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum type);
  void bitmap(GLsizei width, GLsizei height, float xorig, float yorig, float xmove, float ymove,
              const PixelStorage& storage, const GLubyte* bits);
  PixelMaps& pixel_maps() { return pixel_maps_; }
  [[nodiscard]] const PixelMaps& pixel_maps() const { return pixel_maps_; }
  // glRasterPos: `object` through the modelview, projection, clipping and
  // lighting as a vertex; glWindowPos: window coordinates as given.
  void set_raster_position(const glm::vec4& object);
  void set_window_position(const glm::vec3& window);

  // Matrices.
  glm::mat4& matrix() { return current_stack().back(); }
  std::vector<glm::mat4>& current_stack();
  [[nodiscard]] const glm::mat4& modelview() const { return modelview_.back(); }
  [[nodiscard]] const glm::mat4& projection() const { return projection_.back(); }
  // The active unit's texture matrix, and unit u's.
  [[nodiscard]] const glm::mat4& texture_matrix() const { return texture_matrix(attributes_.texture.active); }
  [[nodiscard]] const glm::mat4& texture_matrix(int u) const { return texture_[std::size_t(u)].back(); }
  [[nodiscard]] std::size_t modelview_depth() const { return modelview_.size(); }
  [[nodiscard]] std::size_t projection_depth() const { return projection_.size(); }
  [[nodiscard]] std::size_t texture_depth() const { return texture_[std::size_t(attributes_.texture.active)].size(); }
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
  // Feedback (gl_select.cpp): in GL_FEEDBACK mode drawing writes the primitives' window-space vertices.
  FeedbackState& feedback() { return feedback_; }
  // A raster operation's token (GL_BITMAP_TOKEN, GL_DRAW_PIXEL_TOKEN,
  // GL_COPY_PIXEL_TOKEN) and the current raster position's vertex, if the raster position is valid.
  void feedback_raster_token(GLenum token);

  // Texture objects (gl_textures.cpp).
  // The object the active unit has bound to GL_TEXTURE_1D .. GL_TEXTURE_CUBE_MAP (each target
  // has its own default object, name 0), or to a cube map face's target.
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
  // The levels of GL_PROXY_TEXTURE_1D, _2D or _3D.
  std::vector<ProxyLevel>& proxy_levels(GLenum target) {
    return proxies_[target == GL_PROXY_TEXTURE_1D ? 0 : target == GL_PROXY_TEXTURE_2D ? 1 : 2];
  }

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
  // The buffers the drawable has besides colour (GLUT's display mode).
  [[nodiscard]] const DrawableBuffers& buffers() const { return buffers_; }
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
  void render_now(render::DrawState state, const render::MeshView& mesh,
                  std::span<const geometry::PrimitiveRange> ranges);
  // The samples a draw may write (glSampleCoverage's mask; all without
  // GL_SAMPLE_COVERAGE, GL_MULTISAMPLE or multisample buffers), bit s for sample s.
  [[nodiscard]] std::uint32_t sample_mask() const;
  // render_now on a multisample drawable: the draw once into each sample (gl_multisample.cpp).
  void render_samples(render::DrawState& state, const render::MeshView& mesh,
                      std::span<const geometry::PrimitiveRange> ranges);
  // The pending batch as the renderer reads it.
  [[nodiscard]] render::MeshView pending_view() const;
  // Notes the window depths of the pending primitives' parts inside the view volume.
  void select_primitives(const render::DrawState& state, const geometry::Mesh& mesh);
  // Writes the pending primitives, clipped and in window coordinates, to the feedback buffer.
  void feedback_primitives(const render::DrawState& state, const geometry::Mesh& mesh);
  // Whether a batch goes straight to the renderer: selection, feedback and
  // attenuated points read the batch's own arrays instead.
  [[nodiscard]] bool renders_directly() const {
    return render_mode_ == GL_RENDER && attributes_.point_attenuation == glm::vec3(1, 0, 0);
  }
  // Whether append_vertex would store nothing but each vertex's position,
  // normal, colour and first texture coordinate (s, t), as most batches do.
  [[nodiscard]] bool appends_plain_vertices() const {
    const CurrentState& c = attributes_.current;
    return !units_pending_ && !edge_flags_pending_ && c.edge_flag && c.texcoord[0].z == 0 && c.texcoord[0].w == 1 &&
           !fog_coords_wanted() && !unit_coords_wanted();
  }
  // replay's vertices appended where appends_plain_vertices (inside glBegin/glEnd), as whole arrays.
  void append_run(const VertexRun& run);
  // Whether a vertex about to be appended with this colour and first-unit
  // (s, t) leaves the batch uniform (uniform_pending_), so that neither is
  // stored; otherwise the batch keeps both arrays from now on.
  bool keeps_uniform(const glm::vec4& color, const glm::vec2& texcoord);
  // Fills the colour and texture-coordinate arrays of a uniform batch, for
  // the paths that read or append them directly.
  void keep_every_color();
  // `texcoord` is the first unit's (s, t, r, q); the other units take their current coordinates.
  void append_vertex(const glm::vec3& position, const glm::vec3& normal, const glm::vec4& color,
                     const glm::vec4& texcoord);
  // Each unit's coordinates of the vertex just appended, kept where the
  // draw needs more than the first unit's s and t (see units_pending_).
  void append_unit_coords(const std::array<glm::vec4, max_texture_units>& coords);
  // Starts keeping every unit's coordinates for the pending batch: its first
  // `count` vertices had the first unit's r 0 and q 1 and the other units' current ones.
  void start_unit_coords(std::size_t count);
  // The edge flag of the vertex just appended, kept from the first false one (see edge_flags_pending_).
  void append_edge_flag(bool flag);
  void append_array_vertex(std::size_t index);
  // Draws the pending batch with glPointParameter's distance attenuation: each point at its derived size.
  void draw_attenuated();
  void split_quads_if_clipped();
  // Draws a large glDrawArrays/glDrawElements straight from the client
  // arrays when their layout is the one render::MeshView reads (tightly
  // packed floats); false (nothing drawn) when it is not. `indices` refer to
  // array elements from `lowest`, as many as the range's count.
  bool draw_in_place(geometry::Primitive type, std::size_t lowest, std::size_t highest,
                     std::span<const std::uint32_t> indices);
  // A glClear of colour and depth waits for the next draw, which clears each
  // tile as it reaches it; anything else that reads or writes the
  // framebuffer settles it first (and on a multisample drawable, resolves the samples into it).
  void settle_clear();
  // The pixels glClear and glBitmap may write: the framebuffer, or with
  // GL_SCISSOR_TEST the scissor box within it.
  [[nodiscard]] render::PixelBox drawable_box() const;
  // glColorMask as the bits of a packed RGBA8 pixel that may be written.
  [[nodiscard]] std::uint32_t color_write_mask() const;
  void hand_clear_to(render::DrawState& state);
  // The colour of a raster position at `object` (object coordinates) with
  // the eye-space `normal`: lit as Mesa's shade_rastpos lights it, or the current colour.
  [[nodiscard]] glm::vec4 raster_color_at(const glm::vec3& object, const glm::vec3& normal) const;
  // The texture coordinates glDrawPixels' and glCopyPixels' fragments are textured at.
  [[nodiscard]] glm::vec4 pixel_texcoord() const;

  Attributes attributes_;
  ClientState client_;
  unsigned threads_ = 0;
  GLenum render_mode_ = GL_RENDER;
  SelectionState selection_;
  FeedbackState feedback_;

  render::Framebuffer framebuffer_;
  // A multisample drawable's samples; framebuffer_ then holds their resolved picture.
  std::optional<SampleBuffers> samples_;
  DrawableBuffers buffers_;
  GLenum error_ = GL_NO_ERROR;
  bool inside_begin_ = false;
  bool damaged_ = false;
  geometry::Primitive begin_type_ = geometry::Primitive::points;
  geometry::Mesh pending_;
  // Each pending vertex's glFogCoord, kept only while fog takes them
  // (fog_coords_wanted): the calls that change that draw the batch first,
  // so the list is either empty or as long as the pending positions.
  std::vector<float> pending_fog_;
  [[nodiscard]] bool fog_coords_wanted() const {
    return attributes_.fog.enabled && attributes_.fog.coordinate_source == GL_FOG_COORDINATE_EXT;
  }
  // Each pending vertex's (s, t, r, q) of every unit, kept from the first
  // vertex that needs them (unit_coords_wanted(), or a first unit's r or q
  // other than 0 and 1) to the end of the batch: while units_pending_, as long as the positions.
  std::array<std::vector<glm::vec4>, max_texture_units> pending_units_;
  bool units_pending_ = false;
  // Each pending vertex's edge flag (0 or 1), kept from the first vertex
  // flagged false to the end of the batch: while edge_flags_pending_, as long as the positions.
  std::vector<std::uint8_t> pending_edge_flags_;
  bool edge_flags_pending_ = false;
  // Materials per pending vertex, kept from the first glMaterial between
  // glBegin and glEnd to the end of the batch (Mesa lights each vertex with
  // the material current at its glVertex): vertex i's are
  // pending_materials_[pending_material_of_[i]]. The list of indices is
  // filled up to the positions only where a material changes and when the
  // batch is drawn (vertices appended since take the last material).
  std::vector<render::FaceMaterials> pending_materials_;
  std::vector<std::uint32_t> pending_material_of_;
  // While true, every pending vertex has the colour uniform_color_ and the
  // first unit's (s, t) uniform_texcoord_, and pending_.colors and
  // .texcoords are empty: a lit, untextured batch (the common one) stores
  // neither per vertex, and the renderer takes them from the draw state.
  bool uniform_pending_ = true;
  glm::vec4 uniform_color_{0};
  glm::vec2 uniform_texcoord_{0};
  bool clear_pending_ = false;
  glm::vec4 pending_clear_color_{0};
  float pending_clear_depth_ = 1;
  std::vector<std::uint32_t> in_place_indices_;  // rebased or widened indices of the last in-place draw

  std::vector<glm::mat4> modelview_, projection_;
  std::array<std::vector<glm::mat4>, max_texture_units> texture_;
  std::vector<SavedAttributes> attrib_stack_;
  std::vector<SavedClientState> client_stack_;

  PixelMaps pixel_maps_;

  std::map<GLuint, std::shared_ptr<const std::vector<ListCommand>>> lists_;
  GLuint compiling_ = 0;
  GLenum compile_mode_ = GL_COMPILE;
  std::vector<ListCommand> compiled_;
  std::shared_ptr<VertexRun> open_run_;  // the last command compiled, while it is a VertexRun
  VertexRun& open_run();
  void push_command(ListCommand command) {
    open_run_.reset();
    compiled_.push_back(std::move(command));
  }
  // The list being compiled as ListSteps, while it holds nothing else.
  struct ListShape {
    bool possible = false;
    std::vector<ListStep> steps;
  } list_shape_;
  int replay_depth_ = 0;

  std::map<GLuint, TextureObject> textures_;  // name 0: the default 2D texture
  TextureObject default_1d_, default_3d_, default_cube_;
  std::array<std::vector<ProxyLevel>, 3> proxies_;  // GL_PROXY_TEXTURE_1D, _2D, _3D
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

// The texture environment of `unit`, texture unit `index`, as the render layer takes it.
render::TextureEnv texture_env(const TextureUnitState& unit, int index);

// Converts a primitive enum; false for an invalid one.
bool to_primitive(GLenum mode, geometry::Primitive& out);

}  // namespace glint::gl
