#include "glu_nurbs_mono.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

// Everything is in float, as libnurbs computes it (its Real), so that every
// comparison against a grid line and every cast to a grid index falls as
// libnurbs' does. Names follow libnurbs' where that helps to compare: a
// chain is the vertices of one side of the monotone piece from top to
// bottom (the left one counter-clockwise from the top, the right one
// clockwise), a grid chain one grid point per grid line along a side.

namespace glint::glu {
namespace {

using Point = glm::vec2;
using Chain = std::vector<Point>;

// libnurbs' ZERO, a double.
constexpr double near_zero = 0.00001;

float area(Point a, Point b, Point c) {
  const float bx = b.x - a.x, by = b.y - a.y, cx = c.x - a.x, cy = c.y - a.y;
  return bx * cy - cx * by;
}

// compV2InY / compV2InX: by v then u, or by u then v.
int compare_y(Point a, Point b) {
  if (a.y < b.y || (a.y == b.y && a.x < b.x)) return -1;
  return a == b ? 0 : 1;
}
int compare_x(Point a, Point b) {
  if (a.x < b.x || (a.x == b.x && a.y < b.y)) return -1;
  return a == b ? 0 : 1;
}
using Compare = int (*)(Point, Point);

class MonoSampler {
 public:
  MonoSampler(std::span<const float> us, std::span<const float> vs) : us_(us), vs_(vs) {}

  bool failed() const { return failed_; }
  MonoPieceTriangulation take() { return std::move(result_); }

  void sample(std::span<const MonoLine> piece, bool u_linear, bool v_linear);

 private:
  // gridBoundaryChain: one grid point per grid line, lines first_line, first_line - 1, ...
  struct GridChain {
    int first_line = 0;
    std::vector<int> point;  // the grid point's index along u on each line
    std::vector<int> inner;  // the end of the whole cells between this line and the one above
    int lines() const { return int(point.size()); }
    int line(int i) const { return first_line - i; }
  };

  // Out-of-range reads are where libnurbs would read outside its arrays: not reproduced.
  Point at(const Chain& chain, int i) {
    if (i < 0 || i >= int(chain.size())) {
      failed_ = true;
      return {};
    }
    return chain[std::size_t(i)];
  }
  float u(int i) {
    if (i < 0 || i >= int(us_.size())) {
      failed_ = true;
      return 0;
    }
    return us_[std::size_t(i)];
  }
  float v(int j) {
    if (j < 0 || j >= int(vs_.size())) {
      failed_ = true;
      return 0;
    }
    return vs_[std::size_t(j)];
  }
  float v_of(const GridChain& g, int i) { return v(g.line(i)); }
  float u_of(const GridChain& g, int i) { return u(index(g.point, i)); }
  Point vertex_of(const GridChain& g, int i) { return {u_of(g, i), v_of(g, i)}; }
  int index(const std::vector<int>& values, int i) {
    if (i < 0 || i >= int(values.size())) {
      failed_ = true;
      return 0;
    }
    return values[std::size_t(i)];
  }
  int point_of(const GridChain& g, int i) { return index(g.point, i); }
  int inner_of(const GridChain& g, int i) { return index(g.inner, i); }

  // primStream: a fan of no vertices is dropped.
  void fan(std::vector<Point> vertices) {
    if (!vertices.empty()) result_.fans.push_back(std::move(vertices));
  }
  void triangle(Point a, Point b, Point c) { fan({a, b, c}); }

  // vertexArray's searches, over chain[start..end].
  int find_index_below(const Chain& c, float at_v, int start, int end);
  int find_index_strict_below(const Chain& c, float at_v, int start, int end);
  int find_index_first_above_equal(const Chain& c, float at_v, int start, int end);
  int find_index_above(const Chain& c, float at_v, int start, int end);
  int skip_equality_from_start(const Chain& c, float at_v, int start, int end);
  int lookfor(const GridChain& g, float at_v, int i1, int i2);

  void grid_indices_left(std::span<const MonoLine> piece, std::size_t top, int first, int last, GridChain& out);
  void grid_indices_right(std::span<const MonoLine> piece, std::size_t top, int first, int last, GridChain& out);

  class ReflexChain;
  void mono_rec(Point top, Point bot, const Chain& inc, int inc_current, int inc_end, const Chain& dec, int dec_current,
                int dec_end, Compare compare);
  void mono_polygon(const std::vector<Point>& heads, Compare compare);
  std::vector<std::size_t> interior_cusps_in_u(const std::vector<Point>& heads);
  void split_at_cusp(const std::vector<Point>& heads, std::size_t cusp);
  void mono_opt(const std::vector<Point>& heads);
  void mono_rec_gen_opt(Point top, Point bot, const Chain& inc, int inc_current, int inc_end, const Chain& dec,
                        int dec_current, int dec_end);
  void mono_chain(Point top, Point bot, const Chain& chain, int small, int large, bool increasing);

  void sample_rec(Point top, Point bot, const Chain& left, int left_start, const Chain& right, int right_start,
                  const GridChain& left_grid, const GridChain& right_grid, int grid_start);
  bool find_neck(const Chain& left, int bot_left, const Chain& right, int bot_right, const GridChain& left_grid,
                 const GridChain& right_grid, int grid_start, int& neck_left, int& neck_right);
  struct Corner {
    int where = 1;  // 0: on the left chain, 1: the top (or bottom) vertex, 2: on the right chain
    int index = 0;
  };
  bool intersects_chain(const Chain& chain, int start, int end, Point a, Point b);
  void find_up_corners(Point top, const Chain& left, int left_start, int left_end, const Chain& right, int right_start,
                       int right_end, float at_v, float u_left, float u_right, Corner& left_corner,
                       Corner& right_corner);
  void find_down_corners(Point bot, const Chain& left, int left_start, int left_end, const Chain& right,
                         int right_start, int right_end, float at_v, float u_left, float u_right, Corner& left_corner,
                         Corner& right_corner);

  void left_end_fan(const GridChain& g, int i);
  void right_end_fan(const GridChain& g, int i);
  void fan_with_point(int line, int u_left, int u_right, Point vertex);
  void xy_mono(const Chain& upper, const Chain& lower);
  void strip_of_fan(const Chain& chain, int large, int small, int line, int u_small, int u_large, bool grid_up,
                    bool left_side);

  void comp_left(Point top, Point bot, const Chain& left, int left_start, int left_end, const Chain& right,
                 int right_start, int right_end, const GridChain& g, int grid1, int grid2, Corner up, Corner down);
  void comp_right(Point top, Point bot, const Chain& left, int left_start, int left_end, const Chain& right,
                  int right_start, int right_end, const GridChain& g, int grid1, int grid2, Corner up, Corner down);
  void left_region_gen(Point top, Point bot, const Chain& left, int left_start, int left_end, const GridChain& g,
                       int grid_begin, int grid_end, const Chain& right, int up_begin, int up_end, int down_begin,
                       int down_end);
  void right_region_gen(Point top, Point bot, const Chain& right, int right_start, int right_end, const GridChain& g,
                        int grid_begin, int grid_end, const Chain& left, int up_begin, int up_end, int down_begin,
                        int down_end);
  void left_region(Point upper, Point lower, const GridChain& g, int begin, int end);
  void right_region(Point upper, Point lower, const GridChain& g, int begin, int end);
  void left_strip(const Chain& left, int top_index, int bot_index, const GridChain& g, int grid_start, int grid_end);
  void right_strip(const Chain& right, int top_index, int bot_index, const GridChain& g, int grid_start, int grid_end);
  int check_middle(const Chain& chain, int begin, int end, float v_up, float v_below);
  void left_one_step(const Chain& left, int begin, int end, const GridChain& g, int grid_start);
  void right_one_step(const Chain& right, int begin, int end, const GridChain& g, int grid_start);

