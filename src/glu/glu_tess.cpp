// GLU's polygon tessellator: the API's state machine and vertex cache, the
// projection onto the sweep plane, the triangulation of the monotone regions
// the sweep leaves (glu_tess_sweep.cpp), and the output as fans, strips and
// lone triangles through the client's callbacks. Each stage keeps the SGI
// tessellator's order (see glu_tess.h).
#include "glu_tess.h"

#include <cmath>
#include <new>

namespace glint::glu::tess {
namespace {

double dot(const double u[3], const double v[3]) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; }

int long_axis(const double v[3]) {
  int i = 0;
  if (std::fabs(v[1]) > std::fabs(v[0])) i = 1;
  if (std::fabs(v[2]) > std::fabs(v[i])) i = 2;
  return i;
}

// The polygon's normal when the user gave none: the largest cross product of
// the longest extent with the vectors to every vertex.
void compute_normal(const Mesh& mesh, double norm[3]) {
  double max_val[3], min_val[3];
  const Vertex* max_vert[3] = {nullptr, nullptr, nullptr};
  const Vertex* min_vert[3] = {nullptr, nullptr, nullptr};
  for (int i = 0; i < 3; ++i) {
    max_val[i] = -2 * GLU_TESS_MAX_COORD;
    min_val[i] = 2 * GLU_TESS_MAX_COORD;
  }
  for (const Vertex* v = mesh.v_head.next; v != &mesh.v_head; v = v->next) {
    for (int i = 0; i < 3; ++i) {
      const double c = v->coords[i];
      if (c < min_val[i]) min_val[i] = c, min_vert[i] = v;
      if (c > max_val[i]) max_val[i] = c, max_vert[i] = v;
    }
  }
  int i = 0;
  if (max_val[1] - min_val[1] > max_val[0] - min_val[0]) i = 1;
  if (max_val[2] - min_val[2] > max_val[i] - min_val[i]) i = 2;
  if (min_val[i] >= max_val[i]) {  // all vertices coincide: any normal will do
    norm[0] = 0, norm[1] = 0, norm[2] = 1;
    return;
  }
  double max_len2 = 0;
  const Vertex* v1 = min_vert[i];
  const Vertex* v2 = max_vert[i];
  const double d1[3] = {v1->coords[0] - v2->coords[0], v1->coords[1] - v2->coords[1], v1->coords[2] - v2->coords[2]};
  for (const Vertex* v = mesh.v_head.next; v != &mesh.v_head; v = v->next) {
    const double d2[3] = {v->coords[0] - v2->coords[0], v->coords[1] - v2->coords[1], v->coords[2] - v2->coords[2]};
    const double t[3] = {d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2], d1[0] * d2[1] - d1[1] * d2[0]};
    const double len2 = t[0] * t[0] + t[1] * t[1] + t[2] * t[2];
    if (len2 > max_len2) {
      max_len2 = len2;
      norm[0] = t[0], norm[1] = t[1], norm[2] = t[2];
    }
  }
  if (max_len2 <= 0) {  // all on one line
    norm[0] = norm[1] = norm[2] = 0;
    norm[long_axis(d1)] = 1;
  }
}

// With a computed normal, the contours' signed area decides its sign: flip t
// so that the polygon winds counter-clockwise.
void check_orientation(GLUtesselator& tess) {
  Mesh& mesh = *tess.mesh;
  double area = 0;
  for (const Face* f = mesh.f_head.next; f != &mesh.f_head; f = f->next) {
    const HalfEdge* e = f->an_edge;
    if (e->winding <= 0) continue;
    do {
      area += (e->org->s - e->dst()->s) * (e->org->t + e->dst()->t);
      e = e->lnext;
    } while (e != f->an_edge);
  }
  if (area < 0) {
    for (Vertex* v = mesh.v_head.next; v != &mesh.v_head; v = v->next) v->t = -v->t;
    for (double& c : tess.t_unit) c = -c;
  }
}

