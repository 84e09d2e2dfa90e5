#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "triangle_filter.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

#include "triangle_filter.h"

HWY_BEFORE_NAMESPACE();
namespace glint::render::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using DI = hn::ScalableTag<std::int32_t>;
using VI = hn::Vec<DI>;
using MI = hn::Mask<DI>;

// add_triangle's edge function of the edge from (xi, yi) to (xj, yj) of a
// counter-clockwise triangle, E = -dy X + dx Y + ec with
// ec = -(-dy xi + dx yi) - bias, at the fixed-point point (px, py), written
// relative to (xi, yi) so that small triangles stay within 32 bits; and its
// change per pixel in x (-dy 256) and in y (dx 256).
struct Edge {
  VI e, step_x, step_y;
};

HWY_INLINE Edge EdgeAt(VI px, VI py, VI xi, VI yi, VI xj, VI yj) {
  const DI d;
  const VI dx = hn::Sub(xj, xi), dy = hn::Sub(yj, yi);
  // Left edges (running down) and bottom edges (running left to right) own their pixels.
  const MI owns = hn::Or(hn::Lt(dy, hn::Zero(d)), hn::And(hn::Eq(dy, hn::Zero(d)), hn::Gt(dx, hn::Zero(d))));
  const VI bias = hn::IfThenZeroElse(owns, hn::Set(d, 1));
  const VI e = hn::Sub(hn::Sub(hn::Mul(dx, hn::Sub(py, yi)), hn::Mul(dy, hn::Sub(px, xi))), bias);
  return {e, hn::Neg(hn::ShiftLeft<8>(dy)), hn::ShiftLeft<8>(dx)};
}

using DF = hn::Rebind<float, DI>;
using VF = hn::Vec<DF>;

// A Plane of pipeline.cpp's add_triangle for the corner values v0, v1, v2.
struct PlaneV {
  VF f0, fx, fy;
};

struct Geometry {
  VF x0, y0, x10, x20, y10, y20, inv_det;
};

HWY_INLINE PlaneV MakePlane(const Geometry& g, VF v0, VF v1, VF v2) {
  const DF d;
  const VF half = hn::Set(d, 0.5f);
  PlaneV p;
  p.fx = hn::Mul(hn::Sub(hn::Mul(hn::Sub(v1, v0), g.y20), hn::Mul(hn::Sub(v2, v0), g.y10)), g.inv_det);
  p.fy = hn::Mul(hn::Sub(hn::Mul(hn::Sub(v2, v0), g.x10), hn::Mul(hn::Sub(v1, v0), g.x20)), g.inv_det);
  p.f0 = hn::Sub(hn::Sub(v0, hn::Mul(p.fx, hn::Sub(g.x0, half))), hn::Mul(p.fy, hn::Sub(g.y0, half)));
  return p;
}

// Plane::at: (f0 + fy y) + fx x.
HWY_INLINE VF At(const PlaneV& p, VF x, VF y) { return hn::Add(hn::Add(p.f0, hn::Mul(p.fy, y)), hn::Mul(p.fx, x)); }

// to_unorm8: clamp to [0, 1], then truncate value * 255 + 0.5.
HWY_INLINE VI Unorm8(VF v) {
  const DF d;
  const VF zero = hn::Zero(d), one = hn::Set(d, 1.0f);
  const VF clamped = hn::IfThenElse(hn::Lt(v, zero), zero, hn::IfThenElse(hn::Gt(v, one), one, v));
  return hn::ConvertTo(DI(), hn::Add(hn::Mul(clamped, hn::Set(d, 255.0f)), hn::Set(d, 0.5f)));
}

// The window positions and colours of the corners of one triangle per lane,
// gathered from their vertex records.
struct Corners {
  VF pos[3][4], color[3][4];
};

