#include <glint/curves/space_filling.h>

namespace glint::curves {
namespace {

Result<BuiltCurve> curve_through_cells(const std::vector<glm::ivec2>& cells, int side, int order,
                                       const std::string& name, int copies, int scale) {
  BuiltCurve built;
  Polyline polyline;
  polyline.points.reserve(cells.size());
  const double cell = 1.0 / side;
  for (const glm::ivec2& c : cells) polyline.points.emplace_back((c.x + 0.5) * cell, (c.y + 0.5) * cell);
  built.curve.polylines.push_back(std::move(polyline));
  built.segments = cells.size() - 1;
  built.exact_length = double(cells.size() - 1) * cell;
  built.dimension = SimilarityDimension{2.0, "log " + std::to_string(copies) + " / log " + std::to_string(scale)};
  built.description =
      name + ": order " + std::to_string(order) + ", " + std::to_string(side) + " x " + std::to_string(side) + " cells";
  return built;
}

}  // namespace

std::vector<glm::ivec2> hilbert_cells(int order) {
  std::vector<glm::ivec2> cells{{0, 0}};
  for (int k = 1; k <= order; ++k) {
    const int half = 1 << (k - 1);
    std::vector<glm::ivec2> next;
    next.reserve(cells.size() * 4);
    // Lower left: the previous U reflected in the diagonal, so it ends at the top.
    for (const glm::ivec2& c : cells) next.emplace_back(c.y, c.x);
    // Upper left and upper right: translated copies.
    for (const glm::ivec2& c : cells) next.emplace_back(c.x, c.y + half);
    for (const glm::ivec2& c : cells) next.emplace_back(c.x + half, c.y + half);
    // Lower right: reflected in the other diagonal, so it starts at the top and ends at the bottom.
    for (const glm::ivec2& c : cells) next.emplace_back(2 * half - 1 - c.y, half - 1 - c.x);
    cells = std::move(next);
  }
  return cells;
}

std::vector<glm::ivec2> peano_cells(int order) {
  std::vector<glm::ivec2> cells{{0, 0}};
  int third = 1;  // the previous order's side
  for (int k = 1; k <= order; ++k, third *= 3) {
    std::vector<glm::ivec2> next;
    next.reserve(cells.size() * 9);
    // Blocks column by column, up the first, down the second, up the third;
    // a block in an odd row is mirrored left-right, in an odd column upside down.
    for (int column = 0; column < 3; ++column) {
      for (int step = 0; step < 3; ++step) {
        const int row = column % 2 == 0 ? step : 2 - step;
        for (const glm::ivec2& c : cells) {
          const int x = row % 2 == 1 ? third - 1 - c.x : c.x;
          const int y = column % 2 == 1 ? third - 1 - c.y : c.y;
          next.emplace_back(column * third + x, row * third + y);
        }
      }
    }
    cells = std::move(next);
  }
  return cells;
}

Result<BuiltCurve> hilbert_curve(int order) {
  if (order < 1 || order > max_hilbert_order)
    return make_error("Hilbert order " + std::to_string(order) + " is outside 1.." + std::to_string(max_hilbert_order) +
                      " (order k has 4^k - 1 segments; the limit is " + std::to_string(max_curve_segments) +
                      " segments)");
  return curve_through_cells(hilbert_cells(order), 1 << order, order, "hilbert", 4, 2);
}

Result<BuiltCurve> peano_curve(int order) {
  if (order < 1 || order > max_peano_order)
    return make_error("Peano order " + std::to_string(order) + " is outside 1.." + std::to_string(max_peano_order) +
                      " (order k has 9^k - 1 segments; the limit is " + std::to_string(max_curve_segments) +
                      " segments)");
  int side = 1;
  for (int k = 0; k < order; ++k) side *= 3;
  return curve_through_cells(peano_cells(order), side, order, "peano", 9, 3);
}

}  // namespace glint::curves