// Triangulates one monotone inside region by walking its upper and lower
// chains from the left, as libtess does.
void tessellate_mono_region(Mesh& mesh, Face* face) {
  HalfEdge* up = face->an_edge;
  for (; vert_leq(up->dst(), up->org); up = up->lprev()) {
  }
  for (; vert_leq(up->org, up->dst()); up = up->lnext) {
  }
  HalfEdge* lo = up->lprev();
  auto goes_left = [](const HalfEdge* e) { return vert_leq(e->dst(), e->org); };
  auto goes_right = [](const HalfEdge* e) { return vert_leq(e->org, e->dst()); };
  while (up->lnext != lo) {
    if (vert_leq(up->dst(), lo->org)) {
      // up->dst is on the left: make triangles from lo->org.
      while (lo->lnext != up && (goes_left(lo->lnext) || edge_sign(lo->org, lo->dst(), lo->lnext->dst()) <= 0)) {
        lo = mesh.connect(lo->lnext, lo)->sym;
      }
      lo = lo->lprev();
    } else {
      // lo->org is on the left: make triangles from up->dst.
      while (lo->lnext != up && (goes_right(up->lprev()) || edge_sign(up->dst(), up->org, up->lprev()->org) >= 0)) {
        up = mesh.connect(up, up->lprev())->sym;
      }
      up = up->lnext;
    }
  }
  // The rest is a fan from the rightmost vertex.
  while (lo->lnext->lnext != up) lo = mesh.connect(lo->lnext, lo)->sym;
}

// Greedy strips and fans (libtess's render.c): from each unmarked inside
// face, try fans and strips around its three edges and keep the longest;
// faces no group takes become lone triangles, drawn together at the end.
struct FaceCount {
  long size = 0;
  HalfEdge* e_start = nullptr;
  enum class Kind { triangle, fan, strip } kind = Kind::triangle;
};

bool is_marked(const Face* f) { return !f->inside || f->marked; }

void add_to_trail(Face* f, Face*& trail) {
  f->trail = trail;
  trail = f;
  f->marked = true;
}

void free_trail(Face* trail) {
  while (trail != nullptr) {
    trail->marked = false;
    trail = trail->trail;
  }
}

FaceCount maximum_fan(HalfEdge* e_orig) {
  FaceCount count;
  count.kind = FaceCount::Kind::fan;
  Face* trail = nullptr;
  HalfEdge* e = e_orig;
  for (; !is_marked(e->lface); e = e->onext) {
    add_to_trail(e->lface, trail);
    ++count.size;
  }
  for (e = e_orig; !is_marked(e->rface()); e = e->oprev()) {
    add_to_trail(e->rface(), trail);
    ++count.size;
  }
  count.e_start = e;
  free_trail(trail);
  return count;
}

FaceCount maximum_strip(HalfEdge* e_orig) {
  FaceCount count;
  count.kind = FaceCount::Kind::strip;
  long head_size = 0, tail_size = 0;
  Face* trail = nullptr;
  HalfEdge* e = e_orig;
  for (; !is_marked(e->lface); ++tail_size, e = e->onext) {
    add_to_trail(e->lface, trail);
    ++tail_size;
    e = e->dprev();
    if (is_marked(e->lface)) break;
    add_to_trail(e->lface, trail);
  }
  HalfEdge* e_tail = e;
  for (e = e_orig; !is_marked(e->rface()); ++head_size, e = e->dnext()) {
    add_to_trail(e->rface(), trail);
    ++head_size;
    e = e->oprev();
    if (is_marked(e->rface())) break;
    add_to_trail(e->rface(), trail);
  }
  HalfEdge* e_head = e;
  count.size = tail_size + head_size;
  if (tail_size % 2 == 0) {
    count.e_start = e_tail->sym;
  } else if (head_size % 2 == 0) {
    count.e_start = e_head;
  } else {
    // Both ends odd: a strip must start with its first edge the right way
    // round, so drop the first triangle.
    --count.size;
    count.e_start = e_head->onext;
  }
  free_trail(trail);
  return count;
}

