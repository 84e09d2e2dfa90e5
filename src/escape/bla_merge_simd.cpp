// BLA merges in FloatExp, one merge a lane, with Highway (runtime dispatch;
// bla_merge.h). Each FloatExp operation is spelt out as extended_float.h
// does it: the product, quotient, sum or square root of the mantissas,
// correctly rounded on every target (this file is compiled with
// -ffp-contract=off), then the exponent bits read back into the exponent;
// a sum first scales the smaller addend by an exact power of two. The
// mantissas of the values merged are zero or in [1, 2) in magnitude, so no
// result is subnormal and the normalisation needs no slow path. Cube roots are taken
// lane by lane with FloatExp::cbrt.

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "bla_merge_simd.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

#include <cmath>
#include <cstddef>
#include <cstdint>

#include <glint/escape/extended_float.h>

#include "bla_merge.h"

HWY_BEFORE_NAMESPACE();
namespace glint::escape::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using D = hn::ScalableTag<double>;
using DI = hn::RebindToSigned<D>;
using VD = hn::Vec<D>;
using VI = hn::Vec<DI>;
using MD = hn::Mask<D>;

// FloatExp values, one a lane.
struct Fx {
  VD m;
  VI e;
};

struct Cx {
  Fx re, im;
};

HWY_INLINE Fx Normalized(VD x, VI exponent) {
  const D d;
  const DI di;
  const VI bits = hn::BitCast(di, x);
  const VI biased = hn::And(hn::ShiftRight<52>(bits), hn::Set(di, 0x7ff));
  const VI mantissa =
      hn::Or(hn::And(bits, hn::Set(di, ~(std::int64_t{0x7ff} << 52))), hn::Set(di, std::int64_t{1023} << 52));
  const auto zero = hn::Eq(biased, hn::Zero(di));
  return {hn::IfThenZeroElse(hn::RebindMask(d, zero), hn::BitCast(d, mantissa)),
          hn::IfThenElse(zero, hn::Set(di, FloatExp::zero_exponent),
                         hn::Add(exponent, hn::Sub(biased, hn::Set(di, 1023))))};
}

HWY_INLINE Fx Constant(const FloatExp& x) {
  const D d;
  const DI di;
  return {hn::Set(d, x.mantissa()), hn::Set(di, x.exponent())};
}

HWY_INLINE Fx Load(const FloatExpLanes& lanes, std::size_t i) {
  const D d;
  const DI di;
  return {hn::LoadU(d, lanes.m + i), hn::LoadU(di, lanes.e + i)};
}

HWY_INLINE Cx Load(const ComplexExpLanes& lanes, std::size_t i) { return {Load(lanes.re, i), Load(lanes.im, i)}; }

HWY_INLINE void Store(const Fx& x, FloatExpLanes& lanes, std::size_t i) {
  const D d;
  const DI di;
  hn::StoreU(x.m, d, lanes.m + i);
  hn::StoreU(x.e, di, lanes.e + i);
}

HWY_INLINE void Store(const Cx& x, ComplexExpLanes& lanes, std::size_t i) {
  Store(x.re, lanes.re, i);
  Store(x.im, lanes.im, i);
}

HWY_INLINE Fx Select(MD mask, const Fx& yes, const Fx& no) {
  const DI di;
  return {hn::IfThenElse(mask, yes.m, no.m), hn::IfThenElse(hn::RebindMask(di, mask), yes.e, no.e)};
}

HWY_INLINE Fx Mul(const Fx& a, const Fx& b) { return Normalized(hn::Mul(a.m, b.m), hn::Add(a.e, b.e)); }
HWY_INLINE Fx Div(const Fx& a, const Fx& b) { return Normalized(hn::Div(a.m, b.m), hn::Sub(a.e, b.e)); }
HWY_INLINE Fx Neg(const Fx& a) { return {hn::Neg(a.m), a.e}; }

