#pragma once
// Object types a scene can hold. Each type registers once, with its
// parameters (validated by shared code: see params.h) and a builder that
// turns validated values into a mesh. `glint mesh` uses the same registry.

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include <glint/core/result.h>
#include <glint/geometry/mesh.h>
#include <glint/scene/params.h>

namespace glint::scene {

// What a builder may read or update besides its parameters.
// Text an object asks to have written into the picture at a point of it.
struct Label {
  glm::vec3 position;  // object coordinates
  std::string text;
  glm::vec3 color{1, 1, 1};
};

struct BuildContext {
  glm::vec3 current_normal{0, 0, 1};  // OpenGL's current normal, carried from object to object
  std::string base_dir;               // for files named relative to the scene
  // Not empty: the folder no file may be read outside of (PrepareOptions::confine).
  std::string confine_to;
  std::vector<Label> labels;  // the object's labels; the renderer empties it per object
  // The camera's eye in the object's coordinates, set by the renderer before
  // each build (for geometry that faces the viewer: a planet's limb glow);
  // the default camera's eye otherwise.
  glm::vec3 eye{0, 0, 5};
  unsigned threads = 0;  // for builders that work in parallel (0 = all cores)
  // PrepareOptions::cancel: builders that take long (terrains, planets) stop
  // once it is set and return the error "cancelled".
  const std::atomic<bool>* cancel = nullptr;
};

struct ObjectType {
  std::string name;
  std::string summary;
  std::vector<ParamSpec> params;
  // Errors' `where` names the parameter (e.g. "slices"); the loader adds the object's path.
  std::function<Result<geometry::Mesh>(const ParamValues&, BuildContext&)> build;
  // Drawn with lighting off, in the material's diffuse colour (curves).
  bool unlit = false;
  // Its polygons wind clockwise around the side the type calls the front
  // (GL's evaluator meshes around dP/du x dP/dv): drawn with the scene's
  // front face reversed, as glFrontFace around the call would.
  bool clockwise = false;
};

class TypeRegistry {
 public:
  // Registers a type; a second type of the same name replaces the first.
  void add(ObjectType type);
  [[nodiscard]] const ObjectType* find(const std::string& name) const;
  [[nodiscard]] std::vector<std::string> names() const;

 private:
  std::vector<ObjectType> types_;
};

// Every built-in type: the GLU quadrics and the types later modules add.
const TypeRegistry& builtin_types();

// Validates `object`'s keys for `type` (all but the keys in `common_keys`,
// which the caller reads), filling defaults. Errors name `path`.key.
Result<ParamValues> read_params(const ObjectType& type, const Json& object, const std::string& path,
                                const std::vector<std::string>& common_keys);

// Largest number of vertices one object may generate (keeps hostile
// parameters from allocating without bound).
inline constexpr std::size_t max_object_vertices = std::size_t{1} << 24;

}  // namespace glint::scene
