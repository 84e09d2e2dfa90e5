#include <glint/scene/registry.h>

#include <algorithm>

#include <glint/core/text.h>

#include "builtin_types.h"

namespace glint::scene {

void TypeRegistry::add(ObjectType type) {
  auto existing = std::find_if(types_.begin(), types_.end(), [&](const ObjectType& t) { return t.name == type.name; });
  if (existing != types_.end())
    *existing = std::move(type);
  else
    types_.push_back(std::move(type));
}

const ObjectType* TypeRegistry::find(const std::string& name) const {
  auto it = std::find_if(types_.begin(), types_.end(), [&](const ObjectType& t) { return t.name == name; });
  return it == types_.end() ? nullptr : &*it;
}

std::vector<std::string> TypeRegistry::names() const {
  std::vector<std::string> out;
  for (const ObjectType& t : types_) out.push_back(t.name);
  std::sort(out.begin(), out.end());
  return out;
}

const TypeRegistry& builtin_types() {
  static const TypeRegistry registry = [] {
    TypeRegistry r;
    register_quadric_types(r);
    register_solid_types(r);
    register_bezier_types(r);
    register_nurbs_types(r);
    register_mesh_types(r);
    register_color_types(r);
    register_planet_types(r);
    register_terrain_types(r);
    return r;
  }();
  return registry;
}

Result<ParamValues> read_params(const ObjectType& type, const Json& object, const std::string& path,
                                const std::vector<std::string>& common_keys) {
  ParamValues values;
  for (auto it = object.begin(); it != object.end(); ++it) {
    const std::string& key = it.key();
    const bool common = std::find(common_keys.begin(), common_keys.end(), key) != common_keys.end();
    const bool declared =
        std::any_of(type.params.begin(), type.params.end(), [&](const ParamSpec& spec) { return spec.name == key; });
    if (!common && !declared) {
      std::vector<std::string> known;
      for (const ParamSpec& spec : type.params) known.push_back(spec.name);
      return make_error("unknown key " + double_quoted_excerpt(key) + " for type \"" + type.name +
                            "\" (its parameters: " + (known.empty() ? std::string("none") : join_choices(known)) + ")",
                        path + "." + key_in_path(key));
    }
  }
  for (const ParamSpec& spec : type.params) {
    auto it = object.find(spec.name);
    if (it == object.end() && spec.default_value.is_null())
      return make_error("missing required key \"" + spec.name + "\"", path);
    auto checked = validate_param(spec, it == object.end() ? spec.default_value : *it, path + "." + spec.name);
    if (!checked) return checked.error();
    values.set(spec.name, std::move(*checked));
  }
  return values;
}

}  // namespace glint::scene
