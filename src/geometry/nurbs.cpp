#include <glint/geometry/nurbs.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

namespace glint::geometry {
namespace {

std::string number_text(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", x);
  return buffer;
}

// Inserts knot t once into a spline given by (order, knots, points): Boehm's algorithm.
void insert_into(int order, std::vector<double>& knots, std::vector<glm::dvec4>& points, double t) {
  const int p = order - 1;
  const int n = int(points.size());
  const int k = find_span(order, knots, points.size(), t);
  std::vector<glm::dvec4> refined(points.size() + 1);
  for (int i = 0; i <= k - p; ++i) refined[i] = points[i];
  for (int i = k + 1; i <= n; ++i) refined[i] = points[i - 1];
  for (int i = k - p + 1; i <= k; ++i) {
    const double span = knots[i + p] - knots[i];
    const double alpha = span > 0 ? (t - knots[i]) / span : 0.0;
    refined[i] = alpha * points[i] + (1 - alpha) * points[i - 1];
  }
  knots.insert(knots.begin() + k + 1, t);
  points = std::move(refined);
}

int multiplicity(std::span<const double> knots, double t) { return int(std::count(knots.begin(), knots.end(), t)); }

// The knots to insert so that every distinct knot value in [start, end] has multiplicity >= order − 1.
std::vector<double> bezier_insertions(int order, std::span<const double> knots, double start, double end) {
  std::vector<double> values = {start, end};
  for (double k : knots)
    if (k > start && k < end) values.push_back(k);
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  std::vector<double> insert;
  for (double value : values)
    for (int m = multiplicity(knots, value); m < order - 1; ++m) insert.push_back(value);
  return insert;
}

// Spans [knot[s], knot[s + 1]) of a Bézier-refined knot vector inside the domain.
std::vector<int> bezier_spans(int order, std::span<const double> knots, std::size_t count, double start, double end) {
  std::vector<int> spans;
  for (int s = order - 1; s < int(count); ++s)
    if (knots[s] < knots[s + 1] && knots[s] >= start && knots[s + 1] <= end) spans.push_back(s);
  return spans;
}

glm::dvec3 project(const glm::dmat4& to_screen, const glm::dvec4& p) {
  const glm::dvec4 q = to_screen * p;
  return glm::dvec3(q) / q.w;
}

// The number of steps a Bézier polygon (homogeneous points) needs on an interval of parameter length `length`.
double bezier_steps(std::span<const glm::dvec4> polygon, double length, const Sampling& sampling, double step_rate) {
  const int degree = int(polygon.size()) - 1;
  if (sampling.method == SamplingMethod::domain_distance) return std::ceil(step_rate * length);
  if (degree < 1) return 1;
  std::vector<glm::dvec3> p(polygon.size());
  for (std::size_t i = 0; i < polygon.size(); ++i) p[i] = project(sampling.to_screen, polygon[i]);
  if (sampling.method == SamplingMethod::path_length) {
    double total = 0;
    for (std::size_t i = 0; i + 1 < p.size(); ++i) total += glm::length(p[i + 1] - p[i]);
    return std::ceil(total / sampling.tolerance);
  }
  // A chord of a curve with |C''| <= M over a parameter step h is within h² M / 8 of it;
  // for a Bézier curve M <= n (n − 1) max |P[i+2] − 2 P[i+1] + P[i]|.
  double second = 0;
  for (std::size_t i = 0; i + 2 < p.size(); ++i)
    second = std::max(second, glm::length(p[i + 2] - 2.0 * p[i + 1] + p[i]));
  const double bound = degree * (degree - 1) * second;
  return std::ceil(std::sqrt(bound / (8 * sampling.tolerance)));
}

Status check_sampling(const Sampling& sampling) {
  if (sampling.method == SamplingMethod::domain_distance) {
    if (!(sampling.u_step > 0) || !(sampling.v_step > 0) || !std::isfinite(sampling.u_step) ||
        !std::isfinite(sampling.v_step))
      return make_error("the domain distance steps must be positive");
  } else if (!(sampling.tolerance > 0) || !std::isfinite(sampling.tolerance)) {
    return make_error("the sampling tolerance must be positive");
  }
  return {};
}

Error too_many_steps(double steps) {
  return make_error("tessellation would need " + number_text(steps) + " samples, over the limit of " +
                    std::to_string(max_tessellation_steps) + "; use a larger tolerance");
}

// Parameters over the intervals [a, b] with the given step counts (shared ends once).
std::vector<double> spread(const std::vector<glm::dvec2>& intervals, const std::vector<double>& steps) {
  std::vector<double> out;
  for (std::size_t k = 0; k < intervals.size(); ++k) {
    const auto n = std::max(1, int(steps[k]));
    const double a = intervals[k].x, b = intervals[k].y;
    for (int s = out.empty() ? 0 : 1; s <= n; ++s) out.push_back(s == n ? b : a + (b - a) * s / n);
  }
  return out;
}

}  // namespace

Status validate_knots(int order, std::span<const double> knots, std::size_t point_count) {
  // GLU's Knotvector::validate, error by error.
  if (order < 1 || order > glu_max_nurbs_order)
    return make_error("order " + std::to_string(order) + " is not supported (GLU: 1 to " +
                      std::to_string(glu_max_nurbs_order) + ")");
  for (double k : knots)
    if (!std::isfinite(k)) return make_error("knots must be finite numbers");
  if (knots.size() < std::size_t(2 * order))
    return make_error("too few knots: " + std::to_string(knots.size()) + " for order " + std::to_string(order) +
                      " (at least " + std::to_string(2 * order) + ")");
  if (knots.size() != point_count + std::size_t(order))
    return make_error(std::to_string(knots.size()) + " knots for " + std::to_string(point_count) +
                      " control points of order " + std::to_string(order) +
                      " (needs points + order = " + std::to_string(point_count + order) + ")");
  if (!(knots[knots.size() - order] > knots[order - 1]))
    return make_error("the valid knot range [knot " + std::to_string(order - 1) + ", knot " +
                      std::to_string(knots.size() - order) + "] is empty");
  for (std::size_t i = 0; i + 1 < knots.size(); ++i)
    if (knots[i] > knots[i + 1])
      return make_error("decreasing knot sequence: knot " + std::to_string(i + 1) + " (" + number_text(knots[i + 1]) +
                        ") is less than knot " + std::to_string(i) + " (" + number_text(knots[i]) + ")");
  for (std::size_t i = 0; i < knots.size();) {
    std::size_t j = i;
    while (j < knots.size() && knots[j] == knots[i]) ++j;
    if (j - i > std::size_t(order))
      return make_error("knot " + number_text(knots[i]) + " has multiplicity " + std::to_string(j - i) +
                        ", greater than the order " + std::to_string(order));
    i = j;
  }
  return {};
}

int find_span(int order, std::span<const double> knots, std::size_t point_count, double t) {
  const int p = order - 1;
  int low = p, high = int(point_count);  // knots[low] <= t < knots[high] searched for
  if (t >= knots[high]) {
    int span = high - 1;
    while (span > p && knots[span] == knots[span + 1]) --span;
    return span;
  }
  if (t <= knots[low]) {
    int span = low;
    while (span + 1 < high && knots[span] == knots[span + 1]) ++span;
    return span;
  }
  while (high - low > 1) {
    const int mid = (low + high) / 2;
    if (t < knots[mid])
      high = mid;
    else
      low = mid;
  }
  return low;
}

void basis_functions(int span, int order, std::span<const double> knots, double t, std::span<double> out) {
  // The Cox–de Boor recursion, degree by degree, keeping only the non-zero functions.
  const int p = order - 1;
  double left[glu_max_nurbs_order + 1], right[glu_max_nurbs_order + 1];
  out[0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = t - knots[span + 1 - j];
    right[j] = knots[span + j] - t;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      const double temp = out[r] / (right[r + 1] + left[j - r]);
      out[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    out[j] = saved;
  }
}

void basis_derivatives(int span, int order, std::span<const double> knots, double t, std::span<double> out) {
  const int p = order - 1;
  if (p == 0) {
    out[0] = 0.0;
    return;
  }
  double lower[glu_max_nurbs_order];
  basis_functions(span, order - 1, knots, t, lower);
  for (int k = 0; k <= p; ++k) {
    const int i = span - p + k;
    double d = 0.0;
    if (k >= 1) {
      const double a = knots[i + p] - knots[i];
      if (a > 0) d += p * lower[k - 1] / a;
    }
    if (k <= p - 1) {
      const double b = knots[i + p + 1] - knots[i + 1];
      if (b > 0) d -= p * lower[k] / b;
    }
    out[k] = d;
  }
}

Status validate(const NurbsCurve& curve) {
  GLINT_TRY(validate_knots(curve.order, curve.knots, curve.points.size()));
  for (const auto& p : curve.points)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || !std::isfinite(p.w))
      return make_error("control points must be finite numbers");
  return {};
}

glm::dvec4 evaluate_homogeneous(const NurbsCurve& curve, double t) {
  const int span = find_span(curve.order, curve.knots, curve.points.size(), t);
  double n[glu_max_nurbs_order];
  basis_functions(span, curve.order, curve.knots, t, n);
  glm::dvec4 sum(0.0);
  for (int k = 0; k < curve.order; ++k) sum += n[k] * curve.points[span - curve.order + 1 + k];
  return sum;
}

glm::dvec3 evaluate(const NurbsCurve& curve, double t) {
  const glm::dvec4 h = evaluate_homogeneous(curve, t);
  return glm::dvec3(h) / h.w;
}

glm::dvec3 derivative(const NurbsCurve& curve, double t) {
  const int span = find_span(curve.order, curve.knots, curve.points.size(), t);
  double n[glu_max_nurbs_order], d[glu_max_nurbs_order];
  basis_functions(span, curve.order, curve.knots, t, n);
  basis_derivatives(span, curve.order, curve.knots, t, d);
  glm::dvec4 c(0.0), dc(0.0);
  for (int k = 0; k < curve.order; ++k) {
    c += n[k] * curve.points[span - curve.order + 1 + k];
    dc += d[k] * curve.points[span - curve.order + 1 + k];
  }
  return (glm::dvec3(dc) * c.w - glm::dvec3(c) * dc.w) / (c.w * c.w);
}

NurbsCurve insert_knot(const NurbsCurve& curve, double t) {
  NurbsCurve out = curve;
  insert_into(out.order, out.knots, out.points, t);
  return out;
}

std::vector<BezierCurve<4>> to_bezier(const NurbsCurve& curve, std::vector<glm::dvec2>* intervals) {
  NurbsCurve refined = curve;
  const double start = curve.domain_start(), end = curve.domain_end();
  for (double t : bezier_insertions(curve.order, curve.knots, start, end))
    insert_into(refined.order, refined.knots, refined.points, t);
  std::vector<BezierCurve<4>> pieces;
  if (intervals != nullptr) intervals->clear();
  for (int s : bezier_spans(refined.order, refined.knots, refined.points.size(), start, end)) {
    pieces.emplace_back(
        std::vector<glm::dvec4>(refined.points.begin() + (s - refined.order + 1), refined.points.begin() + s + 1));
    if (intervals != nullptr) intervals->push_back({refined.knots[s], refined.knots[s + 1]});
  }
  return pieces;
}

Result<std::vector<double>> sample_parameters(const NurbsCurve& curve, const Sampling& sampling) {
  GLINT_TRY(validate(curve));
  GLINT_TRY(check_sampling(sampling));
  std::vector<glm::dvec2> intervals;
  const std::vector<BezierCurve<4>> pieces = to_bezier(curve, &intervals);
  std::vector<double> steps;
  double total = 0;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const double s =
        std::max(1.0, bezier_steps(pieces[k].points(), intervals[k].y - intervals[k].x, sampling, sampling.u_step));
    if (!(s <= double(max_tessellation_steps))) return too_many_steps(s);
    total += s;
    steps.push_back(s);
  }
  if (total > double(max_tessellation_steps)) return too_many_steps(total);
  return spread(intervals, steps);
}