  void comp_top(Point top, const Chain& left, int left_start, const Chain& right, int right_start,
                const GridChain& left_grid, const GridChain& right_grid, int grid1, Corner up_left, Corner up_right);
  void top_right_with_grid_line(Point top, const Chain& right, int right_start, int right_end, int line, int u_left,
                                int u_right);
  void comp_top_simple(Point top, const Chain& left, int left_start, const Chain& right, int right_start,
                       const GridChain& left_grid, const GridChain& right_grid, int grid1, Corner up_left,
                       Corner up_right);
  void comp_top_simple_opt(int line, Point top, Point bot, const Chain& inc, int inc_current, int inc_end,
                           const Chain& dec, int dec_current, int dec_end);
  void comp_bot(Point bot, const Chain& left, int left_end, const Chain& right, int right_end,
                const GridChain& left_grid, const GridChain& right_grid, int grid, Corner down_left, Corner down_right);
  void bot_right_with_grid_line(Point bot, const Chain& right, int right_end, int right_corner, int line, int u_left,
                                int u_right);
  void bot_left_with_grid_line(Point bot, const Chain& left, int left_end, int left_corner, int line, int u_left,
                               int u_right);
  void comp_bot_simple(Point bot, const Chain& left, int left_end, const Chain& right, int right_end,
                       const GridChain& left_grid, const GridChain& right_grid, int grid, Corner down_left,
                       Corner down_right);

  std::span<const float> us_, vs_;
  MonoPieceTriangulation result_;
  bool failed_ = false;
};

int MonoSampler::find_index_below(const Chain& c, float at_v, int start, int end) {
  if (start > end) return end + 1;
  if (at(c, end).y > at_v) return end + 1;
  int i = end - 1;
  for (; i >= start; --i)
    if (at(c, i).y > at_v) break;
  return i + 1;
}

int MonoSampler::find_index_strict_below(const Chain& c, float at_v, int start, int end) {
  if (start > end) return end + 1;
  if (at(c, end).y >= at_v) return end + 1;
  int i = end - 1;
  for (; i >= start; --i)
    if (at(c, i).y >= at_v) break;
  return i + 1;
}

int MonoSampler::find_index_first_above_equal(const Chain& c, float at_v, int start, int end) {
  if (start > end) return start - 1;
  if (at(c, start).y < at_v) return start - 1;
  int i = start;
  for (; i <= end; ++i)
    if (at(c, i).y <= at_v) break;
  if (i > end) return end;
  return at(c, i).y == at_v ? i : i - 1;
}

int MonoSampler::find_index_above(const Chain& c, float at_v, int start, int end) {
  if (start > end) return start - 1;
  if (at(c, start).y < at_v) return start - 1;
  int i = start + 1;
  for (; i <= end; ++i)
    if (at(c, i).y < at_v) break;
  return i - 1;
}

int MonoSampler::skip_equality_from_start(const Chain& c, float at_v, int start, int end) {
  if (at(c, start).y != at_v) return start;
  int i = start + 1;
  for (; i <= end; ++i)
    if (at(c, i).y != at_v) break;
  return i - 1;
}

int MonoSampler::lookfor(const GridChain& g, float at_v, int i1, int i2) {
  while (i1 < i2 - 1) {
    const int mid = (i1 + i2) / 2;
    if (at_v > v_of(g, mid))
      i2 = mid;
    else
      i1 = mid;
  }
  return i1;
}

// findLeftGridIndices: on each grid line from first down to last, the first
// grid point right of the left chain, and the first right of the chain
// between this line and the one above (the whole cells' left end).
void MonoSampler::grid_indices_left(std::span<const MonoLine> piece, std::size_t top, int first, int last,
                                    GridChain& out) {
  const int nu = int(us_.size());
  const float u_min = us_.front(), u_max = us_.back();
  std::size_t line = top;
  float v_tail = float(v(first) + 1.0);
  float max_u = u_min, slope = 0;
  bool horizontal = false;
  for (int i = first; i >= last; --i) {
    const float grid_v = v(i);
    if (v_tail > grid_v) {
      while ((v_tail = piece[line].back().y) > grid_v) {
        max_u = std::max(max_u, piece[line].back().x);
        line = (line + 1) % piece.size();
      }
      const Point head = piece[line].front(), tail = piece[line].back();
      horizontal = std::fabs(head.y - v_tail) < near_zero;
      if (!horizontal) slope = (head.x - tail.x) / (head.y - v_tail);
    }
    const Point head = piece[line].front(), tail = piece[line].back();
    float crossing = horizontal ? std::max(head.x, tail.x) : slope * (grid_v - v_tail) + tail.x;
    max_u = std::max(max_u, crossing);
    if (crossing < u_min && crossing >= u_min - near_zero) crossing = u_min;
    if (crossing > u_max && crossing <= u_max + near_zero) crossing = u_max;
    if (!(crossing >= u_min && crossing <= u_max)) failed_ = true;
    int point = crossing == u_max ? nu - 1 : int((crossing - u_min) / (u_max - u_min) * float(nu - 1)) + 1;
    if (point >= nu) point = nu - 1;
    out.point.push_back(point);
    out.inner.push_back(int((max_u - u_min) / (u_max - u_min) * float(nu - 1)) + 1);
    max_u = crossing;
  }
}

// findRightGridIndices, the same from the right chain.
void MonoSampler::grid_indices_right(std::span<const MonoLine> piece, std::size_t top, int first, int last,
                                     GridChain& out) {
  const int nu = int(us_.size());
  const float u_min = us_.front(), u_max = us_.back();
  std::size_t line = (top + piece.size() - 1) % piece.size();
  float v_head = piece[line].back().y;
  float min_u = u_max, slope = 0;
  for (int i = first; i >= last; --i) {
    const float grid_v = v(i);
    if (v_head >= grid_v) {
      while ((v_head = piece[line].front().y) > grid_v) {
        min_u = std::min(min_u, piece[line].front().x);
        line = (line + piece.size() - 1) % piece.size();
      }
      for (std::size_t steps = 0; piece[line].front().y == grid_v; ++steps) {
        if (steps == piece.size()) {
          failed_ = true;
          return;
        }
        line = (line + piece.size() - 1) % piece.size();
      }
      const Point head = piece[line].front(), tail = piece[line].back();
      if (tail.y == head.y) {
        failed_ = true;
        return;
      }
      slope = (tail.x - head.x) / (tail.y - head.y);
    }
    const Point head = piece[line].front();
    float crossing = slope * (grid_v - head.y) + head.x;
    if (crossing < u_min)
      crossing = u_min;
    else if (crossing > u_max)
      crossing = u_max;
    min_u = std::min(min_u, crossing);
    out.point.push_back(crossing == u_min ? 0
                                          : int(std::ceil((crossing - u_min) / (u_max - u_min) * float(nu - 1))) - 1);
    out.inner.push_back(int(std::ceil((min_u - u_min) / (u_max - u_min) * float(nu - 1))) - 1);
    min_u = crossing;
  }
}

// reflexChain: the vertices not yet triangulated, a reflex chain; each new
// vertex takes a fan over the ones it sees convex.
class MonoSampler::ReflexChain {
 public:
  ReflexChain(MonoSampler& sampler, bool increasing) : sampler_(sampler), increasing_(increasing) {}

  void add(Point vertex) {
    if (queue_.size() <= 1) {
      queue_.push_back(vertex);
      return;
    }
    const int j = int(queue_.size()) - 1;
    int i = j;
    for (; i >= 1; --i) {
      const Point a = queue_[std::size_t(i - 1)], b = queue_[std::size_t(i)];
      const bool reflex = increasing_ ? area(a, b, vertex) <= 0 : area(vertex, b, a) <= 0;
      if (reflex) break;
    }
    if (i < j) {
      std::vector<Point> fan{vertex};
      if (increasing_)
        for (int k = i; k <= j; ++k) fan.push_back(queue_[std::size_t(k)]);
      else
        for (int k = j; k >= i; --k) fan.push_back(queue_[std::size_t(k)]);
      sampler_.fan(std::move(fan));
    }
    queue_.resize(std::size_t(i + 1));
    queue_.push_back(vertex);
  }

  void fan_from(Point vertex) {
    std::vector<Point> fan{vertex};
    if (increasing_)
      fan.insert(fan.end(), queue_.begin(), queue_.end());
    else
      fan.insert(fan.end(), queue_.rbegin(), queue_.rend());
    sampler_.fan(std::move(fan));
  }

