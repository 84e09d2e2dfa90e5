#include <glint/scene/prepare.h>

#include <filesystem>
#include <map>
#include <string>

#include <glint/core/image_file.h>
#include <glint/core/input_file.h>
#include <glint/core/text.h>
#include <glint/scene/render.h>

namespace glint::scene {
namespace {

// More errors than this are counted, not listed.
constexpr std::size_t max_listed_errors = 8;

std::string resolve(const std::string& base_dir, const std::string& file) {
  const std::filesystem::path p(file);
  return p.is_absolute() ? file : (std::filesystem::path(base_dir) / p).string();
}

// Reads each image once, as a mipmapped, repeating, trilinear texture.
class TextureLoader {
 public:
  explicit TextureLoader(std::vector<render::Texture>& textures) : textures_(textures) {}

  Result<std::size_t> load(const std::string& file) {
    // One name per image, whichever way a scene or a model's material spells it.
    std::error_code error;
    const std::filesystem::path absolute = std::filesystem::absolute(file, error);
    const std::string path = error ? file : absolute.lexically_normal().string();
    if (auto found = loaded_.find(path); found != loaded_.end()) return found->second;
    if (auto failed = failed_.find(path); failed != failed_.end()) return failed->second;
    auto image = read_image_rgba8(path);
    if (!image) return failed_.emplace(path, image.error()).first->second;
    render::Texture texture;
    texture.levels.push_back(std::move(*image));
    texture.generate_mipmaps();
    texture.min_filter = render::Filter::linear_mipmap_linear;
    texture.mag_filter = render::Filter::linear;
    textures_.push_back(std::move(texture));
    return loaded_[path] = textures_.size() - 1;
  }

 private:
  std::vector<render::Texture>& textures_;
  std::map<std::string, std::size_t> loaded_;
  std::map<std::string, Error> failed_;
};

// The first error, with the others after it on the same line.
Error combined(const std::vector<Error>& errors, const std::string& source) {
  Error first = with_location(errors.front(), source);
  if (errors.size() == 1) return first;
  first.what += "; and " + std::to_string(errors.size() - 1) + " more:";
  for (std::size_t i = 1; i < errors.size() && i <= max_listed_errors; ++i)
    first.what += (i == 1 ? " " : "; ") + errors[i].message();
  if (errors.size() > max_listed_errors + 1) first.what += "; ...";
  return first;
}

}  // namespace

Result<PreparedScene> prepare_scene(SceneDescription scene, const PrepareOptions& options, const TypeRegistry& types) {
  PreparedScene prepared;
  TextureLoader textures(prepared.textures);
  std::vector<Error> errors;
  BuildContext context;
  context.base_dir = scene.base_dir;
  context.threads = options.threads;
  context.cancel = options.cancel;
  if (options.confine) context.confine_to = options.confine_root.empty() ? scene.base_dir : options.confine_root;
  for (const SceneObject& object : scene.objects) {
    if (options.cancel != nullptr && options.cancel->load()) return make_error("cancelled");
    PreparedObject& out = prepared.objects.emplace_back();
    const ObjectType* type = types.find(object.type);
    if (type == nullptr) {
      errors.push_back(make_error("unknown object type " + double_quoted_excerpt(object.type), object.path + ".type"));
      continue;
    }
    out.unlit = type->unlit;
    out.clockwise = type->clockwise;
    context.labels.clear();
    context.eye = eye_in_object(scene.camera, object.transform);
    auto mesh = type->build(object.params, context);
    if (options.cancel != nullptr && options.cancel->load()) return make_error("cancelled");
    if (!mesh) {
      Error error = mesh.error();
      error.where = object.path + (error.where.empty() ? "" : "." + error.where);
      errors.push_back(std::move(error));
      continue;
    }
    prepared.vertices += mesh->positions.size();
    if (prepared.vertices > options.max_vertices) {
      errors.push_back(make_error("the scene generates more than " + std::to_string(options.max_vertices) + " vertices",
                                  object.path));
      return combined(errors, scene.source);
    }
    out.mesh = std::move(*mesh);
    out.labels = std::move(context.labels);
    if (!object.texture.empty()) {
      const std::string file = resolve(scene.base_dir, object.texture);
      if (!context.confine_to.empty() && !is_inside_folder(file, context.confine_to)) {
        errors.push_back(make_error(double_quoted_excerpt(object.texture, 1000) + " " +
                                        outside_confinement(context.confine_to, scene.base_dir, "the scene's folder"),
                                    object.path + ".material.texture"));
        continue;
      }
      auto texture = textures.load(file);
      if (texture)
        out.texture = *texture;
      else
        errors.push_back(with_location(texture.error(), object.path + ".material.texture"));
    }
    for (const geometry::MeshMaterial& material : out.mesh.materials) {
      std::size_t texture = no_texture;
      if (auto map = material.maps.find("map_Kd"); map != material.maps.end() && !out.mesh.texcoords.empty()) {
        if (auto loaded = textures.load(map->second.file))
          texture = *loaded;
        else
          prepared.warnings.push_back(loaded.error().message() + " (map_Kd of material '" + material.name +
                                      "'): drawn untextured");
      }
      out.material_textures.push_back(texture);
    }
  }
  if (!errors.empty()) return combined(errors, scene.source);
  prepared.description = std::move(scene);
  return prepared;
}

}  // namespace glint::scene