// a + b: the addend of the smaller exponent (b where they are equal)
// scaled to the other's, or left out 65 binary places or more below it.
HWY_INLINE Fx Add(const Fx& a, const Fx& b) {
  const D d;
  const DI di;
  const auto swap = hn::Lt(a.e, b.e);
  const Fx big{hn::IfThenElse(hn::RebindMask(d, swap), b.m, a.m), hn::IfThenElse(swap, b.e, a.e)};
  const Fx small{hn::IfThenElse(hn::RebindMask(d, swap), a.m, b.m), hn::IfThenElse(swap, a.e, b.e)};
  const VI shift = hn::Sub(big.e, small.e);
  const auto far = hn::Gt(shift, hn::Set(di, 64));
  // 2^-shift from its bits, for shift <= 64 (the far lanes' value is unused).
  const VD scale = hn::BitCast(d, hn::ShiftLeft<52>(hn::Sub(hn::Set(di, 1023), hn::Min(shift, hn::Set(di, 64)))));
  return Select(hn::RebindMask(d, far), big, Normalized(hn::Add(big.m, hn::Mul(small.m, scale)), big.e));
}

HWY_INLINE Fx Sub(const Fx& a, const Fx& b) { return Add(a, Neg(b)); }

HWY_INLINE Fx Sqrt(const Fx& a) {
  const D d;
  const DI di;
  const auto odd = hn::RebindMask(d, hn::Ne(hn::And(a.e, hn::Set(di, 1)), hn::Zero(di)));
  const VD m = hn::IfThenElse(odd, hn::Mul(a.m, hn::Set(d, 2.0)), a.m);
  const VI e = hn::ShiftRight<1>(hn::Sub(a.e, hn::And(a.e, hn::Set(di, 1))));  // even: exact
  return Select(hn::Eq(a.m, hn::Zero(d)), a, Normalized(hn::Sqrt(m), e));
}

HWY_INLINE MD Choose(MD condition, MD yes, MD no) { return hn::Or(hn::And(condition, yes), hn::AndNot(condition, no)); }

// FloatExp's operator<: by sign, then (for zero) by mantissa, then by
// exponent, then by mantissa.
HWY_INLINE MD Less(const Fx& a, const Fx& b) {
  const D d;
  const VD zero = hn::Zero(d);
  const MD a_negative = hn::Lt(a.m, zero), b_negative = hn::Lt(b.m, zero);
  const MD by_mantissa = hn::Lt(a.m, b.m);
  const MD exponents_differ = hn::RebindMask(d, hn::Ne(a.e, b.e));
  const MD by_exponent = Choose(a_negative, hn::RebindMask(d, hn::Gt(a.e, b.e)), hn::RebindMask(d, hn::Lt(a.e, b.e)));
  const MD either_zero = hn::Or(hn::Eq(a.m, zero), hn::Eq(b.m, zero));
  const MD same_sign = Choose(either_zero, by_mantissa, Choose(exponents_differ, by_exponent, by_mantissa));
  return Choose(hn::Xor(a_negative, b_negative), a_negative, same_sign);
}

HWY_INLINE Fx Min(const Fx& a, const Fx& b) { return Select(Less(b, a), b, a); }  // std::min
HWY_INLINE Fx Max(const Fx& a, const Fx& b) { return Select(Less(a, b), b, a); }  // std::max

HWY_INLINE Cx Mul(const Cx& a, const Cx& b) {
  return {Sub(Mul(a.re, b.re), Mul(a.im, b.im)), Add(Mul(a.re, b.im), Mul(a.im, b.re))};
}
HWY_INLINE Cx Add(const Cx& a, const Cx& b) { return {Add(a.re, b.re), Add(a.im, b.im)}; }
HWY_INLINE Fx Magnitude(const Cx& a) { return Sqrt(Add(Mul(a.re, a.re), Mul(a.im, a.im))); }

Fx Cbrt(const Fx& a) {
  const D d;
  const DI di;
  HWY_ALIGN double m[hn::MaxLanes(d)];
  HWY_ALIGN std::int64_t e[hn::MaxLanes(d)];
  hn::Store(a.m, d, m);
  hn::Store(a.e, di, e);
  for (std::size_t i = 0; i < hn::Lanes(d); ++i) {
    const FloatExp root = FloatExp::from_parts(m[i], e[i]).cbrt();
    m[i] = root.mantissa();
    e[i] = root.exponent();
  }
  return {hn::Load(d, m), hn::Load(di, e)};
}

