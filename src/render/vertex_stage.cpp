// Stage 1, the vertex stage: every vertex transformed to clip space and
// lit (or given its colour), with the clip planes it is outside; those inside
// them all go to window coordinates here, once for all their triangles.
#include "vertex_stage.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glint/core/parallel.h>

#include "clipping.h"

namespace glint::render::detail {
namespace {

// The SIMD vertex stage's inputs for a draw that keeps only its window-space
// records (`screen`), lit by `lighting`'s directional lights; `lights`
// holds the per-light data the batch points to.
VertexBatch vertex_batch(const DrawState& state, const MeshView& mesh, const glm::mat4& mvp,
                         const glm::mat3& to_eye_normal, const DirectionalLighting& lighting, const Viewing& view,
                         std::vector<ScreenVertex>& screen, std::vector<VertexLight>& lights) {
  VertexBatch b;
  b.positions = &mesh.positions.data()->x;
  b.normal_per_vertex = !mesh.normals.empty();
  b.normals = b.normal_per_vertex ? &mesh.normals.data()->x : &state.current_normal.x;
  b.color_per_vertex = !mesh.colors.empty();
  b.colors = b.color_per_vertex ? &mesh.colors.data()->x : &state.current_color.x;
  std::copy_n(&mvp[0][0], 16, b.mvp);
  std::copy_n(&to_eye_normal[0][0], 9, b.normal_matrix);
  b.normalize_normals = state.normalize_normals;
  b.normal_scale = state.normal_scale;
  const Material& m = state.front_material;
  for (int k = 0; k < 4; ++k) {
    b.emission[k] = m.emission[k];
    b.ambient[k] = m.ambient[k];
    b.diffuse[k] = m.diffuse[k];
  }
  if (state.color_material && state.color_material_face != Face::back) {
    const ColorMaterialMode mode = state.color_material_mode;
    b.tracks_emission = mode == ColorMaterialMode::emission;
    b.tracks_ambient = mode == ColorMaterialMode::ambient || mode == ColorMaterialMode::ambient_and_diffuse;
    b.tracks_diffuse = mode == ColorMaterialMode::diffuse || mode == ColorMaterialMode::ambient_and_diffuse;
  }
  b.specular = DirectionalLighting::has_specular(m);
  for (int k = 0; k < 3; ++k) b.specular_color[k] = m.specular[k];
  b.shininess = m.shininess;
  for (int k = 0; k < 3; ++k) b.model_ambient[k] = state.lighting.model.ambient[k];
  for (std::size_t i = 0; i < state.lighting.lights.size(); ++i) {
    const Light& light = state.lighting.lights[i];
    VertexLight& l = lights.emplace_back();
    for (int k = 0; k < 3; ++k) {
      l.to_light[k] = lighting.to_light(i)[k];
      l.halfway[k] = lighting.halfway(i)[k];
      l.ambient[k] = light.ambient[k];
      l.diffuse[k] = light.diffuse[k];
      l.specular[k] = light.specular[k];
    }
  }
  b.lights = lights.data();
  b.light_count = int(lights.size());
  b.view_x = view.x;
  b.view_y = view.y;
  b.half_width = view.half_width;
  b.half_height = view.half_height;
  b.depth_scale = view.depth_scale;
  b.depth_offset = view.depth_offset;
  b.records = reinterpret_cast<std::uint32_t*>(screen.data());
  b.pos = int(offsetof(ScreenVertex, pos) / 4);
  b.fixed = int(offsetof(ScreenVertex, fixed) / 4);
  b.color = int(offsetof(ScreenVertex, color) / 4);
  b.outcode = int(offsetof(ScreenVertex, outcode) / 4);
  return b;
}

}  // namespace

VertexShader::VertexShader(const DrawPlan& plan, const DrawState& state, const MeshView& mesh)
    : plan_(plan),
      state_(state),
      mesh_(mesh),
      mvp_(state.projection * state.modelview),
      to_eye_normal_(normal_matrix(state.modelview)) {
  if (plan.directional) directional_.emplace(state.lighting);
}

void VertexShader::shade(std::size_t i, ShadedVertex& v) const {
  const DrawState& state = state_;
  const MeshView& mesh = mesh_;
  const glm::vec4 object(mesh.positions[i], 1.0f);
  v.clip = mvp_ * object;
  const glm::vec4 eye = state.modelview * object;
  v.eye = glm::vec3(eye);
  v.normal = eye_normal(state, to_eye_normal_ * (mesh.normals.empty() ? state.current_normal : mesh.normals[i]));
  const AttributeLayout& layout = plan_.layout;
  for (int k = 0; k < layout.texture_count; ++k) {
    const TextureStage& stage = layout.textures[std::size_t(k)];
    const auto u = std::size_t(stage.unit);
    const TextureUnit& unit = state.texture_units[u];
    glm::vec4 t = !mesh.unit_texcoords[u].empty()     ? mesh.unit_texcoords[u][i]
                  : u == 0 && !mesh.texcoords.empty() ? glm::vec4(mesh.texcoords[i], 0, 1)
                                                      : unit.current;
    if (stage.generated) t = unit.texgen.generate(object, eye, v.normal, t);
    if (stage.matrix) t = unit.matrix * t;
    v.tex[u] = t;
  }
  v.color = mesh.colors.empty() ? state.current_color : mesh.colors[i];
  if (plan_.layout.fog >= 0) {
    // As Mesa's fixed-function vertex program: |z| in eye space (its
    // default GL_EYE_PLANE_ABSOLUTE_NV distance), or the fog coordinate as given.
    v.fog = state.fog.from_depth        ? std::fabs(v.eye.z)
            : mesh.fog_coords.empty() ? state.current_fog_coord
                                      : mesh.fog_coords[i];
  }
  if (!plan_.lit) {
    v.front = v.back = v.color;
  } else if (plan_.per_vertex_colors) {
    // The vertex's own materials, if it has them; copied only where the
    // vertex colour changes them.
    const FaceMaterials* own = mesh.material_of.empty() ? nullptr : &mesh.materials[mesh.material_of[i]];
    const Material& front_base = own != nullptr ? own->front : state.front_material;
    const Material& back_base = own != nullptr ? own->back : state.back_material;
    Material tracked;
    const Material* front = &front_base;
    if (state.color_material) {
      tracked = front_base;
      apply_color_material(state.color_material_face, state.color_material_mode, false, v.color, tracked);
      front = &tracked;
    }
    if (plan_.secondary) {
      shade_separate(*front, back_base, v);
      return;
    }
    v.front =
        directional_ ? directional_->illuminate(*front, v.normal) : illuminate(state.lighting, *front, v.eye, v.normal);
    if (plan_.two_sided) {
      Material back = back_base;
      if (state.color_material)
        apply_color_material(state.color_material_face, state.color_material_mode, true, v.color, back);
      v.back =
          directional_ ? directional_->illuminate(back, -v.normal) : illuminate(state.lighting, back, v.eye, -v.normal);
    } else {
      v.back = v.front;
    }
  }
}

void VertexShader::shade_separate(const Material& front, const Material& back_base, ShadedVertex& v) const {
  const DrawState& state = state_;
  const SeparateColors lit_front = illuminate_separate(state.lighting, front, v.eye, v.normal);
  v.front = lit_front.primary;
  v.front_secondary = lit_front.secondary;
  if (!plan_.two_sided) {
    v.back = v.front;
    v.back_secondary = v.front_secondary;
    return;
  }
  Material back = back_base;
  if (state.color_material)
    apply_color_material(state.color_material_face, state.color_material_mode, true, v.color, back);
  const SeparateColors lit_back = illuminate_separate(state.lighting, back, v.eye, -v.normal);
  v.back = lit_back.primary;
  v.back_secondary = lit_back.secondary;
}

VertexRecords run_vertex_stage(const DrawPlan& plan, const DrawState& state, const MeshView& mesh,
                               const VertexShader& shader, unsigned threads, const std::atomic<bool>* cancel) {
  const std::size_t vertex_count = mesh.positions.size();
  const bool screen_only = plan.screen_only;
  const bool per_vertex_colors = plan.per_vertex_colors;
  const Viewing& view = plan.view;
  // Buffers kept per calling thread between draw calls (their capacity, not
  // their contents). References, so that worker threads use the caller's.
  thread_local std::vector<ShadedVertex> shaded_buffer;
  thread_local std::vector<ScreenVertex> screen_buffer;
  std::vector<ShadedVertex>& shaded = shaded_buffer;
  std::vector<ScreenVertex>& screen = screen_buffer;
  if (!screen_only) {
    reserve_fresh(shaded, vertex_count);
    shaded.resize(vertex_count);
  }
  reserve_fresh(screen, vertex_count);
  screen.resize(vertex_count);
  // The SIMD vertex stage (vertex_kernels.h) where it applies: only the
  // window-space records are kept and the lights are directional.
  std::optional<VertexBatch> batch;
  std::vector<VertexLight> batch_lights;
  if (plan.simd_vertices)
    batch = vertex_batch(state, mesh, shader.mvp(), shader.to_eye_normal(), *shader.directional(), view, screen,
                         batch_lights);
  constexpr std::size_t vertex_chunk = 4096;
  parallel_for((vertex_count + vertex_chunk - 1) / vertex_chunk, threads, [&](std::size_t c) {
    if (stopped(cancel)) return;
    const std::size_t end = std::min(vertex_count, (c + 1) * vertex_chunk);
    if (batch) {
      shade_vertices(*batch, c * vertex_chunk, end - c * vertex_chunk);
      return;
    }
    ShadedVertex local;
    for (std::size_t i = c * vertex_chunk; i < end; ++i) {
      ShadedVertex& v = screen_only ? local : shaded[i];
      shader.shade(i, v);
      // Which clip planes the vertex is outside; vertices inside them all go
      // to window coordinates once here, and their triangles skip clipping.
      const std::uint32_t code = outcode(plan.clip, v.clip);
      ScreenVertex& sv = screen[i];
      sv.outcode = code;
      sv.color = per_vertex_colors ? v.front : glm::vec4(0);
      if (code == 0) {
        sv.pos = window_position(v.clip, view);
        sv.fixed = {std::int32_t(to_fixed(sv.pos.x)), std::int32_t(to_fixed(sv.pos.y))};
      }
    }
  });
  return {screen_only ? std::span<const ShadedVertex>() : std::span<const ShadedVertex>(shaded), screen};
}

}  // namespace glint::render::detail
