// (One file of about 1,500 lines on purpose: the reference orbit, the BLA
// tables, the restart series and the per-pixel loop share private record
// types and invariants about radii and rebasing that must be read together;
// the SIMD kernel is apart in perturbation_simd.cpp.)
//
// Deep zoom: one reference orbit Z_n at the centre, computed at the
// precision the zoom needs (in fixed point for z^2 + c, fixed_orbit.h, else
// with MPFR), and every pixel iterating only its small
// difference dz from it in hardware floating point:
//   z_n = Z_m + dz,  dz' = dz (Z^(d-1) + Z^(d-2) z + ... + z^(d-1)) + dc
// (for d = 2: dz' = dz (2 Z + dz) + dc), with
//  - rebasing (Zhuoran): when |z - Z_0| < |dz|, or at the end of the
//    reference, continue from the reference's start with dz <- z - Z_0, so
//    dz never loses its precision to a large Z and short references suffice;
//  - bilinear approximation (BLA): where dz is small enough, 2^k iterations
//    are one step dz <- A dz + B dc, with A, B and a validity radius merged
//    in a binary table over the reference; for z^2 + c also
//    dz <- A dz + B dc + C dz^2, valid for much larger dz (about 2^-23 |Z|
//    instead of 2^-45 |Z|);
//  - after a rebase, in double views of z^2 + c, a Taylor series of the
//    orbit in dz from index 1 (one per binary order of |dz|, with a bound on
//    the terms it leaves out) that skips thousands of iterations in one step;
//  - FloatExp (extended exponent) while dz is below double's range (zoom
//    past 1e290), switching to doubles once dz has grown;
//  - for views with wide precision, the pixels whose distance estimate is
//    below sensitive_distance_pixels iterated again with a 106-bit mantissa
//    (DoubleDoubleExp dz and reference, plain steps).

#include <algorithm>
#include <array>
#include <atomic>
#include <cassert>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <thread>
#include <vector>

#include <time.h>

#if defined(__linux__)
#include <sched.h>
#endif

#include <mpfr.h>

#include <glint/core/parallel.h>

#include "bla_merge.h"
#include "bla_radius.h"
#include "double_double.h"
#include "escape_internal.h"
#include "fixed_orbit.h"
#include "large_table.h"
#include "reference.h"

namespace glint::escape::detail {
namespace {

// BLA validity: each of the skipped steps may drop nonlinear terms at most
// this fraction of its linear term, so a skip of l steps has relative error
// at most about l * epsilon (under 3e-8 even for l = 10^6). Counts near
// 10^5 iterations change over very small distances: 2^-40 already let one
// pixel in 200 of the 1e50 location drift by one iteration, 2^-45 none.
constexpr double bla_epsilon = 0x1p-45;
// Extended views keep dz in FloatExp below 2^-900 (tiny_for_double) and in
// doubles above 2^-880 (the gap stops a pixel flipping back and forth).
constexpr std::int64_t to_double_exponent = -880;
constexpr double smooth_radius2 = 0x1p32;  // |z| > 2^16

Complex<double> to_double(const Complex<FloatExp>& a) { return {a.re.to_double(), a.im.to_double()}; }
Complex<double> to_double(const Complex<double>& a) { return a; }
Complex<FloatExp> to_extended(const Complex<double>& a) { return {FloatExp(a.re), FloatExp(a.im)}; }
Complex<FloatExp> to_extended(const Complex<FloatExp>& a) { return a; }
template <class T>
Complex<T> convert(const Complex<FloatExp>& a) {
  if constexpr (std::is_same_v<T, double>)
    return to_double(a);
  else
    return a;
}
template <class T>
Complex<T> convert(const Complex<double>& a) {
  if constexpr (std::is_same_v<T, double>)
    return a;
  else
    return to_extended(a);
}
template <class T>
T convert_real(const FloatExp& a) {
  if constexpr (std::is_same_v<T, double>)
    return a.to_double();
  else
    return a;
}
template <class T>
T convert_real(double a) {
  return T(a);
}
double sqrt_real(double x) { return std::sqrt(x); }
FloatExp sqrt_real(const FloatExp& x) { return x.sqrt(); }
double cbrt_real(double x) { return std::cbrt(x); }
FloatExp cbrt_real(const FloatExp& x) { return x.cbrt(); }

// The orbit's doubles handed from the thread that computes them to one that
// reads them in order as they come (the restart series), a block at a time.
class OrbitFeed {
 public:
  // By the orbit's thread.
  void push(const Complex<double>& z) {
    pending_.push_back(z);
    if (pending_.size() == block) publish();
  }
  void close() {
    publish();
    const std::lock_guard lock(mutex_);
    closed_ = true;
    ready_.notify_one();
  }
  // By the reader: Z_n, waiting for it, or false where the orbit ends
  // before n. No call's n is more than 2 below an earlier call's.
  bool at(std::size_t n, Complex<double>& z) {
    while (n >= first_ + seen_.size()) {
      std::unique_lock lock(mutex_);
      ready_.wait(lock, [&] { return !shared_.empty() || closed_; });
      if (shared_.empty()) return false;
      const std::size_t keep_from = std::clamp<std::size_t>(n < 2 ? 0 : n - 2, first_, first_ + seen_.size());
      seen_.erase(seen_.begin(), seen_.begin() + static_cast<std::ptrdiff_t>(keep_from - first_));
      first_ = keep_from;
      seen_.insert(seen_.end(), shared_.begin(), shared_.end());
      shared_.clear();
    }
    assert(n >= first_);
    z = seen_[n - first_];
    return true;
  }

 private:
  static constexpr std::size_t block = 4096;
  void publish() {
    if (pending_.empty()) return;
    const std::lock_guard lock(mutex_);
    shared_.insert(shared_.end(), pending_.begin(), pending_.end());
    pending_.clear();
    ready_.notify_one();
  }
  std::vector<Complex<double>> pending_;  // the orbit's thread's
  std::mutex mutex_;
  std::condition_variable ready_;
  std::vector<Complex<double>> shared_;  // guarded by mutex_
  bool closed_ = false;                  // guarded by mutex_
  std::vector<Complex<double>> seen_;    // the reader's: Z_first_ ..
  std::size_t first_ = 0;
};

// How far the orbit has come, for a thread that reads its values while it
// is computed (the BLA table alongside): the count of indices stored in
// every copy, published every progress_step iterations, with ended_bit set
// once the orbit is complete or abandoned. The copies' storage is reserved
// in full first, so that what is published stays where it is.
// Publishing is a store and nothing more: the reader looks every
// poll_interval (its own timer wakes it, on its own CPU), and only the end
// wakes it. A wake-up at every block cost the orbit's thread a system call
// and an interprocessor interrupt each, and woke the reader where the
// scheduler chose (see OffCpu).
class OrbitProgress {
 public:
  static constexpr std::uint64_t ended_bit = std::uint64_t{1} << 63;
  static constexpr std::size_t progress_step = 1024;
  // A fraction of the orbit's time for one block at the depths the table
  // is built alongside for (about 0.7 ms at 4e533, 0.12 ms at 1e50).
  static constexpr std::chrono::microseconds poll_interval{200};
  void publish(std::size_t stored) { state_.store(stored, std::memory_order_release); }
  void end() {
    const std::lock_guard lock(mutex_);
    state_.fetch_or(ended_bit, std::memory_order_acq_rel);
    ended_.notify_one();
  }
  // A look this much later than poll_interval found the reader's CPU busy.
  static constexpr std::chrono::milliseconds late_by{2};
  // By the reader: the state once it differs from `seen`; `late` counts
  // the looks that came late_by or more after their time.
  std::uint64_t wait_past(std::uint64_t seen, int& late) {
    std::unique_lock lock(mutex_);
    for (;;) {
      const std::uint64_t now = state_.load(std::memory_order_acquire);
      if (now != seen) return now;
      const auto asleep = std::chrono::steady_clock::now();
      if (ended_.wait_for(lock, poll_interval) == std::cv_status::timeout &&
          std::chrono::steady_clock::now() - asleep >= poll_interval + late_by)
        ++late;
    }
  }
  [[nodiscard]] bool ended() const { return (state_.load(std::memory_order_acquire) & ended_bit) != 0; }

 private:
  // Cache lines apart: the orbit's thread stores the state, the reader
  // takes the lock at every look.
  alignas(64) std::atomic<std::uint64_t> state_{0};
  alignas(64) std::mutex mutex_;
  std::condition_variable ended_;
};

Status compute_reference(const EscapeParams& params, const ViewGeometry& geometry, bool extended, bool wide,
                         const RenderControl& control, Reference& ref, OrbitFeed* feed,
                         OrbitProgress* progress = nullptr) {
  const long precision = geometry.precision_bits;
  Mpfr zr(precision), zi(precision), cr(precision), ci(precision), t1(precision), t2(precision), t3(precision),
      pr(precision), pi(precision), remainder(precision);
  const bool mandelbrot = params.kind == SetKind::mandelbrot;
  const double sign = params.formula == Formula::minus ? -1.0 : 1.0;
  if (mandelbrot) {
    mpfr_set_str(cr.v, params.view.re.c_str(), 10, MPFR_RNDN);
    mpfr_set_str(ci.v, params.view.im.c_str(), 10, MPFR_RNDN);
    if (sign < 0) {
      mpfr_neg(cr.v, cr.v, MPFR_RNDN);
      mpfr_neg(ci.v, ci.v, MPFR_RNDN);
    }
    mpfr_set_zero(zr.v, 1);
    mpfr_set_zero(zi.v, 1);
  } else {
    mpfr_set_d(cr.v, sign * params.julia_re, MPFR_RNDN);
    mpfr_set_d(ci.v, sign * params.julia_im, MPFR_RNDN);
    mpfr_set_str(zr.v, params.view.re.c_str(), 10, MPFR_RNDN);
    mpfr_set_str(zi.v, params.view.im.c_str(), 10, MPFR_RNDN);
  }
  const std::size_t max = params.max_iterations;
  // Every copy at once (growing one copies it and touches new pages), in
  // whole huge pages from half of one on (see Reference).
  const std::size_t room = progress != nullptr ? max + 1 : std::min<std::size_t>(max + 1, std::size_t{1} << 22);
  auto reserve = [room](auto& copy) {
    const std::size_t per_page = huge_page_bytes / sizeof(copy[0]);
    copy.reserve(room < per_page / 2 ? room : (room + per_page - 1) / per_page * per_page);
  };
  reserve(ref.z);
  if (extended) reserve(ref.z_ext);
  if (wide) reserve(ref.z_wide);
  // z^2 + c in fixed point where it applies (see fixed_orbit.h), else MPFR.
  std::unique_ptr<FixedPointOrbit> fixed;
  if (params.power == 2) fixed = start_fixed_point_orbit(zr.v, zi.v, cr.v, ci.v, precision);
  // The copies' sizes change a block at a time (within what is reserved,
  // growing a LargeTable writes none of its elements), not with every
  // value: each size shares a cache line with the copies' data pointers,
  // which the table alongside loads for every value it reads, and a size
  // stored every iteration kept that line moving between the cores.
  std::size_t held = 0;  // the indices every copy holds
  auto hold = [&](std::size_t count) {
    ref.z.resize(count);
    if (extended) ref.z_ext.resize(count);
    if (wide) ref.z_wide.resize(count);
    held = count;
  };
  // Stores Z_n in every copy; true where the orbit ends at n.
  auto store = [&](std::size_t n) {
    if (n == held) hold(std::min(n + OrbitProgress::progress_step, max + 1));
    Complex<double> value;
    if (fixed && extended)
      value = fixed->z_and_extended(ref.z_ext[n]);
    else if (fixed)
      value = fixed->z();
    else
      value = {mpfr_get_d(zr.v, MPFR_RNDN), mpfr_get_d(zi.v, MPFR_RNDN)};
    ref.z[n] = value;
    if (feed != nullptr) feed->push(value);
    if (extended && !fixed) ref.z_ext[n] = {extended_of(zr.v), extended_of(zi.v)};
    if (wide)
      ref.z_wide[n] = fixed ? fixed->z_wide()
                            : Complex<DoubleDoubleExp>{wide_of(zr.v, remainder.v), wide_of(zi.v, remainder.v)};
    if (n == max || norm(value) > 4.0) {
      hold(n + 1);
      ref.length = n;
      if (progress != nullptr) progress->publish(n + 1);
      return true;
    }
    if (progress != nullptr && (n + 1) % OrbitProgress::progress_step == 0) progress->publish(n + 1);
    return false;
  };
  for (std::size_t n = 0;; ++n) {
    if (store(n)) break;
    if ((n & 4095) == 0 && control.cancel != nullptr && control.cancel->load(std::memory_order_relaxed)) {
      hold(n + 1);
      return make_error("interrupted");
    }
    if (fixed) {
      fixed->step();  // |Z|^2 <= 4, as step needs: store ends the orbit otherwise
    } else if (params.power == 2) {  // two products, not three: x^2 - y^2 = (x + y)(x - y)
      mpfr_add(t1.v, zr.v, zi.v, MPFR_RNDN);
      mpfr_sub(t2.v, zr.v, zi.v, MPFR_RNDN);
      mpfr_mul(t3.v, zr.v, zi.v, MPFR_RNDN);
      mpfr_mul(zr.v, t1.v, t2.v, MPFR_RNDN);
      mpfr_add(zr.v, zr.v, cr.v, MPFR_RNDN);
      mpfr_mul_2ui(zi.v, t3.v, 1, MPFR_RNDN);
      mpfr_add(zi.v, zi.v, ci.v, MPFR_RNDN);
    } else {
      mpfr_set(pr.v, zr.v, MPFR_RNDN);
      mpfr_set(pi.v, zi.v, MPFR_RNDN);
      for (int k = 1; k < params.power; ++k) {  // p <- p z
        mpfr_mul(t1.v, pr.v, zr.v, MPFR_RNDN);
        mpfr_mul(t2.v, pi.v, zi.v, MPFR_RNDN);
        mpfr_mul(t3.v, pr.v, zi.v, MPFR_RNDN);
        mpfr_mul(pi.v, pi.v, zr.v, MPFR_RNDN);
        mpfr_add(pi.v, pi.v, t3.v, MPFR_RNDN);
        mpfr_sub(pr.v, t1.v, t2.v, MPFR_RNDN);
      }
      mpfr_add(zr.v, pr.v, cr.v, MPFR_RNDN);
      mpfr_add(zi.v, pi.v, ci.v, MPFR_RNDN);
    }
  }
  return {};
}

}  // namespace

Status compute_reference(const EscapeParams& params, const ViewGeometry& geometry, bool extended, bool wide,
                         const RenderControl& control, Reference& ref) {
  return compute_reference(params, geometry, extended, wide, control, ref, nullptr);
}

namespace {

bool too_small_for_double(const Complex<double>& z) {
  return std::max(std::fabs(z.re), std::fabs(z.im)) < tiny_for_double;
}

// One BLA step: from m to m + 2^(level+1) (or one step),
//   dz <- a dz + b dc                         while |dz| <= radius (linear),
//   dz <- a dz + b dc + c dz^2                while |dz| <= quadratic_radius, and
//   dz <- a dz + b dc + c dz^2 + e dz^3       while |dz| <= cubic.radius (doubles);
// radius2 is the largest of them squared, where the skip with c (and e)
// serves (within the linear radius c dz^2 is a true term too small to
// matter). The quadratic and cubic radii come from their own chains of
// merges (neither contains the other). For powers above 2, c and e are 0
// and the radii beyond the linear one 0.
struct CubicTerm {
  Complex<double> e;
  double radius = 0.0;
};
struct NoCubicTerm {};

template <class T>
struct BlaEntry {
  Complex<T> a, b, c;
  T radius{}, quadratic_radius{}, radius2{};
  // Only double tables keep the cubic step: FloatExp tables (views past
  // 1e290, whose entries are twice the size) would grow by half.
  [[no_unique_address]] std::conditional_t<std::is_same_v<T, double>, CubicTerm, NoCubicTerm> cubic;

