// libnurbs' rectangle path (slicer.cc's triangulateRectGen and
// triangulateRect, the surface evaluator's evalUStrip / evalVStrip and
// mapmesh2f), its subdivider's splits at the knots and cuts through
// rectangular holes (splitInS / splitInT, monosplitInS, the pwl splitter)
// and through the turns of holes of other shapes (findIrregularS), its
// border loop for untrimmed patches and its arc tessellator's sampling of
// NURBS trim curves, written from their behaviour, and glint's own
// triangulation of the band between such a hole's pieces and their grids
// (or, where the cuts are not done, of the grid cells the holes cross).
#include "glu_nurbs_trim.h"

#include "glu_nurbs_mono.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <map>
#include <set>
#include <vector>

#include <GL/glu.h>

#include <glm/geometric.hpp>

namespace glint::glu {
namespace {

// A single Bézier patch with clamped knots, whose control net is libnurbs'
// as given: it splits anything else at the knots first.
bool single_bezier_patch(const geometry::NurbsSurface& surface) {
  auto clamped = [](const std::vector<double>& knots, int order) {
    return std::all_of(knots.begin(), knots.begin() + order, [&](double k) { return k == knots.front(); }) &&
           std::all_of(knots.end() - order, knots.end(), [&](double k) { return k == knots.back(); });
  };
  return surface.count_u == surface.order_u && surface.count_v == surface.order_v &&
         clamped(surface.knots_u, surface.order_u) && clamped(surface.knots_v, surface.order_v);
}

// The largest magnitude of the projected patch's (s_partial, t_partial)
// partial derivative, as libnurbs bounds it from the control net
// (Mapdesc::calcPartialVelocity): the largest forward difference of that
// order times (n - 1) (n - 2) ... / range^k per direction; nothing where the
// net crosses infinity. libnurbs computes in float (REAL), and so does this.
// `low` and `high` are the same bound over the net's first and last columns
// (v low and high) for a partial in s, over its first and last rows (u low
// and high) for one in t: libnurbs' bounds along the patch's sides.
struct PartialBound {
  float largest, low, high;
};

std::optional<PartialBound> partial_bound(const geometry::NurbsSurface& surface, const geometry::Sampling& sampling,
                                          int s_partial, int t_partial) {
  const int rows = surface.count_u, columns = surface.count_v;
  std::vector<glm::vec3> net(std::size_t(rows) * std::size_t(columns));
  const double first_w = (sampling.to_screen * surface.at(0, 0)).w;
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < columns; ++j) {
      const glm::dvec4 q = sampling.to_screen * surface.at(i, j);
      if (q.w == 0 || (q.w > 0) != (first_w > 0)) return std::nullopt;
      net[std::size_t(i) * columns + j] = glm::vec3(glm::dvec3(q) / q.w);
    }
  }
  auto at = [&](int i, int j) -> glm::vec3& { return net[std::size_t(i) * columns + j]; };
  for (int pass = 0; pass < s_partial; ++pass)
    for (int i = 0; i + pass + 1 < rows; ++i)
      for (int j = 0; j < columns; ++j) at(i, j) = at(i + 1, j) - at(i, j);
  for (int pass = 0; pass < t_partial; ++pass)
    for (int j = 0; j + pass + 1 < columns; ++j)
      for (int i = 0; i + s_partial < rows; ++i) at(i, j) = at(i, j + 1) - at(i, j);
  const int last_row = rows - 1 - s_partial, last_column = columns - 1 - t_partial;
  float largest = 0, low = 0, high = 0;
  for (int i = 0; i <= last_row; ++i)
    for (int j = 0; j <= last_column; ++j) {
      const float magnitude = glm::dot(at(i, j), at(i, j));
      largest = std::max(largest, magnitude);
      const bool on_low = s_partial > 0 ? j == 0 : i == 0;
      const bool on_high = s_partial > 0 ? j == last_column : i == last_row;
      if (on_low) low = std::max(low, magnitude);
      if (on_high) high = std::max(high, magnitude);
    }
  const float s_range = float(surface.knots_u.back() - surface.knots_u.front());
  const float t_range = float(surface.knots_v.back() - surface.knots_v.front());
  float factor = 1;
  for (int k = 0; k < s_partial; ++k) factor *= float(rows - 1 - k) / s_range;
  for (int k = 0; k < t_partial; ++k) factor *= float(columns - 1 - k) / t_range;
  return PartialBound{factor * std::sqrt(largest), factor * std::sqrt(low), factor * std::sqrt(high)};
}

// libnurbs' steps for one direction of a patch: the interior step, and the
// steps along its two sides across that direction (for u: the bottom and
// top sides, for v: the left and right), with which it samples sides it
// made itself (the domain's boundary of an untrimmed surface).
struct DirectionSteps {
  float step, low_side, high_side;
};

struct Steps {
  float du, dv;
  DirectionSteps u, v;
  bool u_linear, v_linear;  // order 2 that way, which changes libnurbs' triangulateRect
};

// Patch::getstepsize for each sampling method, each step capped at its
// range; nothing where libnurbs would subdivide the patch further (a step
// under range / GLU_U_STEP or GLU_V_STEP) or the net crosses infinity.
std::optional<Steps> interior_steps(const geometry::NurbsSurface& surface, const geometry::Sampling& sampling) {
  const float s_range = float(surface.knots_u.back() - surface.knots_u.front());
  const float t_range = float(surface.knots_v.back() - surface.knots_v.front());
  const auto tolerance = float(sampling.tolerance);
  DirectionSteps u{s_range, s_range, s_range}, v{t_range, t_range, t_range};
  // A side step from the bound along the side, under the method's own rule.
  auto path_side = [&](float bound, float range) { return bound * range > tolerance ? tolerance / bound : range; };
  auto error_side = [&](float bound, float range) {
    return double(bound) > 2.0 * tolerance / double(range * range) ? float(std::sqrt(2.0 * tolerance / bound)) : range;
  };
  switch (sampling.method) {
    case geometry::SamplingMethod::domain_distance: {
      // GLU_U_STEP / GLU_V_STEP samples per unit of parameter; the sides take the same step.
      const float s_samples = float(sampling.u_step) * s_range, t_samples = float(sampling.v_step) * t_range;
      const float du = s_samples >= 1 ? s_range / s_samples : s_range;
      const float dv = t_samples >= 1 ? t_range / t_samples : t_range;
      return Steps{du, dv, {du, du, du}, {dv, dv, dv}, surface.order_u == 2, surface.order_v == 2};
    }
    case geometry::SamplingMethod::path_length: {
      const std::optional<PartialBound> ms = partial_bound(surface, sampling, 1, 0);
      const std::optional<PartialBound> mt = partial_bound(surface, sampling, 0, 1);
      if (!ms || !mt) return std::nullopt;
      if (ms->largest != 0) {
        u.step = mt->largest != 0 ? std::min(tolerance / (2 * ms->largest), s_range)
                 : tolerance < ms->largest * s_range ? tolerance / ms->largest
                                                     : s_range;
        u.low_side = path_side(ms->low, s_range);
        u.high_side = path_side(ms->high, s_range);
      }
      if (mt->largest != 0) {
        v.step = ms->largest != 0 ? std::min(tolerance / (2 * mt->largest), t_range)
                 : tolerance < mt->largest * t_range ? tolerance / mt->largest
                                                     : t_range;
        v.low_side = path_side(mt->low, t_range);
        v.high_side = path_side(mt->high, t_range);
      }
      break;
    }
    case geometry::SamplingMethod::parametric_error: {
      const std::optional<PartialBound> ss_bound = partial_bound(surface, sampling, 2, 0);
      const std::optional<PartialBound> st_bound = partial_bound(surface, sampling, 1, 1);
      const std::optional<PartialBound> tt_bound = partial_bound(surface, sampling, 0, 2);
      if (!ss_bound || !st_bound || !tt_bound) return std::nullopt;
      const float ss = ss_bound->largest, st = st_bound->largest, tt = tt_bound->largest;
      if (ss != 0) {
        u.low_side = error_side(ss_bound->low, s_range);
        u.high_side = error_side(ss_bound->high, s_range);
      }
      if (tt != 0) {
        v.low_side = error_side(tt_bound->low, t_range);
        v.high_side = error_side(tt_bound->high, t_range);
      }
      if (ss != 0 && tt != 0) {
        const float ss_root = std::sqrt(ss), tt_root = std::sqrt(tt);
        u.step = std::min(std::sqrt(4 * tolerance * ss_root / (ss * ss_root + st * tt_root)), s_range);
        v.step = std::min(std::sqrt(4 * tolerance * tt_root / (tt * tt_root + st * ss_root)), t_range);
      } else if (ss != 0) {
        const float x = t_range * st;
        u.step = std::min((std::sqrt(x * x + 8 * tolerance * ss) - x) / ss, s_range);
      } else if (tt != 0) {
        const float x = s_range * st;
        v.step = std::min((std::sqrt(x * x + 8 * tolerance * tt) - x) / tt, t_range);
      } else if (4 * tolerance <= st * s_range * t_range) {
        const float area = 4 * tolerance / st;
        u.step = std::min(std::sqrt(area * s_range / t_range), s_range);
        v.step = std::min(std::sqrt(area * t_range / s_range), t_range);
      }
      break;
    }
  }
  // Patch::getstepsize's minimum steps: below them libnurbs splits the patch in halves.
  if (sampling.u_step > 0 && u.step < s_range / float(sampling.u_step)) return std::nullopt;
  if (sampling.v_step > 0 && v.step < t_range / float(sampling.v_step)) return std::nullopt;
  return Steps{u.step, v.step, u, v, surface.order_u == 2, surface.order_v == 2};
}

struct Rectangle {
  float u_min, u_max, v_min, v_max;
};

// The loop as an axis-aligned counter-clockwise rectangle of four corners.
std::optional<Rectangle> rectangle_of(const geometry::TrimLoop& loop) {
  if (loop.points.size() != 5 || loop.points.front() != loop.points.back()) return std::nullopt;
  if (!(geometry::signed_area(loop) > 0)) return std::nullopt;
  Rectangle r{float(loop.points[0].x), float(loop.points[0].x), float(loop.points[0].y), float(loop.points[0].y)};
  for (std::size_t k = 0; k < 4; ++k) {
    const glm::dvec2 a = loop.points[k], b = loop.points[k + 1];
    if (a.x != b.x && a.y != b.y) return std::nullopt;
    if (a == b) return std::nullopt;
    r.u_min = std::min(r.u_min, float(a.x));
    r.u_max = std::max(r.u_max, float(a.x));
    r.v_min = std::min(r.v_min, float(a.y));
    r.v_max = std::max(r.v_max, float(a.y));
  }
  return r;
}

// Interior grid lines: libnurbs counts them as 1 + int(extent / step) along u
// but int(extent / step) along v (slice_new's 3 + and 2 +), and places them
// by repeated float addition.
std::vector<float> grid_lines(float low, float high, int count) {
  std::vector<float> lines;
  const float step = (high - low) / float(count + 1);
  float value = low + step;
  for (int i = 0; i < count; ++i, value += step) lines.push_back(value);
  return lines;
}

struct Sample {
  float along;  // the coordinate the merge scans
  glm::dvec2 uv;
};

