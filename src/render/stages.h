#pragma once
// The stages of render::draw and the records they hand on. Like Mesa's
// swrast, each stage has a file of its own, and what the draw state implies
// is derived once per draw (DrawPlan, as swrast's _RasterMask and
// choose_triangle) instead of tested again in the loops:
//
//   draw_plan.cpp        the plan: which stages, paths and span kernels run
//   vertex_stage.cpp     1. vertex: transform, lighting, texture matrix, outcodes and
//                        window positions (vertex_kernels.cpp: its SIMD form)
//   primitive_stage.cpp  2. primitive assembly (assembly.h) and clipping (clipping.h):
//                        facing, culling, flat colours, polygon modes, in parallel
//                        chunks (triangle_filter.cpp: a SIMD pre-pass over GL_TRIANGLES)
//   setup.h              3. set-up and binning: edge functions, attribute planes,
//                        small triangles shaded into fragments, bins per tile
//   raster_stage.cpp     4. rasterization, tile by tile: triangles, lines and points,
//                        their colour and texture (span_kernels.cpp: SIMD runs of pixels)
//   fragment_ops.h       5. per-fragment operations in GL's order: fog, the alpha,
//                        stencil and depth tests, blending or the logic op, the mask
//   pipeline.cpp         draw(): the stages in order
//
// What a stage calls per vertex, triangle or pixel is inline in these
// headers or local to the stage's file, so that its loops compile as one.

#include <algorithm>
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <glint/core/memory.h>
#include <glint/render/framebuffer.h>
#include <glint/render/pipeline.h>
#include <glint/render/state.h>

#include "span_kernels.h"
#include "vertex_kernels.h"

