#include <glint/scene/loader.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <optional>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <glint/core/file.h>
#include <glint/core/text.h>
#include <glint/render/framebuffer.h>

namespace glint::scene {
namespace {

// nlohmann's parser keeps the last of two equal keys in an object; a scene
// with one is refused instead. The parser's callback sees every key in text
// order but not where it is, so keys are numbered here and found in the text
// (key_offsets) only when a duplicate needs its places reported.
class DuplicateKeyFinder {
 public:
  struct Duplicate {
    std::string key;
    std::size_t first = 0, second = 0;  // the keys' numbers in text order
  };

  Json::parser_callback_t callback() {
    return [this](int, Json::parse_event_t event, Json& parsed) {
      if (event == Json::parse_event_t::object_start) {
        open_.emplace_back();
      } else if (event == Json::parse_event_t::object_end) {
        open_.pop_back();
      } else if (event == Json::parse_event_t::key) {
        const std::size_t number = keys_++;
        auto [at, inserted] = open_.back().emplace(parsed.get<std::string>(), number);
        if (!inserted && !duplicate_) duplicate_ = Duplicate{at->first, at->second, number};
      }
      return true;
    };
  }
  [[nodiscard]] const std::optional<Duplicate>& first_duplicate() const { return duplicate_; }

 private:
  std::vector<std::map<std::string, std::size_t>> open_;  // each open object's keys and their numbers
  std::size_t keys_ = 0;
  std::optional<Duplicate> duplicate_;
};

// The byte offsets of every object key in well-formed JSON text, in order: a
// key is a string followed, after white space, by a colon.
std::vector<std::size_t> key_offsets(const std::string& text) {
  std::vector<std::size_t> offsets;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '"') continue;
    const std::size_t start = i;
    for (++i; i < text.size() && text[i] != '"'; ++i)
      if (text[i] == '\\') ++i;
    std::size_t next = i + 1;
    while (next < text.size() && (text[next] == ' ' || text[next] == '\t' || text[next] == '\n' || text[next] == '\r'))
      ++next;
    if (next < text.size() && text[next] == ':') offsets.push_back(start);
  }
  return offsets;
}

// Where the text's arrays and objects first nest deeper than `limit`, if they
// do (strings skipped); deeper values are refused before parsing, as copying
// and destroying them recurses once per level.
std::optional<std::size_t> too_deep_at(const std::string& text, int limit) {
  int depth = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"') {
      for (++i; i < text.size() && text[i] != '"'; ++i)
        if (text[i] == '\\') ++i;
    } else if (c == '[' || c == '{') {
      if (++depth > limit) return i;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return std::nullopt;
}

constexpr int max_lights = 64;
constexpr std::size_t max_objects = 100000;

glm::vec4 to_vec4(const std::vector<float>& v, float fourth) {
  return {v[0], v[1], v[2], v.size() > 3 ? v[3] : fourth};
}

Status read_color(FieldReader& fields, const std::string& key, glm::vec4& out) {
  if (!fields.has(key)) return {};
  std::vector<float> v;
  GLINT_TRY(fields.vec4(key, v, {3, 4}));
  out = to_vec4(v, 1.0f);
  return {};
}

Status read_vec3(FieldReader& fields, const std::string& key, glm::vec3& out) {
  if (!fields.has(key)) return {};
  std::vector<float> v;
  GLINT_TRY(fields.vec4(key, v, {3}));
  out = {v[0], v[1], v[2]};
  return {};
}

// A material as a scene gives it: GL's material, and an optional texture.
struct SceneMaterial {
  render::Material material;
  std::string texture;
};

Result<SceneMaterial> read_material(const Json& json, const std::string& path) {
  auto fields = FieldReader::open(json, path);
  if (!fields) return fields.error();
  SceneMaterial scene_material;
  render::Material& m = scene_material.material;
  GLINT_TRY(read_color(*fields, "ambient", m.ambient));
  GLINT_TRY(read_color(*fields, "diffuse", m.diffuse));
  GLINT_TRY(read_color(*fields, "specular", m.specular));
  GLINT_TRY(read_color(*fields, "emission", m.emission));
  GLINT_TRY(fields->number("shininess", m.shininess, 0, 128));
  GLINT_TRY(fields->string("texture", scene_material.texture));
  if (fields->has("texture") && scene_material.texture.empty())
    return make_error("expected the name of an image file", path + ".texture");
  GLINT_TRY(fields->finish());
  return scene_material;
}

Result<SceneMaterial> material_reference(const Json& value, const std::string& path,
                                         const std::map<std::string, SceneMaterial>& named) {
  if (value.is_string()) {
    auto it = named.find(value.get<std::string>());
    if (it == named.end()) {
      std::vector<std::string> names;
      for (const auto& [name, m] : named) names.push_back(name);
      return make_error("no material named " + double_quoted_excerpt(value.get_ref<const std::string&>()) +
                            (names.empty() ? std::string(" (the scene defines none)")
                                           : " (the scene defines " + join_choices(names) + ")"),
                        path);
    }
    return it->second;
  }
  return read_material(value, path);
}