Result<Mesh> tessellate(const NurbsCurve& curve, const Sampling& sampling) {
  auto parameters = sample_parameters(curve, sampling);
  if (!parameters) return parameters.error();
  Mesh mesh;
  mesh.begin(Primitive::line_strip);
  for (double t : *parameters) {
    mesh.positions.push_back(glm::vec3(evaluate(curve, t)));
    mesh.normals.push_back({0.f, 0.f, 1.f});
    mesh.indices.push_back(std::uint32_t(mesh.positions.size() - 1));
    mesh.ranges.back().count += 1;
  }
  return mesh;
}

Status validate(const NurbsSurface& s) {
  if (s.count_u < 1 || s.count_v < 1 || s.points.size() != std::size_t(s.count_u) * std::size_t(s.count_v))
    return make_error("the control grid must hold count_u × count_v points");
  if (Status k = validate_knots(s.order_u, s.knots_u, std::size_t(s.count_u)); !k)
    return make_error("u: " + k.error().what);
  if (Status k = validate_knots(s.order_v, s.knots_v, std::size_t(s.count_v)); !k)
    return make_error("v: " + k.error().what);
  for (const auto& p : s.points)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || !std::isfinite(p.w))
      return make_error("control points must be finite numbers");
  return {};
}

namespace {

// The homogeneous point and (optionally) its partial derivatives.
void surface_point(const NurbsSurface& s, double u, double v, glm::dvec4& point, glm::dvec4* du, glm::dvec4* dv) {
  const int su = find_span(s.order_u, s.knots_u, std::size_t(s.count_u), u);
  const int sv = find_span(s.order_v, s.knots_v, std::size_t(s.count_v), v);
  double nu[glu_max_nurbs_order], nv[glu_max_nurbs_order], du_basis[glu_max_nurbs_order], dv_basis[glu_max_nurbs_order];
  basis_functions(su, s.order_u, s.knots_u, u, nu);
  basis_functions(sv, s.order_v, s.knots_v, v, nv);
  if (du != nullptr) {
    basis_derivatives(su, s.order_u, s.knots_u, u, du_basis);
    basis_derivatives(sv, s.order_v, s.knots_v, v, dv_basis);
    *du = *dv = glm::dvec4(0.0);
  }
  point = glm::dvec4(0.0);
  for (int a = 0; a < s.order_u; ++a)
    for (int b = 0; b < s.order_v; ++b) {
      const glm::dvec4& p = s.at(su - s.order_u + 1 + a, sv - s.order_v + 1 + b);
      point += nu[a] * nv[b] * p;
      if (du != nullptr) {
        *du += du_basis[a] * nv[b] * p;
        *dv += nu[a] * dv_basis[b] * p;
      }
    }
}

}  // namespace