namespace glint::render::detail {

// Per-vertex results of transform and lighting.
struct ShadedVertex {
  glm::vec4 clip;
  glm::vec3 eye;
  glm::vec3 normal;
  glm::vec4 front;  // colour for front faces (lit, or the unlit colour)
  glm::vec4 back;   // colour for back faces under two-sided lighting
  glm::vec4 color;  // the vertex's own (unlit) colour, for per-pixel colour material
  // GL_SEPARATE_SPECULAR_COLOR's secondary colours, front and back (only where plan.secondary).
  glm::vec3 front_secondary{0.0f}, back_secondary{0.0f};
  float fog = 0;  // the fog coordinate (only where the draw has fog)
  // Each texture unit's (s, t, r, q) after generation and the texture
  // matrix (only the units in use are set; q is divided at each fragment).
  std::array<glm::vec4, max_texture_units> tex;
};

// A vertex after clipping, in window coordinates: pos = (x, y, z, 1 / w_clip).
struct WindowVertex {
  glm::vec4 pos;
  glm::vec4 front, back, color;
  glm::vec3 eye, normal;
  glm::vec3 front_secondary{0.0f}, back_secondary{0.0f};
  float fog = 0;
  std::array<glm::vec4, max_texture_units> tex;
};

enum class Kind : std::uint8_t { point, line };  // triangles have their own TriangleSetup

struct ScreenPrimitive {
  Kind kind;
  bool back_facing = false;
  bool flat = false;
  glm::vec4 flat_front{0}, flat_back{0};
  glm::vec3 flat_front_secondary{0}, flat_back_secondary{0};
  std::array<WindowVertex, 3> v;
};

inline glm::vec3 safe_normalize(const glm::vec3& n) {
  const float length = glm::length(n);
  return length > 0 ? n / length : n;
}

// The eye-space normal lighting and texture generation use: `transformed`
// (the normal matrix times the normal) renormalised or scaled as the draw says.
inline glm::vec3 eye_normal(const DrawState& state, const glm::vec3& transformed) {
  return state.normalize_normals ? safe_normalize(transformed) : transformed * state.normal_scale;
}

// The viewport mapping: window x = (ndc x + 1) half_width + x, likewise y;
// window z = ndc z depth_scale + depth_offset (glDepthRange).
struct Viewing {
  float x, y, half_width, half_height, depth_scale, depth_offset;
};

// The planes a draw clips against: the view volume's six (plane_distance
// in clipping.h), then up to eight user clip planes, which Mesa also clips
// in clip space (the eye-space plane times the inverse projection).
constexpr int frustum_planes = 6;
constexpr int max_user_clip_planes = 8;
struct ClipPlanes {
  int count = frustum_planes;
  std::array<glm::vec4, max_user_clip_planes> user{};
};
// A triangle clipped by every plane has at most this many corners.
constexpr int max_clipped_corners = 3 + frustum_planes + max_user_clip_planes;

// A triangle ready to rasterize: fixed-point edge functions, and planes
// (Plane, span_kernels.h) giving window z, q = 1/w and each attribute times
// q at the centre of each pixel, so that attributes interpolate
// perspective-correctly as plane / q.

constexpr int subpixel_bits = 8;
constexpr std::int64_t subpixel_one = std::int64_t{1} << subpixel_bits;

// Kept small (96 bytes): a draw of millions of small triangles streams
// them through memory twice, once written by set-up, once read by the tiles.
struct TriangleSetup {
  // E_k(X, Y) = ea X + eb Y + ec at fixed-point pixel centres; a pixel is
  // inside edge k when E_k >= 0 (the fill rule's bias is folded into ec).
  // Set-up only gets here for triangles whose box meets the framebuffer, so
  // their vertices (clipped to the viewport, at most 16384 x 8 samples wide)
  // lie within 2^18 pixels of it and the coefficients fit 32 bits.
  std::int32_t ea[3], eb[3];
  std::int64_t ec[3];
  int x0, y0, x1, y1;  // inclusive pixel bounds, inside the framebuffer
  Plane z, q;
  std::uint32_t first_attribute;  // index into the draw's attribute planes
  bool back_facing;
};
static_assert(sizeof(TriangleSetup) == 96);

// A texture unit in use, as the stages read it: the units in use are
// combined in unit order, each with the previous one's result.
struct TextureStage {
  int unit = 0;
  const Texture* texture = nullptr;
  const TextureEnv* env = nullptr;
  int plane = 0;            // the first of its planes in the layout: s, t, then r (coordinates 3), then q
  int coordinates = 2;      // s and t, or s, t and r (3D textures, cube maps, depth comparisons)
  bool projective = false;  // q is not 1 everywhere: s, t and r are divided by it at each fragment
  bool generated = false;   // glTexGen makes some coordinate
  bool matrix = false;      // a texture matrix other than the identity
};

// What each triangle interpolates, fixed for a whole draw call.
struct AttributeLayout {
  int flat = -1;          // 2 planes: the flat colour's RGBA in their first 4 floats
  int color = -1;         // 4 planes: the colour to interpolate (lit or unlit)
  int eye = -1;           // 3 planes: eye-space position (Phong)
  int normal = -1;        // 3 planes: eye-space normal (Phong)
  int vertex_color = -1;  // 4 planes: vertex colour for per-pixel colour material
  int fog = -1;           // 1 plane: the fog coordinate
  // 3 planes: the secondary colour's RGB (GL_SEPARATE_SPECULAR_COLOR); flat
  // shaded, the provoking vertex's in their f0, not divided by q.
  int secondary = -1;
  // The texture units in use, in unit order, each with its planes.
  std::array<TextureStage, max_texture_units> textures{};
  int texture_count = 0;
  // Some unit's GL_COMBINE reads another unit's texel (the crossbar): every
  // unit in use samples before the first combines.
  bool crossbar = false;
  int count = 0;
};

// Per-pixel Phong shading by the SIMD span kernel, for draws it covers:
// directional lights without spotlights, no colour material, texture or
// blending. The material is folded into each light's terms once per draw.
struct PhongSide {
  std::vector<PhongLight> lights;
  float base[3] = {0, 0, 0};
  std::uint8_t alpha = 255;
  float shininess = 0;
};

struct PhongTerms {
  bool enabled = false;
  bool local_viewer = false, reflection = false, two_sided = false;
  PhongSide front, back;
};

static_assert(subpixel_one == 256, "detail::to_fixed works in 1/256 pixels");

// A pixel of a small triangle resolved at set-up: its window depth and
// packed colour, waiting for the depth test in its tile.
struct Fragment {
  std::int32_t x, y;
  float depth;
  std::uint32_t color;
};

// A triangle the filter set up (edges under 16 pixels each way) for a draw
// whose triangles take the smooth kernel, which draws every such triangle
// with the block kernel (raster_stage.cpp): all it needs in one record of
// 108 bytes, where a TriangleSetup and its colour planes are 144 in two
// arrays. Its edge functions are kept at the centre of its box's first pixel
// in 32 bits (within the box they stay below 2^27), their coefficients (the
// edges' extents in 1/256 pixels, under 16 pixels) in 16.
struct SmallSetup {
  std::int32_t edge[3];      // E_k at the centre of pixel (x0, y0)
  std::int16_t ea[3], eb[3];  // E_k's change per 1/256 pixel right and up
  std::int32_t x0, y0;
  std::uint8_t width, height;  // the box (inside the framebuffer), in pixels
  Plane z, q;
  Plane color[4];  // the colour's channels times q
};
static_assert(sizeof(SmallSetup) == 108);

// The primitives of one chunk of a draw call, in submission order, and
// which tiles each touches. Chunks are set up in parallel; a tile draws the
// chunks in order, so the result is the same as one chunk of everything.
// Each on its own cache lines: threads filling neighbouring chunks would
// otherwise write the same line at every push_back.
struct alignas(64) ScreenWork {
  std::vector<TriangleSetup> triangles;
  std::vector<Fragment> fragments;      // pixels of small triangles shaded at set-up
  std::vector<SmallSetup> small;        // triangles the filter set up, for the smooth kernel
  std::vector<float> planes;            // AttributeLayout::count Plane triples per triangle
  std::vector<ScreenPrimitive> linear;  // lines and points
  std::vector<std::vector<std::uint32_t>> bins;
  int tiles_x = 0, tiles_y = 0;
  // The rows of tiles binned here (bit r: row r; rows from 31 on are bit
  // 31): all of them for a chunk, a region's for a region (RegionSplit).
  // A primitive that meets none of them is neither stored nor binned.
  std::uint32_t row_mask = ~0u;
};

constexpr int tile_size = 128;

// Whether tile row `ty`, or any of rows ty0 to ty1, is one of `row_mask`'s.
inline bool in_rows(std::uint32_t row_mask, int ty) { return (row_mask >> std::min(ty, 31) & 1) != 0; }
inline bool meets_rows(std::uint32_t row_mask, int ty0, int ty1) {
  const int first = std::min(ty0, 31), last = std::min(ty1, 31);
  return first <= last && (row_mask & (~0u >> (31 - last)) & (~0u << first)) != 0;
}
constexpr std::uint32_t linear_flag = 0x80000000u;
constexpr std::uint32_t fragment_flag = 0x40000000u;
constexpr std::uint32_t small_flag = 0x20000000u;

// The first and last pixels whose centres (i + 1/2) lie in [p, ...] and [..., p].
inline int first_pixel(std::int64_t p) { return int((p - subpixel_one / 2 + subpixel_one - 1) >> subpixel_bits); }
inline int last_pixel(std::int64_t p) { return int((p - subpixel_one / 2) >> subpixel_bits); }

// Window x and y in 1/256 pixels (to_fixed), kept per vertex so that the
// triangles sharing it do not convert it again. Only vertices inside the
// clip volume have one: those lie in the viewport (at most 2^18 pixels
// wide), so 32 bits hold it.
struct FixedPosition {
  std::int32_t x, y;
};

// What set-up reads of a vertex, in one cache line: a fine mesh's triangles
// reach their vertices in scattered order, so each separate array read
// per corner would cost a cache miss of its own.
struct alignas(64) ScreenVertex {
  glm::vec4 pos;          // window (x, y, z, 1 / w); only for vertices inside the clip volume
  FixedPosition fixed;    // pos.x and pos.y in fixed point (likewise)
  glm::vec4 color;        // the colour interpolated on either face (unless lighting is two-sided)
  std::uint32_t outcode;  // the clip planes the vertex is outside (bit per plane)
};
static_assert(sizeof(ScreenVertex) == 64, "the triangle filter reads 16 words per vertex");

// Makes room for n elements without keeping the old contents, asking for
// transparent huge pages where the system offers them: the first frame of a
// big draw otherwise takes one page fault per 4 KiB it touches.
template <class T>
void reserve_fresh(std::vector<T>& v, std::size_t n) {
  if (v.capacity() >= n) return;
  v = std::vector<T>();
  v.reserve(n);
  advise_huge_pages(v.data(), n * sizeof(T));
}

// Draws of fewer triangles never run by regions (DrawPlan::regions_pay).
inline constexpr std::size_t region_min_triangles = 16384;

// What a draw's state implies for each stage, derived once per draw call
// (plan_draw) so that the stages read decisions instead of state.
struct DrawPlan {
  Viewing view{};                        // the viewport in framebuffer pixels, and the depth range
  ClipPlanes clip;                       // the view volume and the user clip planes
  float line_width = 1, point_size = 1;  // in framebuffer pixels
  int tiles_x = 0, tiles_y = 0;          // tiles of tile_size pixels over the framebuffer

