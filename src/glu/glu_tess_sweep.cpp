// The tessellator's sweep (Bentley-Ottmann style, after the SGI tessellator):
// vertices are events taken from a priority queue in lexicographic (s, t)
// order; the edges crossing the sweep line are kept sorted in a dictionary
// whose gaps, the active regions, carry winding numbers. At each event the
// regions that close are finished (their faces marked inside or outside), the
// new edges are inserted, and neighbouring edges are checked for
// intersections, which become new events. Temporary edges keep every inside
// region monotone. The order of every mesh change and every tie-break follows
// libtess, since it decides the triangles that come out.
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "glu_tess.h"

namespace glint::glu::tess {

struct ActiveRegion {
  HalfEdge* e_up = nullptr;  // upper edge, directed right to left
  ActiveRegion* above = nullptr;  // the dictionary's neighbours
  ActiveRegion* below = nullptr;
  int winding_number = 0;
  bool inside = false;
  bool sentinel = false;  // one of the two edges bounding everything
  bool dirty = false;     // its edges changed: check them for ordering and intersections
  bool fix_upper_edge = false;  // e_up is a temporary edge to reconnect later
  // The same order as a treap, for searching (see Sweep::search).
  ActiveRegion* parent = nullptr;
  ActiveRegion* left = nullptr;
  ActiveRegion* right = nullptr;
  std::uint32_t priority = 0;
};

namespace {

// Sentinels lie far beyond any clamped input coordinate, so nothing merges with them.
constexpr double sentinel_coord = 4 * GLU_TESS_MAX_COORD;

inline bool trans_leq(const Vertex* u, const Vertex* v) { return u->t < v->t || (u->t == v->t && u->s <= v->s); }
inline bool edge_goes_left(const HalfEdge* e) { return vert_leq(e->dst(), e->org); }
inline double l1_distance(const Vertex* u, const Vertex* v) {
  const double ds = u->s - v->s, dt = u->t - v->t;
  return (ds < 0 ? -ds : ds) + (dt < 0 ? -dt : dt);
}

// For u <= v <= w: the signed t-distance of v from the segment uw at v's s,
// evaluated from the nearer end so that it stays accurate.
double edge_eval(const Vertex* u, const Vertex* v, const Vertex* w) {
  const double gap_l = v->s - u->s, gap_r = w->s - v->s;
  if (gap_l + gap_r > 0) {
    if (gap_l < gap_r) return (v->t - u->t) + (u->t - w->t) * (gap_l / (gap_l + gap_r));
    return (v->t - w->t) + (w->t - u->t) * (gap_r / (gap_l + gap_r));
  }
  return 0;  // vertical segment
}

// edge_eval and edge_sign with s and t exchanged.
double trans_eval(const Vertex* u, const Vertex* v, const Vertex* w) {
  const double gap_l = v->t - u->t, gap_r = w->t - v->t;
  if (gap_l + gap_r > 0) {
    if (gap_l < gap_r) return (v->s - u->s) + (u->s - w->s) * (gap_l / (gap_l + gap_r));
    return (v->s - w->s) + (w->s - u->s) * (gap_r / (gap_l + gap_r));
  }
  return 0;
}

double trans_sign(const Vertex* u, const Vertex* v, const Vertex* w) {
  const double gap_l = v->t - u->t, gap_r = w->t - v->t;
  if (gap_l + gap_r > 0) return (v->s - w->s) * gap_l + (v->s - u->s) * gap_r;
  return 0;
}

// (b x + a y) / (a + b) with a, b clamped at 0; always between x and y.
double interpolate(double a, double x, double b, double y) {
  a = a < 0 ? 0 : a;
  b = b < 0 ? 0 : b;
  if (a <= b) return b == 0 ? (x + y) / 2 : x + (y - x) * (a / (a + b));
  return y + (x - y) * (b / (a + b));
}

// The intersection of segments (o1, d1) and (o2, d2), inside both bounding
// boxes: s from the two middle vertices in s order, t likewise in t order.
void edge_intersect(const Vertex* o1, const Vertex* d1, const Vertex* o2, const Vertex* d2, Vertex* v) {
  if (!vert_leq(o1, d1)) std::swap(o1, d1);
  if (!vert_leq(o2, d2)) std::swap(o2, d2);
  if (!vert_leq(o1, o2)) {
    std::swap(o1, o2);
    std::swap(d1, d2);
  }
  if (!vert_leq(o2, d1)) {
    v->s = (o2->s + d1->s) / 2;  // no overlap in s: do our best
  } else if (vert_leq(d1, d2)) {
    double z1 = edge_eval(o1, o2, d1), z2 = edge_eval(o2, d1, d2);
    if (z1 + z2 < 0) z1 = -z1, z2 = -z2;
    v->s = interpolate(z1, o2->s, z2, d1->s);
  } else {
    double z1 = edge_sign(o1, o2, d1), z2 = -edge_sign(o1, d2, d1);
    if (z1 + z2 < 0) z1 = -z1, z2 = -z2;
    v->s = interpolate(z1, o2->s, z2, d2->s);
  }
  if (!trans_leq(o1, d1)) std::swap(o1, d1);
  if (!trans_leq(o2, d2)) std::swap(o2, d2);
  if (!trans_leq(o1, o2)) {
    std::swap(o1, o2);
    std::swap(d1, d2);
  }
  if (!trans_leq(o2, d1)) {
    v->t = (o2->t + d1->t) / 2;
  } else if (trans_leq(d1, d2)) {
    double z1 = trans_eval(o1, o2, d1), z2 = trans_eval(o2, d1, d2);
    if (z1 + z2 < 0) z1 = -z1, z2 = -z2;
    v->t = interpolate(z1, o2->t, z2, d1->t);
  } else {
    double z1 = trans_sign(o1, o2, d1), z2 = -trans_sign(o1, d2, d1);
    if (z1 + z2 < 0) z1 = -z1, z2 = -z2;
    v->t = interpolate(z1, o2->t, z2, d2->t);
  }
}

// The event queue: the initial vertices sorted once into an array (taken
// from its end), and a binary heap for the intersection vertices found
// during the sweep. Handles: negative for the array, positive for the heap.
class EventQueue {
 public:
  void add_initial(Vertex* v) {
    v->queue_handle = -static_cast<long>(keys_.size() + 1);
    keys_.push_back(v);
  }

