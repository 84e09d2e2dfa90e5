// The draw plan: everything the draw state implies for the stages, derived
// once per draw call, as Mesa's swrast derives _RasterMask when GL state
// changes and chooses its triangle function to match (choose_triangle).
#include <algorithm>
#include <cassert>
#include <cstddef>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "assembly.h"
#include "stages.h"
#include "vertex_stage.h"

namespace glint::render::detail {
namespace {

PhongSide phong_side(const Lighting& lighting, const Material& m) {
  PhongSide side;
  glm::vec3 base = glm::vec3(m.emission) + glm::vec3(m.ambient) * glm::vec3(lighting.model.ambient);
  for (const Light& light : lighting.lights) {
    base += glm::vec3(m.ambient) * glm::vec3(light.ambient);
    PhongLight terms;
    const glm::vec3 to_light = glm::normalize(glm::vec3(light.position));
    const glm::vec3 halfway = glm::normalize(to_light + glm::vec3(0, 0, 1));
    const glm::vec3 diffuse = glm::vec3(m.diffuse) * glm::vec3(light.diffuse);
    const glm::vec3 specular = glm::vec3(m.specular) * glm::vec3(light.specular);
    for (int k = 0; k < 3; ++k) {
      terms.to_light[k] = to_light[k];
      terms.halfway[k] = halfway[k];
      terms.diffuse[k] = diffuse[k];
      terms.specular[k] = specular[k];
    }
    side.lights.push_back(terms);
  }
  for (int k = 0; k < 3; ++k) side.base[k] = base[k];
  side.alpha = to_unorm8(std::clamp(m.diffuse.a, 0.0f, 1.0f));
  side.shininess = m.shininess;
  return side;
}

PhongTerms phong_terms(const DrawState& state, const AttributeLayout& layout) {
  PhongTerms terms;
  if (layout.eye < 0 || layout.vertex_color >= 0 || layout.texture_count > 0 || state.blend.enabled ||
      state.polygon_stipple)
    return terms;
  for (const Light& light : state.lighting.lights)
    if (light.position.w != 0 || light.spot_cutoff != 180) return terms;
  terms.enabled = true;
  terms.local_viewer = state.lighting.model.local_viewer;
  terms.reflection = state.lighting.model.specular == SpecularModel::reflection;
  terms.two_sided = state.lighting.model.two_sided;
  terms.front = phong_side(state.lighting, state.front_material);
  if (terms.two_sided) terms.back = phong_side(state.lighting, state.back_material);
  return terms;
}

}  // namespace

DrawPlan plan_draw(const Framebuffer& fb, const DrawState& state, const MeshView& mesh,
                   std::span<const geometry::PrimitiveRange> ranges) {
  const std::size_t vertex_count = mesh.positions.size();
  const auto& mesh_units = mesh.unit_texcoords;
  DrawPlan plan;
  const int samples = fb.samples_per_side();
  plan.view = {float(state.viewport.x * samples) + state.sample_offset.x,
               float(state.viewport.y * samples) + state.sample_offset.y,
               float(state.viewport.width * samples) / 2,
               float(state.viewport.height * samples) / 2,
               (state.depth_far - state.depth_near) / 2,
               (state.depth_near + state.depth_far) / 2};
  plan.line_width = state.line_width * float(samples);
  plan.point_size = state.point_size * float(samples);
  plan.tiles_x = (fb.width() + tile_size - 1) / tile_size;
  plan.tiles_y = (fb.height() + tile_size - 1) / tile_size;
  if (!state.clip_planes.empty()) {
    // In clip space, as Mesa clips them: dot(p_eye, e) = dot(p_eye P^-1, P e).
    const glm::mat4 inverse_projection = glm::inverse(state.projection);
    for (const glm::vec4& plane : state.clip_planes) {
      if (plan.clip.count == frustum_planes + max_user_clip_planes) break;
      plan.clip.user[std::size_t(plan.clip.count++ - frustum_planes)] = plane * inverse_projection;
    }
  }
  plan.line_stipple = state.line_stipple;
  plan.polygon_stipple = state.polygon_stipple;

  // 1. Vertex stage.
  const bool lit = state.lighting.enabled;
  plan.lit = lit;
  plan.per_vertex_colors = !(lit && state.shading == Shading::phong);
  plan.two_sided = lit && state.lighting.model.two_sided;
  plan.secondary = lit && state.lighting.model.separate_specular && plan.per_vertex_colors;
  plan.fill_only = state.polygon_front == PolygonMode::fill && state.polygon_back == PolygonMode::fill;
  bool all_polygonal = true;
  for (const geometry::PrimitiveRange& range : ranges)
    all_polygonal = all_polygonal && geometry::is_polygonal(range.type);
  plan.screen_only = all_polygonal && state.shading == Shading::gouraud && !plan.two_sided && !state.textured() &&
                     plan.fill_only && !state.fog.enabled && !plan.secondary;
  plan.directional = lit && !plan.secondary && DirectionalLighting::applies(state.lighting);
  const bool color_material_front = state.color_material && state.color_material_face != Face::back;
  const bool tracks_specular = color_material_front && state.color_material_mode == ColorMaterialMode::specular;
  plan.simd_vertices = plan.screen_only && plan.directional && !tracks_specular && plan.clip.count == frustum_planes &&
                       (!lit || mesh.material_of.empty());

  // 3. What set-up interpolates (planned before assembly, which reads it).
  plan.flat = state.shading == Shading::flat;
  AttributeLayout& layout = plan.layout;
  if (plan.flat) {
    layout.flat = layout.count;
    layout.count += 2;
  } else {
    if (lit && state.shading == Shading::phong) {
      layout.eye = layout.count;
      layout.normal = layout.count + 3;
      layout.count += 6;
      if (state.color_material) {
        layout.vertex_color = layout.count;
        layout.count += 4;
      }
    } else {
      layout.color = layout.count;
      layout.count += 4;
    }
  }
  if (state.fog.enabled) {
    layout.fog = layout.count;
    layout.count += 1;
  }
  if (plan.secondary) {
    layout.secondary = layout.count;
    layout.count += 3;
  }
  for (int u = 0; u < max_texture_units; ++u) {
    const TextureUnit& unit = state.texture_units[std::size_t(u)];
    if (unit.texture == nullptr) continue;
    TextureStage& stage = layout.textures[std::size_t(layout.texture_count++)];
    stage.unit = u;
    stage.texture = unit.texture;
    stage.env = &unit.env;
    stage.generated = unit.texgen.any();
    stage.matrix = unit.matrix != glm::mat4(1.0f);
    // q is 1 everywhere unless it is generated, given, or made by the matrix's last row.
    const glm::vec4 last_row(unit.matrix[0][3], unit.matrix[1][3], unit.matrix[2][3], unit.matrix[3][3]);
    stage.projective =
        unit.texgen.coordinates[3].enabled || !mesh_units[std::size_t(u)].empty() || last_row != glm::vec4(0, 0, 0, 1);
    stage.coordinates = unit.texture->coordinates();
    if (unit.env.mode == TextureEnvMode::combine && unit.env.combine.reads_other_units()) layout.crossbar = true;
    stage.plane = layout.count;
    layout.count += stage.coordinates + (stage.projective ? 1 : 0);
  }
  // No texture, blending, alpha test or stipple, and of the fragment operations only
  // GL_LESS depth testing: a pixel needs nothing but its depth and colour.
  // The fast kernels below are for such draws; any other stage enabled
  // takes the general kernel, so that a disabled one costs them nothing.
  const bool plain_fragment_ops = !state.fog.enabled && !state.stencil.enabled &&
                                  state.depth_func == CompareFunc::less && !state.logic_op_enabled &&
                                  !state.alpha_to_coverage && !state.alpha_to_one;
  const bool plain = layout.texture_count == 0 && !plan.secondary && !state.blend.enabled && !state.alpha_test &&
                     !state.polygon_stipple && plain_fragment_ops;
  plan.shade_small = plain && (layout.flat >= 0 || layout.color >= 0) && layout.eye < 0;

  // 2. Primitive assembly: the triangle filter.
  std::size_t listed_triangles = 0;
  for (const geometry::PrimitiveRange& range : ranges) listed_triangles += triangle_count(range.type, range.count);
  plan.filter_triangles = plan.fill_only && !state.polygon_offset_fill && vertex_count < (std::size_t{1} << 27) &&
                          listed_triangles * 8 >= std::size_t(fb.width()) * std::size_t(fb.height());
  plan.regions_pay = plan.fill_only && listed_triangles >= region_min_triangles &&
                     listed_triangles * 4 <= std::size_t(fb.width()) * std::size_t(fb.height()) && plan.tiles_y <= 32;
  plan.filter_shades = plan.shade_small && layout.color >= 0 && !plan.two_sided && !state.cull &&
                       state.sample_offset == glm::vec2(0);  // it shades at the (moved) pixel centres

  // 4. Rasterization: the triangle kernel.
  if (plain_fragment_ops) plan.phong = phong_terms(state, layout);
  using Kernel = DrawPlan::TriangleKernel;
  plan.triangle_kernel = plan.phong.enabled           ? Kernel::phong
                         : plain && layout.flat >= 0  ? Kernel::flat
                         : plain && layout.color >= 0 ? Kernel::smooth
                                                      : Kernel::general;

  // 5. The fragment operations.
  assert(!state.stencil.enabled || fb.has_stencil());
  plan.ordered_fragments = state.stencil.enabled;
  return plan;
}

}  // namespace glint::render::detail
