// BLA merges a block at a time (bla_merge_simd.cpp), one merge a lane: in
// FloatExp for a table for a view past 1e290, mantissas and exponents in
// vectors of their own, and in doubles, with the cubic term. Each FloatExp
// operation is an IEEE operation on the mantissas and an exact rescaling by
// a power of two, and each double operation the IEEE one, so the lanes do
// perturbation.cpp's merge<FloatExp> and merge<double> operation for
// operation and give their bits (their order of operations is this file's
// contract); a table's eighty-odd FloatExp operations a merge, each a call,
// were most of a deep first view's CPU time, and a double table's merges
// one at a time a quarter of 1e50's preview table's.
#pragma once

#include <cstddef>
#include <cstdint>

#include <glint/escape/extended_float.h>

#include "bla_radius.h"

namespace glint::escape::detail {

// FloatExp values, one a lane: value = m 2^e, m in [1, 2) or negative, or
// m = 0 with FloatExp's zero exponent.
struct FloatExpLanes {
  static constexpr std::size_t capacity = 64;  // a multiple of every target's lanes
  double m[capacity]{};
  std::int64_t e[capacity]{};
};

struct ComplexExpLanes {
  FloatExpLanes re, im;
};

// BLA entries, one a lane: their coefficients a, b, c and their two radii.
struct EntryLanes {
  ComplexExpLanes a, b, c;
  FloatExpLanes radius, quadratic_radius;
};

// One merge a lane: x then y, and the merged entry with its radius2.
struct ExtendedMerges {
  static constexpr std::size_t capacity = FloatExpLanes::capacity;
  EntryLanes x, y, out;
  FloatExpLanes radius2;
};

// The scalars every merge of a table shares.
struct ExtendedMergeConstants {
  FloatExp dc_max, epsilon, quarter_epsilon, half_epsilon;
};

// A table's first level, for z^2 + c: lane i merges the plain steps from
// Z_m and Z_(m+1) (x and y), each given by Z (FloatExp) and its room,
// max(0, 2 - |Z|) (doubles, as single_step<FloatExp> takes it).
struct ExtendedPlainSteps {
  static constexpr std::size_t capacity = FloatExpLanes::capacity;
  ComplexExpLanes x_z, y_z;
  double x_room[capacity]{}, y_room[capacity]{};
};

// Sets lanes 0 .. count - 1 of merges' x and y to single_step<FloatExp>'s
// entries for power 2 (b = 1 for the Mandelbrot set, 0 for a Julia set).
void plain_steps_extended(const ExtendedPlainSteps& steps, std::size_t count, bool mandelbrot,
                          const ExtendedMergeConstants& constants, ExtendedMerges& merges);

// Merges lanes 0 .. count - 1 (count at most capacity); the lanes past
// count up to the next multiple of the vector's lanes are computed too and
// their results left unread.
void merge_extended(ExtendedMerges& merges, std::size_t count, const ExtendedMergeConstants& constants);

// Complex doubles, one a lane.
struct ComplexLanes {
  static constexpr std::size_t capacity = 64;  // a multiple of every target's lanes
  double re[capacity]{}, im[capacity]{};
};

// Double BLA entries, one a lane: their coefficients a, b, c, their cubic
// term's e and their three radii.
struct DoubleEntryLanes {
  static constexpr std::size_t capacity = ComplexLanes::capacity;
  ComplexLanes a, b, c, e;
  double radius[capacity]{}, quadratic_radius[capacity]{}, cubic_radius[capacity]{};
};

// One merge a lane: x then y, the merged entry but its cubic radius, and
// the inputs of that radius's bisection (bla_radius.h).
struct DoubleMerges {
  static constexpr std::size_t capacity = ComplexLanes::capacity;
  static_assert(capacity == CubicRadiusInputs::capacity);
  DoubleEntryLanes x, y, out;
  CubicRadiusInputs cubic;
};

// The scalars every merge of a double table shares.
struct DoubleMergeConstants {
  double dc_max, epsilon, nonlinear_share;
};

// Sets lanes 0 .. count - 1 of merges' x and y to single_step<double>'s
// entries for power 2 from Z_m and Z_(m+1) (x_z and y_z; b = 1 for the
// Mandelbrot set, 0 for a Julia set).
void plain_steps_doubles(const ComplexLanes& x_z, const ComplexLanes& y_z, std::size_t count, bool mandelbrot,
                         const DoubleMergeConstants& constants, DoubleMerges& merges);

// Merges lanes 0 .. count - 1 (count at most capacity), as merge<double>
// does with defer_cubic_radius: out but its cubic radius, and cubic; the
// lanes past count up to the next multiple of the vector's lanes are
// computed too and their results left unread.
void merge_doubles(DoubleMerges& merges, std::size_t count, const DoubleMergeConstants& constants);

}  // namespace glint::escape::detail