  void set_radius2() {
    T largest = std::max(radius, quadratic_radius);
    if constexpr (std::is_same_v<T, double>) largest = std::max(largest, cubic.radius);
    radius2 = largest * largest;
  }
};

// The entries are stored by where they start: those starting at reference
// index m, of skips 2, 4, 8, ... (levels 0, 1, 2, ...), are
// entries[first[m]] .. entries[first[m + 1] - 1], so that one pixel's search
// for its longest skip reads one contiguous run instead of one line of memory
// per level. Both are large tables (large_table.h: huge pages, filled
// without zeroing first).
template <class T>
struct BlaTable {
  LargeTable<std::uint32_t> first;
  LargeTable<BlaEntry<T>> entries;
};

template <class T>
T magnitude(const Complex<T>& a) {
  return sqrt_real(norm(a));
}

// The magnitudes of a merge's coefficients that its radii read, each
// taken once (a square root each).
template <class T>
struct MergeMagnitudes {
  T ax, bx, cx, cy, a, b;
};

// The quadratic radius of x then y (magnitudes: of their coefficients and
// their merge's a and b). y applied to x's quadratic gives, beyond the
// merge's terms, what it drops:
//   c_y (2 a_x c_x dz^3 + c_x^2 dz^4 + 2 a_x b_x dz dc + 2 b_x c_x dz^2 dc + b_x^2 dc^2);
// the radius keeps each of its four dz terms within epsilon / 4 of |a dz|
// and the dc^2 term within epsilon / 2 of |b| dc_max, so the merge drops
// at most epsilon of its linear terms, as each step of a linear skip may.
// And dz after x, at most |a_x| t + |c_x| t^2 + |b_x| dc_max, stays
// within y's quadratic radius.
template <class T>
T quadratic_merge_radius(const BlaEntry<T>& x, const BlaEntry<T>& y, const MergeMagnitudes<T>& magnitudes,
                         const T& dc_max) {
  const T zero(0.0);
  const auto& [ax, bx, cx, cy, a, b] = magnitudes;
  const T slack = y.quadratic_radius - bx * dc_max;
  if (!(slack > zero)) return zero;
  T radius = x.quadratic_radius;
  const T reach = ax + sqrt_real(ax * ax + T(4.0) * cx * slack);  // t with a_x t + c_x t^2 = slack
  if (reach > zero) radius = std::min(radius, T(2.0) * slack / reach);
  if (!(cy > zero)) return radius;
  const T quarter = T(bla_epsilon / 4.0) * a;
  if (T(2.0) * cy * ax * bx * dc_max > quarter || cy * bx * bx * dc_max > T(bla_epsilon / 2.0) * b) return zero;
  if (cx > zero) {
    if (ax > zero) radius = std::min(radius, sqrt_real(quarter / (T(2.0) * cy * ax * cx)));
    radius = std::min(radius, cbrt_real(quarter / (cy * cx * cx)));
    if (bx > zero && dc_max > zero) radius = std::min(radius, quarter / (T(2.0) * cy * bx * cx * dc_max));
  }
  return radius;
}

// The cubic radius of x then y (doubles; out: their merged a, b, c, e):
// out keeps every term of y(x(dz)) up to dz^3 but those with dc beyond
// b dc. With t = |dz|, V = |a_x| t the linear part of x's dz and
// W = |b_x| dc_max + |c_x| t^2 + |e_x| t^3 the rest (U = V + W bounds it),
// what the merge drops is at most, every monomial bounded by its
// coefficients' magnitudes,
//   D(t) = |c_y| (2 V (|b_x| dc_max + |e_x| t^3) + W^2) + |e_y| W (U^2 + U V + V^2)
// (y's dz^2 and dz^3 terms of x's dz less those kept). The radius is the
// largest t (within 2% below it) where D(t) is at most
// epsilon |a| t + epsilon / 2 |b| dc_max, the quadratic radius's budget,
// U stays within y's cubic radius, and out's nonlinear terms stay within
// nonlinear_share of its linear one: a skip through an index where the
// pixel's z passes near 0 (where a plain step would rebase) sums large
// terms that cancel, and rounding then moved counts (the flake at
// 1024 x 1024: 230 pixels, every one that was checked wrong). D is convex
// with non-negative coefficients and the budget linear in t, so the valid
// t are one interval from 0, whose end a bisection on log t finds.
constexpr double nonlinear_share = 0.5;
// The radius's inputs in lane `lane` of `cubic`, whose bisection
// (bla_radius.h) a block of merges then runs at once.
void defer_cubic_radius(const BlaEntry<double>& x, const BlaEntry<double>& y, const BlaEntry<double>& out,
                        const MergeMagnitudes<double>& magnitudes, double dc_max, CubicRadiusInputs& cubic,
                        std::size_t lane) {
  const auto& [ax, bx, cx, cy, a, out_b] = magnitudes;
  const double ex = magnitude(x.cubic.e), ey = magnitude(y.cubic.e);
  const double c = magnitude(out.c), e = magnitude(out.cubic.e);
  // A run past double's range gets no cubic radius: a top of 0 makes it 0.
  const bool finite = std::isfinite(a) && std::isfinite(c) && std::isfinite(e);
  cubic.ax[lane] = ax;
  cubic.cx[lane] = cx;
  cubic.ex[lane] = ex;
  cubic.bdc[lane] = bx * dc_max;
  cubic.y_radius[lane] = y.cubic.radius;
  cubic.c[lane] = c;
  cubic.e[lane] = e;
  cubic.half_a[lane] = nonlinear_share * a;
  cubic.cy[lane] = cy;
  cubic.ey[lane] = ey;
  cubic.budget_dz[lane] = bla_epsilon * a;
  cubic.budget_dc[lane] = bla_epsilon / 2.0 * out_b * dc_max;
  cubic.top[lane] = finite ? x.cubic.radius : 0.0;
}

// For doubles the cubic radius is left to `cubic`'s lane `lane`
// (defer_cubic_radius), and radius2 to be set once it is known.
template <class T>
BlaEntry<T> merge(const BlaEntry<T>& x, const BlaEntry<T>& y, const T& dc_max, CubicRadiusInputs* cubic,
                  std::size_t lane) {
  // x first, then y: dz after x is at most |a_x| |dz| + |b_x| |dc|, which
  // must be below y's radius.
  BlaEntry<T> out;
  out.a = y.a * x.a;
  out.b = y.a * x.b + y.b;
  const T ax = magnitude(x.a), bx = magnitude(x.b);
  const T slack = y.radius - bx * dc_max;
  T radius_y_limit = T(0.0);
  if (slack > T(0.0)) radius_y_limit = ax > T(0.0) ? slack / ax : x.radius;
  out.radius = std::min(x.radius, radius_y_limit);
  out.c = y.a * x.c + y.c * (x.a * x.a);
  const MergeMagnitudes<T> magnitudes{ax, bx, magnitude(x.c), magnitude(y.c), magnitude(out.a), magnitude(out.b)};
  out.quadratic_radius = quadratic_merge_radius(x, y, magnitudes, dc_max);
  if constexpr (std::is_same_v<T, double>) {
    out.cubic.e = y.a * x.cubic.e + Complex<double>{2.0, 0.0} * (y.c * (x.a * x.c)) + y.cubic.e * (x.a * x.a * x.a);
    defer_cubic_radius(x, y, out, magnitudes, dc_max, *cubic, lane);
  } else {
    out.set_radius2();
  }
  return out;
}

// The plain step from m as a BLA entry: dz <- d Z_m^(d-1) dz + dc.
template <class T>
BlaEntry<T> single_step(const EscapeParams& params, const Reference& ref, std::size_t m) {
  const int d = params.power;
  BlaEntry<T> e;
  Complex<T> z;
  if constexpr (std::is_same_v<T, double>)
    z = ref.z[m];
  else
    z = ref.z_ext[m];
  Complex<T> power{T(1.0), T(0.0)};
  for (int k = 1; k < d; ++k) power = power * z;
  e.a = Complex<T>{T(static_cast<double>(d)), T(0.0)} * power;
  e.b = Complex<T>{T(params.kind == SetKind::mandelbrot ? 1.0 : 0.0), T(0.0)};
  // |nonlinear terms| <= epsilon |a dz| while |dz| <= epsilon |Z| / (d - 1);
  // and |Z + dz| stays <= 2, so no escape hides inside a skip.
  const T linear_limit = magnitude(z) * T(bla_epsilon / (d - 1));
  const double escape_room = 2.0 - std::sqrt(norm(ref.z[m]));
  e.radius = std::min(linear_limit, T(std::max(0.0, escape_room)));
  if (d == 2) {  // dz <- 2 Z dz + dz^2 + dc exactly
    e.c = {T(1.0), T(0.0)};
    e.quadratic_radius = T(std::max(0.0, escape_room));
    if constexpr (std::is_same_v<T, double>) e.cubic.radius = e.quadratic_radius;
  }
  e.set_radius2();
  return e;
}

// Skips longer than this start at every multiple of it, not only at
// multiples of their own length: a pixel at such an index (where the
// vectorised kernel hands it over, at multiples of 2 << vector_exit_level)
// takes the longest skip valid for its dz at once instead of climbing to it
// through indices of ever more trailing zeros, one skip per level.
constexpr std::size_t bla_start_stride = 32;

// Level k of a BLA table holds the skips of 2^(k+1) that end by the orbit's
// length, from every multiple of the smaller of 2^(k+1) and
// bla_start_stride: its entry j starts at j spacing(k).
constexpr std::size_t bla_skip(std::size_t k) { return std::size_t{2} << k; }
constexpr std::size_t bla_spacing(std::size_t k) { return std::min(bla_skip(k), bla_start_stride); }

// The two entries that entry j of level k merges: level 0's the orbit's
// plain steps m and m + 1 (m its start), level k's the entries of level
// k - 1 that start at m and at m + 2^k, which below(i) reads by their index
// in that level.
template <class T, class Below>
std::pair<BlaEntry<T>, BlaEntry<T>> level_halves(const EscapeParams& params, const Reference& ref, std::size_t k,
                                                 std::size_t j, Below&& below) {
  const std::size_t m = j * bla_spacing(k);
  if (k == 0) return {single_step<T>(params, ref, m), single_step<T>(params, ref, m + 1)};
  const std::size_t below_spacing = bla_spacing(k - 1);
  return {below(m / below_spacing), below((m + bla_skip(k) / 2) / below_spacing)};
}

// Entry j of level k. (For doubles, its cubic radius and radius2 are left
// as merge leaves them.)
template <class T, class Below>
BlaEntry<T> level_entry(const EscapeParams& params, const Reference& ref, std::size_t k, std::size_t j, const T& dc_max,
                        Below&& below, CubicRadiusInputs* cubic, std::size_t lane) {
  const auto [x, y] = level_halves<T>(params, ref, k, j, below);
  return merge(x, y, dc_max, cubic, lane);
}

// Whether tables are merged one entry at a time by merge<T> (the definition
// bla_merge.h's lanes follow; for tests) rather than a block at a time.
std::atomic<bool> scalar_merges{false};

void put_lane(FloatExpLanes& lanes, std::size_t i, const FloatExp& x) {
  lanes.m[i] = x.mantissa();
  lanes.e[i] = x.exponent();
}
void put_lane(ComplexExpLanes& lanes, std::size_t i, const Complex<FloatExp>& x) {
  put_lane(lanes.re, i, x.re);
  put_lane(lanes.im, i, x.im);
}
void put_lane(EntryLanes& lanes, std::size_t i, const BlaEntry<FloatExp>& entry) {
  put_lane(lanes.a, i, entry.a);
  put_lane(lanes.b, i, entry.b);
  put_lane(lanes.c, i, entry.c);
  put_lane(lanes.radius, i, entry.radius);
  put_lane(lanes.quadratic_radius, i, entry.quadratic_radius);
}
FloatExp lane_of(const FloatExpLanes& lanes, std::size_t i) { return FloatExp::from_parts(lanes.m[i], lanes.e[i]); }
Complex<FloatExp> lane_of(const ComplexExpLanes& lanes, std::size_t i) {
  return {lane_of(lanes.re, i), lane_of(lanes.im, i)};
}

void put_lane(ComplexLanes& lanes, std::size_t i, const Complex<double>& x) {
  lanes.re[i] = x.re;
  lanes.im[i] = x.im;
}
void put_lane(DoubleEntryLanes& lanes, std::size_t i, const BlaEntry<double>& entry) {
  put_lane(lanes.a, i, entry.a);
  put_lane(lanes.b, i, entry.b);
  put_lane(lanes.c, i, entry.c);
  put_lane(lanes.e, i, entry.cubic.e);
  lanes.radius[i] = entry.radius;
  lanes.quadratic_radius[i] = entry.quadratic_radius;
  lanes.cubic_radius[i] = entry.cubic.radius;
}
Complex<double> lane_of(const ComplexLanes& lanes, std::size_t i) { return {lanes.re[i], lanes.im[i]}; }

// Level k's entries j from `from` to `to`, a block of merges (bla_merge.h's
// Merges) at a time: the halves of each merge put in its lane (for z^2 + c
// the first level's plain steps are made in the lanes too, by
// plain_steps(first, count, merges)), merged by merge(merges, count), and
// lane i's entry written by store(merges, i, entry).
template <class T, class Merges, class At, class PlainSteps, class Merge, class Store>
void make_entries_in_blocks(const EscapeParams& params, const Reference& ref, std::size_t k, std::size_t from,
                            std::size_t to, At&& at, PlainSteps&& plain_steps, Merge&& merge, Store&& store) {
  auto below = [&](std::size_t i) -> const BlaEntry<T>& { return at(k - 1, i); };
  const bool plain_steps_in_lanes = k == 0 && params.power == 2;
  Merges merges;
  for (std::size_t first = from; first < to; first += Merges::capacity) {
    const std::size_t count = std::min(Merges::capacity, to - first);
    if (plain_steps_in_lanes) {
      plain_steps(first, count, merges);
    } else {
      for (std::size_t i = 0; i < count; ++i) {
        const auto [x, y] = level_halves<T>(params, ref, k, first + i, below);
        put_lane(merges.x, i, x);
        put_lane(merges.y, i, y);
      }
    }
    merge(merges, count);
    for (std::size_t i = 0; i < count; ++i) store(merges, i, at(k, first + i));
  }
}

// Level k's entries j from `from` to `to` of a FloatExp table.
template <class At>
void make_extended_entries(const EscapeParams& params, const Reference& ref, const FloatExp& dc_max, std::size_t k,
                           std::size_t from, std::size_t to, At&& at) {
  const ExtendedMergeConstants constants{dc_max, FloatExp(bla_epsilon), FloatExp(bla_epsilon / 4.0),
                                         FloatExp(bla_epsilon / 2.0)};
  auto room = [&ref](std::size_t m) { return std::max(0.0, 2.0 - std::sqrt(norm(ref.z[m]))); };
  ExtendedPlainSteps steps;
  make_entries_in_blocks<FloatExp, ExtendedMerges>(
      params, ref, k, from, to, at,
      [&](std::size_t first, std::size_t count, ExtendedMerges& merges) {
        for (std::size_t i = 0; i < count; ++i) {
          const std::size_t m = (first + i) * bla_spacing(0);
          put_lane(steps.x_z, i, ref.z_ext[m]);
          put_lane(steps.y_z, i, ref.z_ext[m + 1]);
          steps.x_room[i] = room(m);
          steps.y_room[i] = room(m + 1);
        }
        plain_steps_extended(steps, count, params.kind == SetKind::mandelbrot, constants, merges);
      },
      [&](ExtendedMerges& merges, std::size_t count) { merge_extended(merges, count, constants); },
      [](const ExtendedMerges& merges, std::size_t i, BlaEntry<FloatExp>& entry) {
        entry.a = lane_of(merges.out.a, i);
        entry.b = lane_of(merges.out.b, i);
        entry.c = lane_of(merges.out.c, i);
        entry.radius = lane_of(merges.out.radius, i);
        entry.quadratic_radius = lane_of(merges.out.quadratic_radius, i);
        entry.radius2 = lane_of(merges.radius2, i);
      });
}

// Level k's entries j from `from` to `to` of a double table, their cubic
// radii a block at a time too.
template <class At>
void make_double_entries(const EscapeParams& params, const Reference& ref, double dc_max, std::size_t k,
                         std::size_t from, std::size_t to, At&& at) {
  const DoubleMergeConstants constants{dc_max, bla_epsilon, nonlinear_share};
  ComplexLanes x_z, y_z;
  make_entries_in_blocks<double, DoubleMerges>(
      params, ref, k, from, to, at,
      [&](std::size_t first, std::size_t count, DoubleMerges& merges) {
        for (std::size_t i = 0; i < count; ++i) {
          const std::size_t m = (first + i) * bla_spacing(0);
          put_lane(x_z, i, ref.z[m]);
          put_lane(y_z, i, ref.z[m + 1]);
        }
        plain_steps_doubles(x_z, y_z, count, params.kind == SetKind::mandelbrot, constants, merges);
      },
      [&](DoubleMerges& merges, std::size_t count) {
        merge_doubles(merges, count, constants);
        cubic_radii(merges.cubic, count);
      },
      [](const DoubleMerges& merges, std::size_t i, BlaEntry<double>& entry) {
        entry.a = lane_of(merges.out.a, i);
        entry.b = lane_of(merges.out.b, i);
        entry.c = lane_of(merges.out.c, i);
        entry.cubic.e = lane_of(merges.out.e, i);
        entry.radius = merges.out.radius[i];
        entry.quadratic_radius = merges.out.quadratic_radius[i];
        entry.cubic.radius = merges.cubic.radius[i];
        entry.set_radius2();
      });
}

// Level k's entries j from `from` to `to`, each stored at at(k, j) (level
// k - 1's read from there): a block of merges at a time, or (for tests)
// one at a time by merge<T>, a double table's cubic radii then found a
// block of entries at a time.
template <class T, class At>
void make_entries(const EscapeParams& params, const Reference& ref, const T& dc_max, std::size_t k, std::size_t from,
                  std::size_t to, At&& at) {
  auto below = [&](std::size_t i) -> const BlaEntry<T>& { return at(k - 1, i); };
  const bool scalar = scalar_merges.load(std::memory_order_relaxed);
  if constexpr (std::is_same_v<T, double>) {
    if (!scalar) return make_double_entries(params, ref, dc_max, k, from, to, at);
    CubicRadiusInputs cubic;
    for (std::size_t first = from; first < to; first += CubicRadiusInputs::capacity) {
      const std::size_t count = std::min(CubicRadiusInputs::capacity, to - first);
      for (std::size_t i = 0; i < count; ++i)
        at(k, first + i) = level_entry(params, ref, k, first + i, dc_max, below, &cubic, i);
      cubic_radii(cubic, count);
      for (std::size_t i = 0; i < count; ++i) {
        BlaEntry<double>& entry = at(k, first + i);
        entry.cubic.radius = cubic.radius[i];
        entry.set_radius2();
      }
    }
  } else if (scalar) {
    for (std::size_t j = from; j < to; ++j) at(k, j) = level_entry(params, ref, k, j, dc_max, below, nullptr, 0);
  } else {
    make_extended_entries(params, ref, dc_max, k, from, to, at);
  }
}

// How many entries of level k can be made once the level below has its
// first `below_done` (for level 0: once the orbit's first `below_done`
// values are stored).
std::size_t bla_entries_ready(std::size_t k, std::size_t below_done) {
  const std::size_t below_spacing = k == 0 ? 1 : bla_spacing(k - 1), half = bla_skip(k) / 2;
  if (below_done == 0 || (below_done - 1) * below_spacing < half) return 0;
  return ((below_done - 1) * below_spacing - half) / bla_spacing(k) + 1;
}

// The entries of a table of an orbit of length n per level: level k's
// count, for every k whose skip fits in n.
std::vector<std::size_t> bla_level_sizes(std::size_t n) {
  std::vector<std::size_t> size;
  for (std::size_t k = 0; bla_skip(k) <= n; ++k) size.push_back((n - bla_skip(k)) / bla_spacing(k) + 1);
  return size;
}

// How many levels of a table of an orbit of length n, of `levels` levels,
// have entries starting at m: a prefix of them, as their spacings grow and
// their skips must end by n.
std::size_t bla_levels_at(std::size_t m, std::size_t n, std::size_t levels) {
  std::size_t k = 0;
  while (k < levels && m % bla_spacing(k) == 0 && m + bla_skip(k) <= n) ++k;
  return k;
}

// The entries of a table of an orbit of length n, which grows with n.
std::size_t bla_entry_count(std::size_t n) {
  std::size_t count = 0;
  for (std::size_t level : bla_level_sizes(n)) count += level;
  return count;
}

// Makes every level's entries from done[k] on (from 0 past done's end) up to
// size[k], level by level, a level's chunks of merges in parallel (they are
// independent of each other); at(k, j) is level k's entry j, wherever the
// caller keeps it.
template <class T, class At>
void fill_levels(const EscapeParams& params, const Reference& ref, const T& dc_max, std::span<const std::size_t> size,
                 std::span<const std::size_t> done, unsigned threads, At&& at) {
  // Levels past skips of bla_start_stride each hold a thirty-second of the
  // orbit (3,300 entries at 4e533, about a millisecond in FloatExp), so the
  // chunks are small enough to split every level across the threads.
  constexpr std::size_t chunk = 512;
  for (std::size_t k = 0; k < size.size(); ++k) {
    const std::size_t from = k < done.size() ? std::min(done[k], size[k]) : 0;
    parallel_for((size[k] - from + chunk - 1) / chunk, threads, [&](std::size_t c) {
      make_entries(params, ref, dc_max, k, from + c * chunk, std::min(size[k], from + (c + 1) * chunk), at);
    });
  }
}

// A table of BLA steps being built for an orbit of length n: the layout
// is fixed by n alone, and each entry by the orbit's values it spans and
// those below it, so the entries may be filled in any order that has
// level k - 1's pair (or the orbit's two values) before level k's entry:
// all at once after the orbit (build_bla), or as the orbit comes
// (TableAlongside).
template <class T>
class BlaBuilder {
 public:
  // `room`, where given, is storage for the entries (at least as many as
  // the table has: room_for_table of a longer orbit), some of its pages
  // already touched.
  BlaBuilder(const EscapeParams& params, const Reference& ref, std::size_t n, const T& dc_max,
             LargeTable<BlaEntry<T>> room = {})
      : params_(params), ref_(ref), dc_max_(dc_max), size_(bla_level_sizes(n)) {
    if (n < 2) return;
    table_.entries = std::move(room);
    table_.first.resize(n + 2);  // every element set below
    std::size_t total = 0;
    for (std::size_t m = 0; m <= n; ++m) {
      table_.first[m] = static_cast<std::uint32_t>(total);
      total += levels_at(m);
    }
    table_.first[n + 1] = static_cast<std::uint32_t>(total);
    table_.entries.resize(total);
  }
  // Makes every entry in the table's own layout from done[k] on (level k's
  // entries before it already there).
  void fill(unsigned threads, std::span<const std::size_t> done = {}) {
    fill_levels(params_, ref_, dc_max_, size_, done, threads,
                [this](std::size_t k, std::size_t j) -> BlaEntry<T>& { return at(k, j); });
  }
  BlaTable<T> take() { return std::move(table_); }

