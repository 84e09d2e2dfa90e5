// The Utah teapot as freeglut 3 builds it (fg_teapot.c, fg_teapot_data.h):
// Newell's control points in his original units, ten distinct patches (rim,
// two body rings, two lid rings and the bottom, each repeated in the four
// quadrants by 90° turns about the vertical axis; the handle and spout
// halves, each mirrored across the x-y plane), evaluated on a regular grid.
#include <glint/geometry/teapot.h>

#include <algorithm>
#include <array>
#include <iterator>

#include <glm/geometric.hpp>

namespace glint::geometry {
namespace {

// Newell's data (x, y, z with z up), public domain, with freeglut's added bottom.
constexpr float teapot_points[][3] = {
    {1.4f, 0.0f, 2.4f},        {1.4f, -0.784f, 2.4f},        {0.784f, -1.4f, 2.4f},        {0.0f, -1.4f, 2.4f},
    {1.3375f, 0.0f, 2.53125f}, {1.3375f, -0.749f, 2.53125f}, {0.749f, -1.3375f, 2.53125f}, {0.0f, -1.3375f, 2.53125f},
    {1.4375f, 0.0f, 2.53125f}, {1.4375f, -0.805f, 2.53125f}, {0.805f, -1.4375f, 2.53125f}, {0.0f, -1.4375f, 2.53125f},
    {1.5f, 0.0f, 2.4f},        {1.5f, -0.84f, 2.4f},         {0.84f, -1.5f, 2.4f},         {0.0f, -1.5f, 2.4f},
    {1.75f, 0.0f, 1.875f},     {1.75f, -0.98f, 1.875f},      {0.98f, -1.75f, 1.875f},      {0.0f, -1.75f, 1.875f},
    {2.0f, 0.0f, 1.35f},       {2.0f, -1.12f, 1.35f},        {1.12f, -2.0f, 1.35f},        {0.0f, -2.0f, 1.35f},
    {2.0f, 0.0f, 0.9f},        {2.0f, -1.12f, 0.9f},         {1.12f, -2.0f, 0.9f},         {0.0f, -2.0f, 0.9f},
    {2.0f, 0.0f, 0.45f},       {2.0f, -1.12f, 0.45f},        {1.12f, -2.0f, 0.45f},        {0.0f, -2.0f, 0.45f},
    {1.5f, 0.0f, 0.225f},      {1.5f, -0.84f, 0.225f},       {0.84f, -1.5f, 0.225f},       {0.0f, -1.5f, 0.225f},
    {1.5f, 0.0f, 0.15f},       {1.5f, -0.84f, 0.15f},        {0.84f, -1.5f, 0.15f},        {0.0f, -1.5f, 0.15f},
    {0.0f, 0.0f, 3.15f},       {0.0f, -0.002f, 3.15f},       {0.002f, 0.0f, 3.15f},        {0.8f, 0.0f, 3.15f},
    {0.8f, -0.45f, 3.15f},     {0.45f, -0.8f, 3.15f},        {0.0f, -0.8f, 3.15f},         {0.0f, 0.0f, 2.85f},
    {0.2f, 0.0f, 2.7f},        {0.2f, -0.112f, 2.7f},        {0.112f, -0.2f, 2.7f},        {0.0f, -0.2f, 2.7f},
    {0.4f, 0.0f, 2.55f},       {0.4f, -0.224f, 2.55f},       {0.224f, -0.4f, 2.55f},       {0.0f, -0.4f, 2.55f},
    {1.3f, 0.0f, 2.55f},       {1.3f, -0.728f, 2.55f},       {0.728f, -1.3f, 2.55f},       {0.0f, -1.3f, 2.55f},
    {1.3f, 0.0f, 2.4f},        {1.3f, -0.728f, 2.4f},        {0.728f, -1.3f, 2.4f},        {0.0f, -1.3f, 2.4f},
    {0.0f, 0.0f, 0.0f},        {0.0f, -1.425f, 0.0f},        {0.798f, -1.425f, 0.0f},      {1.425f, -0.798f, 0.0f},
    {1.425f, 0.0f, 0.0f},      {0.0f, -1.5f, 0.075f},        {0.84f, -1.5f, 0.075f},       {1.5f, -0.84f, 0.075f},
    {1.5f, 0.0f, 0.075f},      {-1.6f, 0.0f, 2.025f},        {-1.6f, -0.3f, 2.025f},       {-1.5f, -0.3f, 2.25f},
    {-1.5f, 0.0f, 2.25f},      {-2.3f, 0.0f, 2.025f},        {-2.3f, -0.3f, 2.025f},       {-2.5f, -0.3f, 2.25f},
    {-2.5f, 0.0f, 2.25f},      {-2.7f, 0.0f, 2.025f},        {-2.7f, -0.3f, 2.025f},       {-3.0f, -0.3f, 2.25f},
    {-3.0f, 0.0f, 2.25f},      {-2.7f, 0.0f, 1.8f},          {-2.7f, -0.3f, 1.8f},         {-3.0f, -0.3f, 1.8f},
    {-3.0f, 0.0f, 1.8f},       {-2.7f, 0.0f, 1.575f},        {-2.7f, -0.3f, 1.575f},       {-3.0f, -0.3f, 1.35f},
    {-3.0f, 0.0f, 1.35f},      {-2.5f, 0.0f, 1.125f},        {-2.5f, -0.3f, 1.125f},       {-2.65f, -0.3f, 0.9375f},
    {-2.65f, 0.0f, 0.9375f},   {-2.0f, 0.0f, 0.9f},          {-2.0f, -0.3f, 0.9f},         {-1.9f, -0.3f, 0.6f},
    {-1.9f, 0.0f, 0.6f},       {1.7f, 0.0f, 1.425f},         {1.7f, -0.66f, 1.425f},       {1.7f, -0.66f, 0.6f},
    {1.7f, 0.0f, 0.6f},        {2.6f, 0.0f, 1.425f},         {2.6f, -0.66f, 1.425f},       {3.1f, -0.66f, 0.825f},
    {3.1f, 0.0f, 0.825f},      {2.3f, 0.0f, 2.1f},           {2.3f, -0.25f, 2.1f},         {2.4f, -0.25f, 2.025f},
    {2.4f, 0.0f, 2.025f},      {2.7f, 0.0f, 2.4f},           {2.7f, -0.25f, 2.4f},         {3.3f, -0.25f, 2.4f},
    {3.3f, 0.0f, 2.4f},        {2.8f, 0.0f, 2.475f},         {2.8f, -0.25f, 2.475f},       {3.525f, -0.25f, 2.49375f},
    {3.525f, 0.0f, 2.49375f},  {2.9f, 0.0f, 2.475f},         {2.9f, -0.15f, 2.475f},       {3.45f, -0.15f, 2.5125f},
    {3.45f, 0.0f, 2.5125f},    {2.8f, 0.0f, 2.4f},           {2.8f, -0.15f, 2.4f},         {3.2f, -0.15f, 2.4f},
    {3.2f, 0.0f, 2.4f},
};

// Each patch: 16 indices into teapot_points, row i (along u) after row i - 1.
constexpr int teapot_patch_indices[10][16] = {
    {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15},            // rim
    {12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27},  // body
    {24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39},
    {40, 41, 42, 40, 43, 44, 45, 46, 47, 47, 47, 47, 48, 49, 50, 51},  // lid
    {48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63},
    {64, 64, 64, 64, 65, 66, 67, 68, 69, 70, 71, 72, 39, 38, 37, 36},  // bottom
    {73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88},  // handle
    {85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100},
    {101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116},  // spout
    {113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128},
};

constexpr int rotated_patches = 6;  // the first six are repeated in four quadrants
constexpr int lid_top_patch = 3;    // its u = 0 row meets at the knob's pole
constexpr int bottom_patch = 5;     // its u = 0 row meets at the bottom's centre
constexpr int solid_samples = 8;    // GLUT_SOLID_N_SUBDIV
constexpr int wire_samples = 10;    // GLUT_WIRE_N_SUBDIV

// Which of the 32 output patches has a degenerate u = 0 row, and the normal
// freeglut puts there instead (0, +1, 0) on the lid's top, (0, -1, 0) underneath.
int pole_normal_sign(int output_patch) {
  if (output_patch >= lid_top_patch * 4 && output_patch < lid_top_patch * 4 + 4) return 1;
  if (output_patch >= bottom_patch * 4 && output_patch < bottom_patch * 4 + 4) return -1;
  return 0;
}

}  // namespace

std::vector<BezierPatch<3>> teaset_patches(std::span<const std::array<float, 3>> points,
                                           std::span<const std::array<int, 16>> patch_indices, bool turn_and_mirror,
                                           float z_offset, float scale) {
  std::vector<BezierPatch<3>> patches;
  for (std::size_t p = 0; p < patch_indices.size(); ++p) {
    std::vector<glm::dvec3> base(16);
    for (int k = 0; k < 16; ++k) {
      const std::array<float, 3>& c = points[std::size_t(patch_indices[p][std::size_t(k)])];
      // freeglut folds glRotate(270, 1, 0, 0), glScale(size / 2) and
      // glTranslate(0, 0, -z_offset) into the control points, in float.
      base[std::size_t(k)] =
          glm::dvec3(c[0] * scale / 2.f, (c[2] - z_offset) * scale / 2.f, -c[1] * scale / 2.f);
    }
    patches.emplace_back(4, 4, base);
    if (!turn_and_mirror) continue;
    if (p < std::size_t(rotated_patches)) {
      for (int turn = 1; turn < 4; ++turn) {
        std::vector<glm::dvec3> turned(16);
        for (std::size_t k = 0; k < 16; ++k) {
          const glm::dvec3& q = base[k];
          turned[k] = turn == 1   ? glm::dvec3(q.z, q.y, -q.x)
                      : turn == 2 ? glm::dvec3(-q.x, q.y, -q.z)
                                  : glm::dvec3(-q.z, q.y, q.x);
        }
        patches.emplace_back(4, 4, std::move(turned));
      }
    } else {
      // The mirror image across z = 0, its rows reversed to keep the winding.
      std::vector<glm::dvec3> mirrored(16);
      for (std::size_t i = 0; i < 4; ++i)
        for (std::size_t j = 0; j < 4; ++j) {
          const glm::dvec3& q = base[(3 - i) * 4 + j];
          mirrored[i * 4 + j] = {q.x, q.y, -q.z};
        }
      patches.emplace_back(4, 4, std::move(mirrored));
    }
  }
  return patches;
}

std::vector<BezierPatch<3>> teapot_patches(double size) {
  std::vector<std::array<float, 3>> points;
  for (const auto& c : teapot_points) points.push_back({c[0], c[1], c[2]});
  std::vector<std::array<int, 16>> indices;
  for (const auto& patch : teapot_patch_indices) {
    std::array<int, 16> row{};
    std::copy(std::begin(patch), std::end(patch), row.begin());
    indices.push_back(row);
  }
  return teaset_patches(points, indices, true, 1.575f, float(size));
}

Mesh glut_teapot(double size, GlutStyle style) {
  std::vector<int> poles;
  for (int p = 0; p < 32; ++p) poles.push_back(pole_normal_sign(p));
  return glut_teaset_mesh(teapot_patches(size), style, poles);
}

Mesh glut_teaset_mesh(const std::vector<BezierPatch<3>>& patches, GlutStyle style, std::span<const int> pole_signs) {
  const bool wire = style == GlutStyle::wire;
  const int n = wire ? wire_samples : solid_samples;
  Mesh mesh;
  for (std::size_t p = 0; p < patches.size(); ++p) {
    const BezierPatch<3>& patch = patches[p];
    const int pole = p < pole_signs.size() ? pole_signs[p] : 0;
    for (int r = 0; r < n; ++r) {
      const float u = float(r) / (float(n) - 1.f);
      for (int c = 0; c < n; ++c) {
        const float v = float(c) / (float(n) - 1.f);
        mesh.positions.push_back(glm::vec3(patch.evaluate(u, v)));
        // freeglut's normal is dP/dv x dP/du.
        glm::vec3 normal(glm::normalize(glm::cross(patch.partial_v(u, v), patch.partial_u(u, v))));
        if (pole != 0 && r == 0) normal = {0.f, float(pole), 0.f};
        mesh.normals.push_back(normal);
        if (!wire) mesh.texcoords.push_back({u, v});
      }
    }
  }
  const auto per_patch = std::uint32_t(n * n);
  const auto count = std::uint32_t(patches.size());
  const auto un = std::uint32_t(n);
  if (wire) {
    // First the lines of constant v across every patch, then those of constant u.
    for (std::uint32_t p = 0; p < count; ++p)
      for (std::uint32_t c = 0; c < un; ++c) {
        mesh.begin(Primitive::line_strip);
        for (std::uint32_t r = 0; r < un; ++r) mesh.indices.push_back(p * per_patch + r * un + c);
        mesh.ranges.back().count = un;
      }
    for (std::uint32_t p = 0; p < count; ++p)
      for (std::uint32_t r = 0; r < un; ++r) {
        mesh.begin(Primitive::line_strip);
        for (std::uint32_t c = 0; c < un; ++c) mesh.indices.push_back(p * per_patch + r * un + c);
        mesh.ranges.back().count = un;
      }
    return mesh;
  }
  mesh.begin(Primitive::triangles);
  for (std::uint32_t p = 0; p < count; ++p)
    for (std::uint32_t r = 0; r + 1 < un; ++r)
      for (std::uint32_t c = 0; c + 1 < un; ++c) {
        const std::uint32_t row1 = p * per_patch + r * un + c, row2 = row1 + un;
        for (std::uint32_t index : {row1, row2, row2 + 1, row1, row2 + 1, row1 + 1}) mesh.indices.push_back(index);
      }
  mesh.ranges.back().count = std::uint32_t(mesh.indices.size());
  return mesh;
}

}  // namespace glint::geometry
