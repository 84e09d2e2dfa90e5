// The cubic radius of a BLA merge (perturbation.cpp) found by bisection for
// a block of merges at once, one merge a lane, with Highway (runtime
// dispatch). Each lane does the scalar formula's operations in its order,
// with nothing fused (this file is compiled with -ffp-contract=off) and
// square roots correctly rounded on every target, so every radius is the
// one a loop of scalar bisections finds, bit for bit; the bisection's
// dozen dependent square roots a merge were most of a double table's time.

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "bla_radius_simd.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

#include <cstddef>

#include "bla_radius.h"

HWY_BEFORE_NAMESPACE();
namespace glint::escape::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// The test of bla_radius.h at t for the lanes from i, operation for
// operation.
template <class D>
HWY_INLINE hn::Mask<D> Valid(D d, const CubicRadiusInputs& in, std::size_t i, hn::Vec<D> t) {
  const auto ax = hn::LoadU(d, in.ax + i), cx = hn::LoadU(d, in.cx + i), ex = hn::LoadU(d, in.ex + i);
  const auto bdc = hn::LoadU(d, in.bdc + i), y_radius = hn::LoadU(d, in.y_radius + i);
  const auto c = hn::LoadU(d, in.c + i), e = hn::LoadU(d, in.e + i), half_a = hn::LoadU(d, in.half_a + i);
  const auto cy = hn::LoadU(d, in.cy + i), ey = hn::LoadU(d, in.ey + i);
  const auto budget_dz = hn::LoadU(d, in.budget_dz + i), budget_dc = hn::LoadU(d, in.budget_dc + i);
  const auto two = hn::Set(d, 2.0);
  const auto t2 = hn::Mul(t, t), t3 = hn::Mul(t2, t);
  const auto v = hn::Mul(ax, t);
  const auto w = hn::Add(hn::Add(bdc, hn::Mul(cx, t2)), hn::Mul(ex, t3));
  const auto u = hn::Add(v, w);
  const auto within = hn::And(hn::Le(u, y_radius), hn::Le(hn::Add(hn::Mul(c, t2), hn::Mul(e, t3)), hn::Mul(half_a, t)));
  const auto dropped =
      hn::Add(hn::Mul(cy, hn::Add(hn::Mul(hn::Mul(two, v), hn::Add(bdc, hn::Mul(ex, t3))), hn::Mul(w, w))),
              hn::Mul(hn::Mul(ey, w), hn::Add(hn::Add(hn::Mul(u, u), hn::Mul(u, v)), hn::Mul(v, v))));
  return hn::And(within, hn::Le(dropped, hn::Add(hn::Mul(budget_dz, t), budget_dc)));
}

// Each bisection step runs over every merge before the next step: a
// merge's steps depend on each other (a square root and the test's chain of
// products each), so a merge at a time left the cores waiting on them.
void CubicRadii(CubicRadiusInputs& in, std::size_t count) {
  using D = hn::ScalableTag<double>;
  const D d;
  const std::size_t lanes = hn::Lanes(d);
  const auto zero = hn::Zero(d), below = hn::Set(d, 0x1p-64);
  HWY_ALIGN double low[CubicRadiusInputs::capacity];
  double* high = in.radius;
  for (std::size_t i = 0; i < count; i += lanes) {
    const auto top = hn::LoadU(d, in.top + i);
    hn::Store(hn::Mul(top, below), d, low + i);
    hn::StoreU(top, d, high + i);
  }
  for (int step = 0; step < cubic_bisection_steps; ++step) {
    for (std::size_t i = 0; i < count; i += lanes) {
      const auto l = hn::Load(d, low + i), h = hn::LoadU(d, high + i);
      const auto middle = hn::Sqrt(hn::Mul(l, h));
      const auto keep = Valid(d, in, i, middle);
      hn::Store(hn::IfThenElse(keep, middle, l), d, low + i);
      hn::StoreU(hn::IfThenElse(keep, h, middle), d, high + i);
    }
  }
  for (std::size_t i = 0; i < count; i += lanes) {
    const auto top = hn::LoadU(d, in.top + i);
    const auto starts = hn::And(hn::Gt(top, zero), Valid(d, in, i, zero));
    const auto whole = Valid(d, in, i, top);
    const auto bisected = Valid(d, in, i, hn::Mul(top, below));
    const auto radius =
        hn::IfThenElseZero(starts, hn::IfThenElse(whole, top, hn::IfThenElseZero(bisected, hn::Load(d, low + i))));
    hn::StoreU(radius, d, in.radius + i);
  }
}

}  // namespace HWY_NAMESPACE
}  // namespace glint::escape::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace glint::escape::detail {

HWY_EXPORT(CubicRadii);

void cubic_radii(CubicRadiusInputs& inputs, std::size_t count) { HWY_DYNAMIC_DISPATCH(CubicRadii)(inputs, count); }

}  // namespace glint::escape::detail
#endif