  // 1. Vertex stage.
  bool lit = false;
  bool per_vertex_colors = true;  // colours at the vertices (all but lit Phong shading)
  bool two_sided = false;         // two-sided lighting: a back colour per vertex
  // Filled Gouraud triangles without texture or two-sided lighting read
  // nothing of a vertex but its ScreenVertex, except where clipping makes
  // new vertices: then the vertex stage keeps only that (64 bytes, not 160
  // per vertex) and clipping shades its corners again.
  bool screen_only = false;
  bool directional = false;  // DirectionalLighting lights the vertices
  // GL_SEPARATE_SPECULAR_COLOR with per-vertex lighting: each vertex has a
  // secondary colour, which only the general paths carry (the fast ones are
  // planned out, so that it costs them nothing when off).
  bool secondary = false;
  bool simd_vertices = false;  // the SIMD vertex stage (vertex_kernels.h) does it all

  // 2. Primitive assembly and clipping.
  bool flat = false;       // one colour per primitive
  bool fill_only = false;  // both faces filled (no glPolygonMode lines or points)
  // Filled triangles are first filtered in SIMD (triangle_filter.h), which
  // reads the vertex records as 32-bit words and their indices as below 2^27.
  // It pays where triangles are small: only for draws of at least one
  // triangle per 8 pixels (any draw gives the same picture either way).
  bool filter_triangles = false;
  // It also shades the small Gouraud triangles add_triangle would shade at
  // set-up where every vertex has one colour for both faces and nothing is culled.
  bool filter_shades = false;
  // Whether, on several threads, stages 2 to 5 may run by regions
  // (RegionSplit, region_count): a filled draw of at least
  // region_min_triangles triangles of 4 pixels of the framebuffer or more
  // each, on at most 32 rows of tiles. Set-up then writes a record for most
  // triangles, and moving those between cores costs more than every
  // region's pass over them; in denser meshes most triangles cover no pixel
  // centre and leave no record, and the repeated pass costs more (a
  // 1.1M-triangle model 4 % and a 2M-triangle terrain 14 % slower at 1920 x
  // 1080 by regions, measured).
  bool regions_pay = false;