Result<glm::mat4> read_transform(const Json& json, const std::string& path) {
  if (!json.is_array()) return make_error("expected an array of transforms, got " + describe_json(json), path);
  glm::mat4 m(1.0f);
  for (std::size_t i = 0; i < json.size(); ++i) {
    const std::string item_path = path + "[" + std::to_string(i) + "]";
    auto fields = FieldReader::open(json[i], item_path);
    if (!fields) return fields.error();
    std::vector<float> v;
    if (fields->has("translate")) {
      GLINT_TRY(fields->vec4("translate", v, {3}));
      m = glm::translate(m, glm::vec3(v[0], v[1], v[2]));
    } else if (fields->has("rotate")) {
      GLINT_TRY(fields->vec4("rotate", v, {4}));
      const glm::vec3 axis(v[1], v[2], v[3]);
      if (glm::length(axis) == 0) return make_error("rotation axis has zero length", item_path + ".rotate");
      m = glm::rotate(m, glm::radians(v[0]), glm::normalize(axis));
    } else if (fields->has("scale")) {
      GLINT_TRY(fields->vec4("scale", v, {3}));
      m = glm::scale(m, glm::vec3(v[0], v[1], v[2]));
    } else {
      return make_error("expected one of \"translate\", \"rotate\" or \"scale\"", item_path);
    }
    GLINT_TRY(fields->finish());
  }
  return m;
}

Status read_image(FieldReader& top, ImageSettings& image) {
  const Json* json = top.take("image");
  if (json == nullptr) return {};
  auto fields = FieldReader::open(*json, "image");
  if (!fields) return fields.error();
  GLINT_TRY(fields->integer("width", image.width, 1, render::max_image_side));
  GLINT_TRY(fields->integer("height", image.height, 1, render::max_image_side));
  GLINT_TRY(fields->integer("samples", image.samples, 1, render::max_samples_per_side));
  if (fields->has("background")) {
    std::vector<float> v;
    GLINT_TRY(fields->vec4("background", v, {3, 4}));
    for (std::size_t i = 0; i < 3; ++i) {
      if (v[i] < 0 || v[i] > 1)
        return make_error("expected components in [0, 1], got " + std::to_string(v[i]), "image.background");
    }
    image.background = {v[0], v[1], v[2]};
  }
  return fields->finish();
}

Status read_camera(FieldReader& top, Camera& camera) {
  const Json* json = top.take("camera");
  if (json == nullptr) return {};
  auto fields = FieldReader::open(*json, "camera");
  if (!fields) return fields.error();
  GLINT_TRY(read_vec3(*fields, "eye", camera.eye));
  GLINT_TRY(read_vec3(*fields, "center", camera.center));
  GLINT_TRY(read_vec3(*fields, "up", camera.up));
  if (fields->has("ortho")) {
    if (fields->has("fovy") || fields->has("near") || fields->has("far"))
      return make_error("give either \"ortho\" or \"fovy\"/\"near\"/\"far\", not both", "camera");
    std::vector<float> v;
    GLINT_TRY(fields->vec4("ortho", v, {6}));
    if (v[0] == v[1] || v[2] == v[3] || v[4] == v[5])
      return make_error("left/right, bottom/top and near/far must differ (glOrtho)", "camera.ortho");
    camera.orthographic = true;
    for (int i = 0; i < 6; ++i) camera.ortho[i] = v[i];
  } else {
    GLINT_TRY(fields->number("fovy", camera.fovy, 0, 180, true));
    if (camera.fovy >= 180) return make_error("expected a number in (0, 180), got 180", "camera.fovy");
    GLINT_TRY(fields->number("near", camera.near, 0, 1e30, true));
    GLINT_TRY(fields->number("far", camera.far, 0, 1e30, true));
    if (camera.far <= camera.near) return make_error("far must be greater than near", "camera.far");
  }
  GLINT_TRY(fields->finish());
  auto view = look_at(camera.eye, camera.center, camera.up);
  if (!view) return view.error();
  return {};
}

Status read_lighting(FieldReader& top, LightingSettings& lighting) {
  const Json* json = top.take("lighting");
  if (json == nullptr) return {};
  auto fields = FieldReader::open(*json, "lighting");
  if (!fields) return fields.error();
  GLINT_TRY(fields->boolean("enabled", lighting.enabled));
  GLINT_TRY(read_color(*fields, "ambient", lighting.model.ambient));
  GLINT_TRY(fields->boolean("localViewer", lighting.model.local_viewer));
  GLINT_TRY(fields->boolean("twoSided", lighting.model.two_sided));
  GLINT_TRY(
      fields->choice("specular", lighting.model.specular,
                     {{"halfway", render::SpecularModel::halfway}, {"reflection", render::SpecularModel::reflection}}));
  GLINT_TRY(fields->choice("flatPoint", lighting.flat_point,
                           {{"provoking", render::FlatPoint::provoking}, {"centroid", render::FlatPoint::centroid}}));
  return fields->finish();
}