void MergeExtended(ExtendedMerges& in, std::size_t count, const ExtendedMergeConstants& k) {
  const D d;
  const std::size_t lanes = hn::Lanes(d);
  const Fx zero = Constant(FloatExp(0.0)), two = Constant(FloatExp(2.0)), four = Constant(FloatExp(4.0));
  const Fx dc_max = Constant(k.dc_max), quarter_epsilon = Constant(k.quarter_epsilon),
           half_epsilon = Constant(k.half_epsilon);
  for (std::size_t i = 0; i < count; i += lanes) {
    const Cx xa = Load(in.x.a, i), xb = Load(in.x.b, i), xc = Load(in.x.c, i);
    const Cx ya = Load(in.y.a, i), yb = Load(in.y.b, i), yc = Load(in.y.c, i);
    const Fx x_radius = Load(in.x.radius, i), x_quadratic = Load(in.x.quadratic_radius, i);
    const Fx y_radius = Load(in.y.radius, i), y_quadratic = Load(in.y.quadratic_radius, i);
    // merge<FloatExp>, operation for operation.
    const Cx a = Mul(ya, xa);
    const Cx b = Add(Mul(ya, xb), yb);
    const Fx ax = Magnitude(xa), bx = Magnitude(xb);
    const Fx slack = Sub(y_radius, Mul(bx, dc_max));
    const MD ax_positive = Less(zero, ax);
    const Fx y_limit = Select(Less(zero, slack), Select(ax_positive, Div(slack, ax), x_radius), zero);
    const Fx radius = Min(x_radius, y_limit);
    const Cx c = Add(Mul(ya, xc), Mul(yc, Mul(xa, xa)));
    const Fx cx = Magnitude(xc), cy = Magnitude(yc), a_magnitude = Magnitude(a), b_magnitude = Magnitude(b);
    // quadratic_merge_radius, its early returns as masks.
    const Fx quadratic_slack = Sub(y_quadratic, Mul(bx, dc_max));
    const Fx reach = Add(ax, Sqrt(Add(Mul(ax, ax), Mul(Mul(four, cx), quadratic_slack))));
    Fx quadratic = Select(Less(zero, reach), Min(x_quadratic, Div(Mul(two, quadratic_slack), reach)), x_quadratic);
    const Fx before_cy = quadratic;
    const Fx quarter = Mul(quarter_epsilon, a_magnitude);
    const Fx two_cy = Mul(two, cy);
    const MD too_large = hn::Or(Less(quarter, Mul(Mul(Mul(two_cy, ax), bx), dc_max)),
                                Less(Mul(half_epsilon, b_magnitude), Mul(Mul(Mul(cy, bx), bx), dc_max)));
    const MD cx_positive = Less(zero, cx);
    quadratic = Select(hn::And(cx_positive, ax_positive), Min(quadratic, Sqrt(Div(quarter, Mul(Mul(two_cy, ax), cx)))),
                       quadratic);
    quadratic = Select(cx_positive, Min(quadratic, Cbrt(Div(quarter, Mul(Mul(cy, cx), cx)))), quadratic);
    const MD with_dc = hn::And(cx_positive, hn::And(Less(zero, bx), Less(zero, dc_max)));
    quadratic = Select(with_dc, Min(quadratic, Div(quarter, Mul(Mul(Mul(two_cy, bx), cx), dc_max))), quadratic);
    quadratic = Select(too_large, zero, quadratic);
    quadratic = Select(Less(zero, cy), quadratic, before_cy);
    quadratic = Select(Less(zero, quadratic_slack), quadratic, zero);
    const Fx largest = Max(radius, quadratic);
    Store(a, in.out.a, i);
    Store(b, in.out.b, i);
    Store(c, in.out.c, i);
    Store(radius, in.out.radius, i);
    Store(quadratic, in.out.quadratic_radius, i);
    Store(Mul(largest, largest), in.radius2, i);
  }
}