void render_fan(const GLUtesselator& tess, HalfEdge* e) {
  tess.call_begin(GL_TRIANGLE_FAN);
  tess.call_vertex(e->org->data);
  tess.call_vertex(e->dst()->data);
  while (!is_marked(e->lface)) {
    e->lface->marked = true;
    e = e->onext;
    tess.call_vertex(e->dst()->data);
  }
  tess.call_end();
}

void render_strip(const GLUtesselator& tess, HalfEdge* e) {
  tess.call_begin(GL_TRIANGLE_STRIP);
  tess.call_vertex(e->org->data);
  tess.call_vertex(e->dst()->data);
  while (!is_marked(e->lface)) {
    e->lface->marked = true;
    e = e->dprev();
    tess.call_vertex(e->org->data);
    if (is_marked(e->lface)) break;
    e->lface->marked = true;
    e = e->onext;
    tess.call_vertex(e->dst()->data);
  }
  tess.call_end();
}

void render_lonely_triangles(const GLUtesselator& tess, Face* f) {
  int edge_state = -1;  // forces the first edge flag out
  tess.call_begin(GL_TRIANGLES);
  for (; f != nullptr; f = f->trail) {
    HalfEdge* e = f->an_edge;
    do {
      if (tess.flag_boundary) {
        // The edge flag says whether the edge to the next vertex is on the boundary.
        const int new_state = e->rface()->inside ? 0 : 1;
        if (edge_state != new_state) {
          edge_state = new_state;
          tess.call_edge_flag(static_cast<GLboolean>(edge_state));
        }
      }
      tess.call_vertex(e->org->data);
      e = e->lnext;
    } while (e != f->an_edge);
  }
  tess.call_end();
}

// The fan normal of the cached contour: with `check` false, accumulates the
// fan's cross products into norm; with it true, returns the sign of the
// fan's triangles along norm, 0 if all are degenerate, or 2 if they disagree.
constexpr int sign_inconsistent = 2;
int cache_normal(const GLUtesselator& tess, double norm[3], bool check) {
  const GLUtesselator::CachedVertex* v0 = tess.cache.data();
  const GLUtesselator::CachedVertex* vn = v0 + tess.cache_count;
  int sign = 0;
  if (!check) norm[0] = norm[1] = norm[2] = 0.0;
  const GLUtesselator::CachedVertex* vc = v0 + 1;
  double xc = vc->coords[0] - v0->coords[0];
  double yc = vc->coords[1] - v0->coords[1];
  double zc = vc->coords[2] - v0->coords[2];
  while (++vc < vn) {
    const double xp = xc, yp = yc, zp = zc;
    xc = vc->coords[0] - v0->coords[0];
    yc = vc->coords[1] - v0->coords[1];
    zc = vc->coords[2] - v0->coords[2];
    const double n[3] = {yp * zc - zp * yc, zp * xc - xp * zc, xp * yc - yp * xc};
    const double d = n[0] * norm[0] + n[1] * norm[1] + n[2] * norm[2];
    if (!check) {
      // Reverse triangles going the other way, so that a concave polygon
      // still gets a normal pointing towards most of it.
      if (d >= 0) {
        norm[0] += n[0], norm[1] += n[1], norm[2] += n[2];
      } else {
        norm[0] -= n[0], norm[1] -= n[1], norm[2] -= n[2];
      }
    } else if (d != 0) {
      if (d > 0) {
        if (sign < 0) return sign_inconsistent;
        sign = 1;
      } else {
        if (sign > 0) return sign_inconsistent;
        sign = -1;
      }
    }
  }
  return sign;
}

}  // namespace