 private:
  [[nodiscard]] std::size_t levels_at(std::size_t m) const {
    return bla_levels_at(m, table_.first.size() - 2, size_.size());
  }
  BlaEntry<T>& at(std::size_t k, std::size_t j) { return table_.entries[table_.first[j * bla_spacing(k)] + k]; }
  const EscapeParams& params_;
  const Reference& ref_;
  T dc_max_;
  std::vector<std::size_t> size_;
  BlaTable<T> table_;
};

template <class T>
BlaTable<T> build_bla(const EscapeParams& params, const Reference& ref, const T& dc_max,
                      LargeTable<BlaEntry<T>> room = {}) {
  BlaBuilder<T> builder(params, ref, ref.length, dc_max, std::move(room));
  builder.fill(params.threads);
  return builder.take();
}

// The longest skip from m that is valid for every |dz| <= bound: the
// table's, as run_phase looks for it, or where a pixel steps plainly (m odd
// or 0), the plain step while it is linear. Returns the skip (0: none) and
// its entry in step.
template <class T>
std::size_t longest_skip_within(const EscapeParams& params, const Reference& ref, const BlaTable<T>& bla, std::size_t m,
                                const FloatExp& bound, BlaEntry<T>& step) {
  std::size_t skip = 0;
  if (m > 0 && (m & 1) == 0) {
    std::size_t level_skip = 2;
    for (std::uint32_t e = bla.first[m]; e < bla.first[m + 1]; ++e, level_skip *= 2) {
      if (!(bound < FloatExp(bla.entries[e].radius))) break;
      step = bla.entries[e];
      skip = level_skip;
    }
  } else if (m < ref.length) {
    step = single_step<T>(params, ref, m);
    if (bound < FloatExp(step.radius)) skip = 1;
  }
  return skip;
}

// Where every pixel can start: z_1 = c (dz_1 = dc) for the Mandelbrot set,
// z_0 for a Julia set, or further on. While dz is one multiple k of its
// start for all pixels and the next skip is valid for the largest start
// (start_max), every pixel would take that same skip (a valid skip keeps
// |dz| far below |Z|, so no rebase comes between), so each starts after the
// run with dz = k dz_start and dz/dc = k instead of taking the skips itself.
struct SharedStart {
  std::size_t m = 0;      // the reference index and iteration to start at
  std::size_t steps = 0;  // skips taken to get there
  Complex<FloatExp> k{FloatExp(1.0), FloatExp(0.0)};
};

template <class T>
SharedStart shared_start(const EscapeParams& params, const Reference& ref, const BlaTable<T>& bla,
                         const FloatExp& start_max) {
  SharedStart start;
  start.m = params.kind == SetKind::mandelbrot ? 1 : 0;
  if (!params.use_bla || bla.first.empty()) return start;
  for (;;) {
    BlaEntry<T> step;
    const std::size_t skip = longest_skip_within(params, ref, bla, start.m, magnitude(start.k) * start_max, step);
    if (skip == 0 || start.m + skip > params.max_iterations) return start;
    start.k = to_extended(step.a) * start.k + to_extended(step.b);
    start.m += skip;
    ++start.steps;
  }
}

// A restart series (double views of z^2 + c, Mandelbrot or Julia): from
// index 1 with w = dz_1 to index 1 + skip in one step,
//   dz = a w (1 + c_2 x + c_3 x^2 + ... + c_N x^(N-1)) + b dc,  x = w / sigma,
// the Taylor polynomial of the orbit in w to order N (series_order) plus
// the linear term in dc; sigma (a power of two near the series' radius of
// convergence) keeps the coefficients within double's range.
constexpr int series_order = 16;
// Restart series for |dz| at index 1 down to 2^(2 - series_entries); below,
// the linear entries serve (so small a |dz| after a rebase is rare, and
// each entry's bound is work at every index of its run).
constexpr std::size_t series_entries = 256;

struct RestartSeries {
  std::size_t skip = 0;  // 0: none
  Complex<double> a, b;
  double inverse_sigma = 1.0;
  std::array<Complex<double>, series_order - 1> coefficients{};  // c_2 .. c_N
};

// dz at index 1 + series.skip for dz = w at index 1; with a derivative
// (dz/dc at index 1), also dz/dc there.
Complex<double> apply_series(const RestartSeries& series, const Complex<double>& w, const Complex<double>& dc,
                             Complex<FloatExp>* derivative) {
  const Complex<double> x{w.re * series.inverse_sigma, w.im * series.inverse_sigma};
  const Complex<double> one{1.0, 0.0};
  Complex<double> q = series.coefficients.back();
  for (std::size_t i = series.coefficients.size() - 1; i-- > 0;) q = q * x + series.coefficients[i];
  q = q * x + one;
  if (derivative != nullptr) {  // d(w q(w / sigma))/dw = sum_i i c_i x^(i-1)
    constexpr double top = series_order;
    Complex<double> dq = Complex<double>{top, 0.0} * series.coefficients.back();
    for (std::size_t i = series.coefficients.size() - 1; i-- > 0;)
      dq = dq * x + Complex<double>{static_cast<double>(i + 2), 0.0} * series.coefficients[i];
    dq = dq * x + one;
    *derivative = to_extended(series.a * dq) * *derivative + to_extended(series.b);
  }
  return (series.a * w) * q + series.b * dc;
}

// After a rebase (dz <- z - Z_0 at index 0, then one plain step) every pixel
// is at index 1 again and climbs the table's levels with a dozen or more
// skips that depend only on |dz|. The restart table holds those runs, taken
// once per binary order of magnitude of |dz|: entry i, for any |dz| <=
// 2^(top - i) at index 1, goes to index 1 + skip with dz <- a dz + b dc in
// one step (b dc: whatever a BLA step adds there, dc or an offset in pixels
// for a scaled table, at most dc_max), or by its series where that runs
// further.
template <class T>
struct RestartTable {
  struct Entry {
    BlaEntry<T> step;
    std::size_t skip = 0;
    RestartSeries series;  // a longer run, where there is one (double views)
  };
  static constexpr std::int64_t top = 1;  // |dz| <= 2: any dz that has not escaped
  std::vector<Entry> entries;

  // The entry for a pixel whose |dz|^2 is dz_norm (with binary exponent
  // dz_norm_exponent), or none.
  [[nodiscard]] const Entry* find(std::int64_t dz_norm_exponent) const {
    // |dz|^2 < 2^(e + 1) <= 2^(2 j) for j = ceil((e + 1) / 2).
    const std::int64_t j = (dz_norm_exponent + 2) >> 1;
    if (entries.empty() || j > top) return nullptr;
    const auto i = static_cast<std::size_t>(std::min<std::int64_t>(top - j, std::int64_t(entries.size()) - 1));
    return entries[i].skip > 0 || entries[i].series.skip > 0 ? &entries[i] : nullptr;
  }