// single_step<FloatExp> for power 2, operation for operation: a = (2, 0)
// ((1, 0) Z), b = (1 or 0, 0), c = (1, 0), the radius the smaller of
// |Z| epsilon and the room, the quadratic radius the room.
void PlainStepsExtended(const ExtendedPlainSteps& steps, std::size_t count, bool mandelbrot,
                        const ExtendedMergeConstants& k, ExtendedMerges& out) {
  const D d;
  const std::size_t lanes = hn::Lanes(d);
  const Fx zero = Constant(FloatExp(0.0)), one = Constant(FloatExp(1.0)), two = Constant(FloatExp(2.0));
  const Fx b_re = mandelbrot ? one : zero;
  const Fx epsilon = Constant(k.epsilon);
  auto step = [&](const Cx& z, const double* room_lanes, std::size_t i, EntryLanes& entry) HWY_ATTR {
    const Cx power = Mul(Cx{one, zero}, z);
    Store(Mul(Cx{two, zero}, power), entry.a, i);
    Store(Cx{b_re, zero}, entry.b, i);
    Store(Cx{one, zero}, entry.c, i);
    const Fx room = Normalized(hn::LoadU(d, room_lanes + i), hn::Zero(DI()));
    Store(Min(Mul(Magnitude(z), epsilon), room), entry.radius, i);
    Store(room, entry.quadratic_radius, i);
  };
  for (std::size_t i = 0; i < count; i += lanes) {
    step(Load(steps.x_z, i), steps.x_room, i, out.x);
    step(Load(steps.y_z, i), steps.y_room, i, out.y);
  }
}

// Doubles, one a lane: the operations of merge<double> and
// defer_cubic_radius, the same IEEE operations in the same order.
struct Cd {
  VD re, im;
};

HWY_INLINE Cd Load(const ComplexLanes& lanes, std::size_t i) {
  const D d;
  return {hn::LoadU(d, lanes.re + i), hn::LoadU(d, lanes.im + i)};
}

HWY_INLINE void Store(const Cd& x, ComplexLanes& lanes, std::size_t i) {
  const D d;
  hn::StoreU(x.re, d, lanes.re + i);
  hn::StoreU(x.im, d, lanes.im + i);
}

HWY_INLINE Cd Mul(const Cd& a, const Cd& b) {
  return {hn::Sub(hn::Mul(a.re, b.re), hn::Mul(a.im, b.im)), hn::Add(hn::Mul(a.re, b.im), hn::Mul(a.im, b.re))};
}
HWY_INLINE Cd Add(const Cd& a, const Cd& b) { return {hn::Add(a.re, b.re), hn::Add(a.im, b.im)}; }
HWY_INLINE VD Magnitude(const Cd& a) { return hn::Sqrt(hn::Add(hn::Mul(a.re, a.re), hn::Mul(a.im, a.im))); }

// std::min and std::max: b where it is less (greater), else a.
HWY_INLINE VD MinOf(VD a, VD b) { return hn::IfThenElse(hn::Lt(b, a), b, a); }
HWY_INLINE VD MaxOf(VD a, VD b) { return hn::IfThenElse(hn::Lt(a, b), b, a); }

VD CbrtOf(VD a) {
  const D d;
  HWY_ALIGN double lanes[hn::MaxLanes(d)];
  hn::Store(a, d, lanes);
  for (std::size_t i = 0; i < hn::Lanes(d); ++i) lanes[i] = std::cbrt(lanes[i]);
  return hn::Load(d, lanes);
}