class MeshBuilder {
 public:
  explicit MeshBuilder(const geometry::NurbsSurface& surface) : surface_(surface) {}

  // Starts the next Bézier patch's primitives.
  void begin_patch() { patch_starts_.push_back(mesh_.ranges.size()); }
  // The primitives with the patches in reverse order: in tessellator mode
  // libnurbs' surface evaluator keeps each patch's primitives on a list it
  // adds to at the front, and reports the list when the surface ends.
  geometry::Mesh take_patches_reversed() {
    std::vector<geometry::PrimitiveRange> reordered;
    std::size_t end = mesh_.ranges.size();
    for (std::size_t k = patch_starts_.size(); k-- > 0;) {
      reordered.insert(reordered.end(), mesh_.ranges.begin() + std::ptrdiff_t(patch_starts_[k]),
                       mesh_.ranges.begin() + std::ptrdiff_t(end));
      end = patch_starts_[k];
    }
    mesh_.ranges = std::move(reordered);
    return take();
  }

  void begin(geometry::Primitive type) {
    mesh_.ranges.push_back({type, std::uint32_t(mesh_.indices.size()), 0});
  }
  // Each vertex keeps its (u, v) as texture coordinates over the domain, as geometry::tessellate's do.
  void vertex(const glm::dvec2& uv) {
    mesh_.positions.push_back(glm::vec3(geometry::evaluate(surface_, uv.x, uv.y)));
    mesh_.normals.push_back(glm::vec3(geometry::normal(surface_, uv.x, uv.y)));
    const double u0 = surface_.knots_u[std::size_t(surface_.order_u - 1)], u1 = surface_.knots_u[std::size_t(surface_.count_u)];
    const double v0 = surface_.knots_v[std::size_t(surface_.order_v - 1)], v1 = surface_.knots_v[std::size_t(surface_.count_v)];
    mesh_.texcoords.push_back(glm::vec2(float((uv.x - u0) / (u1 - u0)), float((uv.y - v0) / (v1 - v0))));
    mesh_.indices.push_back(std::uint32_t(mesh_.positions.size() - 1));
    ++mesh_.ranges.back().count;
  }
  geometry::Mesh take() { return std::move(mesh_); }

 private:
  const geometry::NurbsSurface& surface_;
  geometry::Mesh mesh_;
  std::vector<std::size_t> patch_starts_;
};

// Joins two rows of samples, each sorted by `along`, with triangle fans,
// scanning from the low end: evalUStrip's merge (first = the upper row) and
// evalVStrip's (first = the left row), which are the same walk. The fans and
// their vertex order are libnurbs'; it lists the first row's vertices in
// reverse "for two-sided lighting".
void join_rows(MeshBuilder& out, std::span<const Sample> first, std::span<const Sample> second) {
  std::size_t i = 0, j = 0;
  glm::dvec2 lead;
  if (first[0].along <= second[0].along) {
    lead = first[0].uv;
    i = 1;
  } else {
    lead = second[0].uv;
    j = 1;
  }
  for (;;) {
    if (i >= first.size()) {
      if (j + 1 < second.size()) {
        out.begin(geometry::Primitive::triangle_fan);
        out.vertex(lead);
        for (; j < second.size(); ++j) out.vertex(second[j].uv);
      }
      return;
    }
    if (j >= second.size()) {
      if (i + 1 < first.size()) {
        out.begin(geometry::Primitive::triangle_fan);
        out.vertex(lead);
        for (std::size_t k = first.size(); k-- > i;) out.vertex(first[k].uv);
      }
      return;
    }
    out.begin(geometry::Primitive::triangle_fan);
    if (first[i].along <= second[j].along) {
      std::size_t last = i;
      while (last + 1 < first.size() && first[last + 1].along <= second[j].along) ++last;
      out.vertex(second[j].uv);
      for (std::size_t k = last + 1; k-- > i;) out.vertex(first[k].uv);
      out.vertex(lead);
      lead = first[last].uv;
      i = last + 1;
    } else {
      out.vertex(first[i].uv);
      out.vertex(lead);
      for (; j < second.size() && second[j].along < first[i].along; ++j) out.vertex(second[j].uv);
      lead = second[j - 1].uv;
    }
  }
}

std::vector<Sample> row_at_v(float v, std::span<const float> us) {
  std::vector<Sample> row;
  for (float u : us) row.push_back({u, glm::dvec2(u, v)});
  return row;
}

std::vector<Sample> column_at_u(float u, std::span<const float> vs) {
  std::vector<Sample> column;
  for (float v : vs) column.push_back({v, glm::dvec2(u, v)});
  return column;
}

// The grid between the innermost lines as quad strips, as the surface
// evaluator's mapmesh2f reports a surfgrid(us.front(), us.back(), vs.back(),
// vs.front()) mesh: the grid's points recomputed as first + i x step in
// float, its far end exact; one strip per column (u pair, v ascending) when
// there are at least as many columns as rows, else one per row from the top
// (v pair, u descending).
void emit_grid(MeshBuilder& out, std::span<const float> us, std::span<const float> vs) {
  const int nu = int(us.size()) - 1, nv = int(vs.size()) - 1;
  if (nu < 1 || nv < 1) return;
  const float u0 = us.front(), u1 = us.back(), v0 = vs.back(), v1 = vs.front();
  const float du = (u1 - u0) / float(nu), dv = (v1 - v0) / float(nv);
  auto u_at = [&](int i) { return i == nu ? u1 : u0 + float(i) * du; };
  auto v_at = [&](int j) { return j == nv ? v1 : v0 + float(j) * dv; };
  if (nu >= nv) {
    for (int i = 0; i < nu; ++i) {
      out.begin(geometry::Primitive::quad_strip);
      for (int j = nv; j >= 0; --j) {
        out.vertex(glm::dvec2(u_at(i), v_at(j)));
        out.vertex(glm::dvec2(u_at(i + 1), v_at(j)));
      }
    }
  } else {
    for (int i = 0; i < nv; ++i) {
      out.begin(geometry::Primitive::quad_strip);
      for (int j = nu; j >= 0; --j) {
        out.vertex(glm::dvec2(u_at(j), v_at(i + 1)));
        out.vertex(glm::dvec2(u_at(j), v_at(i)));
      }
    }
  }
}

// Whether the segment a-b meets the open cell [u0, u1] x [v0, v1]
// (Liang-Barsky clipping against the cell).
bool segment_meets_cell(glm::dvec2 a, glm::dvec2 b, double u0, double u1, double v0, double v1) {
  double enter = 0, leave = 1;
  const glm::dvec2 d = b - a;
  const double p[4] = {-d.x, d.x, -d.y, d.y};
  const double q[4] = {a.x - u0, u1 - a.x, a.y - v0, v1 - a.y};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0) {
      if (q[k] <= 0) return false;
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0) enter = std::max(enter, t);
    else leave = std::min(leave, t);
  }
  return enter < leave;
}

// Whether p is inside the closed polyline (crossings of a ray towards +u).
bool inside_loop(const geometry::TrimLoop& loop, glm::dvec2 p) {
  bool inside = false;
  for (std::size_t k = 0; k + 1 < loop.points.size(); ++k) {
    const glm::dvec2 a = loop.points[k], b = loop.points[k + 1];
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x)) inside = !inside;
  }
  return inside;
}

bool loop_meets_cell(const geometry::TrimLoop& loop, double u0, double u1, double v0, double v1) {
  for (std::size_t k = 0; k + 1 < loop.points.size(); ++k)
    if (segment_meets_cell(loop.points[k], loop.points[k + 1], u0, u1, v0, v1)) return true;
  return false;
}

// Whether the segment a-b meets the closed cell, its sides included.
bool segment_touches_cell(glm::dvec2 a, glm::dvec2 b, double u0, double u1, double v0, double v1) {
  double enter = 0, leave = 1;
  const glm::dvec2 d = b - a;
  const double p[4] = {-d.x, d.x, -d.y, d.y};
  const double q[4] = {a.x - u0, u1 - a.x, a.y - v0, v1 - a.y};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0) {
      if (q[k] < 0) return false;
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0)
      enter = std::max(enter, t);
    else
      leave = std::min(leave, t);
  }
  return enter <= leave;
}

// GLU's polygon tessellator over grid cells and pieces: a cell less the
// holes that cross it (the cell counter-clockwise, the holes clockwise, the
// positive winding rule), a cell clipped to a piece, a piece less its grid
// blocks, each as triangles.
class CellCutter {
 public:
  CellCutter() : tess_(gluNewTess()) {
    gluTessNormal(tess_, 0, 0, 1);
    gluTessCallback(tess_, GLU_TESS_VERTEX_DATA, reinterpret_cast<_GLUfuncptr>(&on_vertex));
    gluTessCallback(tess_, GLU_TESS_COMBINE_DATA, reinterpret_cast<_GLUfuncptr>(&on_combine));
    gluTessCallback(tess_, GLU_TESS_EDGE_FLAG_DATA, reinterpret_cast<_GLUfuncptr>(&on_edge_flag));
  }
  ~CellCutter() { gluDeleteTess(tess_); }
  CellCutter(const CellCutter&) = delete;
  CellCutter& operator=(const CellCutter&) = delete;

  // The kept triangles' corners, three per triangle, counter-clockwise in (u, v).
  std::vector<glm::dvec2> cut(double u0, double u1, double v0, double v1,
                              std::span<const geometry::TrimLoop* const> holes) {
    corners_.clear();
    points_.clear();
    gluTessProperty(tess_, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_POSITIVE);
    gluTessBeginPolygon(tess_, this);
    const glm::dvec2 cell[4] = {{u0, v0}, {u1, v0}, {u1, v1}, {u0, v1}};
    contour(cell);
    for (const geometry::TrimLoop* hole : holes)
      contour(std::span<const glm::dvec2>(hole->points.data(), hole->points.size() - 1));
    gluTessEndPolygon(tess_);
    return corners_;
  }

  // The cell's part inside a counter-clockwise polygon (both contours
  // counter-clockwise, where the winding is two), as triangles.
  std::vector<glm::dvec2> clip(double u0, double u1, double v0, double v1, std::span<const glm::dvec2> polygon) {
    corners_.clear();
    points_.clear();
    gluTessProperty(tess_, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ABS_GEQ_TWO);
    gluTessBeginPolygon(tess_, this);
    const glm::dvec2 cell[4] = {{u0, v0}, {u1, v0}, {u1, v1}, {u0, v1}};
    contour(cell);
    contour(polygon);
    gluTessEndPolygon(tess_);
    return corners_;
  }

  // A counter-clockwise polygon less clockwise contours inside it (the
  // positive winding rule), as triangles: only the contours' own points.
  std::vector<glm::dvec2> fill(std::span<const glm::dvec2> polygon, std::span<const std::vector<glm::dvec2>> holes) {
    corners_.clear();
    points_.clear();
    gluTessProperty(tess_, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_POSITIVE);
    gluTessBeginPolygon(tess_, this);
    contour(polygon);
    for (const std::vector<glm::dvec2>& hole : holes) contour(hole);
    gluTessEndPolygon(tess_);
    return corners_;
  }

