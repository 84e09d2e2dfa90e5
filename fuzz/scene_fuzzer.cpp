// libFuzzer target for the scene path: each input is parsed as a scene file
// (loader.h), prepared (every mesh built, every model and texture read) and
// drawn at a tiny size. Errors are expected answers; nothing may crash, hang,
// read out of bounds or allocate without bound, and an error's message must
// be one short line however long the input's strings are.
//
// What the loader accepts is bounded already (image sizes, tessellation
// counts, vertex budgets); the fuzzer bounds it further so that each input
// takes milliseconds: the picture is drawn at most 16 x 16 pixels with one
// sample, the scene's vertex budget is 2^16, and a scene whose objects ask for
// more work than a small scene would (counts over 64, terrains over 33
// samples a side, planets over 2 subdivisions) or that names a file outside
// the fuzzer's folder is parsed but not prepared.

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <glint/scene/loader.h>
#include <glint/scene/prepare.h>
#include <glint/scene/render.h>

namespace {

namespace scene = glint::scene;

void require(bool condition) {
  if (!condition) std::abort();
}

constexpr std::size_t max_message_bytes = 2000;

void check_message(const glint::Error& error) {
  const std::string message = error.message();
  require(message.size() <= max_message_bytes);
  require(message.find('\n') == std::string::npos);
}

// The folder scenes' relative file names are resolved against: FUZZ_SCENE_DIR,
// or the working directory.
const std::string& scene_dir() {
  static const std::string dir = [] {
    const char* from_environment = std::getenv("FUZZ_SCENE_DIR");
    return std::filesystem::absolute(from_environment != nullptr ? from_environment : ".").lexically_normal().string();
  }();
  return dir;
}

bool inside_scene_dir(const std::string& file) {
  const std::filesystem::path path = std::filesystem::path(scene_dir()) / file;
  const std::string normal = path.lexically_normal().string();
  return std::filesystem::path(file).is_relative() && normal.rfind(scene_dir() + "/", 0) == 0;
}

// Whether an object's parameters stay within a small scene's work.
bool small_object(const scene::SceneObject& object, const scene::ObjectType& type) {
  for (const scene::ParamSpec& spec : type.params) {
    if (spec.kind == scene::ParamKind::integer && spec.name != "seed") {
      const std::int64_t limit = spec.name == "size" ? 33 : spec.name == "subdivisions" ? 2 : 64;
      if (object.params.integer(spec.name) > limit) return false;
    }
    if (spec.kind == scene::ParamKind::vector && spec.name == "grid") {
      for (double steps : object.params.vector(spec.name))
        if (steps > 64) return false;
    }
    if (spec.kind == scene::ParamKind::number && (spec.name == "steps" || spec.name == "tolerance")) {
      // GLU's sampling: many samples per unit of parameter, or a tiny tolerance, is much work.
      const double value = object.params.number(spec.name);
      if (spec.name == "steps" ? value > 64 : value < 0.01) return false;
    }
    if (spec.kind == scene::ParamKind::string && spec.name == "file" && !inside_scene_dir(object.params.string("file")))
      return false;
  }
  return object.texture.empty() || inside_scene_dir(object.texture);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto parsed = scene::parse_scene(text, "fuzz.json", scene_dir());
  if (!parsed) {
    check_message(parsed.error());
    return 0;
  }
  for (const scene::SceneObject& object : parsed->objects) {
    const scene::ObjectType* type = scene::builtin_types().find(object.type);
    require(type != nullptr);  // the loader accepts only registered types
    if (!small_object(object, *type)) return 0;
  }
  scene::PrepareOptions prepare;
  prepare.threads = 1;
  prepare.max_vertices = std::size_t{1} << 16;
  auto prepared = scene::prepare_scene(*parsed, prepare);
  if (!prepared) {
    check_message(prepared.error());
    return 0;
  }
  require(prepared->objects.size() == parsed->objects.size());
  scene::RenderOptions options;
  options.width = std::min(parsed->image.width, 16);
  options.height = std::min(parsed->image.height, 16);
  options.samples = 1;
  options.threads = 1;
  auto image = scene::render_prepared(*prepared, options);
  if (!image) {
    check_message(image.error());
    return 0;
  }
  require(image->width == *options.width && image->height == *options.height);
  return 0;
}