void project_polygon(GLUtesselator& tess) {
  Mesh& mesh = *tess.mesh;
  double norm[3] = {tess.normal[0], tess.normal[1], tess.normal[2]};
  bool computed_normal = false;
  if (norm[0] == 0 && norm[1] == 0 && norm[2] == 0) {
    compute_normal(mesh, norm);
    computed_normal = true;
  }
  // Project along the normal's longest axis, which is better numerically
  // than projecting onto the exact plane.
  const int i = long_axis(norm);
  tess.s_unit[i] = 0;
  tess.s_unit[(i + 1) % 3] = 1.0;
  tess.s_unit[(i + 2) % 3] = 0.0;
  tess.t_unit[i] = 0;
  tess.t_unit[(i + 1) % 3] = norm[i] > 0 ? -0.0 : 0.0;
  tess.t_unit[(i + 2) % 3] = norm[i] > 0 ? 1.0 : -1.0;
  for (Vertex* v = mesh.v_head.next; v != &mesh.v_head; v = v->next) {
    v->s = dot(v->coords, tess.s_unit);
    v->t = dot(v->coords, tess.t_unit);
  }
  if (computed_normal) check_orientation(tess);
}

void tessellate_interior(Mesh& mesh) {
  for (Face* f = mesh.f_head.next, *next = nullptr; f != &mesh.f_head; f = next) {
    next = f->next;  // the new faces go before f, so they are not visited
    if (f->inside) tessellate_mono_region(mesh, f);
  }
}

void keep_only_boundary(Mesh& mesh) {
  for (HalfEdge* e = mesh.e_head.e.next, *e_next = nullptr; e != &mesh.e_head.e; e = e_next) {
    e_next = e->next;
    if (e->rface()->inside != e->lface->inside) {
      e->winding = e->lface->inside ? 1 : -1;
    } else {
      mesh.remove(e);
    }
  }
}

void render_mesh(GLUtesselator& tess, Mesh& mesh) {
  Face* lonely_triangles = nullptr;
  for (Face* f = mesh.f_head.next; f != &mesh.f_head; f = f->next) f->marked = false;
  for (Face* f = mesh.f_head.next; f != &mesh.f_head; f = f->next) {
    if (!f->inside || f->marked) continue;
    HalfEdge* e = f->an_edge;
    FaceCount best;
    best.size = 1;
    best.e_start = e;
    if (!tess.flag_boundary) {
      for (const FaceCount& candidate : {maximum_fan(e), maximum_fan(e->lnext), maximum_fan(e->lprev()),
                                         maximum_strip(e), maximum_strip(e->lnext), maximum_strip(e->lprev())}) {
        if (candidate.size > best.size) best = candidate;
      }
    }
    switch (best.kind) {
      case FaceCount::Kind::fan: render_fan(tess, best.e_start); break;
      case FaceCount::Kind::strip: render_strip(tess, best.e_start); break;
      case FaceCount::Kind::triangle: add_to_trail(best.e_start->lface, lonely_triangles); break;
    }
  }
  if (lonely_triangles != nullptr) render_lonely_triangles(tess, lonely_triangles);
}

void render_boundary(GLUtesselator& tess, Mesh& mesh) {
  for (Face* f = mesh.f_head.next; f != &mesh.f_head; f = f->next) {
    if (!f->inside) continue;
    tess.call_begin(GL_LINE_LOOP);
    HalfEdge* e = f->an_edge;
    do {
      tess.call_vertex(e->org->data);
      e = e->lnext;
    } while (e != f->an_edge);
    tess.call_end();
  }
}

