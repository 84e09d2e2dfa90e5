// Hilbert, Peano and Sierpinski curves: every cell once, no crossings, exact lengths.

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include <glm/geometric.hpp>

#include <glint/curves/lsystem.h>
#include <glint/curves/space_filling.h>

namespace glint::curves {
namespace {

// Whether two segments share a point other than an endpoint they have in common.
bool segments_cross(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 d) {
  auto cross = [](glm::dvec2 u, glm::dvec2 v) { return u.x * v.y - u.y * v.x; };
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  const double eps = 1e-12;
  if (((d1 > eps && d2 < -eps) || (d1 < -eps && d2 > eps)) && ((d3 > eps && d4 < -eps) || (d3 < -eps && d4 > eps)))
    return true;
  // Collinear overlap of positive length.
  if (std::abs(d1) <= eps && std::abs(d2) <= eps) {
    const glm::dvec2 axis = b - a;
    const double len2 = axis.x * axis.x + axis.y * axis.y;
    const double t0 = ((c - a).x * axis.x + (c - a).y * axis.y) / len2;
    const double t1 = ((d - a).x * axis.x + (d - a).y * axis.y) / len2;
    return std::min(std::max(t0, t1), 1.0) - std::max(std::min(t0, t1), 0.0) > eps;
  }
  return false;
}

// Non-adjacent segments may not meet at all; adjacent ones only at their shared point.
void expect_no_crossings(const std::vector<glm::dvec2>& p, bool closed) {
  const std::size_t n = p.size() - 1;
  int crossings = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const bool adjacent = j == i + 1 || (closed && i == 0 && j == n - 1);
      if (adjacent) {
        crossings += segments_cross(p[i], p[i + 1], p[j], p[j + 1]);
        continue;
      }
      auto on_segment = [](glm::dvec2 q, glm::dvec2 a, glm::dvec2 b) {
        const glm::dvec2 u = b - a, v = q - a;
        const double t = (v.x * u.x + v.y * u.y) / (u.x * u.x + u.y * u.y);
        return std::abs(u.x * v.y - u.y * v.x) < 1e-12 && t > -1e-12 && t < 1 + 1e-12;
      };
      crossings += segments_cross(p[i], p[i + 1], p[j], p[j + 1]) || on_segment(p[j], p[i], p[i + 1]) ||
                   on_segment(p[j + 1], p[i], p[i + 1]);
    }
  }
  EXPECT_EQ(crossings, 0);
}

void expect_every_cell_once(const std::vector<glm::ivec2>& cells, int side) {
  ASSERT_EQ(cells.size(), std::size_t(side) * std::size_t(side));
  std::set<std::pair<int, int>> seen;
  for (const glm::ivec2& c : cells) {
    EXPECT_TRUE(c.x >= 0 && c.x < side && c.y >= 0 && c.y < side);
    EXPECT_TRUE(seen.insert({c.x, c.y}).second) << "cell " << c.x << "," << c.y << " visited twice";
  }
  for (std::size_t i = 1; i < cells.size(); ++i)
    EXPECT_EQ(std::abs(cells[i].x - cells[i - 1].x) + std::abs(cells[i].y - cells[i - 1].y), 1) << "step " << i;
}

TEST(Hilbert, VisitsEveryCellOnceByUnitSteps) {
  for (int order = 1; order <= 6; ++order) {
    SCOPED_TRACE(order);
    const int side = 1 << order;
    const auto cells = hilbert_cells(order);
    expect_every_cell_once(cells, side);
    EXPECT_EQ(cells.front(), glm::ivec2(0, 0));
    EXPECT_EQ(cells.back(), glm::ivec2(side - 1, 0));
  }
  // Order 1 is the course's U (opening downwards): up, right, down.
  EXPECT_EQ(hilbert_cells(1), (std::vector<glm::ivec2>{{0, 0}, {0, 1}, {1, 1}, {1, 0}}));
}

TEST(Hilbert, EachOrderIsFourCopiesOfThePreviousJoinedByConnectingLines) {
  const auto previous = hilbert_cells(3);
  const auto cells = hilbert_cells(4);
  const int half = 8;
  const std::size_t quarter = previous.size();
  for (std::size_t i = 0; i < quarter; ++i) {
    // The upper two quarters are translated copies; the lower two are the copy turned a quarter.
    EXPECT_EQ(cells[quarter + i], previous[i] + glm::ivec2(0, half));
    EXPECT_EQ(cells[2 * quarter + i], previous[i] + glm::ivec2(half, half));
    EXPECT_EQ(cells[i], glm::ivec2(previous[i].y, previous[i].x));
  }
}