 private:
  void contour(std::span<const glm::dvec2> points) {
    gluTessBeginContour(tess_);
    for (const glm::dvec2& p : points) {
      points_.push_back(glm::dvec3(p, 0));
      gluTessVertex(tess_, &points_.back().x, &points_.back());
    }
    gluTessEndContour(tess_);
  }
  static void GLAPIENTRY on_vertex(void* vertex, void* self) {
    const auto* p = static_cast<const glm::dvec3*>(vertex);
    static_cast<CellCutter*>(self)->corners_.push_back(glm::dvec2(*p));
  }
  static void GLAPIENTRY on_combine(GLdouble coords[3], void*[4], GLfloat[4], void** out, void* self) {
    auto* cutter = static_cast<CellCutter*>(self);
    cutter->points_.push_back(glm::dvec3(coords[0], coords[1], coords[2]));
    *out = &cutter->points_.back();
  }
  // Its presence makes the tessellator report separate triangles.
  static void GLAPIENTRY on_edge_flag(GLboolean, void*) {}

  GLUtesselator* tess_;
  std::deque<glm::dvec3> points_;  // stable addresses for the tessellator
  std::vector<glm::dvec2> corners_;
};

// The grid between the innermost lines with holes in it. Not libnurbs'
// triangulation (its slicer cuts the loops at the grid lines and
// triangulates the pieces as monotone polygons): the cells no hole touches
// are kept whole, split along the diagonal libnurbs' strips use (low u low v
// to high u high v), those a hole crosses are cut by GLU's polygon
// tessellator, and those inside a hole are dropped.
void emit_grid_with_holes(MeshBuilder& out, std::span<const float> us, std::span<const float> vs,
                          std::span<const geometry::TrimLoop* const> holes) {
  CellCutter cutter;
  out.begin(geometry::Primitive::triangles);
  std::vector<const geometry::TrimLoop*> crossing;
  for (std::size_t row = 0; row + 1 < vs.size(); ++row) {
    for (std::size_t column = 0; column + 1 < us.size(); ++column) {
      const double u0 = us[column], u1 = us[column + 1], v0 = vs[row], v1 = vs[row + 1];
      crossing.clear();
      bool inside_hole = false;
      for (const geometry::TrimLoop* hole : holes) {
        if (loop_meets_cell(*hole, u0, u1, v0, v1)) crossing.push_back(hole);
        else if (inside_loop(*hole, glm::dvec2((u0 + u1) / 2, (v0 + v1) / 2)))
          inside_hole = true;
      }
      if (!crossing.empty()) {
        for (const glm::dvec2& corner : cutter.cut(u0, u1, v0, v1, crossing)) out.vertex(corner);
      } else if (!inside_hole) {
        for (const glm::dvec2& corner : {glm::dvec2(u0, v0), glm::dvec2(u1, v1), glm::dvec2(u0, v1),
                                         glm::dvec2(u0, v0), glm::dvec2(u1, v0), glm::dvec2(u1, v1)})
          out.vertex(corner);
      }
    }
  }
}

// A loop's corners as an axis-aligned rectangle, whichever way it turns.
std::optional<Rectangle> axis_aligned_bounds(const geometry::TrimLoop& loop) {
  if (loop.points.size() != 5 || loop.points.front() != loop.points.back()) return std::nullopt;
  Rectangle r{float(loop.points[0].x), float(loop.points[0].x), float(loop.points[0].y), float(loop.points[0].y)};
  for (std::size_t k = 0; k < 4; ++k) {
    const glm::dvec2 a = loop.points[k], b = loop.points[k + 1];
    if ((a.x != b.x && a.y != b.y) || a == b) return std::nullopt;
    r.u_min = std::min(r.u_min, float(b.x));
    r.u_max = std::max(r.u_max, float(b.x));
    r.v_min = std::min(r.v_min, float(b.y));
    r.v_max = std::max(r.v_max, float(b.y));
  }
  return r;
}

// The points of an isoparametric split line from low to high, as libnurbs'
// arc tessellator places them along the arcs a split adds (pwl_left /
// pwl_right): max(1, 1 + int(length / step)) equal steps added up in float
// from the low end, the high end exact.
std::vector<float> split_line_points(float low, float high, float step) {
  const int steps = std::max(1, 1 + int((high - low) / step));
  const float spacing = (high - low) / float(steps);
  std::vector<float> points;
  float value = low;
  for (int i = 0; i < steps; ++i, value += spacing) points.push_back(value);
  points.push_back(high);
  return points;
}

// The hole edges lying on the line u = at between low and high, as v intervals.
std::vector<std::pair<float, float>> hole_edges_on(float at, float low, float high, std::span<const Rectangle> holes) {
  std::vector<std::pair<float, float>> edges;
  for (const Rectangle& hole : holes)
    if ((hole.u_min == at || hole.u_max == at) && hole.v_min >= low && hole.v_max <= high)
      edges.push_back({hole.v_min, hole.v_max});
  std::sort(edges.begin(), edges.end());
  return edges;
}

// A piece's side along u = at from low to high: where it runs along a hole's
// edge or the outer loop only the corners are there; elsewhere it is a split
// line, sampled as above.
std::vector<Sample> side_points(float at, float low, float high, float dv, bool outer_edge,
                                std::span<const Rectangle> holes) {
  std::vector<float> vs;
  if (outer_edge) {
    vs = {low, high};
  } else {
    const std::vector<std::pair<float, float>> edges = hole_edges_on(at, low, high, holes);
    float from = low;
    auto add_split = [&](float to) {
      if (to <= from) return;
      const std::vector<float> points = split_line_points(from, to, dv);
      vs.insert(vs.end(), points.begin() + (vs.empty() ? 0 : 1), points.end());
    };
    for (const auto& [edge_low, edge_high] : edges) {
      add_split(edge_low);
      if (vs.empty()) vs.push_back(edge_low);
      vs.push_back(edge_high);
      from = edge_high;
    }
    add_split(high);
  }
  return column_at_u(at, vs);
}

// A rectangle's four sides as its loop runs them counter-clockwise, each
// from its first corner to its last: the top towards -u, the left towards
// -v, the bottom towards +u, the right towards +v.
struct Sides {
  std::vector<glm::dvec2> top, left, bottom, right;
};

// libnurbs' triangulateRect for a rectangle thinner than one grid step one
// way, where there is no interior grid: fans and a quad strip between the
// sides' own points alone. `across` runs from `along`'s end to `opposite`'s
// start and `back` from `opposite`'s end to `along`'s start (which pair of
// sides is `along` and `opposite`: triangulate_thin_rectangle below).
void triangulate_sides(MeshBuilder& out, std::span<const glm::dvec2> along, std::span<const glm::dvec2> opposite,
                       std::span<const glm::dvec2> across, std::span<const glm::dvec2> back) {
  auto fan = [&](const glm::dvec2& centre, std::span<const glm::dvec2> rim) {
    out.begin(geometry::Primitive::triangle_fan);
    out.vertex(centre);
    for (const glm::dvec2& p : rim) out.vertex(p);
  };
  const std::size_t n_along = along.size(), n_opposite = opposite.size();
  if (n_along == 2 || n_opposite == 2) {
    // One side only its corners: a fan from its first corner over the side after it and the
    // opposite side but its last point, and a fan from there over the remaining side.
    const auto short_side = n_along == 2 ? along : opposite, long_side = n_along == 2 ? opposite : along;
    const auto next = n_along == 2 ? across : back, last = n_along == 2 ? back : across;
    out.begin(geometry::Primitive::triangle_fan);
    out.vertex(short_side[0]);
    for (const glm::dvec2& p : next) out.vertex(p);
    for (std::size_t i = 1; i + 1 < long_side.size(); ++i) out.vertex(long_side[i]);
    fan(long_side[long_side.size() - 2], last);
    return;
  }
  // Both long sides have inner points: each short side is split at its middle point between the
  // two long sides' inner ends, the long sides' surplus points fanned from the other's end, and a
  // quad strip joins the rest pairwise.
  std::size_t d = across.size() / 2;
  fan(along[n_along - 2], across.first(d + 1));
  out.begin(geometry::Primitive::triangle_fan);
  out.vertex(opposite[1]);
  out.vertex(along[n_along - 2]);
  for (std::size_t i = d; i < across.size(); ++i) out.vertex(across[i]);
  d = back.size() / 2;
  if (d + 1 < back.size()) fan(along[1], back.subspan(d));
  out.begin(geometry::Primitive::triangle_fan);
  out.vertex(opposite[n_opposite - 2]);
  for (std::size_t i = 0; i <= d; ++i) out.vertex(back[i]);
  out.vertex(along[1]);

  std::size_t along_high = n_along - 2, along_low = 1, opposite_low = 1, opposite_high = n_opposite - 2;
  if (n_along < n_opposite) {
    const std::size_t surplus = n_opposite - n_along, half = surplus / 2;
    opposite_low = 1 + half;
    opposite_high = n_opposite - 2 - (surplus - half);
    if (opposite_low > 1) fan(along[n_along - 2], opposite.subspan(1, opposite_low));
    if (opposite_high < n_opposite - 2) fan(along[1], opposite.subspan(opposite_high, n_opposite - 1 - opposite_high));
  } else if (n_along > n_opposite) {
    const std::size_t surplus = n_along - n_opposite, half = surplus / 2;
    along_high = n_along - 2 - half;
    along_low = 1 + surplus - half;
    if (along_high < n_along - 2) fan(opposite[1], along.subspan(along_high, n_along - 1 - along_high));
    if (along_low > 1) fan(opposite[n_opposite - 2], along.subspan(1, along_low));
  }
  if (along_high <= along_low) return;
  out.begin(geometry::Primitive::quad_strip);
  for (std::size_t i = along_high, j = opposite_low; i + 1 > along_low; --i, ++j) {
    out.vertex(along[i]);
    out.vertex(opposite[j]);
  }
}

void triangulate_thin_rectangle(MeshBuilder& out, const Sides& sides, const Steps& steps) {
  // slice_new's choice: the top and bottom as the long sides on a surface linear in v, the left
  // and right on one linear in u (and not in v), else the pair with more points.
  const bool left_and_right =
      !steps.v_linear && (steps.u_linear || sides.top.size() + sides.bottom.size() <
                                                sides.left.size() + sides.right.size());
  if (left_and_right)
    triangulate_sides(out, sides.left, sides.right, sides.bottom, sides.top);
  else
    triangulate_sides(out, sides.top, sides.bottom, sides.left, sides.right);
}

// Whether libnurbs' grid over the rectangle has an interior line each way
// (slice_new: a u step above the width, or a v step of the height or more,
// leaves none).
bool has_interior_grid(const Rectangle& rect, const Steps& steps) {
  return steps.du <= rect.u_max - rect.u_min && steps.dv < rect.v_max - rect.v_min;
}

// One rectangle of the domain as libnurbs tessellates it: a grid over the
// rectangle at the interior steps, fans from each side to the nearest grid
// line, quad strips between; where the grid has no interior line one way,
// libnurbs' triangulateRect above. The sides' points: `left` and `right`
// run up in v, `bottom` and `top` up in u.
struct SidePoints {
  std::vector<Sample> left, right, bottom, top;
};

