// The double-precision escape-time kernel for z <- z^2 + c, vectorised with
// Highway and compiled once per instruction set (foreach_target), dispatched
// at run time to the best one the CPU has (AVX-512 on the reference machine).
//
// Lanes are refilled: each lane of a vector holds its own pixel, and when one
// escapes (or reaches the maximum) the next pixel of the batch takes its
// place, so no lane idles while a neighbour iterates for a long time. Four
// independent vectors are iterated together to hide the multiply latency.

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "escape_simd.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "escape_internal.h"

HWY_BEFORE_NAMESPACE();
namespace glint::escape::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Returns v unchanged, but hides it from the optimiser so that a product is
// rounded before it is added: GCC would otherwise contract a*b + c into a
// fused multiply-add where the target has one, and the counts would no
// longer match the plain double loop bit for bit.
template <class V>
HWY_INLINE V Rounded(V v) {
#if HWY_ARCH_X86
  asm("" : "+v"(v.raw));
#endif
  return v;
}

// Cycle checks compare z with a saved orbit point every check_interval
// steps; the saved point moves at checks 1, 2, 4, 8, ... and every 256th.
constexpr std::uint64_t check_interval = 64;

std::uint64_t EscapeQuadraticBatch(const double* HWY_RESTRICT z0r, const double* HWY_RESTRICT z0i,
                                   const double* HWY_RESTRICT cr, const double* HWY_RESTRICT ci, std::size_t count,
                                   std::uint32_t max_iterations, bool cycle_check, std::uint32_t* HWY_RESTRICT counts,
                                   double* HWY_RESTRICT zr, double* HWY_RESTRICT zi) {
  using D = hn::ScalableTag<double>;
  const D d;
  const std::size_t lanes = hn::Lanes(d);
  constexpr int streams = 4;
  constexpr std::size_t max_lanes = HWY_MAX_BYTES / sizeof(double);
  const double idle_count = -std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();

  // Lane state, spilled to memory only when a lane finishes.
  HWY_ALIGN double x[streams][max_lanes], y[streams][max_lanes], cx[streams][max_lanes], cy[streams][max_lanes],
      n[streams][max_lanes], sx[streams][max_lanes], sy[streams][max_lanes], escaped_flag[streams][max_lanes],
      done_flag[streams][max_lanes];
  std::int64_t pixel[streams][max_lanes];
  std::size_t next = 0;
  std::size_t active = 0;
  std::uint64_t iterations = 0;

  auto load_lane = [&](int s, std::size_t lane) {
    if (next < count) {
      x[s][lane] = z0r[next];
      y[s][lane] = z0i[next];
      cx[s][lane] = cr[next];
      cy[s][lane] = ci[next];
      n[s][lane] = 0;
      pixel[s][lane] = static_cast<std::int64_t>(next);
      ++next;
      ++active;
    } else {  // idle: NaN compares false, so an idle lane never escapes, ends or cycles
      x[s][lane] = y[s][lane] = cx[s][lane] = cy[s][lane] = nan;
      n[s][lane] = idle_count;
      pixel[s][lane] = -1;
    }
    sx[s][lane] = sy[s][lane] = nan;  // never equal: no cycle until a point is saved
  };
  for (int s = 0; s < streams; ++s)
    for (std::size_t lane = 0; lane < lanes; ++lane) load_lane(s, lane);

  const auto four = hn::Set(d, 4.0);
  const auto one = hn::Set(d, 1.0);
  const auto max_v = hn::Set(d, static_cast<double>(max_iterations));
  hn::Vec<D> vx[streams], vy[streams], vcx[streams], vcy[streams], vn[streams], vsx[streams], vsy[streams];
  auto load_all = [&]() {
    for (int s = 0; s < streams; ++s) {
      vx[s] = hn::Load(d, x[s]);
      vy[s] = hn::Load(d, y[s]);
      vcx[s] = hn::Load(d, cx[s]);
      vcy[s] = hn::Load(d, cy[s]);
      vn[s] = hn::Load(d, n[s]);
      vsx[s] = hn::Load(d, sx[s]);
      vsy[s] = hn::Load(d, sy[s]);
    }
  };
  auto store_all = [&]() {
    for (int s = 0; s < streams; ++s) {
      hn::Store(vx[s], d, x[s]);
      hn::Store(vy[s], d, y[s]);
      hn::Store(vcx[s], d, cx[s]);
      hn::Store(vcy[s], d, cy[s]);
      hn::Store(vn[s], d, n[s]);
      hn::Store(vsx[s], d, sx[s]);
      hn::Store(vsy[s], d, sy[s]);
    }
  };
  // Finishes every lane the vector tests flagged (escaped, at the maximum or
  // cycled) and gives its place to the next pixel. The flags come from the
  // vector compares, not recomputed here, so the two can never disagree.
  auto retire = [&]() {
    store_all();
    for (int s = 0; s < streams; ++s) {
      for (std::size_t lane = 0; lane < lanes; ++lane) {
        if (pixel[s][lane] < 0 || done_flag[s][lane] == 0.0) continue;
        const auto i = static_cast<std::size_t>(pixel[s][lane]);
        const auto steps = static_cast<std::uint32_t>(n[s][lane]);
        counts[i] = escaped_flag[s][lane] != 0.0 ? steps : never_escaped;
        zr[i] = x[s][lane];
        zi[i] = y[s][lane];
        iterations += steps;
        --active;
        load_lane(s, lane);
      }
    }
    load_all();
  };

  load_all();
  std::uint64_t step = 0;
  while (active > 0) {
    hn::Vec<D> x2[streams], y2[streams];
    hn::Mask<D> escaped[streams], done[streams];
    const bool check_now = cycle_check && step % check_interval == 0;
    for (int s = 0; s < streams; ++s) {
      x2[s] = Rounded(hn::Mul(vx[s], vx[s]));
      y2[s] = Rounded(hn::Mul(vy[s], vy[s]));
      escaped[s] = hn::Gt(hn::Add(x2[s], y2[s]), four);
      done[s] = hn::Or(escaped[s], hn::Ge(vn[s], max_v));
      if (check_now) done[s] = hn::Or(done[s], hn::And(hn::Eq(vx[s], vsx[s]), hn::Eq(vy[s], vsy[s])));
    }
    auto any_done = done[0];
    for (int s = 1; s < streams; ++s) any_done = hn::Or(any_done, done[s]);
    if (!hn::AllFalse(d, any_done)) {
      for (int s = 0; s < streams; ++s) {
        hn::Store(hn::IfThenElseZero(escaped[s], one), d, escaped_flag[s]);
        hn::Store(hn::IfThenElseZero(done[s], one), d, done_flag[s]);
      }
      retire();
      continue;  // the new lanes' z_0 must be checked before stepping
    }
    if (check_now) {
      const std::uint64_t check = step / check_interval;
      if ((check & (check - 1)) == 0 || check % 256 == 0) {
        for (int s = 0; s < streams; ++s) {
          vsx[s] = vx[s];
          vsy[s] = vy[s];
        }
      }
    }
    for (int s = 0; s < streams; ++s) {
      const auto xy2 = Rounded(hn::Mul(hn::Add(vx[s], vx[s]), vy[s]));
      vx[s] = hn::Add(hn::Sub(x2[s], y2[s]), vcx[s]);
      vy[s] = hn::Add(xy2, vcy[s]);
      vn[s] = hn::Add(vn[s], one);
    }
    ++step;
  }
  return iterations;
}

const char* KernelTarget() { return hwy::TargetName(HWY_TARGET); }

}  // namespace HWY_NAMESPACE
}  // namespace glint::escape::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace glint::escape::detail {

HWY_EXPORT(EscapeQuadraticBatch);
HWY_EXPORT(KernelTarget);

std::uint64_t escape_quadratic_batch(const double* z0r, const double* z0i, const double* cr, const double* ci,
                                     std::size_t count, std::uint32_t max_iterations, bool cycle_check,
                                     std::uint32_t* counts, double* zr, double* zi) {
  return HWY_DYNAMIC_DISPATCH(EscapeQuadraticBatch)(z0r, z0i, cr, ci, count, max_iterations, cycle_check, counts, zr,
                                                    zi);
}

const char* escape_kernel_target() { return HWY_DYNAMIC_DISPATCH(KernelTarget)(); }

}  // namespace glint::escape::detail
#endif