  // The |dz|^2 below which every entry find() returns runs at least
  // `shortest` iterations (by its step or its series), or 0 if the last
  // one (which serves every smaller |dz|) does not.
  [[nodiscard]] double long_run_radius2(std::size_t shortest) const {
    std::size_t i = entries.size();
    while (i > 0 && std::max(entries[i - 1].skip, entries[i - 1].series.skip) >= shortest) --i;
    if (i == entries.size()) return 0.0;
    return std::ldexp(1.0, static_cast<int>(2 * (top - static_cast<std::int64_t>(i))));
  }
};

std::int64_t binary_exponent(double x) { return x == 0.0 ? FloatExp::zero_exponent : std::ilogb(x); }
std::int64_t binary_exponent(const FloatExp& x) { return x.exponent(); }

template <class T>
RestartTable<T> build_restarts(const EscapeParams& params, const Reference& ref, const BlaTable<T>& bla,
                               const FloatExp& dc_max) {
  RestartTable<T> table;
  // Below double's range, or far below the largest dc (from there on the
  // last entry, valid for any smaller |dz|, serves).
  const std::int64_t lowest = std::is_same_v<T, double> ? -1022 : dc_max.exponent() - 64;
  if (!params.use_bla || bla.first.empty() || ref.length < 2) return table;
  const Complex<FloatExp> one{FloatExp(1.0), FloatExp(0.0)}, zero{FloatExp(0.0), FloatExp(0.0)};
  for (std::int64_t j = table.top; j >= lowest; --j) {
    const FloatExp r = FloatExp(1.0).times_pow2(j);
    Complex<FloatExp> a = one, b = zero;
    std::size_t m = 1;
    for (;;) {
      BlaEntry<T> step;
      const FloatExp bound = magnitude(a) * r + magnitude(b) * dc_max;
      const std::size_t skip = longest_skip_within(params, ref, bla, m, bound, step);
      if (skip == 0 || m + skip > params.max_iterations) break;
      const Complex<FloatExp> step_a = to_extended(step.a);
      const Complex<FloatExp> next_a = step_a * a, next_b = step_a * b + to_extended(step.b);
      if constexpr (std::is_same_v<T, double>) {  // a run whose a or b leaves double's range ends before
        const Complex<double> da = to_double(next_a), db = to_double(next_b);
        if (!std::isfinite(da.re) || !std::isfinite(da.im) || !std::isfinite(db.re) || !std::isfinite(db.im)) break;
      }
      a = next_a;
      b = next_b;
      m += skip;
    }
    typename RestartTable<T>::Entry entry;
    entry.skip = m - 1;
    entry.step.a = convert<T>(a);
    entry.step.b = convert<T>(b);
    table.entries.push_back(entry);
    // Smaller |dz| take the same run once b dc bounds it.
    if (magnitude(a) * r < (magnitude(b) * dc_max).times_pow2(-64)) break;
  }
  return table;
}

// The restart series for every |w| <= r = 2^(top - i), i < series_entries,
// from the orbit's doubles in order: orbit_at(n, z) sets z to Z_n, or returns
// false where the orbit ends before n. Each run depends only on its r (not
// on which others are computed), so they can be computed before the restart
// table, while the orbit itself is. add_restart_series gives them to the
// table's entries (all but the last, which serves every smaller |dz|) where
// they run further than their linear step. The series' coefficients follow
// the orbit from index 1 (P_1(w) = w):
//   P_{n+1} = 2 Z_n P_n + [P_n^2] up to order N,  b_{n+1} = 2 Z_n b_n + 1,
// and for each entry's |w| <= r (r = 2^j) and |dc| <= dc_max a bound e_n on
// what they leave out, E_n = dz_n - P_n(w) - b_n dc:
//   E_{n+1} = 2 Z_n E_n + [P_n^2] above order N + 2 P_n (b_n dc + E_n) + (b_n dc + E_n)^2,
// with |P_n| at most p_n = sum |coefficient| r^i and |b_n dc| at most
// beta_n = |b_n| dc_max. The run of an entry ends before the first index n
// where e_n exceeds epsilon / 2 of its linear term |A_n| r (for |w| in
// (r/2, r], epsilon of |A_n w|, as a BLA skip allows), where p_n exceeds
// twice |A_n| r (the evaluation's rounding then grows beyond that), or
// where |Z_n| + p_n + beta_n + e_n exceeds 2 (no escape hides inside).
// The bounds are kept relative to |A_n| r, which stays in double's range.
template <class OrbitAt>
std::vector<RestartSeries> restart_series_runs(const EscapeParams& params, OrbitAt&& orbit_at, double dc_max) {
  constexpr std::size_t order = series_order;
  std::vector<RestartSeries> runs;
  Complex<double> z_last;
  // At least Z_0 .. Z_3: the orbit's last index is 3 or more.
  if (params.power != 2 || !params.use_bla || !orbit_at(3, z_last)) return runs;
  const bool mandelbrot = params.kind == SetKind::mandelbrot;
  // Whether n is below the last index the runs may reach: min(N - 1, the maximum), N the orbit's last index.
  auto before_last = [&](std::size_t n) { return n < params.max_iterations && orbit_at(n + 2, z_last); };
  // The open runs, structure of arrays so that the bounds of all of them
  // are updated together: run index, r and e_n / (|A_n| r).
  const std::size_t bins = series_entries;
  runs.resize(bins);
  std::vector<std::size_t> entry_of(bins);
  std::vector<double> r(bins), eta(bins, 0.0), p(bins), tail(bins);
  std::vector<double> next_eta(bins);
  for (std::size_t i = 0; i < bins; ++i) {
    entry_of[i] = i;
    r[i] = std::ldexp(1.0, static_cast<int>(RestartTable<double>::top - static_cast<std::int64_t>(i)));
  }
  std::size_t open = bins;
  // c[k] for k = 1 .. N (c[1] = 1): P_n's coefficients over A_n, times sigma^(k-1).
  std::array<Complex<double>, order + 1> c{}, previous_c{};
  c[1] = {1.0, 0.0};
  Complex<double> a{1.0, 0.0}, b{0.0, 0.0}, previous_a, previous_b;
  double sigma = 2.0, previous_sigma = sigma;
  std::array<Complex<double>, 2 * order + 1> square{};
  std::array<double, order + 1> c_abs{};
  std::array<double, 2 * order + 1> square_abs{};
  // Ends open run q at index n - 1 (the previous step's state).
  auto close = [&](std::size_t q, std::size_t n) {
    if (n > 2) {
      RestartSeries& series = runs[entry_of[q]];
      series.skip = n - 2;
      series.a = previous_a;
      series.b = previous_b;
      series.inverse_sigma = 1.0 / previous_sigma;
      std::copy(previous_c.begin() + 2, previous_c.end(), series.coefficients.begin());
    }
    --open;
    entry_of[q] = entry_of[open];
    r[q] = r[open];
    eta[q] = eta[open];
  };
  for (std::size_t n = 1; open > 0; ++n) {
    Complex<double> zn;
    orbit_at(n, zn);  // n is at most the last index (runs end before it)
    const bool below_last = before_last(n);
    const double z_abs = std::sqrt(norm(zn));
    const double a_abs = std::sqrt(norm(a));
    const double beta = std::sqrt(norm(b)) * dc_max;
    for (std::size_t k = 1; k <= order; ++k) c_abs[k] = std::sqrt(norm(c[k]));
    for (std::size_t i = 2; i <= 2 * order; ++i) {  // square_i = sum of c_j c_l, j + l = i
      Complex<double> sum{0.0, 0.0};
      for (std::size_t j = i > order ? i - order : 1; 2 * j <= i; ++j) {
        const Complex<double> product = c[j] * c[i - j];
        sum = sum + (2 * j == i ? product : product + product);
      }
      square[i] = sum;
      square_abs[i] = std::sqrt(norm(sum));
    }
    // p = sum |c_k| rho^(k-1) and tail = sum over k > N of |square_k| rho^(k-2), rho = r / sigma.
    const double inverse_sigma = 1.0 / sigma;
    for (std::size_t q = 0; q < open; ++q) {
      const double rho = r[q] * inverse_sigma;
      double sum = c_abs[order];
      for (std::size_t k = order - 1; k >= 1; --k) sum = sum * rho + c_abs[k];
      p[q] = sum;
      double high = square_abs[2 * order];
      for (std::size_t k = 2 * order - 1; k > order; --k) high = high * rho + square_abs[k];
      double rho_power = 1.0;
      for (std::size_t k = 2; k <= order; ++k) rho_power *= rho;
      tail[q] = high * rho_power;
    }
    // Every open run's next bound first, in a loop of its own that the
    // compiler vectorises (its divisions, one run at a time, were half the
    // series' time); then the runs whose bound no longer holds are closed,
    // from the last (a closed run's place takes the last open one's, seen
    // already), and the others take theirs.
    for (std::size_t q = 0; q < open; ++q) {
      const double linear = a_abs * r[q];
      const double half_linear_over_z = linear / (2.0 * z_abs);
      next_eta[q] = eta[q] * (1.0 + (linear * p[q] + beta) / z_abs + eta[q] * half_linear_over_z) +
                    half_linear_over_z * tail[q] + p[q] * beta / z_abs + beta * (beta / (2.0 * z_abs * linear));
    }
    for (std::size_t q = open; q-- > 0;) {
      const double linear = a_abs * r[q];
      const bool valid = eta[q] <= bla_epsilon / 2 && p[q] <= 2.0 && z_abs + linear * (p[q] + eta[q]) + beta <= 2.0 &&
                         z_abs > 0.0 && linear > 0.0 && below_last;
      if (valid)
        eta[q] = next_eta[q];
      else
        close(q, n);
    }
    if (open == 0) break;
    previous_c = c;
    previous_a = a;
    previous_b = b;
    previous_sigma = sigma;
    // c_k += a sigma / (2 Z_n) square_k; a <- 2 Z_n a; b <- 2 Z_n b + 1.
    const Complex<double> two_z = zn + zn;
    const double two_z_norm = norm(two_z);
    const Complex<double> kappa =
        Complex<double>{a.re * sigma, a.im * sigma} * Complex<double>{two_z.re / two_z_norm, -two_z.im / two_z_norm};
    for (std::size_t k = 2; k <= order; ++k) c[k] = c[k] + kappa * square[k];
    a = two_z * a;
    b = two_z * b;
    if (mandelbrot) b.re += 1.0;
    // sigma near the series' radius of convergence, where the largest
    // |c_k|^(1/(k-1)) is about 1: rescaled by powers of two, exactly.
    double growth = -HUGE_VAL;
    for (std::size_t k = 2; k <= order; ++k) {
      const double largest = std::max(std::fabs(c[k].re), std::fabs(c[k].im));
      if (largest > 0.0)
        growth = std::max(growth, static_cast<double>(std::ilogb(largest)) / static_cast<double>(k - 1));
    }
    const int shift = std::isfinite(growth) ? static_cast<int>(std::floor(growth)) : 0;
    if (shift > 4 || shift < -4) {
      sigma = std::ldexp(sigma, -shift);
      for (std::size_t k = 2; k <= order; ++k) {
        const int e = -shift * static_cast<int>(k - 1);
        c[k] = {std::ldexp(c[k].re, e), std::ldexp(c[k].im, e)};
      }
    }
  }
  return runs;
}

// The runs from the orbit as a whole.
std::vector<RestartSeries> restart_series_runs(const EscapeParams& params, const Reference& ref, double dc_max) {
  return restart_series_runs(
      params,
      [&](std::size_t n, Complex<double>& z) {
        if (n > ref.length) return false;
        z = ref.z[n];
        return true;
      },
      dc_max);
}

void add_restart_series(const std::vector<RestartSeries>& runs, RestartTable<double>& table) {
  if (table.entries.size() < 2) return;
  for (std::size_t i = 0; i < std::min(table.entries.size() - 1, runs.size()); ++i)
    if (runs[i].skip > table.entries[i].skip) table.entries[i].series = runs[i];
}

struct Counters {
  std::uint64_t iterations = 0, skipped = 0, perturbation_steps = 0, bla_steps = 0, rebases = 0;
  std::uint64_t quadratic_steps = 0, cubic_steps = 0, series_steps = 0, kernel_exits = 0;
};

// A pixel's state between phases.
struct PixelState {
  std::size_t m = 0;
  std::uint64_t n = 0;
  Complex<FloatExp> derivative{FloatExp(1.0), FloatExp(0.0)};
  bool finished = false;
  std::uint32_t count = never_escaped;
  Complex<double> z;
};

template <class Table>
struct Context {
  const EscapeParams& params;
  const Reference& ref;
  const BlaTable<Table>& bla;
  bool mandelbrot;
  bool extended_view;
  bool want_derivative;
  // When not 0: a pixel that has taken this many plain perturbation steps in
  // a row (BLA has nothing to offer) leaves for the vectorised kernel.
  std::uint32_t plain_run_limit = 0;
  // Runs of skips from index 1, taken at once after a rebase.
  const RestartTable<Table>* restarts = nullptr;
  // Table skips shorter than this are not taken (a plain step instead):
  // where the vectorised kernel takes the plain steps, a short skip in the
  // scalar loop costs more than the steps it saves.
  std::size_t shortest_skip = 2;
  // Where shortest_skip is 2 << lower_levels: the least squared radius of
  // levels 0 to lower_levels - 1 at m = j << (lower_levels + 1) (entries
  // of the shortest skip start only there) at lower_radius2[j]. A pixel
  // whose |dz|^2 is below it passes those levels, which it only checks, at
  // once; elsewhere no skip is long enough to take (the level search reads
  // the cold entries in order, and was a quarter of the scalar loop's time).
  std::uint32_t lower_levels = 0;
  const double* lower_radius2 = nullptr;
};

enum class PhaseEnd {
  finished,              // escaped or at the maximum
  other_representation,  // dz left T's useful range in an extended view
  plain_run,             // plain_run_limit plain steps in a row
};

// Iterates one pixel with dz in representation T until it escapes, reaches
// the maximum or, in an extended view, dz leaves T's useful range (to
// continue in the other representation), or it has run plain for long.
// Plain steps add dc; BLA steps add b dc_bla, which is dc itself except over
// a table scaled for an extended view's doubles (b s and dc / s there).
template <class T, class Table>
PhaseEnd run_phase(const Context<Table>& ctx, PixelState& st, Complex<T>& dz, const Complex<T>& dc,
                   const Complex<FloatExp>& dc_ext, const Complex<T>& dc_bla, Counters& counters) {
  const Reference& ref = ctx.ref;
  const std::uint64_t max = ctx.params.max_iterations;
  const int d = ctx.params.power;
  const BlaTable<Table>& bla = ctx.bla;
  constexpr bool extended_phase = std::is_same_v<T, FloatExp>;
  std::uint32_t plain_run = 0;
  for (;;) {
    Complex<T> z_full;
    if constexpr (extended_phase)
      z_full = ref.z_ext[st.m] + dz;
    else
      z_full = ref.z[st.m] + dz;
    const Complex<double> z = to_double(z_full);
    if (norm(z) > 4.0) {
      st.finished = true;
      st.count = static_cast<std::uint32_t>(st.n);
      st.z = z;
      return PhaseEnd::finished;
    }
    if (st.n >= max) {
      st.finished = true;
      st.count = never_escaped;
      st.z = z;
      return PhaseEnd::finished;
    }
    const T dz_norm = norm(dz);
    // z - Z_0 as (Z_m - Z_0) + dz: (Z_m + dz) - Z_0 would lose dz where Z_m
    // is close to Z_0 (a Julia set's pixels at m = 0 lost all of it).
    Complex<T> from_start;
    if constexpr (extended_phase)
      from_start = (ref.z_ext[st.m] - ref.z_ext[0]) + dz;
    else
      from_start = (ref.z[st.m] - ref.z[0]) + dz;
    if (st.m == ref.length || norm(from_start) < dz_norm) {
      dz = from_start;
      st.m = 0;
      ++counters.rebases;
      continue;
    }
    if constexpr (!extended_phase) {
      if (ctx.extended_view && too_small_for_double(dz)) return PhaseEnd::other_representation;  // e.g. after a rebase
    }
    // The longest valid skip from m: levels nest, so stop at the first that fails.
    const BlaEntry<Table>* best = nullptr;
    const RestartSeries* series = nullptr;
    bool beyond_linear = false;     // best is valid only with its dz^2 term (else that is dropped)
    bool beyond_quadratic = false;  // and only with its dz^3 term too (double tables)
    std::size_t skip = 1;
    if (ctx.params.use_bla && st.m > 0 && (st.m & 1) == 0 && !bla.first.empty()) {
      std::uint32_t begin = bla.first[st.m];
      const std::uint32_t end = bla.first[st.m + 1];
      std::size_t level_skip = 2;
      if constexpr (std::is_same_v<Table, double>) {
        if (ctx.lower_radius2 != nullptr) {
          const std::size_t shift = ctx.lower_levels + 1;
          const bool passes = (st.m & ((std::size_t{1} << shift) - 1)) == 0 &&
                              dz_norm < ctx.lower_radius2[st.m >> shift] && st.n + ctx.shortest_skip <= max;
          begin = passes ? std::min(begin + ctx.lower_levels, end) : end;
          level_skip = ctx.shortest_skip;
        }
      }
      for (std::uint32_t e = begin; e < end && st.n + level_skip <= max; ++e, level_skip *= 2) {
        const BlaEntry<Table>& entry = bla.entries[e];
        if (!(dz_norm < convert_real<T>(entry.radius2))) break;
        best = &entry;
        skip = level_skip;
      }
      if (skip < ctx.shortest_skip) {
        best = nullptr;
        skip = 1;
      }
      beyond_linear = best != nullptr && !(dz_norm < convert_real<T>(best->radius * best->radius));
      if constexpr (std::is_same_v<Table, double>)
        beyond_quadratic = beyond_linear && !(dz_norm < best->quadratic_radius * best->quadratic_radius);
    } else if (st.m == 1 && ctx.restarts != nullptr) {
      const auto* restart = ctx.restarts->find(binary_exponent(dz_norm));
      if (restart != nullptr) {
        if constexpr (std::is_same_v<T, double> && std::is_same_v<Table, double>) {
          if (restart->series.skip > 0 && st.n + restart->series.skip <= max) series = &restart->series;
        }
        if (series != nullptr) {
          skip = series->skip;
        } else if (restart->skip > 0 && st.n + restart->skip <= max) {
          best = &restart->step;
          skip = restart->skip;
        }
      }
    }
    Complex<T> next;
    if (series != nullptr) {
      if constexpr (std::is_same_v<T, double>)
        next = apply_series(*series, dz, dc_bla, ctx.want_derivative ? &st.derivative : nullptr);
    } else if (best != nullptr) {
      if constexpr (std::is_same_v<T, Table>) {
        next = best->a * dz + best->b * dc_bla;
        if constexpr (std::is_same_v<T, double>) {
          if (beyond_quadratic) {
            next = next + ((best->c + best->cubic.e * dz) * dz) * dz;
          } else if (beyond_linear) {
            next = next + (best->c * dz) * dz;
          }
        } else if (beyond_linear) {
          next = next + (best->c * dz) * dz;  // c dz first: dz^2 may underflow
        }
      } else {  // doubles over an extended table: b dc and c dz^2 may be out of double's range
        Complex<FloatExp> rest = best->b * dc_ext;
        if (beyond_linear) {
          const Complex<FloatExp> dz_ext = to_extended(dz);
          rest = rest + (best->c * dz_ext) * dz_ext;
        }
        next = convert<T>(best->a) * dz + to_double(rest);
      }
    } else {
      Complex<T> zm;
      if constexpr (extended_phase)
        zm = ref.z_ext[st.m];
      else
        zm = ref.z[st.m];
      if (d == 2) {
        next = dz * (zm + zm + dz);
      } else {  // z^d - Z^d = dz * sum_{k<d} z^k Z^(d-1-k)
        Complex<T> sum{T(1.0), T(0.0)}, zm_power{T(1.0), T(0.0)};
        for (int k = 1; k < d; ++k) {
          zm_power = zm_power * zm;
          sum = sum * z_full + zm_power;
        }
        next = dz * sum;
      }
      if (ctx.mandelbrot) next = next + dc;
    }
    // A step that takes dz below double's range (|Z_m| near 0 shrinks it
    // at once) is not taken in doubles: it is redone in FloatExp.
    if constexpr (!extended_phase) {
      if (ctx.extended_view && too_small_for_double(next)) return PhaseEnd::other_representation;
    }
    const Complex<T> previous_dz = dz;
    dz = next;
    if (ctx.want_derivative && series == nullptr) {
      if (best != nullptr) {
        Complex<FloatExp> slope = to_extended(best->a);  // d(a dz + c dz^2 + e dz^3) / d dz = a + 2 c dz + 3 e dz^2
        if (beyond_linear) {
          const Complex<FloatExp> c = to_extended(best->c), dz_ext = to_extended(previous_dz);
          Complex<FloatExp> nonlinear = c + c;  // + 3 e dz beyond the quadratic radius
          if constexpr (std::is_same_v<Table, double>) {
            if (beyond_quadratic)
              nonlinear =
                  nonlinear + Complex<FloatExp>{FloatExp(3.0), FloatExp(0.0)} * to_extended(best->cubic.e) * dz_ext;
          }
          slope = slope + nonlinear * dz_ext;
        }
        st.derivative = slope * st.derivative + to_extended(best->b);
      } else {
        // z in T: in FloatExp, z near 0 can be below double's range while
        // dz/dc is large enough for their product to count.
        Complex<FloatExp> zp;
        if constexpr (extended_phase) {
          zp = {FloatExp(1.0), FloatExp(0.0)};
          for (int k = 1; k < d; ++k) zp = zp * z_full;
          zp = {zp.re * FloatExp(static_cast<double>(d)), zp.im * FloatExp(static_cast<double>(d))};
        } else {  // the same values, fewer FloatExp operations
          Complex<double> zd{1.0, 0.0};
          for (int k = 1; k < d; ++k) zd = zd * z;
          zp = to_extended(Complex<double>{zd.re * d, zd.im * d});
        }
        st.derivative = zp * st.derivative;
        if (ctx.mandelbrot) st.derivative.re += FloatExp(1.0);
      }
    }
    st.m += skip;
    st.n += skip;
    if (best != nullptr || series != nullptr) {
      counters.skipped += skip;
      ++counters.bla_steps;
      if (series != nullptr) {
        ++counters.series_steps;
      } else if (beyond_linear) {
        ++counters.quadratic_steps;
        if (beyond_quadratic) ++counters.cubic_steps;
      }
      plain_run = 0;
    } else {
      ++counters.perturbation_steps;
      if (++plain_run == ctx.plain_run_limit) return PhaseEnd::plain_run;
    }
    if constexpr (extended_phase) {
      if (ctx.extended_view && std::max(dz.re.exponent(), dz.im.exponent()) > to_double_exponent)
        return PhaseEnd::other_representation;
    }
  }
}

template <class Table>
void iterate_pixel(const Context<Table>& ctx, PixelState& st, const Complex<FloatExp>& dc_ext,
                   const Complex<FloatExp>& dz0_ext, Counters& counters) {
  const Complex<double> dc = to_double(dc_ext);
  if constexpr (std::is_same_v<Table, double>) {  // a double view: doubles throughout
    Complex<double> dz = to_double(dz0_ext);
    run_phase<double>(ctx, st, dz, dc, dc_ext, dc, counters);
    return;
  } else {
    Complex<FloatExp> dz_ext = dz0_ext;
    Complex<double> dz;
    bool extended = true;
    while (!st.finished) {
      if (extended) {
        if (run_phase<FloatExp>(ctx, st, dz_ext, dc_ext, dc_ext, dc_ext, counters) != PhaseEnd::finished) {
          dz = to_double(dz_ext);
          extended = false;
        }
      } else if (run_phase<double>(ctx, st, dz, dc, dc_ext, dc, counters) != PhaseEnd::finished) {
        dz_ext = to_extended(dz);
        extended = true;
      }
    }
  }
}

// The largest |dz| at a pixel's start: half the image's diagonal, from the
// reference's c (the view's centre, or a nearby orbit's inside the view).
FloatExp start_radius(const EscapeParams& params, const ViewGeometry& geometry) {
  const double w = params.width / 2.0 + std::fabs(geometry.reference_x);
  const double h = params.height / 2.0 + std::fabs(geometry.reference_y);
  return geometry.scale * FloatExp(std::sqrt(w * w + h * h));
}

// Pixel (x, y)'s offset from the reference's c and its start: dc, dz and
// the state at z_1 = c (dz_1 = dc) for the Mandelbrot set, at z_0 for a
// Julia set.
Complex<FloatExp> start_pixel(const EscapeParams& params, const ViewGeometry& geometry, int x, int y,
                              Complex<FloatExp>& dc, Complex<FloatExp>& dz0, PixelState& st) {
  const FloatExp& s = geometry.scale;
  const Complex<FloatExp> offset{FloatExp(x + 0.5 - params.width / 2.0 + geometry.reference_x) * s,
                                 FloatExp(params.height / 2.0 - y - 0.5 + geometry.reference_y) * s};
  const double sign = params.formula == Formula::minus ? -1.0 : 1.0;
  if (params.kind == SetKind::mandelbrot) {
    dc = {offset.re * FloatExp(sign), offset.im * FloatExp(sign)};
    dz0 = dc;
    st.m = 1;
    st.n = 1;
  } else {
    dc = {};
    dz0 = offset;
  }
  return offset;
}

// Moves a pixel from its start to the shared one (dz and dz/dc times k).
void begin_at(const SharedStart& start, Complex<FloatExp>& dz0, PixelState& st, Counters& counters) {
  counters.skipped += start.m - st.m;
  counters.bla_steps += start.steps;
  st.m = st.n = start.m;
  dz0 = start.k * dz0;
  st.derivative = start.k;
}

// The pixel's c in doubles (for smooth counts and distance estimates): the
// centre plus its offset for the Mandelbrot set, the Julia set's c otherwise,
// mirrored by the formula's sign.
Complex<double> full_c(const EscapeParams& params, const ViewGeometry& geometry, const Complex<FloatExp>& offset) {
  const double sign = params.formula == Formula::minus ? -1.0 : 1.0;
  if (params.kind != SetKind::mandelbrot) return {sign * params.julia_re, sign * params.julia_im};
  return {sign * (geometry.centre_re + offset.re.to_double()), sign * (geometry.centre_im + offset.im.to_double())};
}

// The exterior distance estimate |z| ln|z| / |dz/dc| in pixels of an
// escaped pixel, with z and dz/dc continued past the escape for a better
// estimate.
FloatExp distance_estimate(const EscapeParams& params, const PixelState& st, const Complex<double>& c_full,
                           const FloatExp& s) {
  Complex<double> z = st.z;
  Complex<FloatExp> derivative = st.derivative;
  for (int k = 0; k < 64 && norm(z) <= smooth_radius2; ++k) {
    Complex<double> zp{1.0, 0.0};
    for (int j = 1; j < params.power; ++j) zp = zp * z;
    derivative = to_extended(Complex<double>{zp.re * params.power, zp.im * params.power}) * derivative;
    if (params.kind == SetKind::mandelbrot) derivative.re += FloatExp(1.0);
    z = zp * z + c_full;
  }
  const double abs_z = std::sqrt(norm(z));
  return FloatExp(abs_z * std::log(abs_z)) / (magnitude(derivative) * s);
}

// The scalar loops over tiles of 16 x 16 pixels. With `sensitive`, every
// pixel's distance estimate is computed (dz/dc is carried along), and the
// escaped pixels whose estimate is below sensitive_distance_pixels are
// listed there, per tile in row order.
template <class Table>
Status render_tiles(const EscapeParams& params, const ViewGeometry& geometry, const Reference& ref,
                    const BlaTable<Table>& bla, bool extended, EscapeField& field, const RenderControl& control,
                    std::vector<std::vector<std::size_t>>* sensitive = nullptr) {
  const bool mandelbrot = params.kind == SetKind::mandelbrot;
  Context<Table> ctx{params, ref, bla, mandelbrot, extended, params.distance || sensitive != nullptr};
  const FloatExp radius = start_radius(params, geometry);
  RestartTable<Table> restarts = build_restarts(params, ref, bla, radius);
  if constexpr (std::is_same_v<Table, double>) {
    if (!extended && params.restart_series)
      add_restart_series(restart_series_runs(params, ref, radius.to_double()), restarts);
  }
  ctx.restarts = &restarts;
  constexpr int tile = 16;
  const int tiles_x = (params.width + tile - 1) / tile;
  const int tiles_y = (geometry.rows + tile - 1) / tile;
  const std::size_t tile_count = static_cast<std::size_t>(tiles_x) * static_cast<std::size_t>(tiles_y);
  std::vector<Counters> tile_counters(tile_count);
  if (sensitive != nullptr) sensitive->assign(tile_count, {});
  TileProgress progress(control, field, tile_count);
  const FloatExp s = geometry.scale;
  const SharedStart start = shared_start(params, ref, bla, radius);

  parallel_for(tile_count, params.threads, [&](std::size_t t) {
    if (progress.cancelled()) return;
    const int tx = static_cast<int>(t % static_cast<std::size_t>(tiles_x)) * tile;
    const int ty = geometry.first_row + static_cast<int>(t / static_cast<std::size_t>(tiles_x)) * tile;
    Counters counters;  // local: neighbouring tiles' counters share cache lines across threads
    for (int y = ty; y < std::min(ty + tile, geometry.first_row + geometry.rows); ++y) {
      for (int x = tx; x < std::min(tx + tile, params.width); ++x) {
        PixelState st;
        Complex<FloatExp> dc, dz0;
        const Complex<FloatExp> offset = start_pixel(params, geometry, x, y, dc, dz0, st);
        begin_at(start, dz0, st, counters);
        iterate_pixel(ctx, st, dc, dz0, counters);
        const std::size_t i =
            static_cast<std::size_t>(y - geometry.first_row) * static_cast<std::size_t>(params.width) + static_cast<std::size_t>(x);
        field.counts[i] = st.count;
        counters.iterations += st.count == never_escaped ? params.max_iterations : st.count;
        if (st.count == never_escaped) continue;
        const Complex<double> c_full = full_c(params, geometry, offset);
        if (params.smooth)
          field.smooth[i] =
              static_cast<float>(smooth_count(st.count, st.z.re, st.z.im, c_full.re, c_full.im, params.power));
        if (params.phase) field.phase[i] = phase_turns(st.z.re, st.z.im);
        if (ctx.want_derivative) {
          const FloatExp dist = distance_estimate(params, st, c_full, s);
          if (params.distance) field.distance[i] = static_cast<float>(std::min(dist.to_double(), 1e30));
          if (sensitive != nullptr && dist < FloatExp(sensitive_distance_pixels)) (*sensitive)[t].push_back(i);
        }
      }
    }
    tile_counters[t] = counters;
    progress.tile_done({tx, ty - geometry.first_row, std::min(tile, params.width - tx),
                        std::min(tile, geometry.first_row + geometry.rows - ty)});
  });
  if (progress.cancelled()) return make_error("interrupted");
  for (const Counters& c : tile_counters) {
    field.stats.iterations += c.iterations;
    field.stats.skipped += c.skipped;
    field.stats.perturbation_steps += c.perturbation_steps;
    field.stats.bla_steps += c.bla_steps;
    field.stats.rebases += c.rebases;
    field.stats.quadratic_steps += c.quadratic_steps;
    field.stats.cubic_steps += c.cubic_steps;
    field.stats.series_steps += c.series_steps;
  }
  return {};
}

FloatExp norm_extended(const Complex<DoubleDoubleExp>& a) {
  const FloatExp re = a.re.to_extended(), im = a.im.to_extended();
  return re * re + im * im;
}

// Iterates one pixel from its start with DoubleDoubleExp dz and reference:
// plain steps with rebasing, as run_phase takes them, but no BLA (a skip's
// error, up to 2^-45 of dz, is a shift of c that these pixels cannot take).
void iterate_pixel_wide(const EscapeParams& params, const Reference& ref, const Complex<DoubleDoubleExp>& dc,
                        Complex<DoubleDoubleExp> dz, PixelState& st) {
  using W = DoubleDoubleExp;
  const std::uint64_t max = params.max_iterations;
  const int d = params.power;
  const bool mandelbrot = params.kind == SetKind::mandelbrot;
  for (;;) {
    const Complex<W> z_full = ref.z_wide[st.m] + dz;
    const Complex<double> z{z_full.re.to_double(), z_full.im.to_double()};
    if (norm(z) > 4.0 || st.n >= max) {
      st.finished = true;
      st.count = norm(z) > 4.0 ? static_cast<std::uint32_t>(st.n) : never_escaped;
      st.z = z;
      return;
    }
    const Complex<W> from_start = (ref.z_wide[st.m] - ref.z_wide[0]) + dz;
    if (st.m == ref.length || norm_extended(from_start) < norm_extended(dz)) {
      dz = from_start;
      st.m = 0;
      continue;
    }
    const Complex<W>& zm = ref.z_wide[st.m];
    Complex<W> next;
    if (d == 2) {
      next = dz * (zm + zm + dz);
    } else {  // z^d - Z^d = dz * sum_{k<d} z^k Z^(d-1-k)
      Complex<W> sum{W(1.0), W(0.0)}, zm_power{W(1.0), W(0.0)};
      for (int k = 1; k < d; ++k) {
        zm_power = zm_power * zm;
        sum = sum * z_full + zm_power;
      }
      next = dz * sum;
    }
    dz = mandelbrot ? next + dc : next;
    ++st.m;
    ++st.n;
  }
}

// Iterates the listed pixels again with iterate_pixel_wide and replaces
// their counts, smooth values and share of the iterations (the automatic
// choice leaves them as they are beyond wide_iteration_budget).
Status rerender_wide(const EscapeParams& params, const ViewGeometry& geometry, const Reference& ref,
                     const std::vector<std::vector<std::size_t>>& sensitive, EscapeField& field,
                     const RenderControl& control) {
  std::vector<std::size_t> pixels;
  for (const std::vector<std::size_t>& tile : sensitive) pixels.insert(pixels.end(), tile.begin(), tile.end());
  field.stats.sensitive_pixels = pixels.size();
  if (params.wide_precision == WidePrecision::automatic &&
      pixels.size() * std::uint64_t{params.max_iterations} > wide_iteration_budget)
    return {};
  std::vector<std::int64_t> added(pixels.size(), 0);
  const double sign = params.formula == Formula::minus ? -1.0 : 1.0;
  const bool mandelbrot = params.kind == SetKind::mandelbrot;
  const auto iterations = [&](std::uint32_t count) {
    return static_cast<std::int64_t>(count == never_escaped ? params.max_iterations : count);
  };
  const std::atomic<bool>* cancel = control.cancel;
  parallel_for(pixels.size(), params.threads, [&](std::size_t k) {
    if (cancel != nullptr && cancel->load(std::memory_order_relaxed)) return;
    const std::size_t i = pixels[k];
    const int x = static_cast<int>(i % static_cast<std::size_t>(params.width));
    const int y = geometry.first_row + static_cast<int>(i / static_cast<std::size_t>(params.width));
    PixelState st;
    Complex<FloatExp> dc_ext, dz0_ext;
    const Complex<FloatExp> offset = start_pixel(params, geometry, x, y, dc_ext, dz0_ext, st);
    // The offset again with s to 106 bits: these pixels' counts change when
    // c moves by s 2^-53 (2^-48 pixel at 5e227).
    using W = DoubleDoubleExp;
    const W s = W(geometry.scale) + W(geometry.scale_low);
    const Complex<W> wide_offset{W(x + 0.5 - params.width / 2.0 + geometry.reference_x) * s,
                                 W(params.height / 2.0 - y - 0.5 + geometry.reference_y) * s};
    const Complex<W> dc = mandelbrot ? Complex<W>{wide_offset.re * W(sign), wide_offset.im * W(sign)} : Complex<W>{};
    iterate_pixel_wide(params, ref, dc, mandelbrot ? dc : wide_offset, st);
    added[k] = iterations(st.count) - iterations(field.counts[i]);
    field.counts[i] = st.count;
    if (params.smooth && st.count != never_escaped) {
      const Complex<double> c_full = full_c(params, geometry, offset);
      field.smooth[i] =
          static_cast<float>(smooth_count(st.count, st.z.re, st.z.im, c_full.re, c_full.im, params.power));
    }
    if (params.phase) field.phase[i] = st.count == never_escaped ? 0.0f : phase_turns(st.z.re, st.z.im);
  });
  if (cancel != nullptr && cancel->load(std::memory_order_relaxed)) return make_error("interrupted");
  for (const std::int64_t a : added)
    field.stats.iterations = static_cast<std::uint64_t>(static_cast<std::int64_t>(field.stats.iterations) + a);
  field.stats.wide_pixels = pixels.size();
  return {};
}

// Level of the BLA entries (skips of 2 << level iterations) at which a pixel
// in the vectorised kernel leaves for the scalar BLA loop, and the run of
// plain steps after which the scalar loop hands it back: where BLA helps,
// the scalar loop takes the skips; where dz is too large for any (most of
// the plain steps, between the last skip and the escape), the kernel steps
// several pixels at once. One plain step: a scalar plain step costs several
// times a kernel one (at 5e113 runs of 16 took 3.5 s of CPU, runs of 1 2.9).
// And the shortest skip the scalar loop takes, from the table or after a
// rebase: a scalar BLA step and its hand-off cost about what 20 to 30 of
// the kernel's lane steps do (at 5e227, skips of 2 to 16 were 58 of a
// pixel's 152 BLA steps, and half its restart series ran 1 iteration).
constexpr std::size_t vector_exit_level = 4;  // skips of 32, at multiples of 32
static_assert((std::size_t{2} << vector_exit_level) % bla_start_stride == 0, "exits where every level starts");
constexpr std::uint32_t scalar_plain_run = 1;
constexpr std::size_t shortest_scalar_skip = 32;

// The kernel's exit radii: the squared radius of the BLA entry of
// vector_exit_level starting at m = 32 j for every j (0 where none starts
// there), beside the orbit's own doubles, which the kernel reads as they
// are; and the largest of them.
constexpr unsigned vector_exit_shift = vector_exit_level + 1;

// With them, the least squared radius of the levels below (those the
// scalar loop passes on its way up: Context::lower_radius2), 0 where one
// is NaN (no |dz| passes it).
struct ExitRadii {
  std::vector<double> radius2;
  std::vector<double> lower_radius2;
  double max_radius2 = 0.0;
};

ExitRadii exit_radii(const Reference& ref, const BlaTable<double>* bla) {
  ExitRadii out;
  out.radius2.assign((ref.length >> vector_exit_shift) + 1, 0.0);
  out.lower_radius2.assign(out.radius2.size(), 0.0);
  if (bla == nullptr || bla->first.empty()) return out;
  for (std::size_t j = 1; j < out.radius2.size(); ++j) {
    const std::size_t m = j << vector_exit_shift;
    const std::uint32_t levels = bla->first[m + 1] - bla->first[m];
    if (levels <= vector_exit_level) continue;
    double lower = std::numeric_limits<double>::infinity();
    for (std::uint32_t k = 0; k < vector_exit_level; ++k) {
      const double r2 = bla->entries[bla->first[m] + k].radius2;
      lower = std::isnan(r2) ? 0.0 : std::min(lower, r2);
    }
    out.lower_radius2[j] = lower;
    out.radius2[j] = bla->entries[bla->first[m] + vector_exit_level].radius2;
    out.max_radius2 = std::max(out.max_radius2, out.radius2[j]);
  }
  return out;
}

// An extended view's table for its pixels' double phase (|dz| above
// 2^-880): a, b s and c in doubles, so that a BLA step is
// a dz + (b s)(dc / s) + c dz^2 with dc / s the pixel's offset in pixels (dc
// itself is below double's range). An entry whose a or b s is out of
// double's range is never valid there (its radii are far below 2^-880):
// its radii are set to 0; one whose c is (valid only for |dz| far below
// 1) keeps its linear step.
BlaTable<double> scaled_for_doubles(const BlaTable<FloatExp>& table, const FloatExp& scale) {
  BlaTable<double> out;
  out.first = table.first;
  out.entries.resize(table.entries.size());
  for (std::size_t e = 0; e < table.entries.size(); ++e) {
    const BlaEntry<FloatExp>& in = table.entries[e];
    // Made whole, then stored: the table's elements are not zeroed first
    // (large_table.h), and its cubic term, none here (0: an extended table
    // keeps no cubic step), is read by set_radius2 and run_phase. Left
    // unwritten, it held what an earlier table left in that memory: a
    // process's later deep views took cubic steps of garbage.
    BlaEntry<double> entry;
    entry.a = to_double(in.a);
    entry.b = to_double(Complex<FloatExp>{in.b.re * scale, in.b.im * scale});
    entry.c = to_double(in.c);
    const bool linear_finite = std::isfinite(entry.a.re) && std::isfinite(entry.a.im) && std::isfinite(entry.b.re) &&
                               std::isfinite(entry.b.im);
    const bool finite = linear_finite && std::isfinite(entry.c.re) && std::isfinite(entry.c.im);
    if (!finite) entry.c = {};
    entry.radius = linear_finite ? in.radius.to_double() : 0.0;
    entry.quadratic_radius = finite ? in.quadratic_radius.to_double() : 0.0;
    entry.set_radius2();
    out.entries[e] = entry;
  }
  return out;
}

// The same for the restart table (an entry out of double's range is none).
RestartTable<double> scaled_for_doubles(const RestartTable<FloatExp>& table, const FloatExp& scale) {
  RestartTable<double> out;
  out.entries.resize(table.entries.size());
  for (std::size_t i = 0; i < table.entries.size(); ++i) {
    const auto& in = table.entries[i];
    auto& entry = out.entries[i];
    entry.step.a = to_double(in.step.a);
    entry.step.b = to_double(Complex<FloatExp>{in.step.b.re * scale, in.step.b.im * scale});
    const bool finite = std::isfinite(entry.step.a.re) && std::isfinite(entry.step.a.im) &&
                        std::isfinite(entry.step.b.re) && std::isfinite(entry.step.b.im);
    entry.skip = finite ? in.skip : 0;
  }
  return out;
}

// The vectorised kernel over tiles of 32 x 32 pixels (z^2 + c, doubles).
// With a BLA table, pixels move between the scalar BLA loop and the kernel
// (each pixel's path depends only on its own state, so the result does not
// depend on which pixels share a batch); without, the kernel does all steps.
// An extended view (extended_bla set, bla its scaled_for_doubles table)
// adds a third place: the scalar FloatExp loop, where every pixel starts
// and to which it returns whenever dz falls below double's range.
Status render_tiles_vector(const EscapeParams& params, const ViewGeometry& geometry, const Reference& ref,
                           const BlaTable<double>* bla, const BlaTable<FloatExp>* extended_bla, EscapeField& field,
                           const RenderControl& control, const std::vector<RestartSeries>* series_runs = nullptr) {
  const bool mandelbrot = params.kind == SetKind::mandelbrot;
  const bool extended = extended_bla != nullptr;
  const ExitRadii exits = exit_radii(ref, bla);
  static_assert(sizeof(Complex<double>) == 2 * sizeof(double), "the kernel reads the orbit as pairs of doubles");
  const double* reference = reinterpret_cast<const double*>(ref.z.data());
  const BlaTable<double> no_bla;
  const BlaTable<FloatExp> no_extended_bla;
  Context<double> ctx{params, ref, bla != nullptr ? *bla : no_bla, mandelbrot, extended, false};
  ctx.plain_run_limit = scalar_plain_run;
  ctx.shortest_skip = shortest_scalar_skip;
  static_assert(shortest_scalar_skip == std::size_t{2} << vector_exit_level, "the shortest skip is the exit level's");
  ctx.lower_levels = vector_exit_level;
  ctx.lower_radius2 = exits.lower_radius2.data();
  Context<FloatExp> extended_ctx{params, ref, extended ? *extended_bla : no_extended_bla, mandelbrot, true, false};
  const FloatExp radius = start_radius(params, geometry);
  const RestartTable<FloatExp> extended_restarts = build_restarts(params, ref, extended_ctx.bla, radius);
  RestartTable<double> restarts =
      extended ? scaled_for_doubles(extended_restarts, geometry.scale) : build_restarts(params, ref, ctx.bla, radius);
  if (!extended && params.restart_series)
    add_restart_series(series_runs != nullptr ? *series_runs : restart_series_runs(params, ref, radius.to_double()),
                       restarts);
  ctx.restarts = &restarts;
  extended_ctx.restarts = &extended_restarts;
  const double restart_radius2 = restarts.long_run_radius2(shortest_scalar_skip);
  constexpr int tile = 32;
  const int tiles_x = (params.width + tile - 1) / tile;
  const int tiles_y = (geometry.rows + tile - 1) / tile;
  const std::size_t tile_count = static_cast<std::size_t>(tiles_x) * static_cast<std::size_t>(tiles_y);
  std::vector<Counters> tile_counters(tile_count);
  TileProgress progress(control, field, tile_count);
  const double sign = params.formula == Formula::minus ? -1.0 : 1.0;
  const FloatExp scale = geometry.scale;
  const double s = scale.to_double();
  const double half_w = params.width / 2.0, half_h = params.height / 2.0;
  const SharedStart start = extended         ? shared_start(params, ref, *extended_bla, radius)
                            : bla != nullptr ? shared_start(params, ref, *bla, radius)
                                             : SharedStart{mandelbrot ? std::size_t{1} : 0};
  const Complex<double> start_k = to_double(start.k);
  parallel_for(tile_count, params.threads, [&](std::size_t t) {
    if (progress.cancelled()) return;
    const int tx = static_cast<int>(t % static_cast<std::size_t>(tiles_x)) * tile;
    const int ty = geometry.first_row + static_cast<int>(t / static_cast<std::size_t>(tiles_x)) * tile;
    constexpr std::size_t capacity = tile * tile;
    // The tile's pixels (dz, dc, m, n, result) and the batch for the kernel.
    // BLA steps add b (bcr, bci): dc itself, or for an extended view the
    // offset in pixels; dz_ext is dz while a pixel is in FloatExp.
    double dzr[capacity], dzi[capacity], dcr[capacity], dci[capacity], bcr[capacity], bci[capacity], zr[capacity],
        zi[capacity];
    std::uint32_t m[capacity], n[capacity], counts[capacity];
    std::size_t index[capacity];
    double batch_dzr[capacity], batch_dzi[capacity], batch_dcr[capacity], batch_dci[capacity], batch_zr[capacity],
        batch_zi[capacity];
    std::uint32_t batch_m[capacity], batch_n[capacity], batch_counts[capacity];
    std::size_t batch_pixel[capacity], scalar_pixels[capacity], extended_pixels[capacity], kernel_pixels[capacity];
    std::vector<Complex<FloatExp>> dz_ext(extended ? capacity : 0), dc_ext(extended ? capacity : 0);
    std::size_t count = 0;
    for (int y = ty; y < std::min(ty + tile, geometry.first_row + geometry.rows); ++y) {
      for (int x = tx; x < std::min(tx + tile, params.width); ++x) {
        const double px = x + 0.5 - half_w + geometry.reference_x, py = half_h - y - 0.5 + geometry.reference_y;
        if (extended) {
          const Complex<FloatExp> offset{FloatExp(px) * scale, FloatExp(py) * scale};
          dc_ext[count] = mandelbrot ? Complex<FloatExp>{offset.re * FloatExp(sign), offset.im * FloatExp(sign)}
                                     : Complex<FloatExp>{};
          dz_ext[count] = start.k * (mandelbrot ? dc_ext[count] : offset);
          dcr[count] = dc_ext[count].re.to_double();
          dci[count] = dc_ext[count].im.to_double();
          bcr[count] = mandelbrot ? sign * px : 0.0;
          bci[count] = mandelbrot ? sign * py : 0.0;
        } else {
          const double ox = px * s, oy = py * s;
          dcr[count] = bcr[count] = mandelbrot ? sign * ox : 0.0;
          dci[count] = bci[count] = mandelbrot ? sign * oy : 0.0;
          const Complex<double> dz =
              start_k * Complex<double>{mandelbrot ? dcr[count] : ox, mandelbrot ? dci[count] : oy};
          dzr[count] = dz.re;
          dzi[count] = dz.im;
        }
        m[count] = n[count] = static_cast<std::uint32_t>(start.m);
        index[count] =
            static_cast<std::size_t>(y - geometry.first_row) * static_cast<std::size_t>(params.width) + static_cast<std::size_t>(x);
        ++count;
      }
    }
    Counters counters;  // local: neighbouring tiles' counters share cache lines across threads
    counters.skipped += count * (start.m - (mandelbrot ? 1 : 0));
    counters.bla_steps += count * start.steps;
    std::size_t scalar_count = 0, batch_count = 0, extended_count = 0;
    auto queue_for_kernel = [&](std::size_t k) {
      batch_dzr[batch_count] = dzr[k];
      batch_dzi[batch_count] = dzi[k];
      batch_dcr[batch_count] = dcr[k];
      batch_dci[batch_count] = dci[k];
      batch_m[batch_count] = m[k];
      batch_n[batch_count] = n[k];
      batch_pixel[batch_count] = k;
      ++batch_count;
    };
    auto finish = [&](std::size_t k, const PixelState& st) {
      counts[k] = st.count;
      zr[k] = st.z.re;
      zi[k] = st.z.im;
    };
    if (extended) {
      for (std::size_t k = 0; k < count; ++k) extended_pixels[extended_count++] = k;
    } else if (bla != nullptr) {
      for (std::size_t k = 0; k < count; ++k) scalar_pixels[scalar_count++] = k;
    } else {
      for (std::size_t k = 0; k < count; ++k) queue_for_kernel(k);
    }
    while (extended_count + scalar_count + batch_count > 0) {
      for (std::size_t q = 0; q < extended_count; ++q) {
        const std::size_t k = extended_pixels[q];
        PixelState st;
        st.m = m[k];
        st.n = n[k];
        Complex<FloatExp> dz = dz_ext[k];
        if (run_phase<FloatExp>(extended_ctx, st, dz, dc_ext[k], dc_ext[k], dc_ext[k], counters) ==
            PhaseEnd::finished) {
          finish(k, st);
          continue;
        }
        dzr[k] = dz.re.to_double();
        dzi[k] = dz.im.to_double();
        m[k] = static_cast<std::uint32_t>(st.m);
        n[k] = static_cast<std::uint32_t>(st.n);
        scalar_pixels[scalar_count++] = k;
      }
      extended_count = 0;
      for (std::size_t q = 0; q < scalar_count; ++q) {
        const std::size_t k = scalar_pixels[q];
        PixelState st;
        st.m = m[k];
        st.n = n[k];
        Complex<double> dz{dzr[k], dzi[k]};
        const Complex<double> dc{dcr[k], dci[k]};
        const PhaseEnd end =
            run_phase<double>(ctx, st, dz, dc, to_extended(dc), Complex<double>{bcr[k], bci[k]}, counters);
        if (end == PhaseEnd::finished) {
          finish(k, st);
          continue;
        }
        dzr[k] = dz.re;
        dzi[k] = dz.im;
        m[k] = static_cast<std::uint32_t>(st.m);
        n[k] = static_cast<std::uint32_t>(st.n);
        if (end == PhaseEnd::other_representation) {
          dz_ext[k] = to_extended(dz);
          extended_pixels[extended_count++] = k;
        } else {
          queue_for_kernel(k);
        }
      }
      scalar_count = 0;
      if (batch_count == 0) continue;
      PerturbationBatch batch;
      batch.reference = reference;
      batch.ref_length = ref.length;
      batch.leave_for_bla = bla != nullptr;
      batch.leave_when_tiny = extended;
      batch.leave_when_draining = bla != nullptr;
      batch.exit_radius2 = exits.radius2.data();
      batch.exit_index_shift = vector_exit_shift;
      batch.max_exit_radius2 = exits.max_radius2;
      batch.restart_radius2 = restart_radius2;
      batch.dzr = batch_dzr;
      batch.dzi = batch_dzi;
      batch.dcr = batch_dcr;
      batch.dci = batch_dci;
      batch.m = batch_m;
      batch.n = batch_n;
      batch.count = batch_count;
      batch.add_dc = mandelbrot;
      batch.max_iterations = params.max_iterations;
      const PerturbationWork work = perturb_quadratic_batch(batch, batch_counts, batch_zr, batch_zi);
      counters.perturbation_steps += work.steps;
      counters.rebases += work.rebases;
      std::size_t kernel_count = 0;  // those that go on in the next batch
      for (std::size_t j = 0; j < batch_count; ++j) {
        const std::size_t k = batch_pixel[j];
        if (batch_counts[j] == left_in_kernel) {
          dzr[k] = batch_dzr[j];
          dzi[k] = batch_dzi[j];
          m[k] = batch_m[j];
          n[k] = batch_n[j];
          kernel_pixels[kernel_count++] = k;
          continue;
        }
        if (batch_counts[j] == left_for_bla || batch_counts[j] == left_for_extended) {
          dzr[k] = batch_dzr[j];
          dzi[k] = batch_dzi[j];
          m[k] = batch_m[j];
          n[k] = batch_n[j];
          if (batch_counts[j] == left_for_bla) {
            ++counters.kernel_exits;
            scalar_pixels[scalar_count++] = k;
          } else {
            dz_ext[k] = to_extended(Complex<double>{dzr[k], dzi[k]});
            extended_pixels[extended_count++] = k;
          }
          continue;
        }
        counts[k] = batch_counts[j];
        zr[k] = batch_zr[j];
        zi[k] = batch_zi[j];
      }
      batch_count = 0;
      for (std::size_t q = 0; q < kernel_count; ++q) queue_for_kernel(kernel_pixels[q]);
    }
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t i = index[k];
      field.counts[i] = counts[k];
      counters.iterations += counts[k] == never_escaped ? params.max_iterations : counts[k];
      if (params.smooth && counts[k] != never_escaped) {
        const double cr = mandelbrot ? sign * geometry.centre_re + dcr[k] : sign * params.julia_re;
        const double ci = mandelbrot ? sign * geometry.centre_im + dci[k] : sign * params.julia_im;
        field.smooth[i] = static_cast<float>(smooth_count(counts[k], zr[k], zi[k], cr, ci, 2));
      }
      if (params.phase && counts[k] != never_escaped) field.phase[i] = phase_turns(zr[k], zi[k]);
    }
    tile_counters[t] = counters;
    progress.tile_done({tx, ty - geometry.first_row, std::min(tile, params.width - tx),
                        std::min(tile, geometry.first_row + geometry.rows - ty)});
  });
  if (progress.cancelled()) return make_error("interrupted");
  for (const Counters& c : tile_counters) {
    field.stats.iterations += c.iterations;
    field.stats.skipped += c.skipped;
    field.stats.perturbation_steps += c.perturbation_steps;
    field.stats.bla_steps += c.bla_steps;
    field.stats.rebases += c.rebases;
    field.stats.quadratic_steps += c.quadratic_steps;
    field.stats.cubic_steps += c.cubic_steps;
    field.stats.series_steps += c.series_steps;
    field.stats.kernel_exits += c.kernel_exits;
  }
  field.stats.method = extended ? Method::perturbation_extended : Method::perturbation_vector;
  return {};
}

// The share of iterations BLA saves (those it skips less the steps that
// skip them) on a grid of up to 16 x 16 pixels: where dz is small beside
// Z for most of each orbit, the cubic skips of 2 are valid at most even
// indices and skip half the iterations while saving none (1e14: 52% of
// them skipped, in 2s; 26% saved).
double sampled_bla_share(const EscapeParams& params, const ViewGeometry& geometry, const Reference& ref,
                         const BlaTable<double>& bla) {
  const Context<double> ctx{params, ref, bla, params.kind == SetKind::mandelbrot, false, false};
  const double sign = params.formula == Formula::minus ? -1.0 : 1.0;
  const int nx = std::min(params.width, 16), ny = std::min(params.height, 16);
  std::vector<Counters> counters(static_cast<std::size_t>(nx * ny));
  parallel_for(counters.size(), params.threads, [&](std::size_t k) {
    const int x = static_cast<int>(k % static_cast<std::size_t>(nx)) * params.width / nx;
    const int y = static_cast<int>(k / static_cast<std::size_t>(nx)) * params.height / ny;
    const Complex<FloatExp> offset{FloatExp(x + 0.5 - params.width / 2.0 + geometry.reference_x) * geometry.scale,
                                   FloatExp(params.height / 2.0 - y - 0.5 + geometry.reference_y) * geometry.scale};
    PixelState st;
    Complex<FloatExp> dc, dz0 = offset;
    if (ctx.mandelbrot) {
      dc = {offset.re * FloatExp(sign), offset.im * FloatExp(sign)};
      dz0 = dc;
      st.m = st.n = 1;
    }
    iterate_pixel(ctx, st, dc, dz0, counters[k]);
    counters[k].iterations = st.count == never_escaped ? params.max_iterations : st.count;
  });
  std::uint64_t iterations = 0, saved = 0;
  for (const Counters& c : counters) {
    iterations += c.iterations;
    saved += c.skipped - c.bla_steps;
  }
  return iterations == 0 ? 0.0 : static_cast<double>(saved) / static_cast<double>(iterations);
}

// Whether the automatic choice can afford the wide pass: the share of
// sensitive pixels on a grid of up to 16 x 16 pixels (scalar loops with
// dz/dc), times the image's pixels and the maximum iterations, within
// wide_iteration_budget.
template <class Table>
bool wide_pass_affordable(const EscapeParams& params, const ViewGeometry& geometry, const Reference& ref,
                          const BlaTable<Table>& bla, bool extended) {
  const bool mandelbrot = params.kind == SetKind::mandelbrot;
  const Context<Table> ctx{params, ref, bla, mandelbrot, extended, true};
  const int nx = std::min(params.width, 16), ny = std::min(params.height, 16);
  std::vector<std::uint8_t> sensitive(static_cast<std::size_t>(nx * ny), 0);
  parallel_for(sensitive.size(), params.threads, [&](std::size_t k) {
    const int x = static_cast<int>(k % static_cast<std::size_t>(nx)) * params.width / nx;
    const int y = static_cast<int>(k / static_cast<std::size_t>(nx)) * params.height / ny;
    PixelState st;
    Complex<FloatExp> dc, dz0;
    const Complex<FloatExp> offset = start_pixel(params, geometry, x, y, dc, dz0, st);
    Counters counters;
    iterate_pixel(ctx, st, dc, dz0, counters);
    if (st.count == never_escaped) return;
    const Complex<double> c_full = full_c(params, geometry, offset);
    sensitive[k] = distance_estimate(params, st, c_full, geometry.scale) < FloatExp(sensitive_distance_pixels);
  });
  const double share =
      static_cast<double>(std::count(sensitive.begin(), sensitive.end(), 1)) / static_cast<double>(sensitive.size());
  const double pixels = static_cast<double>(params.width) * static_cast<double>(params.height);
  return share * pixels * params.max_iterations <= static_cast<double>(wide_iteration_budget);
}

// The restart series computed from the orbit's doubles on a thread of
// their own while the orbit is (both serial: at 5e227 each took about a
// tenth of the render), read back by finish(). With `table_room` (storage
// for the BLA table of the longest orbit, untouched), the thread then
// touches its pages, as far as the entries of the orbit so far reach,
// until the orbit ends or take_table_room() stops it: the first touch of
// fresh memory zeroes it, which was 40% of 5e227's table build (152 MB)
// where the build's merges took the faults on both threads; in order, on
// the core the orbit leaves, it took 0.04 s of CPU and the build 0.1-0.3 s
// less.
class SeriesAlongside {
 public:
  SeriesAlongside(const EscapeParams& params, double dc_max, LargeTable<BlaEntry<double>> table_room = {})
      : table_room_(std::move(table_room)), thread_([this, &params, dc_max] {
          std::size_t last = 0;  // the largest index the series read: the feed reads on from there
          runs_ = restart_series_runs(
              params,
              [this, &last](std::size_t n, Complex<double>& z) {
                last = std::max(last, n);
                return feed_.at(n, z);
              },
              dc_max);
          touch_table_room(last);
        }) {}
  SeriesAlongside(const SeriesAlongside&) = delete;
  SeriesAlongside& operator=(const SeriesAlongside&) = delete;
  ~SeriesAlongside() { finish(); }
  OrbitFeed& feed() { return feed_; }
  // The orbit is complete (or abandoned).
  void orbit_done() { feed_.close(); }
  // The table's storage, once the thread has stopped touching it (at once
  // if it had not begun).
  LargeTable<BlaEntry<double>> take_table_room() {
    stop_touching_.store(true, std::memory_order_relaxed);
    const std::lock_guard guard(touching_);
    return std::move(table_room_);
  }
  const std::vector<RestartSeries>& finish() {
    if (thread_.joinable()) {
      feed_.close();
      thread_.join();
    }
    return runs_;
  }

