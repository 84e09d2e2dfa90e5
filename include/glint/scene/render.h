#pragma once
// The last stage of drawing a scene, parse (loader.h) -> prepare (prepare.h)
// -> draw: glint's pipeline issuing the same state and draw calls as the
// equivalent OpenGL 1.x program.

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include <glint/core/image.h>
#include <glint/core/result.h>
#include <glint/render/state.h>
#include <glint/scene/description.h>
#include <glint/scene/prepare.h>
#include <glint/scene/registry.h>

namespace glint::scene {

// A light moved (`glint render --light N --light-position X,Y,Z`, the
// scene viewer's dragged light): its position in world coordinates, or a
// directional light's direction (the scene's w is kept).
struct LightPlacement {
  std::size_t light = 0;  // index into the scene's lights
  glm::vec3 position{0};
};

// The camera moved about its centre of view (the scene viewer's mouse,
// `glint render --orbit --dolly --pan`). Unmoved, it is the scene's to the bit.
struct CameraMove {
  double yaw = 0, pitch = 0;    // degrees: yaw about the up vector, then pitch about the right one
  double dolly = 1;             // the eye's distance from the centre, times this
  double pan_x = 0, pan_y = 0;  // eye and centre moved along right and up, in units of that distance
  bool operator==(const CameraMove&) const = default;
};

// Command-line overrides of the scene file's settings.
struct RenderOptions {
  std::optional<int> width, height;
  std::optional<int> samples;
  std::optional<render::Shading> shading;  // replaces the scene's and every object's
  // Every object's polygons drawn as their edges, front and back
  // (glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)); lines and points as they are.
  bool wireframe = false;
  CameraMove camera;
  std::optional<float> shininess;       // replaces every material's, 0 to 128 (GL_SHININESS's range)
  std::vector<LightPlacement> lights;   // lights moved, applied in order
  unsigned threads = 0;                    // 0: all cores
  bool confine = false;                    // PrepareOptions::confine
  std::string confine_root;                // PrepareOptions::confine_root
  // Not null: gets a line for each model texture that could not be read
  // (its material is drawn untextured), so the caller can warn of it.
  std::vector<std::string>* warnings = nullptr;
  // Not null: once set (from any thread), the render returns the error
  // "cancelled" and no picture; render_scene passes it to the preparation
  // (PrepareOptions::cancel: between objects and inside terrains' and
  // planets' builds), and the draw looks at it before each object and,
  // within one, before each batch of its vertices, primitives or tiles
  // (render::draw's cancellable overload).
  const std::atomic<bool>* cancel = nullptr;
};

// Draws a prepared scene (prepare.h): no file is read and nothing is built here.
Result<Image8> render_prepared(const PreparedScene& scene, const RenderOptions& options = {});

// Prepares and draws a parsed scene, building with `types` on options.threads.
Result<Image8> render_scene(const SceneDescription& scene, const RenderOptions& options = {},
                            const TypeRegistry& types = builtin_types());

// The whole path in one call, from a scene file or from scene text (`name`
// for messages, `base_dir` for relative file names): parse, prepare, draw.
Result<Image8> render_scene_file(const std::string& path, const RenderOptions& options = {});
Result<Image8> render_scene_text(const std::string& text, const std::string& name, const std::string& base_dir,
                                 const RenderOptions& options = {});

// A model file's material (Wavefront MTL's fields) as OpenGL's: Ka ambient,
// Kd diffuse with d as alpha, Ks specular for illum >= 2, Ke emission, Ns
// shininess clamped to [0, 128].
render::Material gl_material(const geometry::MeshMaterial& material);

// The camera's eye in an object's coordinates (the inverse of its transform
// applied to the eye), as object types read it from BuildContext::eye.
glm::vec3 eye_in_object(const Camera& camera, const glm::mat4& transform);

// `camera` moved by `move`.
Camera moved_camera(const Camera& camera, const CameraMove& move);

// The camera's view (gluLookAt) and projection matrices for an image of the given aspect.
Result<glm::mat4> view_matrix(const Camera& camera);
glm::mat4 projection_matrix(const Camera& camera, double aspect);

}  // namespace glint::scene
