#include <nlohmann/json.hpp>

#include <glint/scene/explain.h>
#include <glint/scene/loader.h>

namespace glint::scene {
namespace {

using nlohmann::json;

json vec(const glm::vec3& v) { return json::array({v.x, v.y, v.z}); }
json rgba(const glm::vec4& c) { return json::array({c.r, c.g, c.b, c.a}); }
json rgb8(const std::array<std::uint8_t, 3>& c) { return json::array({c[0], c[1], c[2]}); }

std::string shading_name(render::Shading shading) {
  for (const auto& [name, value] : shading_choices())
    if (value == shading) return name;
  return "";
}

json terms_json(const render::IlluminationTerms& t) {
  json lights = json::array();
  for (const render::LightTerms& l : t.lights) {
    json light = {{"L", vec(l.to_light)},
                  {"N_dot_L", l.n_dot_l},
                  {"distance", l.distance},
                  {"attenuation", l.attenuation},
                  {"spot", l.spot},
                  {"ambient", vec(l.ambient)},
                  {"diffuse", vec(l.diffuse)},
                  {"specular", vec(l.specular)},
                  {"total", vec(l.total)}};
    if (l.halfway != glm::vec3(0)) {
      light["H"] = vec(l.halfway);
      light["N_dot_H"] = l.highlight;
    }
    if (l.reflected != glm::vec3(0)) {
      light["R"] = vec(l.reflected);
      light["R_dot_V"] = l.highlight;
    }
    lights.push_back(std::move(light));
  }
  return {{"position", vec(t.position)},
          {"N", vec(t.normal)},
          {"V", vec(t.to_viewer)},
          {"emission", vec(t.emission)},
          {"global_ambient", vec(t.global_ambient)},
          {"lights", std::move(lights)},
          {"unclamped", rgba(t.unclamped)},
          {"clamped", rgba(t.color)}};
}

}  // namespace

std::string explanation_json(const PixelExplanation& e, int indent) {
  const render::PixelShade& shade = e.shade;
  json corners = json::array();
  for (std::size_t k = 0; k < 3; ++k) {
    const render::ShadedCorner& c = shade.corners[k];
    json corner = {{"vertex", c.vertex},
                   {"weight", e.triangle.weights[k]},
                   {"position", vec(c.eye_position)},
                   {"N", vec(c.normal)},
                   {"vertex_color", rgba(c.vertex_color)},
                   {"color", rgba(c.color)}};
    if (c.terms) corner["terms"] = terms_json(*c.terms);
    corners.push_back(std::move(corner));
  }
  json out = {{"pixel", {e.x, e.y}},
              {"size", {e.width, e.height}},
              {"object", {{"index", e.object}, {"path", e.object_path}, {"type", e.object_type}}},
              {"triangle",
               {{"range", e.triangle.range},
                {"number", e.triangle.triangle},
                {"vertices", e.triangle.vertices},
                {"provoking", e.triangle.provoking},
                {"depth", e.triangle.depth},
                {"back_facing", e.triangle.back_facing}}},
              {"shading", shading_name(shade.shading)},
              {"lit", shade.lit},
              {"two_sided_back", shade.two_sided_back},
              {"corners", std::move(corners)},
              {"color", rgba(shade.color)},
              {"explained", rgb8(e.explained)},
              {"rendered", rgb8(e.rendered)},
              {"textured", e.textured},
              {"blended", e.blended}};
  if (e.material) out["object"]["material"] = {{"index", *e.material}, {"name", e.material_name}};
  if (shade.terms) out["terms"] = terms_json(*shade.terms);
  return out.dump(indent, ' ', false, json::error_handler_t::replace);
}

}  // namespace glint::scene