bool render_cache(GLUtesselator& tess) {
  if (tess.cache_count < 3) return true;  // degenerate contour: nothing to draw
  double norm[3] = {tess.normal[0], tess.normal[1], tess.normal[2]};
  if (norm[0] == 0 && norm[1] == 0 && norm[2] == 0) cache_normal(tess, norm, false);
  const int sign = cache_normal(tess, norm, true);
  if (sign == sign_inconsistent) return false;  // not convex: sweep it
  if (sign == 0) return true;                   // all triangles degenerate
  switch (tess.winding_rule) {
    case GLU_TESS_WINDING_POSITIVE:
      if (sign < 0) return true;
      break;
    case GLU_TESS_WINDING_NEGATIVE:
      if (sign > 0) return true;
      break;
    case GLU_TESS_WINDING_ABS_GEQ_TWO: return true;
    default: break;
  }
  tess.call_begin(tess.boundary_only ? GL_LINE_LOOP : tess.cache_count > 3 ? GL_TRIANGLE_FAN : GL_TRIANGLES);
  const GLUtesselator::CachedVertex* v0 = tess.cache.data();
  tess.call_vertex(v0->data);
  if (sign > 0) {
    for (int i = 1; i < tess.cache_count; ++i) tess.call_vertex(tess.cache[std::size_t(i)].data);
  } else {
    for (int i = tess.cache_count - 1; i > 0; --i) tess.call_vertex(tess.cache[std::size_t(i)].data);
  }
  tess.call_end();
  return true;
}

}  // namespace glint::glu::tess

namespace {

using glint::glu::tess::HalfEdge;
using glint::glu::tess::Mesh;
using State = GLUtesselator::State;

// Appends a vertex to the contour being built: the first one is a self-loop,
// the next ones split the loop's last edge.
void add_vertex(GLUtesselator& tess, const double coords[3], void* data) {
  HalfEdge* e = tess.last_edge;
  if (e == nullptr) {
    e = tess.mesh->make_edge();
    tess.mesh->splice(e, e->sym);
  } else {
    tess.mesh->split_edge(e);
    e = e->lnext;
  }
  e->org->data = data;
  for (int i = 0; i < 3; ++i) e->org->coords[i] = coords[i];
  // Each contour edge adds 1 to the winding number of the region on its left.
  e->winding = 1;
  e->sym->winding = -1;
  tess.last_edge = e;
}

void empty_cache(GLUtesselator& tess) {
  tess.mesh = std::make_unique<Mesh>();
  for (int i = 0; i < tess.cache_count; ++i) {
    const GLUtesselator::CachedVertex& v = tess.cache[std::size_t(i)];
    add_vertex(tess, v.coords, v.data);
  }
  tess.cache_count = 0;
  tess.empty_cache = false;
}

void make_dormant(GLUtesselator& tess) {
  tess.mesh.reset();
  tess.state = State::dormant;
  tess.last_edge = nullptr;
}

// A call out of order reports what is missing and does it, as libtess does;
// a missing gluTessEndPolygon discards the polygon.
void goto_state(GLUtesselator& tess, State target) {
  while (tess.state != target) {
    if (tess.state < target) {
      if (tess.state == State::dormant) {
        tess.call_error(GLU_TESS_MISSING_BEGIN_POLYGON);
        gluTessBeginPolygon(&tess, nullptr);
      } else {
        tess.call_error(GLU_TESS_MISSING_BEGIN_CONTOUR);
        gluTessBeginContour(&tess);
      }
    } else {
      if (tess.state == State::in_contour) {
        tess.call_error(GLU_TESS_MISSING_END_CONTOUR);
        gluTessEndContour(&tess);
      } else {
        tess.call_error(GLU_TESS_MISSING_END_POLYGON);
        make_dormant(tess);
      }
    }
  }
}

void require_state(GLUtesselator& tess, State state) {
  if (tess.state != state) goto_state(tess, state);
}

template <typename Function>
Function callback_cast(_GLUfuncptr fn) {
  return reinterpret_cast<Function>(fn);
}

}  // namespace

GLUtesselator* gluNewTess() { return new (std::nothrow) GLUtesselator; }

void gluDeleteTess(GLUtesselator* tess) {
  if (tess == nullptr) return;
  require_state(*tess, State::dormant);
  delete tess;
}