void tessellate_rectangle(MeshBuilder& out, const Rectangle& rect, const Steps& steps, const SidePoints& sides) {
  const float width = rect.u_max - rect.u_min, height = rect.v_max - rect.v_min;
  if (!has_interior_grid(rect, steps)) {
    // The loop's own directions: the top towards -u, the left towards -v.
    Sides loop;
    for (std::size_t k = sides.top.size(); k-- > 0;) loop.top.push_back(sides.top[k].uv);
    for (std::size_t k = sides.left.size(); k-- > 0;) loop.left.push_back(sides.left[k].uv);
    for (const Sample& sample : sides.bottom) loop.bottom.push_back(sample.uv);
    for (const Sample& sample : sides.right) loop.right.push_back(sample.uv);
    return triangulate_thin_rectangle(out, loop, steps);
  }
  const std::vector<float> us = grid_lines(rect.u_min, rect.u_max, 1 + int(width / steps.du));
  const std::vector<float> vs = grid_lines(rect.v_min, rect.v_max, int(height / steps.dv));
  const std::vector<Sample>& left = sides.left;
  const std::vector<Sample>& right = sides.right;
  const std::vector<Sample>& top = sides.top;
  const std::vector<Sample>& bottom = sides.bottom;
  join_rows(out, top, row_at_v(vs.back(), us));
  join_rows(out, row_at_v(vs.front(), us), bottom);
  join_rows(out, left, column_at_u(us.front(), vs));
  join_rows(out, column_at_u(us.back(), vs), right);
  emit_grid(out, us, vs);
}

// A horizontal edge of a loop at v, running from u = from to u = to.
struct HorizontalEdge {
  float v, from, to;
};

// A rectangle with axis-aligned rectangular holes, cut as libnurbs'
// subdivider cuts it before slicing: along u = const through each hole's
// turning points (findIrregularS: for a rectangle its two u extents), so
// that between two cuts the kept region is rectangles stacked in v, each
// tessellated on a grid of its own.
class RectanglePieces {
 public:
  RectanglePieces(const geometry::NurbsSurface& surface, const Steps& steps, const Rectangle& outer,
                  std::span<const Rectangle> holes)
      : out_(surface), steps_(steps), outer_(outer), holes_(holes) {
    // The outer loop runs counter-clockwise, the holes clockwise: bottom edges towards +u
    // on the outer loop and towards -u on a hole, top edges the other way.
    edges_.push_back({outer.v_min, outer.u_min, outer.u_max});
    edges_.push_back({outer.v_max, outer.u_max, outer.u_min});
    for (const Rectangle& hole : holes) {
      edges_.push_back({hole.v_min, hole.u_max, hole.u_min});
      edges_.push_back({hole.v_max, hole.u_min, hole.u_max});
    }
    for (const Rectangle& hole : holes) {
      cuts_.push_back(hole.u_min);
      cuts_.push_back(hole.u_max);
    }
    std::sort(cuts_.begin(), cuts_.end());
    cuts_.erase(std::unique(cuts_.begin(), cuts_.end()), cuts_.end());
  }

  // Nothing where two holes overlap within a slab, or where a piece without an interior grid
  // has a hole's edge on a side (libnurbs' monotone triangulation, not done here).
  std::optional<geometry::Mesh> tessellate() {
    if (!split(0, cuts_.size(), outer_.u_min, outer_.u_max)) return std::nullopt;
    return out_.take();
  }

 private:
  // monosplitInS's recursion: the middle cut of those left, then the part
  // below it, then the part above, each cut at its own turn.
  bool split(std::size_t first, std::size_t last, float low, float high) {
    if (first == last) return slab(low, high);
    const std::size_t middle = first + (last - first) / 2;
    const float cut = cuts_[middle];
    cut_edges(cut, low, high);
    return split(first, middle, low, cut) && split(middle + 1, last, cut, high);
  }

  // Where a cut crosses an edge between its ends libnurbs' pwl splitter
  // reports the triangle from the edge's far end through the new vertex to
  // its near end, flat in (u, v) but not on the surface, where it fills the
  // gap between the chord and the two shorter ones that replace it.
  void cut_edges(float cut, float low, float high) {
    for (const HorizontalEdge& edge : edges_) {
      const float from = std::clamp(edge.from, low, high), to = std::clamp(edge.to, low, high);
      if (!(std::min(from, to) < cut && cut < std::max(from, to))) continue;
      out_.begin(geometry::Primitive::triangle_fan);
      out_.vertex(glm::dvec2(to, edge.v));
      out_.vertex(glm::dvec2(cut, edge.v));
      out_.vertex(glm::dvec2(from, edge.v));
    }
  }

  // The pieces between two cuts, low to high in v.
  bool slab(float u0, float u1) {
    std::vector<Rectangle> spanning;
    for (const Rectangle& hole : holes_)
      if (hole.u_min <= u0 && hole.u_max >= u1) spanning.push_back(hole);
    std::sort(spanning.begin(), spanning.end(),
              [](const Rectangle& a, const Rectangle& b) { return a.v_min < b.v_min; });
    float floor = outer_.v_min;
    for (std::size_t k = 0; k <= spanning.size(); ++k) {
      const float ceiling = k < spanning.size() ? spanning[k].v_min : outer_.v_max;
      if (ceiling < floor) return false;
      if (ceiling > floor) {
        const Rectangle piece{u0, u1, floor, ceiling};
        if (!has_interior_grid(piece, steps_) &&
            !(hole_edges_on(u0, floor, ceiling, holes_).empty() && hole_edges_on(u1, floor, ceiling, holes_).empty()))
          return false;
        const SidePoints sides{side_points(u0, floor, ceiling, steps_.dv, u0 == outer_.u_min, holes_),
                               side_points(u1, floor, ceiling, steps_.dv, u1 == outer_.u_max, holes_),
                               row_at_v(floor, std::vector<float>{u0, u1}), row_at_v(ceiling, std::vector<float>{u0, u1})};
        tessellate_rectangle(out_, piece, steps_, sides);
      }
      if (k < spanning.size()) floor = spanning[k].v_max;
    }
    return true;
  }

  MeshBuilder out_;
  Steps steps_;
  Rectangle outer_;
  std::span<const Rectangle> holes_;
  std::vector<HorizontalEdge> edges_;
  std::vector<float> cuts_;  // interior u cuts, ascending
};

// Holes of any polygonal shape, cut as libnurbs' subdivider cuts them: along
// u = const through every turning point (findIrregularS), so that each slab
// between two cuts holds pieces without holes, and each piece has a grid of
// its own over its bounding box (slice_new's gridWrap), its sides on a cut
// sampled as the split arcs are. A rectangular piece of four arcs is
// libnurbs' rectangle; the others take its monotone triangulation
// (sampleMonoPoly, tessellate_mono_piece), or where that is not reproduced
// glint's own on the same grid and points (tessellate_other_piece).
using Polygon = std::vector<glm::dvec2>;  // counter-clockwise around the kept region, not closed

// Where the edge a-b (not along u) crosses u = at, interpolated in float as
// libnurbs' pwl splitter does; from the end of lower u, so that every use
// of one edge gives the same point.
glm::dvec2 crossing(glm::dvec2 a, glm::dvec2 b, double at) {
  if (a.x > b.x) std::swap(a, b);
  if (at == a.x) return a;
  if (at == b.x) return b;
  const float t = (float(at) - float(a.x)) / float(b.x - a.x);
  return {at, double(float(a.y) + t * float(b.y - a.y))};
}

// The part of an edge not along u over low <= u <= high, in its direction.
std::optional<std::pair<glm::dvec2, glm::dvec2>> clip_edge(glm::dvec2 a, glm::dvec2 b, double low, double high) {
  const double from = std::max(std::min(a.x, b.x), low), to = std::min(std::max(a.x, b.x), high);
  if (!(from < to)) return std::nullopt;
  if (a.x < b.x) return std::pair{crossing(a, b, from), crossing(a, b, to)};
  return std::pair{crossing(a, b, to), crossing(a, b, from)};
}

float cross(glm::vec2 a, glm::vec2 b) { return a.x * b.y - a.y * b.x; }

// findIrregularS over a hole: at each end of its arcs (the loop cut where it
// turns in u or in v) that is lowest or highest in v among it and the
// neighbouring arc ends, a cut where the loop turns clockwise there.
void add_turning_cuts(const Polygon& hole, std::vector<float>& cuts) {
  const std::size_t n = hole.size();
  auto at = [&](std::size_t k) { return hole[k % n]; };
  auto direction = [&](std::size_t k) {
    const glm::dvec2 d = at(k + 1) - at(k);
    return std::pair{(d.x > 0) - (d.x < 0), (d.y > 0) - (d.y < 0)};
  };
  std::vector<std::size_t> ends;
  for (std::size_t k = 0; k < n; ++k)
    if (direction(k + n - 1) != direction(k)) ends.push_back(k);
  const std::size_t m = ends.size();
  for (std::size_t e = 0; e < m; ++e) {
    glm::dvec2 a = hole[ends[(e + m - 1) % m]], c = hole[ends[(e + 1) % m]];
    const glm::dvec2 b = hole[ends[e]];
    if (b.y == a.y && b.y == c.y) continue;
    if (!((b.y <= a.y && b.y <= c.y) || (b.y >= a.y && b.y >= c.y))) continue;
    if (a == c) {
      // Two arcs: the turn is measured against the point next to one end instead.
      const std::size_t next_end = ends[(e + 1) % m] + n;
      if ((next_end - ends[e]) % n > 1)
        c = at(next_end - 1);
      else
        a = at(ends[e] + n - 1);
    }
    if (cross(glm::vec2(b - a), glm::vec2(c - a)) < 0) cuts.push_back(float(b.x));
  }
}

// Whether the point just beside (at, v) towards +u (or -u) is inside the loops.
bool inside_beside(std::span<const Polygon> loops, double at, double v, bool towards_high) {
  bool inside = false;
  for (const Polygon& loop : loops)
    for (std::size_t k = 0; k < loop.size(); ++k) {
      const glm::dvec2 a = loop[k], b = loop[(k + 1) % loop.size()];
      if ((a.y > v) == (b.y > v)) continue;
      const double x = a.x + (v - a.y) / (b.y - a.y) * (b.x - a.x);
      if (towards_high ? x > at : x < at) inside = !inside;
    }
  return inside;
}

struct Segment {
  glm::dvec2 from, to;
};

// The split arcs along the cut u = at on the slab's low side (running down)
// or high side (running up): each stretch between two points where a loop
// meets the cut and with the region beside it, sampled as pwl_left /
// pwl_right sample them; where a loop's own edge lies along it, that edge.
void add_split_arcs(std::span<const Polygon> loops, double at, bool low_side, float dv, std::vector<Segment>& out) {
  std::vector<double> meets;
  for (const Polygon& loop : loops)
    for (std::size_t k = 0; k < loop.size(); ++k) {
      const glm::dvec2 a = loop[k], b = loop[(k + 1) % loop.size()];
      if (a.x == at) meets.push_back(a.y);
      if ((a.x - at) * (b.x - at) < 0) meets.push_back(crossing(a, b, at).y);
    }
  std::sort(meets.begin(), meets.end());
  meets.erase(std::unique(meets.begin(), meets.end()), meets.end());
  for (std::size_t k = 0; k + 1 < meets.size(); ++k) {
    const double low = meets[k], high = meets[k + 1];
    bool along_edge = false;
    for (const Polygon& loop : loops)
      for (std::size_t j = 0; j < loop.size(); ++j) {
        const glm::dvec2 a = loop[j], b = loop[(j + 1) % loop.size()];
        if (a.x == at && b.x == at && std::min(a.y, b.y) <= low && std::max(a.y, b.y) >= high) along_edge = true;
      }
    if (along_edge || !inside_beside(loops, at, (low + high) / 2, low_side)) continue;
    const std::vector<float> vs = split_line_points(float(low), float(high), dv);
    for (std::size_t j = 0; j + 1 < vs.size(); ++j) {
      const glm::dvec2 p(at, vs[j]), q(at, vs[j + 1]);
      out.push_back(low_side ? Segment{q, p} : Segment{p, q});
    }
  }
}

