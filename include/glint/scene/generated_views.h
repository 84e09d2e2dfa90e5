#pragma once
// The scenes that `glint terrain` and `glint planet` draw their generated
// worlds in, shared by the commands and the server's workbench so that both
// draw the same pictures.

#include <atomic>

#include <glint/core/image.h>
#include <glint/core/result.h>
#include <glint/geometry/mesh.h>
#include <glint/scene/description.h>
#include <glint/terrain/planet.h>
#include <glint/terrain/terrain_mesh.h>

namespace glint::scene {

// The terrain seen from the south, above its edge, lit by a low sun from the
// north-west; its one object has the type "terrain".
SceneDescription terrain_view_scene(const terrain::TerrainLook& look, int width, int height, int samples);

// terrain_view_scene drawn with `mesh` (a terrain_model's mesh) as its terrain.
// cancel: as RenderOptions::cancel.
Result<Image8> render_terrain_view(geometry::Mesh mesh, const terrain::TerrainLook& look, int width, int height,
                                   int samples, unsigned threads, const std::atomic<bool>* cancel = nullptr);

// The planet as examples/planets/planet.json spells it out: one "planet"
// object with the options as its parameters, a sun from the upper left.
SceneDescription planet_scene(const terrain::PlanetOptions& options, int width, int height, int samples);

}  // namespace glint::scene
