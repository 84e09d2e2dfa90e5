// The planet object type: fBm elevation on an icosphere with oceans, land
// colours, clouds and a limb glow (docs/planets.md), drawn with its own
// materials [land, ocean, clouds, glow].
#include <glint/terrain/planet.h>

#include "builtin_types.h"

namespace glint::scene {
namespace {

Result<geometry::Mesh> build_planet(const ParamValues& v, BuildContext& ctx) {
  terrain::PlanetOptions options;
  options.radius = v.number("radius");
  options.dimension = v.number("dimension");
  options.seed = std::uint32_t(v.integer("seed"));
  options.ocean = v.number("ocean");
  options.snow_line = v.number("snowLine");
  options.relief = v.number("relief");
  options.subdivisions = int(v.integer("subdivisions"));
  options.clouds = v.number("clouds");
  options.atmosphere = v.boolean("atmosphere");
  auto planet = terrain::build_planet(options, ctx.eye, ctx.threads, {}, ctx.cancel);
  if (!planet) return planet.error();
  return std::move(planet->mesh);
}

}  // namespace

void register_planet_types(TypeRegistry& registry) {
  const terrain::PlanetOptions d;
  registry.add(
      {"planet",
       "a fractal planet: fBm elevation on an icosphere, oceans, snow, clouds and a limb glow (+y is north)",
       {{"radius", ParamKind::number, d.radius, 0, 1e12, true, {}, {}, "radius of the sea surface"},
        {"dimension", ParamKind::number, d.dimension, 2, 3, true, {}, {}, "surface fractal dimension D, 2 < D < 3"},
        {"seed", ParamKind::integer, d.seed, 0, 4294967295.0, false, {}, {}, "random seed"},
        {"ocean", ParamKind::number, d.ocean, 0, 1, false, {}, {}, "share of the surface area under water"},
        {"snowLine",
         ParamKind::number,
         d.snow_line,
         0,
         1,
         false,
         {},
         {},
         "snow line at the equator, as a share of the highest peak's height; it falls towards the poles"},
        {"relief",
         ParamKind::number,
         d.relief,
         0,
         0.5,
         false,
         {},
         {},
         "height of the highest peak above the sea, as a share of the radius"},
        {"subdivisions",
         ParamKind::integer,
         d.subdivisions,
         0,
         terrain::max_planet_subdivisions,
         false,
         {},
         {},
         "icosphere level: 10 * 4^n + 2 vertices"},
        {"clouds", ParamKind::number, d.clouds, 0, 1, false, {}, {}, "share of the sky covered by clouds (0: none)"},
        {"atmosphere", ParamKind::boolean, d.atmosphere, 0, 0, false, {}, {}, "draw the limb glow"}},
       build_planet});
}

}  // namespace glint::scene