  // 3. Set-up and binning: small triangles of the plain flat and Gouraud
  // cases are shaded at set-up (see add_triangle).
  bool shade_small = false;
  AttributeLayout layout;

  // 4. Rasterization: the stipples (their fragments are tested one by one,
  // so a stippled draw takes the general kernel), and the kernel that fills
  // a triangle's runs of pixels.
  bool line_stipple = false;
  bool polygon_stipple = false;
  enum class TriangleKernel : std::uint8_t {
    flat,     // depth test and one packed colour (SIMD for long runs)
    smooth,   // depth test and the interpolated colour (SIMD for long runs)
    phong,    // the SIMD Phong span kernel, lighting every pixel (phong)
    general,  // every fragment through colour, texture and the fragment operations
  };
  TriangleKernel triangle_kernel = TriangleKernel::general;
  PhongTerms phong;

  // 5. The fragment operations: with the stencil test each fragment goes
  // through them strictly in GL's order (its depth test comes after the
  // colour, because a failing fragment still changes the stencil plane);
  // otherwise the general kernel tests depth before it shades.
  bool ordered_fragments = false;
};

DrawPlan plan_draw(const Framebuffer& fb, const DrawState& state, const MeshView& mesh,
                   std::span<const geometry::PrimitiveRange> ranges);

// Whether a cancellable draw (pipeline.h) was told to stop: each stage
// looks once per batch, before a chunk or a tile, and leaves the batch out.
inline bool stopped(const std::atomic<bool>* cancel) {
  return cancel != nullptr && cancel->load(std::memory_order_relaxed);
}

// 1. What the vertex stage keeps of every vertex: the full record (none
// where plan.screen_only) and what set-up reads.
struct VertexRecords {
  std::span<const ShadedVertex> shaded;
  std::span<const ScreenVertex> screen;
};

class VertexShader;

VertexRecords run_vertex_stage(const DrawPlan& plan, const DrawState& state, const MeshView& mesh,
                               const VertexShader& shader, unsigned threads, const std::atomic<bool>* cancel);

// A draw whose stages 2 to 5 run by regions of the framebuffer instead:
// tile row r is region r % count's, and each region's primitives are set up
// and then rasterized by one thread (every region goes through all of the
// draw's primitives, in submission order, and keeps those that meet its
// rows). A fine mesh's set-up records, written by one core and read by
// another when chunks and tiles go to any thread, cost more in the moving
// (the lit sphere's two-thread frame went from 9.4 to 8.0 ms by regions)
// than setting up twice the few triangles that straddle two regions' rows.
struct RegionSplit {
  unsigned count = 0;  // 0: chunks, then tiles, each on any thread
  // Rasterizes a region's work (run_raster_rows), on the thread that set it up.
  std::function<void(const ScreenWork&)> rasterize;
};

// The regions a draw on `threads` threads (0: all cores) is split into: as
// many as the threads, for a draw that plan.regions_pay on at least two
// threads, where the framebuffer has at least two rows of tiles for each;
// else 0.
unsigned region_count(const DrawPlan& plan, unsigned threads);

// 2 and 3. Primitive assembly, clipping, set-up and binning of `ranges`, in
// chunks set up in parallel: the primitives of every chunk, in submission
// order. With regions.count, by region instead, each region rasterized as
// soon as it is set up; nothing is returned then.
std::span<const ScreenWork> run_primitive_stage(const DrawPlan& plan, const DrawState& state, const MeshView& mesh,
                                                std::span<const geometry::PrimitiveRange> ranges,
                                                const VertexShader& shader, const VertexRecords& vertices,
                                                const Framebuffer& fb, unsigned threads,
                                                const std::atomic<bool>* cancel, const RegionSplit& regions = {});

// 4 and 5. Rasterization and the fragment operations, tiles in parallel,
// each drawing the chunks' primitives in submission order (and first the
// clear of clear_first).
void run_raster_stage(const DrawPlan& plan, const DrawState& state, std::span<const ScreenWork> work, Framebuffer& fb,
                      unsigned threads, const std::atomic<bool>* cancel);
// The same for one region's work, its tiles (those of work.row_mask's rows)
// on the calling thread.
void run_raster_rows(const DrawPlan& plan, const DrawState& state, const ScreenWork& work, Framebuffer& fb,
                     const std::atomic<bool>* cancel);

}  // namespace glint::render::detail
