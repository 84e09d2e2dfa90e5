// Stage 2, primitive assembly and clipping, handing each primitive to
// stage 3, set-up and binning (setup.h): the draw's ranges are cut into
// chunks of about 16384 triangles (smaller towards the end on several
// threads), set up in parallel. A triangle goes through the SIMD filter
// (triangle_filter.h) or straight to assembly, is clipped where it crosses a
// plane, faced, culled, given its flat colour and filled (set-up) or drawn as
// its edges or vertices (glPolygonMode).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glint/core/parallel.h>
#include <glint/render/lighting.h>

#include "assembly.h"
#include "clipping.h"
#include "setup.h"
#include "stages.h"
#include "triangle_filter.h"
#include "vertex_stage.h"

namespace glint::render::detail {
namespace {

// Cuts `ranges` into pieces, grouped into chunks in submission order: chunk
// c is pieces [chunk_first[c], chunk_first[c + 1]). Chunks hold about
// chunk_triangles triangles (lines and points count one each); on several
// threads the last ones get smaller, each at most what is left over twice
// the threads and at least min_chunk_triangles, because the loop's last chunk
// is set up by one thread while the others wait for it (on the lit sphere a
// full chunk is a millisecond of such waiting).
void split_into_chunks(std::span<const geometry::PrimitiveRange> ranges, unsigned threads, std::vector<Piece>& pieces,
                       std::vector<std::size_t>& chunk_first) {
  constexpr std::size_t chunk_triangles = 16384, min_chunk_triangles = 2048;
  std::size_t left = 0;
  for (const geometry::PrimitiveRange& range : ranges)
    left += geometry::is_polygonal(range.type)
                ? std::size_t(range.count / assembly_step(range.type)) * triangles_per_step(range.type)
                : range.count;
  const unsigned team = threads == 0 ? hardware_threads() : threads;
  const auto chunk_target = [&] {
    return team <= 1 ? chunk_triangles : std::clamp(left / (2 * std::size_t(team)), min_chunk_triangles, chunk_triangles);
  };
  pieces.clear();
  chunk_first.assign(1, 0);
  std::size_t chunk_size = 0, target = chunk_target();
  const auto close_chunk = [&] {
    chunk_first.push_back(pieces.size());
    left -= std::min(left, chunk_size);
    chunk_size = 0;
    target = chunk_target();
  };
  for (std::uint32_t r = 0; r < ranges.size(); ++r) {
    const geometry::PrimitiveRange& range = ranges[r];
    if (!geometry::is_polygonal(range.type)) {
      pieces.push_back({r, 0, range.count});
      chunk_size += range.count;
    } else {
      const std::uint32_t step = assembly_step(range.type);
      const std::uint32_t per_step = triangles_per_step(range.type);
      for (std::uint32_t i = 0; i < range.count;) {
        const std::size_t room = (target - std::min(chunk_size, target - 1)) / per_step;
        const std::uint32_t end =
            std::uint32_t(std::min<std::size_t>(range.count, i + std::max<std::size_t>(room, 1) * step));
        pieces.push_back({r, i, end});
        chunk_size += std::size_t(end - i) / step * per_step;
        i = end;
        if (chunk_size >= target) close_chunk();
      }
      continue;
    }
    if (chunk_size >= target) close_chunk();
  }
  if (chunk_first.back() != pieces.size()) chunk_first.push_back(pieces.size());
}

// glPolygonOffset for a polygon drawn as lines or points, as Mesa's draw
// module offsets it (draw_pipe_offset.c, before its unfilled stage): factor
// times the larger of the window depth's slopes in x and y, from three of
// its window-space vertices, plus units times the depth resolution (the
// constant of filled polygons' offset, setup.h).
float polygon_depth_offset(const glm::vec4& v0, const glm::vec4& v1, const glm::vec4& v2, const DrawState& state) {
  const float ex = v0.x - v2.x, ey = v0.y - v2.y, ez = v0.z - v2.z;
  const float fx = v1.x - v2.x, fy = v1.y - v2.y, fz = v1.z - v2.z;
  const float det = ex * fy - ey * fx;
  if (det == 0) return 0;
  const float dzdx = std::fabs((ey * fz - ez * fy) / det), dzdy = std::fabs((ez * fx - ex * fz) / det);
  constexpr float depth_resolution = 0x1p-24f;
  return state.offset_units * depth_resolution + std::max(dzdx, dzdy) * state.offset_factor;
}

// A vertex's window depth moved by an offset, clamped to the depth range's [0, 1] as the draw module clamps it.
float offset_depth(float z, float offset) { return std::clamp(z + offset, 0.0f, 1.0f); }

// The edge functions of the triangle the filter set up at `slot`, from its snapped corners.
TriangleSetup filtered_edges(const FilterBlock& block, std::size_t s) {
  std::int64_t fx[3], fy[3];
  for (int k = 0; k < 3; ++k) {
    fx[k] = block.corner_x[k][s];
    fy[k] = block.corner_y[k][s];
  }
  TriangleSetup t;
  set_edges(t, fx, fy);
  return t;
}

// Stores and bins the triangle the filter set up at `slot` (FilterBlock::set_up).
void add_filtered_triangle(ScreenWork& work, const FilterBlock& block, int slot, bool back_facing) {
  const auto s = std::size_t(slot);
  TriangleSetup t = filtered_edges(block, s);
  t.x0 = block.box_x0[s];
  t.y0 = block.box_y0[s];
  t.x1 = block.box_x1[s];
  t.y1 = block.box_y1[s];
  t.z = {block.planes[0][s], block.planes[1][s], block.planes[2][s]};
  t.q = {block.planes[3][s], block.planes[4][s], block.planes[5][s]};
  t.back_facing = back_facing;
  const std::size_t first = work.planes.size();
  t.first_attribute = std::uint32_t(first / 3);
  work.planes.resize(first + 12);
  float* colour_planes = work.planes.data() + first;
  for (int p = 0; p < 12; ++p) colour_planes[p] = block.planes[6 + p][s];
  bin_triangle(work, t);
}

// Stores the triangle the filter set up at `slot` as a SmallSetup (for draws
// whose triangles take the smooth kernel) and bins it.
void add_small_setup(ScreenWork& work, const FilterBlock& block, int slot) {
  const auto s = std::size_t(slot);
  const TriangleSetup edges = filtered_edges(block, s);
  const int x0 = block.box_x0[s], y0 = block.box_y0[s], x1 = block.box_x1[s], y1 = block.box_y1[s];
  const auto index = std::uint32_t(work.small.size()) | small_flag;
  // Filled here and copied in: emplace_back() would value-initialise the
  // record in place first, a `rep stos` into a line no cache holds.
  SmallSetup t;
  const std::int64_t cx0 = std::int64_t(x0) * subpixel_one + subpixel_one / 2;
  const std::int64_t cy0 = std::int64_t(y0) * subpixel_one + subpixel_one / 2;
  for (int k = 0; k < 3; ++k) {
    t.edge[k] = std::int32_t(edges.ea[k] * cx0 + edges.eb[k] * cy0 + edges.ec[k]);
    t.ea[k] = std::int16_t(edges.ea[k]);
    t.eb[k] = std::int16_t(edges.eb[k]);
  }
  t.x0 = x0;
  t.y0 = y0;
  t.width = std::uint8_t(x1 - x0 + 1);
  t.height = std::uint8_t(y1 - y0 + 1);
  t.z = {block.planes[0][s], block.planes[1][s], block.planes[2][s]};
  t.q = {block.planes[3][s], block.planes[4][s], block.planes[5][s]};
  for (int c = 0; c < 4; ++c)
    t.color[c] = {block.planes[6 + 3 * c][s], block.planes[7 + 3 * c][s], block.planes[8 + 3 * c][s]};
  work.small.push_back(t);
  bin_box(work, x0, y0, x1, y1, index);
}

}  // namespace

static_assert(tile_size == 1 << tile_shift);

unsigned region_count(const DrawPlan& plan, unsigned threads) {
  const unsigned team = threads == 0 ? hardware_threads() : threads;
  return plan.regions_pay && team >= 2 && plan.tiles_y >= 2 * int(team) ? team : 0;
}

std::span<const ScreenWork> run_primitive_stage(const DrawPlan& plan, const DrawState& state, const MeshView& mesh,
                                                std::span<const geometry::PrimitiveRange> ranges,
                                                const VertexShader& shader, const VertexRecords& vertices,
                                                const Framebuffer& fb, unsigned threads,
                                                const std::atomic<bool>* cancel, const RegionSplit& regions) {
  const std::span<const ShadedVertex> shaded = vertices.shaded;
  const std::span<const ScreenVertex> screen = vertices.screen;
  const bool lit = plan.lit, two_sided = plan.two_sided, per_vertex_colors = plan.per_vertex_colors;
  const bool screen_only = plan.screen_only, flat = plan.flat, fill_only = plan.fill_only;
  const bool shade_small = plan.shade_small;
  // The filter's set-up triangles all take the block kernel where the draw's take the smooth one.
  const bool small_setups = plan.filter_shades && plan.triangle_kernel == DrawPlan::TriangleKernel::smooth;
  const AttributeLayout& layout = plan.layout;
  const Viewing& view = plan.view;
  const int tiles_x = plan.tiles_x, tiles_y = plan.tiles_y;
  // Smooth lines and points reach further, their quads' ramps outside the width (smooth_primitives.h).
  const float line_width = plan.line_width + (state.line_smooth ? 2.0f : 0.0f);
  const float point_size = plan.point_size + (state.point_smooth ? 2.0f : 0.0f);

  // Buffers kept per calling thread between draw calls (their capacity, not
  // their contents). References, so that worker threads use the caller's.
  thread_local std::vector<Piece> piece_buffer;
  thread_local std::vector<std::size_t> chunk_buffer;
  std::vector<Piece>& pieces = piece_buffer;
  std::vector<std::size_t>& chunk_first = chunk_buffer;
  // By regions: every region's task goes through all the pieces (one chunk's worth).
  split_into_chunks(ranges, regions.count != 0 ? 1 : threads, pieces, chunk_first);
  const std::size_t chunk_count = regions.count != 0 ? regions.count : chunk_first.size() - 1;
  thread_local std::vector<ScreenWork> work_buffer;
  std::vector<ScreenWork>& chunks = work_buffer;
  if (chunks.size() < chunk_count) chunks.resize(chunk_count);

  // The SIMD triangle filter's view of the vertex records.
  const FilterVertices filter_vertices{reinterpret_cast<const std::int32_t*>(screen.data()),
                                       int(offsetof(ScreenVertex, fixed.x) / 4),
                                       int(offsetof(ScreenVertex, fixed.y) / 4),
                                       int(offsetof(ScreenVertex, outcode) / 4),
                                       plan.filter_shades,
                                       int(offsetof(ScreenVertex, pos) / 4),
                                       int(offsetof(ScreenVertex, color) / 4)};

  // Primitive assembly, clipping, set-up and binning: chunks in parallel.
  parallel_for(chunk_count, threads, [&](std::size_t chunk) {
    if (stopped(cancel)) return;
    ScreenWork& work = chunks[chunk];
    reset_work(work, tiles_x, tiles_y);
    std::size_t first_piece = 0, end_piece = pieces.size();
    if (regions.count != 0) {
      work.row_mask = 0;
      for (int row = int(chunk); row < tiles_y; row += int(regions.count)) work.row_mask |= 1u << row;
    } else {
      first_piece = chunk_first[chunk];
      end_piece = chunk_first[chunk + 1];
    }
    // Room for the chunk's triangles as they come (clipping may add a few more).
    std::size_t expected = 0;
    for (std::size_t piece = first_piece; piece < end_piece; ++piece) {
      const Primitive type = ranges[pieces[piece].range].type;
      if (!geometry::is_polygonal(type)) continue;
      expected += (pieces[piece].end - pieces[piece].begin) / assembly_step(type) * triangles_per_step(type);
    }
    reserve_fresh(work.triangles, expected);
    reserve_fresh(work.planes, expected * std::size_t(layout.count) * 3);
    if (small_setups) reserve_fresh(work.small, expected);
    // The one colour of a flat-shaded polygon whose vertices are `corners`
    // (mesh vertex indices), the provoking vertex's being `provoking`.
    std::vector<std::uint32_t> corners;
    // The secondary colours (GL_SEPARATE_SPECULAR_COLOR) are set only where plan.secondary.
    auto light_both_sides = [&](const glm::vec3& eye, const glm::vec3& normal, const glm::vec4& color, glm::vec4& front,
                                glm::vec4& back, glm::vec3& front_secondary, glm::vec3& back_secondary) {
      Material front_material = state.front_material, back_material = state.back_material;
      if (state.color_material) {
        apply_color_material(state.color_material_face, state.color_material_mode, false, color, front_material);
        apply_color_material(state.color_material_face, state.color_material_mode, true, color, back_material);
      }
      if (plan.secondary) {
        const SeparateColors lit_front = illuminate_separate(state.lighting, front_material, eye, normal);
        const SeparateColors lit_back =
            two_sided ? illuminate_separate(state.lighting, back_material, eye, -normal) : lit_front;
        front = lit_front.primary;
        back = lit_back.primary;
        front_secondary = lit_front.secondary;
        back_secondary = lit_back.secondary;
        return;
      }
      front = illuminate(state.lighting, front_material, eye, normal);
      back = two_sided ? illuminate(state.lighting, back_material, eye, -normal) : front;
    };
    auto polygon_flat_colors = [&](std::uint32_t provoking, glm::vec4& front, glm::vec4& back,
                                   glm::vec3& front_secondary, glm::vec3& back_secondary) {
      if (state.flat_point == FlatPoint::provoking || !lit) {
        const ShadedVertex& v = shaded[provoking];
        if (per_vertex_colors) {
          front = v.front;
          back = v.back;
          front_secondary = v.front_secondary;
          back_secondary = v.back_secondary;
        } else {
          light_both_sides(v.eye, v.normal, v.color, front, back, front_secondary, back_secondary);
        }
        return;
      }
      glm::vec3 centre(0), normal(0);
      glm::vec4 color(0);
      for (std::uint32_t corner : corners) {
        centre += shaded[corner].eye;
        normal += shaded[corner].normal;
        color += shaded[corner].color;
      }
      centre /= float(corners.size());
      color /= float(corners.size());
      light_both_sides(centre, safe_normalize(normal), color, front, back, front_secondary, back_secondary);
    };
    // glLineStipple as Mesa's draw module applies it, after clipping, in
    // window coordinates (draw_pipe_stipple.c): a segment counts
    // ceil(max(|dx|, |dy|)) fragments on from the counter, and each run of
    // set pattern bits is drawn as a piece of the line.
    std::uint32_t stipple_counter = 0;
    auto add_stippled = [&](const ScreenPrimitive& line) {
      const WindowVertex& a = line.v[0];
      const WindowVertex& b = line.v[1];
      // Smooth and multisample lines count along their length (Mesa's line_rectangular), others along the major axis.
      const float dx = b.pos.x - a.pos.x, dy = b.pos.y - a.pos.y;
      const float length = state.line_smooth || state.rectangular_lines ? std::sqrt(dx * dx + dy * dy)
                                                                        : std::max(std::fabs(dx), std::fabs(dy));
      const std::uint32_t steps = std::isfinite(length) ? std::uint32_t(std::ceil(length)) : 0;
      const auto factor = std::uint32_t(state.line_stipple_factor);
      auto piece = [&](float t0, float t1) {
        ScreenPrimitive p = line;
        if (t0 > 0) p.v[0] = lerp_window(a, b, t0);
        if (t1 < 1) p.v[1] = lerp_window(a, b, t1);
        add_linear(work, fb, p, line_width);
      };
      bool drawing = false;
      float start = 0;
      for (std::uint32_t i = 0; i < steps; ++i) {
        const bool on = (state.line_stipple_pattern >> ((stipple_counter + i) / factor % 16) & 1) != 0;
        if (on == drawing) continue;
        if (drawing)
          piece(start / length, float(i) / length);
        else
          start = float(i);
        drawing = on;
      }
      if (drawing && start < length) piece(start / length, 1);
      stipple_counter += steps;
    };
    // `restart`: the segment starts a stipple over (each of GL_LINES, the
    // first of a strip or loop); a segment clipped away leaves the counter.
    // `depth_offset`: glPolygonOffset's for a polygon's edges or vertices (0: none).
    // `planes`: those to clip by, where not all of plan.clip.
    auto add_segment = [&](ShadedVertex a, ShadedVertex b, const ScreenPrimitive& style, bool restart,
                           float depth_offset = 0, const ClipPlanes* planes = nullptr) {
      if (!clip_segment(a, b, planes != nullptr ? *planes : plan.clip)) return;
      ScreenPrimitive p = style;
      p.kind = Kind::line;
      p.v[0] = to_window(a, view);
      p.v[1] = to_window(b, view);
      if (depth_offset != 0) {
        for (int k = 0; k < 2; ++k) p.v[std::size_t(k)].pos.z = offset_depth(p.v[std::size_t(k)].pos.z, depth_offset);
      }
      if (!plan.line_stipple) return add_linear(work, fb, p, line_width);
      if (restart) stipple_counter = 0;
      add_stippled(p);
    };
    auto add_point = [&](const ShadedVertex& v, const ScreenPrimitive& style, float depth_offset = 0,
                         const ClipPlanes* planes = nullptr) {
      if (outcode(planes != nullptr ? *planes : plan.clip, v.clip) != 0) return;
      ScreenPrimitive p = style;
      p.kind = Kind::point;
      p.v[0] = to_window(v, view);
      if (depth_offset != 0) p.v[0].pos.z = offset_depth(p.v[0].pos.z, depth_offset);
      add_linear(work, fb, p, point_size);
    };

    std::vector<ShadedVertex> polygon, scratch;
    thread_local FilterBlock filtered;
    Corner window[max_clipped_corners];
    glm::vec4 clipped_positions[max_clipped_corners];
    for (std::size_t piece = first_piece; piece < end_piece; ++piece) {
      // A region goes through every piece: the flag is looked at once a piece, as a chunk's once a chunk.
      if (regions.count != 0 && stopped(cancel)) break;
      const geometry::PrimitiveRange& range = ranges[pieces[piece].range];
      const std::uint32_t* idx = mesh.indices.data() + range.first;
      const std::uint32_t n = range.count;
      if (geometry::is_polygonal(range.type)) {
        // GL applies edge flags to independent triangles, quads and polygons
        // only; Mesa's draw module (its unfilled stage tests each vertex's
        // flag) to strips and fans too, and glint does as Mesa, on purpose.
        const bool edge_flagged = !mesh.edge_flags.empty();
        // Vertices a dozen triangles on are fetched while these are set up
        // (a fine mesh reaches its vertices in scattered order).
        const std::uint32_t ahead = range.type == Primitive::triangles ? 36 : 12;
        auto assemble = [&](const AssembledTriangle& t) {
          if (t.c + ahead < n) {
            __builtin_prefetch(&screen[idx[t.a + ahead]]);
            __builtin_prefetch(&screen[idx[t.b + ahead]]);
            __builtin_prefetch(&screen[idx[t.c + ahead]]);
          }
          const std::uint32_t corner[3] = {idx[t.a], idx[t.b], idx[t.c]};
          const ScreenVertex* sv[3] = {&screen[corner[0]], &screen[corner[1]], &screen[corner[2]]};
          const std::uint32_t codes[3] = {sv[0]->outcode, sv[1]->outcode, sv[2]->outcode};
          if (codes[0] & codes[1] & codes[2]) return;  // wholly outside one plane
          std::size_t count = 3;
          if ((codes[0] | codes[1] | codes[2]) == 0) {
            // Filled, a triangle whose box holds no pixel centre of the
            // framebuffer draws nothing, whichever way it faces: most of a
            // fine mesh's triangles stop here, before facing and set-up.
            if (fill_only) {
              const FixedPosition &p0 = sv[0]->fixed, &p1 = sv[1]->fixed, &p2 = sv[2]->fixed;
              const int x0 = std::max(0, first_pixel(std::min({p0.x, p1.x, p2.x})));
              const int x1 = std::min(fb.width() - 1, last_pixel(std::max({p0.x, p1.x, p2.x})));
              const int y0 = std::max(0, first_pixel(std::min({p0.y, p1.y, p2.y})));
              const int y1 = std::min(fb.height() - 1, last_pixel(std::max({p0.y, p1.y, p2.y})));
              if (x0 > x1 || y0 > y1) return;
            }
            for (int k = 0; k < 3; ++k)
              window[k] = {&sv[k]->pos, screen_only ? nullptr : &shaded[corner[k]], &sv[k]->fixed,
                           two_sided ? nullptr : &sv[k]->color};
          } else {
            polygon.resize(3);
            for (int k = 0; k < 3; ++k) {
              if (screen_only)
                shader.shade(corner[k], polygon[std::size_t(k)]);
              else
                polygon[std::size_t(k)] = shaded[corner[k]];
            }
            clip_polygon(polygon, scratch, plan.clip);
            // Each plane adds at most one vertex to a triangle.
            count = std::min<std::size_t>(polygon.size(), max_clipped_corners);
            if (count < 3) return;
            for (std::size_t k = 0; k < count; ++k) {
              clipped_positions[k] = window_position(polygon[k].clip, view);
              window[k] = {&clipped_positions[k], &polygon[k]};
            }
          }
          float area = 0;
          for (std::size_t k = 0; k < count; ++k) {
            const glm::vec4& a = *window[k].pos;
            const glm::vec4& b = *window[k + 1 == count ? 0 : k + 1].pos;
            area += a.x * b.y - b.x * a.y;
          }
          if (area == 0) return;
          const bool front_facing = (state.front_face == Winding::ccw) == (area > 0);
          if (state.cull) {
            if (state.cull_face == Face::front_and_back) return;
            if ((state.cull_face == Face::back) != front_facing) return;
          }
          glm::vec4 flat_front(0), flat_back(0);
          glm::vec3 flat_front_secondary(0), flat_back_secondary(0);
          if (flat) {
            if (t.polygon_count == 0) {
              corners.assign(corner, corner + 3);
            } else {
              corners.assign(idx + t.polygon_first, idx + t.polygon_first + t.polygon_count);
            }
            polygon_flat_colors(idx[t.provoking], flat_front, flat_back, flat_front_secondary, flat_back_secondary);
          }
          const PolygonMode mode = front_facing ? state.polygon_front : state.polygon_back;
          if (mode == PolygonMode::fill) {
            const glm::vec4& flat_color = front_facing ? flat_front : flat_back;
            const glm::vec3& flat_secondary = front_facing ? flat_front_secondary : flat_back_secondary;
            for (std::size_t k = 1; k + 1 < count; ++k)
              add_triangle(work, fb, layout, shade_small, state, window[0], window[k], window[k + 1], !front_facing,
                           flat_color, flat_secondary);
            return;
          }
          // Only lines and points carry their vertices (a ScreenPrimitive is 320 bytes).
          ScreenPrimitive p{};
          p.flat = flat;
          p.back_facing = !front_facing;
          p.flat_front = flat_front;
          p.flat_back = flat_back;
          p.flat_front_secondary = flat_front_secondary;
          p.flat_back_secondary = flat_back_secondary;
          // glPolygonMode: the polygon's own edges (not the diagonals that split
          // it into triangles) or its vertices, with the face's colours.
          const bool offset = mode == PolygonMode::line ? state.polygon_offset_line : state.polygon_offset_point;
          const float depth_offset =
              offset ? polygon_depth_offset(*window[0].pos, *window[1].pos, *window[2].pos, state) : 0.0f;
          bool first_edge = true;
          for (int k = 0; k < 3; ++k) {
            if ((t.boundary >> k & 1) == 0) continue;
            // Edge k starts at corner k (assemble_triangles' order).
            if (edge_flagged && mesh.edge_flags[corner[k]] == 0) continue;
            if (mode == PolygonMode::line)
              add_segment(shaded[corner[k]], shaded[corner[(k + 1) % 3]], p, first_edge, depth_offset);
            else
              add_point(shaded[corner[k]], p, depth_offset);
            first_edge = false;
          }
          // Mesa's clipper (draw_pipe_clip.c) gives a triangle an edge along
          // each user clip plane that cuts it, drawn whatever the edge flags
          // (along the view volume's planes it adds none): from where the
          // triangle leaves the plane's inside to where it comes back. As
          // points, the leaving point, and the coming-back point where the
          // edge it lies on is drawn.
          const std::uint32_t user_cuts = (codes[0] | codes[1] | codes[2]) >> frustum_planes;
          for (int u = 0; (user_cuts >> u) != 0; ++u) {
            if ((user_cuts >> u & 1) == 0) continue;
            const int plane = frustum_planes + u;
            ClipPlanes others = plan.clip;  // the cut lies on `plane`: clipped by the others only
            std::copy(others.user.begin() + u + 1, others.user.begin() + (others.count - frustum_planes),
                      others.user.begin() + u);
            --others.count;
            ShadedVertex leaving, entering;
            bool left = false, entered = false, entering_drawn = false;
            for (int k = 0; k < 3; ++k) {
              const ShadedVertex& a = shaded[corner[k]];
              const ShadedVertex& b = shaded[corner[(k + 1) % 3]];
              const float da = clip_distance(plan.clip, a.clip, plane), db = clip_distance(plan.clip, b.clip, plane);
              if ((da >= 0) == (db >= 0)) continue;
              if (da >= 0) {
                leaving = lerp_vertex(a, b, da / (da - db));
                left = true;
              } else {
                entering = lerp_vertex(a, b, da / (da - db));
                entered = true;
                entering_drawn = (t.boundary >> k & 1) != 0 && (!edge_flagged || mesh.edge_flags[corner[k]] != 0);
              }
            }
            if (!left || !entered) continue;
            if (mode == PolygonMode::line) {
              add_segment(leaving, entering, p, first_edge, depth_offset, &others);
              first_edge = false;
            } else {
              add_point(leaving, p, depth_offset, &others);
              if (entering_drawn) add_point(entering, p, depth_offset, &others);
            }
          }
        };
        // The triangles of a filtered block that may draw: those the filter
        // shaded are binned as their fragments, the others assembled
        // (triangle(t) is the block's triangle t).
        auto take_filtered = [&](auto&& triangle) {
          for (std::uint64_t keep = filtered.may_draw; keep != 0; keep &= keep - 1) {
            const int t = __builtin_ctzll(keep);
            if ((filtered.set_up >> t & 1) != 0) {
              // Set up by the filter, as add_triangle would have (a Gouraud
              // colour, no culling, both faces filled): what is left is the facing.
              if (small_setups) {
                add_small_setup(work, filtered, filtered.set_up_slot[t]);  // the smooth kernel reads no facing
                continue;
              }
              const bool front_facing = (state.front_face == Winding::ccw) == ((filtered.counter_clockwise >> t & 1) != 0);
              add_filtered_triangle(work, filtered, filtered.set_up_slot[t], !front_facing);
              continue;
            }
            if ((filtered.shaded >> t & 1) == 0) {
              assemble(triangle(t));
              continue;
            }
            // Shaded by the filter, as add_triangle would have: its fragments, row by row.
            const int slot = filtered.slot[t];
            for (unsigned cover = filtered.coverage[slot]; cover != 0; cover &= cover - 1) {
              const int at = __builtin_ctz(cover);
              bin_fragment(work, {filtered.x0[slot] + at % 4, filtered.y0[slot] + at / 4, filtered.depth[at][slot],
                                  filtered.color[at][slot]});
            }
          }
        };
        constexpr std::uint32_t block = 64;
        if (range.type == Primitive::triangles && plan.filter_triangles) {
          // Filled triangles that surely draw nothing are passed over a vector at a time.
          const std::uint32_t end = std::min(pieces[piece].end, n - n % 3);
          for (std::uint32_t i = pieces[piece].begin; i < end; i += 3 * block) {
            const int count = int(std::min(block, (end - i) / 3));
            // The vertex records of the next block, fetched while this one is filtered.
            const std::uint32_t next = i + 3 * block, next_end = std::min(end, next + 3 * block);
            for (std::uint32_t k = next; k < next_end; ++k) __builtin_prefetch(&screen[idx[k]]);
            filter_triangles(idx + i, count, filter_vertices, fb.width(), fb.height(), work.row_mask, filtered);
            take_filtered([i](int t) {
              const std::uint32_t first = i + 3 * std::uint32_t(t);
              return AssembledTriangle{first, first + 1, first + 2, first + 2, 0, 0};
            });
          }
        } else if (plan.filter_triangles) {
          // The other types (strips, fans, quads: most of immediate mode)
          // are assembled a block at a time, their corners in the order
          // set-up receives them, and filtered as GL_TRIANGLES are.
          AssembledTriangle assembled[block];
          std::uint32_t block_corners[3 * block];
          std::uint32_t count = 0;
          auto filter_block = [&] {
            filter_triangles(block_corners, int(count), filter_vertices, fb.width(), fb.height(), work.row_mask,
                             filtered);
            take_filtered([&](int t) { return assembled[t]; });
            count = 0;
          };
          assemble_triangles(range.type, n, pieces[piece].begin, pieces[piece].end, [&](const AssembledTriangle& t) {
            if (t.c + block < n) __builtin_prefetch(&screen[idx[t.c + block]]);  // the next block's
            assembled[count] = t;
            block_corners[3 * count] = idx[t.a];
            block_corners[3 * count + 1] = idx[t.b];
            block_corners[3 * count + 2] = idx[t.c];
            if (++count == block) filter_block();
          });
          if (count > 0) filter_block();
        } else {
          assemble_triangles(range.type, n, pieces[piece].begin, pieces[piece].end, assemble);
        }
      } else if (range.type == Primitive::points) {
        for (std::uint32_t i = 0; i < n; ++i) {
          ScreenPrimitive p{};
          p.flat = flat;
          if (flat) {
            corners = {idx[i]};
            polygon_flat_colors(idx[i], p.flat_front, p.flat_back, p.flat_front_secondary, p.flat_back_secondary);
          }
          add_point(shaded[idx[i]], p);
        }
      } else {
        // Lines: each segment's provoking vertex is its second.
        auto segment = [&](std::uint32_t i, std::uint32_t j, bool restart) {
          ScreenPrimitive p{};
          p.flat = flat;
          if (flat) {
            corners = {idx[i], idx[j]};
            polygon_flat_colors(idx[j], p.flat_front, p.flat_back, p.flat_front_secondary, p.flat_back_secondary);
          }
          add_segment(shaded[idx[i]], shaded[idx[j]], p, restart);
        };
        if (range.type == Primitive::lines) {
          for (std::uint32_t i = 0; i + 1 < n; i += 2) segment(i, i + 1, true);
        } else {
          for (std::uint32_t i = 0; i + 1 < n; ++i) segment(i, i + 1, i == 0);
          if (range.type == Primitive::line_loop && n >= 2) segment(n - 1, 0, false);
        }
      }
    }
    if (regions.count != 0 && !stopped(cancel)) regions.rasterize(work);
  });
  if (regions.count != 0) return {};
  return {chunks.data(), chunk_count};
}

}  // namespace glint::render::detail