 private:
  static constexpr std::size_t page_bytes = 4096;
  void touch_table_room(std::size_t n) {
    const std::lock_guard guard(touching_);
    auto* bytes = reinterpret_cast<volatile unsigned char*>(table_room_.data());
    const std::size_t room_bytes = table_room_.size() * sizeof(BlaEntry<double>);
    Complex<double> z;
    for (std::size_t touched = 0; touched < room_bytes && feed_.at(n, z); n += orbit_step) {
      const std::size_t reach = std::min(room_bytes, bla_entry_count(n) * sizeof(BlaEntry<double>));
      for (; touched < reach; touched += page_bytes) {
        if (stop_touching_.load(std::memory_order_relaxed)) return;
        bytes[touched] = 0;
      }
    }
  }
  static constexpr std::size_t orbit_step = 4096;  // orbit values between looks at how far the entries reach
  OrbitFeed feed_;
  std::vector<RestartSeries> runs_;
  LargeTable<BlaEntry<double>> table_room_;  // the thread's while it holds touching_
  std::mutex touching_;
  std::atomic<bool> stop_touching_{false};
  std::thread thread_;  // last: it starts once the others exist
};

// The view's BLA table: the one kept in `cache` when it was built for this
// number type and dc_max (the orbit and the set are the cache's own), else
// built, and kept there when there is a cache.
template <class T>
std::shared_ptr<const BlaTable<T>> bla_for(const EscapeParams& params, const Reference& ref, const FloatExp& dc_max,
                                           BlaCache* cache, LargeTable<BlaEntry<T>> room = {}) {
  auto build = [&] {
    if constexpr (std::is_same_v<T, double>)
      return std::make_shared<const BlaTable<T>>(build_bla<double>(params, ref, dc_max.to_double(), std::move(room)));
    else
      return std::make_shared<const BlaTable<T>>(build_bla<FloatExp>(params, ref, dc_max));
  };
  if (cache == nullptr) return build();
  constexpr bool extended = std::is_same_v<T, FloatExp>;
  const std::lock_guard guard(cache->lock);
  if (cache->serves_narrower && cache->table != nullptr && cache->extended == extended && dc_max <= cache->dc_max)
    return std::static_pointer_cast<const BlaTable<T>>(cache->table);
  if (cache->table == nullptr || cache->extended != extended || cache->dc_max.mantissa() != dc_max.mantissa() ||
      cache->dc_max.exponent() != dc_max.exponent()) {
    cache->table = build();
    cache->extended = extended;
    cache->dc_max = dc_max;
    cache->scaled = nullptr;
  }
  return std::static_pointer_cast<const BlaTable<T>>(cache->table);
}

// The extended table's copy in doubles for `scale`: the one kept in `cache`
// when it holds `table` and was made for this scale, else made (and kept
// when `table` is the cache's).
std::shared_ptr<const BlaTable<double>> scaled_bla_for(const std::shared_ptr<const BlaTable<FloatExp>>& table,
                                                       const FloatExp& scale, BlaCache* cache) {
  auto make = [&] { return std::make_shared<const BlaTable<double>>(scaled_for_doubles(*table, scale)); };
  if (cache == nullptr) return make();
  const std::lock_guard guard(cache->lock);
  if (cache->table != table) return make();
  if (cache->scaled == nullptr || cache->scale.mantissa() != scale.mantissa() ||
      cache->scale.exponent() != scale.exponent()) {
    cache->scaled = make();
    cache->scale = scale;
  }
  return std::static_pointer_cast<const BlaTable<double>>(cache->scaled);
}

unsigned thread_count(const EscapeParams& params) { return params.threads != 0 ? params.threads : hardware_threads(); }

// The CPU the calling thread runs on, or -1 where that is not known.
int current_cpu() {
#if defined(__linux__)
  return sched_getcpu();
#else
  return -1;
#endif
}

// Keeps the calling thread off one CPU (where it may run on another) until
// release(), which gives it back the CPUs it had. The table's thread
// sleeps between the orbit's blocks, and the 2-core VM's scheduler often
// woke such a thread on the busy CPU rather than the idle one (a test
// thread beside a busy one: there at 20-22 of 21-22 futex wake-ups, at
// 0-101 of 76-101 timer wake-ups, per run), where it took the orbit's
// turns: idle, 4e533's orbit ran 10 ms longer beside its table than
// beside a thread that never slept.
class OffCpu {
 public:
  explicit OffCpu(int cpu) {
#if defined(__linux__)
    CPU_ZERO(&own_);
    if (cpu < 0 || cpu >= CPU_SETSIZE || sched_getaffinity(0, sizeof own_, &own_) != 0) return;
    cpu_set_t others = own_;
    CPU_CLR(cpu, &others);
    confined_ = CPU_COUNT(&others) > 0 && sched_setaffinity(0, sizeof others, &others) == 0;
#else
    (void)cpu;
#endif
  }
  void release() {
#if defined(__linux__)
    if (confined_) sched_setaffinity(0, sizeof own_, &own_);
#endif
    confined_ = false;
  }