glm::dvec4 evaluate_homogeneous(const NurbsSurface& surface, double u, double v) {
  glm::dvec4 p;
  surface_point(surface, u, v, p, nullptr, nullptr);
  return p;
}

glm::dvec3 evaluate(const NurbsSurface& surface, double u, double v) {
  const glm::dvec4 h = evaluate_homogeneous(surface, u, v);
  return glm::dvec3(h) / h.w;
}

glm::dvec3 normal(const NurbsSurface& surface, double u, double v) {
  glm::dvec4 p, du, dv;
  surface_point(surface, u, v, p, &du, &dv);
  const glm::dvec3 a = glm::dvec3(du) * p.w - glm::dvec3(p) * du.w;
  const glm::dvec3 b = glm::dvec3(dv) * p.w - glm::dvec3(p) * dv.w;
  const glm::dvec3 n = glm::cross(a, b);
  const double length = glm::length(n);
  return length > 0 ? n / length : n;
}

double signed_area(const TrimLoop& loop) {
  double twice = 0;
  for (std::size_t i = 0; i + 1 < loop.points.size(); ++i)
    twice += loop.points[i].x * loop.points[i + 1].y - loop.points[i + 1].x * loop.points[i].y;
  return twice / 2;
}

namespace {

int winding(const TrimLoop& loop, const glm::dvec2& q) {
  int w = 0;
  for (std::size_t i = 0; i + 1 < loop.points.size(); ++i) {
    const glm::dvec2 a = loop.points[i], b = loop.points[i + 1];
    const double side = (b.x - a.x) * (q.y - a.y) - (q.x - a.x) * (b.y - a.y);
    if (a.y <= q.y) {
      if (b.y > q.y && side > 0) ++w;
    } else if (b.y <= q.y && side < 0) {
      --w;
    }
  }
  return w;
}

}  // namespace