void MergeDoubles(DoubleMerges& in, std::size_t count, const DoubleMergeConstants& k) {
  const D d;
  const std::size_t lanes = hn::Lanes(d);
  const VD zero = hn::Zero(d), two = hn::Set(d, 2.0), four = hn::Set(d, 4.0);
  const VD dc_max = hn::Set(d, k.dc_max), epsilon = hn::Set(d, k.epsilon);
  const VD quarter_epsilon = hn::Set(d, k.epsilon / 4.0), half_epsilon = hn::Set(d, k.epsilon / 2.0);
  const VD nonlinear_share = hn::Set(d, k.nonlinear_share);
  const Cd complex_two{two, zero};
  CubicRadiusInputs& cubic = in.cubic;
  for (std::size_t i = 0; i < count; i += lanes) {
    const Cd xa = Load(in.x.a, i), xb = Load(in.x.b, i), xc = Load(in.x.c, i), xe = Load(in.x.e, i);
    const Cd ya = Load(in.y.a, i), yb = Load(in.y.b, i), yc = Load(in.y.c, i), ye = Load(in.y.e, i);
    const VD x_radius = hn::LoadU(d, in.x.radius + i), x_quadratic = hn::LoadU(d, in.x.quadratic_radius + i);
    const VD y_radius = hn::LoadU(d, in.y.radius + i), y_quadratic = hn::LoadU(d, in.y.quadratic_radius + i);
    // merge<double>, operation for operation.
    const Cd a = Mul(ya, xa);
    const Cd b = Add(Mul(ya, xb), yb);
    const VD ax = Magnitude(xa), bx = Magnitude(xb);
    const VD bdc = hn::Mul(bx, dc_max);
    const VD slack = hn::Sub(y_radius, bdc);
    const MD ax_positive = hn::Lt(zero, ax);
    const VD y_limit =
        hn::IfThenElseZero(hn::Lt(zero, slack), hn::IfThenElse(ax_positive, hn::Div(slack, ax), x_radius));
    const VD radius = MinOf(x_radius, y_limit);
    const Cd xa2 = Mul(xa, xa);
    const Cd c = Add(Mul(ya, xc), Mul(yc, xa2));
    const VD cx = Magnitude(xc), cy = Magnitude(yc), a_magnitude = Magnitude(a), b_magnitude = Magnitude(b);
    // quadratic_merge_radius, its early returns as masks.
    const VD quadratic_slack = hn::Sub(y_quadratic, bdc);
    const VD reach = hn::Add(ax, hn::Sqrt(hn::Add(hn::Mul(ax, ax), hn::Mul(hn::Mul(four, cx), quadratic_slack))));
    VD quadratic = hn::IfThenElse(hn::Lt(zero, reach),
                                  MinOf(x_quadratic, hn::Div(hn::Mul(two, quadratic_slack), reach)), x_quadratic);
    const VD before_cy = quadratic;
    const VD quarter = hn::Mul(quarter_epsilon, a_magnitude);
    const VD two_cy = hn::Mul(two, cy);
    const MD too_large =
        hn::Or(hn::Lt(quarter, hn::Mul(hn::Mul(hn::Mul(two_cy, ax), bx), dc_max)),
               hn::Lt(hn::Mul(half_epsilon, b_magnitude), hn::Mul(hn::Mul(hn::Mul(cy, bx), bx), dc_max)));
    const MD cx_positive = hn::Lt(zero, cx);
    quadratic =
        hn::IfThenElse(hn::And(cx_positive, ax_positive),
                       MinOf(quadratic, hn::Sqrt(hn::Div(quarter, hn::Mul(hn::Mul(two_cy, ax), cx)))), quadratic);
    quadratic = hn::IfThenElse(cx_positive, MinOf(quadratic, CbrtOf(hn::Div(quarter, hn::Mul(hn::Mul(cy, cx), cx)))),
                               quadratic);
    const MD with_dc = hn::And(cx_positive, hn::And(hn::Lt(zero, bx), hn::Lt(zero, dc_max)));
    quadratic = hn::IfThenElse(
        with_dc, MinOf(quadratic, hn::Div(quarter, hn::Mul(hn::Mul(hn::Mul(two_cy, bx), cx), dc_max))), quadratic);
    quadratic = hn::IfThenZeroElse(too_large, quadratic);
    quadratic = hn::IfThenElse(hn::Lt(zero, cy), quadratic, before_cy);
    quadratic = hn::IfThenElseZero(hn::Lt(zero, quadratic_slack), quadratic);
    // The cubic term, then defer_cubic_radius's inputs.
    const Cd e = Add(Add(Mul(ya, xe), Mul(complex_two, Mul(yc, Mul(xa, xc)))), Mul(ye, Mul(xa2, xa)));
    const VD c_magnitude = Magnitude(c), e_magnitude = Magnitude(e);
    const MD finite = hn::And(hn::IsFinite(a_magnitude), hn::And(hn::IsFinite(c_magnitude), hn::IsFinite(e_magnitude)));
    Store(a, in.out.a, i);
    Store(b, in.out.b, i);
    Store(c, in.out.c, i);
    Store(e, in.out.e, i);
    hn::StoreU(radius, d, in.out.radius + i);
    hn::StoreU(quadratic, d, in.out.quadratic_radius + i);
    hn::StoreU(ax, d, cubic.ax + i);
    hn::StoreU(cx, d, cubic.cx + i);
    hn::StoreU(Magnitude(xe), d, cubic.ex + i);
    hn::StoreU(bdc, d, cubic.bdc + i);
    hn::StoreU(hn::LoadU(d, in.y.cubic_radius + i), d, cubic.y_radius + i);
    hn::StoreU(c_magnitude, d, cubic.c + i);
    hn::StoreU(e_magnitude, d, cubic.e + i);
    hn::StoreU(hn::Mul(nonlinear_share, a_magnitude), d, cubic.half_a + i);
    hn::StoreU(cy, d, cubic.cy + i);
    hn::StoreU(Magnitude(ye), d, cubic.ey + i);
    hn::StoreU(hn::Mul(epsilon, a_magnitude), d, cubic.budget_dz + i);
    hn::StoreU(hn::Mul(hn::Mul(half_epsilon, b_magnitude), dc_max), d, cubic.budget_dc + i);
    hn::StoreU(hn::IfThenElseZero(finite, hn::LoadU(d, in.x.cubic_radius + i)), d, cubic.top + i);
  }
}