 private:
#if defined(__linux__)
  cpu_set_t own_;
#endif
  bool confined_ = false;
};

// The BLA table of one view built on a thread of its own while the orbit
// is computed, as soon as the orbit's values or the level below's entries
// they merge exist. The table's layout depends on the orbit's length,
// unknown until it ends, so the entries are made in the layout of the
// longest orbit (the view's iterations), in storage the table then keeps:
// at every index a table of a shorter orbit has a prefix of those levels,
// so once the orbit ends, finish() moves the entries made down to their
// places (never above where they were, so in place), makes the rest there
// on every thread, and the table keeps that storage. Gathering separate
// levels into a new table touched twice the table's fresh memory (a first
// view's page faults) and copied it once. The entries are build_bla's merges
// of the same values, made in another order, so the table is the same bit
// for bit.
template <class T>
class TableAlongside {
 public:
  TableAlongside(const EscapeParams& params, const Reference& ref, const T& dc_max)
      : params_(params), ref_(ref), dc_max_(dc_max), orbit_cpu_(current_cpu()), thread_([this] { follow(); }) {}
  TableAlongside(const TableAlongside&) = delete;
  TableAlongside& operator=(const TableAlongside&) = delete;
  ~TableAlongside() { stop(); }
  OrbitProgress& progress() { return progress_; }
  // Once the orbit is complete: its table.
  std::shared_ptr<const BlaTable<T>> finish(unsigned threads) {
    stop();
    const std::size_t n = ref_.length;
    if (n >= 2) move_down_for(n);
    BlaBuilder<T> builder(params_, ref_, n, dc_max_, std::move(entries_));
    builder.fill(threads, done_);
    return std::make_shared<const BlaTable<T>>(builder.take());
  }