HWY_INLINE Corners GatherCorners(const float* words, const FilterVertices& vertices, const VI record[3]) {
  const DI d;
  const DF df;
  Corners corners;
  for (int k = 0; k < 3; ++k) {
    for (int c = 0; c < 4; ++c) {
      corners.pos[k][c] = hn::GatherIndex(df, words, hn::Add(record[k], hn::Set(d, vertices.pos + c)));
      corners.color[k][c] = hn::GatherIndex(df, words, hn::Add(record[k], hn::Set(d, vertices.color + c)));
    }
  }
  return corners;
}

// Primitive assembly's float area of the corners, in their order: its sign is the facing.
HWY_INLINE VF FloatArea(const Corners& corners) {
  VF area = hn::Zero(DF());
  for (int k = 0; k < 3; ++k) {
    const int next = k == 2 ? 0 : k + 1;
    area = hn::Add(area, hn::Sub(hn::Mul(corners.pos[k][0], corners.pos[next][1]),
                                 hn::Mul(corners.pos[next][0], corners.pos[k][1])));
  }
  return area;
}

// add_triangle turns clockwise triangles counter-clockwise by swapping corners 1 and 2.
HWY_INLINE void SwapCorners12(Corners& corners, hn::Mask<DF> swap) {
  for (int c = 0; c < 4; ++c) {
    const VF p1 = corners.pos[1][c], c1 = corners.color[1][c];
    corners.pos[1][c] = hn::IfThenElse(swap, corners.pos[2][c], p1);
    corners.pos[2][c] = hn::IfThenElse(swap, p1, corners.pos[2][c]);
    corners.color[1][c] = hn::IfThenElse(swap, corners.color[2][c], c1);
    corners.color[2][c] = hn::IfThenElse(swap, c1, corners.color[2][c]);
  }
}

// add_triangle's planes of a counter-clockwise triangle with fixed-point
// corners (x, y) and twice its area in fixed point squared, `area` (under
// 2^24, so exact in float): depth, q, and the four colour channels times q.
HWY_INLINE void MakePlanes(const Corners& corners, const VI x[3], const VI y[3], VF area, PlaneV planes[6]) {
  const DF df;
  const VF sub = hn::Set(df, 256.0f);
  VF X[3], Y[3];
  for (int k = 0; k < 3; ++k) {
    X[k] = hn::Div(hn::ConvertTo(df, x[k]), sub);
    Y[k] = hn::Div(hn::ConvertTo(df, y[k]), sub);
  }
  // float(double(2^16) / double(area)): a quotient rounded to double and
  // then to float is the quotient rounded to float.
  const Geometry g{X[0],
                   Y[0],
                   hn::Sub(X[1], X[0]),
                   hn::Sub(X[2], X[0]),
                   hn::Sub(Y[1], Y[0]),
                   hn::Sub(Y[2], Y[0]),
                   hn::Div(hn::Set(df, 65536.0f), area)};
  const auto& pos = corners.pos;
  const VF q[3] = {pos[0][3], pos[1][3], pos[2][3]};
  planes[0] = MakePlane(g, pos[0][2], pos[1][2], pos[2][2]);
  planes[1] = MakePlane(g, q[0], q[1], q[2]);
  for (int c = 0; c < 4; ++c)
    planes[2 + c] = MakePlane(g, hn::Mul(corners.color[0][c], q[0]), hn::Mul(corners.color[1][c], q[1]),
                              hn::Mul(corners.color[2][c], q[2]));
}

