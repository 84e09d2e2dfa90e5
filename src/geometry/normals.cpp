#include <glint/geometry/normals.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <tuple>
#include <utility>

#include <glm/geometric.hpp>

namespace glint::geometry {
namespace {

constexpr double pi = 3.14159265358979323846;

class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  std::size_t find(std::size_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void join(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<std::size_t> parent_;
};

}  // namespace

glm::vec3 face_normal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  const glm::dvec3 n = glm::cross(glm::dvec3(b) - glm::dvec3(a), glm::dvec3(c) - glm::dvec3(a));
  const double length = glm::length(n);
  return length > 0 ? glm::vec3(n / length) : glm::vec3(0.0f);
}

std::vector<std::uint32_t> triangulate_ranges(const Mesh& mesh) {
  std::vector<std::uint32_t> out;
  for (const PrimitiveRange& r : mesh.ranges) {
    const std::uint32_t* v = mesh.indices.data() + r.first;
    const std::uint32_t n = r.count;
    auto tri = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
      out.push_back(v[a]);
      out.push_back(v[b]);
      out.push_back(v[c]);
    };
    switch (r.type) {
      case Primitive::triangles:
        for (std::uint32_t i = 0; i + 2 < n; i += 3) tri(i, i + 1, i + 2);
        break;
      case Primitive::triangle_strip:
        // Odd triangles are flipped to keep one winding (as GL does).
        for (std::uint32_t i = 0; i + 2 < n; ++i) {
          if (i % 2 == 0)
            tri(i, i + 1, i + 2);
          else
            tri(i + 1, i, i + 2);
        }
        break;
      case Primitive::triangle_fan:
      case Primitive::polygon:
        for (std::uint32_t i = 1; i + 1 < n; ++i) tri(0, i, i + 1);
        break;
      case Primitive::quads:
        for (std::uint32_t i = 0; i + 3 < n; i += 4) {
          tri(i, i + 1, i + 2);
          tri(i, i + 2, i + 3);
        }
        break;
      case Primitive::quad_strip:
        for (std::uint32_t i = 0; i + 3 < n; i += 2) {
          tri(i, i + 1, i + 3);
          tri(i, i + 3, i + 2);
        }
        break;
      default: break;
    }
  }
  return out;
}

Mesh smooth_normals(const Mesh& mesh, const NormalOptions& options) {
  const std::vector<std::uint32_t> source = triangulate_ranges(mesh);
  const std::size_t triangle_count = source.size() / 3;

  // Weld vertices that share a position exactly.
  std::map<std::tuple<float, float, float>, std::uint32_t> welded_ids;
  std::vector<glm::vec3> welded_positions;
  std::vector<std::uint32_t> corners(source.size());
  for (std::size_t k = 0; k < source.size(); ++k) {
    const glm::vec3& p = mesh.positions[source[k]];
    auto [it, added] = welded_ids.try_emplace({p.x, p.y, p.z}, std::uint32_t(welded_positions.size()));
    if (added) welded_positions.push_back(p);
    corners[k] = it->second;
  }

  std::vector<glm::dvec3> normals(triangle_count);
  std::vector<double> areas(triangle_count);
  for (std::size_t t = 0; t < triangle_count; ++t) {
    const glm::dvec3 a(welded_positions[corners[3 * t]]), b(welded_positions[corners[3 * t + 1]]),
        c(welded_positions[corners[3 * t + 2]]);
    const glm::dvec3 n = glm::cross(b - a, c - a);
    const double length = glm::length(n);
    areas[t] = length / 2;
    normals[t] = length > 0 ? n / length : glm::dvec3(0.0);
  }
  const bool use_groups = !options.smoothing_groups.empty();
  const double cos_crease = std::cos(std::clamp(options.crease_angle_degrees, 0.0, 180.0) * pi / 180.0);
  auto smooth = [&](std::size_t t1, std::size_t t2) {
    const bool degenerate = areas[t1] == 0 || areas[t2] == 0;
    if (use_groups) {
      const std::uint32_t g1 = t1 < options.smoothing_groups.size() ? options.smoothing_groups[t1] : 0;
      const std::uint32_t g2 = t2 < options.smoothing_groups.size() ? options.smoothing_groups[t2] : 0;
      return (g1 & g2) != 0;
    }
    return degenerate || glm::dot(normals[t1], normals[t2]) >= cos_crease - 1e-12;
  };

  // Corners of the same vertex are joined across every smooth edge they share.
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::size_t>> edge_triangles;
  for (std::size_t t = 0; t < triangle_count; ++t)
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = corners[3 * t + e], b = corners[3 * t + (e + 1) % 3];
      if (a != b) edge_triangles[{std::min(a, b), std::max(a, b)}].push_back(t);
    }
  DisjointSets groups(corners.size());
  auto corner_of = [&](std::size_t t, std::uint32_t vertex) {
    for (int k = 0; k < 3; ++k)
      if (corners[3 * t + k] == vertex) return 3 * t + k;
    return 3 * t;
  };
  for (const auto& [edge, triangles] : edge_triangles)
    for (std::size_t x = 0; x < triangles.size(); ++x)
      for (std::size_t y = x + 1; y < triangles.size(); ++y) {
        if (!smooth(triangles[x], triangles[y])) continue;
        for (std::uint32_t vertex : {edge.first, edge.second})
          groups.join(corner_of(triangles[x], vertex), corner_of(triangles[y], vertex));
      }

  std::vector<glm::dvec3> sums(corners.size(), glm::dvec3(0.0));
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const std::size_t t = k / 3;
    double weight = 1.0;
    if (options.weighting == NormalWeighting::area) {
      weight = areas[t];
    } else if (options.weighting == NormalWeighting::angle) {
      const glm::dvec3 p(welded_positions[corners[k]]);
      const glm::dvec3 e1 = glm::dvec3(welded_positions[corners[3 * t + (k + 1) % 3]]) - p;
      const glm::dvec3 e2 = glm::dvec3(welded_positions[corners[3 * t + (k + 2) % 3]]) - p;
      const double l1 = glm::length(e1), l2 = glm::length(e2);
      weight = l1 > 0 && l2 > 0 ? std::acos(std::clamp(glm::dot(e1, e2) / (l1 * l2), -1.0, 1.0)) : 0.0;
    }
    sums[groups.find(k)] += weight * normals[t];
  }

  Mesh out;
  out.begin(Primitive::triangles);
  std::vector<std::uint32_t> output_vertex(corners.size(), UINT32_MAX);
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const std::size_t root = groups.find(k);
    if (output_vertex[root] == UINT32_MAX) {
      const double length = glm::length(sums[root]);
      output_vertex[root] = std::uint32_t(out.positions.size());
      out.positions.push_back(welded_positions[corners[k]]);
      out.normals.push_back(length > 0 ? glm::vec3(sums[root] / length) : glm::vec3(0.0f));
    }
    out.indices.push_back(output_vertex[root]);
  }
  out.ranges.back().count = std::uint32_t(out.indices.size());
  return out;
}

}  // namespace glint::geometry