 private:
  static constexpr std::size_t follow_chunk = 1024;  // entries between looks at whether the orbit has ended
  void stop() {
    progress_.end();
    if (thread_.joinable()) thread_.join();
  }
  // Level k's entry j in the longest orbit's layout.
  BlaEntry<T>& at(std::size_t k, std::size_t j) { return entries_[longest_first_[j * bla_spacing(k)] + k]; }
  // Moves the entries made to their places in the layout of an orbit of
  // length n: in order of their start m, each to at most where it was, and
  // below every place of the entries after it, so each is read before
  // anything is written over it.
  void move_down_for(std::size_t n) {
    const std::size_t levels = bla_level_sizes(n).size();
    std::size_t place = 0;
    for (std::size_t m = 0; m <= n; ++m) {
      const std::size_t count = bla_levels_at(m, n, levels);
      for (std::size_t k = 0; k < count; ++k)
        if (m / bla_spacing(k) < done_[k]) entries_[place + k] = entries_[longest_first_[m] + k];
      place += count;
    }
  }
  void follow() {
    OffCpu off_orbits_cpu(orbit_cpu_);
    int late = 0;
    // Room for the longest orbit: every level of one of the view's
    // iterations, its pages touched only as the entries come.
    const std::size_t longest = params_.max_iterations;
    most_ = bla_level_sizes(longest);
    longest_first_.resize(longest + 1);
    std::size_t total = 0;
    for (std::size_t m = 0; m <= longest; ++m) {
      longest_first_[m] = static_cast<std::uint32_t>(total);
      total += bla_levels_at(m, longest, most_.size());
    }
    entries_.resize(total);
    done_.assign(most_.size(), 0);
    std::uint64_t seen = 0;
    for (;;) {
      seen = progress_.wait_past(seen, late);
      // Looks that come late find the other CPUs busy (a loaded machine):
      // kept off the orbit's, the table fell behind it (up to most of its
      // entries left for after the orbit, measured under load), so it may
      // run anywhere from then on.
      if (late >= 2) off_orbits_cpu.release();
      if ((seen & OrbitProgress::ended_bit) != 0 || !catch_up(static_cast<std::size_t>(seen))) return;
    }
  }
  // Makes every entry the first `stored` orbit values allow, a chunk at a
  // time; false once the orbit has ended (finish() takes over).
  bool catch_up(std::size_t stored) {
    for (std::size_t k = 0; k < most_.size(); ++k) {
      const std::size_t ready = std::min(most_[k], bla_entries_ready(k, k == 0 ? stored : done_[k - 1]));
      while (done_[k] < ready) {
        const std::size_t to = std::min(ready, done_[k] + follow_chunk);
        make_entries(params_, ref_, dc_max_, k, done_[k], to,
                     [this](std::size_t level, std::size_t j) -> BlaEntry<T>& { return at(level, j); });
        done_[k] = to;
        if (progress_.ended()) return false;
      }
    }
    return true;
  }
  const EscapeParams& params_;
  const Reference& ref_;
  T dc_max_;
  int orbit_cpu_;  // where the orbit's thread was when the table began (-1: unknown)
  OrbitProgress progress_;
  // The follower's until joined:
  std::vector<std::size_t> most_;               // the longest orbit's entries per level
  LargeTable<std::uint32_t> longest_first_;     // where the longest orbit's entries starting at m begin
  LargeTable<BlaEntry<T>> entries_;             // the table's storage, in the longest orbit's layout until finish()
  std::vector<std::size_t> done_;               // entries made, per level
  std::thread thread_;                          // last: it starts once the others exist
};

// Past this many iterations the table is not built alongside: room for
// each level of the longest orbit is set aside first (about 100 bytes an
// iteration, touched only as the entries come). Below the least, the orbit
// and its table take a few ms and a thread started for them could wait
// longer than that for a core.
constexpr std::uint32_t max_iterations_alongside = std::uint32_t{1} << 22;
constexpr std::uint32_t min_iterations_alongside = std::uint32_t{1} << 14;

// Whether a render of `table_params` has its table built alongside an orbit of its iterations.
bool table_alongside_applies(const EscapeParams& table_params) {
  return table_params.use_bla && table_params.max_iterations <= max_iterations_alongside &&
         table_params.max_iterations >= min_iterations_alongside && thread_count(table_params) >= 2;
}

// The orbit, with the table of `table_params` alongside, kept in `cache`.
// With a feed (the restart series), it is closed as soon as the orbit ends,
// so that its reader does not wait for the rest of the table.
template <class T>
Status orbit_with_table(const EscapeParams& params, const ViewGeometry& geometry, bool extended, bool wide,
                        const EscapeParams& table_params, const T& dc_max, const FloatExp& cache_dc_max,
                        const RenderControl& control, Reference& ref, BlaCache& cache, OrbitFeed* feed = nullptr,
                        OrbitTimes* times = nullptr) {
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = thread_cpu_seconds();
  TableAlongside<T> alongside(table_params, ref, dc_max);
  const Status orbit = compute_reference(params, geometry, extended, wide, control, ref, feed, &alongside.progress());
  if (feed != nullptr) feed->close();
  GLINT_TRY(orbit);
  const auto orbit_end = std::chrono::steady_clock::now();
  if (times != nullptr) {
    times->orbit_seconds = std::chrono::duration<double>(orbit_end - start).count();
    times->orbit_cpu_seconds = thread_cpu_seconds() - cpu_start;
  }
  const auto table = alongside.finish(thread_count(table_params));
  if (times != nullptr)
    times->table_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - orbit_end).count();
  const std::lock_guard guard(cache.lock);
  cache.table = table;
  cache.extended = std::is_same_v<T, FloatExp>;
  cache.dc_max = cache_dc_max;
  cache.serves_narrower = false;
  cache.scaled = nullptr;
  return {};
}

}  // namespace

