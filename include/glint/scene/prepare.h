#pragma once
// The middle stage of drawing a scene: parse (loader.h) -> prepare -> draw
// (render.h). Preparing builds every object's mesh and reads every model and
// texture the scene names, so that every error is reported, with its key
// path, before a pixel is drawn; drawing then reads only what was prepared.

#include <atomic>
#include <cstddef>
#include <string>
#include <vector>

#include <glint/core/result.h>
#include <glint/geometry/mesh.h>
#include <glint/render/texture.h>
#include <glint/scene/description.h>
#include <glint/scene/registry.h>

namespace glint::scene {

// Largest number of vertices a whole scene may generate.
inline constexpr std::size_t max_scene_vertices = std::size_t{1} << 26;

struct PrepareOptions {
  unsigned threads = 0;                           // for builders that work in parallel (0: all cores)
  std::size_t max_vertices = max_scene_vertices;  // the whole scene's budget
  // Reading confined to one folder, for scenes from anyone (`glint render
  // --confine`, the server): a model or texture the scene names, and the
  // material libraries and textures a model names in turn, is refused when
  // it lies outside `confine_root` once "..", "." and symbolic links are
  // resolved (an absolute path, a "../" escape, a link leading out). The
  // error names the key's path and the file.
  bool confine = false;
  std::string confine_root;  // with `confine`: the folder to stay in; empty: the scene file's folder
  // Not null: once set (from any thread), preparing stops before the next
  // object, and within a terrain's or planet's build, and returns "cancelled".
  const std::atomic<bool>* cancel = nullptr;
};

// No texture: the value of PreparedObject's texture indices.
inline constexpr std::size_t no_texture = static_cast<std::size_t>(-1);

// One object of the description, ready to draw.
struct PreparedObject {
  geometry::Mesh mesh;
  std::vector<Label> labels;  // text to write at points of the object (object coordinates)
  bool unlit = false;         // drawn with lighting off (the type's ObjectType::unlit)
  bool clockwise = false;     // the front face reversed (the type's ObjectType::clockwise)
  // The scene material's texture, an index into PreparedScene::textures, or no_texture.
  std::size_t texture = no_texture;
  // For each of the mesh's own materials, its diffuse map (map_Kd) or
  // no_texture; a map that cannot be read leaves its material untextured,
  // with a line in PreparedScene::warnings.
  std::vector<std::size_t> material_textures;
};

struct PreparedScene {
  SceneDescription description;
  std::vector<PreparedObject> objects;    // one per description.objects, in the same order
  std::vector<render::Texture> textures;  // each image once, mipmapped, repeating, trilinear
  std::size_t vertices = 0;               // over all objects
  std::vector<std::string> warnings;      // model textures that could not be read (drawn untextured)
};

// Builds every object of `scene` with the registry's builders, in order (the
// current normal carries from one to the next, as in OpenGL), and reads every
// texture. An object that fails does not stop the others: the error returned
// is the first, naming FILE: objects[i].KEY, followed on the same line by the
// others ("; and 2 more: objects[4].file: ..."). Exceeding the vertex budget
// stops at once.
Result<PreparedScene> prepare_scene(SceneDescription scene, const PrepareOptions& options = {},
                                    const TypeRegistry& types = builtin_types());

}  // namespace glint::scene