void gluTessProperty(GLUtesselator* tess, GLenum which, GLdouble value) {
  if (tess == nullptr) return;
  switch (which) {
    case GLU_TESS_TOLERANCE:
      if (!(value >= 0.0 && value <= 1.0)) break;
      tess->relative_tolerance = value;
      return;
    case GLU_TESS_WINDING_RULE:
      // libtess lets an integer that is no winding rule fall through to
      // GLU_TESS_BOUNDARY_ONLY; glint reports it as GLU 1.3 says.
      if (value == GLU_TESS_WINDING_ODD || value == GLU_TESS_WINDING_NONZERO || value == GLU_TESS_WINDING_POSITIVE ||
          value == GLU_TESS_WINDING_NEGATIVE || value == GLU_TESS_WINDING_ABS_GEQ_TWO) {
        tess->winding_rule = static_cast<GLenum>(value);
        return;
      }
      break;
    case GLU_TESS_BOUNDARY_ONLY: tess->boundary_only = value != 0; return;
    default: tess->call_error(GLU_INVALID_ENUM); return;
  }
  tess->call_error(GLU_INVALID_VALUE);
}

void gluGetTessProperty(GLUtesselator* tess, GLenum which, GLdouble* value) {
  if (tess == nullptr || value == nullptr) return;
  switch (which) {
    case GLU_TESS_TOLERANCE: *value = tess->relative_tolerance; break;
    case GLU_TESS_WINDING_RULE: *value = tess->winding_rule; break;
    case GLU_TESS_BOUNDARY_ONLY: *value = tess->boundary_only ? 1.0 : 0.0; break;
    default:
      *value = 0.0;
      tess->call_error(GLU_INVALID_ENUM);
      break;
  }
}

void gluTessNormal(GLUtesselator* tess, GLdouble x, GLdouble y, GLdouble z) {
  if (tess == nullptr) return;
  tess->normal[0] = x;
  tess->normal[1] = y;
  tess->normal[2] = z;
}

void gluTessCallback(GLUtesselator* tess, GLenum which, _GLUfuncptr fn) {
  if (tess == nullptr) return;
  switch (which) {
    case GLU_TESS_BEGIN: tess->begin = callback_cast<decltype(tess->begin)>(fn); return;
    case GLU_TESS_BEGIN_DATA: tess->begin_data = callback_cast<decltype(tess->begin_data)>(fn); return;
    case GLU_TESS_EDGE_FLAG:
      tess->edge_flag = callback_cast<decltype(tess->edge_flag)>(fn);
      tess->flag_boundary = fn != nullptr;  // flagged edges need separate triangles
      return;
    case GLU_TESS_EDGE_FLAG_DATA:
      tess->edge_flag_data = callback_cast<decltype(tess->edge_flag_data)>(fn);
      tess->flag_boundary = fn != nullptr;
      return;
    case GLU_TESS_VERTEX: tess->vertex = callback_cast<decltype(tess->vertex)>(fn); return;
    case GLU_TESS_VERTEX_DATA: tess->vertex_data = callback_cast<decltype(tess->vertex_data)>(fn); return;
    case GLU_TESS_END: tess->end = callback_cast<decltype(tess->end)>(fn); return;
    case GLU_TESS_END_DATA: tess->end_data = callback_cast<decltype(tess->end_data)>(fn); return;
    case GLU_TESS_ERROR: tess->error = callback_cast<decltype(tess->error)>(fn); return;
    case GLU_TESS_ERROR_DATA: tess->error_data = callback_cast<decltype(tess->error_data)>(fn); return;
    case GLU_TESS_COMBINE: tess->combine = callback_cast<decltype(tess->combine)>(fn); return;
    case GLU_TESS_COMBINE_DATA: tess->combine_data = callback_cast<decltype(tess->combine_data)>(fn); return;
    default: tess->call_error(GLU_INVALID_ENUM); return;
  }
}

void gluTessBeginPolygon(GLUtesselator* tess, GLvoid* data) {
  if (tess == nullptr) return;
  require_state(*tess, State::dormant);
  tess->state = State::in_polygon;
  tess->cache_count = 0;
  tess->empty_cache = false;
  tess->mesh.reset();
  tess->polygon_data = data;
}

