#include <glint/scene/generated_views.h>

#include <cstdint>
#include <utility>

#include <glint/scene/registry.h>
#include <glint/scene/render.h>

namespace glint::scene {

SceneDescription terrain_view_scene(const terrain::TerrainLook& look, int width, int height, int samples) {
  SceneDescription s;
  s.source = "terrain view";
  s.base_dir = ".";
  s.image.width = width;
  s.image.height = height;
  s.image.background = glm::vec3(0.58f, 0.72f, 0.9f);
  s.image.samples = samples;
  const double e = look.extent, top = look.height_scale;
  s.camera.eye = glm::vec3(0, float(-1.15 * e), float(0.6 * e + top));
  s.camera.center = glm::vec3(0, float(0.05 * e), float(0.1 * top));
  s.camera.up = glm::vec3(0, 0, 1);
  s.camera.fovy = 45;
  s.camera.near = 0.02 * e;
  s.camera.far = 10 * e;
  s.shading = render::Shading::gouraud;
  s.lighting.model.ambient = glm::vec4(0.3f, 0.3f, 0.33f, 1);
  SceneLight sun;
  sun.light.position = glm::vec4(-0.6f, 0.35f, 0.7f, 0);
  sun.light.diffuse = glm::vec4(1.0f, 0.96f, 0.88f, 1);
  s.lights.push_back(sun);
  SceneObject object;
  object.type = "terrain";
  object.path = "terrain";
  s.objects.push_back(object);
  return s;
}

Result<Image8> render_terrain_view(geometry::Mesh mesh, const terrain::TerrainLook& look, int width, int height,
                                   int samples, unsigned threads, const std::atomic<bool>* cancel) {
  // The mesh is already built: the scene's one object hands it over.
  TypeRegistry types;
  types.add({"terrain", "the generated terrain", {}, [&mesh](const ParamValues&, BuildContext&) {
               return Result<geometry::Mesh>(std::move(mesh));
             }});
  RenderOptions options;
  options.threads = threads;
  options.cancel = cancel;
  return render_scene(terrain_view_scene(look, width, height, samples), options, types);
}

SceneDescription planet_scene(const terrain::PlanetOptions& o, int width, int height, int samples) {
  SceneDescription s;
  s.source = "glint planet";
  s.image.width = width;
  s.image.height = height;
  s.image.samples = samples;
  s.camera.eye = glm::vec3(0, float(o.radius * 1.1), float(o.radius * 3.6));
  s.camera.fovy = 36;
  s.camera.near = o.radius * 0.5;
  s.camera.far = o.radius * 10;
  s.lighting.model.ambient = glm::vec4(0.04f, 0.04f, 0.05f, 1);
  SceneLight sun;
  sun.light.position = glm::vec4(-1.0f, 0.35f, 0.55f, 0.0f);
  sun.light.diffuse = glm::vec4(1.0f, 0.97f, 0.92f, 1);
  s.lights.push_back(sun);
  SceneObject planet;
  planet.type = "planet";
  planet.path = "planet";
  ParamValues& p = planet.params;
  p.set("radius", o.radius);
  p.set("dimension", o.dimension);
  p.set("seed", std::int64_t(o.seed));
  p.set("ocean", o.ocean);
  p.set("snowLine", o.snow_line);
  p.set("relief", o.relief);
  p.set("subdivisions", std::int64_t(o.subdivisions));
  p.set("clouds", o.clouds);
  p.set("atmosphere", o.atmosphere);
  s.objects.push_back(planet);
  return s;
}

}  // namespace glint::scene