 private:
  MonoSampler& sampler_;
  bool increasing_;
  std::vector<Point> queue_;
};

// monoTriangulationRecGen (and monoTriangulationRec, ...Fun, ...FunGen,
// which differ only in where the chains end and how vertices compare): a
// monotone polygon from its top down, the two chains merged by height.
void MonoSampler::mono_rec(Point top, Point bot, const Chain& inc, int inc_current, int inc_end, const Chain& dec,
                           int dec_current, int dec_end, Compare compare) {
  for (;;) {
    if (failed_ || (inc_current > inc_end && dec_current > dec_end)) return;
    if (inc_current > inc_end || dec_current > dec_end) {
      const bool increasing = dec_current > dec_end;
      ReflexChain chain(*this, increasing);
      chain.add(top);
      if (increasing)
        for (int i = inc_current; i <= inc_end; ++i) chain.add(at(inc, i));
      else
        for (int i = dec_current; i <= dec_end; ++i) chain.add(at(dec, i));
      chain.add(bot);
      return;
    }
    if (compare(at(inc, inc_current), at(dec, dec_current)) <= 0) {
      ReflexChain chain(*this, false);
      chain.add(top);
      int i = dec_current;
      for (; i <= dec_end; ++i) {
        if (compare(at(inc, inc_current), at(dec, i)) > 0) break;
        chain.add(at(dec, i));
      }
      chain.fan_from(at(inc, inc_current));
      top = at(dec, i - 1);
      dec_current = i;
    } else {
      ReflexChain chain(*this, true);
      chain.add(top);
      int i = inc_current;
      for (; i <= inc_end; ++i) {
        if (compare(at(inc, i), at(dec, dec_current)) <= 0) break;
        chain.add(at(inc, i));
      }
      chain.fan_from(at(dec, dec_current));
      top = at(inc, i - 1);
      inc_current = i;
    }
  }
}

// monoTriangulationFun over a polygon of two-point lines (their heads, in
// the polygon's order from its first line).
void MonoSampler::mono_polygon(const std::vector<Point>& heads, Compare compare) {
  const std::size_t n = heads.size();
  std::size_t top = 0, bot = 0;
  for (std::size_t k = 1; k < n; ++k) {
    if (compare(heads[top], heads[k]) < 0) top = k;
    if (compare(heads[bot], heads[k]) > 0) bot = k;
  }
  Chain inc, dec;
  for (std::size_t k = (top + 1) % n; k != bot; k = (k + 1) % n) inc.push_back(heads[k]);
  for (std::size_t k = (top + n - 1) % n; k != bot; k = (k + n - 1) % n) dec.push_back(heads[k]);
  if (inc.empty() && dec.empty()) return;
  mono_rec(heads[top], heads[bot], inc, 0, int(inc.size()) - 1, dec, 0, int(dec.size()) - 1, compare);
}

// findInteriorCuspsX: vertices extreme in u among their neighbours where
// the polygon turns clockwise.
std::vector<std::size_t> MonoSampler::interior_cusps_in_u(const std::vector<Point>& heads) {
  const std::size_t n = heads.size();
  std::vector<std::size_t> cusps;
  for (std::size_t k = 0; k < n; ++k) {
    const Point previous = heads[(k + n - 1) % n], here = heads[k], next = heads[(k + 1) % n];
    const int to_previous = compare_x(here, previous), to_next = compare_x(here, next);
    if (!((to_previous != -1 && to_next != -1) || (to_previous != 1 && to_next != 1))) continue;
    // isReflexX scales the differences by 10 before the test against 1e-6.
    const float bx = 10 * (here.x - previous.x), by = 10 * (here.y - previous.y);
    const float cx = 10 * (next.x - previous.x), cy = 10 * (next.y - previous.y);
    if (bx * cy - cx * by < -1.0e-6) cusps.push_back(k);
  }
  return cusps;
}

// A polygon with one interior cusp in u, split by the diagonal from the
// cusp to the first vertex after it beyond it in u (findDiagonal_singleCuspX,
// connectDiagonal_2slines), each half then monotone in u; where there is no
// such vertex, the whole polygon as it is.
void MonoSampler::split_at_cusp(const std::vector<Point>& heads, std::size_t cusp) {
  const std::size_t n = heads.size();
  const Point at_cusp = heads[cusp];
  const int beyond = compare_x(at_cusp, heads[(cusp + 1) % n]) == -1 ? 1 : -1;
  std::size_t other = 0;
  for (; other + 1 < n; ++other)
    if (compare_x(at_cusp, heads[(cusp + 1 + other) % n]) == beyond) break;
  if (other + 1 == n) {
    mono_polygon(heads, compare_x);
    return;
  }
  other = (cusp + 1 + other) % n;
  // The half from the cusp to the other end, and the half from there back.
  std::vector<Point> first{heads[other]}, second{at_cusp};
  for (std::size_t k = cusp; k != other; k = (k + 1) % n) first.push_back(heads[k]);
  for (std::size_t k = other; k != cusp; k = (k + 1) % n) second.push_back(heads[k]);
  mono_polygon(first, compare_x);
  mono_polygon(second, compare_x);
}

// monoTriangulationOpt.
void MonoSampler::mono_opt(const std::vector<Point>& heads) {
  const std::vector<std::size_t> cusps = interior_cusps_in_u(heads);
  if (cusps.empty())
    mono_polygon(heads, compare_x);
  else if (cusps.size() == 1)
    split_at_cusp(heads, cusps.front());
  else
    mono_polygon(heads, compare_y);
}

// monoTriangulationRecGenOpt: the polygon top, inc chain, bottom, dec chain
// reversed, triangulated monotone in u, split first at an interior cusp; with
// more than one libnurbs partitions it (monoPolyPart), not reproduced here.
void MonoSampler::mono_rec_gen_opt(Point top, Point bot, const Chain& inc, int inc_current, int inc_end,
                                   const Chain& dec, int dec_current, int dec_end) {
  std::vector<Point> heads{top};
  for (int i = inc_current; i <= inc_end; ++i) heads.push_back(at(inc, i));
  heads.push_back(bot);
  for (int i = dec_end; i >= dec_current; --i) heads.push_back(at(dec, i));
  if (failed_) return;
  const std::vector<std::size_t> cusps = interior_cusps_in_u(heads);
  if (cusps.empty())
    mono_polygon(heads, compare_x);
  else if (cusps.size() == 1)
    split_at_cusp(heads, cusps.front());
  else
    failed_ = true;
}

// monoTriangulation2: a chain (increasing: a left one) closed by its top and bottom.
void MonoSampler::mono_chain(Point top, Point bot, const Chain& chain, int small, int large, bool increasing) {
  for (;;) {
    if (failed_ || small > large) return;
    if (small == large) {
      if (increasing)
        triangle(at(chain, small), bot, top);
      else
        triangle(at(chain, small), top, bot);
      return;
    }
    if (increasing && bot.y == at(chain, large).y) {
      triangle(bot, at(chain, large - 1), at(chain, large));
      --large;
      continue;
    }
    if (!increasing && top.y == at(chain, small).y) {
      triangle(top, at(chain, small + 1), at(chain, small));
      ++small;
      continue;
    }
    ReflexChain reflex(*this, increasing);
    reflex.add(top);
    for (int i = small; i <= large; ++i) reflex.add(at(chain, i));
    reflex.add(bot);
    return;
  }
}

void MonoSampler::sample(std::span<const MonoLine> piece, bool u_linear, bool v_linear) {
  const int nu = int(us_.size()), nv = int(vs_.size());
  if (piece.size() < 3) {
    failed_ = true;
    return;
  }
  // slice_new: a grid of two lines along u on a surface not linear either way (or of two lines
  // either way on one linear in u) is one monotone triangulation of the whole piece, top down
  // (monoTriangulationFunBackend); sampleMonoPoly's own paths for other grids of two lines
  // (convex pieces, cusps in u) are not reproduced.
  const bool whole_piece = ((nu <= 2 || nv <= 2) && u_linear) || (!u_linear && !v_linear && nu == 2 && nv > 2);
  if (!whole_piece && (nu <= 2 || nv <= 2)) {
    failed_ = true;
    return;
  }
  std::size_t top = 0, bot = 0;
  for (std::size_t k = 1; k < piece.size(); ++k) {
    if (compare_y(piece[top].front(), piece[k].front()) < 0) top = k;
    if (compare_y(piece[bot].front(), piece[k].front()) > 0) bot = k;
  }
  const Point top_vertex = piece[top].front(), bot_vertex = piece[bot].front();
  Chain left, right;
  for (std::size_t i = 1; i + 1 < piece[top].size(); ++i) left.push_back(piece[top][i]);
  for (std::size_t k = (top + 1) % piece.size(); k != bot; k = (k + 1) % piece.size())
    for (std::size_t i = 0; i + 1 < piece[k].size(); ++i) left.push_back(piece[k][i]);
  for (std::size_t k = (top + piece.size() - 1) % piece.size(); k != bot; k = (k + piece.size() - 1) % piece.size())
    for (std::size_t i = piece[k].size() - 1; i-- > 0;) right.push_back(piece[k][i]);
  for (std::size_t i = piece[bot].size() - 1; i-- > 1;) right.push_back(piece[bot][i]);
  if (whole_piece) {
    mono_rec(top_vertex, bot_vertex, left, 0, int(left.size()) - 1, right, 0, int(right.size()) - 1, compare_y);
    return;
  }

  const float v_min = vs_.front(), v_max = vs_.back();
  const int first = int((top_vertex.y - v_min) / (v_max - v_min) * float(nv - 1));
  const int last = int((bot_vertex.y - v_min) / (v_max - v_min) * float(nv - 1)) + 1;
  GridChain left_grid{first, {}, {}}, right_grid{first, {}, {}};
  grid_indices_left(piece, top, first, last, left_grid);
  grid_indices_right(piece, top, first, last, right_grid);
  if (failed_) return;
  sample_rec(top_vertex, bot_vertex, left, 0, right, 0, left_grid, right_grid, 0);
}

// sampleMonoPolyRec: the piece cut into connected components of grid lines
// with inner points, each sampled on its own, at the necks between them.
void MonoSampler::sample_rec(Point top, Point bot, const Chain& left, int left_start, const Chain& right,
                             int right_start, const GridChain& left_grid, const GridChain& right_grid, int grid_start) {
  const int lines = left_grid.lines();
  for (;;) {
    if (failed_ || top.y <= bot.y) return;
    int i = grid_start;
    while (i < lines && !(v_of(left_grid, i) < top.y)) ++i;
    int index1 = i, skipped = 0;
    while (index1 < lines && !(point_of(left_grid, index1) <= point_of(right_grid, index1))) {
      ++skipped;
      ++index1;
    }
    if (index1 >= lines) {
      // No grid line with an inner point: a narrow piece, top down if it spans two lines or more.
      if (skipped < 2)
        mono_rec_gen_opt(top, bot, left, left_start, int(left.size()) - 1, right, right_start, int(right.size()) - 1);
      else
        mono_rec(top, bot, left, left_start, int(left.size()) - 1, right, right_start, int(right.size()) - 1,
                 compare_y);
      return;
    }
    int index2 = index1 + 1;
    while (index2 < lines && inner_of(left_grid, index2) <= inner_of(right_grid, index2)) ++index2;
    --index2;

    int bot_left = find_index_strict_below(left, v_of(left_grid, index2), left_start, int(left.size()) - 1);
    int bot_right = find_index_strict_below(right, v_of(right_grid, index2), right_start, int(right.size()) - 1);
    int neck_left = 0, neck_right = 0;
    Point component_bot, next_top;
    int next_left_start = 0, next_right_start = 0;
    if (!find_neck(left, bot_left, right, bot_right, left_grid, right_grid, index2, neck_left, neck_right)) {
      component_bot = bot;
      next_top = bot;
      bot_left = int(left.size()) - 1;
      bot_right = int(right.size()) - 1;
    } else if (at(left, neck_left).y <= at(right, neck_right).y) {
      component_bot = at(left, neck_left);
      bot_left = neck_left - 1;
      bot_right = neck_right;
      next_top = at(right, neck_right);
      next_left_start = neck_left;
      next_right_start = neck_right + 1;
    } else {
      component_bot = at(right, neck_right);
      bot_left = neck_left;
      bot_right = neck_right - 1;
      next_top = at(left, neck_left);
      next_left_start = neck_left + 1;
      next_right_start = neck_right;
    }
    Corner up_left, up_right, down_left, down_right;
    find_up_corners(top, left, left_start, bot_left, right, right_start, bot_right, v_of(left_grid, index1),
                    u_of(left_grid, index1), u_of(right_grid, index1), up_left, up_right);
    find_down_corners(component_bot, left, left_start, bot_left, right, right_start, bot_right, v_of(left_grid, index2),
                      u_of(left_grid, index2), u_of(right_grid, index2), down_left, down_right);
    if (failed_) return;

    // sampleConnectedComp: the left and right bands, the top and the bottom, then the whole cells.
    comp_left(top, component_bot, left, left_start, bot_left, right, right_start, bot_right, left_grid, index1, index2,
              up_left, down_left);
    comp_right(top, component_bot, left, left_start, bot_left, right, right_start, bot_right, right_grid, index1,
               index2, up_right, down_right);
    comp_top(top, left, left_start, right, right_start, left_grid, right_grid, index1, up_left, up_right);
    comp_bot(component_bot, left, bot_left, right, bot_right, left_grid, right_grid, index2, down_left, down_right);
    for (int k = index1; k < index2; ++k) {
      const int first = inner_of(left_grid, k + 1), last = inner_of(right_grid, k + 1);
      // A row without cells still gives mapmesh2f's strip of one column, where it makes them by rows.
      if (last >= first) result_.rows.push_back({left_grid.line(k + 1), first, last});
    }

    top = next_top;
    left_start = next_left_start;
    right_start = next_right_start;
    grid_start = index2 + 1;
  }
}

// findNeckF: below a component, the narrowest pair of chain vertices above
// the next grid line with an inner point.
bool MonoSampler::find_neck(const Chain& left, int bot_left, const Chain& right, int bot_right,
                            const GridChain& left_grid, const GridChain& right_grid, int grid_start, int& neck_left,
                            int& neck_right) {
  if (bot_left >= int(left.size()) || bot_right >= int(right.size())) return false;
  const float neck_v = std::min(at(left, bot_left).y, at(right, bot_right).y);
  int lower = grid_start;
  for (; lower < left_grid.lines(); ++lower)
    if (v_of(left_grid, lower) <= neck_v && point_of(left_grid, lower) <= point_of(right_grid, lower)) break;
  if (lower == left_grid.lines()) return false;
  const float lower_v = v_of(left_grid, lower);
  const int bot_left2 =
      std::max(bot_left, find_index_first_above_equal(left, lower_v, bot_left, int(left.size()) - 1) - 1);
  const int bot_right2 =
      std::max(bot_right, find_index_first_above_equal(right, lower_v, bot_right, int(right.size()) - 1) - 1);
  neck_left = bot_left;
  for (int i = bot_left + 1; i <= bot_left2; ++i)
    if (at(left, i).x > at(left, neck_left).x) neck_left = i;
  neck_right = bot_right;
  for (int i = bot_right + 1; i <= bot_right2; ++i)
    if (at(right, i).x < at(right, neck_right).x) neck_right = i;
  return true;
}

// DBG_intersectChain: whether a-b crosses one of the chain's edges (but its last), strictly.
bool MonoSampler::intersects_chain(const Chain& chain, int start, int end, Point a, Point b) {
  for (int i = start; i <= end - 2; ++i) {
    const Point c = at(chain, i), d = at(chain, i + 1);
    if (area(c, d, a) * area(c, d, b) < 0 && area(a, b, c) * area(a, b, d) < 0) return true;
  }
  return false;
}

// findUpCorners: the chain vertices (or the top) that close the component's
// top with the first grid line's inner points, at u_left and u_right.
void MonoSampler::find_up_corners(Point top, const Chain& left, int left_start, int left_end, const Chain& right,
                                  int right_start, int right_end, float at_v, float u_left, float u_right,
                                  Corner& left_corner, Corner& right_corner) {
  const Point left_grid_point(u_left, at_v), right_grid_point(u_right, at_v);
  const int index1 = find_index_first_above_equal(left, at_v, left_start, left_end);
  int index2 = find_index_first_above_equal(right, at_v, right_start, right_end);
  // libnurbs tests index2 against the left chain's start here.
  if (index2 >= left_start) index2 = skip_equality_from_start(right, at_v, index2, right_end);

  if (index1 < left_start && index2 < right_start) {
    left_corner = {1, 0};
    right_corner = {1, 0};
  } else if (index1 < left_start) {
    right_corner = {2, index2};
    float least = at(right, index2).x;
    int least_at = index2;
    for (int i = index2 - 1; i >= right_start; --i)
      if (at(right, i).x < least) {
        least = at(right, i).x;
        least_at = i;
      }
    if (intersects_chain(right, right_start, right_end, left_grid_point, top))
      left_corner = {2, index2};
    else if (top.x < least)
      left_corner = {1, 0};
    else
      left_corner = {2, least_at};
  } else if (index2 < right_start) {
    left_corner = {0, index1};
    float most = at(left, index1).x;
    int most_at = index1;
    for (int i = index1 - 1; i >= left_start; --i)
      if (at(left, i).x > most) {
        most = at(left, i).x;
        most_at = i;
      }
    if (intersects_chain(left, left_start, left_end, right_grid_point, top))
      right_corner = {0, index1};
    else if (top.x > most)
      right_corner = {1, 0};
    else
      right_corner = {0, most_at};
  } else if (at(left, index1).y <= at(right, index2).y) {
    left_corner = {0, index1};
    float most = at(left, index1).x;
    int most_at = index1;
    for (int i = index1 - 1; i >= left_start; --i) {
      if (at(left, i).y > at(right, index2).y) break;
      if (at(left, i).x > most) {
        most = at(left, i).x;
        most_at = i;
      }
    }
    if (intersects_chain(left, left_start, left_end, right_grid_point, at(right, index2)))
      right_corner = {0, index1};
    else if (most >= at(right, index2).x || most >= u_right)
      right_corner = {0, most_at};
    else
      right_corner = {2, index2};
  } else {
    right_corner = {2, index2};
    float least = at(right, index2).x;
    int least_at = index2;
    for (int i = index2 - 1; i >= right_start; --i) {
      if (at(right, i).y > at(left, index1).y) break;
      if (at(right, i).x < least) {
        least = at(right, i).x;
        least_at = i;
      }
    }
    if (intersects_chain(right, right_start, right_end, left_grid_point, at(left, index1)))
      left_corner = {2, index2};
    else if (least <= at(left, index1).x || least <= u_left)
      left_corner = {2, least_at};
    else
      left_corner = {0, index1};
  }
}

// findDownCorners: the same at the component's bottom.
void MonoSampler::find_down_corners(Point bot, const Chain& left, int left_start, int left_end, const Chain& right,
                                    int right_start, int right_end, float at_v, float u_left, float u_right,
                                    Corner& left_corner, Corner& right_corner) {
  const Point left_grid_point(u_left, at_v), right_grid_point(u_right, at_v);
  const int index1 = find_index_below(left, at_v, left_start, left_end);
  int index2 = find_index_below(right, at_v, right_start, right_end);
  if (index2 <= right_end) index2 = skip_equality_from_start(right, at_v, index2, right_end);

  if (index1 > left_end && index2 > right_end) {
    left_corner = {1, 0};
    right_corner = {1, 0};
  } else if (index1 > left_end) {
    right_corner = {2, index2};
    float least = at(right, index2).x;
    int least_at = index2;
    for (int i = index2 + 1; i <= right_end; ++i)
      if (at(right, i).x < least) {
        least_at = i;
        least = at(right, i).x;
      }
    if (intersects_chain(right, right_start, right_end, left_grid_point, bot))
      left_corner = {2, index2};
    else if (bot.x < least)
      left_corner = {1, 0};
    else
      left_corner = {2, least_at};
  } else if (index2 > right_end) {
    left_corner = {0, index1};
    int most_at = index1;
    for (; most_at <= left_end; ++most_at)
      if (at(left, most_at).y < at_v) break;
    if (most_at > left_end) {
      right_corner = {1, 0};
    } else {
      float most = at(left, most_at).x;
      for (int i = most_at; i <= left_end; ++i)
        if (at(left, i).x > most) {
          most_at = i;
          most = at(left, i).x;
        }
      if (intersects_chain(left, left_start, left_end, right_grid_point, bot))
        right_corner = {0, index1};
      else if (bot.x > most)
        right_corner = {1, 0};
      else
        right_corner = {0, most_at};
    }
  } else if (at(left, index1).y >= at(right, index2).y) {
    left_corner = {0, index1};
    int most_at = index1;
    float most = at(left, index1).x;
    for (int i = index1 + 1; i <= left_end; ++i) {
      if (at(left, i).y < at(right, index2).y) break;
      if (at(left, i).x > most) {
        most_at = i;
        most = at(left, i).x;
      }
    }
    if (intersects_chain(left, left_start, left_end, right_grid_point, at(right, index2)))
      right_corner = {0, index1};
    else if (most >= at(right, index2).x || most >= u_right)
      right_corner = {0, most_at};
    else
      right_corner = {2, index2};
  } else {
    right_corner = {2, index2};
    int least_at = index2;
    float least = at(right, index2).x;
    for (int i = index2 + 1; i <= right_end; ++i) {
      if (at(right, i).y < at(left, index1).y) break;
      if (at(right, i).x < least) {
        least_at = i;
        least = at(right, i).x;
      }
    }
    if (intersects_chain(right, right_start, right_end, left_grid_point, at(left, index1)))
      left_corner = {2, index2};
    else if (least <= at(left, index1).x || least <= u_left)
      left_corner = {2, least_at};
    else
      left_corner = {0, index1};
  }
}

// gridBoundaryChain::leftEndFan / rightEndFan: the step of the chain's grid
// points between lines i - 1 and i.
void MonoSampler::left_end_fan(const GridChain& g, int i) {
  const int here = point_of(g, i), above = point_of(g, i - 1);
  if (here < above) {
    std::vector<Point> vertices{vertex_of(g, i - 1)};
    for (int j = here; j <= above; ++j) vertices.push_back({u(j), v_of(g, i)});
    fan(std::move(vertices));
  } else if (here > above) {
    std::vector<Point> vertices{vertex_of(g, i)};
    for (int j = here; j >= above; --j) vertices.push_back({u(j), v_of(g, i - 1)});
    fan(std::move(vertices));
  }
}

void MonoSampler::right_end_fan(const GridChain& g, int i) {
  const int here = point_of(g, i), above = point_of(g, i - 1);
  if (here > above) {
    std::vector<Point> vertices{vertex_of(g, i - 1)};
    for (int j = above; j <= here; ++j) vertices.push_back({u(j), v_of(g, i)});
    fan(std::move(vertices));
  } else if (here < above) {
    std::vector<Point> vertices{vertex_of(g, i)};
    for (int j = above; j >= here; --j) vertices.push_back({u(j), v_of(g, i - 1)});
    fan(std::move(vertices));
  }
}

// gridWrap::outputFanWithPoint: a vertex over the grid points u_left..u_right of a line.
void MonoSampler::fan_with_point(int line, int u_left, int u_right, Point vertex) {
  if (u_left >= u_right) return;
  std::vector<Point> vertices{vertex};
  if (vertex.y > v(line))
    for (int i = u_left; i <= u_right; ++i) vertices.push_back({u(i), v(line)});
  else
    for (int i = u_right; i >= u_left; --i) vertices.push_back({u(i), v(line)});
  fan(std::move(vertices));
}

// triangulateXYMono: two rows sorted by u joined by fans from the left.
void MonoSampler::xy_mono(const Chain& upper, const Chain& lower) {
  const std::size_t n_upper = upper.size(), n_lower = lower.size();
  if (n_upper == 0 || n_lower == 0) {
    failed_ = true;
    return;
  }
  std::size_t i, j;
  Point leftmost;
  if (upper[0].x <= lower[0].x) {
    i = 1;
    j = 0;
    leftmost = upper[0];
  } else {
    i = 0;
    j = 1;
    leftmost = lower[0];
  }
  for (;;) {
    if (i >= n_upper) {
      if (j + 1 < n_lower) {
        std::vector<Point> vertices{leftmost};
        vertices.insert(vertices.end(), lower.begin() + std::ptrdiff_t(j), lower.end());
        fan(std::move(vertices));
      }
      return;
    }
    if (j >= n_lower) {
      if (i + 1 < n_upper) {
        std::vector<Point> vertices{leftmost};
        for (std::size_t k = n_upper; k-- > i;) vertices.push_back(upper[k]);
        fan(std::move(vertices));
      }
      return;
    }
    if (upper[i].x <= lower[j].x) {
      std::vector<Point> vertices{lower[j]};
      std::size_t k = i;
      while (k < n_upper && !(upper[k].x > lower[j].x)) ++k;
      --k;
      for (std::size_t l = k + 1; l-- > i;) vertices.push_back(upper[l]);  // reversed, for two-sided lighting
      vertices.push_back(leftmost);
      fan(std::move(vertices));
      i = k + 1;
      leftmost = upper[k];
    } else {
      std::vector<Point> vertices{upper[i], leftmost};
      std::size_t k = j;
      for (; k < n_lower && !(lower[k].x >= upper[i].x); ++k) vertices.push_back(lower[k]);
      fan(std::move(vertices));
      j = k;
      leftmost = lower[j - 1];
    }
  }
}

// stripOfFanLeft / stripOfFanRight: chain[small..large] against the grid
// points u_small..u_large of a line above (grid_up) or below them.
void MonoSampler::strip_of_fan(const Chain& chain, int large, int small, int line, int u_small, int u_large,
                               bool grid_up, bool left_side) {
  if (large < small) {
    failed_ = true;
    return;
  }
  Chain trim, grid;
  // Left: with the grid line above, the chain runs right as its index grows; right: the other way.
  if (grid_up == left_side)
    for (int i = small; i <= large; ++i) trim.push_back(at(chain, i));
  else
    for (int i = large; i >= small; --i) trim.push_back(at(chain, i));
  for (int i = u_small; i <= u_large; ++i) grid.push_back({u(i), v(line)});
  if (grid_up)
    xy_mono(grid, trim);
  else
    xy_mono(trim, grid);
}

int MonoSampler::check_middle(const Chain& chain, int begin, int end, float v_up, float v_below) {
  for (int i = begin; i <= end; ++i)
    if (at(chain, i).y < v_up && at(chain, i).y > v_below) return i;
  return -1;
}

// sampleCompLeft: the band between the left chain and the component's left grid points.
void MonoSampler::comp_left(Point top, Point bot, const Chain& left, int left_start, int left_end, const Chain& right,
                            int right_start, int right_end, const GridChain& g, int grid1, int grid2, Corner up,
                            Corner down) {
  const int mid1 = find_index_below(left, v_of(g, grid1), left_start, left_end);
  int mid2 = -1, grid_mid1 = 0, grid_mid2 = 0;
  if (mid1 <= left_end && grid1 < grid2 && at(left, mid1).y >= v_of(g, grid2)) {
    mid2 = find_index_above(left, v_of(g, grid2), mid1, left_end);
    grid_mid1 = lookfor(g, at(left, mid1).y, grid1, grid2);
    grid_mid2 = 1 + lookfor(g, at(left, mid2).y, grid_mid1, grid2);
  }
  Point corner_top = top, corner_bot = bot;
  int corner_left_start = left_start, corner_right_up_end = -1;
  if (up.where == 0) {
    corner_top = at(left, up.index);
    corner_left_start = up.index + 1;
  } else if (up.where == 2) {
    corner_right_up_end = up.index;
  }
  int corner_left_end = left_end, corner_right_down_start = right_end + 1;
  if (down.where == 0) {
    corner_bot = at(left, down.index);
    corner_left_end = down.index - 1;
  } else if (down.where == 2) {
    corner_right_down_start = down.index;
  }
  if (mid2 >= 0) {
    left_region_gen(corner_top, at(left, mid1), left, corner_left_start, mid1 - 1, g, grid1, grid_mid1, right,
                    right_start, corner_right_up_end, 0, -1);
    left_region_gen(at(left, mid2), corner_bot, left, mid2 + 1, corner_left_end, g, grid_mid2, grid2, right, 0, -1,
                    corner_right_down_start, right_end);
    left_strip(left, mid1, mid2, g, grid_mid1, grid_mid2);
  } else {
    left_region_gen(corner_top, corner_bot, left, corner_left_start, corner_left_end, g, grid1, grid2, right,
                    right_start, corner_right_up_end, corner_right_down_start, right_end);
  }
}

// sampleCompRight, its mirror.
void MonoSampler::comp_right(Point top, Point bot, const Chain& left, int left_start, int left_end, const Chain& right,
                             int right_start, int right_end, const GridChain& g, int grid1, int grid2, Corner up,
                             Corner down) {
  const int mid1 = find_index_below(right, v_of(g, grid1), right_start, right_end);
  int mid2 = -1, grid_mid1 = 0, grid_mid2 = 0;
  if (mid1 <= right_end && grid1 < grid2 && at(right, mid1).y >= v_of(g, grid2)) {
    mid2 = find_index_above(right, v_of(g, grid2), mid1, right_end);
    const float mid1_v = at(right, mid1).y;
    grid_mid1 = grid1;
    if (v_of(g, grid1) != mid1_v) {
      while (v_of(g, grid_mid1) > mid1_v && !failed_) ++grid_mid1;
      --grid_mid1;
    }
    const float mid2_v = at(right, mid2).y;
    for (grid_mid2 = grid_mid1 + 1; grid_mid2 <= grid2; ++grid_mid2)
      if (v_of(g, grid_mid2) <= mid2_v) break;
  }
  Point corner_top = top, corner_bot = bot;
  int corner_right_start = right_start, corner_left_up_end = -1;
  if (up.where == 2) {
    corner_top = at(right, up.index);
    corner_right_start = up.index + 1;
  } else if (up.where == 0) {
    corner_left_up_end = up.index;
  }
  int corner_right_end = right_end, corner_left_down_start = left_end + 1;
  if (down.where == 2) {
    corner_bot = at(right, down.index);
    corner_right_end = down.index - 1;
  } else if (down.where == 0) {
    corner_left_down_start = down.index;
  }
  if (mid2 >= 0) {
    right_region_gen(corner_top, at(right, mid1), right, corner_right_start, mid1 - 1, g, grid1, grid_mid1, left,
                     left_start, corner_left_up_end, 0, -1);
    right_region_gen(at(right, mid2), corner_bot, right, mid2 + 1, corner_right_end, g, grid_mid2, grid2, left, 0, -1,
                     corner_left_down_start, left_end);
    right_strip(right, mid1, mid2, g, grid_mid1, grid_mid2);
  } else {
    right_region_gen(corner_top, corner_bot, right, corner_right_start, corner_right_end, g, grid1, grid2, left,
                     left_start, corner_left_up_end, corner_left_down_start, left_end);
  }
}

// sampleLeftSingleTrimEdgeRegionGen: the chain against the grid points
// g[grid_begin..grid_end] and the right chain's sections above and below them.
void MonoSampler::left_region_gen(Point top, Point bot, const Chain& left, int left_start, int left_end,
                                  const GridChain& g, int grid_begin, int grid_end, const Chain& right, int up_begin,
                                  int up_end, int down_begin, int down_end) {
  Chain other;
  for (int i = up_begin; i <= up_end; ++i) other.push_back(at(right, i));
  other.push_back(vertex_of(g, grid_begin));
  for (int i = grid_begin + 1; i <= grid_end; ++i) {
    other.push_back(vertex_of(g, i));
    left_end_fan(g, i);
  }
  for (int i = down_begin; i <= down_end; ++i) other.push_back(at(right, i));
  mono_rec(top, bot, left, left_start, left_end, other, 0, int(other.size()) - 1, compare_y);
}

void MonoSampler::right_region_gen(Point top, Point bot, const Chain& right, int right_start, int right_end,
                                   const GridChain& g, int grid_begin, int grid_end, const Chain& left, int up_begin,
                                   int up_end, int down_begin, int down_end) {
  Chain other;
  for (int i = up_begin; i <= up_end; ++i) other.push_back(at(left, i));
  other.push_back(vertex_of(g, grid_begin));
  for (int i = grid_begin + 1; i <= grid_end; ++i) {
    other.push_back(vertex_of(g, i));
    right_end_fan(g, i);
  }
  for (int i = down_begin; i <= down_end; ++i) other.push_back(at(left, i));
  mono_rec(top, bot, other, 0, int(other.size()) - 1, right, right_start, right_end, compare_y);
}

// sampleLeftSingleTrimEdgeRegion: one chain edge against several grid lines.
void MonoSampler::left_region(Point upper, Point lower, const GridChain& g, int begin, int end) {
  Chain points{vertex_of(g, begin)};
  for (int i = begin + 1; i <= end; ++i) {
    points.push_back(vertex_of(g, i));
    left_end_fan(g, i);
  }
  mono_chain(upper, lower, points, 0, end - begin, false);
}

void MonoSampler::right_region(Point upper, Point lower, const GridChain& g, int begin, int end) {
  Chain points{vertex_of(g, begin)};
  for (int i = begin + 1; i <= end; ++i) {
    points.push_back(vertex_of(g, i));
    right_end_fan(g, i);
  }
  mono_chain(upper, lower, points, 0, end - begin, true);
}

// sampleLeftStripRecF: the chain between grid lines, a grid step at a time.
void MonoSampler::left_strip(const Chain& left, int top_index, int bot_index, const GridChain& g, int grid_start,
                             int grid_end) {
  while (!failed_ && top_index <= bot_index && grid_start < grid_end) {
    const float second_v = v_of(g, grid_start + 1);
    int index1 = top_index;
    while (at(left, index1).y > second_v && !failed_)
      if (++index1 > bot_index) break;
    if (index1 > bot_index || at(left, index1).y < second_v) --index1;
    left_one_step(left, top_index, index1, g, grid_start);
    if (at(left, index1).y == second_v) {
      top_index = index1;
      ++grid_start;
    } else if (index1 < bot_index) {
      const Point upper = at(left, index1), lower = at(left, index1 + 1);
      int index2 = grid_start + 1;
      while (v_of(g, index2) >= lower.y && !failed_)
        if (++index2 > grid_end) break;
      --index2;
      left_region(upper, lower, g, grid_start + 1, index2);
      top_index = index1 + 1;
      grid_start = index2;
    } else {
      return;
    }
  }
}

void MonoSampler::right_strip(const Chain& right, int top_index, int bot_index, const GridChain& g, int grid_start,
                              int grid_end) {
  while (!failed_ && top_index <= bot_index && grid_start < grid_end) {
    const float second_v = v_of(g, grid_start + 1);
    int index1 = top_index;
    while (at(right, index1).y >= second_v && !failed_)
      if (++index1 > bot_index) break;
    --index1;
    right_one_step(right, top_index, index1, g, grid_start);
    if (at(right, index1).y == second_v) {
      top_index = index1;
      ++grid_start;
    } else if (index1 < bot_index) {
      const Point upper = at(right, index1), lower = at(right, index1 + 1);
      int index2 = grid_start + 1;
      while (v_of(g, index2) > lower.y && !failed_)
        if (++index2 > grid_end) break;
      --index2;
      right_region(upper, lower, g, grid_start + 1, index2);
      top_index = index1 + 1;
      grid_start = index2;
    } else {
      return;
    }
  }
}

// sampleLeftOneGridStep: the chain between two grid lines. Without a vertex
// strictly between them, the lower line's step and a fan; else the polygon
// of the chain, the two lines' points and the inner vertical, monotone in u.
void MonoSampler::left_one_step(const Chain& left, int begin, int end, const GridChain& g, int grid_start) {
  if (check_middle(left, begin, end, v_of(g, grid_start), v_of(g, grid_start + 1)) < 0) {
    left_end_fan(g, grid_start + 1);
    mono_chain(vertex_of(g, grid_start), vertex_of(g, grid_start + 1), left, begin, end, true);
    return;
  }
  const int inner = inner_of(g, grid_start + 1), upper = point_of(g, grid_start), lower = point_of(g, grid_start + 1);
  const float upper_v = v_of(g, grid_start), lower_v = v_of(g, grid_start + 1);
  std::vector<Point> heads;
  for (int i = inner; i > upper; --i) heads.push_back({u(i), upper_v});
  heads.push_back({u(upper), upper_v});
  for (int i = begin; i < end; ++i) heads.push_back(at(left, i));
  heads.push_back(at(left, end));
  for (int i = lower; i < inner; ++i) heads.push_back({u(i), lower_v});
  heads.push_back({u(inner), lower_v});
  if (!failed_) mono_opt(heads);
}

void MonoSampler::right_one_step(const Chain& right, int begin, int end, const GridChain& g, int grid_start) {
  if (check_middle(right, begin, end, v_of(g, grid_start), v_of(g, grid_start + 1)) < 0) {
    right_end_fan(g, grid_start + 1);
    mono_chain(vertex_of(g, grid_start), vertex_of(g, grid_start + 1), right, begin, end, false);
    return;
  }
  const int inner = inner_of(g, grid_start + 1), upper = point_of(g, grid_start), lower = point_of(g, grid_start + 1);
  const float upper_v = v_of(g, grid_start), lower_v = v_of(g, grid_start + 1);
  std::vector<Point> heads;
  for (int i = upper; i > inner; --i) heads.push_back({u(i), upper_v});
  heads.push_back({u(inner), upper_v});
  for (int i = inner; i < lower; ++i) heads.push_back({u(i), lower_v});
  heads.push_back({u(lower), lower_v});
  for (int i = end; i > begin; --i) heads.push_back(at(right, i));
  heads.push_back(at(right, begin));
  if (!failed_) mono_opt(heads);
}

// sampleCompTop: the component's top, between its corners and the first grid line.
void MonoSampler::comp_top(Point top, const Chain& left, int left_start, const Chain& right, int right_start,
                           const GridChain& left_grid, const GridChain& right_grid, int grid1, Corner up_left,
                           Corner up_right) {
  if (up_left.where == 1 && up_right.where == 1) {
    fan_with_point(left_grid.line(grid1), point_of(left_grid, grid1), point_of(right_grid, grid1), top);
  } else if (up_left.where != 0) {
    const Point corner = up_left.where == 1 ? top : at(right, up_left.index);
    const int start = up_left.where == 1 ? right_start : up_left.index + 1;
    top_right_with_grid_line(corner, right, start, up_right.index, left_grid.line(grid1), point_of(left_grid, grid1),
                             point_of(right_grid, grid1));
  } else {
    comp_top_simple(top, left, left_start, right, right_start, left_grid, right_grid, grid1, up_left, up_right);
  }
}

// sampleTopRightWithGridLine(Post).
void MonoSampler::top_right_with_grid_line(Point top, const Chain& right, int right_start, int right_end, int line,
                                           int u_left, int u_right) {
  if (right_end < right_start) {
    fan_with_point(line, u_left, u_right, top);
    return;
  }
  // findTopRightSegment: the chain's last vertex left of the grid's right
  // point, and the start of the run decreasing in u that ends there.
  int large = right_end;
  const float limit = u(u_right);
  for (; large >= right_start; --large)
    if (at(right, large).x <= limit) break;
  int small = 0;
  if (large >= right_start) {
    small = large;
    for (; small > right_start; --small)
      if (at(right, small - 1).x >= at(right, small).x) break;
  }
  if (large < right_end) {
    const Point upper = large >= right_start ? at(right, large) : top;
    mono_rec_gen_opt(upper, {u(u_right), v(line)}, {}, 1, 0, right, large + 1, right_end);
  }
  if (large >= right_start) {
    strip_of_fan(right, large, small, line, u_left, u_right, false, false);
    mono_chain(top, {u(u_left), v(line)}, right, right_start, small, false);
  } else {
    fan_with_point(line, u_left, u_right, top);
  }
}

// sampleCompTopSimple: the top corners' chains and the first grid line's
// inner points as one monotone polygon, cut at the grid lines above.
void MonoSampler::comp_top_simple(Point top, const Chain& left, int left_start, const Chain& right, int right_start,
                                  const GridChain& left_grid, const GridChain& right_grid, int grid1, Corner up_left,
                                  Corner up_right) {
  const int line = left_grid.line(grid1);
  const int grid_left = point_of(left_grid, grid1), grid_right = point_of(right_grid, grid1);
  if (grid_right < grid_left) {
    failed_ = true;
    return;
  }
  Chain grid_points;
  for (int i = grid_right; i >= grid_left; --i) grid_points.push_back({u(i), v(line)});
  const int right_from = up_left.where != 2 ? right_start : up_left.index + 1;
  const int right_to = up_right.where != 2 ? right_start - 1 : up_right.index;
  Chain actual_right;
  for (int i = right_from; i <= right_to; ++i) actual_right.push_back(at(right, i));
  actual_right.insert(actual_right.end(), grid_points.begin(), grid_points.end());
  const int left_to = up_left.where != 0 ? left_start - 1 : up_left.index;
  const int left_from = up_right.where != 0 ? left_start : up_right.index + 1;
  Point actual_top = top;
  if (up_left.where == 0 && up_right.where == 0)
    actual_top = at(left, up_right.index);
  else if (up_left.where == 2)
    actual_top = at(right, up_left.index);
  const Point actual_bot = grid_points.back();
  if (at(left, left_to).y == actual_bot.y)
    comp_top_simple_opt(line, actual_top, at(left, left_to), left, left_from, left_to - 1, actual_right, 0,
                        int(actual_right.size()) - 1);
  else
    comp_top_simple_opt(line, actual_top, actual_bot, left, left_from, left_to, actual_right, 0,
                        int(actual_right.size()) - 2);
}

// sampleCompTopSimpleOpt: where both chains reach below the next grid line
// up, the part below it (from the closest pair of vertices there) first.
void MonoSampler::comp_top_simple_opt(int line, Point top, Point bot, const Chain& inc, int inc_current, int inc_end,
                                      const Chain& dec, int dec_current, int dec_end) {
  while (!failed_) {
    if (line <= 0 || dec_end < dec_current || inc_end < inc_current || v(line + 1) >= top.y) {
      mono_rec_gen_opt(top, bot, inc, inc_current, inc_end, dec, dec_current, dec_end);
      return;
    }
    const float current_v = v(line + 1);
    if (!(at(inc, inc_end).y <= current_v && at(dec, dec_end).y < current_v)) {
      ++line;
      continue;
    }
    int i = inc_end;
    for (; i >= inc_current; --i)
      if (at(inc, i).y > current_v) break;
    ++i;
    int j = dec_end;
    for (; j >= dec_current; --j)
      if (at(dec, j).y >= current_v) break;
    ++j;
    if (at(inc, i).y <= at(dec, j).y) {
      int k = j;
      for (; k <= dec_end; ++k)
        if (at(dec, k).y < at(inc, i).y) break;
      int closest = j;
      float distance = std::fabs(at(inc, i).x - at(dec, j).x);
      for (int l = j + 1; l <= k - 1; ++l)
        if (std::fabs(at(inc, i).x - at(dec, l).x) <= distance) {
          distance = std::fabs(at(inc, i).x - at(dec, l).x);
          closest = l;
        }
      mono_rec_gen_opt(at(dec, closest), bot, inc, i, inc_end, dec, closest + 1, dec_end);
      bot = at(inc, i);
      inc_end = i - 1;
      dec_end = closest;
    } else {
      int k = i;
      for (; k <= inc_end; ++k)
        if (at(inc, k).y <= at(dec, j).y) break;
      int closest = i;
      float distance = std::fabs(at(inc, i).x - at(dec, j).x);
      for (int l = i + 1; l <= k - 1; ++l)
        if (std::fabs(at(inc, l).x - at(dec, j).x) <= distance) {
          distance = std::fabs(at(inc, l).x - at(dec, j).x);
          closest = l;
        }
      mono_rec_gen_opt(at(inc, closest), bot, inc, closest + 1, inc_end, dec, j, dec_end);
      bot = at(dec, j);
      inc_end = closest;
      dec_end = j - 1;
    }
    ++line;
  }
}

// sampleCompBot: the component's bottom, between the last grid line and its corners.
void MonoSampler::comp_bot(Point bot, const Chain& left, int left_end, const Chain& right, int right_end,
                           const GridChain& left_grid, const GridChain& right_grid, int grid, Corner down_left,
                           Corner down_right) {
  const int line = left_grid.line(grid), u_left = point_of(left_grid, grid), u_right = point_of(right_grid, grid);
  if (down_left.where == 1 && down_right.where == 1) {
    fan_with_point(line, u_left, u_right, bot);
  } else if (down_left.where != 0) {
    const Point corner = down_left.where == 1 ? bot : at(right, down_left.index);
    const int end = down_left.where == 1 ? right_end : down_left.index - 1;
    bot_right_with_grid_line(corner, right, end, down_right.index, line, u_left, u_right);
  } else if (down_right.where != 2) {
    const Point corner = down_right.where == 1 ? bot : at(left, down_right.index);
    const int end = down_right.where == 1 ? left_end : down_right.index - 1;
    bot_left_with_grid_line(corner, left, end, down_left.index, line, u_left, u_right);
  } else {
    comp_bot_simple(bot, left, left_end, right, right_end, left_grid, right_grid, grid, down_left, down_right);
  }
}

// sampleBotRightWithGridLine(Post).
void MonoSampler::bot_right_with_grid_line(Point bot, const Chain& right, int right_end, int right_corner, int line,
                                           int u_left, int u_right) {
  if (right_end < right_corner) {
    fan_with_point(line, u_left, u_right, bot);
    return;
  }
  // findBotRightSegment: the first chain vertex left of the grid's right
  // point, and the end of the run decreasing in u from there.
  const float limit = u(u_right);
  int pass = right_corner;
  for (; pass <= right_end; ++pass)
    if (at(right, pass).x <= limit) break;
  int mono = 0;
  if (pass <= right_end) {
    mono = pass;
    for (; mono < right_end; ++mono)
      if (at(right, mono + 1).x >= at(right, mono).x) break;
  }
  if (pass > right_corner) {
    const Point lower = pass <= right_end ? at(right, pass) : bot;
    mono_chain({u(u_right), v(line)}, lower, right, right_corner, pass - 1, false);
  }
  if (pass > right_end) {
    fan_with_point(line, u_left, u_right, bot);
    return;
  }
  bool optimize = bot.x > u(u_left);
  for (int i = mono; optimize && i <= right_end; ++i)
    if (at(right, i).x <= bot.x) optimize = false;
  if (optimize) {
    int middle = u_left;
    while (u(middle) <= bot.x && !failed_)
      if (++middle > u_right) break;
    --middle;
    fan_with_point(line, u_left, middle, bot);
    strip_of_fan(right, mono, pass, line, middle, u_right, true, false);
    mono_chain({u(middle), v(line)}, bot, right, mono, right_end, false);
  } else {
    strip_of_fan(right, mono, pass, line, u_left, u_right, true, false);
    mono_chain({u(u_left), v(line)}, bot, right, mono, right_end, false);
  }
}

// sampleBotLeftWithGridLine(Post).
void MonoSampler::bot_left_with_grid_line(Point bot, const Chain& left, int left_end, int left_corner, int line,
                                          int u_left, int u_right) {
  if (left_end < left_corner) {
    fan_with_point(line, u_left, u_right, bot);
    return;
  }
  const float limit = u(u_left);
  int pass = left_corner;
  for (; pass <= left_end; ++pass)
    if (at(left, pass).x >= limit) break;
  int mono = 0;
  if (pass <= left_end) {
    mono = pass;
    for (; mono < left_end; ++mono)
      if (at(left, mono + 1).x <= at(left, mono).x) break;
  }
  if (pass > left_corner) {
    const Point lower = pass <= left_end ? at(left, pass) : bot;
    mono_chain({u(u_left), v(line)}, lower, left, left_corner, pass - 1, true);
  }
  if (pass <= left_end) {
    strip_of_fan(left, mono, pass, line, u_left, u_right, true, true);
    mono_chain({u(u_right), v(line)}, bot, left, mono, left_end, true);
  } else {
    fan_with_point(line, u_left, u_right, bot);
  }
}

// sampleCompBotSimple: the last grid line's inner points and the bottom
// corners' chains as one monotone polygon.
void MonoSampler::comp_bot_simple(Point bot, const Chain& left, int left_end, const Chain& right, int right_end,
                                  const GridChain& left_grid, const GridChain& right_grid, int grid, Corner down_left,
                                  Corner down_right) {
  const int line = left_grid.line(grid);
  const int grid_left = point_of(left_grid, grid), grid_right = point_of(right_grid, grid);
  if (grid_right < grid_left) {
    failed_ = true;
    return;
  }
  Chain actual_left;
  for (int i = grid_right; i >= grid_left; --i) actual_left.push_back({u(i), v(line)});
  const Point actual_top = actual_left.front();
  const int left_to = down_right.where != 0 ? left_end : down_right.index - 1;
  const int left_from = down_left.where != 0 ? left_end + 1 : down_left.index;
  for (int i = left_from; i <= left_to; ++i) actual_left.push_back(at(left, i));
  const int right_from = down_right.where != 2 ? right_end + 1 : down_right.index;
  const int right_to = down_left.where != 2 ? right_end : down_left.index - 1;
  Point actual_bot = bot;
  if (down_right.where == 2 && down_left.where == 2)
    actual_bot = at(right, down_left.index);
  else if (down_right.where == 0)
    actual_bot = at(left, down_right.index);
  if (at(right, right_from).y == actual_top.y)
    mono_rec_gen_opt(at(right, right_from), actual_bot, actual_left, 0, int(actual_left.size()) - 1, right,
                     right_from + 1, right_to);
  else
    mono_rec_gen_opt(actual_top, actual_bot, actual_left, 1, int(actual_left.size()) - 1, right, right_from, right_to);
}

}  // namespace

std::optional<MonoPieceTriangulation> sample_mono_poly(std::span<const MonoLine> piece, std::span<const float> us,
                                                       std::span<const float> vs, bool u_linear, bool v_linear) {
  MonoSampler sampler(us, vs);
  sampler.sample(piece, u_linear, v_linear);
  if (sampler.failed()) return std::nullopt;
  return sampler.take();
}

}  // namespace glint::glu