// The clockwise angle from the direction `back` to `ahead`, in (0, 2 pi].
double clockwise_angle(glm::dvec2 back, glm::dvec2 ahead) {
  const double angle = -std::atan2(back.x * ahead.y - back.y * ahead.x, glm::dot(back, ahead));
  return angle <= 0 ? angle + 2 * std::acos(-1.0) : angle;
}

// The region's pieces between the cuts u = low and u = high (either may be
// the outer loop's side instead of a cut), as counter-clockwise loops: the
// loops' edges clipped to the slab and the split arcs, joined end to start
// and, where several leave one point, to the first clockwise from the way
// back, which keeps each piece's region on its left. Nothing where they do
// not join up.
std::optional<std::vector<Polygon>> slab_pieces(std::span<const Polygon> loops, double low, double high,
                                                bool low_is_cut, bool high_is_cut, float dv) {
  std::vector<Segment> segments;
  for (const Polygon& loop : loops)
    for (std::size_t k = 0; k < loop.size(); ++k) {
      const glm::dvec2 a = loop[k], b = loop[(k + 1) % loop.size()];
      if (a.x != b.x) {
        if (const auto part = clip_edge(a, b, low, high)) segments.push_back({part->first, part->second});
      } else if ((a.x > low && a.x < high) || (a.x == low && b.y < a.y) || (a.x == high && b.y > a.y)) {
        // Along u: inside the slab, or on its side with the region inside it.
        segments.push_back({a, b});
      }
    }
  if (low_is_cut) add_split_arcs(loops, low, true, dv, segments);
  if (high_is_cut) add_split_arcs(loops, high, false, dv, segments);

  std::map<std::pair<double, double>, std::vector<std::size_t>> leaving;
  for (std::size_t k = 0; k < segments.size(); ++k) leaving[{segments[k].from.x, segments[k].from.y}].push_back(k);
  std::vector<bool> used(segments.size(), false);
  std::vector<Polygon> pieces;
  for (std::size_t first = 0; first < segments.size(); ++first) {
    if (used[first]) continue;
    Polygon piece;
    for (std::size_t k = first;;) {
      used[k] = true;
      piece.push_back(segments[k].from);
      const auto next = leaving.find({segments[k].to.x, segments[k].to.y});
      if (next == leaving.end()) return std::nullopt;
      const glm::dvec2 back = segments[k].from - segments[k].to;
      std::size_t chosen = next->second.front();
      for (std::size_t candidate : next->second)
        if (clockwise_angle(back, segments[candidate].to - segments[candidate].from) <
            clockwise_angle(back, segments[chosen].to - segments[chosen].from))
          chosen = candidate;
      if (chosen == first) break;
      if (used[chosen]) return std::nullopt;
      k = chosen;
    }
    if (piece.size() < 3) return std::nullopt;
    pieces.push_back(std::move(piece));
  }
  return pieces;
}

// Whether any two edges of the holes meet (but a hole's neighbouring edges
// at their shared corner), or a hole has a corner inside another.
bool holes_overlap(std::span<const Polygon> holes) {
  auto orientation = [](glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
    const double d = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    return (d > 0) - (d < 0);
  };
  auto on_segment = [](glm::dvec2 a, glm::dvec2 b, glm::dvec2 p) {
    return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
           p.y <= std::max(a.y, b.y);
  };
  auto meet = [&](glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 d) {
    const int o1 = orientation(a, b, c), o2 = orientation(a, b, d), o3 = orientation(c, d, a),
              o4 = orientation(c, d, b);
    if (o1 != o2 && o3 != o4) return true;
    return (o1 == 0 && on_segment(a, b, c)) || (o2 == 0 && on_segment(a, b, d)) || (o3 == 0 && on_segment(c, d, a)) ||
           (o4 == 0 && on_segment(c, d, b));
  };
  for (std::size_t h = 0; h < holes.size(); ++h)
    for (std::size_t g = h; g < holes.size(); ++g) {
      const Polygon &p = holes[h], &q = holes[g];
      for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t j = g == h ? i + 1 : 0; j < q.size(); ++j) {
          if (g == h && (j == i + 1 || (i == 0 && j + 1 == p.size()))) continue;
          if (meet(p[i], p[(i + 1) % p.size()], q[j], q[(j + 1) % q.size()])) return true;
        }
      if (g != h && (inside_beside(std::span(&q, 1), p[0].x, p[0].y, true) ||
                     inside_beside(std::span(&p, 1), q[0].x, q[0].y, true)))
        return true;
    }
  return false;
}

// The piece's corners as an axis-aligned rectangle, with its points on each
// side; nothing where it has another shape.
std::optional<std::pair<Rectangle, SidePoints>> rectangle_piece(const Polygon& piece) {
  Rectangle r{float(piece[0].x), float(piece[0].x), float(piece[0].y), float(piece[0].y)};
  for (const glm::dvec2& p : piece) {
    r.u_min = std::min(r.u_min, float(p.x));
    r.u_max = std::max(r.u_max, float(p.x));
    r.v_min = std::min(r.v_min, float(p.y));
    r.v_max = std::max(r.v_max, float(p.y));
  }
  SidePoints sides;
  for (const glm::dvec2& p : piece) {
    const bool left = p.x == r.u_min, right = p.x == r.u_max, bottom = p.y == r.v_min, top = p.y == r.v_max;
    if (!(left || right || bottom || top)) return std::nullopt;
    if (left) sides.left.push_back({float(p.y), p});
    if (right) sides.right.push_back({float(p.y), p});
    if (bottom) sides.bottom.push_back({float(p.x), p});
    if (top) sides.top.push_back({float(p.x), p});
  }
  // A loop round its bounding box: only the four corners are on two sides.
  if (sides.left.size() + sides.right.size() + sides.bottom.size() + sides.top.size() != piece.size() + 4)
    return std::nullopt;
  auto by_along = [](const Sample& a, const Sample& b) { return a.along < b.along; };
  for (std::vector<Sample>* side : {&sides.left, &sides.right, &sides.bottom, &sides.top})
    std::sort(side->begin(), side->end(), by_along);
  return std::pair{r, sides};
}

// Whether a side along u is one of libnurbs' arcs: its two corners, or a
// split arc sampled from end to end.
bool one_arc(std::span<const Sample> side, float dv) {
  if (side.size() == 2) return true;
  const std::vector<float> vs = split_line_points(side.front().along, side.back().along, dv);
  return vs.size() == side.size() &&
         std::equal(vs.begin(), vs.end(), side.begin(), [](float v, const Sample& s) { return v == s.along; });
}

// A piece's own grid: slice_new's line counts over its bounding box, the
// outer lines on the box.
struct PieceGrid {
  std::vector<float> us, vs;
  float u_min, u_max, v_min, v_max;
};

PieceGrid piece_grid(const Polygon& piece, const Steps& steps) {
  PieceGrid grid{{}, {}, float(piece[0].x), float(piece[0].x), float(piece[0].y), float(piece[0].y)};
  for (const glm::dvec2& p : piece) {
    grid.u_min = std::min(grid.u_min, float(p.x));
    grid.u_max = std::max(grid.u_max, float(p.x));
    grid.v_min = std::min(grid.v_min, float(p.y));
    grid.v_max = std::max(grid.v_max, float(p.y));
  }
  const float width = grid.u_max - grid.u_min, height = grid.v_max - grid.v_min;
  const int u_lines = steps.du > width ? 2 : 3 + int(width / steps.du);
  const int v_lines = steps.dv >= height ? 2 : 2 + int(height / steps.dv);
  grid.us = grid_lines(grid.u_min, grid.u_max, u_lines - 2);
  grid.vs = grid_lines(grid.v_min, grid.v_max, v_lines - 2);
  grid.us.insert(grid.us.begin(), grid.u_min);
  grid.us.push_back(grid.u_max);
  grid.vs.insert(grid.vs.begin(), grid.v_min);
  grid.vs.push_back(grid.v_max);
  return grid;
}

// mapmesh2f's strips over a piece's grid, each (lower line, first and last
// grid point): a strip per cell, its two rows of two from the bottom, where
// the grid has as many columns as rows or more; else a strip per run, from
// high u to low u.
void emit_cell_strips(MeshBuilder& out, std::span<const float> us, std::span<const float> vs,
                      std::span<const std::pair<std::size_t, std::pair<std::size_t, std::size_t>>> strips) {
  const bool strip_per_cell = us.size() >= vs.size();
  for (const auto& [row, columns] : strips) {
    if (strip_per_cell) {
      for (std::size_t k = columns.first; k < columns.second; ++k) {
        out.begin(geometry::Primitive::quad_strip);
        for (const glm::dvec2& corner : {glm::dvec2(us[k], vs[row]), glm::dvec2(us[k + 1], vs[row]),
                                         glm::dvec2(us[k], vs[row + 1]), glm::dvec2(us[k + 1], vs[row + 1])})
          out.vertex(corner);
      }
      continue;
    }
    out.begin(geometry::Primitive::quad_strip);
    for (std::size_t k = columns.second + 1; k-- > columns.first;) {
      out.vertex(glm::dvec2(us[k], vs[row]));
      out.vertex(glm::dvec2(us[k], vs[row + 1]));
    }
  }
}

// The piece as libnurbs' polygon of lines (arcToMultDLines): a run of
// points along one u or one v is one straight arc, kept as one line; every
// other edge is a line of its own.
std::vector<MonoLine> mono_lines(const Polygon& piece) {
  const std::size_t n = piece.size();
  auto along_axis = [&](std::size_t k) {  // 1: the edge from k runs along v (u fixed), 2: along u
    const glm::dvec2 a = piece[k % n], b = piece[(k + 1) % n];
    return a.x == b.x ? 1 : a.y == b.y ? 2 : 0;
  };
  auto continues = [&](std::size_t k) {  // the point k is inside a straight run
    const int before = along_axis(k + n - 1), after = along_axis(k);
    if (before == 0 || before != after) return false;
    const glm::dvec2 a = piece[(k + n - 1) % n], b = piece[k % n], c = piece[(k + 1) % n];
    return glm::dot(b - a, c - b) > 0;
  };
  std::size_t start = 0;
  while (start < n && continues(start)) ++start;
  std::vector<MonoLine> lines;
  if (start == n) return lines;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t at = (start + k) % n;
    if (k == 0 || !continues(at)) lines.push_back({glm::vec2(piece[at])});
    lines.back().push_back(glm::vec2(piece[(at + 1) % n]));
  }
  return lines;
}