  // Sorts the initial vertices into decreasing order with libtess's
  // quicksort (the same pseudo-random pivots, hence the same order among
  // equal vertices).
  void sort() {
    order_.resize(keys_.size());
    for (std::size_t i = 0; i < keys_.size(); ++i) order_[i] = i;
    sorted_size_ = static_cast<long>(keys_.size());
    heap_nodes_.assign(2, 0);
    heap_handles_.assign(2, HeapHandle{});
    if (keys_.empty()) return;
    auto greater = [&](std::size_t a, const Vertex* pivot) { return !vert_leq(keys_[a], pivot); };
    auto less = [&](std::size_t a, const Vertex* pivot) { return !vert_leq(pivot, keys_[a]); };
    struct Range {
      long p, r;
    };
    std::vector<Range> stack{{0, sorted_size_ - 1}};
    std::uint64_t seed = 2016473283;
    while (!stack.empty()) {
      long p = stack.back().p, r = stack.back().r;
      stack.pop_back();
      while (r > p + 10) {
        seed = seed * 1539415821 + 1;
        long i = p + static_cast<long>(seed % static_cast<std::uint64_t>(r - p + 1));
        const std::size_t pivot = order_[std::size_t(i)];
        order_[std::size_t(i)] = order_[std::size_t(p)];
        order_[std::size_t(p)] = pivot;
        const Vertex* pivot_key = keys_[pivot];
        i = p - 1;
        long j = r + 1;
        do {
          do ++i;
          while (greater(order_[std::size_t(i)], pivot_key));
          do --j;
          while (less(order_[std::size_t(j)], pivot_key));
          std::swap(order_[std::size_t(i)], order_[std::size_t(j)]);
        } while (i < j);
        std::swap(order_[std::size_t(i)], order_[std::size_t(j)]);  // undo the last swap
        if (i - p < r - j) {
          stack.push_back({j + 1, r});
          r = i - 1;
        } else {
          stack.push_back({p, i - 1});
          p = j + 1;
        }
      }
      for (long i = p + 1; i <= r; ++i) {  // insertion sort of short runs
        const std::size_t pivot = order_[std::size_t(i)];
        long j = i;
        for (; j > p && less(order_[std::size_t(j - 1)], keys_[pivot]); --j) order_[std::size_t(j)] = order_[std::size_t(j - 1)];
        order_[std::size_t(j)] = pivot;
      }
    }
  }

  void insert(Vertex* v) {
    const long curr = ++heap_size_;
    if (std::size_t(curr) + 1 > heap_nodes_.size()) heap_nodes_.resize(heap_nodes_.size() * 2);
    long handle = 0;
    if (free_list_ == 0) {
      handle = curr;
      if (std::size_t(handle) + 1 > heap_handles_.size()) heap_handles_.resize(heap_handles_.size() * 2);
    } else {
      handle = free_list_;
      free_list_ = heap_handles_[std::size_t(handle)].node;
    }
    heap_nodes_[std::size_t(curr)] = handle;
    heap_handles_[std::size_t(handle)] = {v, curr};
    float_up(curr);
    v->queue_handle = handle;
  }

  Vertex* minimum() const {
    if (sorted_size_ == 0) return heap_minimum();
    Vertex* sort_min = keys_[order_[std::size_t(sorted_size_ - 1)]];
    if (heap_size_ > 0) {
      Vertex* heap_min = heap_minimum();
      if (vert_leq(heap_min, sort_min)) return heap_min;
    }
    return sort_min;
  }

  Vertex* extract_min() {
    if (sorted_size_ == 0) return heap_extract_min();
    Vertex* sort_min = keys_[order_[std::size_t(sorted_size_ - 1)]];
    if (heap_size_ > 0 && vert_leq(heap_minimum(), sort_min)) return heap_extract_min();
    do --sorted_size_;
    while (sorted_size_ > 0 && keys_[order_[std::size_t(sorted_size_ - 1)]] == nullptr);
    return sort_min;
  }

  void remove(long handle) {
    if (handle >= 0) {
      heap_remove(handle);
      return;
    }
    keys_[std::size_t(-(handle + 1))] = nullptr;
    while (sorted_size_ > 0 && keys_[order_[std::size_t(sorted_size_ - 1)]] == nullptr) --sorted_size_;
  }

 private:
  struct HeapHandle {
    Vertex* key = nullptr;
    long node = 0;
  };

  const Vertex* heap_key(long node) const { return heap_handles_[std::size_t(heap_nodes_[std::size_t(node)])].key; }

  Vertex* heap_minimum() const {
    if (heap_size_ == 0) return nullptr;
    return heap_handles_[std::size_t(heap_nodes_[1])].key;
  }

  Vertex* heap_extract_min() {
    if (heap_size_ == 0) return nullptr;
    const long h_min = heap_nodes_[1];
    Vertex* min = heap_handles_[std::size_t(h_min)].key;
    heap_nodes_[1] = heap_nodes_[std::size_t(heap_size_)];
    heap_handles_[std::size_t(heap_nodes_[1])].node = 1;
    heap_handles_[std::size_t(h_min)] = {nullptr, free_list_};
    free_list_ = h_min;
    if (--heap_size_ > 0) float_down(1);
    return min;
  }

