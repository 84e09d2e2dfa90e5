#include <glint/scene/render.h>

#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>

#include <glint/core/text.h>
#include <glint/render/framebuffer.h>
#include <glint/render/pipeline.h>
#include <glint/scene/loader.h>

#include "draw_calls.h"

namespace glint::scene {

render::Material gl_material(const geometry::MeshMaterial& m) {
  render::Material gl;
  gl.ambient = glm::vec4(m.ambient, 1);
  gl.diffuse = glm::vec4(m.diffuse, m.opacity);
  gl.specular = m.illum >= 2 ? glm::vec4(m.specular, 1) : glm::vec4(0, 0, 0, 1);
  gl.emission = glm::vec4(m.emission, 1);
  gl.shininess = std::clamp(m.shininess, 0.0f, 128.0f);
  return gl;
}

glm::vec3 eye_in_object(const Camera& camera, const glm::mat4& transform) {
  const glm::vec4 eye = glm::inverse(transform) * glm::vec4(camera.eye, 1.0f);
  return glm::vec3(eye) / eye.w;
}

namespace {

constexpr float max_label_ndc = 1e4f;

}  // namespace

namespace detail {

Status for_each_draw(const PreparedScene& prepared, const RenderOptions& options, int width, int height,
                     const std::function<void(const SceneDraw&)>& draw) {
  const SceneDescription& scene = prepared.description;
  const Camera camera = moved_camera(scene.camera, options.camera);
  auto view = view_matrix(camera);
  if (!view) return with_location(view.error(), scene.source);

  render::DrawState state;
  state.projection = projection_matrix(camera, double(width) / double(height));
  state.viewport = {0, 0, width, height};
  state.cull = scene.cull;
  state.cull_face = scene.cull_face;
  state.front_face = scene.front_face;
  state.flat_point = scene.lighting.flat_point;
  state.lighting.enabled = scene.lighting.enabled;
  state.lighting.model = scene.lighting.model;
  // A scene gives light positions in world coordinates: as glLight calls made
  // right after gluLookAt, they are stored transformed by the view matrix.
  const glm::mat3 view_rotation(*view);
  std::vector<SceneLight> lights = scene.lights;
  for (const LightPlacement& placement : options.lights) {
    if (placement.light >= lights.size())
      return make_error(lights.empty() ? "the scene has no lights to move, got light " + std::to_string(placement.light)
                                       : "expected a light of the scene, 0 to " + std::to_string(lights.size() - 1) +
                                             ", got " + std::to_string(placement.light),
                        "light");
    if (!std::isfinite(placement.position.x) || !std::isfinite(placement.position.y) ||
        !std::isfinite(placement.position.z))
      return make_error("expected three finite numbers", "light-position");
    glm::vec4& position = lights[placement.light].light.position;
    position = glm::vec4(placement.position, position.w);
  }
  if (options.shininess && !(*options.shininess >= 0 && *options.shininess <= 128))
    return make_error("expected a number from 0 to 128, got " + std::to_string(*options.shininess), "shininess");
  if (options.wireframe) state.polygon_front = state.polygon_back = render::PolygonMode::line;
  for (const SceneLight& scene_light : lights) {
    render::Light light = scene_light.light;
    light.position = *view * light.position;
    light.spot_direction = view_rotation * light.spot_direction;
    state.lighting.lights.push_back(light);
  }

  auto texture_of = [&](std::size_t index) { return index == no_texture ? nullptr : &prepared.textures[index]; };
  for (std::size_t i = 0; i < scene.objects.size() && i < prepared.objects.size(); ++i) {
    const SceneObject& object = scene.objects[i];
    const PreparedObject& built = prepared.objects[i];
    const geometry::Mesh& mesh = built.mesh;
    state.modelview = *view * object.transform;
    state.front_material = object.front_material;
    state.back_material = object.back_material;
    if (options.shininess) state.front_material.shininess = state.back_material.shininess = *options.shininess;
    state.shading = options.shading.value_or(object.shading.value_or(scene.shading));
    state.current_color = object.front_material.diffuse;
    state.lighting.enabled = scene.lighting.enabled && !built.unlit;
    state.front_face =
        built.clockwise == (scene.front_face == render::Winding::ccw) ? render::Winding::cw : render::Winding::ccw;
    // Vertex colours drawn lit are the material's ambient and diffuse
    // colours (glEnable(GL_COLOR_MATERIAL), glColorMaterial(GL_FRONT_AND_BACK,
    // GL_AMBIENT_AND_DIFFUSE)).
    state.color_material = !mesh.colors.empty();
    state.color_material_face = render::Face::front_and_back;
    state.color_material_mode = render::ColorMaterialMode::ambient_and_diffuse;
    state.blend = {};
    state.depth_write = true;
    state.texture_units[0].texture = texture_of(built.texture);
    if (object.has_material || mesh.materials.empty()) {
      draw({i, std::nullopt, state, mesh, mesh.ranges});
      continue;
    }
    // A model with its own materials: each material's ranges in turn, in
    // index order (a texture that could not be read is one of
    // prepare_scene's warnings). Translucent materials (opacity < 1) are
    // blended over what is drawn (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    // without writing depth; illum 0 (colour on, ambient off) is drawn unlit.
    for (std::uint32_t m = 0; m < mesh.materials.size(); ++m) {
      std::vector<geometry::PrimitiveRange> ranges;
      for (const auto& range : mesh.ranges)
        if (range.material == m) ranges.push_back(range);
      if (ranges.empty()) continue;
      const geometry::MeshMaterial& material = mesh.materials[m];
      state.front_material = state.back_material = gl_material(material);
      if (options.shininess) state.front_material.shininess = state.back_material.shininess = *options.shininess;
      state.current_color = state.front_material.diffuse;
      state.lighting.enabled = scene.lighting.enabled && !built.unlit && material.illum != 0;
      const bool translucent = material.opacity < 1.0f;
      state.blend = {translucent, render::BlendFactor::src_alpha, render::BlendFactor::one_minus_src_alpha};
      state.depth_write = !translucent;
      state.texture_units[0].texture =
          m < built.material_textures.size() ? texture_of(built.material_textures[m]) : nullptr;
      draw({i, m, state, mesh, ranges});
    }
  }
  return {};
}

}  // namespace detail

Result<Image8> render_prepared(const PreparedScene& prepared, const RenderOptions& options) {
  const SceneDescription& scene = prepared.description;
  if (options.warnings != nullptr)
    options.warnings->insert(options.warnings->end(), prepared.warnings.begin(), prepared.warnings.end());
  const int width = options.width.value_or(scene.image.width);
  const int height = options.height.value_or(scene.image.height);
  const int samples = options.samples.value_or(scene.image.samples);
  auto framebuffer = render::Framebuffer::create(width, height, samples);
  if (!framebuffer) return framebuffer.error();
  framebuffer->clear(glm::vec4(scene.image.background, 1.0f));
  const auto cancelled = [&] { return options.cancel != nullptr && options.cancel->load(); };
  const Status drawn = detail::for_each_draw(prepared, options, width, height, [&](const detail::SceneDraw& draw) {
    if (options.cancel == nullptr)
      render::draw(*framebuffer, draw.state, draw.mesh, options.threads, draw.ranges);
    else if (!cancelled())
      // A cancelled draw stops at its next batch; the picture is discarded below.
      (void)render::draw(*framebuffer, draw.state, draw.mesh, options.threads, draw.ranges, *options.cancel);
  });
  if (!drawn) return drawn.error();
  if (cancelled()) return make_error("cancelled");

  // Labels in window coordinates (GL's: y up, output pixels), written after the picture is resolved.
  struct PlacedLabel {
    glm::vec3 window;
    Label label;
  };
  std::vector<PlacedLabel> placed;
  const Camera camera = moved_camera(scene.camera, options.camera);
  const glm::mat4 view = *view_matrix(camera);  // for_each_draw has checked it
  const glm::mat4 projection = projection_matrix(camera, double(width) / double(height));
  for (std::size_t i = 0; i < scene.objects.size() && i < prepared.objects.size(); ++i) {
    const glm::mat4 to_clip = projection * (view * scene.objects[i].transform);
    for (const Label& label : prepared.objects[i].labels) {
      const glm::vec4 clip = to_clip * glm::vec4(label.position, 1);
      if (clip.w <= 0) continue;  // behind the eye
      const glm::vec3 ndc = glm::vec3(clip) / clip.w;
      // Far outside the view (or not a number): never visible, and its pixel
      // coordinates would not fit an int.
      if (!(std::abs(ndc.x) <= max_label_ndc && std::abs(ndc.y) <= max_label_ndc)) continue;
      placed.push_back(
          {{(ndc.x + 1) * 0.5f * float(width), (ndc.y + 1) * 0.5f * float(height), (ndc.z + 1) * 0.5f}, label});
    }
  }
  Image8 image = framebuffer->resolve(3);
  for (const PlacedLabel& p : placed) {
    // A label whose point is hidden behind something drawn is not written.
    const int sx = int(p.window.x * float(samples)), sy = int(p.window.y * float(samples));
    if (sx >= 0 && sy >= 0 && sx < framebuffer->width() && sy < framebuffer->height() &&
        p.window.z > framebuffer->depth_at(sx, sy))
      continue;
    TextStyle style;
    style.color = p.label.color;
    style.scale = std::max(1, std::min(width, height) / 256);
    draw_text(image, int(std::lround(p.window.x)), height - 1 - int(std::lround(p.window.y)), p.label.text, style);
  }
  return image;
}

Result<Image8> render_scene(const SceneDescription& scene, const RenderOptions& options, const TypeRegistry& types) {
  PrepareOptions prepare;
  prepare.threads = options.threads;
  prepare.confine = options.confine;
  prepare.confine_root = options.confine_root;
  prepare.cancel = options.cancel;
  auto prepared = prepare_scene(scene, prepare, types);
  if (!prepared) return prepared.error();
  return render_prepared(*prepared, options);
}

Result<Image8> render_scene_file(const std::string& path, const RenderOptions& options) {
  auto scene = load_scene(path);
  if (!scene) return scene.error();
  return render_scene(*scene, options);
}

Result<Image8> render_scene_text(const std::string& text, const std::string& name, const std::string& base_dir,
                                 const RenderOptions& options) {
  auto scene = parse_scene(text, name, base_dir);
  if (!scene) return scene.error();
  return render_scene(*scene, options);
}

}  // namespace glint::scene