void FilterTriangles(const std::uint32_t* indices, int count, const FilterVertices& vertices, int width, int height,
                     std::uint32_t row_mask, FilterBlock& block) {
  const DI d;
  const DF df;
  const int lanes = int(hn::Lanes(d));
  const auto* index_words = reinterpret_cast<const std::int32_t*>(indices);
  const auto* float_words = reinterpret_cast<const float*>(vertices.words);
  const VI zero = hn::Zero(d);
  block.may_draw = block.shaded = block.set_up = block.counter_clockwise = 0;
  const bool some_rows = row_mask != ~0u;
  const VI wanted_rows = hn::Set(d, std::int32_t(row_mask));
  // The small triangles to shade, packed (CompressStore may write a whole
  // vector past the last one).
  constexpr int size = 64 + HWY_MAX_BYTES / 4;
  struct Dense {
    std::int32_t triangle[size], record[3][size], x[3][size], y[3][size], clockwise[size], area[size];
    std::int32_t x0[size], y0[size], coverage[size];
  };
  Dense dense;
  int dense_count = 0;
  // The triangles to set up, packed likewise.
  struct DenseSetUp {
    std::int32_t triangle[size], record[3][size], x[3][size], y[3][size];
    std::int32_t x0[size], y0[size], x1[size], y1[size];
  };
  DenseSetUp set_up;
  int set_up_count = 0;
  auto mask_bits = [&](MI m) {
    std::uint8_t bits[8] = {};
    hn::StoreMaskBits(d, m, bits);
    std::uint64_t lane_bits = 0;
    for (int b = 0; b < (lanes + 7) / 8; ++b) lane_bits |= std::uint64_t(bits[b]) << (8 * b);
    return lane_bits;
  };
  for (int first = 0; first < count; first += lanes) {
    const MI valid = hn::FirstN(d, std::size_t(count - first));
    // Lanes past the end repeat the last triangle (and are masked off).
    const VI triangle = hn::Min(hn::Iota(d, first), hn::Set(d, count - 1));
    const VI corner = hn::Add(hn::Add(triangle, triangle), triangle);
    VI x[3], y[3], code[3], record[3];
    VI corner_index[3];
    if (count - first >= lanes) {
      hn::LoadInterleaved3(d, index_words + 3 * first, corner_index[0], corner_index[1], corner_index[2]);
    } else {
      for (int k = 0; k < 3; ++k) corner_index[k] = hn::GatherIndex(d, index_words, hn::Add(corner, hn::Set(d, k)));
    }
    for (int k = 0; k < 3; ++k) {
      record[k] = hn::ShiftLeft<4>(corner_index[k]);
      code[k] = hn::GatherIndex(d, vertices.words, hn::Add(record[k], hn::Set(d, vertices.outcode)));
      x[k] = hn::GatherIndex(d, vertices.words, hn::Add(record[k], hn::Set(d, vertices.x)));
      y[k] = hn::GatherIndex(d, vertices.words, hn::Add(record[k], hn::Set(d, vertices.y)));
    }
    const MI outside = hn::Ne(hn::And(hn::And(code[0], code[1]), code[2]), zero);
    const MI unclipped = hn::Eq(hn::Or(hn::Or(code[0], code[1]), code[2]), zero);
    // Positions of vertices outside the clip volume are not set: zero them.
    for (int k = 0; k < 3; ++k) {
      x[k] = hn::IfThenElseZero(unclipped, x[k]);
      y[k] = hn::IfThenElseZero(unclipped, y[k]);
    }
    const VI min_x = hn::Min(hn::Min(x[0], x[1]), x[2]), max_x = hn::Max(hn::Max(x[0], x[1]), x[2]);
    const VI min_y = hn::Min(hn::Min(y[0], y[1]), y[2]), max_y = hn::Max(hn::Max(y[0], y[1]), y[2]);
    // Pixels whose centres (i + 1/2) fall inside the box (first_pixel and
    // last_pixel of pipeline.cpp), inside the framebuffer.
    const VI x0 = hn::Max(zero, hn::ShiftRight<8>(hn::Add(min_x, hn::Set(d, 127))));
    const VI x1 = hn::Min(hn::Set(d, width - 1), hn::ShiftRight<8>(hn::Sub(max_x, hn::Set(d, 128))));
    const VI y0 = hn::Max(zero, hn::ShiftRight<8>(hn::Add(min_y, hn::Set(d, 127))));
    const VI y1 = hn::Min(hn::Set(d, height - 1), hn::ShiftRight<8>(hn::Sub(max_y, hn::Set(d, 128))));
    MI box_empty = hn::Or(hn::Gt(x0, x1), hn::Gt(y0, y1));
    if (some_rows) {
      // Rows ty0 to ty1 of tiles as bits: (2^ty1 - 2^ty0) | 2^ty1, in wrapping arithmetic.
      const VI last_row = hn::Set(d, 31), one = hn::Set(d, 1);
      const VI ty0 = hn::Min(hn::Max(hn::ShiftRight<tile_shift>(y0), zero), last_row);
      const VI ty1 = hn::Min(hn::Max(hn::ShiftRight<tile_shift>(y1), zero), last_row);
      const VI rows = hn::Or(hn::Sub(one << ty1, one << ty0), one << ty1);
      box_empty = hn::Or(box_empty, hn::Eq(hn::And(rows, wanted_rows), zero));
    }
    // Under 8 pixels each way, every product below stays under 2^24 (so
    // that the area converts to float exactly).
    const VI extent_limit = hn::Set(d, 8 << 8);
    const MI small = hn::And(
        unclipped, hn::And(hn::Lt(hn::Sub(max_x, min_x), extent_limit), hn::Lt(hn::Sub(max_y, min_y), extent_limit)));
    // The rest needs only small triangles with a pixel centre in their box;
    // the others' positions are zeroed, so that no lane leaves 32 bits.
    const MI testable = hn::AndNot(box_empty, small);
    // The positions of those under 16 pixels each way, for set-up below.
    const VI short_extent = hn::Set(d, 16 << 8);
    const MI short_edges = hn::And(
        unclipped, hn::And(hn::Lt(hn::Sub(max_x, min_x), short_extent), hn::Lt(hn::Sub(max_y, min_y), short_extent)));
    VI set_up_x[3], set_up_y[3];
    for (int k = 0; k < 3; ++k) {
      set_up_x[k] = hn::IfThenElseZero(short_edges, x[k]);
      set_up_y[k] = hn::IfThenElseZero(short_edges, y[k]);
    }
    for (int k = 0; k < 3; ++k) {
      x[k] = hn::IfThenElseZero(testable, x[k]);
      y[k] = hn::IfThenElseZero(testable, y[k]);
    }
    const VI area =
        hn::Sub(hn::Mul(hn::Sub(x[1], x[0]), hn::Sub(y[2], y[0])), hn::Mul(hn::Sub(x[2], x[0]), hn::Sub(y[1], y[0])));
    // add_triangle turns clockwise triangles counter-clockwise by swapping corners 1 and 2.
    const MI clockwise = hn::Lt(area, zero);
    const VI bx = hn::IfThenElse(clockwise, x[2], x[1]), cx = hn::IfThenElse(clockwise, x[1], x[2]);
    const VI by = hn::IfThenElse(clockwise, y[2], y[1]), cy = hn::IfThenElse(clockwise, y[1], y[2]);
    // Boxes of up to 4 x 4 pixel centres are tested, centre by centre.
    const VI columns = hn::Sub(x1, x0), rows = hn::Sub(y1, y0);
    const VI four = hn::Set(d, 4);
    const MI tested = hn::And(hn::Lt(columns, four), hn::Lt(rows, four));
    const VI cx0 = hn::Add(hn::ShiftLeft<8>(hn::IfThenElseZero(testable, x0)), hn::Set(d, 128));
    const VI cy0 = hn::Add(hn::ShiftLeft<8>(hn::IfThenElseZero(testable, y0)), hn::Set(d, 128));
    Edge edges[3] = {EdgeAt(cx0, cy0, bx, by, cx, cy), EdgeAt(cx0, cy0, cx, cy, x[0], y[0]),
                     EdgeAt(cx0, cy0, x[0], y[0], bx, by)};
    const MI live = hn::And(testable, tested);
    MI covered_at[16];
    for (MI& m : covered_at) m = hn::FirstN(d, 0);
    MI covered = hn::FirstN(d, 0);
    VI covered_count = zero, coverage = zero;
    for (int j = 0; j < 4; ++j) {
      const MI row_in_box = hn::And(live, hn::Gt(rows, hn::Set(d, j - 1)));
      if (hn::AllFalse(d, row_in_box)) break;
      VI e[3] = {edges[0].e, edges[1].e, edges[2].e};
      for (int i = 0; i < 4; ++i) {
        const MI in_box = hn::And(row_in_box, hn::Gt(columns, hn::Set(d, i - 1)));
        if (hn::AllFalse(d, in_box)) break;
        const VI least = hn::Min(hn::Min(e[0], e[1]), e[2]);
        const MI here = hn::And(in_box, hn::Gt(least, hn::Set(d, -1)));
        covered_at[4 * j + i] = here;
        covered = hn::Or(covered, here);
        covered_count = hn::Add(covered_count, hn::IfThenElseZero(here, hn::Set(d, 1)));
        coverage = hn::Or(coverage, hn::IfThenElseZero(here, hn::Set(d, 1 << (4 * j + i))));
        for (int k = 0; k < 3; ++k) e[k] = hn::Add(e[k], edges[k].step_x);
      }
      for (int k = 0; k < 3; ++k) edges[k].e = hn::Add(edges[k].e, edges[k].step_y);
    }
    const MI nothing_covered = hn::Or(hn::Eq(area, zero), hn::AndNot(covered, tested));
    const MI draws_nothing = hn::Or(outside, hn::Or(hn::And(unclipped, box_empty), hn::And(small, nothing_covered)));
    const MI may_draw = hn::AndNot(draws_nothing, valid);
    block.may_draw |= mask_bits(may_draw) << first;
    if (!vertices.shade) continue;

    // The small triangles that add_triangle shades into fragments are
    // gathered into dense vectors first (a quarter of a fine mesh's
    // triangles or so), and shaded below.
    const MI shaded = hn::And(may_draw, hn::And(live, hn::Lt(covered_count, hn::Set(d, 9))));
    // The others under 16 pixels each way that may draw are set up below.
    const MI to_set_up = hn::AndNot(shaded, hn::And(may_draw, short_edges));
    const std::size_t set_up_n = hn::CompressStore(hn::Iota(d, first), to_set_up, d, set_up.triangle + set_up_count);
    for (int k = 0; k < 3; ++k) {
      hn::CompressStore(record[k], to_set_up, d, set_up.record[k] + set_up_count);
      hn::CompressStore(set_up_x[k], to_set_up, d, set_up.x[k] + set_up_count);
      hn::CompressStore(set_up_y[k], to_set_up, d, set_up.y[k] + set_up_count);
    }
    hn::CompressStore(x0, to_set_up, d, set_up.x0 + set_up_count);
    hn::CompressStore(y0, to_set_up, d, set_up.y0 + set_up_count);
    hn::CompressStore(x1, to_set_up, d, set_up.x1 + set_up_count);
    hn::CompressStore(y1, to_set_up, d, set_up.y1 + set_up_count);
    set_up_count += int(set_up_n);
    const std::size_t n = hn::CompressStore(hn::Iota(d, first), shaded, d, dense.triangle + dense_count);
    for (int k = 0; k < 3; ++k) hn::CompressStore(record[k], shaded, d, dense.record[k] + dense_count);
    hn::CompressStore(x[0], shaded, d, dense.x[0] + dense_count);
    hn::CompressStore(bx, shaded, d, dense.x[1] + dense_count);
    hn::CompressStore(cx, shaded, d, dense.x[2] + dense_count);
    hn::CompressStore(y[0], shaded, d, dense.y[0] + dense_count);
    hn::CompressStore(by, shaded, d, dense.y[1] + dense_count);
    hn::CompressStore(cy, shaded, d, dense.y[2] + dense_count);
    hn::CompressStore(hn::VecFromMask(d, clockwise), shaded, d, dense.clockwise + dense_count);
    hn::CompressStore(hn::Abs(area), shaded, d, dense.area + dense_count);
    hn::CompressStore(x0, shaded, d, dense.x0 + dense_count);
    hn::CompressStore(y0, shaded, d, dense.y0 + dense_count);
    hn::CompressStore(coverage, shaded, d, dense.coverage + dense_count);
    dense_count += int(n);
  }
  if (!vertices.shade) return;

  for (int first = 0; first < dense_count; first += lanes) {
    const MI valid = hn::FirstN(d, std::size_t(dense_count - first));
    auto load = [&](const std::int32_t* p) { return hn::IfThenElseZero(valid, hn::LoadU(d, p + first)); };
    VI record[3], x[3], y[3];
    for (int k = 0; k < 3; ++k) {
      record[k] = load(dense.record[k]);
      x[k] = load(dense.x[k]);
      y[k] = load(dense.y[k]);
    }
    Corners corners = GatherCorners(float_words, vertices, record);
    // Primitive assembly drops a triangle whose float area is zero (those
    // are left to it).
    const MI shaded = hn::AndNot(hn::RebindMask(d, hn::Eq(FloatArea(corners), hn::Zero(df))), valid);
    SwapCorners12(corners, hn::RebindMask(df, hn::Ne(load(dense.clockwise), zero)));
    // Lanes past the end divide by 1.
    PlaneV planes[6];
    MakePlanes(corners, x, y, hn::ConvertTo(df, hn::IfThenElse(valid, load(dense.area), hn::Set(d, 1))), planes);
    const PlaneV &z = planes[0], &qp = planes[1], *channel = planes + 2;
    const VI x0 = load(dense.x0), y0 = load(dense.y0), coverage = load(dense.coverage);
    const VF fx0 = hn::ConvertTo(df, x0), fy0 = hn::ConvertTo(df, y0);
    for (int p = 0; p < 16; ++p) {
      const MI here = hn::And(shaded, hn::Ne(hn::And(coverage, hn::Set(d, 1 << p)), zero));
      if (hn::AllFalse(d, here)) continue;
      const VF px = hn::Add(fx0, hn::Set(df, float(p % 4))), py = hn::Add(fy0, hn::Set(df, float(p / 4)));
      hn::StoreU(At(z, px, py), df, block.depth[p] + first);
      const VF inv_q = hn::Div(hn::Set(df, 1.0f), At(qp, px, py));
      VI packed = Unorm8(hn::Mul(At(channel[0], px, py), inv_q));
      packed = hn::Or(packed, hn::ShiftLeft<8>(Unorm8(hn::Mul(At(channel[1], px, py), inv_q))));
      packed = hn::Or(packed, hn::ShiftLeft<16>(Unorm8(hn::Mul(At(channel[2], px, py), inv_q))));
      packed = hn::Or(packed, hn::ShiftLeft<24>(Unorm8(hn::Mul(At(channel[3], px, py), inv_q))));
      hn::StoreU(packed, d, reinterpret_cast<std::int32_t*>(block.color[p]) + first);
    }
    hn::StoreU(x0, d, block.x0 + first);
    hn::StoreU(y0, d, block.y0 + first);
    const std::uint64_t shaded_bits = mask_bits(shaded);
    for (int i = 0; i < lanes && first + i < dense_count; ++i) {
      if ((shaded_bits >> i & 1) == 0) continue;
      const int slot = first + i, triangle = dense.triangle[slot];
      block.shaded |= std::uint64_t{1} << triangle;
      block.slot[triangle] = std::uint8_t(slot);
      block.coverage[slot] = std::uint16_t(dense.coverage[slot]);
    }
  }

  // add_triangle's general path for the Gouraud triangles packed above.
  for (int first = 0; first < set_up_count; first += lanes) {
    const MI valid = hn::FirstN(d, std::size_t(set_up_count - first));
    auto load = [&](const std::int32_t* p) { return hn::IfThenElseZero(valid, hn::LoadU(d, p + first)); };
    VI record[3], x[3], y[3];
    for (int k = 0; k < 3; ++k) {
      record[k] = load(set_up.record[k]);
      x[k] = load(set_up.x[k]);
      y[k] = load(set_up.y[k]);
    }
    // Under 16 pixels each way, each product is below 2^24, and so is the
    // area (twice the triangle's, at most its box's), exact in float.
    const VI area =
        hn::Sub(hn::Mul(hn::Sub(x[1], x[0]), hn::Sub(y[2], y[0])), hn::Mul(hn::Sub(x[2], x[0]), hn::Sub(y[1], y[0])));
    Corners corners = GatherCorners(float_words, vertices, record);
    const VF float_area = FloatArea(corners);
    const MI kept = hn::AndNot(hn::Or(hn::Eq(area, zero), hn::RebindMask(d, hn::Eq(float_area, hn::Zero(df)))), valid);
    const MI clockwise = hn::Lt(area, zero);
    const VI x1 = x[1], y1 = y[1];
    x[1] = hn::IfThenElse(clockwise, x[2], x1);
    x[2] = hn::IfThenElse(clockwise, x1, x[2]);
    y[1] = hn::IfThenElse(clockwise, y[2], y1);
    y[2] = hn::IfThenElse(clockwise, y1, y[2]);
    SwapCorners12(corners, hn::RebindMask(df, clockwise));
    // Lanes not kept divide by 1.
    PlaneV planes[6];
    MakePlanes(corners, x, y, hn::ConvertTo(df, hn::IfThenElse(kept, hn::Abs(area), hn::Set(d, 1))), planes);
    for (int p = 0; p < 6; ++p) {
      hn::StoreU(planes[p].f0, df, block.planes[3 * p] + first);
      hn::StoreU(planes[p].fx, df, block.planes[3 * p + 1] + first);
      hn::StoreU(planes[p].fy, df, block.planes[3 * p + 2] + first);
    }
    for (int k = 0; k < 3; ++k) {
      hn::StoreU(x[k], d, block.corner_x[k] + first);
      hn::StoreU(y[k], d, block.corner_y[k] + first);
    }
    hn::StoreU(load(set_up.x0), d, block.box_x0 + first);
    hn::StoreU(load(set_up.y0), d, block.box_y0 + first);
    hn::StoreU(load(set_up.x1), d, block.box_x1 + first);
    hn::StoreU(load(set_up.y1), d, block.box_y1 + first);
    const std::uint64_t kept_bits = mask_bits(kept);
    const std::uint64_t positive_bits = mask_bits(hn::RebindMask(d, hn::Gt(float_area, hn::Zero(df))));
    for (int i = 0; i < lanes && first + i < set_up_count; ++i) {
      if ((kept_bits >> i & 1) == 0) continue;
      const int slot = first + i, triangle = set_up.triangle[slot];
      block.set_up |= std::uint64_t{1} << triangle;
      block.counter_clockwise |= (positive_bits >> i & 1) << triangle;
      block.set_up_slot[triangle] = std::uint8_t(slot);
    }
  }
}

}  // namespace HWY_NAMESPACE
}  // namespace glint::render::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace glint::render::detail {

HWY_EXPORT(FilterTriangles);

void filter_triangles(const std::uint32_t* indices, int count, const FilterVertices& vertices, int width, int height,
                      std::uint32_t row_mask, FilterBlock& block) {
  HWY_DYNAMIC_DISPATCH(FilterTriangles)(indices, count, vertices, width, height, row_mask, block);
}

}  // namespace glint::render::detail
#endif