Result<SceneLight> read_light(const Json& json, const std::string& path) {
  auto fields = FieldReader::open(json, path);
  if (!fields) return fields.error();
  SceneLight scene_light;
  render::Light& l = scene_light.light;
  GLINT_TRY(read_color(*fields, "ambient", l.ambient));
  GLINT_TRY(read_color(*fields, "diffuse", l.diffuse));
  GLINT_TRY(read_color(*fields, "specular", l.specular));
  if (fields->has("position")) {
    std::vector<float> v;
    GLINT_TRY(fields->vec4("position", v, {3, 4}));
    l.position = to_vec4(v, 1.0f);
  }
  if (fields->has("attenuation")) {
    std::vector<float> v;
    GLINT_TRY(fields->vec4("attenuation", v, {3}));
    if (v[0] < 0 || v[1] < 0 || v[2] < 0)
      return make_error("attenuation factors must not be negative", path + ".attenuation");
    if (v[0] == 0 && v[1] == 0 && v[2] == 0)
      return make_error("attenuation factors must not all be zero", path + ".attenuation");
    l.constant_attenuation = v[0];
    l.linear_attenuation = v[1];
    l.quadratic_attenuation = v[2];
  }
  GLINT_TRY(read_vec3(*fields, "spotDirection", l.spot_direction));
  GLINT_TRY(fields->number("spotExponent", l.spot_exponent, 0, 128));
  GLINT_TRY(fields->number("spotCutoff", l.spot_cutoff, 0, 180));
  if (l.spot_cutoff > 90 && l.spot_cutoff != 180)
    return make_error(
        "expected a number in [0, 90] or 180 (OpenGL's GL_SPOT_CUTOFF), got " + std::to_string(l.spot_cutoff),
        path + ".spotCutoff");
  if (l.spot_cutoff != 180 && glm::length(l.spot_direction) == 0)
    return make_error("spot direction has zero length", path + ".spotDirection");
  GLINT_TRY(fields->finish());
  return scene_light;
}

Result<SceneObject> read_object(const Json& json, const std::string& path, const TypeRegistry& types,
                                const std::map<std::string, SceneMaterial>& materials) {
  auto fields = FieldReader::open(json, path);
  if (!fields) return fields.error();
  SceneObject object;
  object.path = path;
  const Json* type = fields->take("type");
  if (type == nullptr) return make_error("missing required key \"type\"", path);
  if (!type->is_string()) return make_error("expected a type name, got " + describe_json(*type), path + ".type");
  object.type = type->get<std::string>();
  const ObjectType* spec = types.find(object.type);
  if (spec == nullptr)
    return make_error("unknown object type " + double_quoted_excerpt(object.type) +
                          " (known types: " + join_choices(types.names()) + ")",
                      path + ".type");
  if (const Json* m = fields->take("material")) {
    auto material = material_reference(*m, path + ".material", materials);
    if (!material) return material.error();
    object.front_material = object.back_material = material->material;
    object.texture = material->texture;
    object.has_material = true;
  }
  if (const Json* m = fields->take("backMaterial")) {
    auto material = material_reference(*m, path + ".backMaterial", materials);
    if (!material) return material.error();
    object.back_material = material->material;
  }
  if (const Json* t = fields->take("transform")) {
    auto transform = read_transform(*t, path + ".transform");
    if (!transform) return transform.error();
    object.transform = *transform;
  }
  if (fields->has("shading")) {
    render::Shading shading{};
    GLINT_TRY(fields->choice("shading", shading, shading_choices()));
    object.shading = shading;
  }
  auto params = read_params(*spec, json, path, {"type", "material", "backMaterial", "transform", "shading"});
  if (!params) return params.error();
  object.params = std::move(*params);
  return object;
}