// A piece of another shape as libnurbs' sampleMonoPoly triangulates it on
// the piece's grid: its fans, then its whole cells. False where that is not
// reproduced (glu_nurbs_mono.h).
bool tessellate_mono_piece(MeshBuilder& out, const Polygon& piece, const Steps& steps) {
  const PieceGrid grid = piece_grid(piece, steps);
  const std::vector<MonoLine> lines = mono_lines(piece);
  if (lines.size() < 3) return false;
  const std::optional<MonoPieceTriangulation> triangulation = sample_mono_poly(lines, grid.us, grid.vs, steps.u_linear, steps.v_linear);
  if (!triangulation) return false;
  for (const std::vector<glm::vec2>& fan : triangulation->fans) {
    out.begin(geometry::Primitive::triangle_fan);
    for (const glm::vec2& p : fan) out.vertex(glm::dvec2(p));
  }
  std::vector<std::pair<std::size_t, std::pair<std::size_t, std::size_t>>> strips;
  for (const MonoPieceTriangulation::Row& row : triangulation->rows)
    strips.push_back({std::size_t(row.lower_line), {std::size_t(row.first_point), std::size_t(row.last_point)}});
  emit_cell_strips(out, grid.us, grid.vs, strips);
  return true;
}

// A piece of any other shape on its own grid, where libnurbs' triangulation
// is not reproduced.
void tessellate_other_piece(MeshBuilder& out, const Polygon& piece, const Rectangle& outer, const Steps& steps,
                            CellCutter& cutter) {
  const PieceGrid grid = piece_grid(piece, steps);
  const std::vector<float>&us = grid.us, &vs = grid.vs;
  const float u_min = grid.u_min, u_max = grid.u_max, v_min = grid.v_min, v_max = grid.v_max;
  geometry::TrimLoop loop{piece};
  loop.points.push_back(piece.front());
  // Whole cells: inside the piece, its boundary touching none of them, reported in rows from the
  // top as libnurbs' evalRBArray reports its blocks (below). A cell a
  // cut touches is clipped to the piece on its own (libnurbs joins a cut's samples to the grid
  // one grid step at a time). The rest of the band between the blocks and the boundary is filled
  // from the boundary's own points and the cells' corners (as libnurbs' monotone triangulation
  // joins them, though not with its triangles): no point is added on the outer loop's or a
  // hole's edges, which keep their chords.
  std::vector<std::vector<glm::dvec2>> runs;  // clockwise, every grid point on their sides
  std::vector<std::pair<std::size_t, std::pair<std::size_t, std::size_t>>> strips;  // row, columns
  std::vector<std::vector<glm::dvec2>> cells_on_cuts;                               // clockwise
  std::vector<glm::dvec2> clipped_corners;
  for (std::size_t row = vs.size() - 1; row-- > 0;) {
    const double v0 = vs[row], v1 = vs[row + 1];
    std::vector<bool> whole(us.size() - 1);
    for (std::size_t column = 0; column + 1 < us.size(); ++column) {
      const double u0 = us[column], u1 = us[column + 1];
      bool touches = false, touches_cut = false;
      for (std::size_t k = 0; k < piece.size(); ++k) {
        const glm::dvec2 a = piece[k], b = piece[(k + 1) % piece.size()];
        if (!segment_touches_cell(a, b, u0, u1, v0, v1)) continue;
        touches = true;
        touches_cut =
            touches_cut || (a.x == b.x && (a.x == u_min || a.x == u_max) && a.x != outer.u_min && a.x != outer.u_max);
      }
      whole[column] = !touches && inside_loop(loop, glm::dvec2((u0 + u1) / 2, (v0 + v1) / 2));
      if (touches_cut) {
        cells_on_cuts.push_back({glm::dvec2(u0, v0), glm::dvec2(u0, v1), glm::dvec2(u1, v1), glm::dvec2(u1, v0)});
        for (const glm::dvec2& corner : cutter.clip(u0, u1, v0, v1, piece)) clipped_corners.push_back(corner);
      }
    }
    for (std::size_t column = whole.size(); column-- > 0;) {
      if (!whole[column]) continue;
      std::size_t first = column;
      while (first > 0 && whole[first - 1]) --first;
      strips.push_back({row, {first, column + 1}});
      std::vector<glm::dvec2> run;
      for (std::size_t k = column + 2; k-- > first;) run.push_back(glm::dvec2(us[k], v0));
      for (std::size_t k = first; k <= column + 1; ++k) run.push_back(glm::dvec2(us[k], v1));
      runs.push_back(std::move(run));
      column = first;
    }
  }
  runs.insert(runs.end(), cells_on_cuts.begin(), cells_on_cuts.end());
  std::vector<glm::dvec2> corners = cutter.fill(piece, runs);
  corners.insert(corners.end(), clipped_corners.begin(), clipped_corners.end());
  // The grid points inside the band go into the triangles they fall in (or on the edge of), as
  // libnurbs joins the boundary to every grid point inside it on each grid line. A point within
  // rounding of an edge is on it, so that both triangles beside the edge take it (no T-junction).
  auto orientation = [](glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
    const double d = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    return std::fabs(d) <= 1e-6 * glm::length(b - a) ? 0 : (d > 0) - (d < 0);  // c within 1e-6 of the line
  };
  // Within float rounding of the boundary: of its edges on the piece's box (the outer loop's and
  // the cuts', which keep their own points), or of a hole's edge (where the point is taken, as
  // libnurbs takes it).
  auto near_boundary = [&](glm::dvec2 p, bool on_box) {
    for (std::size_t k = 0; k < piece.size(); ++k) {
      const glm::dvec2 a = piece[k], b = piece[(k + 1) % piece.size()];
      const bool box_edge =
          (a.x == b.x && (a.x == u_min || a.x == u_max)) || (a.y == b.y && (a.y == v_min || a.y == v_max));
      if (box_edge != on_box) continue;
      const double t = std::clamp(glm::dot(p - a, b - a) / glm::dot(b - a, b - a), 0.0, 1.0);
      if (glm::distance(p, a + t * (b - a)) < 1e-6) return true;
    }
    return false;
  };
  std::set<std::pair<std::size_t, std::size_t>> run_corners;
  for (const auto& [row, columns] : strips)
    for (std::size_t k = columns.first; k <= columns.second; ++k) {
      run_corners.insert({row, k});
      run_corners.insert({row + 1, k});
    }
  for (std::size_t row = 1; row + 1 < vs.size(); ++row)
    for (std::size_t column = 1; column + 1 < us.size(); ++column) {
      const glm::dvec2 p(us[column], vs[row]);
      if (run_corners.count({row, column}) != 0 || near_boundary(p, true) ||
          !(near_boundary(p, false) || inside_loop(loop, p)))
        continue;
      std::vector<glm::dvec2> split;
      for (std::size_t k = 0; k + 2 < corners.size(); k += 3) {
        const glm::dvec2 a = corners[k], b = corners[k + 1], c = corners[k + 2];
        const int ab = orientation(a, b, p), bc = orientation(b, c, p), ca = orientation(c, a, p);
        if (ab < 0 || bc < 0 || ca < 0 || p == a || p == b || p == c) {
          split.insert(split.end(), {a, b, c});
          continue;
        }
        if (ab > 0) split.insert(split.end(), {a, b, p});
        if (bc > 0) split.insert(split.end(), {b, c, p});
        if (ca > 0) split.insert(split.end(), {c, a, p});
      }
      corners = std::move(split);
    }
  for (std::size_t k = 0; k + 2 < corners.size(); k += 3) {
    out.begin(geometry::Primitive::triangle_fan);
    for (std::size_t j = k; j < k + 3; ++j) out.vertex(corners[j]);
  }
  emit_cell_strips(out, us, vs, strips);
}

class PolygonPieces {
 public:
  PolygonPieces(const geometry::NurbsSurface& surface, const Steps& steps, const Rectangle& outer,
                std::vector<Polygon> holes)
      : out_(surface), steps_(steps), outer_(outer) {
    loops_.push_back({{outer.u_min, outer.v_min},
                      {outer.u_max, outer.v_min},
                      {outer.u_max, outer.v_max},
                      {outer.u_min, outer.v_max}});
    for (Polygon& hole : holes) {
      add_turning_cuts(hole, cuts_);
      loops_.push_back(std::move(hole));
    }
    std::sort(cuts_.begin(), cuts_.end());
    cuts_.erase(std::unique(cuts_.begin(), cuts_.end()), cuts_.end());
  }

  // Nothing where the pieces do not join up, or where libnurbs would cut a
  // slab across in v too (findIrregularT: at a piece's corner with an edge
  // along u), which this does not do.
  std::optional<geometry::Mesh> tessellate() {
    if (!split(0, cuts_.size(), outer_.u_min, outer_.u_max)) return std::nullopt;
    return out_.take();
  }

 private:
  // monosplitInS's order, as RectanglePieces::split.
  bool split(std::size_t first, std::size_t last, float low, float high) {
    if (first == last) return slab(low, high);
    const std::size_t middle = first + (last - first) / 2;
    const float cut = cuts_[middle];
    // The pwl splitter's flat triangle where the cut crosses an edge between its ends.
    for (const Polygon& loop : loops_)
      for (std::size_t k = 0; k < loop.size(); ++k) {
        const glm::dvec2 a = loop[k], b = loop[(k + 1) % loop.size()];
        if (a.x == b.x) continue;
        const auto part = clip_edge(a, b, low, high);
        if (!part || !(std::min(part->first.x, part->second.x) < cut && cut < std::max(part->first.x, part->second.x)))
          continue;
        out_.begin(geometry::Primitive::triangle_fan);
        out_.vertex(part->second);
        out_.vertex(crossing(a, b, cut));
        out_.vertex(part->first);
      }
    return split(first, middle, low, cut) && split(middle + 1, last, cut, high);
  }

  bool slab(float low, float high) {
    const std::optional<std::vector<Polygon>> pieces =
        slab_pieces(loops_, low, high, low != outer_.u_min, high != outer_.u_max, steps_.dv);
    if (!pieces) return false;
    for (const Polygon& piece : *pieces)
      for (std::size_t k = 0; k < piece.size(); ++k) {
        // A corner at the piece's extreme in u with an edge along u: findIrregularT may cut there.
        const glm::dvec2 a = piece[(k + piece.size() - 1) % piece.size()], b = piece[k],
                         c = piece[(k + 1) % piece.size()];
        if (a.x == b.x && b.x == c.x) continue;
        if (!((b.x <= a.x && b.x <= c.x) || (b.x >= a.x && b.x >= c.x)) || (a.y != b.y && b.y != c.y)) continue;
        for (const Polygon& other : *pieces) {
          const auto [low_v, high_v] =
              std::minmax_element(other.begin(), other.end(), [](glm::dvec2 p, glm::dvec2 q) { return p.y < q.y; });
          if (low_v->y < b.y && b.y < high_v->y) return false;
        }
      }
    for (const Polygon& piece : *pieces) {
      // libnurbs' is_rect: four arcs. A rectangle whose side is several arcs (a hole's edge on a
      // cut) goes to its monotone triangulation.
      const auto rectangle = rectangle_piece(piece);
      if (rectangle && one_arc(rectangle->second.left, steps_.dv) && one_arc(rectangle->second.right, steps_.dv))
        tessellate_rectangle(out_, rectangle->first, steps_, rectangle->second);
      else if (tessellate_mono_piece(out_, piece, steps_))
        continue;
      else if (rectangle && has_interior_grid(rectangle->first, steps_))
        tessellate_rectangle(out_, rectangle->first, steps_, rectangle->second);
      else
        tessellate_other_piece(out_, piece, outer_, steps_, cutter_);
    }
    return true;
  }

