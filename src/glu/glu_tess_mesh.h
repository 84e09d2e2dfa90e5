// The tessellator's planar subdivision: a half-edge mesh in the style of
// Guibas and Stolfi's quad-edge structure, as the SGI tessellator (libtess)
// keeps it. Every operation below changes the vertex, face and edge lists in
// the same order as libtess does, because the order of those lists decides
// which triangles, fans and strips come out.
#ifndef GLINT_GLU_TESS_MESH_H
#define GLINT_GLU_TESS_MESH_H

namespace glint::glu::tess {

struct HalfEdge;
struct ActiveRegion;

struct Vertex {
  Vertex* next = nullptr;  // circular list of all vertices
  Vertex* prev = nullptr;
  HalfEdge* an_edge = nullptr;  // a half-edge with this origin
  void* data = nullptr;         // the client's vertex data
  double coords[3] = {0, 0, 0};
  double s = 0, t = 0;  // projection onto the sweep plane
  long queue_handle = 0;
};

struct Face {
  Face* next = nullptr;  // circular list of all faces
  Face* prev = nullptr;
  HalfEdge* an_edge = nullptr;  // a half-edge with this left face
  Face* trail = nullptr;        // stack used while grouping triangles into strips and fans
  bool marked = false;
  bool inside = false;  // inside the polygon under the winding rule
};

// Half-edges come in pairs (EdgePair); `first` tells the pair's first half,
// the one the global edge list is threaded through.
struct HalfEdge {
  HalfEdge* next = nullptr;  // circular list of edges; prev is sym->next
  HalfEdge* sym = nullptr;   // the same edge, the other way
  HalfEdge* onext = nullptr;  // next edge counter-clockwise around the origin
  HalfEdge* lnext = nullptr;  // next edge counter-clockwise around the left face
  Vertex* org = nullptr;
  Face* lface = nullptr;
  ActiveRegion* active_region = nullptr;  // the sweep region with this upper edge
  int winding = 0;  // change in winding number crossing from the right face to the left
  bool first = true;

  Vertex* dst() const { return sym->org; }
  Face* rface() const { return sym->lface; }
  HalfEdge* oprev() const { return sym->lnext; }
  HalfEdge* lprev() const { return onext->sym; }
  HalfEdge* dprev() const { return lnext->sym; }
  HalfEdge* rprev() const { return sym->onext; }
  HalfEdge* dnext() const { return rprev()->sym; }
};

struct EdgePair {
  HalfEdge e;
  HalfEdge sym;
};

// The mesh owns its vertices, faces and edges; the destructor frees them all.
// Operations allocate before they change anything, so an allocation failure
// (std::bad_alloc) leaves the mesh consistent.
class Mesh {
 public:
  Mesh();
  ~Mesh();
  Mesh(const Mesh&) = delete;
  Mesh& operator=(const Mesh&) = delete;

  Vertex v_head;
  Face f_head;
  EdgePair e_head;

  // A new edge with two new vertices and one new face (a loop of its own).
  HalfEdge* make_edge();
  // Joins or splits the origin rings and face loops of a and b.
  void splice(HalfEdge* e_org, HalfEdge* e_dst);
  // Removes the edge, joining or splitting faces as needed.
  void remove(HalfEdge* e_del);
  // A new edge from e_org's destination to a new vertex, in e_org's left face.
  HalfEdge* add_edge_vertex(HalfEdge* e_org);
  // Splits e_org in two at a new vertex; returns the second half.
  HalfEdge* split_edge(HalfEdge* e_org);
  // A new edge from e_org's destination to e_dst's origin.
  HalfEdge* connect(HalfEdge* e_org, HalfEdge* e_dst);

 private:
  HalfEdge* new_edge_pair(HalfEdge* e_next);
  void kill_edge(HalfEdge* e_del);
};

}  // namespace glint::glu::tess

#endif  // GLINT_GLU_TESS_MESH_H