  void heap_remove(long h_curr) {
    const long curr = heap_handles_[std::size_t(h_curr)].node;
    heap_nodes_[std::size_t(curr)] = heap_nodes_[std::size_t(heap_size_)];
    heap_handles_[std::size_t(heap_nodes_[std::size_t(curr)])].node = curr;
    if (curr <= --heap_size_) {
      if (curr <= 1 || vert_leq(heap_key(curr >> 1), heap_key(curr))) float_down(curr);
      else float_up(curr);
    }
    heap_handles_[std::size_t(h_curr)] = {nullptr, free_list_};
    free_list_ = h_curr;
  }

  void float_down(long curr) {
    const long h_curr = heap_nodes_[std::size_t(curr)];
    for (;;) {
      long child = curr << 1;
      if (child < heap_size_ && vert_leq(heap_key(child + 1), heap_key(child))) ++child;
      if (child > heap_size_ || vert_leq(heap_handles_[std::size_t(h_curr)].key, heap_key(child))) {
        heap_nodes_[std::size_t(curr)] = h_curr;
        heap_handles_[std::size_t(h_curr)].node = curr;
        return;
      }
      const long h_child = heap_nodes_[std::size_t(child)];
      heap_nodes_[std::size_t(curr)] = h_child;
      heap_handles_[std::size_t(h_child)].node = curr;
      curr = child;
    }
  }

  void float_up(long curr) {
    const long h_curr = heap_nodes_[std::size_t(curr)];
    for (;;) {
      const long parent = curr >> 1;
      if (parent == 0 || vert_leq(heap_key(parent), heap_handles_[std::size_t(h_curr)].key)) {
        heap_nodes_[std::size_t(curr)] = h_curr;
        heap_handles_[std::size_t(h_curr)].node = curr;
        return;
      }
      const long h_parent = heap_nodes_[std::size_t(parent)];
      heap_nodes_[std::size_t(curr)] = h_parent;
      heap_handles_[std::size_t(h_parent)].node = curr;
      curr = parent;
    }
  }

  std::vector<Vertex*> keys_;
  std::vector<std::size_t> order_;
  long sorted_size_ = 0;
  std::vector<long> heap_nodes_;  // 1-based heap of handles
  std::vector<HeapHandle> heap_handles_;
  long heap_size_ = 0;
  long free_list_ = 0;
};

class Sweep {
 public:
  Sweep(GLUtesselator& tess, Mesh& mesh) : tess_(tess), mesh_(mesh) {
    head_.above = head_.below = &head_;
  }
  ~Sweep() {
    for (ActiveRegion* reg = head_.above; reg != &head_;) {
      ActiveRegion* next = reg->above;
      delete reg;
      reg = next;
    }
  }
  Sweep(const Sweep&) = delete;
  Sweep& operator=(const Sweep&) = delete;

  void run();

 private:
  ActiveRegion* above(const ActiveRegion* reg) const { return reg->above == &head_ ? nullptr : reg->above; }
  ActiveRegion* below(const ActiveRegion* reg) const { return reg->below == &head_ ? nullptr : reg->below; }

  bool edge_leq(const ActiveRegion* reg1, const ActiveRegion* reg2) const;
  ActiveRegion* insert_before(ActiveRegion* node, ActiveRegion* reg);
  ActiveRegion* search(const ActiveRegion& key);
  void delete_region(ActiveRegion* reg);
  void fix_upper_edge(ActiveRegion* reg, HalfEdge* new_edge);
  ActiveRegion* top_left_region(ActiveRegion* reg);
  ActiveRegion* top_right_region(ActiveRegion* reg);
  ActiveRegion* add_region_below(ActiveRegion* reg_above, HalfEdge* e_new_up);
  bool is_winding_inside(int n) const;
  void compute_winding(ActiveRegion* reg);
  void finish_region(ActiveRegion* reg);
  HalfEdge* finish_left_regions(ActiveRegion* reg_first, ActiveRegion* reg_last);
  void add_right_edges(ActiveRegion* reg_up, HalfEdge* e_first, HalfEdge* e_last, HalfEdge* e_top_left,
                       bool clean_up);
  void call_combine(Vertex* isect, void* data[4], GLfloat weights[4], bool needed);
  void splice_merge_vertices(HalfEdge* e1, HalfEdge* e2);
  void get_intersect_data(Vertex* isect, Vertex* org_up, Vertex* dst_up, Vertex* org_lo, Vertex* dst_lo);
  bool check_for_right_splice(ActiveRegion* reg_up);
  bool check_for_left_splice(ActiveRegion* reg_up);
  bool check_for_intersect(ActiveRegion* reg_up);
  void walk_dirty_regions(ActiveRegion* reg_up);
  void connect_right_vertex(ActiveRegion* reg_up, HalfEdge* e_bottom_left);
  void connect_left_degenerate(ActiveRegion* reg_up, Vertex* v_event);
  void connect_left_vertex(Vertex* v_event);
  void sweep_event(Vertex* v_event);
  void add_sentinel(double t);
  void remove_degenerate_edges();
  void remove_degenerate_faces();

  void tree_insert_above(ActiveRegion* node, ActiveRegion* reg);
  void tree_erase(ActiveRegion* reg);
  void rotate_up(ActiveRegion* x);

