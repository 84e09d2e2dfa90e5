// A re-implementation of freeglut 3's shapes (fg_geometry.c), reproducing its
// float arithmetic (sin/cos tables computed as float(sin(double(float angle)))),
// its vertex arrays and its index arrays, so that the same triangles reach
// the rasterizer in the same order. Comments mark freeglut quirks kept on purpose.
#include <glint/geometry/glut_shapes.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include <glm/geometric.hpp>

namespace glint::geometry {
namespace {

constexpr double pi = 3.14159265358979323846;

struct CircleTable {
  std::vector<float> sin, cos;
};

// fghCircleTable: n + 1 samples of a circle (or half circle); a negative n runs clockwise.
CircleTable circle_table(int n, bool half_circle) {
  const int size = std::abs(n);
  const float angle = float(half_circle ? 1 : 2) * float(pi) / float(n == 0 ? 1 : n);
  CircleTable t{std::vector<float>(size + 1), std::vector<float>(size + 1)};
  t.sin[0] = 0.0f;
  t.cos[0] = 1.0f;
  for (int i = 1; i < size; ++i) {
    // C's sin() takes a double: the float product is widened, the result narrowed.
    t.sin[i] = float(std::sin(double(angle * float(i))));
    t.cos[i] = float(std::cos(double(angle * float(i))));
  }
  if (half_circle) {
    t.sin[size] = 0.0f;
    t.cos[size] = -1.0f;
  } else {
    t.sin[size] = t.sin[0];
    t.cos[size] = t.cos[0];
  }
  return t;
}

// A mesh over shared vertex arrays, with primitive runs appended by index.
class IndexedBuilder {
 public:
  std::uint32_t vertex(const glm::vec3& position, const glm::vec3& normal) {
    mesh_.positions.push_back(position);
    mesh_.normals.push_back(normal);
    return static_cast<std::uint32_t>(mesh_.positions.size() - 1);
  }
  void begin(Primitive type) { mesh_.begin(type); }
  void index(std::uint32_t i) {
    mesh_.indices.push_back(i);
    mesh_.ranges.back().count += 1;
  }
  Mesh finish() { return std::move(mesh_); }