Result<SceneDescription> parse_json_scene(const Json& root, const TypeRegistry& types) {
  auto top = FieldReader::open(root, "");
  if (!top) return make_error("a scene must be a JSON object, got " + describe_json(root));
  SceneDescription scene;
  if (const Json* version = top->take("version")) {
    if (*version != 1)
      return make_error("unsupported scene version " + describe_json(*version) + " (this is 1)", "version");
  }
  GLINT_TRY(read_image(*top, scene.image));
  GLINT_TRY(read_camera(*top, scene.camera));
  GLINT_TRY(top->choice("shading", scene.shading, shading_choices()));
  GLINT_TRY(read_lighting(*top, scene.lighting));
  GLINT_TRY(top->choice(
      "cullFace", scene.cull_face,
      {{"back", render::Face::back}, {"front", render::Face::front}, {"frontAndBack", render::Face::front_and_back}}));
  scene.cull = root.contains("cullFace");
  GLINT_TRY(top->choice("frontFace", scene.front_face, {{"ccw", render::Winding::ccw}, {"cw", render::Winding::cw}}));

  if (const Json* lights = top->take("lights")) {
    if (!lights->is_array()) return make_error("expected an array of lights, got " + describe_json(*lights), "lights");
    if (lights->size() > max_lights)
      return make_error("at most " + std::to_string(max_lights) + " lights, got " + std::to_string(lights->size()),
                        "lights");
    for (std::size_t i = 0; i < lights->size(); ++i) {
      auto light = read_light((*lights)[i], "lights[" + std::to_string(i) + "]");
      if (!light) return light.error();
      scene.lights.push_back(*light);
    }
  }
  std::map<std::string, SceneMaterial> materials;
  if (const Json* named = top->take("materials")) {
    if (!named->is_object())
      return make_error("expected an object of named materials, got " + describe_json(*named), "materials");
    for (auto it = named->begin(); it != named->end(); ++it) {
      auto material = read_material(it.value(), "materials." + key_in_path(it.key()));
      if (!material) return material.error();
      materials[it.key()] = *material;
    }
  }
  if (const Json* objects = top->take("objects")) {
    if (!objects->is_array())
      return make_error("expected an array of objects, got " + describe_json(*objects), "objects");
    if (objects->size() > max_objects)
      return make_error("at most " + std::to_string(max_objects) + " objects", "objects");
    for (std::size_t i = 0; i < objects->size(); ++i) {
      auto object = read_object((*objects)[i], "objects[" + std::to_string(i) + "]", types, materials);
      if (!object) return object.error();
      scene.objects.push_back(std::move(*object));
    }
  }
  GLINT_TRY(top->finish());
  return scene;
}

}  // namespace

Result<SceneDescription> parse_scene(const std::string& text, const std::string& name, const std::string& base_dir,
                                     const TypeRegistry& types) {
  if (auto deep = too_deep_at(text, max_json_depth))
    return make_error("arrays and objects nest more than " + std::to_string(max_json_depth) + " deep",
                      name + ":" + line_column(text, *deep));
  Json root;
  DuplicateKeyFinder duplicates;
  try {
    root = Json::parse(text, duplicates.callback());
  } catch (const Json::parse_error& e) {
    const std::size_t offset = e.byte > 0 ? e.byte - 1 : 0;
    std::string what = e.what();
    // nlohmann's text is "[json.exception.parse_error.101] parse error at line L, column C: REASON";
    // REASON quotes the last token read, which may be any length.
    const auto colon = what.find(": ");
    if (colon != std::string::npos) what = what.substr(colon + 2);
    return make_error("JSON syntax error: " + quoted_excerpt(what, 200), name + ":" + line_column(text, offset));
  } catch (const Json::out_of_range& e) {
    // A number too large for a double ("1e999"); nlohmann names the token but
    // not where it is, so find its first occurrence.
    const std::string what = e.what();
    const auto open = what.find('\''), close = what.rfind('\'');
    std::string where = name;
    if (open != std::string::npos && close > open) {
      const auto at = text.find(what.substr(open + 1, close - open - 1));
      if (at != std::string::npos) where += ":" + line_column(text, at);
    }
    return make_error("number is out of range (numbers must be finite)", where);
  }
  if (auto duplicate = duplicates.first_duplicate()) {
    const std::vector<std::size_t> offsets = key_offsets(text);
    return make_error("duplicate key " + double_quoted_excerpt(duplicate->key) + " (first at " +
                          line_column(text, offsets.at(duplicate->first)) + ")",
                      name + ":" + line_column(text, offsets.at(duplicate->second)));
  }
  auto scene = parse_json_scene(root, types);
  if (!scene) return with_location(scene.error(), name);
  scene->source = name;
  scene->base_dir = base_dir;
  return scene;
}

const Choices<render::Shading>& shading_choices() {
  static const Choices<render::Shading> choices = {
      {"flat", render::Shading::flat}, {"gouraud", render::Shading::gouraud}, {"phong", render::Shading::phong}};
  return choices;
}

Result<SceneDescription> load_scene(const std::string& path, const TypeRegistry& types) {
  auto text = read_file(path, max_scene_bytes);
  if (!text) return text.error();
  const std::string base_dir = std::filesystem::path(path).parent_path().string();
  return parse_scene(*text, path, base_dir.empty() ? "." : base_dir, types);
}

}  // namespace glint::scene