  MeshBuilder out_;
  Steps steps_;
  Rectangle outer_;
  std::vector<Polygon> loops_;  // the outer rectangle, then the holes
  std::vector<float> cuts_;     // interior u cuts, ascending
  CellCutter cutter_;
};

// An untrimmed patch: libnurbs trims it to its domain with a loop of its
// own, whose sides it samples at the side steps (Subdivider::makeBorderTrim,
// then its arc tessellator), and tessellates that rectangle. Under
// GLU_DOMAIN_DISTANCE it draws untrimmed patches another way (a mesh of the
// whole patch), not reproduced here.
std::optional<geometry::Mesh> untrimmed_patch(const geometry::NurbsSurface& surface,
                                              const geometry::Sampling& sampling) {
  if (sampling.method == geometry::SamplingMethod::domain_distance) return std::nullopt;
  const std::optional<Steps> steps = interior_steps(surface, sampling);
  if (!steps) return std::nullopt;
  const Rectangle domain{float(surface.knots_u.front()), float(surface.knots_u.back()),
                         float(surface.knots_v.front()), float(surface.knots_v.back())};
  const SidePoints sides{
      column_at_u(domain.u_min, split_line_points(domain.v_min, domain.v_max, steps->v.low_side)),
      column_at_u(domain.u_max, split_line_points(domain.v_min, domain.v_max, steps->v.high_side)),
      row_at_v(domain.v_min, split_line_points(domain.u_min, domain.u_max, steps->u.low_side)),
      row_at_v(domain.v_max, split_line_points(domain.u_min, domain.u_max, steps->u.high_side))};
  MeshBuilder out(surface);
  tessellate_rectangle(out, domain, *steps, sides);
  return out.take();
}

// One Bézier patch of a surface of several knot spans, over its span.
struct SpanPatch {
  geometry::NurbsSurface net;  // order x order points, clamped knots over the span
  Rectangle span;
};

// The surface split at its knots into Bézier patches, as libnurbs' quilts
// hold it: [u span][v span], each way in ascending order.
std::vector<std::vector<SpanPatch>> bezier_patches(const geometry::NurbsSurface& surface) {
  // Each row of the net (fixed u index) in Bézier form along v ...
  std::vector<std::vector<geometry::BezierCurve<4>>> rows;
  std::vector<glm::dvec2> v_spans, u_spans;
  for (int i = 0; i < surface.count_u; ++i) {
    geometry::NurbsCurve row{surface.order_v, surface.knots_v, {}};
    for (int j = 0; j < surface.count_v; ++j) row.points.push_back(surface.at(i, j));
    rows.push_back(geometry::to_bezier(row, &v_spans));
  }
  // ... then each column of those pieces in Bézier form along u.
  std::vector<std::vector<SpanPatch>> patches;
  for (std::size_t b = 0; b < v_spans.size(); ++b) {
    std::vector<std::vector<geometry::BezierCurve<4>>> columns;
    for (int j = 0; j < surface.order_v; ++j) {
      geometry::NurbsCurve column{surface.order_u, surface.knots_u, {}};
      for (int i = 0; i < surface.count_u; ++i) column.points.push_back(rows[std::size_t(i)][b].points()[std::size_t(j)]);
      columns.push_back(geometry::to_bezier(column, &u_spans));
    }
    patches.resize(u_spans.size());
    for (std::size_t a = 0; a < u_spans.size(); ++a) {
      SpanPatch patch;
      patch.net.order_u = patch.net.count_u = surface.order_u;
      patch.net.order_v = patch.net.count_v = surface.order_v;
      patch.net.knots_u.assign(std::size_t(surface.order_u), u_spans[a].x);
      patch.net.knots_u.resize(2 * std::size_t(surface.order_u), u_spans[a].y);
      patch.net.knots_v.assign(std::size_t(surface.order_v), v_spans[b].x);
      patch.net.knots_v.resize(2 * std::size_t(surface.order_v), v_spans[b].y);
      for (int i = 0; i < surface.order_u; ++i)
        for (int j = 0; j < surface.order_v; ++j)
          patch.net.points.push_back(columns[std::size_t(j)][a].points()[std::size_t(i)]);
      patch.span = {float(u_spans[a].x), float(u_spans[a].y), float(v_spans[b].x), float(v_spans[b].y)};
      patches[a].push_back(std::move(patch));
    }
  }
  return patches;
}

// A surface of several knot spans inside one rectangle (the domain when
// untrimmed): libnurbs splits it at the knots (Subdivider::splitInS, then
// splitInT) and tessellates each patch's share of the rectangle with that
// patch's own steps, u spans ascending and within each the v spans (and
// reports the patches in the reverse order). The
// sides along knot lines are arcs the split made, sampled at the patch's
// side steps, as are the domain's sides when untrimmed; a trimming loop's
// own sides keep their corners only. These splits report no flat
// triangles where they cross an edge (libnurbs shows degenerate triangles
// only after its sampling split).
std::optional<geometry::Mesh> spans_in_rectangle(const geometry::NurbsSurface& surface,
                                                 const geometry::Sampling& sampling, const Rectangle& outer,
                                                 bool untrimmed) {
  MeshBuilder out(surface);
  for (const std::vector<SpanPatch>& column : bezier_patches(surface)) {
    for (const SpanPatch& patch : column) {
      const Rectangle piece{std::max(outer.u_min, patch.span.u_min), std::min(outer.u_max, patch.span.u_max),
                            std::max(outer.v_min, patch.span.v_min), std::min(outer.v_max, patch.span.v_max)};
      if (!(piece.u_min < piece.u_max && piece.v_min < piece.v_max)) continue;
      const std::optional<Steps> steps = interior_steps(patch.net, sampling);
      if (!steps) return std::nullopt;
      auto sampled = [&](bool loop_side) { return untrimmed || !loop_side; };
      const float v_low = piece.v_min, v_high = piece.v_max, u_low = piece.u_min, u_high = piece.u_max;
      auto vs = [&](bool loop_side, float step) {
        return sampled(loop_side) ? split_line_points(v_low, v_high, step) : std::vector<float>{v_low, v_high};
      };
      auto us = [&](bool loop_side, float step) {
        return sampled(loop_side) ? split_line_points(u_low, u_high, step) : std::vector<float>{u_low, u_high};
      };
      const SidePoints sides{column_at_u(u_low, vs(u_low == outer.u_min, steps->v.low_side)),
                             column_at_u(u_high, vs(u_high == outer.u_max, steps->v.high_side)),
                             row_at_v(v_low, us(v_low == outer.v_min, steps->u.low_side)),
                             row_at_v(v_high, us(v_high == outer.v_max, steps->u.high_side))};
      out.begin_patch();
      tessellate_rectangle(out, piece, *steps, sides);
    }
  }
  return out.take_patches_reversed();
}

}  // namespace

std::optional<geometry::Mesh> tessellate_like_libnurbs(const geometry::NurbsSurface& surface,
                                                        const geometry::Sampling& sampling,
                                                        std::span<const geometry::TrimLoop> loops) {
  if (!single_bezier_patch(surface)) {
    // Several knot spans: untrimmed, or inside one rectangle without holes.
    if (loops.empty()) {
      if (sampling.method == geometry::SamplingMethod::domain_distance) return std::nullopt;
      const Rectangle domain{float(surface.knots_u[std::size_t(surface.order_u - 1)]),
                             float(surface.knots_u[std::size_t(surface.count_u)]),
                             float(surface.knots_v[std::size_t(surface.order_v - 1)]),
                             float(surface.knots_v[std::size_t(surface.count_v)])};
      return spans_in_rectangle(surface, sampling, domain, true);
    }
    const std::optional<Rectangle> outer = loops.size() == 1 ? rectangle_of(loops[0]) : std::nullopt;
    if (!outer) return std::nullopt;
    return spans_in_rectangle(surface, sampling, *outer, false);
  }
  if (loops.empty()) return untrimmed_patch(surface, sampling);
  // One counter-clockwise rectangle; any other loops are holes, checked below to lie inside it.
  // Rectangular holes (or none) take libnurbs' cuts; others the cell cutting.
  const std::optional<Rectangle> rect = rectangle_of(loops[0]);
  if (!rect) return std::nullopt;
  std::vector<const geometry::TrimLoop*> holes;
  std::vector<Rectangle> rectangular_holes;
  for (const geometry::TrimLoop& loop : loops.subspan(1)) {
    if (!(geometry::signed_area(loop) < 0)) return std::nullopt;
    holes.push_back(&loop);
    if (const std::optional<Rectangle> bounds = axis_aligned_bounds(loop)) rectangular_holes.push_back(*bounds);
  }
  const std::optional<Steps> steps = interior_steps(surface, sampling);
  if (!steps) return std::nullopt;

  const auto strictly_inside = [&](const Rectangle& hole) {
    return hole.u_min > rect->u_min && hole.u_max < rect->u_max && hole.v_min > rect->v_min && hole.v_max < rect->v_max;
  };
  // Holes of any shape: libnurbs' cuts and grids where the holes lie apart inside the rectangle,
  // else (or where the pieces are not handled) rectangular holes' own cutting, or the cell cutting
  // below.
  std::vector<Polygon> polygons;
  bool inside = true;
  for (const geometry::TrimLoop* hole : holes) {
    Polygon polygon;
    for (const glm::dvec2& p : hole->points) {
      inside = inside && p.x > rect->u_min && p.x < rect->u_max && p.y > rect->v_min && p.y < rect->v_max;
      if (polygon.empty() || polygon.back() != p) polygon.push_back(p);
    }
    while (polygon.size() > 1 && polygon.back() == polygon.front()) polygon.pop_back();
    polygons.push_back(std::move(polygon));
  }
  if (inside && !holes_overlap(polygons))
    if (std::optional<geometry::Mesh> mesh = PolygonPieces(surface, *steps, *rect, std::move(polygons)).tessellate())
      return mesh;
  if (rectangular_holes.size() == holes.size()) {
    if (!std::all_of(rectangular_holes.begin(), rectangular_holes.end(), strictly_inside)) return std::nullopt;
    return RectanglePieces(surface, *steps, *rect, rectangular_holes).tessellate();
  }

  const float du = steps->du, dv = steps->dv;
  const float width = rect->u_max - rect->u_min, height = rect->v_max - rect->v_min;
  const int u_lines = du > width ? 0 : 1 + int(width / du);
  const int v_lines = dv >= height ? 0 : int(height / dv);
  if (u_lines < 1 || v_lines < 1) return std::nullopt;  // libnurbs' monotone triangulation, not done here
  const std::vector<float> us = grid_lines(rect->u_min, rect->u_max, u_lines);
  const std::vector<float> vs = grid_lines(rect->v_min, rect->v_max, v_lines);

  for (const geometry::TrimLoop* hole : holes)
    for (const glm::dvec2& p : hole->points)
      if (!(p.x > us.front() && p.x < us.back() && p.y > vs.front() && p.y < vs.back())) return std::nullopt;

  MeshBuilder out(surface);
  const std::vector<Sample> top = row_at_v(rect->v_max, std::vector<float>{rect->u_min, rect->u_max});
  const std::vector<Sample> bottom = row_at_v(rect->v_min, std::vector<float>{rect->u_min, rect->u_max});
  const std::vector<Sample> left = column_at_u(rect->u_min, std::vector<float>{rect->v_min, rect->v_max});
  const std::vector<Sample> right = column_at_u(rect->u_max, std::vector<float>{rect->v_min, rect->v_max});
  join_rows(out, top, row_at_v(vs.back(), us));
  join_rows(out, row_at_v(vs.front(), us), bottom);
  join_rows(out, left, column_at_u(us.front(), vs));
  join_rows(out, column_at_u(us.back(), vs), right);
  emit_grid_with_holes(out, us, vs, holes);
  return out.take();
}