void set_scalar_merges(bool scalar) { scalar_merges.store(scalar, std::memory_order_relaxed); }

double thread_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) * 1e-9;
}

Status compute_reference_with_table(const EscapeParams& params, const ViewGeometry& geometry, bool extended, bool wide,
                                    const EscapeParams& table_params, const RenderControl& control, Reference& ref,
                                    BlaCache& cache, OrbitTimes* times) {
  auto alone = [&]() -> Status {
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = thread_cpu_seconds();
    GLINT_TRY(compute_reference(params, geometry, extended, wide, control, ref, nullptr));
    if (times != nullptr) {
      times->orbit_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      times->orbit_cpu_seconds = thread_cpu_seconds() - cpu_start;
    }
    return {};
  };
  if (table_params.max_iterations != params.max_iterations || !table_alongside_applies(table_params)) return alone();
  auto table_geometry = decode_view(table_params);
  if (!table_geometry || renders_directly(*table_geometry)) return alone();
  const bool table_extended = renders_extended(*table_geometry);
  if (table_extended && !extended) return alone();
  const FloatExp dc_max = start_radius(table_params, *table_geometry);
  if (table_extended)
    return orbit_with_table<FloatExp>(params, geometry, extended, wide, table_params, dc_max, dc_max, control, ref,
                                      cache, nullptr, times);
  return orbit_with_table<double>(params, geometry, extended, wide, table_params, dc_max.to_double(), dc_max, control,
                                  ref, cache, nullptr, times);
}

bool same_bla_table(const BlaCache& a, const BlaCache& b) {
  if (a.table == nullptr || b.table == nullptr || a.extended != b.extended ||
      a.dc_max.mantissa() != b.dc_max.mantissa() || a.dc_max.exponent() != b.dc_max.exponent())
    return false;
  auto same = [](const auto& x, const auto& y) {
    using Entry = typename std::remove_reference_t<decltype(x.entries)>::value_type;
    static_assert(sizeof(Entry) % sizeof(double) == 0 && alignof(Entry) == alignof(double),
                  "entries are doubles and 64-bit exponents, without padding");
    return x.first.size() == y.first.size() && x.entries.size() == y.entries.size() &&
           std::equal(x.first.begin(), x.first.end(), y.first.begin()) &&
           (x.entries.empty() ||
            std::memcmp(x.entries.data(), y.entries.data(), x.entries.size() * sizeof(Entry)) == 0);
  };
  if (a.extended)
    return same(*std::static_pointer_cast<const BlaTable<FloatExp>>(a.table),
                *std::static_pointer_cast<const BlaTable<FloatExp>>(b.table));
  return same(*std::static_pointer_cast<const BlaTable<double>>(a.table),
              *std::static_pointer_cast<const BlaTable<double>>(b.table));
}

std::uint64_t bla_table_hash(const BlaCache& cache) {
  if (cache.table == nullptr) return 0;
  std::uint64_t hash = 0xcbf29ce484222325u;
  auto add = [&hash](const void* data, std::size_t bytes) {
    for (std::size_t i = 0; i < bytes; ++i) hash = (hash ^ static_cast<const unsigned char*>(data)[i]) * 0x100000001b3u;
  };
  auto add_table = [&](const auto& table) {
    add(table.first.data(), table.first.size() * sizeof(table.first[0]));
    add(table.entries.data(), table.entries.size() * sizeof(table.entries[0]));
  };
  if (cache.extended)
    add_table(*std::static_pointer_cast<const BlaTable<FloatExp>>(cache.table));
  else
    add_table(*std::static_pointer_cast<const BlaTable<double>>(cache.table));
  return hash;
}

bool wide_reference_wanted(const EscapeParams& params) {
  const std::uint64_t render_iterations =
      std::uint64_t(params.width) * std::uint64_t(params.height) * std::uint64_t{params.max_iterations};
  return params.wide_precision == WidePrecision::sensitive_pixels ||
         (params.wide_precision == WidePrecision::automatic && params.max_iterations >= wide_precision_iterations &&
          render_iterations <= wide_render_budget);
}

Status render_perturbation(const EscapeParams& params, const ViewGeometry& geometry, bool extended, EscapeField& field,
                           const RenderControl& control, const Reference* given, BlaCache* cache) {
  const bool automatic = params.wide_precision == WidePrecision::automatic;
  bool wide = wide_reference_wanted(params);
  const FloatExp dc_max = start_radius(params, geometry);
  const bool vector_possible = params.vector_perturbation && params.power == 2 && !params.distance;
  // Where the vectorised kernel will take the restart series, with a
  // thread to spare, they follow the orbit as it is computed.
  const bool series_possible = given == nullptr && !extended && !wide && vector_possible && params.use_bla &&
                               params.restart_series && thread_count(params) >= 2;
  std::unique_ptr<SeriesAlongside> series;
  // And where the table is built after the orbit, the thread then
  // prepares its storage.
  const bool table_alongside = table_alongside_applies(params) && (!series_possible || thread_count(params) >= 3);
  if (series_possible) {
    LargeTable<BlaEntry<double>> table_room;
    if (!table_alongside && cache == nullptr && params.max_iterations <= max_iterations_alongside)
      table_room.resize(bla_entry_count(params.max_iterations));
    series = std::make_unique<SeriesAlongside>(params, dc_max.to_double(), std::move(table_room));
  }
  Reference computed;
  BlaCache own_cache;  // where the caller keeps no table: the one built alongside the orbit, for bla_for to find
  if (given == nullptr) {
    OrbitFeed* feed = series != nullptr ? &series->feed() : nullptr;
    Status orbit;
    // The table takes the thread the restart series leave, if any: with
    // both on the one spare core, their work is no less (and was measured
    // so when the table's levels were still gathered into a second copy).
    if (table_alongside) {
      if (cache == nullptr) cache = &own_cache;
      orbit = extended ? orbit_with_table<FloatExp>(params, geometry, true, wide, params, dc_max, dc_max, control,
                                                    computed, *cache, feed)
                       : orbit_with_table<double>(params, geometry, false, wide, params, dc_max.to_double(), dc_max,
                                                  control, computed, *cache, feed);
    } else {
      orbit = compute_reference(params, geometry, extended, wide, control, computed, feed);
    }
    if (series != nullptr) series->orbit_done();
    GLINT_TRY(orbit);
  }
  const Reference& ref = given != nullptr ? *given : computed;
  field.stats.reference_length = ref.length;
  field.stats.reference_precision_bits = geometry.precision_bits;
  field.stats.method = extended ? Method::perturbation_extended : Method::perturbation_double;
  // The wide pass: the scalar loops, which carry dz/dc for the distance
  // estimates, then the sensitive pixels again.
  std::vector<std::vector<std::size_t>> sensitive;
  if (extended) {
    const auto table = params.use_bla ? bla_for<FloatExp>(params, ref, dc_max, cache)
                                      : std::make_shared<const BlaTable<FloatExp>>();
    const BlaTable<FloatExp>& bla = *table;
    if (wide && automatic) wide = wide_pass_affordable(params, geometry, ref, bla, true);
    if (wide) {
      GLINT_TRY(render_tiles(params, geometry, ref, bla, true, field, control, &sensitive));
      return rerender_wide(params, geometry, ref, sensitive, field, control);
    }
    if (!vector_possible || !params.use_bla) return render_tiles(params, geometry, ref, bla, true, field, control);
    const auto scaled = scaled_bla_for(table, geometry.scale, cache);
    return render_tiles_vector(params, geometry, ref, scaled.get(), &bla, field, control);
  }
  const auto table = params.use_bla ? bla_for<double>(params, ref, dc_max, cache,
                                                      series != nullptr ? series->take_table_room()
                                                                        : LargeTable<BlaEntry<double>>{})
                                    : std::make_shared<const BlaTable<double>>();
  const BlaTable<double>& bla = *table;
  if (wide && automatic) wide = wide_pass_affordable(params, geometry, ref, bla, false);
  if (wide) {
    GLINT_TRY(render_tiles(params, geometry, ref, bla, false, field, control, &sensitive));
    return rerender_wide(params, geometry, ref, sensitive, field, control);
  }
  if (!vector_possible) return render_tiles(params, geometry, ref, bla, false, field, control);
  const bool bla_helps = params.use_bla && sampled_bla_share(params, geometry, ref, bla) >= 0.5;
  return render_tiles_vector(params, geometry, ref, bla_helps ? &bla : nullptr, nullptr, field, control,
                             series != nullptr ? &series->finish() : nullptr);
}

}  // namespace glint::escape::detail
