// GLUT's object types: the five Platonic solids, the teapot, the torus and
// the cone (glutSolid*, or glutWire* with "style": "line"), and regular polygons.
#include <string>

#include <glint/geometry/glut_shapes.h>
#include <glint/geometry/teapot.h>

#include "builtin_types.h"

namespace glint::scene {
namespace {

using geometry::GlutStyle;
using geometry::PlatonicSolid;

constexpr double max_count = 100000;

ParamSpec style_param() {
  return choice_param<GlutStyle>("style", "fill", {{"fill", GlutStyle::solid}, {"line", GlutStyle::wire}},
                                 "fill: glutSolid*, line: glutWire*");
}
ParamSpec count(const std::string& name, double default_value, double min, const std::string& help) {
  return {name, ParamKind::integer, default_value, min, max_count, false, {}, {}, help};
}
ParamSpec length(const std::string& name, double default_value, const std::string& help) {
  return {name, ParamKind::number, default_value, 0, 1e12, true, {}, {}, help};
}
GlutStyle style_of(const ParamValues& v) { return v.choice<GlutStyle>("style"); }

// GLUT shape errors concern the tessellation counts: report them on `key`.
Result<geometry::Mesh> on_key(Result<geometry::Mesh> mesh, const std::string& key) {
  if (!mesh) return make_error(mesh.error().what, key);
  return mesh;
}

void add_solid(TypeRegistry& registry, const std::string& name, PlatonicSolid solid, const std::string& summary) {
  registry.add({name, summary, {style_param()}, [solid](const ParamValues& v, BuildContext&) -> Result<geometry::Mesh> {
                  return geometry::glut_platonic(solid, style_of(v));
                }});
}

}  // namespace

void register_solid_types(TypeRegistry& registry) {
  add_solid(registry, "tetrahedron", PlatonicSolid::tetrahedron, "glutSolidTetrahedron: circumradius 1");
  add_solid(registry, "octahedron", PlatonicSolid::octahedron, "glutSolidOctahedron: circumradius 1");
  add_solid(registry, "dodecahedron", PlatonicSolid::dodecahedron, "glutSolidDodecahedron: circumradius sqrt(3)");
  add_solid(registry, "icosahedron", PlatonicSolid::icosahedron, "glutSolidIcosahedron: circumradius 1");
  registry.add({"cube",
                "glutSolidCube: a cube spanning -size/2 .. size/2",
                {length("size", 1, "edge length"), style_param()},
                [](const ParamValues& v, BuildContext&) -> Result<geometry::Mesh> {
                  return geometry::glut_platonic(PlatonicSolid::cube, style_of(v), v.number("size"));
                }});
  registry.add({"teapot",
                "glutSolidTeapot: the Utah teapot from Newell's 32 Bezier patches",
                {length("size", 1, "glutSolidTeapot's size"), style_param()},
                [](const ParamValues& v, BuildContext&) -> Result<geometry::Mesh> {
                  return geometry::glut_teapot(v.number("size"), style_of(v));
                }});
  registry.add(
      {"torus",
       "glutSolidTorus: a torus around the z axis",
       {length("innerRadius", 0.25, "radius of the tube"), length("outerRadius", 1, "radius of the tube's centre line"),
        count("sides", 16, 2, "subdivisions around the tube"), count("rings", 32, 2, "subdivisions around the z axis"),
        style_param()},
       [](const ParamValues& v, BuildContext&) -> Result<geometry::Mesh> {
         return on_key(geometry::glut_torus(v.number("innerRadius"), v.number("outerRadius"), int(v.integer("sides")),
                                            int(v.integer("rings")), style_of(v)),
                       "rings");
       }});
  registry.add({"cone",
                "glutSolidCone: base circle at z = 0, apex at z = height",
                {length("base", 1, "radius of the base"), length("height", 2, "height along z"),
                 count("slices", 32, 2, "subdivisions around the z axis"),
                 count("stacks", 8, 1, "subdivisions along the z axis"), style_param()},
                [](const ParamValues& v, BuildContext&) -> Result<geometry::Mesh> {
                  return on_key(geometry::glut_cone(v.number("base"), v.number("height"), int(v.integer("slices")),
                                                    int(v.integer("stacks")), style_of(v)),
                                "stacks");
                }});
  registry.add({"regularPolygon",
                "a regular polygon in the z = 0 plane, vertex k at angle 2 pi k / sides",
                {{"sides", ParamKind::integer, 6, 3, geometry::glut_max_vertices, false, {}, {}, "number of sides"},
                 length("radius", 1, "circumradius"),
                 style_param()},
                [](const ParamValues& v, BuildContext&) -> Result<geometry::Mesh> {
                  return on_key(geometry::regular_polygon(int(v.integer("sides")), v.number("radius"), style_of(v)),
                                "sides");
                }});
}

}  // namespace glint::scene