// single_step<double> for power 2, operation for operation: a = (2, 0)
// ((1, 0) Z), b = (1 or 0, 0), c = (1, 0), e = 0, the radius the smaller
// of |Z| epsilon and the room max(0, 2 - |Z|), the quadratic and cubic
// radii the room.
void PlainStepsDoubles(const ComplexLanes& x_z, const ComplexLanes& y_z, std::size_t count, bool mandelbrot,
                       const DoubleMergeConstants& k, DoubleMerges& out) {
  const D d;
  const std::size_t lanes = hn::Lanes(d);
  const VD zero = hn::Zero(d), one = hn::Set(d, 1.0), two = hn::Set(d, 2.0);
  const VD b_re = mandelbrot ? one : zero;
  const VD epsilon = hn::Set(d, k.epsilon);
  auto step = [&](const Cd& z, std::size_t i, DoubleEntryLanes& entry) HWY_ATTR {
    const Cd power = Mul(Cd{one, zero}, z);
    Store(Mul(Cd{two, zero}, power), entry.a, i);
    Store(Cd{b_re, zero}, entry.b, i);
    Store(Cd{one, zero}, entry.c, i);
    Store(Cd{zero, zero}, entry.e, i);
    const VD magnitude = Magnitude(z);
    const VD room = MaxOf(zero, hn::Sub(two, magnitude));
    hn::StoreU(MinOf(hn::Mul(magnitude, epsilon), room), d, entry.radius + i);
    hn::StoreU(room, d, entry.quadratic_radius + i);
    hn::StoreU(room, d, entry.cubic_radius + i);
  };
  for (std::size_t i = 0; i < count; i += lanes) {
    step(Load(x_z, i), i, out.x);
    step(Load(y_z, i), i, out.y);
  }
}

}  // namespace HWY_NAMESPACE
}  // namespace glint::escape::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace glint::escape::detail {

HWY_EXPORT(MergeExtended);
HWY_EXPORT(PlainStepsExtended);
HWY_EXPORT(MergeDoubles);
HWY_EXPORT(PlainStepsDoubles);

void plain_steps_extended(const ExtendedPlainSteps& steps, std::size_t count, bool mandelbrot,
                          const ExtendedMergeConstants& constants, ExtendedMerges& merges) {
  HWY_DYNAMIC_DISPATCH(PlainStepsExtended)(steps, count, mandelbrot, constants, merges);
}

void merge_extended(ExtendedMerges& merges, std::size_t count, const ExtendedMergeConstants& constants) {
  HWY_DYNAMIC_DISPATCH(MergeExtended)(merges, count, constants);
}

void plain_steps_doubles(const ComplexLanes& x_z, const ComplexLanes& y_z, std::size_t count, bool mandelbrot,
                         const DoubleMergeConstants& constants, DoubleMerges& merges) {
  HWY_DYNAMIC_DISPATCH(PlainStepsDoubles)(x_z, y_z, count, mandelbrot, constants, merges);
}

void merge_doubles(DoubleMerges& merges, std::size_t count, const DoubleMergeConstants& constants) {
  HWY_DYNAMIC_DISPATCH(MergeDoubles)(merges, count, constants);
}

}  // namespace glint::escape::detail
#endif