 private:
  Mesh mesh_;
};

Status check_vertex_count(long long vertices, const char* shape) {
  if (vertices > glut_max_vertices)
    return make_error(std::string(shape) + " would have " + std::to_string(vertices) +
                      " vertices; freeglut indexes at most " + std::to_string(glut_max_vertices));
  return {};
}

}  // namespace

Polyhedron platonic_polyhedron(PlatonicSolid solid) {
  Polyhedron p;
  switch (solid) {
    case PlatonicSolid::tetrahedron: {
      const double r2 = std::sqrt(2.0), r6 = std::sqrt(6.0);
      p.vertices = {{1, 0, 0}, {-1.0 / 3, 2 * r2 / 3, 0}, {-1.0 / 3, -r2 / 3, r6 / 3}, {-1.0 / 3, -r2 / 3, -r6 / 3}};
      p.faces = {{1, 3, 2}, {0, 2, 3}, {0, 3, 1}, {0, 1, 2}};
      break;
    }
    case PlatonicSolid::cube:
      p.vertices = {{.5, .5, .5},   {-.5, .5, .5}, {-.5, -.5, .5}, {.5, -.5, .5},
                    {.5, -.5, -.5}, {.5, .5, -.5}, {-.5, .5, -.5}, {-.5, -.5, -.5}};
      p.faces = {{0, 1, 2, 3}, {0, 3, 4, 5}, {0, 5, 6, 1}, {1, 6, 7, 2}, {7, 4, 3, 2}, {4, 7, 6, 5}};
      break;
    case PlatonicSolid::octahedron:
      p.vertices = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
      p.faces = {{0, 1, 2}, {0, 5, 1}, {0, 2, 4}, {0, 4, 5}, {3, 2, 1}, {3, 1, 5}, {3, 4, 2}, {3, 5, 4}};
      break;
    case PlatonicSolid::dodecahedron: {
      // Two pentagons on each face of the cube (±1, ±1, ±1): golden ratio z, its inverse x.
      const double z = (1 + std::sqrt(5.0)) / 2, x = z - 1;
      p.vertices = {{0, z, x},    {-1, 1, 1},  {-x, 0, z},  {x, 0, z},  {1, 1, 1},  {0, z, -x},  {1, 1, -1},
                    {x, 0, -z},   {-x, 0, -z}, {-1, 1, -1}, {0, -z, x}, {1, -1, 1}, {-1, -1, 1}, {0, -z, -x},
                    {-1, -1, -1}, {1, -1, -1}, {z, -x, 0},  {z, x, 0},  {-z, x, 0}, {-z, -x, 0}};
      p.faces = {{0, 1, 2, 3, 4},    {5, 6, 7, 8, 9},      {10, 11, 3, 2, 12}, {13, 14, 8, 7, 15},
                 {3, 11, 16, 17, 4}, {2, 1, 18, 19, 12},   {7, 6, 17, 16, 15}, {8, 14, 19, 18, 9},
                 {17, 6, 5, 0, 4},   {16, 11, 10, 13, 15}, {18, 1, 0, 5, 9},   {19, 14, 13, 10, 12}};
      break;
    }
    case PlatonicSolid::icosahedron: {
      // Poles on the x axis; two rings of five at x = ±1/√5, radius 2/√5.
      const double a = 1 / std::sqrt(5.0), r = 2 / std::sqrt(5.0);
      p.vertices.push_back({1, 0, 0});
      for (int k = 0; k < 5; ++k) {
        const double angle = 2 * pi * k / 5;
        p.vertices.push_back({a, r * std::cos(angle), r * std::sin(angle)});
      }
      for (const double degrees : {180.0, 108.0, 36.0, -36.0, -108.0}) {
        const double angle = degrees * pi / 180;
        p.vertices.push_back({-a, r * std::cos(angle), r * std::sin(angle)});
      }
      p.vertices.push_back({-1, 0, 0});
      p.faces = {{0, 1, 2},  {0, 2, 3},   {0, 3, 4},  {0, 4, 5},  {0, 5, 1},  {1, 8, 2},  {2, 7, 3},
                 {3, 6, 4},  {4, 10, 5},  {5, 9, 1},  {1, 9, 8},  {2, 8, 7},  {3, 7, 6},  {4, 6, 10},
                 {5, 10, 9}, {11, 9, 10}, {11, 8, 9}, {11, 7, 8}, {11, 6, 7}, {11, 10, 6}};
      break;
    }
  }
  return p;
}

Polyhedron rhombic_dodecahedron() {
  Polyhedron p;
  const double h = std::sqrt(0.5);
  p.vertices = {{0, 0, 1},   {h, 0, .5}, {0, h, .5},  {-h, 0, .5}, {0, -h, .5},  {h, h, 0},    {-h, h, 0},
                {-h, -h, 0}, {h, -h, 0}, {h, 0, -.5}, {0, h, -.5}, {-h, 0, -.5}, {0, -h, -.5}, {0, 0, -1}};
  // A face joins two 4-valent vertices a quarter turn apart and the two
  // 3-valent vertices next to both (at the edge's length, √3/2, from each).
  const std::vector<int> four_valent = {0, 5, 6, 7, 8, 13};
  const std::vector<int> three_valent = {1, 2, 3, 4, 9, 10, 11, 12};
  const double edge2 = 0.75;
  for (std::size_t i = 0; i < four_valent.size(); ++i) {
    for (std::size_t j = i + 1; j < four_valent.size(); ++j) {
      const int a = four_valent[i], b = four_valent[j];
      if (std::abs(glm::dot(p.vertices[a], p.vertices[b])) > 1e-9) continue;  // opposite, not a quarter turn
      std::vector<int> between;
      for (int c : three_valent) {
        const double da = glm::dot(p.vertices[c] - p.vertices[a], p.vertices[c] - p.vertices[a]);
        const double db = glm::dot(p.vertices[c] - p.vertices[b], p.vertices[c] - p.vertices[b]);
        if (std::abs(da - edge2) < 1e-9 && std::abs(db - edge2) < 1e-9) between.push_back(c);
      }
      std::vector<int> face = {a, between[0], b, between[1]};
      const glm::dvec3 centre = p.vertices[a] + p.vertices[b];
      const glm::dvec3 turn = glm::cross(p.vertices[face[1]] - p.vertices[a], p.vertices[face[2]] - p.vertices[a]);
      if (glm::dot(turn, centre) < 0) std::swap(face[1], face[3]);  // counter-clockwise seen from outside
      p.faces.push_back(std::move(face));
    }
  }
  return p;
}

namespace {

// The index runs freeglut's cone and cylinder share, over vertex 0 (the
// base's centre), ring 1 (the base's rim) and side rings 2 .. stacks + 2,
// `slices` vertices each. Wire: a line per slice from the first side ring to
// the last, then a loop around each of the first `loops` side rings.
void add_wire_grid(IndexedBuilder& gl, std::uint32_t slices, int stacks, int loops) {
  gl.begin(Primitive::lines);
  for (std::uint32_t i = 0; i < slices; ++i) {
    gl.index(1 + i + slices);
    gl.index(1 + i + std::uint32_t(stacks + 1) * slices);
  }
  for (int i = 0; i < loops; ++i) {
    gl.begin(Primitive::line_loop);
    for (std::uint32_t j = 0; j < slices; ++j) gl.index(1 + std::uint32_t(i + 1) * slices + j);
  }
}

// Solid: the base as a strip alternating the centre and the rim, then a
// strip per stack between consecutive side rings, each closing its ring.
void add_base_and_side_strips(IndexedBuilder& gl, std::uint32_t slices, int stacks) {
  gl.begin(Primitive::triangle_strip);
  for (std::uint32_t j = 0; j < slices; ++j) {
    gl.index(0);
    gl.index(j + 1);
  }
  gl.index(0);
  gl.index(1);
  for (int i = 0; i < stacks; ++i) {
    const std::uint32_t offset = 1 + std::uint32_t(i + 1) * slices;
    gl.begin(Primitive::triangle_strip);
    for (std::uint32_t j = 0; j < slices; ++j) {
      gl.index(offset + j);
      gl.index(offset + j + slices);
    }
    gl.index(offset);
    gl.index(offset + slices);
  }
}

// freeglut's face normals: unit vectors towards the face's centre, except two
// quirks kept on purpose (lit without GL_NORMALIZE they are darker than GL's
// unit normals, as in freeglut).
enum class FaceNormal {
  unit,         // the Platonic solids but the icosahedron
  edge_cross,   // the icosahedron: the cross product of two edges (length 0.9578)
  face_centre,  // the rhombic dodecahedron: the face's centre itself (length √½)
};

// Flat-shaded faces of a polyhedron centred on the origin, each face's
// vertices with its own normal, as freeglut draws its polyhedra.
Mesh polyhedron_mesh(const Polyhedron& p, GlutStyle style, float scale, FaceNormal rule) {
  IndexedBuilder gl;
  std::vector<std::vector<std::uint32_t>> face_vertices;
  for (const auto& face : p.faces) {
    glm::dvec3 centre(0);
    for (int v : face) centre += p.vertices[v];
    // Every solid is centred on the origin: a face's normal points at its centre.
    glm::vec3 normal(glm::normalize(centre));
    if (rule == FaceNormal::edge_cross) {
      const glm::dvec3& a = p.vertices[face[0]];
      normal = glm::vec3(glm::cross(p.vertices[face[1]] - a, p.vertices[face[2]] - a));
    } else if (rule == FaceNormal::face_centre) {
      normal = glm::vec3(centre / double(face.size()));
    }
    std::vector<std::uint32_t> ids;
    for (int v : face) {
      glm::vec3 position(p.vertices[v]);
      if (scale != 1.0f) position *= scale;
      ids.push_back(gl.vertex(position, normal));
    }
    face_vertices.push_back(std::move(ids));
  }
  if (style == GlutStyle::wire) {
    for (const auto& ids : face_vertices) {
      gl.begin(Primitive::line_loop);
      for (auto id : ids) gl.index(id);
    }
    return gl.finish();
  }
  // freeglut's decompositions: quads {0,1,2, 0,2,3}, pentagons {0,1,2, 0,2,4, 4,2,3}.
  static constexpr int quad[] = {0, 1, 2, 0, 2, 3};
  static constexpr int pentagon[] = {0, 1, 2, 0, 2, 4, 4, 2, 3};
  gl.begin(Primitive::triangles);
  for (const auto& ids : face_vertices) {
    if (ids.size() == 3) {
      for (auto id : ids) gl.index(id);
    } else if (ids.size() == 4) {
      for (int k : quad) gl.index(ids[k]);
    } else {
      for (int k : pentagon) gl.index(ids[k]);
    }
  }
  return gl.finish();
}

}  // namespace

Mesh glut_platonic(PlatonicSolid solid, GlutStyle style, double size) {
  // freeglut scales only the cube, in float, and only when size != 1.
  const float scale = solid == PlatonicSolid::cube ? float(size) : 1.0f;
  const FaceNormal rule = solid == PlatonicSolid::icosahedron ? FaceNormal::edge_cross : FaceNormal::unit;
  return polyhedron_mesh(platonic_polyhedron(solid), style, scale, rule);
}

Mesh glut_rhombic_dodecahedron(GlutStyle style) {
  return polyhedron_mesh(rhombic_dodecahedron(), style, 1.0f, FaceNormal::face_centre);
}

Result<Mesh> glut_sphere(double radius, int slices, int stacks, GlutStyle style) {
  if (slices < 1 || stacks < 2) return make_error("glutSphere needs slices >= 1 and stacks >= 2");
  const long long vertex_count = (long long)slices * (stacks - 1) + 2;
  GLINT_TRY(check_vertex_count(vertex_count, "the sphere"));
  const auto r = float(radius);
  const CircleTable t1 = circle_table(-slices, false);
  const CircleTable t2 = circle_table(stacks, true);
  IndexedBuilder gl;
  gl.vertex({0.f, 0.f, r}, {0.f, 0.f, 1.f});
  for (int i = 1; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const float x = t1.cos[j] * t2.sin[i], y = t1.sin[j] * t2.sin[i], z = t2.cos[i];
      gl.vertex({x * r, y * r, z * r}, {x, y, z});
    }
  const auto last = std::uint32_t(vertex_count - 1);
  gl.vertex({0.f, 0.f, -r}, {0.f, 0.f, -1.f});
  const auto s = std::uint32_t(slices);

  if (style == GlutStyle::wire) {
    for (std::uint32_t i = 0; i < s; ++i) {
      gl.begin(Primitive::line_strip);
      gl.index(0);
      for (int j = 0; j < stacks - 1; ++j) gl.index(1 + i + std::uint32_t(j) * s);
      gl.index(last);
    }
    for (int i = 0; i < stacks - 1; ++i) {
      gl.begin(Primitive::line_loop);
      for (std::uint32_t j = 0; j < s; ++j) gl.index(1 + std::uint32_t(i) * s + j);
    }
    return gl.finish();
  }
  // One triangle strip per stack; the caps alternate rim vertices with the pole.
  gl.begin(Primitive::triangle_strip);
  for (std::uint32_t j = 0; j < s; ++j) {
    gl.index(j + 1);
    gl.index(0);
  }
  gl.index(1);
  gl.index(0);
  for (int i = 0; i < stacks - 2; ++i) {
    const std::uint32_t offset = 1 + std::uint32_t(i) * s;
    gl.begin(Primitive::triangle_strip);
    for (std::uint32_t j = 0; j < s; ++j) {
      gl.index(offset + j + s);
      gl.index(offset + j);
    }
    gl.index(offset + s);
    gl.index(offset);
  }
  const std::uint32_t offset = 1 + std::uint32_t(stacks - 2) * s;
  gl.begin(Primitive::triangle_strip);
  for (std::uint32_t j = 0; j < s; ++j) {
    gl.index(last);
    gl.index(offset + j);
  }
  gl.index(last);
  gl.index(offset);
  return gl.finish();
}

Result<Mesh> glut_cone(double base_radius, double height_value, int slices, int stacks, GlutStyle style) {
  if (slices < 1 || stacks < 1) return make_error("glutCone needs slices >= 1 and stacks >= 1");
  const long long vertex_count = (long long)slices * (stacks + 2) + 1;
  GLINT_TRY(check_vertex_count(vertex_count, "the cone"));
  const auto base = float(base_radius), height = float(height_value);
  float z = 0, r = base;
  const float z_step = height / float(stacks);
  const float r_step = base / float(stacks);
  // The sums are float; C's sqrt() and the division are double.
  const double slant = std::sqrt(double(height * height + base * base));
  const auto cosn = float(double(height) / slant);
  const auto sinn = float(double(base) / slant);
  const CircleTable t = circle_table(-slices, false);

  IndexedBuilder gl;
  gl.vertex({0.f, 0.f, z}, {0.f, 0.f, -1.f});
  // The base ring twice: once with the base's normal, then as the first side stack.
  for (int j = 0; j < slices; ++j) gl.vertex({t.cos[j] * r, t.sin[j] * r, z}, {0.f, 0.f, -1.f});
  for (int i = 0; i < stacks + 1; ++i) {
    for (int j = 0; j < slices; ++j)
      gl.vertex({t.cos[j] * r, t.sin[j] * r, z}, {t.cos[j] * cosn, t.sin[j] * cosn, sinn});
    z += z_step;
    r -= r_step;
  }
  const auto s = std::uint32_t(slices);
  if (style == GlutStyle::wire) {
    add_wire_grid(gl, s, stacks, stacks);
  } else {
    add_base_and_side_strips(gl, s, stacks);
  }
  return gl.finish();
}

Result<Mesh> glut_torus(double inner, double outer, int sides, int rings, GlutStyle style) {
  if (sides < 2 || rings < 2) return make_error("glutTorus needs sides >= 2 and rings >= 2");
  GLINT_TRY(check_vertex_count((long long)sides * rings, "the torus"));
  const auto iradius = float(inner), oradius = float(outer);
  const CircleTable psi = circle_table(rings, false);
  const CircleTable phi = circle_table(-sides, false);
  IndexedBuilder gl;
  for (int j = 0; j < rings; ++j)
    for (int i = 0; i < sides; ++i) {
      const float ring = oradius + phi.cos[i] * iradius;
      gl.vertex({psi.cos[j] * ring, psi.sin[j] * ring, phi.sin[i] * iradius},
                {psi.cos[j] * phi.cos[i], psi.sin[j] * phi.cos[i], phi.sin[i]});
    }
  const auto n_sides = std::uint32_t(sides), n_rings = std::uint32_t(rings);
  if (style == GlutStyle::wire) {
    for (std::uint32_t j = 0; j < n_rings; ++j) {
      gl.begin(Primitive::line_loop);
      for (std::uint32_t i = 0; i < n_sides; ++i) gl.index(j * n_sides + i);
    }
    for (std::uint32_t i = 0; i < n_sides; ++i) {
      gl.begin(Primitive::line_loop);
      for (std::uint32_t j = 0; j < n_rings; ++j) gl.index(j * n_sides + i);
    }
    return gl.finish();
  }
  for (std::uint32_t i = 0; i < n_sides; ++i) {
    // The last side wraps to side 0 (freeglut's ioff = -i).
    const std::uint32_t next = i == n_sides - 1 ? 0 : i + 1;
    gl.begin(Primitive::triangle_strip);
    for (std::uint32_t j = 0; j < n_rings; ++j) {
      gl.index(j * n_sides + i);
      gl.index(j * n_sides + next);
    }
    gl.index(i);
    gl.index(next);
  }
  return gl.finish();
}

Result<Mesh> glut_cylinder(double radius_value, double height_value, int slices, int stacks, GlutStyle style) {
  if (slices < 1 || stacks < 1) return make_error("glutCylinder needs slices >= 1 and stacks >= 1");
  const long long vertex_count = (long long)slices * (stacks + 3) + 2;
  GLINT_TRY(check_vertex_count(vertex_count, "the cylinder"));
  const auto radius = float(radius_value), height = float(height_value);
  const float z_step = height / float(stacks);
  const CircleTable t = circle_table(-slices, false);
  IndexedBuilder gl;
  float z = 0;
  // Each cap's ring has the cap's normal; the side rings have radial ones.
  gl.vertex({0.f, 0.f, 0.f}, {0.f, 0.f, -1.f});
  for (int j = 0; j < slices; ++j) gl.vertex({t.cos[j] * radius, t.sin[j] * radius, z}, {0.f, 0.f, -1.f});
  for (int i = 0; i < stacks + 1; ++i) {
    for (int j = 0; j < slices; ++j) gl.vertex({t.cos[j] * radius, t.sin[j] * radius, z}, {t.cos[j], t.sin[j], 0.f});
    z += z_step;
  }
  z -= z_step;  // freeglut steps back: the top ring sits at the sum of the steps, the top centre at height
  for (int j = 0; j < slices; ++j) gl.vertex({t.cos[j] * radius, t.sin[j] * radius, z}, {0.f, 0.f, 1.f});
  const auto last = gl.vertex({0.f, 0.f, height}, {0.f, 0.f, 1.f});
  const auto s = std::uint32_t(slices);
  if (style == GlutStyle::wire) {
    add_wire_grid(gl, s, stacks, stacks + 1);
    return gl.finish();
  }
  add_base_and_side_strips(gl, s, stacks);
  const std::uint32_t top = 1 + std::uint32_t(stacks + 2) * s;
  gl.begin(Primitive::triangle_strip);
  for (std::uint32_t j = 0; j < s; ++j) {
    gl.index(top + j);
    gl.index(last);
  }
  gl.index(top);
  gl.index(last);
  return gl.finish();
}

Result<Mesh> regular_polygon(int sides, double radius, GlutStyle style) {
  if (sides < 3) return make_error("a regular polygon needs at least 3 sides");
  if (sides > glut_max_vertices) return make_error("at most " + std::to_string(glut_max_vertices) + " sides");
  IndexedBuilder gl;
  gl.begin(style == GlutStyle::wire ? Primitive::line_loop : Primitive::polygon);
  for (int k = 0; k < sides; ++k) {
    const double angle = 2 * pi * k / sides;
    gl.index(gl.vertex({float(radius * std::cos(angle)), float(radius * std::sin(angle)), 0.f}, {0.f, 0.f, 1.f}));
  }
  return gl.finish();
}

}  // namespace glint::geometry
