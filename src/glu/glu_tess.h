// GLU's polygon tessellator, the state the API, the sweep and the output
// stages share. The algorithm is the SGI tessellator's (libtess, which Mesa's
// GLU ships): project onto a plane, sweep a line across the vertices to cut
// the arrangement of contours into monotone regions marked inside or outside
// by the winding rule, triangulate the inside regions, and hand the triangles
// out as fans, strips and lone triangles found greedily. Each stage follows
// libtess's order of operations and tie-breaking, so the same input gives the
// same primitives and the same vertex order as Mesa's GLU.
#ifndef GLINT_GLU_TESS_H
#define GLINT_GLU_TESS_H

#include <GL/glu.h>

#include <array>
#include <memory>

#include "glu_tess_mesh.h"

class GLUtesselator {
 public:
  enum class State { dormant, in_polygon, in_contour };

  // Contours of up to this many vertices, the polygon's only one, are kept
  // aside and drawn as one fan when convex, without building a mesh.
  static constexpr int max_cache = 100;
  struct CachedVertex {
    double coords[3];
    void* data;
  };

  State state = State::dormant;
  glint::glu::tess::HalfEdge* last_edge = nullptr;  // the contour being built
  std::unique_ptr<glint::glu::tess::Mesh> mesh;

  double normal[3] = {0, 0, 0};  // user's normal; all zero means compute it
  double s_unit[3] = {0, 0, 0};
  double t_unit[3] = {0, 0, 0};
  double relative_tolerance = 0;
  GLenum winding_rule = GLU_TESS_WINDING_ODD;
  bool fatal_error = false;  // an intersection needed a combine callback and had none
  bool boundary_only = false;
  bool flag_boundary = false;  // an edge-flag callback is set: lone triangles only

  std::array<CachedVertex, max_cache> cache{};
  int cache_count = 0;
  bool empty_cache = false;  // a second contour began: move the cache into the mesh

  void* polygon_data = nullptr;
  void(GLAPIENTRY* begin)(GLenum) = nullptr;
  void(GLAPIENTRY* edge_flag)(GLboolean) = nullptr;
  void(GLAPIENTRY* vertex)(void*) = nullptr;
  void(GLAPIENTRY* end)() = nullptr;
  void(GLAPIENTRY* error)(GLenum) = nullptr;
  void(GLAPIENTRY* combine)(GLdouble[3], void* [4], GLfloat[4], void**) = nullptr;
  void(GLAPIENTRY* begin_data)(GLenum, void*) = nullptr;
  void(GLAPIENTRY* edge_flag_data)(GLboolean, void*) = nullptr;
  void(GLAPIENTRY* vertex_data)(void*, void*) = nullptr;
  void(GLAPIENTRY* end_data)(void*) = nullptr;
  void(GLAPIENTRY* error_data)(GLenum, void*) = nullptr;
  void(GLAPIENTRY* combine_data)(GLdouble[3], void* [4], GLfloat[4], void**, void*) = nullptr;

  // The *_DATA form of a callback, when set, is called instead of the plain one.
  void call_begin(GLenum type) const {
    if (begin_data != nullptr) begin_data(type, polygon_data);
    else if (begin != nullptr) begin(type);
  }
  void call_edge_flag(GLboolean flag) const {
    if (edge_flag_data != nullptr) edge_flag_data(flag, polygon_data);
    else if (edge_flag != nullptr) edge_flag(flag);
  }
  void call_vertex(void* data) const {
    if (vertex_data != nullptr) vertex_data(data, polygon_data);
    else if (vertex != nullptr) vertex(data);
  }
  void call_end() const {
    if (end_data != nullptr) end_data(polygon_data);
    else if (end != nullptr) end();
  }
  void call_error(GLenum code) const {
    if (error_data != nullptr) error_data(code, polygon_data);
    else if (error != nullptr) error(code);
  }
  void call_combine(GLdouble coords[3], void* data[4], GLfloat weights[4], void** out) const {
    if (combine_data != nullptr) combine_data(coords, data, weights, out, polygon_data);
    else if (combine != nullptr) combine(coords, data, weights, out);
  }
  bool renders() const {
    return begin != nullptr || end != nullptr || vertex != nullptr || edge_flag != nullptr || begin_data != nullptr ||
           end_data != nullptr || vertex_data != nullptr || edge_flag_data != nullptr;
  }
};

namespace glint::glu::tess {

// Lexicographic order on the sweep plane: s first, then t.
inline bool vert_eq(const Vertex* u, const Vertex* v) { return u->s == v->s && u->t == v->t; }
inline bool vert_leq(const Vertex* u, const Vertex* v) { return u->s < v->s || (u->s == v->s && u->t <= v->t); }
// For u <= v <= w: a number with the sign of v's t-distance above the
// segment uw at v's s (zero for a vertical segment).
inline double edge_sign(const Vertex* u, const Vertex* v, const Vertex* w) {
  const double gap_l = v->s - u->s, gap_r = w->s - v->s;
  if (gap_l + gap_r > 0) return (v->t - w->t) * gap_l + (v->t - u->t) * gap_r;
  return 0;
}

// Projects the vertices onto the sweep plane (tess.s_unit, t_unit), computing
// the normal from the vertices when the user gave none.
void project_polygon(GLUtesselator& tess);
// The sweep: splits the mesh into monotone regions, each marked inside or
// not; merges coincident vertices and splits edges at their intersections,
// calling the combine callback for each new vertex.
void compute_interior(GLUtesselator& tess);
// Triangulates every inside region of the swept mesh.
void tessellate_interior(Mesh& mesh);
// For boundary-only output: keeps only the edges between inside and outside.
void keep_only_boundary(Mesh& mesh);
// Output through the callbacks.
void render_mesh(GLUtesselator& tess, Mesh& mesh);
void render_boundary(GLUtesselator& tess, Mesh& mesh);
// The single-contour fast path; false when the contour is not convex and
// must go through the sweep.
bool render_cache(GLUtesselator& tess);

}  // namespace glint::glu::tess

#endif  // GLINT_GLU_TESS_H
