#pragma once
// Scene files (docs/scene-format.md) -> validated SceneDescription.

#include <string>

#include <glint/core/result.h>
#include <glint/scene/description.h>
#include <glint/scene/registry.h>

namespace glint::scene {

// Reads and validates a scene file. Errors are "FILE:LINE:COLUMN" for JSON
// syntax and duplicate keys, "FILE" + the key's path (e.g. objects[2].slices)
// for bad values. Nothing is built or read besides the scene file: models and
// textures are read by prepare_scene (prepare.h).
Result<SceneDescription> load_scene(const std::string& path, const TypeRegistry& types = builtin_types());

// The same, from text; `name` is used in messages, `base_dir` for relative paths.
Result<SceneDescription> parse_scene(const std::string& text, const std::string& name, const std::string& base_dir,
                                     const TypeRegistry& types = builtin_types());

// The names of the shading models, as scene files and `glint render --shading` spell them.
const Choices<render::Shading>& shading_choices();

// Scene files larger than this, or whose arrays and objects nest deeper, are refused.
inline constexpr std::size_t max_scene_bytes = std::size_t{64} << 20;
inline constexpr int max_json_depth = 64;

}  // namespace glint::scene
