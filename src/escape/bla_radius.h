// The cubic radius of BLA merges in doubles, a block of merges at once
// (bla_radius_simd.cpp). perturbation.cpp's merge fills one lane of the
// inputs per merge; the radius is the largest t found by a bisection on
// log t (from t = top * 2^-64 to top, cubic_bisection_steps halvings of
// the ratio, keeping the lower end) where, with
//   t2 = t t, t3 = t2 t, v = ax t, w = (bdc + cx t2) + ex t3, u = v + w,
// all of these hold:
//   u <= y_radius,
//   c t2 + e t3 <= half_a t,
//   cy ((2 v) (bdc + ex t3) + w w) + (ey w) ((u u + u v) + v v) <= budget_dz t + budget_dc,
// each evaluated left to right, every product rounded before it is added.
// The radius is 0 unless top > 0 and t = 0 holds, top if t = top holds, and
// 0 if t = top * 2^-64 does not.
#pragma once

#include <cstddef>

namespace glint::escape::detail {

inline constexpr int cubic_bisection_steps = 12;  // the ratio high / low from 2^64 down to 2^(64 / 4096)

// One field a merge: lane i of every array is merge i's.
struct CubicRadiusInputs {
  static constexpr std::size_t capacity = 64;  // a multiple of every target's lanes
  double ax[capacity]{}, cx[capacity]{}, ex[capacity]{}, bdc[capacity]{}, y_radius[capacity]{};
  double c[capacity]{}, e[capacity]{}, half_a[capacity]{}, cy[capacity]{}, ey[capacity]{};
  double budget_dz[capacity]{}, budget_dc[capacity]{}, top[capacity]{};
  double radius[capacity]{};  // the result
};

// Sets radius[i] for the first `count` merges (at most capacity); the lanes
// past count up to the next multiple of the vector's lanes are computed too
// and their results left unread.
void cubic_radii(CubicRadiusInputs& inputs, std::size_t count);

}  // namespace glint::escape::detail
