// The tessellator's half-edge mesh operations (see glu_tess_mesh.h).
#include "glu_tess_mesh.h"

#include <memory>

namespace glint::glu::tess {
namespace {

// Exchanges the origin rings of a and b (and so the left-face loops of their
// predecessors): the primitive every mesh operation is built from.
void splice_rings(HalfEdge* a, HalfEdge* b) {
  HalfEdge* a_onext = a->onext;
  HalfEdge* b_onext = b->onext;
  a_onext->sym->lnext = b;
  b_onext->sym->lnext = a;
  a->onext = b_onext;
  b->onext = a_onext;
}

// Links v into the vertex list before v_next as the origin of e_orig's ring.
void attach_vertex(Vertex* v, HalfEdge* e_orig, Vertex* v_next) {
  Vertex* v_prev = v_next->prev;
  v->prev = v_prev;
  v_prev->next = v;
  v->next = v_next;
  v_next->prev = v;
  v->an_edge = e_orig;
  v->data = nullptr;
  HalfEdge* e = e_orig;
  do {
    e->org = v;
    e = e->onext;
  } while (e != e_orig);
}

// Links f into the face list before f_next as the left face of e_orig's loop;
// a face split off another keeps its inside flag.
void attach_face(Face* f, HalfEdge* e_orig, Face* f_next) {
  Face* f_prev = f_next->prev;
  f->prev = f_prev;
  f_prev->next = f;
  f->next = f_next;
  f_next->prev = f;
  f->an_edge = e_orig;
  f->trail = nullptr;
  f->marked = false;
  f->inside = f_next->inside;
  HalfEdge* e = e_orig;
  do {
    e->lface = f;
    e = e->lnext;
  } while (e != e_orig);
}

void kill_vertex(Vertex* v_del, Vertex* new_org) {
  HalfEdge* e_start = v_del->an_edge;
  HalfEdge* e = e_start;
  do {
    e->org = new_org;
    e = e->onext;
  } while (e != e_start);
  v_del->prev->next = v_del->next;
  v_del->next->prev = v_del->prev;
  delete v_del;
}

void kill_face(Face* f_del, Face* new_lface) {
  HalfEdge* e_start = f_del->an_edge;
  HalfEdge* e = e_start;
  do {
    e->lface = new_lface;
    e = e->lnext;
  } while (e != e_start);
  f_del->prev->next = f_del->next;
  f_del->next->prev = f_del->prev;
  delete f_del;
}

// Relabelling a face loop costs its length, and the loop libtess relabels
// is at times the polygon's whole unprocessed outline, which made large
// polygons quadratic. Splits and joins below relabel the shorter of the two
// loops instead, and move the Face objects in the list so that the list, each
// loop's face attributes and the face each edge names are as libtess's would
// be; only which object stands for which face differs. True when a's loop is
// longer than b's and b's has at least two edges (the two-edge faces that
// remove_degenerate_faces deletes stay the ones deleted, keeping its loop
// over the list safe). Walks both loops together: the cost is the shorter.
bool first_loop_longer(const HalfEdge* a, const HalfEdge* b) {
  const HalfEdge* ea = a;
  const HalfEdge* eb = b;
  for (int steps = 1;; ++steps) {
    ea = ea->lnext;
    eb = eb->lnext;
    if (ea == a) return false;
    if (eb == b) return steps >= 2;
  }
}

void relabel_loop(HalfEdge* e_start, Face* f) {
  HalfEdge* e = e_start;
  do {
    e->lface = f;
    e = e->lnext;
  } while (e != e_start);
}

void unlink_face(Face* f) {
  f->prev->next = f->next;
  f->next->prev = f->prev;
}

void link_face_after(Face* f, Face* f_prev) {
  f->prev = f_prev;
  f->next = f_prev->next;
  f_prev->next->prev = f;
  f_prev->next = f;
}

// libtess's attach_face(g, e_new_loop, f) after a loop of f split in two:
// g becomes the face of e_new_loop's loop, before f in the list.
void split_face(Face* g, HalfEdge* e_new_loop, Face* f, HalfEdge* e_other_loop) {
  if (!first_loop_longer(e_new_loop, e_other_loop)) {
    attach_face(g, e_new_loop, f);
    return;
  }
  // g takes f's place and attributes and the other loop; f becomes the new face.
  link_face_after(g, f);
  g->an_edge = f->an_edge;
  g->trail = f->trail;
  g->marked = f->marked;
  g->inside = f->inside;
  relabel_loop(e_other_loop, g);
  f->an_edge = e_new_loop;
  f->trail = nullptr;
  f->marked = false;
}

// libtess's kill_face(f_del, f_keep) before two separate loops join.
void join_faces(Face* f_del, Face* f_keep) {
  if (!first_loop_longer(f_del->an_edge, f_keep->an_edge)) {
    kill_face(f_del, f_keep);
    return;
  }
  // f_del takes f_keep's place and attributes and its loop; f_keep goes.
  unlink_face(f_del);
  link_face_after(f_del, f_keep);
  unlink_face(f_keep);
  f_del->an_edge = f_keep->an_edge;
  f_del->trail = f_keep->trail;
  f_del->marked = f_keep->marked;
  f_del->inside = f_keep->inside;
  relabel_loop(f_keep->an_edge, f_del);
  delete f_keep;
}

}  // namespace

Mesh::Mesh() {
  v_head.next = v_head.prev = &v_head;
  f_head.next = f_head.prev = &f_head;
  HalfEdge* e = &e_head.e;
  HalfEdge* e_sym = &e_head.sym;
  e->next = e;
  e->sym = e_sym;
  e_sym->next = e_sym;
  e_sym->sym = e;
  e_sym->first = false;
}

Mesh::~Mesh() {
  for (Face* f = f_head.next; f != &f_head;) {
    Face* next = f->next;
    delete f;
    f = next;
  }
  for (Vertex* v = v_head.next; v != &v_head;) {
    Vertex* next = v->next;
    delete v;
    v = next;
  }
  for (HalfEdge* e = e_head.e.next; e != &e_head.e;) {
    HalfEdge* next = e->next;
    delete reinterpret_cast<EdgePair*>(e);
    e = next;
  }
}

// A new edge pair, linked into the edge list before e_next's pair.
HalfEdge* Mesh::new_edge_pair(HalfEdge* e_next) {
  auto* pair = new EdgePair;
  HalfEdge* e = &pair->e;
  HalfEdge* e_sym = &pair->sym;
  if (!e_next->first) e_next = e_next->sym;
  HalfEdge* e_prev = e_next->sym->next;
  e_sym->next = e_prev;
  e_prev->sym->next = e;
  e->next = e_next;
  e_next->sym->next = e_sym;
  e->sym = e_sym;
  e->onext = e;
  e->lnext = e_sym;
  e_sym->sym = e;
  e_sym->onext = e_sym;
  e_sym->lnext = e;
  e_sym->first = false;
  return e;
}

void Mesh::kill_edge(HalfEdge* e_del) {
  if (!e_del->first) e_del = e_del->sym;
  HalfEdge* e_next = e_del->next;
  HalfEdge* e_prev = e_del->sym->next;
  e_next->sym->next = e_prev;
  e_prev->sym->next = e_next;
  delete reinterpret_cast<EdgePair*>(e_del);
}

HalfEdge* Mesh::make_edge() {
  auto v1 = std::make_unique<Vertex>();
  auto v2 = std::make_unique<Vertex>();
  auto f = std::make_unique<Face>();
  HalfEdge* e = new_edge_pair(&e_head.e);
  attach_vertex(v1.release(), e, &v_head);
  attach_vertex(v2.release(), e->sym, &v_head);
  attach_face(f.release(), e, &f_head);
  return e;
}

void Mesh::splice(HalfEdge* e_org, HalfEdge* e_dst) {
  if (e_org == e_dst) return;
  const bool joining_vertices = e_dst->org != e_org->org;
  const bool joining_loops = e_dst->lface != e_org->lface;
  std::unique_ptr<Vertex> new_vertex = joining_vertices ? nullptr : std::make_unique<Vertex>();
  std::unique_ptr<Face> new_face = joining_loops ? nullptr : std::make_unique<Face>();
  if (joining_vertices) kill_vertex(e_dst->org, e_org->org);
  if (joining_loops) join_faces(e_dst->lface, e_org->lface);
  splice_rings(e_dst, e_org);
  if (!joining_vertices) {
    // One vertex became two: the new one is e_dst's origin.
    attach_vertex(new_vertex.release(), e_dst, e_org->org);
    e_org->org->an_edge = e_org;
  }
  if (!joining_loops) {
    // One loop became two: the new one is e_dst's left face.
    split_face(new_face.release(), e_dst, e_org->lface, e_org);
    e_org->lface->an_edge = e_org;
  }
}

void Mesh::remove(HalfEdge* e_del) {
  HalfEdge* e_del_sym = e_del->sym;
  const bool joining_loops = e_del->lface != e_del->rface();
  std::unique_ptr<Face> new_face = (!joining_loops && e_del->onext != e_del) ? std::make_unique<Face>() : nullptr;
  if (joining_loops) join_faces(e_del->lface, e_del->rface());
  if (e_del->onext == e_del) {
    kill_vertex(e_del->org, nullptr);
  } else {
    HalfEdge* e_other_loop = e_del->oprev();
    e_del->rface()->an_edge = e_other_loop;
    e_del->org->an_edge = e_del->onext;
    splice_rings(e_del, e_del->oprev());
    if (!joining_loops) split_face(new_face.release(), e_del, e_del->lface, e_other_loop);
  }
  // e_del's origin is now detached; do the same at its destination.
  if (e_del_sym->onext == e_del_sym) {
    kill_vertex(e_del_sym->org, nullptr);
    kill_face(e_del_sym->lface, nullptr);
  } else {
    e_del->lface->an_edge = e_del_sym->oprev();
    e_del_sym->org->an_edge = e_del_sym->onext;
    splice_rings(e_del_sym, e_del_sym->oprev());
  }
  kill_edge(e_del);
}

HalfEdge* Mesh::add_edge_vertex(HalfEdge* e_org) {
  auto v = std::make_unique<Vertex>();
  HalfEdge* e_new = new_edge_pair(e_org);
  HalfEdge* e_new_sym = e_new->sym;
  splice_rings(e_new, e_org->lnext);
  e_new->org = e_org->dst();
  attach_vertex(v.release(), e_new_sym, e_new->org);
  e_new->lface = e_new_sym->lface = e_org->lface;
  return e_new;
}

HalfEdge* Mesh::split_edge(HalfEdge* e_org) {
  HalfEdge* e_new = add_edge_vertex(e_org)->sym;
  // Move e_org's destination to the new vertex.
  splice_rings(e_org->sym, e_org->sym->oprev());
  splice_rings(e_org->sym, e_new);
  e_org->sym->org = e_new->org;
  e_new->dst()->an_edge = e_new->sym;  // it may have pointed at e_org->sym
  e_new->sym->lface = e_org->rface();
  e_new->winding = e_org->winding;
  e_new->sym->winding = e_org->sym->winding;
  return e_new;
}

HalfEdge* Mesh::connect(HalfEdge* e_org, HalfEdge* e_dst) {
  const bool joining_loops = e_dst->lface != e_org->lface;
  std::unique_ptr<Face> new_face = joining_loops ? nullptr : std::make_unique<Face>();
  HalfEdge* e_new = new_edge_pair(e_org);
  HalfEdge* e_new_sym = e_new->sym;
  if (joining_loops) join_faces(e_dst->lface, e_org->lface);
  splice_rings(e_new, e_org->lnext);
  splice_rings(e_new_sym, e_dst);
  e_new->org = e_org->dst();
  e_new_sym->org = e_dst->org;
  e_new->lface = e_new_sym->lface = e_org->lface;
  e_org->lface->an_edge = e_new_sym;
  if (!joining_loops) split_face(new_face.release(), e_new, e_org->lface, e_new_sym);
  return e_new;
}

}  // namespace glint::glu::tess
