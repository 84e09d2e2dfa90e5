// GLUT's shapes: exact geometry of the Platonic solids, and the round shapes'
// vertices against freeglut's formulas.
#include <glint/geometry/glut_shapes.h>
#include <glint/geometry/quadrics.h>

#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace glint::geometry {
namespace {

constexpr double pi = 3.14159265358979323846;

struct SolidCase {
  PlatonicSolid solid;
  const char* name;
  int faces, edges_per_face, vertices;
  double circumradius;
};

const SolidCase solids[] = {
    {PlatonicSolid::tetrahedron, "tetrahedron", 4, 3, 4, 1.0},
    {PlatonicSolid::cube, "cube", 6, 4, 8, std::sqrt(3.0) / 2},
    {PlatonicSolid::octahedron, "octahedron", 8, 3, 6, 1.0},
    {PlatonicSolid::dodecahedron, "dodecahedron", 12, 5, 20, std::sqrt(3.0)},
    {PlatonicSolid::icosahedron, "icosahedron", 20, 3, 12, 1.0},
};

class Solid : public ::testing::TestWithParam<SolidCase> {};

// Faces recovered from the wire mesh (one GL_LINE_LOOP per face), vertices welded by position.
struct Topology {
  std::vector<glm::dvec3> vertices;
  std::vector<std::vector<int>> faces;
};
Topology topology(const Mesh& wire) {
  Topology t;
  std::map<std::tuple<float, float, float>, int> ids;
  for (const auto& range : wire.ranges) {
    EXPECT_EQ(range.type, Primitive::line_loop);
    std::vector<int> face;
    for (std::uint32_t k = 0; k < range.count; ++k) {
      const glm::vec3 p = wire.positions[wire.indices[range.first + k]];
      auto [it, added] = ids.try_emplace({p.x, p.y, p.z}, int(t.vertices.size()));
      if (added) t.vertices.push_back(glm::dvec3(p));
      face.push_back(it->second);
    }
    t.faces.push_back(face);
  }
  return t;
}

TEST_P(Solid, HasEulerCharacteristicTwoAndRegularFaces) {
  const SolidCase& c = GetParam();
  const Topology t = topology(glut_platonic(c.solid, GlutStyle::wire));
  std::set<std::pair<int, int>> edges;
  for (const auto& f : t.faces)
    for (std::size_t k = 0; k < f.size(); ++k)
      edges.insert({std::min(f[k], f[(k + 1) % f.size()]), std::max(f[k], f[(k + 1) % f.size()])});
  const int v = int(t.vertices.size()), e = int(edges.size()), f = int(t.faces.size());
  EXPECT_EQ(v, c.vertices);
  EXPECT_EQ(f, c.faces);
  EXPECT_EQ(v - e + f, 2);

  const double edge = glm::distance(t.vertices[edges.begin()->first], t.vertices[edges.begin()->second]);
  for (const auto& [a, b] : edges) EXPECT_NEAR(glm::distance(t.vertices[a], t.vertices[b]), edge, 2e-7);
  // Every interior angle of a regular p-gon is π (p − 2) / p.
  const double angle = pi * (c.edges_per_face - 2) / c.edges_per_face;
  for (const auto& face : t.faces) {
    ASSERT_EQ(int(face.size()), c.edges_per_face);
    for (std::size_t k = 0; k < face.size(); ++k) {
      const glm::dvec3 p = t.vertices[face[k]];
      const glm::dvec3 a = t.vertices[face[(k + face.size() - 1) % face.size()]] - p;
      const glm::dvec3 b = t.vertices[face[(k + 1) % face.size()]] - p;
      EXPECT_NEAR(std::acos(glm::dot(a, b) / (glm::length(a) * glm::length(b))), angle, 1e-6);
    }
  }
  for (const auto& p : t.vertices) EXPECT_NEAR(glm::length(p), c.circumradius, 2e-7);
}

TEST_P(Solid, HasOneOutwardNormalPerFace) {
  const Mesh solid = glut_platonic(GetParam().solid, GlutStyle::solid);
  ASSERT_EQ(solid.ranges.size(), 1u);
  EXPECT_EQ(solid.ranges[0].type, Primitive::triangles);
  for (std::uint32_t k = 0; k < solid.indices.size(); k += 3) {
    const glm::dvec3 a(solid.positions[solid.indices[k]]), b(solid.positions[solid.indices[k + 1]]),
        c(solid.positions[solid.indices[k + 2]]);
    const glm::dvec3 n(solid.normals[solid.indices[k]]);
    EXPECT_EQ(solid.normals[solid.indices[k]], solid.normals[solid.indices[k + 1]]);
    EXPECT_EQ(solid.normals[solid.indices[k]], solid.normals[solid.indices[k + 2]]);
    // Unit normals, except freeglut's icosahedron: edge × edge, of length edge² sin 60°.
    const double edge = glm::distance(a, b);
    const double length = GetParam().solid == PlatonicSolid::icosahedron ? edge * edge * std::sqrt(0.75) : 1.0;
    EXPECT_NEAR(glm::length(n), length, 1e-6);
    // Counter-clockwise seen from outside, along the face normal.
    const glm::dvec3 geometric = glm::normalize(glm::cross(b - a, c - a));
    EXPECT_NEAR(glm::dot(geometric, glm::normalize(n)), 1.0, 1e-6);
    EXPECT_GT(glm::dot(a + b + c, n), 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Glut, Solid, ::testing::ValuesIn(solids),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(GlutCube, SpansHalfTheSizeEachWay) {
  const Mesh cube = glut_platonic(PlatonicSolid::cube, GlutStyle::solid, 3.0);
  for (const auto& p : cube.positions)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(std::abs(p[c]), 1.5f);
  EXPECT_EQ(cube.indices.size(), 36u);  // six quads as two triangles each
}

TEST(GlutSolids, VerticesAreFreeglutsTable) {
  // Freeglut's literal values for a few vertices (fg_geometry.c), to float precision.
  const Polyhedron ico = platonic_polyhedron(PlatonicSolid::icosahedron);
  EXPECT_NEAR(ico.vertices[2].x, 0.447213595500, 1e-11);
  EXPECT_NEAR(ico.vertices[2].y, 0.276393202252, 1e-11);
  EXPECT_NEAR(ico.vertices[2].z, 0.850650808354, 1e-11);
  EXPECT_NEAR(ico.vertices[8].y, 0.723606797748, 1e-11);
  EXPECT_NEAR(ico.vertices[10].z, -0.850650808354, 1e-11);
  const Polyhedron tet = platonic_polyhedron(PlatonicSolid::tetrahedron);
  EXPECT_NEAR(tet.vertices[2].y, -0.471404520791, 1e-11);
  EXPECT_NEAR(tet.vertices[2].z, 0.816496580928, 1e-11);
  const Polyhedron dod = platonic_polyhedron(PlatonicSolid::dodecahedron);
  EXPECT_NEAR(dod.vertices[0].y, 1.61803398875, 1e-11);
  EXPECT_NEAR(dod.vertices[0].z, 0.61803398875, 1e-11);
}

TEST(GlutSphere, VerticesFollowFreeglutsFormula) {
  const int slices = 12, stacks = 7;
  const float r = 1.5f;
  auto sphere = glut_sphere(r, slices, stacks, GlutStyle::solid);
  ASSERT_TRUE(sphere);
  ASSERT_EQ(sphere->positions.size(), std::size_t(slices * (stacks - 1) + 2));
  EXPECT_EQ(sphere->positions.front(), glm::vec3(0, 0, r));
  EXPECT_EQ(sphere->positions.back(), glm::vec3(0, 0, -r));
  // Stack i at polar angle π i / stacks; slice j at azimuth −2π j / slices (clockwise).
  for (int i = 1; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const glm::vec3 p = sphere->positions[1 + (i - 1) * slices + j];
      const double theta = pi * i / stacks, phi = -2 * pi * j / slices;
      EXPECT_NEAR(p.x, r * std::cos(phi) * std::sin(theta), 1e-6);
      EXPECT_NEAR(p.y, r * std::sin(phi) * std::sin(theta), 1e-6);
      EXPECT_NEAR(p.z, r * std::cos(theta), 1e-6);
      EXPECT_NEAR(glm::length(sphere->normals[1 + (i - 1) * slices + j] * r - p), 0.0, 1e-6);
    }
  EXPECT_EQ(sphere->ranges.size(), std::size_t(stacks));
  for (const auto& range : sphere->ranges) {
    EXPECT_EQ(range.type, Primitive::triangle_strip);
    EXPECT_EQ(range.count, std::uint32_t(2 * (slices + 1)));
  }
  auto wire = glut_sphere(r, slices, stacks, GlutStyle::wire);
  ASSERT_TRUE(wire);
  EXPECT_EQ(wire->ranges.size(), std::size_t(slices + stacks - 1));
  EXPECT_FALSE(glut_sphere(1, 1, 1, GlutStyle::solid));
  EXPECT_FALSE(glut_sphere(1, 300, 300, GlutStyle::solid));  // over freeglut's 65535 vertices
}

TEST(GlutTorus, VerticesFollowFreeglutsFormula) {
  const int sides = 6, rings = 9;
  const double inner = 0.3, outer = 1.2;
  auto torus = glut_torus(inner, outer, sides, rings, GlutStyle::solid);
  ASSERT_TRUE(torus);
  ASSERT_EQ(torus->positions.size(), std::size_t(sides * rings));
  for (int j = 0; j < rings; ++j)
    for (int i = 0; i < sides; ++i) {
      const glm::vec3 p = torus->positions[j * sides + i];
      const double psi = 2 * pi * j / rings, phi = -2 * pi * i / sides;
      EXPECT_NEAR(p.x, std::cos(psi) * (outer + std::cos(phi) * inner), 1e-6);
      EXPECT_NEAR(p.y, std::sin(psi) * (outer + std::cos(phi) * inner), 1e-6);
      EXPECT_NEAR(p.z, std::sin(phi) * inner, 1e-6);
    }
  EXPECT_EQ(torus->ranges.size(), std::size_t(sides));
  auto wire = glut_torus(inner, outer, sides, rings, GlutStyle::wire);
  ASSERT_TRUE(wire);
  EXPECT_EQ(wire->ranges.size(), std::size_t(sides + rings));
}

TEST(GlutCone, VerticesFollowFreeglutsFormula) {
  const int slices = 8, stacks = 3;
  const double base = 1.0, height = 2.0;
  auto cone = glut_cone(base, height, slices, stacks, GlutStyle::solid);
  ASSERT_TRUE(cone);
  ASSERT_EQ(cone->positions.size(), std::size_t(slices * (stacks + 2) + 1));
  const double slant = std::sqrt(base * base + height * height);
  for (int i = 0; i <= stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const std::size_t k = 1 + std::size_t(slices) * (i + 1) + j;
      const double r = base * (1 - double(i) / stacks), z = height * i / stacks, phi = -2 * pi * j / slices;
      EXPECT_NEAR(cone->positions[k].x, r * std::cos(phi), 1e-6);
      EXPECT_NEAR(cone->positions[k].y, r * std::sin(phi), 1e-6);
      EXPECT_NEAR(cone->positions[k].z, z, 1e-6);
      EXPECT_NEAR(cone->normals[k].z, base / slant, 1e-7);
    }
  // The base: a fan of the centre and the rim, facing −z.
  for (int j = 0; j <= slices; ++j) EXPECT_EQ(cone->normals[j], glm::vec3(0, 0, -1));
}

TEST(GlutCylinder, VerticesFollowFreeglutsFormula) {
  const int slices = 6, stacks = 4;
  const double radius = 0.5, height = 3.0;
  auto cylinder = glut_cylinder(radius, height, slices, stacks, GlutStyle::solid);
  ASSERT_TRUE(cylinder);
  ASSERT_EQ(cylinder->positions.size(), std::size_t(slices * (stacks + 3) + 2));
  for (int i = 0; i <= stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const std::size_t k = 1 + std::size_t(slices) * (i + 1) + j;
      const double phi = -2 * pi * j / slices;
      EXPECT_NEAR(cylinder->positions[k].x, radius * std::cos(phi), 1e-6);
      EXPECT_NEAR(cylinder->positions[k].y, radius * std::sin(phi), 1e-6);
      EXPECT_NEAR(cylinder->positions[k].z, height * i / stacks, 1e-6);
      EXPECT_NEAR(cylinder->normals[k].x, std::cos(phi), 1e-6);
      EXPECT_EQ(cylinder->normals[k].z, 0.0f);
    }
  // The caps: the centres and their own rings, facing -z and +z.
  for (int j = 0; j <= slices; ++j) EXPECT_EQ(cylinder->normals[j], glm::vec3(0, 0, -1));
  const std::size_t top = cylinder->positions.size() - 1;
  EXPECT_EQ(cylinder->positions[top], glm::vec3(0, 0, 3));
  for (std::size_t k = top - slices; k <= top; ++k) EXPECT_EQ(cylinder->normals[k], glm::vec3(0, 0, 1));
  // Solid: a strip per cap and per stack, every one closing its ring.
  EXPECT_EQ(cylinder->ranges.size(), std::size_t(stacks + 2));
  for (const auto& range : cylinder->ranges) EXPECT_EQ(range.count, std::uint32_t(2 * (slices + 1)));
  auto wire = glut_cylinder(radius, height, slices, stacks, GlutStyle::wire);
  ASSERT_TRUE(wire);
  EXPECT_EQ(wire->ranges.size(), std::size_t(1 + stacks + 1));  // the slice lines, then a loop per ring
  EXPECT_FALSE(glut_cylinder(1, 1, 0, 1, GlutStyle::solid));
}

TEST(GlutRhombicDodecahedron, TwelveRhombiWithFreeglutsNormals) {
  const Polyhedron p = rhombic_dodecahedron();
  ASSERT_EQ(p.vertices.size(), 14u);
  ASSERT_EQ(p.faces.size(), 12u);
  for (const auto& face : p.faces) {
    ASSERT_EQ(face.size(), 4u);
    const glm::dvec3 centre =
        (p.vertices[face[0]] + p.vertices[face[1]] + p.vertices[face[2]] + p.vertices[face[3]]) / 4.0;
    for (int k = 0; k < 4; ++k) {  // equal sides of √3/2, diagonals crossing at the centre
      EXPECT_NEAR(glm::length(p.vertices[face[k]] - p.vertices[face[(k + 1) % 4]]), std::sqrt(0.75), 1e-12);
    }
    EXPECT_NEAR(glm::length((p.vertices[face[0]] + p.vertices[face[2]]) / 2.0 - centre), 0.0, 1e-12);
    const glm::dvec3 turn =
        glm::cross(p.vertices[face[1]] - p.vertices[face[0]], p.vertices[face[2]] - p.vertices[face[0]]);
    EXPECT_GT(glm::dot(turn, centre), 0.0);  // counter-clockwise seen from outside
  }
  const Mesh mesh = glut_rhombic_dodecahedron(GlutStyle::solid);
  ASSERT_EQ(mesh.positions.size(), 48u);
  for (const glm::vec3& n : mesh.normals) EXPECT_NEAR(glm::length(n), std::sqrt(0.5), 1e-6);
  EXPECT_EQ(mesh.indices.size(), 72u);  // 24 triangles
}

TEST(GluQuadrics, SphereAndCylinderVerticesFollowGlusFormulas) {
  // gluSphere: slice i at angle 2π i / slices from +y towards +x, stack j at polar angle π j / stacks.
  const int slices = 10, stacks = 6;
  const double r = 1.25;
  glm::vec3 current(0, 0, 1);
  QuadricStyle points;
  points.draw = DrawStyle::point;
  auto sphere = glu_sphere(r, slices, stacks, points, current);
  ASSERT_TRUE(sphere);
  ASSERT_EQ(sphere->positions.size(), std::size_t(slices * (stacks + 1)));
  for (int j = 0; j <= stacks; ++j)
    for (int i = 0; i < slices; ++i) {
      const glm::vec3 p = sphere->positions[std::size_t(j * slices + i)];
      const double a = 2 * pi * i / slices, b = pi * j / stacks;
      EXPECT_NEAR(p.x, r * std::sin(a) * std::sin(b), 1e-6);
      EXPECT_NEAR(p.y, r * std::cos(a) * std::sin(b), 1e-6);
      EXPECT_NEAR(p.z, r * std::cos(b), 1e-6);
    }
  // gluCylinder: radius from base to top linearly along z in [0, height].
  auto cylinder = glu_cylinder(1.0, 0.5, 2.0, slices, 4, points, current);
  ASSERT_TRUE(cylinder);
  for (int i = 0; i < slices; ++i)
    for (int j = 0; j <= 4; ++j) {
      const glm::vec3 p = cylinder->positions[std::size_t(i * 5 + j)];
      const double a = 2 * pi * i / slices, radius = 1.0 - 0.5 * j / 4;
      EXPECT_NEAR(p.x, radius * std::sin(a), 1e-6);
      EXPECT_NEAR(p.y, radius * std::cos(a), 1e-6);
      EXPECT_NEAR(p.z, 2.0 * j / 4, 1e-6);
    }
}

TEST(RegularPolygon, HasEqualSidesOnItsCircle) {
  for (int n : {3, 5, 8, 17}) {
    auto polygon = regular_polygon(n, 2.0, GlutStyle::solid);
    ASSERT_TRUE(polygon);
    ASSERT_EQ(polygon->positions.size(), std::size_t(n));
    EXPECT_EQ(polygon->ranges[0].type, Primitive::polygon);
    const double side = 2 * 2.0 * std::sin(pi / n);
    for (int k = 0; k < n; ++k) {
      EXPECT_NEAR(glm::length(polygon->positions[k]), 2.0, 1e-6);
      EXPECT_NEAR(glm::distance(polygon->positions[k], polygon->positions[(k + 1) % n]), side, 1e-6);
      EXPECT_NEAR(std::atan2(polygon->positions[k].y, polygon->positions[k].x), std::remainder(2 * pi * k / n, 2 * pi),
                  1e-6);
    }
  }
  EXPECT_FALSE(regular_polygon(2, 1, GlutStyle::solid));
}

}  // namespace
}  // namespace glint::geometry
