#pragma once
// Space-filling curves through the cells of a square grid.

#include <vector>

#include <glm/vec2.hpp>

#include <glint/core/result.h>
#include <glint/curves/curve.h>

namespace glint::curves {

inline constexpr int max_hilbert_order = 11;  // 4^11 cells = max_curve_segments
inline constexpr int max_peano_order = 6;     // 9^6 = 531,441 cells; 9^7 exceeds the budget

// The Hilbert curve of order k, built as the course describes: the U through
// the four cells of a 2 x 2 grid; each order replaces every U by four Us at
// half scale (the first and last turned a quarter so the ends meet) joined by
// connecting lines. Returns the 4^k cells of the 2^k x 2^k grid in visiting
// order, from (0, 0) to (2^k - 1, 0). order in [0, max_hilbert_order].
std::vector<glm::ivec2> hilbert_cells(int order);

// Peano's curve proper: nine copies at a third, traversed column by column in
// a serpentine, every copy reflected so that its ends meet its neighbours'.
// The 9^k cells of the 3^k x 3^k grid from (0, 0) to (3^k - 1, 3^k - 1).
std::vector<glm::ivec2> peano_cells(int order);

// The curves through the cell centres of the unit square: 4^k - 1 segments of
// length 2^-k (Hilbert), 9^k - 1 of length 3^-k (Peano). Orders outside
// [1, max] are an error stating the limit.
Result<BuiltCurve> hilbert_curve(int order);
Result<BuiltCurve> peano_curve(int order);

}  // namespace glint::curves