  GLUtesselator& tess_;
  Mesh& mesh_;
  EventQueue queue_;
  ActiveRegion head_;  // the dictionary's list head; its e_up is null
  ActiveRegion* root_ = nullptr;
  std::uint32_t priority_state_ = 2463534242u;
  Vertex* event_ = nullptr;
};

void add_winding(HalfEdge* e_dst, const HalfEdge* e_src) {
  e_dst->winding += e_src->winding;
  e_dst->sym->winding += e_src->sym->winding;
}

// Order of two upper edges (directed right to left) at the sweep event: by
// their t at the event's s; edges ending at the event compare by slope.
bool Sweep::edge_leq(const ActiveRegion* reg1, const ActiveRegion* reg2) const {
  const Vertex* event = event_;
  const HalfEdge* e1 = reg1->e_up;
  const HalfEdge* e2 = reg2->e_up;
  if (e1->dst() == event) {
    if (e2->dst() == event) {
      if (vert_leq(e1->org, e2->org)) return edge_sign(e2->dst(), e1->org, e2->org) <= 0;
      return edge_sign(e1->dst(), e2->org, e1->org) >= 0;
    }
    return edge_sign(e2->dst(), event, e2->org) <= 0;
  }
  if (e2->dst() == event) return edge_sign(e1->dst(), event, e1->org) >= 0;
  const double t1 = edge_eval(e1->dst(), event, e1->org);
  const double t2 = edge_eval(e2->dst(), event, e2->org);
  return t1 >= t2;
}

// Inserts reg just above the first region below `node` that is <= reg.
ActiveRegion* Sweep::insert_before(ActiveRegion* node, ActiveRegion* reg) {
  do node = node->below;
  while (node != &head_ && !edge_leq(node, reg));
  reg->above = node->above;
  node->above->below = reg;
  reg->below = node;
  node->above = reg;
  tree_insert_above(node, reg);
  return reg;
}

// The lowest region whose upper edge is >= key's; null when none. libtess
// scans the list from the bottom, which is quadratic when many edges cross
// the sweep line; the dictionary is ordered, so a descent of the treap that
// mirrors the list finds the same region in logarithmic time.
ActiveRegion* Sweep::search(const ActiveRegion& key) {
  ActiveRegion* found = nullptr;
  for (ActiveRegion* node = root_; node != nullptr;) {
    if (edge_leq(&key, node)) {
      found = node;
      node = node->left;
    } else {
      node = node->right;
    }
  }
  return found;
}

void Sweep::delete_region(ActiveRegion* reg) {
  reg->e_up->active_region = nullptr;
  reg->below->above = reg->above;
  reg->above->below = reg->below;
  tree_erase(reg);
  delete reg;
}

// Makes x its parent's parent's child, keeping the in-order sequence.
void Sweep::rotate_up(ActiveRegion* x) {
  ActiveRegion* p = x->parent;
  ActiveRegion* g = p->parent;
  if (p->left == x) {
    p->left = x->right;
    if (x->right != nullptr) x->right->parent = p;
    x->right = p;
  } else {
    p->right = x->left;
    if (x->left != nullptr) x->left->parent = p;
    x->left = p;
  }
  p->parent = x;
  x->parent = g;
  if (g == nullptr) root_ = x;
  else if (g->left == p) g->left = x;
  else g->right = x;
}

// reg goes right after `node` in order (first when node is the list head).
void Sweep::tree_insert_above(ActiveRegion* node, ActiveRegion* reg) {
  priority_state_ ^= priority_state_ << 13;
  priority_state_ ^= priority_state_ >> 17;
  priority_state_ ^= priority_state_ << 5;
  reg->priority = priority_state_;
  reg->left = reg->right = reg->parent = nullptr;
  if (root_ == nullptr) {
    root_ = reg;
    return;
  }
  ActiveRegion* at = node == &head_ ? root_ : node->right;
  if (node != &head_ && at == nullptr) {
    node->right = reg;
    reg->parent = node;
  } else {
    while (at->left != nullptr) at = at->left;
    at->left = reg;
    reg->parent = at;
  }
  while (reg->parent != nullptr && reg->parent->priority < reg->priority) rotate_up(reg);
}

void Sweep::tree_erase(ActiveRegion* reg) {
  while (reg->left != nullptr || reg->right != nullptr) {
    ActiveRegion* child = reg->left == nullptr                                   ? reg->right
                          : reg->right == nullptr                                ? reg->left
                          : reg->left->priority > reg->right->priority ? reg->left
                                                                                 : reg->right;
    rotate_up(child);
  }
  if (reg->parent == nullptr) root_ = nullptr;
  else if (reg->parent->left == reg) reg->parent->left = nullptr;
  else reg->parent->right = nullptr;
}

// Replaces a temporary upper edge (see connect_right_vertex).
void Sweep::fix_upper_edge(ActiveRegion* reg, HalfEdge* new_edge) {
  mesh_.remove(reg->e_up);
  reg->fix_upper_edge = false;
  reg->e_up = new_edge;
  new_edge->active_region = reg;
}

// The region above the uppermost edge with reg's upper edge's origin; a
// temporary edge found there is fixed now.
ActiveRegion* Sweep::top_left_region(ActiveRegion* reg) {
  const Vertex* org = reg->e_up->org;
  do reg = above(reg);
  while (reg->e_up->org == org);
  if (reg->fix_upper_edge) {
    HalfEdge* e = mesh_.connect(below(reg)->e_up->sym, reg->e_up->lnext);
    fix_upper_edge(reg, e);
    reg = above(reg);
  }
  return reg;
}

ActiveRegion* Sweep::top_right_region(ActiveRegion* reg) {
  const Vertex* dst = reg->e_up->dst();
  do reg = above(reg);
  while (reg->e_up->dst() == dst);
  return reg;
}

ActiveRegion* Sweep::add_region_below(ActiveRegion* reg_above, HalfEdge* e_new_up) {
  auto* reg = new ActiveRegion;
  reg->e_up = e_new_up;
  insert_before(reg_above, reg);
  e_new_up->active_region = reg;
  return reg;
}

bool Sweep::is_winding_inside(int n) const {
  switch (tess_.winding_rule) {
    case GLU_TESS_WINDING_ODD: return (n & 1) != 0;
    case GLU_TESS_WINDING_NONZERO: return n != 0;
    case GLU_TESS_WINDING_POSITIVE: return n > 0;
    case GLU_TESS_WINDING_NEGATIVE: return n < 0;
    case GLU_TESS_WINDING_ABS_GEQ_TWO: return n >= 2 || n <= -2;
    default: return false;
  }
}

void Sweep::compute_winding(ActiveRegion* reg) {
  reg->winding_number = above(reg)->winding_number + reg->e_up->winding;
  reg->inside = is_winding_inside(reg->winding_number);
}

// A region closes at the event: its face takes the region's inside flag.
void Sweep::finish_region(ActiveRegion* reg) {
  HalfEdge* e = reg->e_up;
  Face* f = e->lface;
  f->inside = reg->inside;
  f->an_edge = e;  // the monotone triangulation starts from here
  delete_region(reg);
}

// Walks down from reg_first finishing the regions whose two edges share the
// event as origin, relinking the mesh to the dictionary's order, and stops
// above reg_last (or as far as it goes when reg_last is null). Returns the
// lowest left-going edge.
HalfEdge* Sweep::finish_left_regions(ActiveRegion* reg_first, ActiveRegion* reg_last) {
  ActiveRegion* reg_prev = reg_first;
  HalfEdge* e_prev = reg_first->e_up;
  while (reg_prev != reg_last) {
    reg_prev->fix_upper_edge = false;
    ActiveRegion* reg = below(reg_prev);
    HalfEdge* e = reg->e_up;
    if (e->org != e_prev->org) {
      if (!reg->fix_upper_edge) {
        // The last left-going edge; more may follow in the mesh, so finish
        // the region rather than just delete it.
        finish_region(reg_prev);
        break;
      }
      // The edge below is temporary: connect it properly now.
      e = mesh_.connect(e_prev->lprev(), e->sym);
      fix_upper_edge(reg, e);
    }
    if (e_prev->onext != e) {
      mesh_.splice(e->oprev(), e);
      mesh_.splice(e_prev, e);
    }
    finish_region(reg_prev);  // may change reg->e_up
    e_prev = reg->e_up;
    reg_prev = reg;
  }
  return e_prev;
}

// Inserts the right-going edges around a common origin, from e_first
// counter-clockwise to before e_last, below reg_up; sets their winding
// numbers and relinks the mesh to the dictionary order. e_top_left is the
// edge just above the origin among its left-going ones (null for none).
void Sweep::add_right_edges(ActiveRegion* reg_up, HalfEdge* e_first, HalfEdge* e_last, HalfEdge* e_top_left,
                            bool clean_up) {
  HalfEdge* e = e_first;
  do {
    add_region_below(reg_up, e->sym);
    e = e->onext;
  } while (e != e_last);

  if (e_top_left == nullptr) e_top_left = below(reg_up)->e_up->rprev();
  ActiveRegion* reg_prev = reg_up;
  HalfEdge* e_prev = e_top_left;
  bool first_time = true;
  for (;;) {
    ActiveRegion* reg = below(reg_prev);
    e = reg->e_up->sym;
    if (e->org != e_prev->org) break;
    if (e->onext != e_prev) {
      mesh_.splice(e->oprev(), e);
      mesh_.splice(e_prev->oprev(), e);
    }
    reg->winding_number = reg_prev->winding_number - e->winding;
    reg->inside = is_winding_inside(reg->winding_number);
    // Two right-going edges of the same slope merge before any intersection test.
    reg_prev->dirty = true;
    if (!first_time && check_for_right_splice(reg_prev)) {
      add_winding(e, e_prev);
      delete_region(reg_prev);
      mesh_.remove(e_prev);
    }
    first_time = false;
    reg_prev = reg;
    e_prev = e;
  }
  reg_prev->dirty = true;
  if (clean_up) walk_dirty_regions(reg_prev);
}

// Asks the client for the data of a new vertex. Coincident input vertices
// (needed false) fall back to the first one's data; an intersection without
// a combine callback is a fatal error, reported once.
void Sweep::call_combine(Vertex* isect, void* data[4], GLfloat weights[4], bool needed) {
  GLdouble coords[3] = {isect->coords[0], isect->coords[1], isect->coords[2]};
  isect->data = nullptr;
  tess_.call_combine(coords, data, weights, &isect->data);
  if (isect->data == nullptr) {
    if (!needed) {
      isect->data = data[0];
    } else if (!tess_.fatal_error) {
      tess_.call_error(GLU_TESS_NEED_COMBINE_CALLBACK);
      tess_.fatal_error = true;
    }
  }
}

// Merges two vertices at the same place, keeping e1's origin.
void Sweep::splice_merge_vertices(HalfEdge* e1, HalfEdge* e2) {
  void* data[4] = {e1->org->data, e2->org->data, nullptr, nullptr};
  GLfloat weights[4] = {0.5f, 0.5f, 0.0f, 0.0f};
  call_combine(e1->org, data, weights, false);
  mesh_.splice(e1, e2);
}

// Each edge gets half the weight, split between its ends by their L1
// distance to the intersection; the weights are GLfloat before they are used,
// as in libtess, so the combined coordinates match bit for bit.
void vertex_weights(Vertex* isect, const Vertex* org, const Vertex* dst, GLfloat* weights) {
  const double t1 = l1_distance(org, isect);
  const double t2 = l1_distance(dst, isect);
  weights[0] = static_cast<GLfloat>(0.5 * t2 / (t1 + t2));
  weights[1] = static_cast<GLfloat>(0.5 * t1 / (t1 + t2));
  for (int i = 0; i < 3; ++i) isect->coords[i] += weights[0] * org->coords[i] + weights[1] * dst->coords[i];
}

void Sweep::get_intersect_data(Vertex* isect, Vertex* org_up, Vertex* dst_up, Vertex* org_lo, Vertex* dst_lo) {
  void* data[4] = {org_up->data, dst_up->data, org_lo->data, dst_lo->data};
  GLfloat weights[4];
  isect->coords[0] = isect->coords[1] = isect->coords[2] = 0;
  vertex_weights(isect, org_up, dst_up, &weights[0]);
  vertex_weights(isect, org_lo, dst_lo, &weights[2]);
  call_combine(isect, data, weights, true);
}

// Keeps the right ends of reg_up's edges in dictionary order: an origin that
// falls on the wrong side of the other edge is spliced into it.
bool Sweep::check_for_right_splice(ActiveRegion* reg_up) {
  ActiveRegion* reg_lo = below(reg_up);
  HalfEdge* e_up = reg_up->e_up;
  HalfEdge* e_lo = reg_lo->e_up;
  if (vert_leq(e_up->org, e_lo->org)) {
    if (edge_sign(e_lo->dst(), e_up->org, e_lo->org) > 0) return false;
    if (!vert_eq(e_up->org, e_lo->org)) {
      mesh_.split_edge(e_lo->sym);
      mesh_.splice(e_up, e_lo->oprev());
      reg_up->dirty = reg_lo->dirty = true;
    } else if (e_up->org != e_lo->org) {
      queue_.remove(e_up->org->queue_handle);
      splice_merge_vertices(e_lo->oprev(), e_up);
    }
  } else {
    if (edge_sign(e_up->dst(), e_lo->org, e_up->org) < 0) return false;
    reg_up->dirty = true;
    if (ActiveRegion* reg = above(reg_up)) reg->dirty = true;
    mesh_.split_edge(e_up->sym);
    mesh_.splice(e_lo->oprev(), e_up);
  }
  return true;
}

// The same at the left ends (destinations).
bool Sweep::check_for_left_splice(ActiveRegion* reg_up) {
  ActiveRegion* reg_lo = below(reg_up);
  HalfEdge* e_up = reg_up->e_up;
  HalfEdge* e_lo = reg_lo->e_up;
  if (vert_leq(e_up->dst(), e_lo->dst())) {
    if (edge_sign(e_up->dst(), e_lo->dst(), e_up->org) < 0) return false;
    reg_up->dirty = true;
    if (ActiveRegion* reg = above(reg_up)) reg->dirty = true;
    HalfEdge* e = mesh_.split_edge(e_up);
    mesh_.splice(e_lo->sym, e);
    e->lface->inside = reg_up->inside;
  } else {
    if (edge_sign(e_lo->dst(), e_up->dst(), e_lo->org) > 0) return false;
    reg_up->dirty = reg_lo->dirty = true;
    HalfEdge* e = mesh_.split_edge(e_lo);
    mesh_.splice(e_up->lnext, e_lo->sym);
    e->rface()->inside = reg_up->inside;
  }
  return true;
}

// Checks reg_up's two edges for an intersection and, if they cross, splits
// both at a new vertex queued as an event. Returns true when that led to a
// recursive add_right_edges, which has walked every dirty region already.
bool Sweep::check_for_intersect(ActiveRegion* reg_up) {
  ActiveRegion* reg_lo = below(reg_up);
  HalfEdge* e_up = reg_up->e_up;
  HalfEdge* e_lo = reg_lo->e_up;
  Vertex* org_up = e_up->org;
  Vertex* org_lo = e_lo->org;
  Vertex* dst_up = e_up->dst();
  Vertex* dst_lo = e_lo->dst();

  if (org_up == org_lo) return false;  // same right end
  const double t_min_up = org_up->t <= dst_up->t ? org_up->t : dst_up->t;
  const double t_max_lo = org_lo->t >= dst_lo->t ? org_lo->t : dst_lo->t;
  if (t_min_up > t_max_lo) return false;  // t ranges do not overlap
  if (vert_leq(org_up, org_lo)) {
    if (edge_sign(dst_lo, org_up, org_lo) > 0) return false;
  } else {
    if (edge_sign(dst_up, org_lo, org_up) < 0) return false;
  }

  Vertex isect;
  edge_intersect(dst_up, org_up, dst_lo, org_lo, &isect);
  // Rounding may put the intersection left of the sweep line, or right of
  // the rightmost origin: clamp it to the event, or to that origin.
  if (vert_leq(&isect, event_)) {
    isect.s = event_->s;
    isect.t = event_->t;
  }
  Vertex* org_min = vert_leq(org_up, org_lo) ? org_up : org_lo;
  if (vert_leq(org_min, &isect)) {
    isect.s = org_min->s;
    isect.t = org_min->t;
  }

  if (vert_eq(&isect, org_up) || vert_eq(&isect, org_lo)) {
    check_for_right_splice(reg_up);  // they meet at a right end
    return false;
  }

  if ((!vert_eq(dst_up, event_) && edge_sign(dst_up, event_, &isect) >= 0) ||
      (!vert_eq(dst_lo, event_) && edge_sign(dst_lo, event_, &isect) <= 0)) {
    // Rare: a new edge would pass on the wrong side of the event, or through it.
    if (dst_lo == event_) {
      // Splice dst_lo into e_up and process the new regions.
      mesh_.split_edge(e_up->sym);
      mesh_.splice(e_lo->sym, e_up);
      reg_up = top_left_region(reg_up);
      e_up = below(reg_up)->e_up;
      finish_left_regions(below(reg_up), reg_lo);
      add_right_edges(reg_up, e_up->oprev(), e_up, e_up, true);
      return true;
    }
    if (dst_up == event_) {
      // Splice dst_up into e_lo and process the new regions.
      mesh_.split_edge(e_lo->sym);
      mesh_.splice(e_up->lnext, e_lo->oprev());
      reg_lo = reg_up;
      reg_up = top_right_region(reg_up);
      HalfEdge* e = below(reg_up)->e_up->rprev();
      reg_lo->e_up = e_lo->oprev();
      e_lo = finish_left_regions(reg_lo, nullptr);
      add_right_edges(reg_up, e_lo->onext, e_up->rprev(), e, true);
      return true;
    }
    // Called from connect_right_vertex: split the edge that passes on the
    // wrong side and leave the splice to it.
    if (edge_sign(dst_up, event_, &isect) >= 0) {
      above(reg_up)->dirty = reg_up->dirty = true;
      mesh_.split_edge(e_up->sym);
      e_up->org->s = event_->s;
      e_up->org->t = event_->t;
    }
    if (edge_sign(dst_lo, event_, &isect) <= 0) {
      reg_up->dirty = reg_lo->dirty = true;
      mesh_.split_edge(e_lo->sym);
      e_lo->org->s = event_->s;
      e_lo->org->t = event_->t;
    }
    return false;
  }

  // The general case: split both edges and join them at the new vertex.
  mesh_.split_edge(e_up->sym);
  mesh_.split_edge(e_lo->sym);
  mesh_.splice(e_lo->oprev(), e_up);
  e_up->org->s = isect.s;
  e_up->org->t = isect.t;
  queue_.insert(e_up->org);
  get_intersect_data(e_up->org, org_up, dst_up, org_lo, dst_lo);
  above(reg_up)->dirty = reg_up->dirty = reg_lo->dirty = true;
  return false;
}

// Restores the dictionary invariants over every dirty region, from the
// lowest up; the fixes may dirty further regions.
void Sweep::walk_dirty_regions(ActiveRegion* reg_up) {
  ActiveRegion* reg_lo = below(reg_up);
  for (;;) {
    while (reg_lo->dirty) {
      reg_up = reg_lo;
      reg_lo = below(reg_lo);
    }
    if (!reg_up->dirty) {
      reg_lo = reg_up;
      reg_up = above(reg_up);
      if (reg_up == nullptr || !reg_up->dirty) return;
    }
    reg_up->dirty = false;
    HalfEdge* e_up = reg_up->e_up;
    HalfEdge* e_lo = reg_lo->e_up;

    if (e_up->dst() != e_lo->dst()) {
      if (check_for_left_splice(reg_up)) {
        // A temporary edge is no longer needed once the vertices are joined.
        if (reg_lo->fix_upper_edge) {
          delete_region(reg_lo);
          mesh_.remove(e_lo);
          reg_lo = below(reg_up);
          e_lo = reg_lo->e_up;
        } else if (reg_up->fix_upper_edge) {
          delete_region(reg_up);
          mesh_.remove(e_up);
          reg_up = above(reg_lo);
          e_up = reg_up->e_up;
        }
      }
    }
    if (e_up->org != e_lo->org) {
      if (e_up->dst() != e_lo->dst() && !reg_up->fix_upper_edge && !reg_lo->fix_upper_edge &&
          (e_up->dst() == event_ || e_lo->dst() == event_)) {
        // check_for_intersect may fall back on the event as the crossing,
        // so it needs the event between the two edges and no temporary edge.
        if (check_for_intersect(reg_up)) return;
      } else {
        check_for_right_splice(reg_up);
      }
    }
    if (e_up->org == e_lo->org && e_up->dst() == e_lo->dst()) {
      // Two edges forming a loop of their own: merge them.
      add_winding(e_lo, e_up);
      delete_region(reg_up);
      mesh_.remove(e_up);
      reg_up = above(reg_lo);
    }
  }
}

// The event has only left-going edges, so the regions above and below it
// merge. It is connected by a temporary edge to the nearer right end of the
// two chains, to keep an inside region monotone and to leave a trace of the
// event for the vertices still to come.
void Sweep::connect_right_vertex(ActiveRegion* reg_up, HalfEdge* e_bottom_left) {
  HalfEdge* e_top_left = e_bottom_left->onext;
  ActiveRegion* reg_lo = below(reg_up);
  HalfEdge* e_up = reg_up->e_up;
  HalfEdge* e_lo = reg_lo->e_up;
  bool degenerate = false;

  if (e_up->dst() != e_lo->dst()) check_for_intersect(reg_up);

  // The upper or lower edge may now pass through the event.
  if (vert_eq(e_up->org, event_)) {
    mesh_.splice(e_top_left->oprev(), e_up);
    reg_up = top_left_region(reg_up);
    e_top_left = below(reg_up)->e_up;
    finish_left_regions(below(reg_up), reg_lo);
    degenerate = true;
  }
  if (vert_eq(e_lo->org, event_)) {
    mesh_.splice(e_bottom_left, e_lo->oprev());
    e_bottom_left = finish_left_regions(reg_lo, nullptr);
    degenerate = true;
  }
  if (degenerate) {
    add_right_edges(reg_up, e_bottom_left->onext, e_top_left, e_top_left, true);
    return;
  }

  HalfEdge* e_new = vert_leq(e_lo->org, e_up->org) ? e_lo->oprev() : e_up;
  e_new = mesh_.connect(e_bottom_left->lprev(), e_new);
  // No clean-up yet, or e_new could vanish before it is marked temporary.
  add_right_edges(reg_up, e_new, e_new->onext, e_new->onext, false);
  e_new->sym->active_region->fix_upper_edge = true;
  walk_dirty_regions(reg_up);
}

// The event lies on an already-processed edge: splice it in. (Coincident
// vertices were merged before the event, so only this case remains of
// libtess's degenerate ones.)
void Sweep::connect_left_degenerate(ActiveRegion* reg_up, Vertex* v_event) {
  HalfEdge* e = reg_up->e_up;
  if (vert_eq(e->org, v_event)) {
    splice_merge_vertices(e, v_event->an_edge);
    return;
  }
  if (!vert_eq(e->dst(), v_event)) {
    mesh_.split_edge(e->sym);
    if (reg_up->fix_upper_edge) {
      mesh_.remove(e->onext);  // the unused part of the temporary edge
      reg_up->fix_upper_edge = false;
    }
    mesh_.splice(v_event->an_edge, e);
    sweep_event(v_event);
    return;
  }
  // The event coincides with e's processed destination.
  reg_up = top_right_region(reg_up);
  ActiveRegion* reg = below(reg_up);
  HalfEdge* e_top_right = reg->e_up->sym;
  HalfEdge* e_top_left = e_top_right->onext;
  HalfEdge* e_last = e_top_left;
  if (reg->fix_upper_edge) {
    delete_region(reg);
    mesh_.remove(e_top_right);
    e_top_right = e_top_left->oprev();
  }
  mesh_.splice(v_event->an_edge, e_top_right);
  if (!edge_goes_left(e_top_left)) e_top_left = nullptr;
  add_right_edges(reg_up, e_top_right->onext, e_last, e_top_left, true);
}

// The event has only right-going edges: find the region containing it and,
// if that region is inside, connect the event to the rightmost processed
// vertex of its chains to keep it monotone.
void Sweep::connect_left_vertex(Vertex* v_event) {
  ActiveRegion key;
  key.e_up = v_event->an_edge->sym;
  ActiveRegion* reg_up = search(key);
  if (reg_up == nullptr) return;
  ActiveRegion* reg_lo = below(reg_up);
  if (reg_lo == nullptr) return;
  HalfEdge* e_up = reg_up->e_up;
  HalfEdge* e_lo = reg_lo->e_up;

  if (edge_sign(e_up->dst(), v_event, e_up->org) == 0) {
    connect_left_degenerate(reg_up, v_event);
    return;
  }

  ActiveRegion* reg = vert_leq(e_lo->dst(), e_up->dst()) ? reg_up : reg_lo;
  if (reg_up->inside || reg->fix_upper_edge) {
    HalfEdge* e_new = nullptr;
    if (reg == reg_up) {
      e_new = mesh_.connect(v_event->an_edge->sym, e_up->lnext);
    } else {
      e_new = mesh_.connect(e_lo->dnext(), v_event->an_edge)->sym;
    }
    if (reg->fix_upper_edge) {
      fix_upper_edge(reg, e_new);
    } else {
      compute_winding(add_region_below(reg_up, e_new));
    }
    sweep_event(v_event);
  } else {
    // Outside the polygon: no need to connect it to anything.
    add_right_edges(reg_up, v_event->an_edge, v_event->an_edge, nullptr, true);
  }
}

void Sweep::sweep_event(Vertex* v_event) {
  event_ = v_event;
  // Is the event the right end of an edge already in the dictionary?
  HalfEdge* e = v_event->an_edge;
  while (e->active_region == nullptr) {
    e = e->onext;
    if (e == v_event->an_edge) {
      connect_left_vertex(v_event);  // all its edges go right
      return;
    }
  }
  // Finish the regions that close at the event, then add its right-going edges.
  ActiveRegion* reg_up = top_left_region(e->active_region);
  ActiveRegion* reg = below(reg_up);
  HalfEdge* e_top_left = reg->e_up;
  HalfEdge* e_bottom_left = finish_left_regions(reg, nullptr);
  if (e_bottom_left->onext == e_top_left) {
    connect_right_vertex(reg_up, e_bottom_left);  // no right-going edges
  } else {
    add_right_edges(reg_up, e_bottom_left->onext, e_top_left, e_top_left, true);
  }
}

// An edge across the whole plane at height t, bounding the dictionary.
void Sweep::add_sentinel(double t) {
  auto reg = std::make_unique<ActiveRegion>();
  HalfEdge* e = mesh_.make_edge();
  e->org->s = sentinel_coord;
  e->org->t = t;
  e->dst()->s = -sentinel_coord;
  e->dst()->t = t;
  event_ = e->dst();
  reg->e_up = e;
  reg->sentinel = true;
  insert_before(&head_, reg.release());
}

// Removes zero-length edges, and contours of fewer than three vertices.
void Sweep::remove_degenerate_edges() {
  HalfEdge* e_head = &mesh_.e_head.e;
  for (HalfEdge* e = e_head->next, *e_next = nullptr; e != e_head; e = e_next) {
    e_next = e->next;
    HalfEdge* e_lnext = e->lnext;
    if (vert_eq(e->org, e->dst()) && e->lnext->lnext != e) {
      splice_merge_vertices(e_lnext, e);  // deletes e's origin
      mesh_.remove(e);                    // e is a self-loop now
      e = e_lnext;
      e_lnext = e->lnext;
    }
    if (e_lnext->lnext == e) {
      if (e_lnext != e) {
        if (e_lnext == e_next || e_lnext == e_next->sym) e_next = e_next->next;
        mesh_.remove(e_lnext);
      }
      if (e == e_next || e == e_next->sym) e_next = e_next->next;
      mesh_.remove(e);
    }
  }
}

// Faces of two edges left by splices of processed edges (the dirty-region
// walk catches the others).
void Sweep::remove_degenerate_faces() {
  for (Face* f = mesh_.f_head.next, *f_next = nullptr; f != &mesh_.f_head; f = f_next) {
    f_next = f->next;
    HalfEdge* e = f->an_edge;
    if (e->lnext->lnext == e) {
      add_winding(e->onext, e);
      mesh_.remove(e);
    }
  }
}

void Sweep::run() {
  tess_.fatal_error = false;
  remove_degenerate_edges();
  for (Vertex* v = mesh_.v_head.next; v != &mesh_.v_head; v = v->next) queue_.add_initial(v);
  queue_.sort();
  add_sentinel(-sentinel_coord);
  add_sentinel(sentinel_coord);

  while (Vertex* v = queue_.extract_min()) {
    // Vertices at exactly the same place are merged into one event.
    for (;;) {
      Vertex* v_next = queue_.minimum();
      if (v_next == nullptr || !vert_eq(v_next, v)) break;
      v_next = queue_.extract_min();
      splice_merge_vertices(v->an_edge, v_next->an_edge);
    }
    sweep_event(v);
  }

  // Left in the dictionary: the two sentinels and at most one temporary edge.
  while (head_.above != &head_) delete_region(head_.above);
  remove_degenerate_faces();
}

}  // namespace

void compute_interior(GLUtesselator& tess) {
  Sweep sweep(tess, *tess.mesh);
  sweep.run();
}

}  // namespace glint::glu::tess