Status validate_trim(std::span<const TrimLoop> loops) {
  for (std::size_t k = 0; k < loops.size(); ++k) {
    const auto& pts = loops[k].points;
    const std::string name = "trim loop " + std::to_string(k);
    for (const auto& p : pts)
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) return make_error(name + ": points must be finite numbers");
    if (pts.size() < 4) return make_error(name + ": needs at least 3 points and the first repeated at the end");
    if (pts.front() != pts.back()) return make_error(name + " is not closed: its last point must equal its first");
    if (signed_area(loops[k]) == 0) return make_error(name + " encloses no area");
  }
  for (std::size_t k = 0; k < loops.size(); ++k) {
    if (signed_area(loops[k]) > 0) continue;
    int outer = 0;
    for (const auto& other : loops)
      if (signed_area(other) > 0) outer += winding(other, loops[k].points[0]);
    if (outer <= 0)
      return make_error("trim loop " + std::to_string(k) +
                        " runs clockwise (a hole) but lies inside no counter-clockwise outer loop");
  }
  return {};
}

bool inside_trim(std::span<const TrimLoop> loops, const glm::dvec2& uv) {
  if (loops.empty()) return true;
  // The kept region is closed: points on a loop (such as the domain's own edge) are kept.
  for (const auto& loop : loops)
    for (std::size_t i = 0; i + 1 < loop.points.size(); ++i) {
      const glm::dvec2 a = loop.points[i], b = loop.points[i + 1];
      const double cross = (b.x - a.x) * (uv.y - a.y) - (uv.x - a.x) * (b.y - a.y);
      const double scale = std::max(1.0, glm::length(b - a) * glm::length(b - a));
      if (std::abs(cross) <= 1e-12 * scale && uv.x >= std::min(a.x, b.x) && uv.x <= std::max(a.x, b.x) &&
          uv.y >= std::min(a.y, b.y) && uv.y <= std::max(a.y, b.y))
        return true;
    }
  int w = 0;
  for (const auto& loop : loops) w += winding(loop, uv);
  return w > 0;
}