std::optional<std::vector<glm::dvec2>> trim_curve_like_libnurbs(const geometry::NurbsSurface& surface,
                                                                const geometry::Sampling& sampling,
                                                                const geometry::NurbsCurve& curve) {
  if (curve.order < 3 || curve.order > 8) return std::nullopt;  // tessellateLinear, or beyond libnurbs' orders
  // GLU_MAP1_TRIM_3's homogeneous points (u w, v w, w); libnurbs projects them only where all the
  // weights have one sign.
  bool rational = false;
  for (const glm::dvec4& p : curve.points) {
    if (p.z != 0 || !(p.w * curve.points.front().w > 0)) return std::nullopt;
    rational = rational || p.w != 1;
  }
  // Quilt::findRates: per direction DEF_PATCH_STEPSIZE (0.4) of the surface's range, or any
  // Bézier patch's interior step over its span (at most 1) where less; the curve's rate is the
  // smaller of the two.
  std::vector<std::pair<geometry::NurbsSurface, Rectangle>> patches;
  if (single_bezier_patch(surface)) {
    patches.push_back({surface, Rectangle{float(surface.knots_u.front()), float(surface.knots_u.back()),
                                          float(surface.knots_v.front()), float(surface.knots_v.back())}});
  } else {
    for (std::vector<SpanPatch>& column : bezier_patches(surface))
      for (SpanPatch& patch : column) patches.push_back({std::move(patch.net), patch.span});
  }
  const float u_range =
      float(surface.knots_u[std::size_t(surface.count_u)] - surface.knots_u[std::size_t(surface.order_u - 1)]);
  const float v_range =
      float(surface.knots_v[std::size_t(surface.count_v)] - surface.knots_v[std::size_t(surface.order_v - 1)]);
  float u_rate = 0.4f * u_range, v_rate = 0.4f * v_range;
  for (const auto& [net, span] : patches) {
    const std::optional<Steps> steps = interior_steps(net, sampling);
    if (!steps) return std::nullopt;
    u_rate = std::min(u_rate, steps->du / std::min(std::fabs(span.u_max - span.u_min), 1.0f));
    v_rate = std::min(v_rate, steps->dv / std::min(std::fabs(span.v_max - span.v_min), 1.0f));
  }
  const float rate = std::min(u_rate, v_rate);

  std::vector<glm::dvec2> out;
  for (const geometry::BezierCurve<4>& arc : geometry::to_bezier(curve)) {
    const std::span<const glm::dvec4> control = arc.points();
    const int order = int(control.size()), degree = order - 1;
    std::vector<glm::vec2> b, projected;
    std::vector<float> w;
    for (const glm::dvec4& p : control) {
      b.push_back(glm::vec2(float(p.x), float(p.y)));
      w.push_back(rational ? float(p.w) : 1.0f);
      projected.push_back(rational ? b.back() / w.back() : b.back());
    }
    // ArcTessellator::tessellateNonlinear: equal steps of the parameter, as many as the control
    // points' extent over the rate scaled by the arc's largest speed (calcVelocityNonrational, or
    // calcVelocityRational over the projected points; the extent is the homogeneous points' even then).
    float speed = 0;
    for (int j = 0; j < degree; ++j) {
      const glm::vec2 d = projected[std::size_t(j + 1)] - projected[std::size_t(j)];
      speed = std::max(speed, glm::dot(d, d));
    }
    speed = float(degree) * std::sqrt(speed);
    const float stepsize = rate * (speed > 1 ? 1 / speed : 1.0f);
    glm::vec2 low = b[0], high = b[0];
    for (const glm::vec2& p : b) {
      low = glm::min(low, p);
      high = glm::max(high, p);
    }
    const float size = std::max(high.x - low.x, high.y - low.y);
    if (!(size / stepsize < 1e6f)) return std::nullopt;  // a zero rate: no sampling to reproduce
    const int steps = std::max(1, int(size / stepsize));
    const float dp = float(1.0 / steps);
    // The power basis, highest power first (the gl_Bernstein rows), summed in float.
    std::vector<glm::vec2> power(std::size_t(order), glm::vec2(0));
    std::vector<float> power_w(std::size_t(order), 0.0f);
    for (int i = 0; i <= degree; ++i) {
      const int k = degree - i;  // the power of row i
      for (int j = 0; j <= k; ++j) {
        double binomial = 1, inner = 1;
        for (int m = 0; m < k; ++m) binomial = binomial * (degree - m) / (m + 1);
        for (int m = 0; m < j; ++m) inner = inner * (k - m) / (m + 1);
        const float coefficient = float(binomial * inner * ((k - j) % 2 == 0 ? 1 : -1));
        power[std::size_t(i)].x += coefficient * b[std::size_t(j)].x;
        power[std::size_t(i)].y += coefficient * b[std::size_t(j)].y;
        power_w[std::size_t(i)] += coefficient * w[std::size_t(j)];
      }
    }
    // Every step is kept: libnurbs' dropping of close points is compiled out (NOELIMINATION). The
    // ends are the control points' own (divided by their weights).
    std::vector<glm::vec2> points{projected.front()};
    for (int step = 1; step < steps; ++step) {
      const float p = dp * float(step);
      glm::vec2 value = power[0];
      float weight = power_w[0];
      for (int i = 1; i < order; ++i) {
        value = glm::vec2(value.x * p + power[std::size_t(i)].x, value.y * p + power[std::size_t(i)].y);
        weight = weight * p + power_w[std::size_t(i)];
      }
      points.push_back(rational ? value / weight : value);
    }
    points.push_back(projected.back());
    for (const glm::vec2& p : points)
      if (out.empty() || out.back() != glm::dvec2(p)) out.push_back(glm::dvec2(p));
  }
  return out;
}

std::optional<geometry::Mesh> outline_like_libnurbs(const geometry::NurbsSurface& surface,
                                                    std::span<const TrimCurves> loops) {
  MeshBuilder out(surface);
  auto direction = [](double from, double to) { return from < to ? 1 : from > to ? -1 : 0; };
  for (const TrimCurves& curves : loops) {
    if (curves.empty()) return std::nullopt;
    for (const std::vector<glm::dvec2>& points : curves) {
      // Each piece as its first and last index; a piece of no length is dropped, as libnurbs drops it.
      std::vector<std::pair<std::size_t, std::size_t>> pieces;
      std::size_t first = 0;
      for (std::size_t k = 1; k < points.size(); ++k) {
        const bool turns = k + 1 < points.size() &&
                           (direction(points[k - 1].x, points[k].x) != direction(points[k].x, points[k + 1].x) ||
                            direction(points[k - 1].y, points[k].y) != direction(points[k].y, points[k + 1].y));
        if (turns || k + 1 == points.size()) {
          if (points[first] != points[k]) pieces.push_back({first, k});
          first = k;
        }
      }
      for (auto piece = pieces.rbegin(); piece != pieces.rend(); ++piece) {
        out.begin(geometry::Primitive::line_strip);
        for (std::size_t k = piece->second + 1; k-- > piece->first;) out.vertex(points[k]);
      }
    }
  }
  return out.take();
}


// For each of a surface's v spans, whether libnurbs' last split of it in v
// (Subdivider::splitInT halving the breakpoints 0 .. spans, the domain's
// ends included, so that span k lies between breakpoints k - 1 and k) was
// along its top edge, leaving it the lower part. That split ends with the
// loop's right side at the head of the span's bin, a split along its bottom
// edge with its left side: the side libnurbs' outline starts from.
std::vector<bool> split_last_along_top(std::size_t spans) {
  std::vector<bool> along_top(spans + 2, false);
  auto split = [&](auto& self, std::size_t start, std::size_t end, bool lower_part) -> void {
    if (start == end) {
      along_top[start] = lower_part;
      return;
    }
    const std::size_t middle = start + (end - start) / 2;
    self(self, start, middle, true);
    self(self, middle + 1, end, false);
  };
  split(split, 0, spans + 1, false);
  return {along_top.begin() + 1, along_top.end() - 1};
}

std::optional<geometry::Mesh> outline_untrimmed_like_libnurbs(const geometry::NurbsSurface& surface,
                                                              const geometry::Sampling& sampling) {
  std::vector<std::vector<SpanPatch>> patches;
  if (single_bezier_patch(surface)) {
    const Rectangle domain{float(surface.knots_u.front()), float(surface.knots_u.back()),
                           float(surface.knots_v.front()), float(surface.knots_v.back())};
    patches = {{SpanPatch{surface, domain}}};
  } else {
    patches = bezier_patches(surface);
  }
  const std::vector<bool> right_side_first = split_last_along_top(patches.front().size());
  MeshBuilder out(surface);
  // libnurbs reports the patches in the reverse order: u spans descending, and v spans within them.
  for (auto column = patches.rbegin(); column != patches.rend(); ++column) {
    for (auto patch = column->rbegin(); patch != column->rend(); ++patch) {
      const std::optional<Steps> steps = interior_steps(patch->net, sampling);
      if (!steps) return std::nullopt;
      const Rectangle& r = patch->span;
      // Each side is one of makeBorderTrim's (or a split's) arcs, sampled at the patch's side step and
      // drawn from its last point to its first: the left side upwards, the top rightwards, the right
      // side downwards, the bottom leftwards, following the loop backwards.
      std::vector<float> left = split_line_points(r.v_min, r.v_max, steps->v.low_side);
      std::vector<float> top = split_line_points(r.u_min, r.u_max, steps->u.high_side);
      std::vector<float> right = split_line_points(r.v_min, r.v_max, steps->v.high_side);
      std::vector<float> bottom = split_line_points(r.u_min, r.u_max, steps->u.low_side);
      std::reverse(right.begin(), right.end());
      std::reverse(bottom.begin(), bottom.end());
      const std::array<std::vector<Sample>, 4> sides{column_at_u(r.u_min, left), row_at_v(r.v_max, top),
                                                     column_at_u(r.u_max, right), row_at_v(r.v_min, bottom)};
      const auto v_span = std::size_t(column->rend() - patch) - 1;
      const std::size_t first = right_side_first[v_span] ? 2 : 0;
      for (std::size_t k = 0; k < sides.size(); ++k) {
        out.begin(geometry::Primitive::line_strip);
        for (const Sample& sample : sides[(first + k) % sides.size()]) out.vertex(sample.uv);
      }
    }
  }
  return out.take();
}

}  // namespace glint::glu