void gluTessBeginContour(GLUtesselator* tess) {
  if (tess == nullptr) return;
  require_state(*tess, State::in_polygon);
  tess->state = State::in_contour;
  tess->last_edge = nullptr;
  // Only a polygon's first contour may stay in the cache.
  if (tess->cache_count > 0) tess->empty_cache = true;
}

void gluTessVertex(GLUtesselator* tess, GLdouble* location, GLvoid* data) {
  if (tess == nullptr) return;
  require_state(*tess, State::in_contour);
  if (location == nullptr || std::isnan(location[0]) || std::isnan(location[1]) || std::isnan(location[2])) {
    // libtess would sweep a NaN into undefined comparisons; glint refuses the vertex.
    tess->call_error(GLU_INVALID_VALUE);
    return;
  }
  try {
    if (tess->empty_cache) {
      empty_cache(*tess);
      tess->last_edge = nullptr;
    }
    bool too_large = false;
    double clamped[3];
    for (int i = 0; i < 3; ++i) {
      double x = location[i];
      if (x < -GLU_TESS_MAX_COORD) x = -GLU_TESS_MAX_COORD, too_large = true;
      if (x > GLU_TESS_MAX_COORD) x = GLU_TESS_MAX_COORD, too_large = true;
      clamped[i] = x;
    }
    if (too_large) tess->call_error(GLU_TESS_COORD_TOO_LARGE);
    if (tess->mesh == nullptr) {
      if (tess->cache_count < GLUtesselator::max_cache) {
        GLUtesselator::CachedVertex& v = tess->cache[std::size_t(tess->cache_count++)];
        for (int i = 0; i < 3; ++i) v.coords[i] = clamped[i];
        v.data = data;
        return;
      }
      empty_cache(*tess);
    }
    add_vertex(*tess, clamped, data);
  } catch (const std::bad_alloc&) {
    tess->call_error(GLU_OUT_OF_MEMORY);
  }
}

void gluTessEndContour(GLUtesselator* tess) {
  if (tess == nullptr) return;
  require_state(*tess, State::in_contour);
  tess->state = State::in_polygon;
}

void gluTessEndPolygon(GLUtesselator* tess) {
  if (tess == nullptr) return;
  namespace tessellator = glint::glu::tess;
  try {
    require_state(*tess, State::in_polygon);
    tess->state = State::dormant;
    bool done = false;
    if (tess->mesh == nullptr) {
      // One small contour: a convex one is drawn as a fan straight away.
      if (!tess->flag_boundary && tessellator::render_cache(*tess)) done = true;
      if (!done) empty_cache(*tess);
    }
    if (!done) {
      tessellator::project_polygon(*tess);
      tessellator::compute_interior(*tess);
      if (!tess->fatal_error) {
        if (tess->boundary_only) {
          tessellator::keep_only_boundary(*tess->mesh);
        } else {
          tessellator::tessellate_interior(*tess->mesh);
        }
        if (tess->renders()) {
          if (tess->boundary_only) {
            tessellator::render_boundary(*tess, *tess->mesh);
          } else {
            tessellator::render_mesh(*tess, *tess->mesh);
          }
        }
      }
    }
  } catch (const std::bad_alloc&) {
    tess->call_error(GLU_OUT_OF_MEMORY);
  }
  tess->mesh.reset();
  tess->last_edge = nullptr;
  tess->polygon_data = nullptr;
}

// GLU 1.0's polygon calls, on top of the 1.2 ones; the contour type is ignored.
void gluBeginPolygon(GLUtesselator* tess) {
  gluTessBeginPolygon(tess, nullptr);
  gluTessBeginContour(tess);
}

void gluNextContour(GLUtesselator* tess, GLenum /*type*/) {
  gluTessEndContour(tess);
  gluTessBeginContour(tess);
}

void gluEndPolygon(GLUtesselator* tess) {
  gluTessEndContour(tess);
  gluTessEndPolygon(tess);
}