namespace {

// Where segment a-b first crosses a trim loop strictly between `after` and its end, or 2 if never.
// Crossings at the segment's ends are left to the inside test of the end points.
double next_crossing(std::span<const TrimLoop> loops, const glm::dvec2& a, const glm::dvec2& b, double after) {
  double best = 2;
  const glm::dvec2 d = b - a;
  for (const auto& loop : loops)
    for (std::size_t i = 0; i + 1 < loop.points.size(); ++i) {
      const glm::dvec2 c = loop.points[i], e = loop.points[i + 1] - c;
      const double denom = d.x * e.y - d.y * e.x;
      if (denom == 0) continue;
      const glm::dvec2 ac = c - a;
      const double s = (ac.x * e.y - ac.y * e.x) / denom;
      const double r = (ac.x * d.y - ac.y * d.x) / denom;
      constexpr double end_margin = 1e-12;
      if (s > after + end_margin && s < 1 - end_margin && r >= 0 && r <= 1) best = std::min(best, s);
    }
  return best;
}

}  // namespace

Result<Mesh> tessellate(const NurbsSurface& surface, const Sampling& sampling, std::span<const TrimLoop> trim,
                        SurfaceStyle style) {
  GLINT_TRY(validate(surface));
  GLINT_TRY(check_sampling(sampling));
  GLINT_TRY(validate_trim(trim));
  const NurbsSurface& s = surface;
  const double u0 = s.knots_u[s.order_u - 1], u1 = s.knots_u[s.count_u];
  const double v0 = s.knots_v[s.order_v - 1], v1 = s.knots_v[s.count_v];

  // Bézier form in v for every row, then in u for every column.
  std::vector<double> knots_v = s.knots_v;
  std::vector<std::vector<glm::dvec4>> rows(s.count_u);
  const std::vector<double> v_insert = bezier_insertions(s.order_v, s.knots_v, v0, v1);
  for (int i = 0; i < s.count_u; ++i) {
    std::vector<double> k = s.knots_v;
    rows[i].assign(s.points.begin() + std::ptrdiff_t(i) * s.count_v,
                   s.points.begin() + std::ptrdiff_t(i + 1) * s.count_v);
    for (double t : v_insert) insert_into(s.order_v, k, rows[i], t);
    knots_v = k;
  }
  const int count_v = int(rows[0].size());
  std::vector<double> knots_u = s.knots_u;
  std::vector<std::vector<glm::dvec4>> columns(count_v);
  const std::vector<double> u_insert = bezier_insertions(s.order_u, s.knots_u, u0, u1);
  for (int j = 0; j < count_v; ++j) {
    std::vector<double> k = s.knots_u;
    for (int i = 0; i < s.count_u; ++i) columns[j].push_back(rows[i][j]);
    for (double t : u_insert) insert_into(s.order_u, k, columns[j], t);
    knots_u = k;
  }
  const int count_u = int(columns[0].size());
  const std::vector<int> spans_u = bezier_spans(s.order_u, knots_u, std::size_t(count_u), u0, u1);
  const std::vector<int> spans_v = bezier_spans(s.order_v, knots_v, std::size_t(count_v), v0, v1);

  // Steps per interval: the most any control-net line of the interval's patches needs.
  std::vector<double> steps_u(spans_u.size(), 1), steps_v(spans_v.size(), 1);
  std::vector<glm::dvec2> intervals_u, intervals_v;
  for (int su : spans_u) intervals_u.push_back({knots_u[su], knots_u[su + 1]});
  for (int sv : spans_v) intervals_v.push_back({knots_v[sv], knots_v[sv + 1]});
  std::vector<glm::dvec4> line;
  for (std::size_t a = 0; a < spans_u.size(); ++a)
    for (std::size_t b = 0; b < spans_v.size(); ++b) {
      const int iu = spans_u[a] - s.order_u + 1, iv = spans_v[b] - s.order_v + 1;
      for (int j = iv; j <= spans_v[b]; ++j) {
        line.assign(columns[j].begin() + iu, columns[j].begin() + spans_u[a] + 1);
        steps_u[a] =
            std::max(steps_u[a], bezier_steps(line, intervals_u[a].y - intervals_u[a].x, sampling, sampling.u_step));
      }
      for (int i = iu; i <= spans_u[a]; ++i) {
        line.clear();
        for (int j = iv; j <= spans_v[b]; ++j) line.push_back(columns[j][i]);
        steps_v[b] =
            std::max(steps_v[b], bezier_steps(line, intervals_v[b].y - intervals_v[b].x, sampling, sampling.v_step));
      }
    }
  double total_u = 0, total_v = 0;
  for (double x : steps_u) total_u += x;
  for (double x : steps_v) total_v += x;
  if (!(total_u <= double(max_tessellation_steps))) return too_many_steps(total_u);
  if (!(total_v <= double(max_tessellation_steps))) return too_many_steps(total_v);
  if ((total_u + 1) * (total_v + 1) > double(std::size_t{1} << 22))
    return too_many_steps((total_u + 1) * (total_v + 1));
  const std::vector<double> us = spread(intervals_u, steps_u), vs = spread(intervals_v, steps_v);

  Mesh mesh;
  auto add_vertex = [&](double u, double v) {
    mesh.positions.push_back(glm::vec3(evaluate(s, u, v)));
    mesh.normals.push_back(glm::vec3(normal(s, u, v)));
    mesh.texcoords.push_back({float((u - u0) / (u1 - u0)), float((v - v0) / (v1 - v0))});
    return std::uint32_t(mesh.positions.size() - 1);
  };
  const std::size_t nu = us.size(), nv = vs.size();
  std::vector<std::uint32_t> grid(nu * nv);
  std::vector<char> kept(nu * nv);
  for (std::size_t i = 0; i < nu; ++i)
    for (std::size_t j = 0; j < nv; ++j) {
      grid[i * nv + j] = add_vertex(us[i], vs[j]);
      kept[i * nv + j] = inside_trim(trim, {us[i], vs[j]});
    }
  std::vector<std::uint32_t> triangles;
  auto emit_polygon = [&](const std::vector<std::uint32_t>& polygon) {
    for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
      triangles.push_back(polygon[0]);
      triangles.push_back(polygon[k]);
      triangles.push_back(polygon[k + 1]);
    }
  };
  for (std::size_t i = 0; i + 1 < nu; ++i)
    for (std::size_t j = 0; j + 1 < nv; ++j) {
      const std::size_t corner[2][3] = {{i * nv + j, (i + 1) * nv + j, (i + 1) * nv + j + 1},
                                        {i * nv + j, (i + 1) * nv + j + 1, i * nv + j + 1}};
      for (const auto& tri : corner) {
        const glm::dvec2 uv[3] = {
            {us[tri[0] / nv], vs[tri[0] % nv]}, {us[tri[1] / nv], vs[tri[1] % nv]}, {us[tri[2] / nv], vs[tri[2] % nv]}};
        bool crossed = false;
        for (int e = 0; e < 3 && !trim.empty() && !crossed; ++e)
          crossed = next_crossing(trim, uv[e], uv[(e + 1) % 3], 0) <= 1;
        if (!crossed) {
          // Wholly on one side of every loop (corners may touch one): the centre decides.
          if (inside_trim(trim, (uv[0] + uv[1] + uv[2]) / 3.0))
            emit_polygon({grid[tri[0]], grid[tri[1]], grid[tri[2]]});
          continue;
        }
        // Walk the triangle's edges, adding the kept corners and every point where an edge crosses the trim.
        std::vector<std::uint32_t> polygon;
        for (int e = 0; e < 3; ++e) {
          const glm::dvec2 a = uv[e], b = uv[(e + 1) % 3];
          if (kept[tri[e]]) polygon.push_back(grid[tri[e]]);
          for (double t = next_crossing(trim, a, b, 0); t <= 1; t = next_crossing(trim, a, b, t)) {
            const glm::dvec2 q = a + t * (b - a);
            polygon.push_back(add_vertex(q.x, q.y));
          }
        }
        if (polygon.size() >= 3) emit_polygon(polygon);
      }
    }
  if (style == SurfaceStyle::fill) {
    mesh.begin(Primitive::triangles);
    mesh.indices = triangles;
    mesh.ranges.back().count = std::uint32_t(triangles.size());
  } else {
    for (std::size_t k = 0; k < triangles.size(); k += 3) {
      mesh.begin(Primitive::line_loop);
      for (int c = 0; c < 3; ++c) mesh.indices.push_back(triangles[k + c]);
      mesh.ranges.back().count = 3;
    }
  }
  return mesh;
}

}  // namespace glint::geometry