TEST(Hilbert, NoTwoSegmentsCrossAndLengthsAreExact) {
  for (int order = 1; order <= 4; ++order) {
    auto curve = hilbert_curve(order);
    ASSERT_TRUE(curve);
    const double cells = std::pow(4.0, order), side = std::pow(2.0, order);
    EXPECT_EQ(curve->segments, std::uint64_t(cells) - 1);
    EXPECT_DOUBLE_EQ(curve->exact_length, (cells - 1) / side);
    EXPECT_NEAR(measured_length(curve->curve), (cells - 1) / side, 1e-12);
    EXPECT_NEAR(curve->dimension->value, 2.0, 1e-12);
    expect_no_crossings(curve->curve.polylines.front().points, false);
  }
}

TEST(Peano, VisitsEveryCellOnceByUnitSteps) {
  for (int order = 1; order <= 4; ++order) {
    SCOPED_TRACE(order);
    int side = 1;
    for (int k = 0; k < order; ++k) side *= 3;
    const auto cells = peano_cells(order);
    expect_every_cell_once(cells, side);
    EXPECT_EQ(cells.front(), glm::ivec2(0, 0));
    EXPECT_EQ(cells.back(), glm::ivec2(side - 1, side - 1));
  }
  // Order 1: up the first column, down the second, up the third.
  EXPECT_EQ(peano_cells(1),
            (std::vector<glm::ivec2>{{0, 0}, {0, 1}, {0, 2}, {1, 2}, {1, 1}, {1, 0}, {2, 0}, {2, 1}, {2, 2}}));
}

TEST(Peano, NoTwoSegmentsCrossAndLengthsAreExact) {
  for (int order = 1; order <= 3; ++order) {
    auto curve = peano_curve(order);
    ASSERT_TRUE(curve);
    const double cells = std::pow(9.0, order), side = std::pow(3.0, order);
    EXPECT_EQ(curve->segments, std::uint64_t(cells) - 1);
    EXPECT_NEAR(curve->exact_length, (cells - 1) / side, 1e-12);
    EXPECT_NEAR(measured_length(curve->curve), (cells - 1) / side, 1e-10);
    expect_no_crossings(curve->curve.polylines.front().points, false);
  }
}

TEST(SpaceFilling, OrderLimitsAreStated) {
  auto hilbert = hilbert_curve(12);
  ASSERT_FALSE(hilbert);
  EXPECT_NE(hilbert.error().what.find("1..11"), std::string::npos) << hilbert.error().what;
  EXPECT_FALSE(hilbert_curve(0));
  auto peano = peano_curve(7);
  ASSERT_FALSE(peano);
  EXPECT_NE(peano.error().what.find("4194304 segments"), std::string::npos) << peano.error().what;
}

TEST(Sierpinski, ClosedCurveWithExactCountsAndNoCrossings) {
  for (int depth = 0; depth <= 4; ++depth) {
    auto curve = builtin_lsystem_curve("sierpinski", depth);
    ASSERT_TRUE(curve);
    // Axiom F--XF--F--XF: 4 steps and 2 X; X -> XF+G+XF--F--XF+G+X makes 6 steps and 4 X,
    // so an X draws x(d) = 4 x(d-1) + 6 = 2 (4^d - 1) steps and the curve 4 + 2 x(d) = 4^(d+1).
    const std::uint64_t x_steps = 2 * ((std::uint64_t{1} << (2 * depth)) - 1);
    EXPECT_EQ(curve->segments, 4 + 2 * x_steps);
    EXPECT_EQ(curve->segments, std::uint64_t{1} << (2 * depth + 2));
    EXPECT_EQ(segment_count(curve->curve), curve->segments);
    const auto& p = curve->curve.polylines.front().points;
    EXPECT_NEAR(p.front().x, p.back().x, 1e-9);
    EXPECT_NEAR(p.front().y, p.back().y, 1e-9);
    if (depth <= 3) expect_no_crossings(p, true);
  }
}

TEST(Arrowhead, ThreeTimesTheSegmentsAtHalfTheStep) {
  for (int depth = 0; depth <= 7; ++depth) {
    auto curve = builtin_lsystem_curve("arrowhead", depth);
    ASSERT_TRUE(curve);
    EXPECT_EQ(curve->segments, std::uint64_t(std::pow(3, depth)));
    EXPECT_NEAR(curve->exact_length, std::pow(1.5, depth), 1e-12);
    EXPECT_NEAR(measured_length(curve->curve), std::pow(1.5, depth), 1e-9);
    const auto& p = curve->curve.polylines.front().points;
    EXPECT_NEAR(glm::length(p.back() - p.front()), 1.0, 1e-9);  // the span stays 1
    EXPECT_NEAR(curve->dimension->value, std::log(3.0) / std::log(2.0), 1e-12);
  }
}

}  // namespace
}  // namespace glint::curves
